//! Error against run time of the polynomial fits: for each curve, degrees 1..N, the RMS and
//! largest error (cd and % of peak), the largest condition number over the planes, and the
//! best-of-five wall time of fitting all planes, on synthetic curves and corpus files;
//! then what `auto` chose. Run: `cargo bench --bench fit` (`CANDELA_FIT_MAX_DEGREE=N`,
//! default 40).

use std::time::Instant;

use candela::fit::{DegreeChoice, FitOptions, fit_distribution};
use candela::photometry::{Distribution, LuminaireInfo, Symmetry};

fn rotational(name: &str, step: f64, f: impl Fn(f64) -> f64) -> (String, Distribution) {
    let n = (180.0 / step).round() as usize;
    let g: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
    let v = g.iter().map(|&x| f(x)).collect();
    let d = Distribution::new(
        vec![0.0],
        g,
        v,
        Symmetry::Rotational,
        LuminaireInfo::named(name),
    )
    .expect("valid synthetic distribution");
    (name.to_string(), d)
}

fn spot(fwhm: f64) -> impl Fn(f64) -> f64 {
    let s = fwhm / (2.0 * (2.0 * 2f64.ln()).sqrt());
    move |g: f64| {
        if g < 90.0 {
            10_000.0 * (-(g * g) / (2.0 * s * s)).exp() + 20.0 * g.to_radians().cos()
        } else {
            0.0
        }
    }
}

fn curves() -> Vec<(String, Distribution)> {
    vec![
        rotational("cosine, 2.5 deg", 2.5, |g| {
            if g < 90.0 {
                1000.0 * g.to_radians().cos()
            } else {
                0.0
            }
        }),
        rotational("spot FWHM 15 + stray, 1 deg", 1.0, spot(15.0)),
        rotational("spot FWHM 6 + stray, 1 deg", 1.0, spot(6.0)),
        rotational("batwing, 1 deg", 1.0, |g| {
            let r = g.to_radians();
            if g < 90.0 {
                400.0 * r.cos() * (1.0 + 6.0 * r.sin().powi(2))
            } else {
                0.0
            }
        }),
    ]
}

fn table(name: &str, d: &Distribution, max_degree: usize) {
    let peak = d.max_stored_cd();
    println!(
        "\n{name}: {} planes x {} angles",
        d.c_deg().len(),
        d.gamma_deg().len()
    );
    println!("degree      rms_cd   rms_%      max_cd   max_%  condition     seconds");
    for degree in 1..=max_degree {
        let opt = FitOptions {
            degree: DegreeChoice::Fixed(degree),
            ..FitOptions::default()
        };
        let mut best = f64::INFINITY;
        let mut result = None;
        for _ in 0..5 {
            let t = Instant::now();
            let r = fit_distribution(d, &opt, None);
            best = best.min(t.elapsed().as_secs_f64());
            result = Some(r);
        }
        let Some(Ok((fitted, _))) = result else { break };
        let n = d.gamma_deg().len() as f64;
        let (mut sum, mut count, mut max, mut cond) = (0.0, 0.0, 0.0f64, 0.0f64);
        for p in fitted.planes() {
            sum += p.rms_cd * p.rms_cd * n;
            count += n;
            max = max.max(p.max_cd);
            cond = cond.max(p.condition);
        }
        let rms = (sum / count).sqrt();
        println!(
            "{degree:>6} {rms:>11.4} {:>7.4} {max:>11.4} {:>7.4} {cond:>10.2e} {best:>11.6}",
            100.0 * rms / peak,
            100.0 * max / peak
        );
    }
    let t = Instant::now();
    if let Ok((fitted, _)) = fit_distribution(d, &FitOptions::default(), None) {
        let degrees: Vec<usize> = fitted.planes().iter().map(|p| p.degree).collect();
        let max = fitted.planes().iter().map(|p| p.max_cd).fold(0.0, f64::max);
        println!(
            "  auto: degrees {}..{}, max error {:.4}% of peak, {:.6} s",
            degrees.iter().min().unwrap_or(&0),
            degrees.iter().max().unwrap_or(&0),
            100.0 * max / peak,
            t.elapsed().as_secs_f64()
        );
    }
}

/// A few real files of different shapes: asymmetric indoor, road, floodlight.
fn corpus() -> Vec<(String, Distribution)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/corpus");
    [
        "ies/cu-calc__6_indoor_asym360.IES",
        "ies/eulumdat-rs__OutdoorRoadway_OS_8988-2022_03_AM01_60W_4000K.ies",
        "ies/eulumdat-rs__Floodlight_12W_3000K_54deg.ies",
        "ldt/eulumdat-rs__road_luminaire_variant.ldt",
    ]
    .iter()
    .filter_map(|name| {
        let loaded = candela::cli::load::load(&root.join(name)).ok()?;
        Some((name.to_string(), loaded.distribution))
    })
    .collect()
}

fn main() {
    let max_degree: usize = std::env::var("CANDELA_FIT_MAX_DEGREE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(40);
    for (name, d) in curves().into_iter().chain(corpus()) {
        table(&name, &d, max_degree);
    }
}
