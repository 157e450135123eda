//! The PTSP forward model: single physics ticks and macro-action advances, each on a copied state.
//!
//! * `ptsp/tick/<map>`: copy a state, then advance it one physics tick (`PtspGame::step`), with actions
//!   drawn beforehand from a fixed stream; throughput in ticks per second. States are taken from a
//!   recorded flight through the map, so walls, collisions and waypoint pick-ups all occur.
//! * `ptsp/macro/<T>`: copy a state, then one `Game::advance` (a macro-action of T ticks, one
//!   forward-model call); throughput in macro-actions per second.
//! * `ptsp/build/<map>`: building the game (distance fields and route) from the map text.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rhea_core::Game;
use rhea_ptsp::{PtspGame, PtspState, bundled_game, bundled_map};

/// States along a random-ish flight (thrust mostly, turning now and then), restarting when it ends.
fn flight(game: &PtspGame, n: usize, rng: &mut ChaCha8Rng) -> Vec<PtspState> {
    let mut s = game.physics().initial_state();
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let a = if rng.random_bool(0.7) { 3 } else { rng.random_range(0..6) };
        for _ in 0..10 {
            game.step(&mut s, a);
            out.push(s);
            if s.over {
                s = game.physics().initial_state();
            }
        }
    }
    out
}

fn ticks(c: &mut Criterion) {
    let mut group = c.benchmark_group("ptsp/tick");
    for map in ["open", "rocks", "dense"] {
        let game = bundled_game(map).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let states = flight(&game, 4096, &mut rng);
        let actions: Vec<u32> = (0..4096).map(|_| rng.random_range(0..6)).collect();
        group.throughput(Throughput::Elements(states.len() as u64));
        group.bench_function(BenchmarkId::from_parameter(map), |b| {
            let mut scratch = states[0];
            b.iter(|| {
                for (s, &a) in states.iter().zip(&actions) {
                    scratch.clone_from(s);
                    game.step(&mut scratch, a);
                    black_box(&scratch);
                }
            })
        });
    }
    group.finish();
}

fn macros(c: &mut Criterion) {
    let mut group = c.benchmark_group("ptsp/macro");
    let base = bundled_game("rocks").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let states = flight(&base, 1024, &mut rng);
    let actions: Vec<u32> = (0..1024).map(|_| rng.random_range(0..6)).collect();
    for t in [5u32, 10, 15, 20] {
        let game = base.with_macro_length(t).unwrap();
        group.throughput(Throughput::Elements(states.len() as u64));
        group.bench_function(BenchmarkId::from_parameter(t), |b| {
            let mut scratch = states[0];
            let mut env = ChaCha8Rng::seed_from_u64(3);
            b.iter(|| {
                for (s, &a) in states.iter().zip(&actions) {
                    scratch.clone_from(s);
                    game.advance(&mut scratch, a, &mut env);
                    black_box(&scratch);
                }
            })
        });
    }
    group.finish();
}

fn build(c: &mut Criterion) {
    let mut group = c.benchmark_group("ptsp/build");
    group.sample_size(10).measurement_time(Duration::from_secs(3));
    for map in ["open", "rocks", "field"] {
        let text = bundled_map(map).unwrap();
        group.bench_function(BenchmarkId::from_parameter(map), |b| {
            b.iter(|| black_box(PtspGame::from_text(text, "bench.map", map).unwrap()))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    targets = ticks, macros, build
}
criterion_main!(benches);
