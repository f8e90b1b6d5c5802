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
        // The counts hold exactly in every corpus file (formats.md 2.3).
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
