//! The front-end against GVGAI's own 20 games and their levels (GPL-3.0 fixtures, read from `$RHEA_GVGAI_DIR`;
//! the test prints a notice and passes when the variable is unset).

use rhea_vgdl::{GameAst, parse_game, parse_level};
use std::path::PathBuf;

const GAMES: [&str; 20] = rhea_vgdl::PAPER_GAMES;

fn gvgai_dir() -> Option<PathBuf> {
    match std::env::var_os("RHEA_GVGAI_DIR") {
        Some(dir) => Some(PathBuf::from(dir)),
        None => {
            eprintln!("notice: RHEA_GVGAI_DIR is unset; skipping the GVGAI corpus test");
            None
        }
    }
}

fn load(dir: &std::path::Path, game: &str) -> GameAst {
    let name = format!("{game}.txt");
    let text = std::fs::read_to_string(dir.join(&name)).unwrap_or_else(|e| panic!("reading {name}: {e}"));
    parse_game(&text, &name).unwrap_or_else(|e| panic!("{e}"))
}

/// (sprite nodes incl. parents, mappings, interaction lines, terminations).
fn counts(game: &GameAst) -> (usize, usize, usize, usize) {
    (game.all_sprites().len(), game.mappings.len(), game.interactions.len(), game.terminations.len())
}

#[test]
fn all_twenty_games_and_levels_parse() {
    let Some(dir) = gvgai_dir() else { return };
    for game in GAMES {
        let ast = load(&dir, game);
        let (sprites, mappings, interactions, terminations) = counts(&ast);
        println!(
            "{game}: {sprites} sprites, {mappings} mappings, {interactions} interactions, {terminations} terminations"
        );
        assert_eq!(ast.class, "BasicGame", "{game}");
        assert!((3..=40).contains(&sprites), "{game}: {sprites} sprites");
        assert!((1..=20).contains(&mappings), "{game}: {mappings} mappings");
        assert!((3..=60).contains(&interactions), "{game}: {interactions} interactions");
        assert!((1..=5).contains(&terminations), "{game}: {terminations} terminations");
        for level in 0..5 {
            let name = format!("{game}_lvl{level}.txt");
            let text = std::fs::read_to_string(dir.join(&name)).unwrap_or_else(|e| panic!("reading {name}: {e}"));
            let grid = parse_level(&text, &name).unwrap_or_else(|e| panic!("{e}"));
            assert!(grid.width >= 3 && grid.height >= 3, "{name}: {}x{}", grid.width, grid.height);
            // Every non-space level char is mapped by the game (or is a GVGAI default).
            for row in &grid.rows {
                for &c in row {
                    let mapped = c == ' ' || c == 'w' || c == 'A' || ast.mappings.iter().any(|m| m.ch == c);
                    assert!(mapped, "{name}: unmapped char {c:?}");
                }
            }
        }
    }
}

#[test]
fn aliens_matches_the_file_by_hand() {
    let Some(dir) = gvgai_dir() else { return };
    let ast = load(&dir, "aliens");
    assert_eq!(counts(&ast), (12, 5, 9, 2));
    assert_eq!(ast.param("square_size").map(|p| p.value.as_str()), Some("32"));
    let top: Vec<&str> = ast.sprites.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(top, ["background", "base", "avatar", "missile", "alien", "portal"]);
    // `portalSlow`/`portalFast` are indented with 8 spaces and a TAB (column 10) under `portal` (column 9).
    let portal = &ast.sprites[5];
    assert_eq!(portal.class, None);
    let kids: Vec<(&str, Option<&str>)> =
        portal.children.iter().map(|c| (c.name.as_str(), c.class.as_deref())).collect();
    assert_eq!(kids, [("portalSlow", Some("SpawnPoint")), ("portalFast", Some("SpawnPoint"))]);
    assert_eq!(portal.children[0].pos.column, 10);
    let sam = &ast.sprites[3].children[0];
    assert_eq!((sam.name.as_str(), sam.class.as_deref()), ("sam", None));
    let keys: Vec<(&str, &str)> = sam.params.iter().map(|p| (p.key.as_str(), p.value.as_str())).collect();
    assert_eq!(keys, [("orientation", "UP"), ("color", "BLUE"), ("singleton", "True"), ("img", "oryx/bullet1")]);
    let m = &ast.mappings[1];
    assert_eq!((m.ch, m.sprites.as_slice()), ('0', ["background".to_string(), "base".to_string()].as_slice()));
    let last = ast.interactions.last().unwrap();
    assert_eq!(
        (last.first.as_str(), last.seconds.as_slice(), last.effect.as_str()),
        ("alien", &["sam".to_string()][..], "killSprite")
    );
    assert_eq!(last.params[0].key, "scoreChange");
    assert_eq!(ast.interactions[0].seconds, ["EOS"]);
    assert_eq!(ast.terminations[1].class, "MultiSpriteCounter");
}

#[test]
fn chase_and_hungrybirds_match_the_files_by_hand() {
    let Some(dir) = gvgai_dir() else { return };
    let chase = load(&dir, "chase");
    assert_eq!(counts(&chase), (7, 4, 6, 2));
    let goat = &chase.sprites[2];
    assert_eq!((goat.name.as_str(), goat.class.as_deref(), goat.children.len()), ("goat", None, 2));
    let first = &chase.interactions[0];
    assert_eq!((first.first.as_str(), first.seconds.clone()), ("goat", vec!["wall".to_string(), "goat".to_string()]));
    assert_eq!(first.sprite_pos.len(), 2);
    assert_eq!(first.effect, "stepBack");

    let birds = load(&dir, "hungrybirds");
    assert_eq!(counts(&birds), (6, 5, 5, 2));
    let time = &birds.interactions[0];
    assert_eq!((time.seconds[0].as_str(), time.effect.as_str()), ("TIME", "subtractHealthPoints"));
    let params: Vec<(&str, &str)> = time.params.iter().map(|p| (p.key.as_str(), p.value.as_str())).collect();
    assert_eq!(params, [("timer", "15"), ("repeating", "True")]);
    let bank = birds.mappings.iter().find(|m| m.ch == 'f').unwrap();
    assert_eq!(bank.sprites, ["foodbank", "food", "food", "food", "floor"]);
}
