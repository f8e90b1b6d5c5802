//! Issue 13.9: errors found after parsing (a NaN, infinite or negative intensity) point
//! at the number in the file, `file:line:column: error: ...`, as parse errors do.

use crate::util::{candela_in, fixture, test_dir};

/// The file with the first number of its last non-empty line replaced by `token`; the
/// line and column of that number.
fn mutate_last_line(text: &str, token: &str) -> (String, usize, usize) {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let last = lines.iter().rposition(|l| !l.trim().is_empty()).unwrap();
    let l = &lines[last];
    let col = l.len() - l.trim_start().len();
    let first_len = l.trim_start().split([' ', '\t']).next().unwrap().len();
    lines[last] = format!("{}{token}{}", &l[..col], &l[col + first_len..]);
    (lines.join("\n") + "\n", last + 1, col + 1)
}

#[test]
fn a_bad_intensity_is_reported_at_its_line_and_column() {
    let dir = test_dir("findings_value_positions");
    let ies = "corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES";
    let ldt = "corpus/ldt/eulumdat-luminance__sample_01_isym1.ldt";
    let cases = [
        (ies, "bad.ies", "-5"),
        (ldt, "bad.ldt", "-5"),
        // Finite in the file, infinite once scaled by the multiplier.
        (ies, "huge.ies", "1.79e308"),
    ];
    for (src, name, token) in cases {
        let bytes = std::fs::read(fixture(src)).unwrap();
        let (text, line, col) = mutate_last_line(&String::from_utf8_lossy(&bytes), token);
        std::fs::write(dir.join(name), text).unwrap();
        for cmd in ["info", "validate"] {
            let o = candela_in(&dir, &[cmd, name]);
            let out = String::from_utf8_lossy(&o.stdout).into_owned()
                + &String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(1), "{cmd} {name}: {out}");
            let want = format!("{name}:{line}:{col}: error: intensity at C ");
            assert!(out.contains(&want), "{cmd} {name}: want {want:?} in {out}");
            // A finite number is scaled on the way (IES multiplier, LDT cd/klm): its sign
            // shows.
            let value = match token {
                "NaN" => "is NaN",
                "1.79e308" => "is inf",
                _ => "is -",
            };
            assert!(out.contains(value), "{cmd} {name}: {out}");
        }
    }
}
