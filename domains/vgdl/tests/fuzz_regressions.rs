//! Every input the fuzzers (fuzz/, see docs/fuzzing.md) ever crashed on, kept as a regression test:
//! each file in `fuzz_regressions/` is a game (`game-*.txt`, played on a fixed level) or a level
//! (`level-*.txt`, for a fixed game). It must load or fail with a located error, and play 50 ticks.

use std::path::Path;

use rhea_core::Game;
use rhea_vgdl::{JavaRandom, VgdlGame};

const LEVEL: &str = "wwwwwwww\nwA  1 2w\nw 3  4 w\nwwwwwwww\n";
const GAME: &str = "BasicGame\n  SpriteSet\n    goal > Immovable\n    rock > Passive\n    bat > RandomNPC\n  InteractionSet\n    avatar wall > stepBack\n    rock avatar > bounceForward\n    rock wall > undoAll\n    bat wall > stepBack\n    goal avatar > killSprite scoreChange=1\n  LevelMapping\n    g > goal\n    r > rock\n    b > bat\n  TerminationSet\n    SpriteCounter stype=goal limit=0 win=True\n";

fn check(game_text: &str, level_text: &str, name: &str) {
    match VgdlGame::from_sources(game_text, "fuzz.txt", level_text, "fuzz_lvl0.txt") {
        Ok(game) => {
            let mut rng = JavaRandom::new(7);
            let mut s = game.initial_state(&mut rng);
            for t in 0..50usize {
                let acts = game.legal_actions(&s).to_vec();
                let a = if acts.is_empty() { game.nil_action().unwrap_or(0) } else { acts[t % acts.len()] };
                game.advance(&mut s, a, &mut rng);
            }
        }
        Err(e) => assert!(e.line >= 1 && e.column >= 1, "{name}: error without a location: {e}"),
    }
}

#[test]
fn fuzz_findings_stay_fixed() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).map(|e| e.path()).collect();
    files.sort();
    let mut failures = Vec::new();
    for f in &files {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        let text = String::from_utf8_lossy(&std::fs::read(f).unwrap()).into_owned();
        let r = std::panic::catch_unwind(|| {
            if name.starts_with("level-") { check(GAME, &text, &name) } else { check(&text, LEVEL, &name) }
        });
        if let Err(p) = r {
            let msg = p.downcast_ref::<String>().cloned().or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()));
            failures.push(format!("{name}: {}", msg.unwrap_or_default()));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} fuzz regressions fail:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}

#[test]
fn a_level_past_gvgai_sprite_limit_is_a_located_error() {
    let row: String = "w".repeat(120);
    let level = format!("A{}\n{}", &row[1..], format!("{row}\n").repeat(90));
    let e = VgdlGame::from_sources(GAME, "fixed.txt", &level, "big_lvl0.txt").unwrap_err();
    assert_eq!(e.file, "big_lvl0.txt");
    assert!(e.message.contains("more than 10000 sprites"), "{e}");
    assert!(e.line > 1, "{e}");
}
