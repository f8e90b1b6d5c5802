//! Goniophotometer log reader and writer: the example logs, bad logs, round trips.

use crate::util::fixture;
use candela_formats::gonio::{self, GonioLog, Reading};
use proptest::prelude::*;

fn read(rel: &str) -> Result<candela_formats::Parsed<GonioLog>, candela_formats::ParseError> {
    gonio::parse(&std::fs::read(fixture(rel)).unwrap_or_else(|e| panic!("{rel}: {e}")))
}

/// The intensity a reading implies, I = E r^2 / cos(incidence) x meter factor, computed
/// here only to check that the fixtures hold what their README says.
fn implied_cd(log: &GonioLog, r: &Reading) -> f64 {
    let d = r.distance_m.or(log.distance_m).unwrap();
    let inc = r.incidence_deg.unwrap_or(0.0).to_radians();
    r.lux * d * d / inc.cos() * log.meter_factor.unwrap_or(1.0)
}

#[test]
fn isotropic_log() {
    let p = read("gonio/isotropic_1000cd_5m.csv").unwrap();
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    let log = p.value;
    assert_eq!(log.name.as_deref(), Some("Isotropic test source (1000 cd)"));
    assert_eq!(log.distance_m, Some(5.0));
    assert_eq!(log.lamp_flux_lm, Some(4000.0 * std::f64::consts::PI));
    assert_eq!(
        (
            log.luminous_width_m,
            log.luminous_length_m,
            log.luminous_height_m
        ),
        (Some(0.05), Some(0.05), Some(0.05))
    );
    assert_eq!(log.meter_factor, Some(1.0));
    assert_eq!(log.readings.len(), 28);
    for r in &log.readings {
        assert_eq!(implied_cd(&log, r), 1000.0);
    }
    assert_eq!(log.readings[0].line, 10);
    assert_eq!(log.readings[27].line, 37);
}

#[test]
fn cosine_log_with_distances_incidence_and_timestamps() {
    let p = read("gonio/cosine_1000cd.csv").unwrap();
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    let log = p.value;
    assert_eq!(
        log.other_metadata,
        vec![("operator".to_string(), "fixture generator".to_string())]
    );
    assert_eq!(log.readings.len(), 4 * 13);
    for r in &log.readings {
        let expected = if r.gamma_deg < 90.0 {
            1000.0 * r.gamma_deg.to_radians().cos()
        } else {
            0.0
        };
        assert!((implied_cd(&log, r) - expected).abs() < 1e-9, "{r:?}");
        assert_eq!(r.distance_m.is_some(), r.c_deg == 90.0);
        assert_eq!(r.incidence_deg, (r.c_deg == 180.0).then_some(20.0));
        assert!(
            r.timestamp
                .as_deref()
                .is_some_and(|t| t.starts_with("2026-12-14T10:"))
        );
    }
}

#[test]
fn messy_log_keeps_repeats_order_and_warns_on_negative_lux() {
    let p = read("gonio/repeated_irregular.csv").unwrap();
    let codes: Vec<&str> = p.warnings.iter().map(|w| w.code.as_str()).collect();
    assert_eq!(codes, vec!["comment", "negative-lux"]);
    assert_eq!(p.warnings[1].pos.map(|p| (p.line, p.column)), Some((14, 1)));
    let log = p.value;
    assert_eq!(
        log.other_metadata,
        vec![
            ("lab".to_string(), "example lab".to_string()),
            ("meter".to_string(), "LMT pocket lux 2".to_string())
        ]
    );
    // Columns in another order; three readings at C0 gamma 0 kept as three.
    let at_nadir: Vec<f64> = log
        .readings
        .iter()
        .filter(|r| r.c_deg == 0.0 && r.gamma_deg == 0.0)
        .map(|r| r.lux)
        .collect();
    assert_eq!(at_nadir, vec![40.0, 40.4, 39.6]);
    assert_eq!(log.readings.len(), 11);
    assert_eq!(log.readings[10].gamma_deg, 60.0);
}

#[test]
fn invalid_logs_fail_at_line_and_column() {
    let cases: &[(&str, u32, u32, &str)] = &[
        (
            "unknown_column.csv",
            2,
            21,
            "unknown column 'temperature_c'",
        ),
        ("missing_lux.csv", 2, 1, "lacks the required column(s) lux"),
        (
            "non_numeric.csv",
            4,
            6,
            "lux: expected a number, found 'forty'",
        ),
        ("nan.csv", 4, 6, "lux: expected a finite number"),
        ("no_distance.csv", 2, 1, "no distance for this reading"),
        (
            "wrong_field_count.csv",
            4,
            9,
            "4 fields, but the header row (line 2) has 3",
        ),
        (
            "gamma_out_of_range.csv",
            4,
            3,
            "gamma_deg 200 is outside 0-180",
        ),
        ("zero_distance.csv", 1, 15, "distance_m must be positive"),
        ("no_readings.csv", 3, 1, "no readings"),
        (
            "duplicate_key.csv",
            2,
            3,
            "'distance_m' is given twice (first on line 1)",
        ),
        ("empty.csv", 1, 1, "no header row"),
    ];
    let mut listed: Vec<&str> = cases.iter().map(|c| c.0).collect();
    listed.sort();
    let on_disk = crate::util::fixture_names("gonio/invalid");
    assert_eq!(listed, on_disk, "every invalid log is checked");
    for &(file, line, column, words) in cases {
        let e = read(&format!("gonio/invalid/{file}")).expect_err(file);
        assert_eq!((e.pos.line, e.pos.column), (line, column), "{file}: {e}");
        assert!(e.message.contains(words), "{file}: {e}");
    }
}

#[test]
fn fixtures_round_trip_through_the_writer() {
    for f in [
        "isotropic_1000cd_5m.csv",
        "cosine_1000cd.csv",
        "repeated_irregular.csv",
    ] {
        let log = read(&format!("gonio/{f}")).unwrap().value;
        let text = gonio::write(&log);
        let back = gonio::parse(text.as_bytes()).unwrap().value;
        assert_eq!(without_lines(back), without_lines(log.clone()), "{f}");
        assert_eq!(
            gonio::write(&gonio::parse(text.as_bytes()).unwrap().value),
            text
        );
    }
}

fn without_lines(mut log: GonioLog) -> GonioLog {
    for r in &mut log.readings {
        r.line = 0;
    }
    log
}

/// SplitMix64, for reproducible mutations.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

#[test]
fn mutated_logs_never_panic() {
    let sources: Vec<Vec<u8>> = [
        "isotropic_1000cd_5m.csv",
        "cosine_1000cd.csv",
        "repeated_irregular.csv",
    ]
    .iter()
    .map(|f| std::fs::read(fixture(&format!("gonio/{f}"))).unwrap())
    .collect();
    let mut rng = Rng(0x60_1010);
    let (mut ok, mut err) = (0, 0);
    for case in 0..3000 {
        let mut b = sources[case % sources.len()].clone();
        for _ in 0..1 + rng.below(3) {
            match rng.below(4) {
                0 if !b.is_empty() => {
                    let i = rng.below(b.len());
                    b[i] = [b',', b'"', b'#', b':', b'\n', b'-', b'e', 0xFF, b'9', b' ']
                        [rng.below(10)];
                }
                1 if !b.is_empty() => {
                    let i = rng.below(b.len());
                    b[i] ^= 1 << rng.below(8);
                }
                2 => {
                    let keep = rng.below(b.len() + 1);
                    b.truncate(keep);
                }
                _ => {
                    let mut lines: Vec<Vec<u8>> =
                        b.split(|&c| c == b'\n').map(<[u8]>::to_vec).collect();
                    let i = rng.below(lines.len());
                    if rng.below(2) == 0 {
                        let l = lines[i].clone();
                        lines.insert(i, l);
                    } else {
                        lines.remove(i);
                    }
                    b = lines.join(&b'\n');
                }
            }
        }
        match std::panic::catch_unwind(|| gonio::parse(&b)) {
            Ok(Ok(p)) => {
                ok += 1;
                let back = gonio::parse(gonio::write(&p.value).as_bytes()).expect("re-read");
                assert_eq!(
                    without_lines(back.value),
                    without_lines(p.value),
                    "case {case}"
                );
            }
            Ok(Err(e)) => {
                err += 1;
                assert!(e.pos.line >= 1 && e.pos.column >= 1);
            }
            Err(_) => panic!("case {case} panicked: {:?}", String::from_utf8_lossy(&b)),
        }
    }
    assert!(ok > 100 && err > 100, "{ok} {err}");
}

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e5..1e5f64,
        (0u32..100000).prop_map(|v| f64::from(v) / 1000.0),
        (-200i32..200).prop_map(|e| 3.25 * 10f64.powi(e)),
    ]
}

fn positive() -> impl Strategy<Value = f64> {
    prop_oneof![0.001..1e3f64, (1u32..1000).prop_map(f64::from)]
}

fn word() -> impl Strategy<Value = String> {
    // Trimmed text without line ends (the reader trims values and keys).
    proptest::string::string_regex("[A-Za-z0-9][A-Za-z0-9 ,.\"'()_/-]{0,20}[A-Za-z0-9]").unwrap()
}

fn reading() -> impl Strategy<Value = Reading> {
    (
        0.0..=360.0f64,
        0.0..=180.0f64,
        finite(),
        proptest::option::of(positive()),
        proptest::option::of(-89.0..89.0f64),
        proptest::option::of(word()),
    )
        .prop_map(
            |(c_deg, gamma_deg, lux, distance_m, incidence_deg, timestamp)| Reading {
                c_deg,
                gamma_deg,
                lux,
                distance_m,
                incidence_deg,
                timestamp,
                line: 0,
            },
        )
}

fn log() -> impl Strategy<Value = GonioLog> {
    (
        (
            proptest::option::of(word()),
            proptest::option::of(word()),
            positive(),
        ),
        proptest::collection::vec(proptest::option::of(finite()), 4),
        proptest::option::of(positive()),
        proptest::collection::vec(("x_[a-z_]{1,8}", word()), 0..3),
        proptest::collection::vec(reading(), 1..30),
    )
        .prop_map(
            |((name, manufacturer, distance_m), v, meter_factor, other, readings)| GonioLog {
                name,
                manufacturer,
                distance_m: Some(distance_m),
                lamp_flux_lm: v[0],
                luminous_width_m: v[1],
                luminous_length_m: v[2],
                luminous_height_m: v[3],
                meter_factor,
                other_metadata: other,
                readings,
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn generated_logs_round_trip(log in log()) {
        let text = gonio::write(&log);
        let back = gonio::parse(text.as_bytes())
            .map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        prop_assert!(back.warnings.iter().all(|w| w.code == "negative-lux"));
        prop_assert_eq!(without_lines(back.value), log);
    }
}

/// Replays whatever the fuzzer left in formats/fuzz (git-ignored; empty on a fresh
/// checkout): each input reads or fails, never panics, and what reads round-trips.
#[test]
fn fuzz_corpus_and_artifacts_replay() {
    let fuzz = crate::util::root().join("formats/fuzz");
    let mut n = 0;
    for dir in ["corpus/gonio", "artifacts/gonio"] {
        let Ok(entries) = std::fs::read_dir(fuzz.join(dir)) else {
            continue;
        };
        for e in entries {
            let bytes = std::fs::read(e.unwrap().path()).unwrap();
            if let Ok(p) = gonio::parse(&bytes) {
                let back = gonio::parse(gonio::write(&p.value).as_bytes()).expect("re-read");
                assert_eq!(without_lines(back.value), without_lines(p.value));
            }
            n += 1;
        }
    }
    eprintln!("replayed {n} gonio fuzz inputs");
}
