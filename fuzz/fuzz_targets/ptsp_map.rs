//! Fuzzes the PTSP map parser.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = rhea_ptsp::map::PtspMap::parse(&text, "fuzz.map");
});
