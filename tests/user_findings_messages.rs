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

/// `solve` and `render` with `FLAG -1`: exit 2 with the flag's own message, nothing written.
fn negative_value_is_judged(flag: &str, message: &str, dir_name: &str) {
    let scene = fixture("scenes/empty-box.toml");
    let dir = crate::util::test_dir(dir_name);
    let png = dir.join("x.png");
    for cmd in ["solve", "render"] {
        let mut args = vec![cmd, scene.to_str().unwrap(), flag, "-1"];
        if cmd == "render" {
            args.extend(["-o", png.to_str().unwrap()]);
        }
        let o = candela(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{cmd}: {err}");
        assert!(err.contains(message), "{cmd}: {err}");
        assert!(!err.contains("unexpected argument"), "{cmd}: {err}");
        assert!(!png.exists(), "{cmd}: nothing is written");
    }
}

#[test]
fn a_negative_solver_tolerance_is_judged_as_a_value() {
    negative_value_is_judged(
        "--tolerance",
        "--tolerance: -1: expected a finite number >= 0",
        "findings_negative_tolerance",
    );
}

/// The same for the direct stage's tolerance.
#[test]
fn a_negative_direct_tolerance_is_judged_as_a_value() {
    negative_value_is_judged(
        "--direct-tolerance",
        "--direct-tolerance: -1: expected a number from 0",
        "findings_negative_direct_tolerance",
    );
}
