//! candela plot: bytes, depfiles, a fit JSON overlaid.

use super::*;

#[test]
fn cli_plot_writes_the_same_bytes_and_a_depfile() {
    let dir = crate::util::test_dir("plot_cli");
    let d = asymmetric();
    let input = dir.join("lum.json");
    std::fs::write(&input, candela::photometry::dump::to_json(&d)).unwrap();
    for kind in ["polar", "cartesian"] {
        let out = format!("{kind}.svg");
        let args = [
            "plot",
            "lum.json",
            "-o",
            &out,
            "--kind",
            kind,
            "--depfile",
            "p.d",
        ];
        let run = crate::util::candela_in(&dir, &args);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let first = std::fs::read(dir.join(&out)).unwrap();
        well_formed(std::str::from_utf8(&first).unwrap());
        let run = crate::util::candela_in(&dir, &args);
        assert!(run.status.success());
        assert_eq!(first, std::fs::read(dir.join(&out)).unwrap());
        let dep = std::fs::read_to_string(dir.join("p.d")).unwrap();
        assert!(
            dep.starts_with(&format!("{out}: \\\n  lum.json\n")),
            "{dep}"
        );
    }
    // Absolute photometry has no cd/klm: a clear error, exit 1, nothing written.
    let run = crate::util::candela_in(
        &dir,
        &["plot", "lum.json", "-o", "x.svg", "--unit", "cd/klm"],
    );
    assert_eq!(run.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&run.stderr).contains("absolute photometry"));
    assert!(!dir.join("x.svg").exists());
    let run = crate::util::candela_in(
        &dir,
        &["plot", "lum.json", "-o", "x.svg", "--planes", "C0-C90"],
    );
    assert_eq!(run.status.code(), Some(2));
}
#[test]
fn cli_plot_overlays_a_fit_json_on_a_real_file() {
    let dir = crate::util::test_dir("plot_fit");
    let input = crate::util::fixture("corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES");
    let d = candela::cli::load::load(&input).unwrap().distribution;
    let (fit, _) =
        candela::fit::fit_distribution(&d, &candela::fit::FitOptions::default(), None).unwrap();
    std::fs::write(
        dir.join("fit.json"),
        candela::fit::json::to_json(&fit, false),
    )
    .unwrap();
    let inp = input.to_str().unwrap();
    let args = [
        "plot",
        inp,
        "--fit",
        "fit.json",
        "-o",
        "fit.svg",
        "--depfile",
        "fit.d",
    ];
    let run = crate::util::candela_in(&dir, &args);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let svg = std::fs::read_to_string(dir.join("fit.svg")).unwrap();
    well_formed(&svg);
    // Markers at every measured angle of the drawn range, both halves, both pairs.
    let opts = options(&d, vec![PlanePair::C0_C180, PlanePair::C90_C270]);
    let lay = polar_layout(&curves(&d), &opts);
    let shown = d
        .gamma_deg()
        .iter()
        .filter(|g| **g <= lay.range_deg)
        .count();
    assert_eq!(svg.matches("r=\"2.20\" fill=").count(), 2 * 2 * shown);
    assert!(svg.contains(">fit</text>"));
    let dep = std::fs::read_to_string(dir.join("fit.d")).unwrap();
    assert!(dep.contains("fit.json") && dep.contains("cu-calc__1_RAB_roadway_quadrant.IES"));
    // The matching fit: no warning. Another luminaire's fit: drawn, with a warning.
    assert!(
        !String::from_utf8_lossy(&run.stderr).contains("another luminaire"),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let other = crate::util::fixture("corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES");
    let mut o = candela::cli::load::load(&other).unwrap().distribution;
    o.luminaire_mut().name = "some other luminaire".into();
    std::fs::write(
        dir.join("other.json"),
        candela::photometry::dump::to_json(&o),
    )
    .unwrap();
    // Issue 13.25: another luminaire's fit is refused (exit 1, nothing written) unless
    // --force, which draws it with the warning.
    let run = crate::util::candela_in(
        &dir,
        &["plot", "other.json", "--fit", "fit.json", "-o", "o.svg"],
    );
    assert_eq!(run.status.code(), Some(1));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("fit.json: error: this fit looks like another luminaire's than other.json")
            && err.contains("--force"),
        "{err}"
    );
    assert!(!dir.join("o.svg").exists());
    let run = crate::util::candela_in(
        &dir,
        &[
            "plot",
            "other.json",
            "--fit",
            "fit.json",
            "-o",
            "o.svg",
            "--force",
        ],
    );
    assert!(run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("fit.json: warning: this fit may be of another luminaire than other.json")
            && err.contains("some other luminaire"),
        "{err}"
    );
    assert!(
        !err.contains("grid"),
        "same grid, only the name differs: {err}"
    );
    let iso = isotropic(100.0);
    std::fs::write(
        dir.join("iso.json"),
        candela::photometry::dump::to_json(&iso),
    )
    .unwrap();
    let run = crate::util::candela_in(
        &dir,
        &[
            "plot", "iso.json", "--fit", "fit.json", "-o", "i.svg", "--force",
        ],
    );
    assert!(run.status.success());
    assert!(
        String::from_utf8_lossy(&run.stderr).contains("grid 1x37"),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    // A fit.json that is not one: a located error, exit 1.
    std::fs::write(dir.join("bad.json"), "{\n  \"candela_artifact\": 3\n}\n").unwrap();
    let run = crate::util::candela_in(&dir, &["plot", inp, "--fit", "bad.json", "-o", "x.svg"]);
    assert_eq!(run.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&run.stderr).contains("bad.json:"));
    assert!(!dir.join("x.svg").exists());
}
