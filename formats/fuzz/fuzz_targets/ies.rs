//! Fuzz the IES reader: any bytes must give `Ok` or `Err`, never a panic; and whatever
//! reads must write and read back to the same record.
#![no_main]

use candela_formats::ies::{self, WriteVersion};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = ies::parse_tilt_file(data);
    let Ok(parsed) = ies::parse(data) else {
        return;
    };
    let f = parsed.value;
    let _ = f.luminous_shape();
    let text = ies::write(&f, WriteVersion::Lm63_2002);
    let back = match ies::parse(text.as_bytes()) {
        Ok(p) => p.value,
        Err(e) => panic!("written file does not read back: {e}\n{text}"),
    };
    // Writing as 2002 changes the tag and may fold or reset record B field 2.
    let mut want = f.clone();
    want.version = back.version;
    want.version_tag = back.version_tag.clone();
    want.multiplier = back.multiplier;
    want.ballast_lamp_factor = back.ballast_lamp_factor;
    assert_eq!(back, want, "round trip changed the record\n{text}");
});
