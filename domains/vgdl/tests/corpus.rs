//! Every one of the 20 GVGAI games and its 100 levels parses, builds and plays to the end (at most 2000
//! ticks) with random actions, without an error or a panic. Needs `RHEA_GVGAI_DIR` (the GPL games are not
//! part of the repository); skipped with a notice when it is unset.

use std::path::PathBuf;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rhea_core::Game;
use rhea_vgdl::VgdlGame;

const GAMES: [&str; 20] = rhea_vgdl::PAPER_GAMES;

#[test]
fn all_games_and_levels_load_and_play() {
    let Some(dir) = std::env::var_os("RHEA_GVGAI_DIR").map(PathBuf::from) else {
        println!("skipped: set RHEA_GVGAI_DIR to GVGAI's examples/gridphysics folder");
        return;
    };
    let mut rng = ChaCha8Rng::seed_from_u64(2017);
    let mut played = 0;
    let mut total_ticks = 0;
    for name in GAMES {
        let gpath = dir.join(format!("{name}.txt"));
        let gtext = std::fs::read_to_string(&gpath).unwrap_or_else(|e| panic!("{}: {e}", gpath.display()));
        for level in 0..5 {
            let lpath = dir.join(format!("{name}_lvl{level}.txt"));
            let ltext = std::fs::read_to_string(&lpath).unwrap_or_else(|e| panic!("{}: {e}", lpath.display()));
            let game =
                VgdlGame::from_sources(&gtext, &gpath.display().to_string(), &ltext, &lpath.display().to_string())
                    .unwrap_or_else(|e| panic!("{e}"));
            let mut s = game.initial_state(&mut rng);
            let mut ticks = 0;
            while !game.is_over(&s) {
                let legal = game.legal_actions(&s);
                let a = if rng.random_bool(0.2) { 0 } else { legal[rng.random_range(0..legal.len())] };
                game.advance(&mut s, a, &mut rng);
                ticks += 1;
                assert!(ticks <= 2001, "{name} level {level} ran past the tick limit");
            }
            assert!(game.tick(&s) <= 2001);
            total_ticks += ticks;
            played += 1;
        }
    }
    println!("played 100 levels, {total_ticks} ticks");
    assert_eq!(played, 100);
}
