//! The project's own versions of the paper's 20 games (`games/`): every game and level loads and survives
//! random play.

mod bundled_common;

use bundled_common::{GAMES, LEVELS, bundled, load_from, random_episode, random_episode_ticks};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rhea_core::Outcome;
use rhea_vgdl::{GameAst, Param, SpriteNode, parse_game};
use std::collections::HashMap;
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

/// Parameters GVGAI uses only to draw sprites; our files leave them out or use their own.
const COSMETIC: [&str; 7] = ["img", "color", "frameRate", "autotiling", "randomtiling", "shrinkfactor", "frameRates"];

fn parse_file(dir: &std::path::Path, game: &str) -> GameAst {
    let name = format!("{game}.txt");
    let text = std::fs::read_to_string(dir.join(&name)).unwrap_or_else(|e| panic!("reading {name}: {e}"));
    parse_game(&text, &name).unwrap_or_else(|e| panic!("{e}"))
}

/// The meaningful parameters of a line, with our sprite names translated to GVGAI's and booleans lower-cased.
fn meaning(params: &[Param], names: &HashMap<String, String>) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = params
        .iter()
        .filter(|p| !COSMETIC.contains(&p.key.as_str()))
        .map(|p| (p.key.clone(), names.get(&p.value).unwrap_or(&p.value).to_lowercase()))
        .collect();
    out.sort();
    out
}

fn same_tree(game: &str, ours: &SpriteNode, theirs: &SpriteNode, names: &HashMap<String, String>) {
    let what = format!("{game}: sprite `{}` (GVGAI `{}`)", ours.name, theirs.name);
    assert_eq!(ours.class, theirs.class, "{what}: class");
    let empty = HashMap::new();
    let theirs_meaning = meaning(&theirs.params, &empty);
    assert_eq!(meaning(&ours.params, names), theirs_meaning, "{what}: parameters");
    assert_eq!(ours.children.len(), theirs.children.len(), "{what}: children");
    for (a, b) in ours.children.iter().zip(&theirs.children) {
        same_tree(game, a, b, names);
    }
}

/// Our games state GVGAI's rules exactly, up to sprite names and drawing-only parameters: the same sprite tree
/// (order, classes, parameters), the same interaction lines in the same order, the same terminations and the
/// same root parameters. Skipped with a notice when `RHEA_GVGAI_DIR` is unset.
#[test]
fn bundled_rules_match_gvgai_up_to_names() {
    let Some(dir) = std::env::var_os("RHEA_GVGAI_DIR").map(PathBuf::from) else {
        eprintln!("notice: RHEA_GVGAI_DIR is unset; skipping the rule comparison with GVGAI's games");
        return;
    };
    for game in GAMES {
        let ours = parse_file(std::path::Path::new(rhea_vgdl::BUNDLED_GAMES_DIR), game);
        let theirs = parse_file(&dir, game);
        let (a, b) = (ours.all_sprites(), theirs.all_sprites());
        assert_eq!(a.len(), b.len(), "{game}: number of sprite types");
        let mut names: HashMap<String, String> =
            a.iter().zip(&b).map(|(x, y)| (x.name.clone(), y.name.clone())).collect();
        for fixed in ["wall", "avatar", "EOS", "TIME"] {
            names.entry(fixed.to_string()).or_insert_with(|| fixed.to_string());
        }
        let rename = |n: &String| names.get(n).cloned().unwrap_or_else(|| n.clone());
        let empty = HashMap::new();
        assert_eq!(meaning(&ours.params, &names), meaning(&theirs.params, &empty), "{game}: root parameters");
        assert_eq!(ours.sprites.len(), theirs.sprites.len(), "{game}: top-level sprites");
        for (x, y) in ours.sprites.iter().zip(&theirs.sprites) {
            same_tree(game, x, y, &names);
        }
        assert_eq!(ours.interactions.len(), theirs.interactions.len(), "{game}: interaction lines");
        for (x, y) in ours.interactions.iter().zip(&theirs.interactions) {
            let what = format!("{game}: interaction at line {}", x.pos.line);
            assert_eq!(rename(&x.first), y.first, "{what}: first sprite");
            assert_eq!(x.seconds.iter().map(rename).collect::<Vec<_>>(), y.seconds, "{what}: other sprites");
            assert_eq!(x.effect, y.effect, "{what}: effect");
            assert_eq!(meaning(&x.params, &names), meaning(&y.params, &empty), "{what}: parameters");
        }
        assert_eq!(ours.terminations.len(), theirs.terminations.len(), "{game}: terminations");
        for (x, y) in ours.terminations.iter().zip(&theirs.terminations) {
            let what = format!("{game}: termination at line {}", x.pos.line);
            assert_eq!(x.class, y.class, "{what}: class");
            assert_eq!(meaning(&x.params, &names), meaning(&y.params, &empty), "{what}: parameters");
        }
    }
}
