//! The VGDL forward model on level 0 of each of the 20 paper games.
//!
//! * `vgdl/copy_advance/<game>`: copy a state into a warm buffer, then one `Game::advance` with a random legal
//!   action: the unit of work of a rolling-horizon or MCTS rollout step. States are taken along a random
//!   playthrough (restarted when a game ends), so spawns, kills and transforms all occur.
//! * `vgdl/advance/<game>`: `Game::advance` alone, playing on from one state (restarted when the game ends).
//!
//! Games load from `RHEA_GVGAI_DIR` when it is set, else from the bundled games (`rhea_vgdl::BUNDLED_GAMES_DIR`);
//! missing games are skipped. Throughput is in forward-model calls per second.

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use rhea_core::Game;
use rhea_vgdl::{State, VgdlGame};

const GAMES: [&str; 20] = rhea_vgdl::PAPER_GAMES;

const STATES: usize = 256;

fn load(name: &str) -> Option<VgdlGame> {
    let dir = std::env::var_os("RHEA_GVGAI_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(rhea_vgdl::BUNDLED_GAMES_DIR));
    let game_path = dir.join(format!("{name}.txt"));
    let level_path = dir.join(format!("{name}_lvl0.txt"));
    let game_text = std::fs::read_to_string(&game_path).ok()?;
    let level_text = std::fs::read_to_string(&level_path).ok()?;
    match VgdlGame::from_sources(
        &game_text,
        &game_path.display().to_string(),
        &level_text,
        &level_path.display().to_string(),
    ) {
        Ok(g) => Some(g),
        Err(e) => {
            eprintln!("skipping {name}: {e}");
            None
        }
    }
}

fn random_action(game: &VgdlGame, state: &State, rng: &mut SmallRng) -> u32 {
    let legal = game.legal_actions(state);
    if rng.random_range(0..=legal.len()) == legal.len() { 0 } else { legal[rng.random_range(0..legal.len())] }
}

/// States along a random playthrough, restarting when the game ends.
fn playthrough(game: &VgdlGame, rng: &mut SmallRng) -> Vec<State> {
    let mut s = game.initial_state(rng);
    let mut out = Vec::with_capacity(STATES);
    while out.len() < STATES {
        let a = random_action(game, &s, rng);
        game.advance(&mut s, a, rng);
        if game.is_over(&s) {
            s = game.initial_state(rng);
        }
        out.push(s.clone());
    }
    out
}

fn copy_advance(c: &mut Criterion) {
    let mut group = c.benchmark_group("vgdl/copy_advance");
    group.throughput(Throughput::Elements(STATES as u64));
    for name in GAMES {
        let Some(game) = load(name) else { continue };
        let mut rng = SmallRng::seed_from_u64(7);
        let states = playthrough(&game, &mut rng);
        let acts: Vec<u32> = states.iter().map(|s| random_action(&game, s, &mut rng)).collect();
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            let mut scratch = states[0].clone();
            b.iter(|| {
                for (s, &a) in states.iter().zip(&acts) {
                    scratch.clone_from(s);
                    game.advance(&mut scratch, a, &mut rng);
                    black_box(&scratch);
                }
            })
        });
    }
    group.finish();
}

fn advance_only(c: &mut Criterion) {
    let mut group = c.benchmark_group("vgdl/advance");
    group.throughput(Throughput::Elements(STATES as u64));
    for name in GAMES {
        let Some(game) = load(name) else { continue };
        let mut rng = SmallRng::seed_from_u64(11);
        let start = game.initial_state(&mut rng);
        let acts: Vec<u32> = (0..STATES).map(|_| random_action(&game, &start, &mut rng)).collect();
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            let mut s = start.clone();
            b.iter(|| {
                for &a in &acts {
                    game.advance(&mut s, a, &mut rng);
                    if game.is_over(&s) {
                        s.clone_from(&start);
                    }
                }
                black_box(&s);
            })
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(1)).sample_size(20);
    targets = copy_advance, advance_only
}
criterion_main!(benches);
