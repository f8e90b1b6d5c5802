//! The reader's unit tests.

use super::*;

/// A small valid file: Isym 4, Mc 4 (C0, C90, C180, C270), Ng 3, one lamp set.
fn sample() -> String {
    let mut l: Vec<String> = vec![
        "ACME".into(),
        "1".into(),
        "4".into(),
        "4".into(),
        "90".into(),
        "3".into(),
        "45".into(),
        "R1".into(),
        "Lum".into(),
        "N1".into(),
        "f.ldt".into(),
        "2026".into(),
    ];
    for v in [
        "100", "50", "20", "90", "40", "5", "5", "5", "5", "70", "80", "1", "0",
    ] {
        l.push(v.into());
    }
    l.push("1".into());
    for v in ["-1", "LED", "1000", "3000K", "1B", "12.5"] {
        l.push(v.into());
    }
    for k in 0..10 {
        l.push(format!("0.{k}"));
    }
    for v in ["0", "90", "180", "270", "0", "45", "90"] {
        l.push(v.into());
    }
    for v in ["300", "200", "0", "310", "190", "0"] {
        l.push(v.into());
    }
    l.join("\r\n") + "\r\n"
}

fn ok(s: &str) -> Parsed<LdtFile> {
    parse(s.as_bytes()).unwrap_or_else(|e| panic!("{e}\n{s}"))
}

fn err(s: &str) -> ParseError {
    parse(s.as_bytes()).expect_err("should fail")
}

fn codes(p: &Parsed<LdtFile>) -> Vec<&str> {
    p.warnings.iter().map(|w| w.code.as_str()).collect()
}

fn replace_line(s: &str, line: usize, with: &str) -> String {
    let mut l: Vec<&str> = s.split("\r\n").collect();
    l[line - 1] = with;
    l.join("\r\n")
}

#[test]
fn reads_every_field() {
    let p = ok(&sample());
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    let f = p.value;
    assert_eq!(f.company, "ACME");
    assert_eq!((f.ityp, f.isym, f.mc, f.ng), (1, 4, 4, 3));
    assert_eq!((f.dc_deg, f.dg_deg), (90.0, 45.0));
    assert_eq!(f.luminaire_name, "Lum");
    assert_eq!(f.luminous_height_mm, [5.0; 4]);
    assert_eq!(
        (f.dff_percent, f.lor_percent, f.cfli, f.tilt_deg),
        (70.0, 80.0, 1.0, 0.0)
    );
    assert_eq!(f.lamp_sets.len(), 1);
    assert_eq!(f.lamp_sets[0].count, -1);
    assert_eq!(f.lamp_sets[0].watts, 12.5);
    assert_eq!(f.direct_ratios[9], 0.9);
    assert_eq!(f.c_angles_deg, vec![0.0, 90.0, 180.0, 270.0]);
    assert_eq!(
        f.intensities,
        vec![vec![300.0, 200.0, 0.0], vec![310.0, 190.0, 0.0]]
    );
}

#[test]
fn comma_decimals_and_stream_tail() {
    let s = sample()
        .replace("12.5", "12,5")
        .replace("0.1\r\n0.2", "0,1 0,2");
    let p = ok(&s);
    assert_eq!(p.value.lamp_sets[0].watts, 12.5);
    assert_eq!(p.value.direct_ratios[1], 0.1);
    assert_eq!(p.value.direct_ratios[2], 0.2);
    let c = codes(&p);
    assert!(
        c.contains(&"comma-decimal") && c.contains(&"several-values-per-line"),
        "{c:?}"
    );
    let w = p
        .warnings
        .iter()
        .find(|w| w.code == "comma-decimal")
        .unwrap();
    assert_eq!(w.pos, Some(Pos::new(32, 1)));
    assert!(w.message.contains("3 values"), "{}", w.message);
}

#[test]
fn header_errors_name_line_and_field() {
    let e = err(&replace_line(&sample(), 4, "abc"));
    assert_eq!(e.pos, Pos::new(4, 1));
    assert_eq!(
        e.message,
        "line 4 (Mc, number of C-planes): expected a number, found 'abc'"
    );
    let e = err(&replace_line(&sample(), 4, "  2.5"));
    assert_eq!(e.pos, Pos::new(4, 3));
    assert!(e.message.contains("expected an integer"), "{e}");
    let e = err(&replace_line(&sample(), 3, "5"));
    assert!(
        e.message.contains("Isym") && e.message.contains("0-4"),
        "{e}"
    );
    let e = err(&replace_line(&sample(), 22, "NaN"));
    assert_eq!(e.pos.line, 22);
    assert!(
        e.message.contains("DFF") && e.message.contains("finite"),
        "{e}"
    );
}

#[test]
fn absurd_counts_fail_before_allocating() {
    let e = err(&replace_line(&sample(), 4, "1000000000"));
    assert_eq!(e.pos, Pos::new(4, 1));
    assert!(e.message.contains("more than the file can hold"), "{e}");
    let e = err(&replace_line(&sample(), 6, "1000000000"));
    assert_eq!(e.pos, Pos::new(6, 1));
    let e = err(&replace_line(&sample(), 26, "1000000000"));
    assert_eq!(e.pos, Pos::new(26, 1));
    assert!(e.message.contains("lamp sets need"), "{e}");
}

#[test]
fn truncation_names_what_was_being_read() {
    let s = sample();
    let cut: Vec<&str> = s.split("\r\n").take(53).collect();
    let e = err(&cut.join("\r\n"));
    assert_eq!(e.pos, Pos::new(53, 4));
    assert_eq!(
        e.message,
        "file ended at line 53 while reading the intensities of stored plane 2 of 2, gamma index 2 of 3"
    );
    let cut: Vec<&str> = s.split("\r\n").take(10).collect();
    let e = err(&cut.join("\r\n"));
    assert!(e.message.contains("line 11 (file name)"), "{e}");
}

#[test]
fn angles_must_increase_and_stay_in_range() {
    let s = sample().replace(
        "\r\n0\r\n90\r\n180\r\n270\r\n",
        "\r\n0\r\n180\r\n90\r\n270\r\n",
    );
    let e = err(&s);
    assert_eq!(e.pos.line, 45);
    assert!(
        e.message.contains("C-angle 3 of 4") && e.message.contains("increas"),
        "{e}"
    );
    let s = replace_line(&sample(), 49, "190");
    let e = err(&s);
    assert!(
        e.message.contains("gamma angle 3 of 3") && e.message.contains("0-180"),
        "{e}"
    );
}

#[test]
fn warnings_for_usable_oddities() {
    let s = replace_line(&sample(), 2, "0");
    assert_eq!(codes(&ok(&s)), vec!["ityp"]);
    let e = err(&replace_line(&sample(), 2, "4294967297"));
    assert!(e.message.contains("out of range"), "{e}");
    let s = format!("\u{feff}\u{feff}{}", sample());
    let p = ok(&s);
    assert_eq!(codes(&p), vec!["bom", "bom"]);
    assert_eq!(p.value.company, "ACME");
    let s = sample().trim_end().to_string() + "\r\n12 13\r\n";
    let p = ok(&s);
    let w = p
        .warnings
        .iter()
        .find(|w| w.code == "trailing-data")
        .unwrap();
    assert_eq!(w.pos, Some(Pos::new(56, 1)));
    assert!(w.message.starts_with("2 value(s)"), "{}", w.message);
    let s = sample().trim_end().to_string();
    assert_eq!(codes(&ok(&s)), vec!["no-final-newline"]);
    let s = replace_line(&sample(), 5, "30");
    assert_eq!(codes(&ok(&s)), vec!["step-mismatch"]);
    let s = replace_line(&sample(), 4, "8");
    let e = err(&s); // 8 planes declared, 4 listed: the gammas shift in.
    assert!(e.message.contains("C-angle 5 of 8"), "{e}");
    let e = err(&replace_line(&sample(), 4, "6"));
    assert_eq!(e.pos, Pos::new(4, 1));
    assert!(e.message.contains("not divisible by 4 as Isym 4"), "{e}");
    let s = sample().replace(
        "\r\n0\r\n90\r\n180\r\n270\r\n",
        "\r\n0\r\n80\r\n180\r\n270\r\n",
    );
    let p = ok(&s);
    assert_eq!(codes(&p), vec!["step-mismatch", "symmetry-planes"]);
}
