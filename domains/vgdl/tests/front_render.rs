//! The terminal and RGB renderers on a tiny game of our own and on GVGAI's aliens (when `$RHEA_GVGAI_DIR` is set).

use rand::RngCore;
use rhea_core::Game;
use rhea_vgdl::render::{FILLER_GLYPH, Look, TextOptions};
use rhea_vgdl::{JavaRandom, VgdlGame};

const TINY: &str = "BasicGame square_size=10\n  SpriteSet\n    floor > Immovable color=GREEN\n    \
                    coin > Immovable color=GOLD shrinkfactor=0.5 img=coin\n    ghost > Immovable invisible=True\n  \
                    InteractionSet\n    avatar wall > stepBack\n    coin avatar > killSprite scoreChange=1\n  \
                    LevelMapping\n    . > floor\n    c > floor coin\n    g > floor ghost\n    A > floor avatar\n  \
                    TerminationSet\n    SpriteCounter stype=coin limit=0 win=True\n";
const TINY_LEVEL: &str = "wwwwww\nwA.cgw\nw....w\nwwwwww\n";

fn tiny() -> VgdlGame {
    VgdlGame::from_sources(TINY, "tiny.txt", TINY_LEVEL, "tiny_lvl0.txt").unwrap()
}

#[test]
fn text_board_legend_and_status() {
    let game = tiny();
    let look = Look::new(&game);
    let options = TextOptions { ansi: false, legend: true, status: true };
    let text = look.text(&game, game.initial(), &options);
    // The floor covers most cells, so it is the filler; the invisible ghost is not drawn (the floor shows).
    assert_eq!(
        text,
        "wwwwww\nwA.c.w\nw....w\nwwwwww\nlegend: w wall  . floor  c coin  A avatar\ntick -1  score 0  playing\n"
    );
    assert_eq!(look.glyph(game.def().type_id("floor").unwrap()), FILLER_GLYPH);
}

#[test]
fn text_follows_the_game_and_reports_the_win() {
    let game = tiny();
    let look = Look::new(&game);
    let mut rng = JavaRandom::new(1);
    let mut state = game.initial_state(&mut rng);
    let right = rhea_vgdl::actions::RIGHT;
    assert!(game.legal_actions(&state).contains(&right));
    game.advance(&mut state, right, &mut rng);
    game.advance(&mut state, right, &mut rng);
    let text = look.text(&game, &state, &TextOptions { ansi: false, legend: false, status: true });
    assert_eq!(text, "wwwwww\nw..A.w\nw....w\nwwwwww\ntick 1  score 1  WINS\n");
}

#[test]
fn ansi_text_colours_cells_and_resets_each_line() {
    let game = tiny();
    let look = Look::new(&game);
    let text = look.text(&game, game.initial(), &TextOptions::terminal());
    let board: Vec<&str> = text.lines().take(4).collect();
    for line in &board {
        assert!(line.starts_with("\x1b[48;2;"), "{line:?}");
        assert!(line.ends_with("\x1b[0m"), "{line:?}");
    }
    // GOLD = (250, 212, 0) as the coin cell's background, with black text on it.
    assert!(board[1].contains("\x1b[48;2;250;212;0m\x1b[38;2;0;0;0mc"), "{:?}", board[1]);
    let stripped: String = strip_ansi(&text);
    assert_eq!(stripped, look.text(&game, game.initial(), &TextOptions { ansi: false, legend: true, status: true }));
}

fn strip_ansi(s: &str) -> String {
    let mut out = String::new();
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        if c == '\x1b' {
            for c in chars.by_ref() {
                if c == 'm' {
                    break;
                }
            }
        } else {
            out.push(c);
        }
    }
    out
}

#[test]
fn frame_has_flat_colours_scaled_sprites_and_fixed_size() {
    let game = tiny();
    let look = Look::new(&game);
    let frame = look.frame(&game, game.initial(), 6);
    assert_eq!((frame.width, frame.height), (36, 24));
    assert_eq!(frame.rgb.len(), 36 * 24 * 3);
    let wall = look.color(game.def().type_id("wall").unwrap());
    let floor = look.color(game.def().type_id("floor").unwrap());
    assert_eq!(frame.pixel(0, 0), Some(wall));
    assert_eq!(floor, [0, 200, 0]);
    // Cell (2,1) is floor only; cell (4,1) holds the invisible ghost, so it shows the floor too.
    assert_eq!(frame.pixel(2 * 6 + 3, 6 + 3), Some(floor));
    assert_eq!(frame.pixel(4 * 6 + 3, 6 + 3), Some(floor));
    // The coin covers the floor under it (drawn later), over its whole cell: sprite rects are full cells in
    // GVGAI, `shrinkfactor` only changes the image.
    let coin = [250, 212, 0];
    assert_eq!(frame.pixel(3 * 6 + 3, 6 + 3), Some(coin));
    assert_eq!(frame.pixel(3 * 6, 6), Some(coin));
    assert_eq!(frame.pixel(3 * 6 - 1, 6), Some(floor));
    // Frames are deterministic and capped in size.
    assert_eq!(frame, look.frame(&game, game.initial(), 6));
    let huge = look.frame(&game, game.initial(), 100_000);
    assert!(huge.width <= rhea_vgdl::render::MAX_FRAME_SIDE && huge.height <= rhea_vgdl::render::MAX_FRAME_SIDE);
    assert_eq!(look.frame(&game, game.initial(), 0).width, 6);
}

#[test]
fn aliens_renders_every_cell_and_unique_glyphs() {
    let Some(dir) = std::env::var_os("RHEA_GVGAI_DIR") else {
        eprintln!("notice: RHEA_GVGAI_DIR is unset; skipping the aliens render test");
        return;
    };
    let dir = std::path::Path::new(&dir);
    let text = std::fs::read_to_string(dir.join("aliens.txt")).unwrap();
    let level = std::fs::read_to_string(dir.join("aliens_lvl0.txt")).unwrap();
    let game = VgdlGame::from_sources(&text, "aliens.txt", &level, "aliens_lvl0.txt").unwrap();
    let look = Look::new(&game);
    let legend = look.legend();
    let glyphs: Vec<char> = legend.split("  ").map(|item| item.chars().next().unwrap()).collect();
    let mut unique = glyphs.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), glyphs.len(), "{legend}");
    assert!(legend.contains("A avatar") && legend.contains(". background"), "{legend}");
    let mut rng = JavaRandom::new(1001);
    let mut state = game.initial_state(&mut rng);
    for _ in 0..30 {
        let actions = game.legal_actions(&state);
        let a = actions[(rng.next_u32() as usize) % actions.len()];
        game.advance(&mut state, a, &mut rng);
    }
    let board = look.text(&game, &state, &TextOptions::plain());
    let (w, h) = game.grid_size();
    assert_eq!(board.lines().count(), h);
    assert!(board.lines().all(|l| l.chars().count() == w));
    assert_eq!(board.matches('A').count(), 1, "{board}");
    let frame = look.frame(&game, &state, 4);
    assert_eq!((frame.width as usize, frame.height as usize), (w * 4, h * 4));
}

#[test]
fn all_twenty_gvgai_games_render_with_unique_glyphs() {
    let Some(dir) = std::env::var_os("RHEA_GVGAI_DIR") else {
        eprintln!("notice: RHEA_GVGAI_DIR is unset; skipping the 20-game render test");
        return;
    };
    let dir = std::path::Path::new(&dir);
    let games = rhea_vgdl::PAPER_GAMES;
    for name in games {
        let text = std::fs::read_to_string(dir.join(format!("{name}.txt"))).unwrap();
        let level = std::fs::read_to_string(dir.join(format!("{name}_lvl0.txt"))).unwrap();
        let game = VgdlGame::from_sources(&text, name, &level, "lvl0").unwrap();
        let look = Look::new(&game);
        let legend = look.legend();
        let glyphs: Vec<char> = legend.split("  ").map(|item| item.chars().next().unwrap()).collect();
        let mut unique = glyphs.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), glyphs.len(), "{name}: {legend}");
        assert!(!glyphs.contains(&rhea_vgdl::render::UNKNOWN_GLYPH), "{name}: {legend}");
        if let Some(wall) = game.def().type_id("wall") {
            assert_eq!(look.glyph(wall), 'w', "{name}: {legend}");
        }
        let board = look.text(&game, game.initial(), &TextOptions::plain());
        let (w, h) = game.grid_size();
        assert_eq!(board.lines().count(), h, "{name}");
        assert!(board.lines().all(|l| l.chars().count() == w), "{name}");
        assert_eq!(board.matches('A').count(), 1, "{name}: one avatar on level 0\n{board}");
        let frame = look.frame(&game, game.initial(), 5);
        assert_eq!((frame.width as usize, frame.height as usize), (w * 5, h * 5), "{name}");
    }
}
