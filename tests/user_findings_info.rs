//! Issue 13.22: a multi-line [LUMINAIRE] (with [MORE] lines) keeps `info`'s two columns:
//! its later lines go on under the value column instead of starting at the margin.

use crate::util::{candela, fixture};

#[test]
fn multi_line_values_stay_in_the_value_column() {
    let f = fixture("corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES");
    let o = candela(&["info", f.to_str().unwrap()]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    // The first line names the file; every other line is indented: a key at column 3 or
    // a continuation at column 18.
    for l in &lines[1..] {
        assert!(l.starts_with("  "), "line at the margin: {l:?}\n{text}");
    }
    let i = lines
        .iter()
        .position(|l| l.starts_with("  luminaire      FROSTED TRANSLUCENT"))
        .unwrap_or_else(|| panic!("{text}"));
    let want = [
        "METAL HOUSING AND CAST METAL HEAT SINK, DIFFUSER FROSTED SIDE",
        "IN, 4 WHITE CIRCUIT BOARD EACH WITH 48 LEDS, MOLDED PLASTIC",
        "REFLECTOR WITH SPECULAR FINISH.",
    ];
    for (k, w) in want.iter().enumerate() {
        assert_eq!(lines[i + 1 + k], format!("{:17}{w}", ""), "{text}");
    }
    assert!(lines[i + 4].starts_with("  manufacturer   RAB LIGHTING INC."));
}
