//! The front-end never panics: random bytes and random mutations of game text give `Ok` or a located error.

use proptest::prelude::*;
use proptest::strategy::ValueTree;
use rhea_vgdl::{VgdlError, parse_actions_file, parse_game, parse_level};

/// A small game in GVGAI's style (written for this test) that mutations start from.
const SEED_GAME: &str = "BasicGame square_size=20 # comment\n\
    \tSpriteSet\n\
    \t\tfloor > Immovable hidden=True\n\
    \t\tmover >\n\
    \t\t\tavatar > MovingAvatar img=a\n\
    \t\t\tcat > RandomNPC speed=0.5 cons=2\n\
    \tLevelMapping\n\
    \t\t. > floor\n\
    \t\tc > floor cat\n\
    \tInteractionSet\n\
    \t\tmover EOS > stepBack\n\
    \t\tcat avatar floor > killSprite scoreChange=1\n\
    \tTerminationSet\n\
    \t\tSpriteCounter stype=cat limit=0 win=True\n";

fn check_located(result: Result<impl Sized, VgdlError>, text: &str) {
    if let Err(e) = result {
        let lines = text.split('\n').count().max(1);
        assert!(e.line >= 1 && e.line <= lines + 1, "{e} (text has {lines} lines)");
        assert!(e.column >= 1, "{e}");
        assert!(!e.message.is_empty());
        assert!(e.to_string().starts_with("f.txt:"), "{e}");
    }
}

/// One edit of a text: insert, delete or replace a char from a VGDL-ish alphabet at some position.
fn mutate(text: &str, edits: &[(usize, u8, char)]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for &(at, kind, c) in edits {
        let at = at % (chars.len() + 1);
        match kind % 3 {
            0 => chars.insert(at, c),
            1 if at < chars.len() => {
                chars.remove(at);
            }
            _ if at < chars.len() => chars[at] = c,
            _ => chars.push(c),
        }
    }
    chars.into_iter().collect()
}

fn vgdl_char() -> impl Strategy<Value = char> {
    prop::sample::select(vec![' ', '\t', '\n', '\r', '>', '=', '#', 'a', 'Z', '1', '.', 'é', '\u{0}', '\u{3000}'])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        check_located(parse_game(&text, "f.txt"), &text);
        check_located(parse_level(&text, "f.txt"), &text);
        check_located(parse_actions_file(&text, "f.txt"), &text);
    }

    #[test]
    fn mutated_games_never_panic(edits in prop::collection::vec((any::<usize>(), any::<u8>(), vgdl_char()), 1..8)) {
        let text = mutate(SEED_GAME, &edits);
        check_located(parse_game(&text, "f.txt"), &text);
    }
}

#[test]
fn the_seed_game_parses() {
    let game = parse_game(SEED_GAME, "f.txt").unwrap();
    assert_eq!(game.all_sprites().len(), 4);
    assert_eq!(game.interactions[1].seconds, ["avatar", "floor"]);
}

#[test]
fn mutations_of_real_games_never_panic() {
    let Some(dir) = std::env::var_os("RHEA_GVGAI_DIR") else {
        eprintln!("notice: RHEA_GVGAI_DIR is unset; skipping mutations of GVGAI games");
        return;
    };
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let edits = prop::collection::vec((any::<usize>(), any::<u8>(), vgdl_char()), 1..6);
    for game in ["aliens", "chase", "modality", "waitforbreakfast"] {
        let text = std::fs::read_to_string(std::path::Path::new(&dir).join(format!("{game}.txt"))).unwrap();
        for _ in 0..100 {
            let e = edits.new_tree(&mut runner).unwrap().current();
            let mutated = mutate(&text, &e);
            check_located(parse_game(&mutated, "f.txt"), &mutated);
        }
    }
}
