//! Forward-model rate in CPU time: copy a state into a warm buffer, then one `advance`, on level 0 of each game.
//!
//! `cargo run --release -p rhea-vgdl --example fm_rate [DIR]` (DIR defaults to `$RHEA_GVGAI_DIR`, else the
//! bundled games). With `FM_RATE_PASSES=N` it plays a fixed amount of work, for instruction counts under
//! `valgrind --tool=callgrind` or `perf stat -e instructions`, which the machine's load does not change;
//! `FM_RATE_GAMES=aliens,chopper` keeps only the named games. The states are the first 256 of random play,
//! or, with `FM_RATE_FROM=N`, from tick N of random episodes on; `FM_RATE_LEVEL=N` plays level N; and
//! `FM_RATE_EPISODES=DIR` takes 256 states along the episodes `DIR/GAME.actions.txt` (from `rhea play
//! --save-actions`; from tick N with `FM_RATE_FROM`). Criterion (`cargo bench -p rhea-benches --bench vgdl`)
//! measures the same loop in wall-clock time; on a shared machine this CPU-time figure (from
//! `/proc/thread-self/stat`, Linux) is the steadier one.

use std::path::PathBuf;

use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use rhea_core::Game;
use rhea_vgdl::{State, VgdlGame};

const GAMES: [&str; 20] = rhea_vgdl::PAPER_GAMES;

/// This thread's user+system CPU time in seconds (clock ticks of 10 ms).
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").unwrap_or_default();
    let after = stat.rsplit_once(')').map(|(_, r)| r).unwrap_or("");
    let f: Vec<&str> = after.split_whitespace().collect();
    let ticks: f64 =
        f.get(11).and_then(|v| v.parse().ok()).unwrap_or(0.0) + f.get(12).and_then(|v| v.parse().ok()).unwrap_or(0.0);
    ticks / 100.0
}

fn main() {
    // `FM_RATE_PASSES=N` plays exactly N passes over the states instead of one CPU second, so that
    // `valgrind --tool=callgrind` counts the same work on every run (instruction counts do not depend on load).
    let fixed_passes: Option<u64> = std::env::var("FM_RATE_PASSES").ok().and_then(|v| v.parse().ok());
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("RHEA_GVGAI_DIR").map(PathBuf::from))
        .unwrap_or_else(|| PathBuf::from(rhea_vgdl::BUNDLED_GAMES_DIR));
    // `FM_RATE_FROM=N` takes the states from tick N of random episodes on (busier states on games where
    // sprites accumulate, like those a long study episode plays), instead of from the first tick.
    let from: u64 = std::env::var("FM_RATE_FROM").ok().and_then(|v| v.parse().ok()).unwrap_or(0);
    // `FM_RATE_LEVEL=N` plays level N instead of level 0.
    let level: u32 = std::env::var("FM_RATE_LEVEL").ok().and_then(|v| v.parse().ok()).unwrap_or(0);
    // `FM_RATE_EPISODES=DIR` takes the states along `DIR/GAME.actions.txt` (an agent's episode) instead.
    let episodes: Option<PathBuf> = std::env::var_os("FM_RATE_EPISODES").map(PathBuf::from);
    let only: Option<Vec<String>> =
        std::env::var("FM_RATE_GAMES").ok().map(|v| v.split(',').map(|g| g.trim().to_string()).collect());
    println!("| game | copy+advance calls/s (CPU) | sprites copied |");
    println!("|---|---|---|");
    let mut rates = Vec::new();
    for name in GAMES {
        if only.as_ref().is_some_and(|o| !o.iter().any(|g| g == name)) {
            continue;
        }
        let (Ok(gt), Ok(lt)) = (
            std::fs::read_to_string(dir.join(format!("{name}.txt"))),
            std::fs::read_to_string(dir.join(format!("{name}_lvl{level}.txt"))),
        ) else {
            continue;
        };
        let game = match VgdlGame::from_sources(&gt, name, &lt, name) {
            Ok(g) => g,
            Err(e) => {
                eprintln!("skipping {name}: {e}");
                continue;
            }
        };
        let mut rng = SmallRng::seed_from_u64(7);
        if let Some(dir) = &episodes {
            // States along a recorded episode (an agent's, from `rhea play --save-actions`), 256 of them
            // evenly spaced from tick `from` on.
            let path = dir.join(format!("{name}.actions.txt"));
            let Ok(text) = std::fs::read_to_string(&path) else {
                eprintln!("skipping {name}: no action file {}", path.display());
                continue;
            };
            let file = match rhea_vgdl::parse_actions_file(&text, &path.display().to_string()) {
                Ok(f) => f,
                Err(e) => {
                    eprintln!("skipping {name}: {e}");
                    continue;
                }
            };
            let mut along = Vec::new();
            let replayed = rhea_vgdl::replay::replay_observed(&game, &file, None, &mut |s, _| {
                if game.tick(s) >= from && !game.is_over(s) {
                    along.push(s.clone());
                }
            });
            if let Err(e) = replayed {
                eprintln!("skipping {name}: {}: {e}", path.display());
                continue;
            }
            if along.is_empty() {
                eprintln!("skipping {name}: the episode ends before tick {from}");
                continue;
            }
            let states: Vec<State> = (0..256).map(|k| along[k * along.len() / 256].clone()).collect();
            rates.push(measure(&game, name, &states, fixed_passes, &mut rng));
            continue;
        }
        let mut s = game.initial_state(&mut rng);
        let mut states: Vec<State> = Vec::new();
        // Random episodes that end before `from` are played again (a bounded number of ticks).
        let mut budget = 256 + 10_000 * from.max(1);
        while states.len() < 256 && budget > 0 {
            budget -= 1;
            let legal = game.legal_actions(&s);
            let a = legal[rng.random_range(0..legal.len())];
            game.advance(&mut s, a, &mut rng);
            if game.is_over(&s) {
                s = game.initial_state(&mut rng);
            }
            if game.tick(&s) >= from {
                states.push(s.clone());
            }
        }
        if states.is_empty() {
            eprintln!("skipping {name}: no random episode reached tick {from}");
            continue;
        }
        rates.push(measure(&game, name, &states, fixed_passes, &mut rng));
    }
    rates.sort_by(f64::total_cmp);
    if !rates.is_empty() {
        println!("median: {:.0} K calls/s", rates[rates.len() / 2] / 1000.0);
    }
}

/// Copy+advance calls per CPU second on `states` (one pass copies each into a warm buffer and advances it),
/// printed as a table row.
fn measure(game: &VgdlGame, name: &str, states: &[State], fixed_passes: Option<u64>, rng: &mut SmallRng) -> f64 {
    let moving: usize = states.iter().map(|s| s.sprites().len()).sum::<usize>() / states.len();
    let mut scratch = states[0].clone();
    let start = cpu_seconds();
    let mut calls = 0u64;
    let mut passes = 0u64;
    while fixed_passes.map_or(cpu_seconds() - start < 1.0, |n| passes < n) {
        passes += 1;
        for (i, st) in states.iter().enumerate() {
            scratch.clone_from(st);
            let legal = game.legal_actions(&scratch);
            let a = legal[i % legal.len()];
            game.advance(&mut scratch, a, rng);
            std::hint::black_box(&scratch);
        }
        calls += states.len() as u64;
    }
    let rate = calls as f64 / (cpu_seconds() - start);
    println!("| {name} | {:.0} K | {moving} |", rate / 1000.0);
    rate
}
