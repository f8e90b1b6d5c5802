//! Corpus-level tests: every real file through the readers, the physics and the writers.

use std::path::{Path, PathBuf};

use candela::formats::ies::{self, WriteVersion};
use candela::formats::ldt;
use candela::photometry::flux::luminous_flux_lm;
use candela::photometry::{Distribution, IntensityModel, dump, from_ies, from_ldt, to_ies, to_ldt};

use crate::util::{candela, root};

fn corpus_files() -> Vec<PathBuf> {
    let mut v = Vec::new();
    for sub in ["ies", "ldt"] {
        let dir = root().join("fixtures/corpus").join(sub);
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            v.push(p.strip_prefix(root()).unwrap().to_path_buf());
        }
    }
    v.sort();
    v
}

fn is_ies(p: &Path) -> bool {
    p.extension()
        .unwrap()
        .to_str()
        .unwrap()
        .eq_ignore_ascii_case("ies")
}

fn read(p: &Path) -> Distribution {
    let bytes = std::fs::read(root().join(p)).unwrap();
    if is_ies(p) {
        let f = ies::parse(&bytes).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        from_ies(&f.value)
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
            .0
    } else {
        let f = ldt::parse(&bytes).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        from_ldt(&f.value)
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
            .0
    }
}

fn via_ldt(d: &Distribution) -> Distribution {
    let text = ldt::write(&to_ldt(d).0);
    let f = ldt::parse(text.as_bytes()).unwrap_or_else(|e| panic!("written LDT: {e}\n{text}"));
    from_ldt(&f.value).unwrap().0
}

fn via_ies(d: &Distribution, v: WriteVersion) -> Distribution {
    let text = ies::write(&to_ies(d, v).0, v);
    let f = ies::parse(text.as_bytes()).unwrap_or_else(|e| panic!("written IES: {e}\n{text}"));
    from_ies(&f.value).unwrap().0
}

fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

/// Worst relative difference at the stored nodes of `a` (values below 1e-3 of the peak
/// compared absolutely against the peak).
fn worst_node_diff(a: &Distribution, b: &Distribution) -> f64 {
    let peak = a.max_stored_cd().max(1e-300);
    let mut worst: f64 = 0.0;
    for (i, &c) in a.c_deg().iter().enumerate() {
        if c == 360.0 && a.c_deg().len() > 1 {
            // EULUMDAT stores C0 only; a C360 row that differs from C0 cannot survive.
            continue;
        }
        for (j, &g) in a.gamma_deg().iter().enumerate() {
            let x = a.plane_cd(i)[j];
            let y = b.intensity_cd(c, g);
            let d = (x - y).abs() / x.abs().max(1e-3 * peak);
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn every_corpus_file_matches_its_info_golden() {
    let bless = std::env::var_os("CANDELA_BLESS").is_some();
    let dir = root().join("tests/golden/info");
    std::fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    let files = corpus_files();
    assert_eq!(files.len(), 84);
    for p in &files {
        let arg = p.to_str().unwrap();
        let o = candela(&["info", "--json", "--quiet", arg]);
        assert!(
            o.status.success(),
            "{arg}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let golden = dir.join(format!("{}.json", p.file_name().unwrap().to_str().unwrap()));
        if bless {
            std::fs::write(&golden, &o.stdout).unwrap();
        } else if std::fs::read(&golden).ok().as_deref() != Some(&o.stdout[..]) {
            failures.push(arg.to_string());
        }
    }
    assert!(
        failures.is_empty(),
        "info --json differs from tests/golden/info for {} file(s), first {:?}; rerun with \
         CANDELA_BLESS=1 if the change is intended",
        failures.len(),
        &failures[..failures.len().min(3)]
    );
}

#[test]
fn rab_files_agree_with_photometric_toolbox_within_half_a_percent() {
    // SOURCES.md: Photometric Toolbox totals for cu-calc__1 ... __8.
    let refs = [
        ("cu-calc__1_RAB_roadway_quadrant.IES", 9217.18),
        ("cu-calc__2_RAB_roadway_bilateral.IES", 5834.2),
        ("cu-calc__3_Deliver_indoor_asym360.IES", 13359.57),
        ("cu-calc__4_RAB_indoor_bilateral_latin1.IES", 5821.76),
        ("cu-calc__5_ITL_indoor_quadrant.IES", 753.8),
        ("cu-calc__6_indoor_asym360.IES", 9230.16),
        ("cu-calc__7_ITL_axial.IES", 531.98),
        ("cu-calc__8_RAB_wall_bilateral.IES", 828.32),
    ];
    for (name, want) in refs {
        let d = read(&Path::new("fixtures/corpus/ies").join(name));
        let got = luminous_flux_lm(&d);
        println!(
            "{name}: {got:.2} lm (Photometric Toolbox {want}), {:+.4} %",
            100.0 * (got - want) / want
        );
        assert!(rel(got, want) < 0.005, "{name}: {got} vs {want}");
    }
}

#[test]
fn every_corpus_file_survives_ies_ldt_and_json_round_trips() {
    let mut failures = Vec::new();
    for p in corpus_files() {
        let d0 = read(&p);
        let f0 = luminous_flux_lm(&d0);
        // JSON: exact.
        let j = dump::to_json(&d0);
        assert_eq!(dump::from_json(&j).unwrap(), d0, "{}", p.display());
        let (d1, d2) = if is_ies(&p) {
            // IES -> LDT -> IES
            let d1 = via_ldt(&d0);
            (d1.clone(), via_ies(&d1, WriteVersion::Lm63_2002))
        } else {
            // LDT -> IES -> LDT
            let d1 = via_ies(&d0, WriteVersion::Lm63_2002);
            (d1.clone(), via_ldt(&d1))
        };
        // The writers print every value with the shortest decimal that reads back to the
        // same f64, so the only loss is the arithmetic of the unit changes (cd <-> cd/klm):
        // measured worst 5e-16 relative at the nodes, flux 5e-16 (issue: 0.01 %).
        for (step, d) in [("one way", &d1), ("and back", &d2)] {
            let w = worst_node_diff(&d0, d);
            let fr = rel(luminous_flux_lm(d), f0);
            if w >= 1e-9 || fr >= 1e-9 || d.symmetry() != d0.symmetry() {
                failures.push(format!(
                    "{} {step}: intensities {w:e}, flux {fr:e}, symmetry {:?} -> {:?}",
                    p.display(),
                    d0.symmetry(),
                    d.symmetry()
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Intensities of two distributions at many (C, gamma): worst relative difference against
/// the peak of `a`, with `b` looked up at C + `rotate_deg`.
fn pair_diff(a: &Distribution, b: &Distribution, rotate_deg: f64) -> f64 {
    let peak = a.max_stored_cd();
    let mut worst: f64 = 0.0;
    for c in (0..360).step_by(5) {
        for g in (0..=180).step_by(5) {
            let (c, g) = (c as f64, g as f64);
            let d = (a.intensity_cd(c, g) - b.intensity_cd(c + rotate_deg, g)).abs() / peak;
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn corpus_pairs_hold_the_same_luminaire_at_the_same_angles() {
    let ies_dir = Path::new("fixtures/corpus/ies");
    let ldt_dir = Path::new("fixtures/corpus/ldt");
    for stem in [
        "luxpy__Testlamp_Isym1_007cfb11",
        "luxpy__Testlamp_Isym2_symmetryOverC0C180axis",
        "luxpy__Testlamp_Isym2_theta180_erco_33499000",
        "luxpy__Testlamp_Isym3_symmetryOverC90C270axis",
        "luxpy__Testlamp_Isym4_43cef5d7",
    ] {
        let ies_name = std::fs::read_dir(root().join(ies_dir))
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .find(|n| n.to_lowercase() == format!("{}.ies", stem.to_lowercase()))
            .unwrap();
        let a = read(&ies_dir.join(ies_name));
        let b = read(&ldt_dir.join(format!("{stem}.ldt")));
        let same = pair_diff(&a, &b, 0.0);
        println!("{stem}: .ies vs .ldt differ by at most {same:e} of the peak");
        assert!(same < 2e-3, "{stem}: {same}");
        assert!(
            pair_diff(&a, &b, 90.0) > 10.0 * same.max(1e-4)
                || a.symmetry() == candela::photometry::Symmetry::Rotational
        );
    }
    // The _rot files are the same data turned by 90 degrees: I_rot(C) = I(C + 90).
    for stem in [
        "luxpy__Testlamp_Isym2_symmetryOverC0C180axis",
        "luxpy__Testlamp_Isym3_symmetryOverC90C270axis",
    ] {
        let a = read(&ies_dir.join(format!("{stem}.ies")));
        let r = read(&ies_dir.join(format!("{stem}_rot.IES")));
        let d = pair_diff(&r, &a, 90.0);
        assert!(d < 1e-9, "{stem}_rot: {d}");
    }
    // MAXWELL-8-T4 exported in "CIE" and "IESNA" orientation: a 90 degree rotation.
    let cie = read(&ies_dir.join("eulumdat-rs__MAXWELL-8-T4_MEASURED_CIE.IES"));
    let iesna = read(&ies_dir.join("eulumdat-rs__MAXWELL-8-T4_MEASURED_IESNA.ies"));
    assert!(pair_diff(&iesna, &cie, 90.0) < 1e-9);
    assert!(pair_diff(&iesna, &cie, 0.0) > 0.1);
    assert!(pair_diff(&iesna, &cie, -90.0) > 0.1);
}

/// Flux of a type B table integrated in its own grid: the bilinear (H, V) interpolant with
/// the type B solid-angle element cos H dH dV, by a 4 x 4 midpoint rule per cell.
fn type_b_native_flux(f: &ies::IesFile) -> f64 {
    let (h, v) = (&f.horizontal_angles_deg, &f.vertical_angles_deg);
    let k = f.multiplier * f.ballast_factor;
    let n = 4;
    let mut tot = 0.0;
    for a in 0..h.len() - 1 {
        for b in 0..v.len() - 1 {
            let (dh, dv) = (
                (h[a + 1] - h[a]).to_radians(),
                (v[b + 1] - v[b]).to_radians(),
            );
            for p in 0..n {
                for q in 0..n {
                    let (s, t) = ((p as f64 + 0.5) / n as f64, (q as f64 + 0.5) / n as f64);
                    let c = &f.candela;
                    let i = (1.0 - s) * ((1.0 - t) * c[a][b] + t * c[a][b + 1])
                        + s * ((1.0 - t) * c[a + 1][b] + t * c[a + 1][b + 1]);
                    let hh = h[a] + (h[a + 1] - h[a]) * s;
                    tot += k * i * hh.to_radians().cos() * dh * dv / (n * n) as f64;
                }
            }
        }
    }
    if h[0] == 0.0 { 2.0 * tot } else { tot }
}

#[test]
fn type_b_corpus_files_keep_their_flux_through_the_c_resampling() {
    for name in [
        "cu-calc__flood_2.1_typeB.IES",
        "cu-calc__flood_2.2_typeB.ies",
    ] {
        let p = Path::new("fixtures/corpus/ies").join(name);
        let f = ies::parse(&std::fs::read(root().join(&p)).unwrap())
            .unwrap()
            .value;
        let native = type_b_native_flux(&f);
        let c = luminous_flux_lm(&read(&p));
        println!("{name}: type B grid {native:.1} lm, resampled C grid {c:.1} lm");
        assert!(rel(c, native) < 5e-4, "{name}: {c} vs {native}");
    }
}
