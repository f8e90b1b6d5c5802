//! Issue 13.24: goniophotometer logs. The nadir is one direction, so readings there that
//! differ between C-planes are named; a forced symmetry says how far the planes it
//! averages disagreed; a log with one gamma angle is refused at its line.

use crate::util::{candela_in, test_dir};

/// A log at 10 m with (C, gamma, lux) rows; row k is on line 4 + k.
fn log(rows: &[(f64, f64, f64)]) -> String {
    let mut s = String::from("# name: trial\n# distance_m: 10\nc_deg,gamma_deg,lux\n");
    for (c, g, e) in rows {
        s.push_str(&format!("{c},{g},{e}\n"));
    }
    s
}

fn run(dir: &std::path::Path, args: &[&str]) -> (Option<i32>, String) {
    let o = candela_in(dir, args);
    // validate reports on stdout, the others warn on stderr: both, in that order.
    let text =
        String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr);
    (o.status.code(), text)
}

/// Four planes, a cosine in gamma; `nadir` lux at gamma 0 on C90 (10 on the others).
fn four_planes(nadir_c90: f64, c90_scale: f64) -> String {
    let mut rows = Vec::new();
    for c in [0.0, 90.0, 180.0, 270.0] {
        for g in [0.0, 30.0, 60.0, 90.0] {
            let e = 10.0 * f64::cos(f64::to_radians(g));
            let e = match (c == 90.0, g == 0.0) {
                (true, true) => nadir_c90,
                (true, false) => e * c90_scale,
                _ => e,
            };
            rows.push((c, g, e));
        }
    }
    log(&rows)
}

#[test]
fn nadir_readings_that_differ_between_planes_are_named() {
    let dir = test_dir("findings_gonio_nadir");
    std::fs::write(dir.join("ok.csv"), four_planes(10.0, 1.0)).unwrap();
    std::fs::write(dir.join("moved.csv"), four_planes(7.0, 1.0)).unwrap();
    let (code, err) = run(&dir, &["validate", "ok.csv"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("ok.csv: ok"), "{err}");
    let (_, err) = run(&dir, &["validate", "moved.csv"]);
    // C90's nadir is on line 8 (the 5th row); C0's 1000 cd is the larger, line 4.
    assert!(
        err.contains(
            "moved.csv:4:1: warning: the nadir (gamma 0) is one direction, but its readings \
             differ between C-planes by 300.000 cd (30.0 % of the larger): C0.00 reads \
             1000.000 cd, C90.00 reads 700.000 cd"
        ),
        "{err}"
    );
}

#[test]
fn a_forced_symmetry_says_how_far_the_mirrored_planes_disagree() {
    let dir = test_dir("findings_gonio_forced");
    // C90 reads 40 % more than C270 off the nadir: no symmetry about C0-C180.
    std::fs::write(dir.join("lopsided.csv"), four_planes(10.0, 1.4)).unwrap();
    let (code, err) = run(
        &dir,
        &[
            "convert",
            "lopsided.csv",
            "--symmetry",
            "quadrant",
            "-o",
            "q.ies",
        ],
    );
    assert_eq!(code, Some(0), "{err}");
    // The largest mirror disagreement: C90 vs C270 at gamma 30, 0.4 x 866 cd, of a
    // 1.4 x 866 cd peak.
    assert!(
        err.contains(
            "lopsided.csv: warning: symmetry quadrant was forced, but mirror-image planes \
             differ by up to 346.410 cd (28.6 % of the peak; detection allows 2.0 %)"
        ),
        "{err}"
    );
    let (_, err) = run(&dir, &["convert", "lopsided.csv", "-o", "auto.ies"]);
    assert!(!err.contains("was forced"), "{err}");
}

#[test]
fn a_log_with_one_gamma_angle_is_refused_at_its_line() {
    let dir = test_dir("findings_gonio_single");
    std::fs::write(dir.join("one.csv"), log(&[(0.0, 0.0, 10.0)])).unwrap();
    std::fs::write(
        dir.join("flat.csv"),
        log(&[(0.0, 0.0, 10.0), (90.0, 0.0, 10.0)]),
    )
    .unwrap();
    for f in ["one.csv", "flat.csv"] {
        let (code, err) = run(&dir, &["info", f]);
        assert_eq!(code, Some(1), "{err}");
        assert!(
            err.contains(&format!(
                "{f}:4:1: error: the log reads only gamma 0.00 deg: a distribution needs at \
                 least two gamma angles"
            )),
            "{err}"
        );
        assert!(!err.contains("lm (integrated)"), "{err}");
    }
}
