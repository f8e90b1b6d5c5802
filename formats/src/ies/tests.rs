//! Unit tests of the IES reader and writer on small inline files.

use super::*;

fn ok(src: &str) -> Parsed<IesFile> {
    match parse(src.as_bytes()) {
        Ok(p) => p,
        Err(e) => panic!("{e}\n{src}"),
    }
}

fn err(src: &[u8]) -> crate::ParseError {
    match parse(src) {
        Ok(p) => panic!("parsed: {:?}", p.value),
        Err(e) => e,
    }
}

fn codes(p: &Parsed<IesFile>) -> Vec<&str> {
    p.warnings.iter().map(|w| w.code.as_str()).collect()
}

use crate::Parsed;

const MINI: &str = "IESNA:LM-63-2002\r\n[TEST] T1\r\n[TESTLAB] Lab\r\n[ISSUEDATE] 2024-01-01\r\n[MANUFAC] M\r\nTILT=NONE\r\n1 1000 1 3 2 1 2 0.1 0.2 0\r\n1 1 10\r\n0 45 90\r\n0 90\r\n100 80 20\r\n90 70 10\r\n";

#[test]
fn minimal_2002() {
    let p = ok(MINI);
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    let f = p.value;
    assert_eq!(f.version, IesVersion::Lm63_2002);
    assert_eq!(f.version_tag, "IESNA:LM-63-2002");
    assert_eq!(f.keyword("testlab"), Some("Lab"));
    assert_eq!(f.vertical_angles_deg, vec![0.0, 45.0, 90.0]);
    assert_eq!(f.horizontal_angles_deg, vec![0.0, 90.0]);
    assert_eq!(
        f.candela,
        vec![vec![100.0, 80.0, 20.0], vec![90.0, 70.0, 10.0]]
    );
    assert_eq!(f.units, Units::Metres);
    assert_eq!(f.input_watts, 10.0);
}

#[test]
fn keywords_more_and_tilt_trap() {
    let src = "IESNA:LM-63-2002\n[TEST]X\n[LUMINAIRE] TILT=INCLUDE fixture\n[MORE] second\n[MORE]\n[_USER] a\n[_USER] b\nfree text\nTILT=NONE\n1 -1 1 1 1 1 2 0 0 0 1 1 1 0 0 5\n";
    let p = ok(src);
    let f = &p.value;
    assert_eq!(
        f.keyword("LUMINAIRE"),
        Some("TILT=INCLUDE fixture\nsecond\n")
    );
    assert_eq!(f.keyword("TEST"), Some("X"));
    assert_eq!(f.keywords_named("_user").collect::<Vec<_>>(), ["a", "b"]);
    assert_eq!(f.label_lines, ["free text"]);
    assert_eq!(f.tilt, Tilt::None);
    assert!(codes(&p).contains(&"label-not-keyword"));
    assert!(codes(&p).contains(&"missing-keyword"));
}

#[test]
fn versions() {
    let body = "TILT=NONE\n1 -1 1 1 1 1 2 0 0 0\n1 1 1\n0\n0\n5\n";
    for (tag, v) in [
        ("IESNA91", IesVersion::Lm63_1991),
        ("iesna:lm-63-1991", IesVersion::Lm63_1991),
        ("  IESNA:LM-63-1995  ", IesVersion::Lm63_1995),
        ("IESNA:LM-63-2002", IesVersion::Lm63_2002),
        ("IES:LM-63-2019", IesVersion::Lm63_2019),
    ] {
        let p = ok(&format!("{tag}\n{body}"));
        assert_eq!(p.value.version, v, "{tag}");
        assert_eq!(p.value.version_tag, tag.trim());
    }
    let p = ok(&format!("\u{FEFF}IESNA:LM-63-1995\n{body}"));
    assert_eq!(p.value.version, IesVersion::Lm63_1995);
    assert_eq!(codes(&p), ["bom"]);
    let p = ok(&format!("Some luminaire, 1986\n{body}"));
    assert_eq!(p.value.version, IesVersion::Lm63_1986);
    assert_eq!(p.value.version_tag, "");
    assert_eq!(p.value.label_lines, ["Some luminaire, 1986"]);
    let p = ok(&format!("IESNA: LM-63-2002\n{body}"));
    assert_eq!(p.value.version, IesVersion::Lm63_2002);
    assert!(codes(&p).contains(&"version-tag"));
}

#[test]
fn tilt_include_spans_lines_and_counts_may_be_floats() {
    let src = "IESNA:LM-63-1995\nTILT=INCLUDE\n1\n4\n0 45\n90 180\n1.0 0.9\n0.8\n1\n3.0 1000 1 2.0 1 1 2 0 0 0 1 1 1\n0 90 0 100 50\n";
    let f = ok(src).value;
    assert_eq!(
        f.tilt,
        Tilt::Include(TiltData {
            lamp_geometry: 1,
            angles_deg: vec![0.0, 45.0, 90.0, 180.0],
            factors: vec![1.0, 0.9, 0.8, 1.0]
        })
    );
    assert_eq!(f.lamp_count, 3.0);
    assert_eq!(f.candela, vec![vec![100.0, 50.0]]);
}

#[test]
fn tilt_file_is_kept_and_read_separately() {
    let src = "IES:LM-63-2019\nTILT=lamp tilt.dat\n1 1000 1 2 1 1 2 0 0 0 1 1.1 1 0 90 0 100 50\n";
    let p = ok(src);
    assert_eq!(
        p.value.tilt,
        Tilt::File {
            name: "lamp tilt.dat".into(),
            data: None
        }
    );
    assert!(codes(&p).contains(&"tilt-file-2019"));
    let t = parse_tilt_file(b"3\r\n2\r\n0 90\r\n1 0.5\r\n").unwrap();
    assert_eq!(t.value.lamp_geometry, 3);
    assert_eq!(t.value.factors, vec![1.0, 0.5]);
    assert!(t.warnings.is_empty());
    let t = parse_tilt_file(b"TILT=INCLUDE\n1 1 0 1 junk").unwrap();
    assert_eq!(t.value.angles_deg, vec![0.0]);
    let c: Vec<_> = t.warnings.iter().map(|w| w.code.as_str()).collect();
    assert_eq!(c, ["trailing-data", "no-final-newline"]);
    assert!(parse_tilt_file(b"1 3 0 1").is_err());
}

#[test]
fn quirks_are_warnings() {
    let src = "IESNA:LM-63-2002\r\n[TEST] a\r\n[TESTLAB] b\r\n[ISSUEDATE] c\r\n[MANUFAC] d\nTILT=NONE\n1,-1,1,2,1,1,2,0,0,0\n1,1,1\n0,90\n0\n10,5 garbage here\nmore";
    let p = ok(src);
    assert_eq!(
        codes(&p),
        [
            "mixed-line-ends",
            "trailing-data",
            "comma-separator",
            "no-final-newline"
        ]
    );
    let t = &p.warnings[1];
    assert_eq!(t.pos, Some(crate::Pos::new(11, 6)));
    assert!(t.message.contains("garbage here"), "{}", t.message);
}

#[test]
fn latin1_text() {
    let mut b = MINI.as_bytes().to_vec();
    let at = MINI.find("[MANUFAC] M").unwrap() + 11;
    b.insert(at, 0xB0);
    let p = parse(&b).unwrap();
    assert_eq!(p.value.keyword("MANUFAC"), Some("M\u{B0}"));
    assert_eq!(codes(&p), ["latin1"]);
}

#[test]
fn errors_point_at_the_token() {
    let base = "IESNA:LM-63-2002\nTILT=NONE\n";
    let e = err(format!("{base}1 -1 1 19 1 1 2 0 0 0\n1 1 1\n0 5 10 15 20 25 30").as_bytes());
    assert_eq!(e.message, "expected 19 vertical angles, file ended after 7");
    assert_eq!(e.pos, crate::Pos::new(5, 19));
    let e = err(format!("{base}1 -1 1 1000000000 1 1 2 0 0 0\n").as_bytes());
    assert!(e.message.contains("absurd"), "{}", e.message);
    assert_eq!(e.pos, crate::Pos::new(3, 8));
    let e = err(format!("{base}1 -1 1 3 1 1 2 0 0 0\n1 1 1\n0 10 5\n0\n1 2 3\n").as_bytes());
    assert!(e.message.contains("must increase"), "{}", e.message);
    assert_eq!(e.pos, crate::Pos::new(5, 6));
    let e = err(format!("{base}1 -1 1 2 1 1 2 0 0 0\n1 1 1\n0 9O\n").as_bytes());
    assert_eq!(e.message, "expected vertical angle 2 of 2, found `9O`");
    assert_eq!(e.pos, crate::Pos::new(5, 3));
    let e = err(format!("{base}1 -1 1 2 1 1 2 0 0 0\n1 1 1\n0 90\n0\n1 NaN\n").as_bytes());
    assert!(e.message.contains("not a finite number"), "{}", e.message);
    let e = err(format!("{base}1 -1 1 -2 1 1 2 0 0 0\n").as_bytes());
    assert!(e.message.contains("at least 1"), "{}", e.message);
    let e = err(format!("{base}1 -1 1 2.5 1 1 2 0 0 0\n").as_bytes());
    assert!(e.message.contains("whole number"), "{}", e.message);
    let e = err(format!("{base}1 -1 1 2 1 4 2 0 0 0\n").as_bytes());
    assert!(e.message.contains("photometric type"), "{}", e.message);
    let e = err(format!("{base}1 -1 1 2 1 1 2 0 0 0\n1 1 1\n0 200\n").as_bytes());
    assert!(e.message.contains("outside 0..180"), "{}", e.message);
    assert_eq!(err(b"").message, "the file is empty");
    assert!(err(b" \r\n\t").message.contains("blank"));
    assert!(err(b"abc\x00def").message.contains("NUL"));
    assert!(
        err(b"IESNA:LM-63-2002\n[TEST] x\n")
            .message
            .contains("TILT=")
    );
}

#[test]
fn huge_counts_do_not_allocate() {
    // 100000 x 100000 claimed, a few bytes given: must fail fast without reserving 80 GB.
    let e = err(b"IESNA:LM-63-2002\nTILT=NONE\n1 -1 1 100000 100000 1 2 0 0 0 1 1 1 0 1\n");
    assert!(e.message.contains("file ended after 2"), "{}", e.message);
}

#[test]
fn write_then_read_is_identity() {
    let f = ok(MINI).value;
    let s = write(&f, WriteVersion::Lm63_2002);
    assert!(s.ends_with("\r\n"));
    assert!(!s.replace("\r\n", "").contains('\n'));
    let g = parse(s.as_bytes()).unwrap();
    assert!(g.warnings.is_empty(), "{:?}", g.warnings);
    assert_eq!(g.value, f);
    let s19 = write(&f, WriteVersion::Lm63_2019);
    let g = parse(s19.as_bytes()).unwrap().value;
    assert_eq!(g.version, IesVersion::Lm63_2019);
    assert_eq!(g.ballast_lamp_factor, GENERATION_UNDEFINED);
    assert_eq!(g.candela, f.candela);
}

#[test]
fn old_ballast_lamp_factor_is_folded() {
    let src = "IESNA91\nTILT=NONE\n1 1000 2 1 1 1 2 0 0 0\n1 0.5 1\n0\n0\n100\n";
    let f = ok(src).value;
    assert_eq!(f.ballast_lamp_factor, 0.5);
    for v in [WriteVersion::Lm63_2002, WriteVersion::Lm63_2019] {
        let w = write_checked(&f, v);
        assert!(w.warnings.iter().any(|x| x.code == "ballast-lamp-factor"));
        let g = parse(w.value.as_bytes()).unwrap().value;
        // value x multiplier x factor is unchanged: 100 x 2 x 0.5 = 100 x 1 x 1.
        assert_eq!(g.multiplier, 1.0);
        assert_eq!(g.candela, f.candela);
    }
}

#[test]
fn long_lines_wrap_and_tilt_data_is_written() {
    let mut f = ok(MINI).value;
    f.vertical_angles_deg = (0..=180).map(f64::from).collect();
    f.candela = vec![(0..=180).map(|i| 1000.0 / (1.0 + f64::from(i))).collect(); 2];
    f.tilt = Tilt::Include(TiltData {
        lamp_geometry: 2,
        angles_deg: vec![0.0, 90.0],
        factors: vec![1.0, 0.75],
    });
    let s = write(&f, WriteVersion::Lm63_2002);
    assert!(s.split("\r\n").all(|l| l.len() <= 132));
    assert_eq!(parse(s.as_bytes()).unwrap().value, f);
}

mod props {
    use super::super::*;
    use proptest::collection::vec;
    use proptest::prelude::*;

    fn finite() -> impl Strategy<Value = f64> {
        prop_oneof![
            -1e6..1e6f64,
            (0..100000i32).prop_map(|i| f64::from(i) / 100.0),
            any::<f64>().prop_filter("finite", |x| x.is_finite()),
        ]
    }

    fn increasing(n: usize, lo: f64, hi: f64) -> impl Strategy<Value = Vec<f64>> {
        vec(0.0..1.0f64, n).prop_map(move |mut v| {
            v.sort_by(f64::total_cmp);
            let mut out: Vec<f64> = Vec::new();
            for x in v {
                let a = lo + x * (hi - lo);
                if out.last().is_none_or(|&p| a > p) {
                    out.push(a);
                }
            }
            if out.is_empty() {
                out.push(lo);
            }
            out
        })
    }

    fn text_line() -> impl Strategy<Value = String> {
        "[A-Za-z0-9 .,:;°µ/()-]{0,40}".prop_map(|s| s.trim().to_string())
    }

    fn keyword() -> impl Strategy<Value = Keyword> {
        (
            prop_oneof![
                Just("TEST".to_string()),
                Just("MANUFAC".to_string()),
                Just("OTHER".to_string()),
                "_[A-Z]{1,10}",
            ],
            vec(text_line(), 1..4),
        )
            .prop_map(|(name, lines)| Keyword {
                name,
                value: lines.join("\n"),
            })
    }

    fn tilt() -> impl Strategy<Value = Tilt> {
        prop_oneof![
            Just(Tilt::None),
            (1..=3u32, 1..6usize).prop_flat_map(|(g, n)| {
                (vec(finite(), n), vec(finite(), n)).prop_map(move |(a, f)| {
                    Tilt::Include(TiltData {
                        lamp_geometry: g,
                        angles_deg: a,
                        factors: f,
                    })
                })
            }),
            "[a-z]{1,8}\\.tlt".prop_map(|name| Tilt::File { name, data: None }),
        ]
    }

    prop_compose! {
        fn ies_file()(
            version in prop_oneof![Just(WriteVersion::Lm63_2002), Just(WriteVersion::Lm63_2019)],
            keywords in vec(keyword(), 0..6),
            tilt in tilt(),
            ptype in prop_oneof![Just(PhotometricType::C), Just(PhotometricType::B), Just(PhotometricType::A)],
            nv in 1..40usize,
            nh in 1..8usize,
            header in vec(finite(), 10),
            gen_type in 0..10usize,
            seed in vec(-1e5..1e5f64, 320),
        ) -> (IesFile, WriteVersion) {
            let (vlo, vhi, hlo, hhi) = match ptype {
                PhotometricType::C => (0.0, 180.0, 0.0, 360.0),
                _ => (-90.0, 90.0, -180.0, 180.0),
            };
            // Angles from the seed, made strictly increasing inside the range.
            let mk = |n: usize, lo: f64, hi: f64, off: usize| -> Vec<f64> {
                let mut v: Vec<f64> = (0..n).map(|i| lo + (hi - lo) * (seed[(off + i) % seed.len()].abs() / 1e5)).collect();
                v.sort_by(f64::total_cmp);
                v.dedup();
                v
            };
            let va = mk(nv, vlo, vhi, 0);
            let ha = mk(nh, hlo, hhi, 100);
            let candela = (0..ha.len()).map(|r| (0..va.len()).map(|i| seed[(r * 37 + i) % seed.len()]).collect()).collect();
            let f = IesFile {
                version: version.version(),
                version_tag: version.tag().to_string(),
                keywords,
                label_lines: vec![],
                tilt,
                lamp_count: header[0],
                lumens_per_lamp: header[1],
                multiplier: header[2],
                photometric_type: ptype,
                units: if header[3] > 0.0 { Units::Metres } else { Units::Feet },
                width: header[4],
                length: header[5],
                height: header[6],
                ballast_factor: header[7],
                ballast_lamp_factor: match version {
                    WriteVersion::Lm63_2002 => header[8],
                    WriteVersion::Lm63_2019 => FILE_GENERATION_TYPES[gen_type],
                },
                input_watts: header[9],
                vertical_angles_deg: va,
                horizontal_angles_deg: ha,
                candela,
            };
            (f, version)
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        #[test]
        fn parse_write_round_trip((f, v) in ies_file()) {
            let s = write(&f, v);
            let g = parse(s.as_bytes()).map_err(|e| TestCaseError::fail(format!("{e}\n{s}")))?;
            prop_assert_eq!(g.value, f);
        }

        #[test]
        fn increasing_helper_is_increasing(v in increasing(10, 0.0, 180.0)) {
            prop_assert!(v.windows(2).all(|w| w[0] < w[1]));
        }

        #[test]
        fn arbitrary_bytes_never_panic(b in vec(any::<u8>(), 0..400)) {
            let _ = parse(&b);
            let _ = parse_tilt_file(&b);
        }

        #[test]
        fn arbitrary_text_after_tilt_never_panics(s in "[0-9 .,eE+\\-\r\nNa]{0,200}") {
            let src = format!("IESNA:LM-63-2002\nTILT=INCLUDE\n{s}");
            let _ = parse(src.as_bytes());
        }
    }
}
