//! IES reader and writer on the real corpus, the synthetic fixtures made from it, and
//! mutated copies of both.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use candela_formats::ies::{
    self, GENERATION_UNDEFINED, IesFile, IesShape, IesVersion, PhotometricType, Tilt, TiltData,
    Units, WriteVersion,
};
use candela_formats::{ParseError, Parsed, Pos};

use crate::util::{fixture, root};

fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = match std::fs::read_dir(dir) {
        Ok(rd) => rd.filter_map(|e| e.ok().map(|e| e.path())).collect(),
        Err(_) => return Vec::new(),
    };
    v.retain(|p| p.is_file());
    v.sort();
    v
}

fn corpus() -> Vec<PathBuf> {
    let v = files_in(&fixture("corpus/ies"));
    assert_eq!(v.len(), 47, "the corpus has 47 IES files");
    v
}

fn name(p: &Path) -> String {
    p.file_name().unwrap().to_string_lossy().into_owned()
}

fn read(p: &Path) -> Parsed<IesFile> {
    let b = std::fs::read(p).unwrap();
    match ies::parse(&b) {
        Ok(f) => f,
        Err(e) => panic!("{}:{e}", p.display()),
    }
}

fn read_fixture(rel: &str) -> Parsed<IesFile> {
    read(&fixture(rel))
}

fn codes(p: &Parsed<IesFile>) -> BTreeSet<&str> {
    p.warnings.iter().map(|w| w.code.as_str()).collect()
}

#[test]
fn every_corpus_file_reads_with_sensible_warnings() {
    // Codes a real, usable file may carry. Anything else (trailing data, label lines that
    // are not keywords, a bad tag...) would mean the reader misread something.
    let allowed: BTreeSet<&str> = [
        "empty-keyword",
        "newer-keywords",
        "long-line",
        "latin1",
        "missing-keyword",
        "unknown-keyword",
    ]
    .into();
    let mut latin1 = Vec::new();
    for p in corpus() {
        let f = read(&p);
        for w in &f.warnings {
            println!("{}: [{}] {w}", name(&p), w.code);
        }
        let c = codes(&f);
        assert!(c.is_subset(&allowed), "{}: {c:?}", name(&p));
        if c.contains("latin1") {
            latin1.push(name(&p));
        }
        let v = &f.value;
        assert_eq!(v.candela.len(), v.horizontal_angles_deg.len());
        assert!(
            v.candela
                .iter()
                .all(|r| r.len() == v.vertical_angles_deg.len())
        );
    }
    assert_eq!(
        latin1,
        [
            "cu-calc__4_RAB_indoor_bilateral_latin1.IES",
            "eulumdat-rs__Indoor_60W_120G_5300LM_5000K_OVNI.ies"
        ]
    );
}

#[test]
fn corpus_fields_as_written() {
    let f = read_fixture("corpus/ies/eulumdat-rs__TILT_TEST_SYNTHETIC.ies").value;
    assert_eq!(
        f.tilt,
        Tilt::Include(TiltData {
            lamp_geometry: 1,
            angles_deg: vec![0.0, 45.0, 90.0, 180.0],
            factors: vec![1.0, 0.9, 0.8, 1.0],
        })
    );
    assert_eq!(f.keyword("LUMINAIRE"), Some("TILT=INCLUDE Test Fixture"));
    assert_eq!(f.vertical_angles_deg, [0.0, 22.5, 45.0, 67.5, 90.0]);

    let f = read_fixture("corpus/ies/eulumdat-rs__Indoor_60W_120G_5300LM_5000K_OVNI.ies").value;
    assert_eq!(f.multiplier, 0.4597);
    assert_eq!(f.lumens_per_lamp, -1.0);
    assert!(f.keyword("LUMINAIRE").unwrap().contains('\u{B0}'));
    assert_eq!(f.vertical_angles_deg.len(), 361);
    assert_eq!(f.luminous_shape(), IesShape::Disk { diameter: 0.3 });

    // BEGA 1995, horizontal range 90-270.
    let f = read_fixture("corpus/ies/3d-demo-data__02a7562c650498ebb301153dbbf59207.ies").value;
    assert_eq!(f.horizontal_angles_deg.first(), Some(&90.0));
    assert_eq!(f.horizontal_angles_deg.last(), Some(&270.0));
    // BEGA 1995 full circle that stops at 345; round opening in the 1995 encoding.
    let f = read_fixture("corpus/ies/3d-demo-data__06b4cfdc8805709e767b5e2e904be8ad.ies").value;
    assert_eq!(f.horizontal_angles_deg.last(), Some(&345.0));
    assert_eq!(f.luminous_shape(), IesShape::Disk { diameter: 0.12 });

    // Irregular vertical grid: 0 ... 130.5 in 0.5 steps, then 180.
    let f = read_fixture("corpus/ies/eulumdat-rs__Preliminar_Interlab_IPT_fotometria_1.ies").value;
    assert_eq!(f.vertical_angles_deg.len(), 263);
    assert_eq!(f.vertical_angles_deg[261], 130.5);
    assert_eq!(f.vertical_angles_deg[262], 180.0);
    assert_eq!(f.horizontal_angles_deg.len(), 361);
    assert!(f.keywords.is_empty());

    // Type B, feet, 192 lamps with absolute photometry.
    let f = read_fixture("corpus/ies/cu-calc__flood_2.1_typeB.IES").value;
    assert_eq!(f.photometric_type, PhotometricType::B);
    assert_eq!(f.units, Units::Feet);
    let f = read_fixture("corpus/ies/cu-calc__1_RAB_roadway_quadrant.IES").value;
    assert_eq!((f.lamp_count, f.lumens_per_lamp), (192.0, -1.0));

    // [MORE] joins with \n; keywords out of the usual order stay in file order.
    let f = read_fixture("corpus/ies/3d-demo-data__1a936937a49c63374e6d4fbed9252b29.ies").value;
    assert_eq!(
        f.keyword("MANUFAC"),
        Some("Efficient Lighting Systems,\nBrunswick. VIC. 3056.")
    );
    let names: Vec<&str> = f.keywords.iter().map(|k| k.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "TEST",
            "MANUFAC",
            "LUMINAIRE",
            "OTHER",
            "DATE",
            "LUMCAT",
            "TESTLAB",
            "ISSUEDATE"
        ]
    );
    // Duplicated [OTHER] kept.
    let f = read_fixture("corpus/ies/cu-calc__5_ITL_indoor_quadrant.IES").value;
    assert!(f.keywords_named("OTHER").count() >= 2);
    // Unknown keywords under a 1995 tag are kept in order.
    let f =
        read_fixture("corpus/ies/eulumdat-rs__OutdoorRoadway_OS_8988-2022_03_AM01_60W_4000K.ies")
            .value;
    assert!(f.keywords.iter().any(|k| k.name == "TESTINST"));
    assert_eq!(f.version, IesVersion::Lm63_1995);

    // Record A one value per line (Cooper).
    let f = read_fixture("corpus/ies/3d-demo-data__1aec5958092c236d005093ca27ebe378.ies").value;
    assert_eq!(f.lumens_per_lamp, 3500.0);
    assert_eq!(f.vertical_angles_deg.len(), 73);
}

#[test]
fn shapes_decode_by_version_on_the_corpus() {
    let s = |rel: &str| {
        read_fixture(&format!("corpus/ies/{rel}"))
            .value
            .luminous_shape()
    };
    assert_eq!(
        s("photometric-viewer__ies95_sphere_opening.ies"),
        IesShape::Sphere { diameter: 0.12 }
    );
    assert_eq!(
        s("photometric-viewer__ies95_horizontal_cylinder_along_length.ies"),
        IesShape::HorizontalCylinderAlongLength {
            diameter: 0.34,
            length: 0.12
        }
    );
    assert_eq!(
        s("photometric-viewer__ies95_round_opening_with_height.ies"),
        IesShape::VerticalCylinder {
            diameter: 0.12,
            height: 0.34
        }
    );
    // 2002 round opening: -0.3 -0.3 0.
    assert_eq!(
        s("cu-calc__7_ITL_axial.IES"),
        IesShape::Disk { diameter: 0.453125 }
    );
    // The same signs as the 1995 disk, read as 2002, mean nothing.
    let mut f = read_fixture("corpus/ies/3d-demo-data__007cfb11e343e2f42e3b476be4ab684e.ies").value;
    assert_eq!(f.luminous_shape(), IesShape::Disk { diameter: 0.08 });
    f.version = IesVersion::Lm63_2002;
    assert!(matches!(f.luminous_shape(), IesShape::Unknown { .. }));
}

/// What a round trip through `target` may change: the tag, and record B field 2 (and
/// the multiplier, for 1986/1991) as the writer's module docs say.
fn expected_after(f: &IesFile, target: WriteVersion) -> IesFile {
    let mut g = f.clone();
    g.version = target.version();
    g.version_tag = target.tag().to_string();
    match (f.version, target) {
        (IesVersion::Lm63_1986 | IesVersion::Lm63_1991, t) => {
            g.multiplier = f.multiplier * f.ballast_lamp_factor;
            g.ballast_lamp_factor = match t {
                WriteVersion::Lm63_2002 => 1.0,
                WriteVersion::Lm63_2019 => GENERATION_UNDEFINED,
            };
        }
        (IesVersion::Lm63_2019, WriteVersion::Lm63_2002) => g.ballast_lamp_factor = 1.0,
        (v, WriteVersion::Lm63_2019) if v != IesVersion::Lm63_2019 => {
            g.ballast_lamp_factor = GENERATION_UNDEFINED
        }
        _ => {}
    }
    // A loaded tilt file: 2002 writes its name (the data stays in that file), 2019 has no
    // TILT=<file> and writes the data inline.
    if let Tilt::File {
        name,
        data: Some(d),
    } = &f.tilt
    {
        g.tilt = match target {
            WriteVersion::Lm63_2002 => Tilt::File {
                name: name.clone(),
                data: None,
            },
            WriteVersion::Lm63_2019 => Tilt::Include(d.clone()),
        };
    }
    g
}

fn round_trip(f: &IesFile, what: &str) {
    for target in [WriteVersion::Lm63_2002, WriteVersion::Lm63_2019] {
        let text = ies::write(f, target);
        assert!(text.ends_with("\r\n"), "{what}");
        assert!(
            !text.replace("\r\n", "").contains(['\r', '\n']),
            "{what}: bare line end"
        );
        if target == WriteVersion::Lm63_2002 {
            let longest = text.split("\r\n").map(|l| l.chars().count()).max().unwrap();
            let keyword_free = text
                .split("\r\n")
                .filter(|l| !l.starts_with('['))
                .all(|l| l.len() <= 132);
            assert!(keyword_free, "{what}: a number line is over 132 characters");
            let _ = longest;
        }
        let back = match ies::parse(text.as_bytes()) {
            Ok(p) => p.value,
            Err(e) => panic!("{what} as {target:?}: {e}\n{text}"),
        };
        assert_eq!(back, expected_after(f, target), "{what} as {target:?}");
    }
}

#[test]
fn corpus_round_trips_through_2002_and_2019() {
    for p in corpus() {
        round_trip(&read(&p).value, &name(&p));
    }
}

#[test]
fn writer_keeps_the_candela_values_bit_for_bit() {
    let f = read_fixture("corpus/ies/eulumdat-rs__MAXWELL-8-T4_MEASURED_CIE.IES").value;
    let text = ies::write(&f, WriteVersion::Lm63_2019);
    assert!(text.starts_with("IES:LM-63-2019\r\n"));
    let g = ies::parse(text.as_bytes()).unwrap().value;
    for (a, b) in f.candela.iter().flatten().zip(g.candela.iter().flatten()) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
}

#[test]
fn synthetic_fixtures_read_as_their_edge_case_says() {
    let fx = |n: &str| read_fixture(&format!("ies/{n}"));
    let c = |p: &Parsed<IesFile>| codes(p).into_iter().map(str::to_string).collect::<Vec<_>>();

    let p = fx("lm63-1986-free-label.ies");
    assert_eq!(p.value.version, IesVersion::Lm63_1986);
    assert_eq!(p.value.version_tag, "");
    assert_eq!(p.value.label_lines[0], "MANUFAC: BEGA");
    assert!(p.value.keywords.is_empty());
    assert_eq!(p.value.luminous_shape(), IesShape::Disk { diameter: 0.08 });
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    let orig = read_fixture("corpus/ies/3d-demo-data__007cfb11e343e2f42e3b476be4ab684e.ies").value;
    assert_eq!(p.value.candela, orig.candela);

    let p = fx("lm63-1991-iesna91.ies");
    assert_eq!(p.value.version, IesVersion::Lm63_1991);
    assert_eq!(p.value.version_tag, "IESNA91");

    let p = fx("lm63-2019-accredited.ies");
    assert_eq!(p.value.version, IesVersion::Lm63_2019);
    assert_eq!(p.value.ballast_lamp_factor, 1.1);
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    assert_eq!(
        p.value.luminous_shape(),
        IesShape::VerticalCylinder {
            diameter: 0.076,
            height: 0.001
        }
    );

    let p = fx("type-a-from-type-b.ies");
    assert_eq!(p.value.photometric_type, PhotometricType::A);
    assert_eq!(p.value.horizontal_angles_deg[0], -90.0);

    let p = fx("tilt-file.ies");
    let Tilt::File { name, data: None } = &p.value.tilt else {
        panic!("{:?}", p.value.tilt)
    };
    assert_eq!(name, "tilt-file.tlt");
    let path = p
        .value
        .tilt_file_path(&fixture("ies/tilt-file.ies"))
        .unwrap();
    assert_eq!(path, fixture("ies/tilt-file.tlt"));
    let tilt_bytes = std::fs::read(path).unwrap();
    let t = ies::parse_tilt_file(&tilt_bytes).unwrap();
    assert!(t.warnings.is_empty());
    assert_eq!(t.value.factors, [1.0, 0.9, 0.8, 1.0]);
    // With the data loaded, the record is the INCLUDE file's but for the tilt line.
    let mut with_data = p.value.clone();
    with_data.set_tilt_data(t.value.clone());
    assert_eq!(with_data.tilt_data(), Some(&t.value));
    let incl = read_fixture("corpus/ies/eulumdat-rs__TILT_TEST_SYNTHETIC.ies").value;
    assert_eq!(incl.tilt_data(), Some(&t.value));
    assert_eq!(incl.candela, p.value.candela);
    round_trip(&with_data, "tilt-file with data");

    let p = fx("comma-separated.ies");
    assert_eq!(c(&p), ["comma-separator"]);
    let orig = read_fixture("corpus/ies/luxpy__Testlamp_Isym4_43cef5d7.ies").value;
    assert_eq!(p.value, orig);

    let orig = read_fixture("corpus/ies/cu-calc__7_ITL_axial.IES").value;
    for (n, code) in [
        ("mixed-line-ends.ies", "mixed-line-ends"),
        ("bom.ies", "bom"),
        ("trailing-garbage.ies", "trailing-data"),
        ("no-final-newline.ies", "no-final-newline"),
    ] {
        let p = fx(n);
        assert_eq!(c(&p), [code], "{n}");
        assert_eq!(p.value, orig, "{n}");
    }
    let p = fx("trailing-garbage.ies");
    assert_eq!(p.warnings[0].pos, Some(Pos::new(29, 1)));

    let p = fx("latin1.ies");
    assert!(c(&p).contains(&"latin1".to_string()));
    assert!(p.value.keyword("LUMCAT").unwrap().ends_with(" 54\u{B0}"));
}

fn invalid(n: &str) -> ParseError {
    let b = std::fs::read(fixture(&format!("ies/invalid/{n}"))).unwrap();
    match ies::parse(&b) {
        Ok(_) => panic!("{n} parsed"),
        Err(e) => e,
    }
}

#[test]
fn invalid_fixtures_fail_with_a_place_and_a_reason() {
    let cases: &[(&str, (u32, u32), &str)] = &[
        (
            "truncated.ies",
            (28, 1),
            "expected 37 candela values for horizontal angle 0 (row 1 of 1), file ended after 20",
        ),
        (
            "wrong-count.ies",
            (29, 1),
            "expected 37 candela values for horizontal angle",
        ),
        (
            "non-numeric.ies",
            (27, 5),
            "expected candela value 2 of 37 for horizontal angle 0 (row 1 of 1), found `26B`",
        ),
        ("nan.ies", (27, 5), "is `NaN`, which is not a finite number"),
        ("inf.ies", (27, 9), "is `inf`, which is not a finite number"),
        (
            "count-1e9.ies",
            (22, 9),
            "the number of vertical angles 1000000000 is absurd (limit 100000)",
        ),
        (
            "negative-count.ies",
            (22, 9),
            "the number of vertical angles must be at least 1, found -37",
        ),
        (
            "angle-1e9.ies",
            (24, 7),
            "vertical angle 3 of 37 is 1e9, outside 0..180 for type C photometry",
        ),
        (
            "decreasing-angles.ies",
            (24, 5),
            "vertical angle 3 of 37 is 2.5, not greater than the one before it (5)",
        ),
        (
            "out-of-range-angle.ies",
            (25, 63),
            "vertical angle 37 of 37 is 190, outside 0..180",
        ),
        (
            "bad-photometric-type.ies",
            (22, 14),
            "the photometric type must be 1 (C), 2 (B) or 3 (A), found 4",
        ),
        ("no-tilt.ies", (28, 1), "no line starts with `TILT=`"),
        ("empty.ies", (1, 1), "the file is empty"),
        ("binary.ies", (3, 1), "NUL byte: this is binary data"),
    ];
    let mut wrong = Vec::new();
    for &(n, (line, column), msg) in cases {
        let e = invalid(n);
        if !e.message.contains(msg) || e.pos != Pos::new(line, column) {
            wrong.push(format!("{n}: got {e}; want {line}:{column}: {msg}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    let mut seen: Vec<String> = files_in(&fixture("ies/invalid"))
        .iter()
        .map(|p| name(p))
        .collect();
    seen.sort();
    let mut listed: Vec<String> = cases.iter().map(|c| c.0.to_string()).collect();
    listed.sort();
    assert_eq!(seen, listed, "every invalid fixture has a case");
}

/// xorshift64*: a small deterministic generator, so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const INSERTS: &[&[u8]] = &[
    b"-",
    b"1e9",
    b"NaN",
    b"inf",
    b",",
    b"\r",
    b"\n",
    b"\r\n",
    b" ",
    b"TILT=INCLUDE\n",
    b"TILT=NONE\n",
    b"[MORE] x\n",
    b"[",
    b"]",
    b"\x00",
    b"\xFF\xFE",
    b"\xC3",
    b"\xB0",
    b"99999999999",
    b"-0",
    b"0.0.0",
    b"\xEF\xBB\xBF",
    b"1e-400",
    b"3.5",
];

fn mutate(rng: &mut Rng, src: &[u8]) -> Vec<u8> {
    let mut b = src.to_vec();
    for _ in 0..1 + rng.below(3) {
        let at = rng.below(b.len() + 1);
        match rng.below(6) {
            0 if !b.is_empty() => {
                let i = at.min(b.len() - 1);
                b[i] = rng.next() as u8;
            }
            1 => b.truncate(at),
            2 => {
                let ins = INSERTS[rng.below(INSERTS.len())];
                b.splice(at..at, ins.iter().copied());
            }
            3 => {
                let end = (at + rng.below(40)).min(b.len());
                b.drain(at..end);
            }
            4 => {
                // Duplicate the line that holds `at`.
                let s = b[..at]
                    .iter()
                    .rposition(|&c| c == b'\n')
                    .map_or(0, |i| i + 1);
                let e = b[at..]
                    .iter()
                    .position(|&c| c == b'\n')
                    .map_or(b.len(), |i| at + i + 1);
                let line = b[s..e].to_vec();
                b.splice(e..e, line);
            }
            _ if !b.is_empty() => {
                let i = at.min(b.len() - 1);
                b[i] ^= 1 << rng.below(8);
            }
            _ => {}
        }
    }
    b
}

/// Parse must not panic; whatever parses must write and read back to the same record.
fn check_no_panic(bytes: &[u8]) -> Result<(), String> {
    let r = std::panic::catch_unwind(|| {
        let _ = ies::parse_tilt_file(bytes);
        if let Ok(p) = ies::parse(bytes) {
            let _ = p.value.luminous_shape();
            let text = ies::write(&p.value, WriteVersion::Lm63_2002);
            let back = ies::parse(text.as_bytes())
                .unwrap_or_else(|e| panic!("written file does not read back: {e}\n{text}"));
            assert_eq!(
                back.value,
                expected_after(&p.value, WriteVersion::Lm63_2002)
            );
        }
    });
    r.map_err(|e| {
        e.downcast_ref::<String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

#[test]
fn mutated_corpus_files_never_panic() {
    let mut sources: Vec<(String, Vec<u8>)> = Vec::new();
    for p in corpus() {
        let b = std::fs::read(&p).unwrap();
        if b.len() <= 20_000 {
            sources.push((name(&p), b));
        }
    }
    for p in files_in(&fixture("ies")) {
        if p.extension().is_some_and(|e| e == "ies" || e == "tlt") {
            sources.push((name(&p), std::fs::read(&p).unwrap()));
        }
    }
    assert!(sources.len() > 40);
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut failures = Vec::new();
    let cases_per_file = 3000 / sources.len() + 1;
    let mut n = 0;
    for (name, src) in &sources {
        for case in 0..cases_per_file {
            let m = mutate(&mut rng, src);
            n += 1;
            if let Err(msg) = check_no_panic(&m) {
                let dir = root().join("target/test-dirs/ies-mutations");
                let _ = std::fs::create_dir_all(&dir);
                let path = dir.join(format!("{name}.{case}"));
                let _ = std::fs::write(&path, &m);
                failures.push(format!("{}: {msg}", path.display()));
            }
        }
    }
    assert!(n >= 3000);
    assert!(
        failures.is_empty(),
        "{} of {n} mutated files panicked:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn fuzz_artifacts_and_corpus_replay() {
    let fuzz = root().join("formats/fuzz");
    let mut n = 0;
    for dir in ["artifacts/ies", "corpus/ies"] {
        for p in files_in(&fuzz.join(dir)) {
            let b = std::fs::read(&p).unwrap();
            if let Err(msg) = check_no_panic(&b) {
                panic!("{}: {msg}", p.display());
            }
            n += 1;
        }
    }
    println!("replayed {n} fuzz inputs");
}
