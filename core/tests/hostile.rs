//! Hostile pipeline files: random byte and token mutations of every bundled agent config never panic,
//! and every error names the file, line and column.

use proptest::prelude::*;
use rhea_core::{AgentSpec, registry};
use rhea_operators as _;
use rhea_seeders as _;

fn bundled_configs() -> Vec<(String, String)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/agents");
    let mut out: Vec<(String, String)> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), std::fs::read_to_string(&p).unwrap()))
        .collect();
    out.sort();
    out
}

/// Parses and builds; an error must carry a location pointing inside the text.
fn check(text: &str, file: &str) -> Result<(), TestCaseError> {
    let result = AgentSpec::parse(text, file).and_then(|spec| registry::build_agent(&spec).map(|_| ()));
    if let Err(e) = result {
        let loc = e.location.as_ref();
        prop_assert!(loc.is_some(), "error without a location: {e}");
        let loc = loc.unwrap();
        prop_assert_eq!(&loc.file, file);
        prop_assert!(loc.line >= 1 && loc.line <= text.lines().count().max(1) + 1, "line out of range: {}", e);
        prop_assert!(!e.message.is_empty());
    }
    Ok(())
}

const TOKENS: &[&str] = &[
    "-1",
    "0",
    "99999999999999999999",
    "1e400",
    "nan",
    "\"\"",
    "\"x\"",
    "true",
    "[",
    "]",
    "{",
    "}",
    "=",
    "\n",
    "[[operators]]",
    "[agent]",
    "name",
    "population",
    "length = 0",
    "count = 100000",
    "genes = 1000000000",
    "size = 17",
    "rate = 2.0",
    "bias = -0.5",
    "#",
    "'",
    "\"\"\"",
    "\u{0}",
    "é",
    "[seeder]\nname = \"random\"",
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn byte_mutations_never_panic(which in 0usize..64, edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..6)) {
        let configs = bundled_configs();
        let (name, text) = &configs[which % configs.len()];
        let mut bytes = text.clone().into_bytes();
        for (at, b) in edits {
            if bytes.is_empty() { break; }
            let i = at.index(bytes.len());
            bytes[i] = b;
        }
        let text = String::from_utf8_lossy(&bytes);
        check(&text, name)?;
    }

    #[test]
    fn token_mutations_never_panic(which in 0usize..64, edits in proptest::collection::vec((any::<prop::sample::Index>(), 0usize..TOKENS.len(), any::<bool>()), 1..5)) {
        let configs = bundled_configs();
        let (name, text) = &configs[which % configs.len()];
        let mut words: Vec<String> = text.split_inclusive([' ', '\n']).map(str::to_string).collect();
        for (at, t, replace) in edits {
            let i = at.index(words.len().max(1)).min(words.len());
            if replace && i < words.len() {
                words[i] = format!("{} ", TOKENS[t]);
            } else {
                words.insert(i, format!("{} ", TOKENS[t]));
            }
        }
        check(&words.concat(), name)?;
    }
}

#[test]
fn every_bundled_config_builds() {
    for (name, text) in bundled_configs() {
        let spec = AgentSpec::parse(&text, &name).unwrap_or_else(|e| panic!("{e}"));
        if let Err(e) = registry::build_agent(&spec) {
            // Configs whose plugins live in domain crates (e.g. `ptsp-route`) are checked by those crates.
            assert!(e.message.contains("unknown evaluator"), "{name}: {e}");
        }
    }
}

#[test]
fn runaway_sizes_are_refused() {
    let base = "[agent]\nname = \"rhea\"\n";
    let e = registry::build_agent(&AgentSpec::parse(&format!("population = 1000000\n{base}"), "p.toml").unwrap())
        .err()
        .unwrap();
    assert!(e.to_string().starts_with("p.toml:1:1: population 1000000 is above the maximum"), "{e}");
    let e = registry::build_agent(&AgentSpec::parse(&format!("length = 1000000\n{base}"), "l.toml").unwrap())
        .err()
        .unwrap();
    assert!(e.to_string().contains("length 1000000 is above the maximum"), "{e}");
    let ops = "[[operators]]\nname = \"one-gene-mutation\"\ngenes = 100000000\n";
    let e = registry::build_agent(&AgentSpec::parse(&format!("{base}{ops}"), "g.toml").unwrap()).err().unwrap();
    assert!(e.to_string().starts_with("g.toml:3:1:") && e.to_string().contains("at most 1024"), "{e}");
}
