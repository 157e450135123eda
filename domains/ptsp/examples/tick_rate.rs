//! Measures single-tick copy+advance throughput per core in CPU time (immune to other processes
//! sharing the machine), on flights through bundled maps.
//!
//! `cargo run --release -p rhea-ptsp --example tick_rate`

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rhea_ptsp::{PtspGame, PtspState, bundled_game};

/// This thread's user + system CPU time in seconds (Linux `/proc/thread-self/stat`, 100 Hz ticks).
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").unwrap_or_default();
    let after = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<&str> = after.split_whitespace().collect();
    let t = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
    (t(11) + t(12)) / 100.0
}

fn flight(game: &PtspGame, n: usize, thrust: f64, rng: &mut ChaCha8Rng) -> Vec<PtspState> {
    let mut s = game.physics().initial_state();
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let a = if rng.random_bool(thrust) { 3 } else { rng.random_range(0..6) };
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

fn main() {
    for map in ["open", "rocks", "field"] {
        let text = rhea_ptsp::bundled_map(map).unwrap_or_default();
        let t0 = cpu_seconds();
        let n = 20;
        for _ in 0..n {
            std::hint::black_box(PtspGame::from_text(text, "m.map", map).unwrap());
        }
        println!("build {map}: {:.1} ms CPU", (cpu_seconds() - t0) / n as f64 * 1e3);
    }
    for map in ["open", "rocks", "dense"] {
        let game = bundled_game(map).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let states = flight(&game, 4096, 0.7, &mut rng);
        let walls = states.iter().filter(|s| s.collided).count();
        let actions: Vec<u32> = (0..4096).map(|_| rng.random_range(0..6)).collect();
        let rounds = 3000;
        let t0 = cpu_seconds();
        let mut scratch = states[0];
        let mut sum = 0.0;
        for _ in 0..rounds {
            for (s, &a) in states.iter().zip(&actions) {
                scratch.clone_from(s);
                game.step(&mut scratch, a);
                sum += scratch.pos[0];
            }
        }
        let secs = cpu_seconds() - t0;
        let n = (rounds * states.len()) as f64;
        println!(
            "{map}: {:.1} M ticks/s per core ({:.0} ns/tick; {walls} of 4096 states colliding) [{sum:.0}]",
            n / secs / 1e6,
            secs / n * 1e9
        );
    }
}
