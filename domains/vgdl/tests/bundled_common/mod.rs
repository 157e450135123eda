//! Helpers shared by the bundled-games tests.
#![allow(dead_code)]

use rand::{Rng, RngCore};
use rhea_core::{Action, Game, Outcome};
use rhea_vgdl::{BUNDLED_GAMES_DIR, VgdlGame};
use std::path::Path;

/// The paper's 20 games, in the order of its table.
pub const GAMES: [&str; 20] = rhea_vgdl::PAPER_GAMES;

/// Levels per game.
pub const LEVELS: usize = 5;

fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("reading {}: {e}", dir.join(name).display()))
}

/// Loads `<game>.txt` with `<game>_lvl<level>.txt` from `dir`.
pub fn load_from(dir: &Path, game: &str, level: usize) -> VgdlGame {
    let game_file = format!("{game}.txt");
    let level_file = format!("{game}_lvl{level}.txt");
    VgdlGame::from_sources(&read(dir, &game_file), &game_file, &read(dir, &level_file), &level_file)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Loads one of our bundled games on one of its levels.
pub fn bundled(game: &str, level: usize) -> VgdlGame {
    load_from(Path::new(BUNDLED_GAMES_DIR), game, level)
}

/// Our bundled game's rules on a level given as text (for scripted tests).
pub fn bundled_on(game: &str, level_text: &str) -> VgdlGame {
    let game_file = format!("{game}.txt");
    let text = read(Path::new(BUNDLED_GAMES_DIR), &game_file);
    VgdlGame::from_sources(&text, &game_file, level_text, "test_level.txt").unwrap_or_else(|e| panic!("{e}"))
}

/// A uniformly random action among the legal ones and the no-op (GVGAI's random agents see both).
pub fn random_action(game: &VgdlGame, state: &<VgdlGame as Game>::State, rng: &mut dyn RngCore) -> Action {
    let legal = game.legal_actions(state);
    let n = legal.len() + 1;
    let i = rng.random_range(0..n);
    if i < legal.len() { legal[i] } else { game.nil_action().unwrap_or(0) }
}

/// Plays `ticks` random ticks, starting a new episode whenever one ends; returns (ticks played, episodes).
pub fn random_episode_ticks(game: &VgdlGame, ticks: usize, rng: &mut dyn RngCore) -> (usize, usize) {
    let mut state = game.initial_state(rng);
    let mut episodes = 1;
    let mut played = 0;
    while played < ticks {
        if game.is_over(&state) {
            state = game.initial_state(rng);
            episodes += 1;
        }
        let action = random_action(game, &state, rng);
        let before = game.tick(&state);
        game.advance(&mut state, action, rng);
        assert!(game.tick(&state) > before || game.is_over(&state), "{}: the tick did not advance", game.name());
        assert!(game.score(&state).is_finite(), "{}: score is not finite", game.name());
        played += 1;
    }
    (played, episodes)
}

/// One random-agent episode capped at GVGAI's 2000 ticks; returns its outcome (a timeout is a loss).
pub fn random_episode(game: &VgdlGame, rng: &mut dyn RngCore) -> Outcome {
    let mut state = game.initial_state(rng);
    for _ in 0..=2000 {
        if game.is_over(&state) {
            break;
        }
        let action = random_action(game, &state, rng);
        game.advance(&mut state, action, rng);
    }
    game.outcome(&state)
}

/// Plays an action plan (a string of `U D L R S .` = up, down, left, right, use, nil), stopping early when
/// the game ends; returns the final state.
pub fn play_plan(game: &VgdlGame, plan: &str, rng: &mut dyn RngCore) -> <VgdlGame as Game>::State {
    use rhea_vgdl::actions::{DOWN, LEFT, NIL, RIGHT, UP, USE};
    let mut state = game.initial_state(rng);
    for c in plan.chars().filter(|c| !c.is_whitespace()) {
        if game.is_over(&state) {
            break;
        }
        let action = match c {
            'U' => UP,
            'D' => DOWN,
            'L' => LEFT,
            'R' => RIGHT,
            'S' => USE,
            '.' => NIL,
            other => panic!("unknown plan step {other:?}"),
        };
        game.advance(&mut state, action, rng);
    }
    state
}
