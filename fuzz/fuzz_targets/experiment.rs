//! Fuzzes the experiment file loader (agent configs resolve relative to `configs/experiments`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let base = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/experiments"));
    if let Err(e) = rhea_lab::experiment::Experiment::parse(&text, "fuzz.toml", base) {
        assert!(e.location.is_some(), "experiment error without a location: {e}");
    }
});
