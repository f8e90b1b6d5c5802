//! Issue 13.17 (the rest): a negative `--tolerance` is a value to judge, not an unknown
//! argument: it gets the flag's own message and exit 2.

use crate::util::{candela, fixture};

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn a_negative_diff_tolerance_is_judged_as_a_value() {
    let f = fixture("corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt");
    let f = f.to_str().unwrap();
    let o = candela(&["diff", f, f, "--tolerance", "-1"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--tolerance -1: give a percentage of 0 or more"),
        "{err}"
    );
}

#[test]
fn a_negative_solver_tolerance_is_judged_as_a_value() {
    let scene = fixture("scenes/empty-box.toml");
    let dir = crate::util::test_dir("findings_negative_tolerance");
    let png = dir.join("x.png");
    for cmd in ["solve", "render"] {
        let mut args = vec![cmd, scene.to_str().unwrap(), "--tolerance", "-1"];
        if cmd == "render" {
            args.extend(["-o", png.to_str().unwrap()]);
        }
        let o = candela(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{cmd}: {err}");
        assert!(
            err.contains("--tolerance: -1: expected a finite number >= 0"),
            "{cmd}: {err}"
        );
        assert!(!err.contains("unexpected argument"), "{cmd}: {err}");
        assert!(!png.exists(), "{cmd}: nothing is written");
    }
}

/// The same for the direct stage's tolerance, in both commands.
#[test]
fn a_negative_direct_tolerance_is_judged_as_a_value() {
    let scene = fixture("scenes/empty-box.toml");
    let dir = crate::util::test_dir("findings_negative_direct_tolerance");
    let png = dir.join("x.png");
    for cmd in ["solve", "render"] {
        let mut args = vec![cmd, scene.to_str().unwrap(), "--direct-tolerance", "-1"];
        if cmd == "render" {
            args.extend(["-o", png.to_str().unwrap()]);
        }
        let o = candela(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{cmd}: {err}");
        assert!(
            err.contains("--direct-tolerance: -1: expected a number from 0"),
            "{cmd}: {err}"
        );
        assert!(!png.exists(), "{cmd}: nothing is written");
    }
}
