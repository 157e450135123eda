//! The project's own versions of the paper's 20 games (`games/`): every game and level loads and survives
//! random play.

mod bundled_common;

use bundled_common::{GAMES, LEVELS, bundled, load_from, random_episode, random_episode_ticks};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rhea_core::Outcome;
use std::path::PathBuf;

/// Every level plays 2000 ticks of random actions (restarting an episode when it ends) without the engine
/// reporting an error or the state losing its avatar bookkeeping.
#[test]
fn every_bundled_level_loads_and_plays_2000_random_ticks() {
    for game in GAMES {
        for level in 0..LEVELS {
            let g = bundled(game, level);
            let mut rng = ChaCha8Rng::seed_from_u64(0x5eed_0000 + level as u64);
            let (ticks, episodes) = random_episode_ticks(&g, 2000, &mut rng);
            assert_eq!(ticks, 2000, "{game} lvl{level}");
            assert!(episodes >= 1, "{game} lvl{level}");
        }
    }
}

/// How far our random-agent win rate may be from the same agent's on GVGAI's version of a game (absolute,
/// over 100 episodes each). With 100 episodes per side the standard error of the difference is at most 0.07,
/// so 0.15 is about two standard errors: a larger gap means our levels play differently.
const RANDOM_RATE_BAND: f64 = 0.15;

/// Random-agent win rate over 20 episodes on each of the 5 levels (100 episodes), seeds fixed per episode.
fn random_win_rate(load: impl Fn(usize) -> rhea_vgdl::VgdlGame) -> f64 {
    let mut wins = 0;
    for level in 0..LEVELS {
        let game = load(level);
        for run in 0..20u64 {
            let mut rng = ChaCha8Rng::seed_from_u64(0xbead_0000 + 100 * run + level as u64);
            if random_episode(&game, &mut rng) == Outcome::Win {
                wins += 1;
            }
        }
    }
    f64::from(wins) / (20.0 * LEVELS as f64)
}

/// A random agent wins our version of each game about as often as GVGAI's (see `games/README.md` for the
/// measured numbers). Skipped with a notice when `RHEA_GVGAI_DIR` is unset.
#[test]
fn random_agent_win_rate_is_within_the_band_of_gvgai() {
    let Some(dir) = std::env::var_os("RHEA_GVGAI_DIR").map(PathBuf::from) else {
        eprintln!("notice: RHEA_GVGAI_DIR is unset; skipping the random-agent comparison with GVGAI's games");
        return;
    };
    let mut failures = Vec::new();
    for game in GAMES {
        let ours = random_win_rate(|level| bundled(game, level));
        let theirs = random_win_rate(|level| load_from(&dir, game, level));
        println!("random win rate {game}: ours {ours:.2}, GVGAI {theirs:.2}");
        if (ours - theirs).abs() > RANDOM_RATE_BAND {
            failures.push(format!("{game}: ours {ours:.2} vs GVGAI {theirs:.2}"));
        }
    }
    assert!(failures.is_empty(), "outside the band of {RANDOM_RATE_BAND}: {failures:?}");
}
