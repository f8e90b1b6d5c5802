//! EULUMDAT reader and writer: the corpus, the synthetic fixtures, round trips, mutations.

use crate::util::fixture;
use candela_formats::ldt::{self, LampSet, LdtFile};
use proptest::prelude::*;
use std::path::PathBuf;

fn corpus() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(fixture("corpus/ldt"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("ldt")))
        .collect();
    v.sort();
    v
}

fn name(p: &std::path::Path) -> String {
    p.file_name().unwrap().to_string_lossy().into_owned()
}

#[test]
fn every_corpus_file_parses_with_sensible_warnings() {
    let files = corpus();
    assert_eq!(files.len(), 37);
    for path in &files {
        let bytes = std::fs::read(path).unwrap();
        let parsed = ldt::parse(&bytes).unwrap_or_else(|e| panic!("{}: {e}", name(path)));
        let f = &parsed.value;
        let codes: Vec<&str> = parsed.warnings.iter().map(|w| w.code.as_str()).collect();
        // The counts Mc and Ng and the planes Isym stores hold exactly in every corpus file.
        assert_eq!(f.c_angles_deg.len(), f.mc);
        assert_eq!(f.gamma_angles_deg.len(), f.ng);
        assert_eq!(f.intensities.len(), LdtFile::stored_planes(f.isym, f.mc));
        assert!(f.intensities.iter().all(|r| r.len() == f.ng));
        assert!(
            !codes.contains(&"trailing-data"),
            "{}: {codes:?}",
            name(path)
        );
        let no_newline = !bytes.ends_with(b"\n") && !bytes.ends_with(b"\r");
        assert_eq!(
            codes.contains(&"no-final-newline"),
            no_newline,
            "{}: {codes:?}",
            name(path)
        );
        // No corpus file is Latin-1, has a BOM or decimal commas.
        for c in ["bom", "latin1", "comma-decimal", "ityp"] {
            assert!(!codes.contains(&c), "{}: {codes:?}", name(path));
        }
        // Every warning has a position inside the file or is about the whole file.
        let lines = bytes.iter().filter(|&&b| b == b'\n').count() as u32 + 1;
        for w in &parsed.warnings {
            if let Some(p) = w.pos {
                assert!(p.line >= 1 && p.line <= lines, "{}: {w}", name(path));
            }
        }
    }
}

#[test]
fn corpus_facts_from_sources_md() {
    let read =
        |n: &str| ldt::parse(&std::fs::read(fixture(&format!("corpus/ldt/{n}"))).unwrap()).unwrap();
    // Isym 1 with Mc 24 and a negative lamp count (absolute photometry), 321 lm.
    let p = read("luxpy__Testlamp_Isym1_007cfb11.ldt").value;
    assert_eq!((p.ityp, p.isym, p.mc), (1, 1, 24));
    assert_eq!(p.intensities.len(), 1);
    assert_eq!(p.lamp_sets[0].count, -1);
    assert_eq!(p.lamp_sets[0].flux_lm, 321.0);
    // Two and three lamp sets.
    let p = read("eulumdat-rs__demo_two_lamp_sets.ldt").value;
    assert_eq!(p.lamp_sets.len(), 2);
    assert_eq!((p.isym, p.mc, p.ng, p.dg_deg), (3, 144, 44, 0.0));
    assert_eq!(p.intensities.len(), 73);
    assert_eq!(p.stored_c_angles_deg().unwrap()[0], 270.0);
    assert_eq!(p.stored_c_angles_deg().unwrap()[72], 90.0);
    assert_eq!(
        read("photometric-viewer__multiple_lamp_sets.ldt")
            .value
            .lamp_sets
            .len(),
        3
    );
    // Dc 90 although the list steps by 15: the list is kept, and a warning says so.
    let p = read("photometric-viewer__no_symmetry.ldt");
    assert_eq!(p.value.dc_deg, 90.0);
    assert_eq!(p.value.c_angles_deg[1], 15.0);
    assert!(p.warnings.iter().any(|w| w.code == "step-mismatch"));
    assert!(p.warnings.iter().any(|w| w.code == "no-final-newline"));
    // Uplight template: gamma starts at 90.
    let p = read("qlumedit__0-4-2_point_isym4_up.ldt").value;
    assert_eq!(p.gamma_angles_deg.first(), Some(&90.0));
    assert_eq!(p.gamma_angles_deg.last(), Some(&180.0));
}

#[test]
fn corpus_round_trips_exactly() {
    for path in corpus() {
        let f = ldt::parse(&std::fs::read(&path).unwrap()).unwrap().value;
        let text = ldt::write(&f);
        assert!(text.ends_with("\r\n"));
        assert!(!text.replace("\r\n", "").contains('\n'));
        let back = ldt::parse(text.as_bytes()).unwrap();
        assert_eq!(back.value, f, "{}", name(&path));
        assert!(
            back.warnings.iter().all(|w| w.code == "step-mismatch"),
            "{:?}",
            back.warnings
        );
        // Writing is deterministic and a fixed point.
        assert_eq!(ldt::write(&back.value), text);
    }
}

/// A tiny deterministic PRNG (SplitMix64) so the mutation test is reproducible.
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

fn mutate(rng: &mut Rng, src: &[u8]) -> Vec<u8> {
    let mut b = src.to_vec();
    for _ in 0..1 + rng.below(3) {
        match rng.below(6) {
            0 if !b.is_empty() => {
                let i = rng.below(b.len());
                b[i] ^= 1 << rng.below(8);
            }
            1 => {
                let keep = rng.below(b.len() + 1);
                b.truncate(keep);
            }
            2 if !b.is_empty() => {
                let i = rng.below(b.len());
                b[i] =
                    [b'9', b'-', b',', b'.', b'\n', b'\r', 0xFF, b'e', b'N', b' '][rng.below(10)];
            }
            op => {
                // Line-level: duplicate, delete or swap a line, or insert a huge count.
                let mut lines: Vec<Vec<u8>> =
                    b.split(|&c| c == b'\n').map(<[u8]>::to_vec).collect();
                let i = rng.below(lines.len());
                match op {
                    3 => {
                        let l = lines[i].clone();
                        lines.insert(i, l);
                    }
                    4 => {
                        lines.remove(i);
                    }
                    _ => lines[i] = b"1000000000".to_vec(),
                }
                b = lines.join(&b'\n');
            }
        }
    }
    b
}

#[test]
fn mutated_corpus_files_never_panic() {
    let sources: Vec<Vec<u8>> = corpus().iter().map(|p| std::fs::read(p).unwrap()).collect();
    let mut rng = Rng(0x1DA7_2026);
    let (mut ok, mut err) = (0usize, 0usize);
    let start = std::time::Instant::now();
    for case in 0..4000 {
        let src = &sources[case % sources.len()];
        let m = mutate(&mut rng, src);
        let result = std::panic::catch_unwind(|| ldt::parse(&m));
        match result {
            Ok(Ok(p)) => {
                ok += 1;
                // Whatever reads must write and read back to the same record.
                let back = ldt::parse(ldt::write(&p.value).as_bytes()).expect("re-read");
                assert_eq!(back.value, p.value, "case {case}");
            }
            Ok(Err(e)) => {
                err += 1;
                assert!(e.pos.line >= 1 && e.pos.column >= 1 && !e.message.is_empty());
            }
            Err(_) => panic!("case {case} panicked: {:?}", String::from_utf8_lossy(&m)),
        }
    }
    eprintln!(
        "mutated LDT: {ok} read, {err} rejected, {:?}",
        start.elapsed()
    );
    assert!(ok > 100 && err > 100, "{ok} {err}");
}

fn text() -> impl Strategy<Value = String> {
    // Any characters but line ends, which a one-value-per-line format cannot hold, and
    // U+FEFF, which at the start of the file is a byte order mark.
    proptest::string::string_regex("[^\r\n\u{feff}]{0,30}").unwrap()
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e6..1e6f64,
        (0u32..100000).prop_map(|v| f64::from(v) / 100.0),
        Just(0.0),
        (-300i32..300).prop_map(|e| 1.234_567_890_123 * 10f64.powi(e)),
    ]
}

fn increasing(n: usize, max: f64) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(0.001..1.0f64, n).prop_map(move |steps| {
        let total: f64 = steps.iter().sum();
        let mut acc = 0.0;
        steps
            .iter()
            .map(|s| {
                let v = acc / total * max;
                acc += s;
                v
            })
            .collect()
    })
}

fn lamp_set() -> impl Strategy<Value = LampSet> {
    (-5i32..100, text(), value(), text(), text(), value()).prop_map(
        |(count, lamp_type, flux_lm, color, cri, watts)| LampSet {
            count,
            lamp_type,
            flux_lm,
            color,
            cri,
            watts,
        },
    )
}

fn ldt_file() -> impl Strategy<Value = LdtFile> {
    (0i32..=4, 1usize..10, 1usize..12).prop_flat_map(|(isym, quarter, ng)| {
        let mc = if isym == 1 { quarter } else { quarter * 4 };
        let stored = LdtFile::stored_planes(isym, mc);
        (
            (text(), 0i32..4, text(), text(), text(), text(), text()),
            proptest::collection::vec(value(), 15),
            proptest::collection::vec(lamp_set(), 1..4),
            proptest::collection::vec(value(), 10),
            increasing(mc, 359.0),
            increasing(ng, 180.0),
            proptest::collection::vec(proptest::collection::vec(value(), ng), stored),
        )
            .prop_map(move |(t, h, lamp_sets, dr, c, g, intensities)| LdtFile {
                company: t.0,
                ityp: t.1,
                isym,
                mc,
                dc_deg: h[0],
                ng,
                dg_deg: h[1],
                report_number: t.2,
                luminaire_name: t.3,
                luminaire_number: t.4,
                file_name: t.5,
                date_user: t.6,
                length_mm: h[2],
                width_mm: h[3],
                height_mm: h[4],
                luminous_length_mm: h[5],
                luminous_width_mm: h[6],
                luminous_height_mm: [h[7], h[8], h[9], h[10]],
                dff_percent: h[11],
                lor_percent: h[12],
                cfli: h[13],
                tilt_deg: h[14],
                lamp_sets,
                direct_ratios: dr.try_into().unwrap(),
                c_angles_deg: c,
                gamma_angles_deg: g,
                intensities,
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn generated_files_round_trip(f in ldt_file()) {
        let text = ldt::write(&f);
        let back = ldt::parse(text.as_bytes()).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        prop_assert_eq!(back.value, f);
    }
}

fn read_fixture(
    rel: &str,
) -> Result<candela_formats::Parsed<LdtFile>, candela_formats::ParseError> {
    ldt::parse(&std::fs::read(fixture(rel)).unwrap_or_else(|e| panic!("{rel}: {e}")))
}

#[test]
fn synthetic_quirks_read_like_the_original_with_one_warning() {
    let original = read_fixture("corpus/ldt/luxpy__Testlamp_Isym4_43cef5d7.ldt").unwrap();
    assert!(original.warnings.is_empty());
    let base = original.value;
    // (fixture, expected warning codes, same record as the original?)
    let cases: &[(&str, &[&str], bool)] = &[
        ("comma_decimals.ldt", &["comma-decimal"], true),
        ("bom.ldt", &["bom"], true),
        ("latin1.ldt", &["latin1"], false),
        ("crlf.ldt", &[], true),
        ("cr_only.ldt", &[], true),
        ("mixed_line_ends.ldt", &["mixed-line-ends"], true),
        ("no_final_newline.ldt", &["no-final-newline"], true),
        ("trailing_garbage.ldt", &["trailing-data"], true),
        ("ityp0.ldt", &["ityp"], false),
        ("negative_lamp_count.ldt", &[], false),
        ("two_lamp_sets.ldt", &[], false),
        ("values_on_one_line.ldt", &["several-values-per-line"], true),
        ("empty_text_fields.ldt", &[], false),
        ("dc_inconsistent.ldt", &["step-mismatch"], false),
        ("padded_numbers.ldt", &[], true),
    ];
    for &(file, codes, same) in cases {
        let p = read_fixture(&format!("ldt/{file}")).unwrap_or_else(|e| panic!("{file}: {e}"));
        let got: Vec<&str> = p.warnings.iter().map(|w| w.code.as_str()).collect();
        assert_eq!(got, codes, "{file}");
        if same {
            assert_eq!(p.value, base, "{file}");
        }
    }
    let get = |f: &str| read_fixture(&format!("ldt/{f}")).unwrap().value;
    assert_eq!(
        get("latin1.ldt").luminaire_name,
        format!("{} 24\u{b0}", base.luminaire_name)
    );
    assert_eq!(get("ityp0.ldt").ityp, 0);
    assert_eq!(get("negative_lamp_count.ldt").lamp_sets[0].count, -1);
    let two = get("two_lamp_sets.ldt");
    assert_eq!(two.lamp_sets.len(), 2);
    assert_eq!(two.lamp_sets[0], base.lamp_sets[0]);
    assert_eq!(
        (two.lamp_sets[1].flux_lm, two.lamp_sets[1].color.as_str()),
        (3400.0, "4000")
    );
    assert_eq!(two.intensities, base.intensities);
    assert_eq!(get("empty_text_fields.ldt").luminaire_number, "");
    assert_eq!(get("dc_inconsistent.ldt").dc_deg, 30.0);
    let w = &read_fixture("ldt/trailing_garbage.ldt").unwrap().warnings[0];
    assert_eq!(w.pos.map(|p| p.line), Some(219));
    assert!(w.message.starts_with("4 value(s)"), "{}", w.message);
}

#[test]
fn invalid_fixtures_fail_with_line_column_and_field() {
    // (fixture, line, column, words the message must contain)
    let cases: &[(&str, u32, u32, &str)] = &[
        (
            "truncated_intensities.ldt",
            115,
            6,
            "file ended at line 115 while reading the intensities of stored plane 2 of 7, gamma index 12 of 19",
        ),
        (
            "truncated_header.ldt",
            20,
            2,
            "while reading line 21 (height of luminous area in C270)",
        ),
        (
            "truncated_lamp_set.ldt",
            29,
            5,
            "while reading line 30 (lamp set 1: colour appearance)",
        ),
        (
            "wrong_count_mc.ldt",
            67,
            1,
            "C-angle 25 of 28: 0 degrees does not increase from 345",
        ),
        (
            "wrong_count_ng.ldt",
            86,
            1,
            "gamma angle 20 of 20: 379.5 degrees is outside 0-180",
        ),
        (
            "non_numeric_mc.ldt",
            4,
            1,
            "line 4 (Mc, number of C-planes): expected a number, found 'abc'",
        ),
        (
            "non_numeric_intensity.ldt",
            91,
            1,
            "stored plane 1 of 7, gamma index 6 of 19: expected a number, found '12.3x'",
        ),
        ("nan_intensity.ldt", 93, 1, "expected a finite number"),
        (
            "inf_dff.ldt",
            22,
            1,
            "line 22 (DFF, downward flux fraction): expected a finite number",
        ),
        ("overflow_intensity.ldt", 94, 1, "found '1e999'"),
        (
            "absurd_mc.ldt",
            4,
            1,
            "line 4 (Mc, number of C-planes): 1000000000 is more than the file can hold",
        ),
        (
            "absurd_ng.ldt",
            6,
            1,
            "line 6 (Ng, number of intensities per C-plane): 1000000000 is more than the file can hold",
        ),
        (
            "absurd_lamp_sets.ldt",
            26,
            1,
            "1000000000 lamp sets need 6000000000 lines",
        ),
        ("negative_lamp_sets.ldt", 26, 1, "-1 is negative"),
        (
            "decreasing_c_angles.ldt",
            49,
            1,
            "C-angle 7 of 24: 75 degrees does not increase from 90",
        ),
        (
            "repeated_gamma_angle.ldt",
            70,
            1,
            "gamma angle 4 of 19: 10 degrees does not increase from 10",
        ),
        (
            "gamma_out_of_range.ldt",
            85,
            1,
            "gamma angle 19 of 19: 190 degrees is outside 0-180",
        ),
        (
            "c_out_of_range.ldt",
            66,
            1,
            "C-angle 24 of 24: 400 degrees is outside 0-360",
        ),
        (
            "isym5.ldt",
            3,
            1,
            "line 3 (Isym, symmetry indicator): 5 is not a symmetry indicator (0-4)",
        ),
        ("isym_negative.ldt", 3, 1, "-1 is not a symmetry indicator"),
        (
            "mc_not_divisible_isym2.ldt",
            4,
            1,
            "23 is not divisible by 2 as Isym 2 requires",
        ),
        (
            "mc_not_divisible_isym3.ldt",
            4,
            1,
            "35 is not divisible by 2 as Isym 3 requires",
        ),
        (
            "mc_not_divisible_isym4.ldt",
            4,
            1,
            "25 is not divisible by 4 as Isym 4 requires",
        ),
        ("ng_zero.ldt", 6, 1, "0 is not a count"),
        (
            "ng_one_too_small.ldt",
            6,
            1,
            "Ng = 18 does not match the data (8 values left over",
        ),
        ("empty.ldt", 1, 1, "empty"),
        ("blank_lines.ldt", 1, 1, "empty or blank"),
        (
            "binary_garbage.ldt",
            2,
            1,
            "line 2 (Ityp, type indicator): expected a number",
        ),
        (
            "ies_file.ldt",
            2,
            1,
            "line 2 (Ityp, type indicator): expected one value",
        ),
    ];
    let mut listed: Vec<String> = cases.iter().map(|c| c.0.to_string()).collect();
    listed.sort();
    let on_disk = crate::util::fixture_names("ldt/invalid");
    assert_eq!(listed, on_disk, "every invalid fixture is checked");
    for &(file, line, column, words) in cases {
        let e = read_fixture(&format!("ldt/invalid/{file}")).expect_err(file);
        assert_eq!((e.pos.line, e.pos.column), (line, column), "{file}: {e}");
        assert!(e.message.contains(words), "{file}: {e}");
    }
}

/// Replays whatever the fuzzer left in formats/fuzz (corpus and crash artifacts; both are
/// git-ignored, so on a fresh checkout this reads nothing): each input reads or fails,
/// never panics, and what reads writes back to the same record.
#[test]
fn fuzz_corpus_and_artifacts_replay() {
    let fuzz = crate::util::root().join("formats/fuzz");
    let mut n = 0;
    for dir in ["corpus/ldt", "artifacts/ldt"] {
        let Ok(entries) = std::fs::read_dir(fuzz.join(dir)) else {
            continue;
        };
        for e in entries {
            let bytes = std::fs::read(e.unwrap().path()).unwrap();
            if let Ok(p) = ldt::parse(&bytes) {
                let back = ldt::parse(ldt::write(&p.value).as_bytes()).expect("re-read");
                assert_eq!(back.value, p.value);
            }
            n += 1;
        }
    }
    eprintln!("replayed {n} LDT fuzz inputs");
}
