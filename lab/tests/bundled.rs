//! The bundled experiment files parse, expand to the grids they describe, and their games load.

use std::path::Path;

use rhea_lab::domains::{AnyGame, GameOptions};
use rhea_lab::experiment::Experiment;
use rhea_lab::runner;

fn load(name: &str) -> Experiment {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/experiments").join(name);
    Experiment::load(&path).unwrap_or_else(|e| panic!("{name}: {e:#}"))
}

#[test]
fn paper_study_is_the_full_grid() {
    let e = load("paper-2017.toml");
    let runs = runner::expand(&e);
    // 4 algorithms x 6 configurations x 20 games x 5 levels x 20 runs.
    assert_eq!(runs.len(), 48_000);
    runner::check_unique(&runs).unwrap();
    let labels: std::collections::BTreeSet<&str> = e.variants.iter().map(|v| v.label.as_str()).collect();
    assert_eq!(labels.into_iter().collect::<Vec<_>>(), ["A-Vanilla", "B-1SLA-S", "C-MCTS-S", "D-MCTS"]);
    assert!(e.variants.iter().all(|v| v.spec.budget == 900 && v.spec.length.is_some()));
    let configs: std::collections::BTreeSet<String> = e.variants.iter().map(|v| v.config()).collect();
    assert_eq!(configs.len(), 6);
}

#[test]
fn quick_experiment_loads_every_game() {
    let e = load("quick.toml");
    let runs = runner::expand(&e);
    assert_eq!(runs.len(), 192);
    for g in &e.games {
        for &l in &e.levels {
            AnyGame::resolve(g, l, &GameOptions::default()).unwrap_or_else(|err| panic!("{g} level {l}: {err:#}"));
        }
    }
}
