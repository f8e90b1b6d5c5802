//! Fuzz the goniophotometer log reader: any bytes give Ok or Err, never a panic, and
//! whatever reads writes back to text that reads to the same readings.
#![no_main]

use candela_formats::gonio;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(parsed) = gonio::parse(data) {
        let text = gonio::write(&parsed.value);
        let mut back = gonio::parse(text.as_bytes())
            .expect("written log reads back")
            .value;
        // Line numbers count lines of the written text; everything else must match.
        for (b, a) in back.readings.iter_mut().zip(&parsed.value.readings) {
            b.line = a.line;
        }
        assert_eq!(back, parsed.value);
    }
});
