//! Fuzzes the agent pipeline loader: parse, then build through the registry.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rhea_operators as _;
use rhea_seeders as _;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(spec) = rhea_core::AgentSpec::parse(&text, "fuzz.toml") {
        let _ = rhea_core::registry::build_agent(&spec);
    } else if let Err(e) = rhea_core::AgentSpec::parse(&text, "fuzz.toml") {
        assert!(e.location.is_some(), "parse error without a location: {e}");
    }
});
