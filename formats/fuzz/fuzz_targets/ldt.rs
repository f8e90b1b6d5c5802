//! Fuzz the EULUMDAT reader: any bytes give Ok or Err, never a panic, and whatever reads
//! writes back to text that reads to the same record.
#![no_main]

use candela_formats::ldt;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(parsed) = ldt::parse(data) {
        let text = ldt::write(&parsed.value);
        let back = ldt::parse(text.as_bytes()).expect("written LDT reads back");
        assert_eq!(back.value, parsed.value);
    }
});
