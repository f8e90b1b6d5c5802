//! Polynomial fits of intensity curves (issue 3): stability, degenerate input, fit.json.

use candela::fit::json::{from_json, to_json};
use candela::fit::lsq::{condition_number, design_matrix};
use candela::fit::{DegreeChoice, FitError, FitOptions, fit_curve, fit_distribution};
use candela::photometry::{Distribution, IntensityModel, LuminaireInfo, Symmetry};
use nalgebra::DMatrix;

fn gammas(step: f64) -> Vec<f64> {
    let n = (180.0 / step).round() as usize;
    (0..=n).map(|i| i as f64 * step).collect()
}

fn fixed(d: usize) -> FitOptions {
    FitOptions {
        degree: DegreeChoice::Fixed(d),
        ..FitOptions::default()
    }
}

fn rotational(g: &[f64], f: impl Fn(f64) -> f64) -> Distribution {
    let v = g.iter().map(|&x| f(x)).collect();
    Distribution::new(
        vec![0.0],
        g.to_vec(),
        v,
        Symmetry::Rotational,
        LuminaireInfo::named("t"),
    )
    .unwrap()
}

/// splitmix64 then Box-Muller: deterministic Gaussian noise.
struct Noise(u64);
impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn gaussian(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

fn rms(v: impl Iterator<Item = f64>) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for x in v {
        s += x * x;
        n += 1;
    }
    (s / n as f64).sqrt()
}

/// A degree-12 polynomial in t = gamma / 180, written in monomials (so not in the basis).
fn poly12(g: f64) -> f64 {
    let t = g / 180.0;
    let c = [
        1000.0, -300.0, 250.0, 120.0, -80.0, 60.0, -40.0, 30.0, 20.0, -15.0, 10.0, 8.0, 5.0,
    ];
    c.iter().rev().fold(0.0, |acc, k| acc * t + k)
}

#[test]
fn exact_recovery_of_a_degree_12_polynomial() {
    let g = gammas(1.0);
    assert_eq!(g.len(), 181);
    let v: Vec<f64> = g.iter().map(|&x| poly12(x)).collect();
    let f = fit_curve(0.0, &g, &v, &fixed(12)).unwrap().fit;
    let mut worst: f64 = 0.0;
    for i in 0..=1800 {
        let x = i as f64 * 0.1;
        let rel = (f.intensity_cd(x) - poly12(x)).abs() / poly12(x).abs();
        worst = worst.max(rel);
    }
    println!("degree-12 recovery: worst relative error {worst:.3e}");
    assert!(worst < 1e-9, "worst relative error {worst:e}");
    assert!(f.max_cd / 1000.0 < 1e-9);
}

#[test]
fn condition_numbers_monomial_normal_equations_vs_legendre() {
    let g = gammas(1.0);
    let x: Vec<f64> = g.iter().map(|v| v / 90.0 - 1.0).collect();
    println!("degree  cond(A^T A) monomials t=gamma/180  cond(A) legendre  cond(A^T A) legendre");
    for degree in [12usize, 20, 40] {
        let mono = DMatrix::from_fn(g.len(), degree + 1, |i, k| (g[i] / 180.0).powi(k as i32));
        // The normal equations' condition is cond(A)^2; forming A^T A and taking its SVD
        // saturates near 1/eps, so both are printed.
        let c_mono = condition_number(&mono);
        let c_mono_formed = condition_number(&(mono.transpose() * &mono));
        let c_leg = condition_number(&design_matrix(&x, degree));
        println!(
            "{degree:>6}  {:.3e} (formed: {:.3e})  {c_leg:.3e}  {:.3e}",
            c_mono * c_mono,
            c_mono_formed,
            c_leg * c_leg
        );
        if degree == 12 {
            assert!(
                c_mono * c_mono > 1e15,
                "monomial normal equations {:e}",
                c_mono * c_mono
            );
        }
    }
    for degree in 1..=40 {
        let c = condition_number(&design_matrix(&x, degree));
        assert!(c < 1e3, "degree {degree}: Legendre condition {c}");
    }
}

fn gaussian_spot(fwhm_deg: f64) -> impl Fn(f64) -> f64 {
    let sigma = fwhm_deg / (2.0 * (2.0 * 2f64.ln()).sqrt());
    move |g: f64| 10_000.0 * (-(g * g) / (2.0 * sigma * sigma)).exp()
}

/// A spot with stray light: the Gaussian plus 0.2% of the peak falling to 0 at 90 degrees,
/// dark above, so the lit range is the whole lower hemisphere.
fn stray_spot(fwhm_deg: f64) -> impl Fn(f64) -> f64 {
    let spot = gaussian_spot(fwhm_deg);
    move |g: f64| {
        if g < 90.0 {
            spot(g) + 20.0 * g.to_radians().cos()
        } else {
            0.0
        }
    }
}

fn batwing(g: f64) -> f64 {
    // Peaks near 55 degrees, dark above the horizontal.
    let r = g.to_radians();
    if g >= 90.0 {
        0.0
    } else {
        400.0 * r.cos() * (1.0 + 6.0 * r.sin().powi(2))
    }
}

/// Fit on 181 samples (1 degree); check at 0.01-degree steps that the fit is never negative
/// and at the half-degree midpoints that it stays within `tol_pct` of the peak of the true
/// curve (where it rings, this is where it shows). Returns the chosen degree.
fn check_never_negative_and_close(name: &str, f: &dyn Fn(f64) -> f64, tol_pct: f64) -> usize {
    let g = gammas(1.0);
    let v: Vec<f64> = g.iter().map(|&x| f(x)).collect();
    let c = fit_curve(0.0, &g, &v, &FitOptions::default()).unwrap();
    let peak = v.iter().cloned().fold(0.0, f64::max);
    let mut min = f64::INFINITY;
    for i in 0..=18000 {
        let y = c.fit.intensity_cd(i as f64 * 0.01);
        assert!(y.is_finite());
        min = min.min(y);
    }
    let mid_pct = (0..180)
        .map(|i| i as f64 + 0.5)
        .map(|x| (c.fit.intensity_cd(x) - f(x)).abs())
        .fold(0.0, f64::max)
        * 100.0
        / peak;
    let max_pct = 100.0 * c.fit.max_cd / peak;
    println!(
        "{name}: auto degree {}, {} piece(s), domain {:?}, max error at samples {max_pct:.4}%, at midpoints {mid_pct:.4}% of peak, cond {:.1}, min {min}",
        c.fit.degree,
        c.fit.pieces.len(),
        c.fit.domain(),
        c.fit.condition
    );
    assert!(min >= 0.0);
    assert!(max_pct < tol_pct, "{name}: max error {max_pct}%");
    assert!(mid_pct < tol_pct, "{name}: midpoint error {mid_pct}%");
    c.fit.degree
}

#[test]
fn spot_beams_and_batwings_fit_without_going_negative() {
    // With stray light the polynomial spans 0..90 degrees, and the narrow peak needs degree.
    let d6 = check_never_negative_and_close("spot FWHM 6 + stray", &stray_spot(6.0), 1.0);
    assert!(d6 >= 25, "a 6-degree spot needs a high degree, got {d6}");
    let d15 = check_never_negative_and_close("spot FWHM 15 + stray", &stray_spot(15.0), 1.0);
    assert!(
        d15 < d6,
        "the wider spot should need a lower degree ({d15} vs {d6})"
    );
    // A pure Gaussian is dark (below 1e-9 of its peak) beyond ~17 and ~42 degrees: the
    // polynomial covers only the lit range.
    check_never_negative_and_close("spot FWHM 6", &gaussian_spot(6.0), 1.0);
    check_never_negative_and_close("spot FWHM 15", &gaussian_spot(15.0), 1.0);
    check_never_negative_and_close("batwing", &batwing, 1.0);
}

type Curve = Box<dyn Fn(f64) -> f64>;

#[test]
fn auto_does_not_overfit_noise() {
    let g = gammas(1.0);
    let truths: [(&str, Curve); 3] = [
        (
            "smooth",
            Box::new(|x: f64| 800.0 + 400.0 * (x.to_radians() / 2.0).cos().powi(2)),
        ),
        ("spot FWHM 15", Box::new(gaussian_spot(15.0))),
        ("batwing", Box::new(batwing)),
    ];
    for (k, (name, truth)) in truths.iter().enumerate() {
        let clean: Vec<f64> = g.iter().map(|&x| truth(x)).collect();
        let peak = clean.iter().cloned().fold(0.0, f64::max);
        let mut noise = Noise(42 + k as u64);
        let noisy: Vec<f64> = clean
            .iter()
            .map(|v| v + 0.02 * peak * noise.gaussian())
            .collect();
        let noise_rms = rms(noisy.iter().zip(&clean).map(|(a, b)| a - b));
        let c = fit_curve(0.0, &g, &noisy, &FitOptions::default()).unwrap();
        let fit_rms = rms(g
            .iter()
            .zip(&clean)
            .map(|(&x, v)| c.fit.intensity_cd(x) - v));
        println!(
            "{name}: noise rms {noise_rms:.2} cd, fit-vs-truth rms {fit_rms:.2} cd, degree {}",
            c.fit.degree
        );
        assert!(fit_rms < noise_rms, "{name}: {fit_rms} >= {noise_rms}");
    }
}

#[test]
fn degenerate_input_is_an_error_or_a_warning_never_nan() {
    // Fewer points than degree + 1.
    let e = fit_curve(0.0, &[0.0, 10.0, 20.0], &[5.0, 4.0, 3.0], &fixed(5)).unwrap_err();
    assert!(
        matches!(
            e,
            FitError::TooFewPoints {
                distinct: 3,
                degree: 5,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("needs 6"), "{e}");
    // Duplicate angles: only 2 distinct, so degree 2 fails, degree 1 warns and works.
    let g = [0.0, 0.0, 10.0, 10.0];
    let v = [4.0, 6.0, 1.0, 3.0];
    assert!(fit_curve(0.0, &g, &v, &fixed(2)).is_err());
    let c = fit_curve(0.0, &g, &v, &fixed(1)).unwrap();
    assert!(c.warnings.iter().any(|w| w.message.contains("repeated")));
    assert!((c.fit.intensity_cd(0.0) - 5.0).abs() < 1e-12);
    assert!((c.fit.intensity_cd(10.0) - 2.0).abs() < 1e-12);
    // Auto on duplicates: still finite.
    let c = fit_curve(0.0, &g, &v, &FitOptions::default()).unwrap();
    assert!(
        c.fit
            .pieces
            .iter()
            .flat_map(|p| &p.coefficients)
            .all(|x| x.is_finite())
    );
    // NaN input is an error naming the sample.
    let e = fit_curve(0.0, &[0.0, 1.0], &[1.0, f64::NAN], &fixed(0)).unwrap_err();
    assert!(matches!(e, FitError::NonFinite { index: 1, .. }));
    // Empty.
    assert!(matches!(
        fit_curve(0.0, &[], &[], &fixed(0)),
        Err(FitError::Empty { .. })
    ));

    // All-zero curve and a one-point curve, through the whole path to fit.json.
    for d in [
        rotational(&gammas(5.0), |_| 0.0),
        Distribution::new(
            vec![0.0],
            vec![0.0],
            vec![100.0],
            Symmetry::Rotational,
            LuminaireInfo::named("one"),
        )
        .unwrap(),
    ] {
        let (fitted, warnings) = fit_distribution(&d, &FitOptions::default(), None).unwrap();
        assert!(!warnings.is_empty(), "expected a warning");
        let text = to_json(&fitted, false);
        assert!(
            !text.contains("NaN") && !text.contains("\"condition\": null"),
            "{text}"
        );
        assert!(from_json(&text).is_ok());
        for g in [0.0, 45.0, 90.0, 180.0] {
            assert!(fitted.intensity_cd(10.0, g).is_finite());
        }
        let e = fit_distribution(&d, &fixed(3), None);
        if d.gamma_deg().len() == 1 {
            assert!(e.is_err());
        } else {
            assert_eq!(e.unwrap().0.intensity_cd(0.0, 30.0), 0.0);
        }
    }
}

/// An asymmetric distribution over C 0..180 (C0-C180 symmetry), smooth in gamma.
fn asymmetric() -> Distribution {
    let cs: Vec<f64> = (0..=12).map(|i| i as f64 * 15.0).collect();
    let g = gammas(2.5);
    let mut v = Vec::new();
    for &c in &cs {
        for &x in &g {
            let r = x.to_radians();
            let cr = c.to_radians();
            v.push(1000.0 * (1.0 + 0.5 * cr.cos()) * (0.55 + 0.45 * r.cos()).powi(3));
        }
    }
    Distribution::new(cs, g, v, Symmetry::C0C180, LuminaireInfo::named("asym")).unwrap()
}

#[test]
fn fitted_distribution_answers_like_the_measured_one() {
    let d = asymmetric();
    let (fitted, _) = fit_distribution(&d, &FitOptions::default(), None).unwrap();
    let peak = d.max_stored_cd();
    let mut worst: f64 = 0.0;
    for ci in 0..72 {
        let c = ci as f64 * 5.0 + 2.5;
        for gi in 0..=36 {
            let g = gi as f64 * 5.0;
            worst = worst.max((fitted.intensity_cd(c, g) - d.intensity_cd(c, g)).abs());
        }
    }
    println!(
        "fitted vs measured, worst |difference| {:.4}% of peak",
        100.0 * worst / peak
    );
    assert!(worst < 0.01 * peak);
    // Mirror symmetry is honoured exactly.
    assert_eq!(
        fitted.intensity_cd(100.0, 30.0),
        fitted.intensity_cd(260.0, 30.0)
    );
    let (fd, ff) = (fitted.flux_data_lm(), fitted.flux_fit_lm());
    println!("flux data {fd:.3} lm, fit {ff:.3} lm");
    assert!((ff - fd).abs() < 1e-3 * fd);
}

#[test]
fn flux_of_a_cosine_distribution_is_pi_i0() {
    // AC-02 (a): I = 1000 cos(gamma) for gamma <= 90: flux pi * 1000.
    let d = rotational(&gammas(5.0), |g| {
        if g < 90.0 {
            1000.0 * g.to_radians().cos()
        } else {
            0.0
        }
    });
    let (fitted, _) = fit_distribution(&d, &FitOptions::default(), None).unwrap();
    let exact = std::f64::consts::PI * 1000.0;
    println!(
        "cosine: data {} fit {} exact {exact}",
        fitted.flux_data_lm(),
        fitted.flux_fit_lm()
    );
    assert!((fitted.flux_fit_lm() - exact).abs() < 1e-6 * exact);
    // The table's linear interpolation loses a little (AC-02 (c) order): within 0.2%.
    assert!((fitted.flux_data_lm() - exact).abs() < 2e-3 * exact);
}

#[test]
fn fit_json_reads_back_bit_for_bit_and_is_deterministic() {
    let d = asymmetric();
    let (fitted, _) = fit_distribution(&d, &FitOptions::default(), None).unwrap();
    let text = to_json(&fitted, false);
    let back = from_json(&text).unwrap();
    for ci in 0..=36 {
        for gi in 0..=72 {
            let (c, g) = (ci as f64 * 10.0 + 0.3, gi as f64 * 2.5);
            assert_eq!(
                back.intensity_cd(c, g).to_bits(),
                fitted.intensity_cd(c, g).to_bits()
            );
        }
    }
    assert_eq!(to_json(&back, false), text);
    let (again, _) = fit_distribution(&d, &FitOptions::default(), None).unwrap();
    assert_eq!(to_json(&again, false), text);
    assert!(candela::fit::json::is_fit_json(&text));
    // Bad documents: errors, not panics.
    assert!(from_json("{").is_err());
    let broken = text.replacen("\"coefficients\": [", "\"coefficients\": [1.0, ", 1);
    assert!(from_json(&broken).is_err());
}

#[test]
fn planes_subset_and_unknown_plane() {
    let d = asymmetric();
    let (fitted, _) = fit_distribution(&d, &fixed(8), Some(&[0.0, 90.0])).unwrap();
    assert_eq!(fitted.planes().len(), 2);
    let e = fit_distribution(&d, &fixed(8), Some(&[7.0])).unwrap_err();
    assert!(e.to_string().contains("no stored C-plane at 7"), "{e}");
}

// ---- goniophotometer log -> Distribution ----

use candela::photometry::from_gonio::{
    GonioInput, GonioOptions, LogHeader, LogReading, from_gonio,
};

/// A log of `model` measured on `cs` x `gs`: distances alternate 5 m and 10 m, incidence
/// angles cycle 0, 15, 30 degrees, and the meter reads 1/1.02 of the truth.
fn log_of(model: &dyn IntensityModel, cs: &[f64], gs: &[f64]) -> GonioInput {
    let mut readings = Vec::new();
    let mut line = 10;
    for &c in cs {
        for &g in gs {
            let k = readings.len();
            let r = if k % 2 == 0 { 5.0 } else { 10.0 };
            let inc = [0.0, 15.0, 30.0][k % 3];
            let i = model.intensity_cd(c, g);
            readings.push(LogReading {
                c_deg: c,
                gamma_deg: g,
                lux: i * f64::cos(f64::to_radians(inc)) / (r * r) / 1.02,
                distance_m: Some(r),
                incidence_deg: Some(inc),
                line,
            });
            line += 1;
        }
    }
    GonioInput {
        header: LogHeader {
            name: "synthetic".into(),
            manufacturer: "test".into(),
            distance_m: Some(5.0),
            lamp_flux_lm: Some(5000.0),
            luminous_width_m: 0.1,
            luminous_length_m: 0.2,
            luminous_height_m: 0.0,
            meter_factor: Some(1.02),
            keywords: Vec::new(),
        },
        readings,
    }
}

struct Analytic(fn(f64, f64) -> f64, LuminaireInfo);
impl IntensityModel for Analytic {
    fn intensity_cd(&self, c: f64, g: f64) -> f64 {
        (self.0)(c, g)
    }
    fn info(&self) -> &LuminaireInfo {
        &self.1
    }
}

fn steps(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).round() as usize;
    (0..=n).map(|i| lo + i as f64 * step).collect()
}

fn check_log_round_trip(
    name: &str,
    f: fn(f64, f64) -> f64,
    cs: &[f64],
    expect: Symmetry,
    flux_exact: f64,
) {
    let model = Analytic(f, LuminaireInfo::named(name));
    let gs = steps(0.0, 180.0, 2.5);
    let log = log_of(&model, cs, &gs);
    let conv = from_gonio(&log, &GonioOptions::default()).unwrap();
    let d = &conv.distribution;
    assert_eq!(d.symmetry(), expect, "{name}");
    let mut worst: f64 = 0.0;
    for &c in cs {
        for &g in &gs {
            let want = f(c, g);
            let got = d.intensity_cd(c, g);
            worst = worst.max((got - want).abs() / want.max(1e-300));
            if want == 0.0 {
                assert!(got.abs() < 1e-9, "{name}: C{c} g{g}: {got}");
            }
        }
    }
    let flux_err = (conv.flux_lm - flux_exact) / flux_exact;
    println!(
        "{name}: symmetry {:?}, worst relative intensity error {worst:.2e}, flux {:.4} lm vs {flux_exact:.4} ({:+.4}%), LOR {:.4}",
        d.symmetry(),
        conv.flux_lm,
        100.0 * flux_err,
        conv.lor.unwrap()
    );
    assert!(worst < 1e-3, "{name}: intensities off by {worst}");
    assert!(flux_err.abs() < 1e-3, "{name}: flux off by {flux_err}");
    assert!((conv.lor.unwrap() - conv.flux_lm / 5000.0).abs() < 1e-12);
    assert!(conv.warnings.is_empty(), "{name}: {:?}", conv.warnings);
}

#[test]
fn log_of_isotropic_and_cosine_sources_reproduces_intensity_and_flux() {
    use std::f64::consts::PI;
    let circle = steps(0.0, 345.0, 15.0);
    check_log_round_trip(
        "isotropic",
        |_, _| 1000.0,
        &circle,
        Symmetry::Rotational,
        4.0 * PI * 1000.0,
    );
    check_log_round_trip(
        "cosine",
        |_, g| {
            if g < 90.0 {
                1000.0 * g.to_radians().cos()
            } else {
                0.0
            }
        },
        &circle,
        Symmetry::Rotational,
        PI * 1000.0,
    );
    // AC-02 (b): asymmetric in C, flux still pi * 1000.
    check_log_round_trip(
        "AC-02(b)",
        |c, g| {
            let (c, g) = (c.to_radians(), g.to_radians());
            if g < std::f64::consts::FRAC_PI_2 {
                1000.0 * g.cos() * (1.0 + 0.5 * c.cos() + 0.25 * c.sin())
            } else {
                0.0
            }
        },
        &circle,
        Symmetry::None,
        PI * 1000.0,
    );
    // Symmetric about both planes: detected as quadrant, stored 0..90.
    check_log_round_trip(
        "quadrant",
        |c, g| {
            let (c, g) = (c.to_radians(), g.to_radians());
            if g < std::f64::consts::FRAC_PI_2 {
                1000.0 * g.cos() * (1.0 + 0.5 * (2.0 * c).cos())
            } else {
                0.0
            }
        },
        &circle,
        Symmetry::Quadrant,
        PI * 1000.0,
    );
}

fn simple_log(values: &[(f64, f64, f64)]) -> GonioInput {
    GonioInput {
        header: LogHeader {
            name: "n".into(),
            distance_m: Some(10.0),
            ..LogHeader::default()
        },
        readings: values
            .iter()
            .enumerate()
            .map(|(k, &(c, g, lux))| LogReading {
                c_deg: c,
                gamma_deg: g,
                lux,
                distance_m: None,
                incidence_deg: None,
                line: k as u32 + 2,
            })
            .collect(),
    }
}

fn codes(c: &candela::photometry::from_gonio::GonioConversion) -> Vec<String> {
    c.warnings.iter().map(|w| w.code.clone()).collect()
}

#[test]
fn log_repeats_gaps_outliers_negative_lux_and_distance_rule() {
    // Repeats: two readings at gamma 10 are averaged, the spread reported.
    let log = simple_log(&[
        (0.0, 0.0, 10.0),
        (0.0, 10.0, 8.0),
        (0.0, 10.0, 9.0),
        (0.0, 20.0, 7.0),
    ]);
    let c = from_gonio(&log, &GonioOptions::default()).unwrap();
    assert_eq!(c.distribution.plane_cd(0), &[1000.0, 850.0, 700.0]);
    assert_eq!(c.repeats.len(), 1);
    assert_eq!(c.repeats[0].spread_cd, 100.0);
    assert_eq!(c.repeats[0].lines, vec![3, 4]);
    assert_eq!(codes(&c), vec!["repeated"]);

    // Encoder jitter within 0.01 degree is one angle.
    let log = simple_log(&[
        (0.0, 0.0, 10.0),
        (0.004, 10.003, 8.0),
        (359.997, 19.998, 7.0),
    ]);
    let c = from_gonio(&log, &GonioOptions::default()).unwrap();
    assert_eq!(c.distribution.c_deg(), &[0.0]);
    assert_eq!(c.distribution.gamma_deg().len(), 3);

    // A gap on one plane is filled along gamma and warned about.
    let mut v = Vec::new();
    for c in [0.0, 90.0, 180.0, 270.0] {
        for g in [0.0, 10.0, 20.0, 30.0] {
            if !(c == 90.0 && g == 20.0) {
                v.push((c, g, 10.0 - g / 10.0 + c / 90.0));
            }
        }
    }
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    assert_eq!(c.filled_points, 1);
    assert!(codes(&c).contains(&"gap".to_string()));
    assert!((c.distribution.intensity_cd(90.0, 20.0) - 900.0).abs() < 1e-9);
    // A plane missing its last angle is filled along C (cyclic).
    let v2: Vec<_> = v
        .iter()
        .copied()
        .filter(|p| !(p.0 == 0.0 && p.1 == 30.0))
        .collect();
    let c = from_gonio(&simple_log(&v2), &GonioOptions::default()).unwrap();
    // Neighbours C270 (10 - 3 + 3 = 10 lx) and C90 (8 lx): mean 9 lx = 900 cd.
    assert!((c.distribution.intensity_cd(0.0, 30.0) - 900.0).abs() < 1e-9);

    // An outlier (a digit slip) is flagged with its line; a narrow spot is not.
    let spot = gaussian_spot(6.0);
    let mut v: Vec<(f64, f64, f64)> = (0..=90)
        .map(|g| (0.0, g as f64, spot(g as f64) / 100.0 + 0.5))
        .collect();
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    assert!(
        !codes(&c).contains(&"outlier".to_string()),
        "{:?}",
        c.warnings
    );
    v[40].2 *= 10.0;
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    let w: Vec<_> = c.warnings.iter().filter(|w| w.code == "outlier").collect();
    assert_eq!(w.len(), 1, "{:?}", c.warnings);
    assert_eq!(w[0].pos.unwrap().line, 42);

    // Negative lux: used as 0, warned.
    let c = from_gonio(
        &simple_log(&[(0.0, 0.0, 5.0), (0.0, 90.0, -0.01)]),
        &GonioOptions::default(),
    )
    .unwrap();
    assert_eq!(c.distribution.plane_cd(0), &[500.0, 0.0]);
    let w = c
        .warnings
        .iter()
        .find(|w| w.code == "negative-lux")
        .unwrap();
    assert!(w.message.contains("used as 0"), "{}", w.message);
    // the log reader's own warning about the same readings says the same
    let text = "c_deg,gamma_deg,lux,distance_m\n0,0,5,10\n0,90,-0.01,10\n";
    let p = candela::formats::gonio::parse(text.as_bytes()).unwrap();
    let w = p
        .warnings
        .iter()
        .find(|w| w.code == "negative-lux")
        .unwrap();
    assert!(w.message.contains("used as 0"), "{}", w.message);

    // Distance rule: 10 m from a 2.5 m long luminaire.
    let mut log = simple_log(&[(0.0, 0.0, 5.0), (0.0, 90.0, 1.0)]);
    log.header.luminous_length_m = 2.5;
    let c = from_gonio(&log, &GonioOptions::default()).unwrap();
    let w = c
        .warnings
        .iter()
        .find(|w| w.code == "short-distance")
        .expect("distance warning");
    assert!(w.message.contains("12.5 m"), "{}", w.message);
}

#[test]
fn log_errors_name_the_line() {
    use candela::photometry::from_gonio::GonioError;
    let opt = GonioOptions::default();
    assert_eq!(from_gonio(&simple_log(&[]), &opt), Err(GonioError::Empty));
    let mut log = simple_log(&[(0.0, 0.0, 5.0), (0.0, 10.0, 5.0)]);
    log.header.distance_m = None;
    let e = from_gonio(&log, &opt).unwrap_err();
    assert!(e.to_string().starts_with("line 2: no distance"), "{e}");
    let mut log = simple_log(&[(0.0, 0.0, 5.0), (0.0, 10.0, 5.0)]);
    log.readings[1].incidence_deg = Some(90.0);
    assert!(
        from_gonio(&log, &opt)
            .unwrap_err()
            .to_string()
            .starts_with("line 3: incidence_deg 90")
    );
    let log = simple_log(&[(0.0, 200.0, 5.0)]);
    assert!(
        from_gonio(&log, &opt)
            .unwrap_err()
            .to_string()
            .contains("outside [0, 180]")
    );
    let log = simple_log(&[(0.0, 0.0, f64::NAN)]);
    assert!(
        from_gonio(&log, &opt)
            .unwrap_err()
            .to_string()
            .contains("not a finite number")
    );
    // Forced quadrant symmetry needs C0 and C90 (or mirror images).
    let log = simple_log(&[(0.0, 0.0, 5.0), (45.0, 0.0, 5.0)]);
    let forced = GonioOptions {
        symmetry: Some(Symmetry::Quadrant),
        ..GonioOptions::default()
    };
    let e = from_gonio(&log, &forced).unwrap_err();
    // the user-facing name, not the Rust variant
    assert!(
        e.to_string()
            .contains("symmetry quadrant needs planes C0 and C90"),
        "{e}"
    );
    // One reading: a one-point distribution, no NaN.
    let c = from_gonio(&simple_log(&[(0.0, 0.0, 5.0)]), &opt).unwrap();
    assert_eq!(c.flux_lm, 0.0);
}

#[test]
fn forced_symmetry_averages_mirror_planes() {
    // C90 measured as 270 only; forced C0-C180 maps 270 onto 90 and averages 0..180 pairs.
    let v = [
        (0.0, 0.0, 10.0),
        (0.0, 90.0, 2.0),
        (180.0, 0.0, 12.0),
        (180.0, 90.0, 4.0),
        (270.0, 0.0, 11.0),
        (270.0, 90.0, 3.0),
        (300.0, 0.0, 9.0),
        (300.0, 90.0, 1.0),
        (60.0, 0.0, 11.0),
        (60.0, 90.0, 3.0),
    ];
    let forced = GonioOptions {
        symmetry: Some(Symmetry::C0C180),
        ..GonioOptions::default()
    };
    let c = from_gonio(&simple_log(&v), &forced).unwrap();
    let d = &c.distribution;
    assert_eq!(d.c_deg(), &[0.0, 60.0, 90.0, 180.0]);
    assert_eq!(d.plane_cd(1), &[1000.0, 200.0]); // mean of C60 and C300
    assert_eq!(c.symmetry_deviation_cd, 200.0);
    // Detection: the same data disagrees by 20% between mirrors, so no symmetry.
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    assert_eq!(c.distribution.symmetry(), Symmetry::None);
    // Planes only on 0..90: quadrant, with a warning that it is assumed.
    let v = [(0.0, 0.0, 10.0), (45.0, 0.0, 8.0), (90.0, 0.0, 6.0)];
    let c = from_gonio(&simple_log(&v), &GonioOptions::default()).unwrap();
    assert_eq!(c.distribution.symmetry(), Symmetry::Quadrant);
    let w = c
        .warnings
        .iter()
        .find(|w| w.code == "symmetry-assumed")
        .unwrap();
    assert!(
        w.message.contains("symmetry quadrant is assumed"),
        "{}",
        w.message
    );
}

// ---- candela fit (CLI) ----

fn write_dump(dir: &std::path::Path, name: &str, d: &Distribution) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, candela::photometry::dump::to_json(d)).unwrap();
    p
}

#[test]
fn cli_fit_writes_json_report_and_depfile_deterministically() {
    let dir = crate::util::test_dir("fit-cli");
    write_dump(&dir, "asym.json", &asymmetric());
    let out = crate::util::candela_in(
        &dir,
        &[
            "fit",
            "asym.json",
            "-o",
            "fit.json",
            "--report",
            "fit.csv",
            "--degree",
            "10",
            "--depfile",
            "fit.d",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    println!("{stdout}");
    assert!(stdout.contains("13 plane(s) fitted"), "{stdout}");
    assert!(stdout.contains("flux: data"));
    let first = std::fs::read(dir.join("fit.json")).unwrap();
    let back = from_json(std::str::from_utf8(&first).unwrap()).unwrap();
    assert!(back.planes().iter().all(|p| p.degree == 10));
    let csv = std::fs::read_to_string(dir.join("fit.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "degree,rms_cd,max_cd,condition,seconds");
    assert_eq!(lines.len(), 11);
    // Error falls with degree on this smooth curve.
    let rms: Vec<f64> = lines[1..]
        .iter()
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert!(rms[9] < rms[0] / 100.0, "{rms:?}");
    let dep = std::fs::read_to_string(dir.join("fit.d")).unwrap();
    assert!(
        dep.starts_with("fit.json fit.csv: \\\n  asym.json"),
        "{dep}"
    );
    // Same input, same bytes.
    let again = crate::util::candela_in(
        &dir,
        &["fit", "asym.json", "-o", "fit2.json", "--degree", "10"],
    );
    assert!(again.status.success());
    assert_eq!(std::fs::read(dir.join("fit2.json")).unwrap(), first);
}

#[test]
fn cli_fit_bad_arguments_and_inputs() {
    let dir = crate::util::test_dir("fit-cli-bad");
    write_dump(&dir, "asym.json", &asymmetric());
    let out = crate::util::candela_in(&dir, &["fit", "asym.json", "--degree", "many"]);
    assert_eq!(out.status.code(), Some(2));
    let out = crate::util::candela_in(&dir, &["fit", "asym.json", "--planes", "7"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no stored C-plane at 7"));
    let out = crate::util::candela_in(&dir, &["fit", "missing.json", "-o", "x.json"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(!dir.join("x.json").exists());
    // Too high a degree for a 3-angle file: exit 1, nothing written.
    let d = Distribution::new(
        vec![0.0],
        vec![0.0, 45.0, 90.0],
        vec![3.0, 2.0, 1.0],
        Symmetry::Rotational,
        LuminaireInfo::named("s"),
    )
    .unwrap();
    write_dump(&dir, "small.json", &d);
    let out = crate::util::candela_in(
        &dir,
        &["fit", "small.json", "--degree", "5", "-o", "s.json"],
    );
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(
            "small.json: error: plane C0: 3 distinct gamma angle(s) cannot determine a degree-5"
        ),
        "{err}"
    );
    assert!(!dir.join("s.json").exists());
}

#[test]
fn fit_sampled_on_the_original_grid_is_a_distribution() {
    let d = asymmetric();
    let (fitted, _) = fit_distribution(&d, &FitOptions::default(), None).unwrap();
    let back = fitted.to_distribution();
    assert_eq!(back.c_deg(), d.c_deg());
    assert_eq!(back.gamma_deg(), d.gamma_deg());
    assert_eq!(back.symmetry(), d.symmetry());
    for (a, b) in back.intensities_cd().iter().zip(d.intensities_cd()) {
        assert!((a - b).abs() < 1e-3 * d.max_stored_cd(), "{a} vs {b}");
    }
    // Any stage can take either model through the one trait.
    let models: [&dyn IntensityModel; 2] = [&d, &fitted];
    let v: Vec<f64> = models.iter().map(|m| m.intensity_cd(33.0, 41.0)).collect();
    assert!((v[0] - v[1]).abs() < 1e-3 * v[0], "{v:?}");
}

// ---- corpus files: fits, and log -> IES -> info ----

fn corpus(name: &str) -> Distribution {
    let p = crate::util::fixture(&format!("corpus/{name}"));
    candela::cli::load::load(&p).unwrap().distribution
}

/// A corpus file measured on a simulated goniophotometer at 5 m and 10 m with incidence
/// angles, written as a CSV log, converted to IES by the CLI, and read by `info`.
#[test]
fn log_of_corpus_files_through_ies_and_info_reproduces_them() {
    use candela::formats::gonio::{GonioLog, Reading, write};
    for name in [
        "ies/cu-calc__6_indoor_asym360.IES",
        "ies/cu-calc__5_ITL_indoor_quadrant.IES",
        "ldt/eulumdat-luminance__sample_02_isym2.ldt",
    ] {
        let d = corpus(name);
        let peak = d.max_stored_cd();
        let full: Vec<f64> = d
            .expanded_planes()
            .iter()
            .map(|p| p.0)
            .filter(|c| *c < 360.0)
            .collect();
        let mut readings = Vec::new();
        for &c in &full {
            for &g in d.gamma_deg() {
                let k = readings.len();
                let r = if k % 2 == 0 { 5.0 } else { 10.0 };
                let inc = [0.0, 10.0, 25.0][k % 3];
                readings.push(Reading {
                    c_deg: c,
                    gamma_deg: g,
                    lux: d.intensity_cd(c, g) * f64::to_radians(inc).cos() / (r * r),
                    distance_m: Some(r),
                    incidence_deg: Some(inc),
                    timestamp: None,
                    line: 0,
                });
            }
        }
        let log = GonioLog {
            name: Some(d.luminaire().name.clone()),
            lamp_flux_lm: d.luminaire().lamp_flux_lm,
            readings,
            ..GonioLog::default()
        };
        let dir = crate::util::test_dir(&format!("fit-log-{}", name.replace('/', "_")));
        std::fs::write(dir.join("log.csv"), write(&log)).unwrap();
        let out = crate::util::candela_in(&dir, &["convert", "log.csv", "-o", "out.ies"]);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let back = candela::cli::load::load(&dir.join("out.ies"))
            .unwrap()
            .distribution;
        let mut worst: f64 = 0.0;
        for &c in &full {
            for &g in d.gamma_deg() {
                let (a, b) = (d.intensity_cd(c, g), back.intensity_cd(c, g));
                worst = worst.max((a - b).abs() / a.max(0.01 * peak));
            }
        }
        let info = crate::util::candela_in(&dir, &["info", "out.ies", "--json"]);
        assert!(info.status.success());
        let v: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
        let flux_back = v["flux_lm"].as_f64().unwrap();
        let flux = candela::photometry::flux::luminous_flux_lm(&d);
        let flux_err = (flux_back - flux) / flux;
        println!(
            "{name}: symmetry {:?} -> {:?}, worst intensity error {:.4}%, flux {flux:.2} -> {flux_back:.2} lm ({:+.4}%)",
            d.symmetry(),
            back.symmetry(),
            100.0 * worst,
            100.0 * flux_err
        );
        assert!(worst < 1e-3, "{name}: {worst}");
        assert!(flux_err.abs() < 1e-3, "{name}: {flux_err}");
    }
}

#[test]
fn cli_fit_on_corpus_files_and_fit_json_as_input() {
    let dir = crate::util::test_dir("fit-corpus");
    let src = crate::util::fixture("corpus/ies/cu-calc__5_ITL_indoor_quadrant.IES");
    let out = crate::util::candela_in(
        &dir,
        &[
            "fit",
            src.to_str().unwrap(),
            "-o",
            "fit.json",
            "--report",
            "fit.csv",
            "--degree",
            "12",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    println!("{}", String::from_utf8_lossy(&out.stdout));
    // fit.json loads wherever a photometric file does.
    let info = crate::util::candela_in(&dir, &["info", "fit.json", "--json"]);
    assert!(
        info.status.success(),
        "{}",
        String::from_utf8_lossy(&info.stderr)
    );
    let conv = crate::util::candela_in(&dir, &["convert", "fit.json", "-o", "fit.ies"]);
    assert!(
        conv.status.success(),
        "{}",
        String::from_utf8_lossy(&conv.stderr)
    );
    let d = corpus("ies/cu-calc__5_ITL_indoor_quadrant.IES");
    let back = candela::cli::load::load(&dir.join("fit.ies"))
        .unwrap()
        .distribution;
    assert_eq!(back.c_deg(), d.c_deg());
    assert_eq!(back.gamma_deg(), d.gamma_deg());
    let text = std::fs::read_to_string(dir.join("fit.json")).unwrap();
    let f = from_json(&text).unwrap();
    let worst = f.planes().iter().map(|p| p.max_cd).fold(0.0, f64::max);
    for (a, b) in back.intensities_cd().iter().zip(d.intensities_cd()) {
        assert!(
            (a - b).abs() <= worst + 0.01 * d.max_stored_cd(),
            "{a} vs {b}"
        );
    }
}

/// Every corpus file that loads fits under `auto` without NaN, reads back from fit.json,
/// stays within a few % of its peak (real curves have kinks and cut-offs), and has a flux
/// within 1% of the data's.
#[test]
fn auto_fits_every_corpus_file() {
    let mut rows = Vec::new();
    for sub in ["ies", "ldt"] {
        let mut paths: Vec<_> = std::fs::read_dir(crate::util::fixture(&format!("corpus/{sub}")))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        paths.sort();
        for p in paths {
            let Ok(l) = candela::cli::load::load(&p) else {
                continue;
            };
            let d = l.distribution;
            let (fitted, _) = fit_distribution(&d, &FitOptions::default(), None).unwrap();
            let text = to_json(&fitted, false);
            assert!(!text.contains("NaN"));
            let back = from_json(&text).unwrap();
            assert_eq!(to_json(&back, false), text);
            let peak = d.max_stored_cd().max(1e-300);
            let max_pct =
                fitted.planes().iter().map(|p| p.max_cd).fold(0.0, f64::max) * 100.0 / peak;
            let rms_pct =
                fitted.planes().iter().map(|p| p.rms_cd).fold(0.0, f64::max) * 100.0 / peak;
            let deg = fitted.planes().iter().map(|p| p.degree).max().unwrap_or(0);
            let cond = fitted
                .planes()
                .iter()
                .map(|p| p.condition)
                .fold(0.0, f64::max);
            let flux_pct = 100.0 * (fitted.flux_fit_lm() - fitted.flux_data_lm())
                / fitted.flux_data_lm().max(1e-300);
            rows.push((
                max_pct,
                rms_pct,
                deg,
                cond,
                flux_pct,
                p.file_name().unwrap().to_string_lossy().to_string(),
            ));
        }
    }
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    println!("max_%   rms_%  degree  cond   flux_%  file");
    for r in &rows {
        println!(
            "{:6.3} {:6.3} {:6} {:7.1} {:+7.3}  {}",
            r.0, r.1, r.2, r.3, r.4, r.5
        );
    }
    assert!(rows.len() >= 60, "only {} corpus files loaded", rows.len());
    let median = rows[rows.len() / 2].1;
    assert!(median < 1.0, "median worst-plane rms {median}%");
    assert!(rows.iter().all(|r| r.3 < 1e3), "condition number above 1e3");
    // Measured against the data's own sample values and its interpolated flux.
    assert!(
        rows.iter().all(|r| r.0 < 10.0),
        "a fit misses a sample by 10% of the peak"
    );
    // Both fluxes by the same quadrature (src/fit/flux.rs), so a difference is the fit
    // leaving the data between samples; swinging runs fall back to straight pieces.
    let off: Vec<_> = rows.iter().filter(|r| r.4.abs() >= 1.0).collect();
    assert!(
        off.is_empty(),
        "fit flux 1% or more off the data's: {off:?}"
    );
}

/// A log and a fit.json work wherever a photometric file does: info, plot, convert.
#[test]
fn cli_logs_and_fit_json_in_info_plot_convert() {
    let dir = crate::util::test_dir("fit-cli-anywhere");
    let log = crate::util::fixture("gonio/cosine_1000cd.csv");
    let log = log.to_str().unwrap();
    let info = crate::util::candela_in(&dir, &["info", log, "--json"]);
    assert!(
        info.status.success(),
        "{}",
        String::from_utf8_lossy(&info.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
    println!("{}", serde_json::to_string(&v).unwrap());
    assert_eq!(v["symmetry"].as_str(), Some("rotational"), "{v}");
    let conv = crate::util::candela_in(&dir, &["convert", log, "-o", "log.ies"]);
    assert!(
        conv.status.success(),
        "{}",
        String::from_utf8_lossy(&conv.stderr)
    );
    let d = candela::cli::load::load(&dir.join("log.ies"))
        .unwrap()
        .distribution;
    for &g in d.gamma_deg() {
        let want = if g < 90.0 {
            1000.0 * g.to_radians().cos()
        } else {
            0.0
        };
        assert!(
            (d.intensity_cd(0.0, g) - want).abs() < 1e-3 * 1000.0,
            "gamma {g}"
        );
    }
    let fit = crate::util::candela_in(&dir, &["fit", log, "-o", "fit.json"]);
    assert!(
        fit.status.success(),
        "{}",
        String::from_utf8_lossy(&fit.stderr)
    );
    for input in [log, "fit.json"] {
        let plot = crate::util::candela_in(&dir, &["plot", input, "-o", "p.svg"]);
        assert!(
            plot.status.success(),
            "{input}: {}",
            String::from_utf8_lossy(&plot.stderr)
        );
        assert!(
            std::fs::read_to_string(dir.join("p.svg"))
                .unwrap()
                .contains("<svg")
        );
    }
    // A bad log fails with its line.
    std::fs::write(
        dir.join("bad.csv"),
        "# distance_m: 5\nc_deg,gamma_deg,lux\n0,0,1\n0,10,1,5\n",
    )
    .unwrap();
    let out = crate::util::candela_in(&dir, &["info", "bad.csv"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("bad.csv:4:"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A log of I(c, g) on planes 0, 30, ... 330 and gamma 0, 10, ... 90, at 5 m.
fn write_log(path: &std::path::Path, f: impl Fn(f64, f64) -> f64) {
    let mut s = String::from("# name: symmetry test\n# distance_m: 5\nc_deg,gamma_deg,lux\n");
    for c in (0..12).map(|i| i as f64 * 30.0) {
        for g in (0..10).map(|i| i as f64 * 10.0) {
            s.push_str(&format!("{c},{g},{:.9}\n", f(c, g) / 25.0));
        }
    }
    std::fs::write(path, s).unwrap();
}

/// `convert --symmetry`: forced `none` keeps every plane of a rotational log; forced
/// `quadrant` averages C, 180 - C, 180 + C, 360 - C of an asymmetric one; a forced
/// symmetry on a non-log input is a usage error.
#[test]
fn cli_convert_forced_symmetry_of_a_log() {
    let dir = crate::util::test_dir("fit-cli-symmetry");
    let cosg = |g: f64| g.to_radians().cos();
    write_log(&dir.join("rot.csv"), |_, g| 1000.0 * cosg(g));
    let cc = |c: f64, k: f64| (k * c).to_radians().cos();
    write_log(&dir.join("asym.csv"), |c, g| {
        1000.0
            * (1.0 + 0.5 * cc(c, 1.0) + 0.3 * (c.to_radians().sin()) + 0.2 * cc(c, 2.0))
            * cosg(g)
    });
    let run = |args: &[&str]| {
        let out = crate::util::candela_in(&dir, args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        candela::cli::load::load(&dir.join(args[3]))
            .unwrap()
            .distribution
    };
    let auto = run(&["convert", "rot.csv", "-o", "rot_auto.json"]);
    assert_eq!(auto.symmetry(), Symmetry::Rotational);
    assert_eq!(auto.c_deg().len(), 1);
    let none = run(&[
        "convert",
        "rot.csv",
        "-o",
        "rot_none.json",
        "--symmetry",
        "none",
    ]);
    assert_eq!(none.symmetry(), Symmetry::None);
    assert_eq!(none.c_deg().len(), 12);
    for &c in none.c_deg() {
        assert!((none.intensity_cd(c, 60.0) - 500.0).abs() < 1e-5, "C{c}");
    }
    // Detected: cos c breaks the C90-C270 mirror and sin c the C0-C180 one, so none;
    // forced quadrant keeps the part all four mirrors share, 1000 (1 + 0.2 cos 2c) cos g,
    // on planes 0..90.
    let auto = run(&["convert", "asym.csv", "-o", "asym_auto.json"]);
    assert_eq!(auto.symmetry(), Symmetry::None);
    let q = run(&[
        "convert",
        "asym.csv",
        "-o",
        "asym_q.json",
        "--symmetry",
        "quadrant",
    ]);
    assert_eq!(q.symmetry(), Symmetry::Quadrant);
    assert_eq!(q.c_deg(), &[0.0, 30.0, 60.0, 90.0]);
    for &c in q.c_deg() {
        for g in [0.0, 40.0, 80.0] {
            let want = 1000.0 * (1.0 + 0.2 * cc(c, 2.0)) * cosg(g);
            let got = q.intensity_cd(c, g);
            assert!((got - want).abs() < 1e-5, "C{c} g{g}: {got} vs {want}");
            // and the mirrors read the same
            assert!((q.intensity_cd(180.0 + c, g) - got).abs() < 1e-9);
        }
    }
    // Not a log: a forced symmetry is a usage error, auto is accepted.
    let ies = crate::util::fixture("corpus/ies/cu-calc__5_ITL_indoor_quadrant.IES");
    let ies = ies.to_str().unwrap();
    let out = crate::util::candela_in(
        &dir,
        &["convert", ies, "-o", "x.json", "--symmetry", "none"],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--symmetry applies only"));
    assert!(!dir.join("x.json").exists());
    let out = crate::util::candela_in(
        &dir,
        &["convert", ies, "-o", "x.json", "--symmetry", "auto"],
    );
    assert!(out.status.success());
    // plot takes it too
    let out = crate::util::candela_in(
        &dir,
        &["plot", "asym.csv", "-o", "q.svg", "--symmetry", "quadrant"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
