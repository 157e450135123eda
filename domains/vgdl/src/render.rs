//! Watching games: a VGDL state drawn as terminal text or as a small RGB frame. No IO happens here.
//!
//! Build one [`Look`] per game (it fixes each type's glyph and colour, so they stay the same for the whole
//! episode), then draw any state of that game with it:
//!
//! ```
//! use rhea_vgdl::VgdlGame;
//! use rhea_vgdl::render::{Look, TextOptions};
//!
//! let game = VgdlGame::from_sources(
//!     "BasicGame\n  SpriteSet\n    floor > Immovable color=GREEN\n    goal > Immovable color=GOLD\n  \
//!      InteractionSet\n    avatar wall > stepBack\n  LevelMapping\n    . > floor\n    g > floor goal\n  \
//!      TerminationSet\n    SpriteCounter stype=goal limit=0 win=True\n",
//!     "tiny.txt",
//!     "wwwww\nwA.gw\nw...w\nwwwww\n",
//!     "tiny_lvl0.txt",
//! )
//! .unwrap();
//! let look = Look::new(&game);
//! let text = look.text(&game, game.initial(), &TextOptions::plain());
//! assert_eq!(text.lines().take(4).collect::<Vec<_>>(), ["wwwww", "wA.gw", "w...w", "wwwww"]);
//! let frame = look.frame(&game, game.initial(), 4);
//! assert_eq!((frame.width, frame.height, frame.rgb.len()), (20, 16, 20 * 16 * 3));
//! ```
//!
//! Both renderers draw sprites in GVGAI's draw order, so a later (upper) sprite covers an earlier one, and skip
//! `invisible=True` types as GVGAI does (`hidden=True` types are drawn: hidden only affects observations).

use crate::game::{SpriteView, VgdlGame};
use crate::state::{State, Winner};

/// The largest side, in pixels, of a frame from [`Look::frame`]; larger requests get fewer pixels per cell.
pub const MAX_FRAME_SIDE: u32 = 4096;

/// The glyph of the background type (the type that covers most of the level, see [`Look::new`]).
pub const FILLER_GLYPH: char = '.';

/// The glyph of a type that could not get a unique one (only with more types than printable glyphs).
pub const UNKNOWN_GLYPH: char = '?';

/// Colours of types without a VGDL `color`, picked by a hash of the type name so they are stable across runs.
const PALETTE: [[u8; 3]; 12] = [
    [230, 25, 75],
    [60, 180, 75],
    [255, 225, 25],
    [67, 99, 216],
    [245, 130, 49],
    [145, 30, 180],
    [66, 212, 244],
    [240, 50, 230],
    [191, 239, 69],
    [250, 190, 212],
    [70, 153, 144],
    [154, 99, 36],
];

/// Frame pixels where no sprite is drawn.
const FRAME_BACKGROUND: [u8; 3] = [0, 0, 0];

/// A background type must cover at least this share of the level's cells (in percent) to be drawn as
/// [`FILLER_GLYPH`].
const FILLER_MIN_PERCENT: usize = 25;

/// The per-game choice of glyphs and colours, made once so every frame of an episode looks the same.
#[derive(Clone, Debug)]
pub struct Look {
    names: Vec<String>,
    glyphs: Vec<char>,
    colors: Vec<[u8; 3]>,
    /// Drawable types (in the draw order and not invisible), in draw order: the legend's order.
    legend: Vec<u16>,
    /// `drawn[t]`: type `t` is in `legend`.
    drawn: Vec<bool>,
}

/// What [`Look::text`] prints besides the board.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextOptions {
    /// Colour each cell with ANSI 24-bit escapes (background = the type's colour).
    pub ansi: bool,
    /// Add a `legend:` line mapping glyphs to type names.
    pub legend: bool,
    /// Add a `tick .. score .. ` status line.
    pub status: bool,
}

/// An RGB image: `rgb` holds `width * height` pixels, row by row, 3 bytes (R, G, B) each.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Pixel bytes, `3 * width * height` of them.
    pub rgb: Vec<u8>,
}

impl TextOptions {
    /// Board only: no colour, no legend, no status line (stable text for tests and logs).
    pub fn plain() -> TextOptions {
        TextOptions { ansi: false, legend: false, status: false }
    }

    /// What a person watching a terminal wants: colours, legend and status.
    pub fn terminal() -> TextOptions {
        TextOptions { ansi: true, legend: true, status: true }
    }
}

impl Frame {
    /// A frame filled with one colour.
    pub fn filled(width: u32, height: u32, color: [u8; 3]) -> Frame {
        let mut rgb = Vec::with_capacity(width as usize * height as usize * 3);
        for _ in 0..width as usize * height as usize {
            rgb.extend_from_slice(&color);
        }
        Frame { width, height, rgb }
    }

    /// The pixel at (`x`, `y`), or `None` outside the frame.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 3]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let at = (y as usize * self.width as usize + x as usize) * 3;
        self.rgb.get(at..at + 3).map(|p| [p[0], p[1], p[2]])
    }

    fn fill_rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, color: [u8; 3]) {
        let (x0, x1) = (x0.clamp(0, self.width as i64) as usize, x1.clamp(0, self.width as i64) as usize);
        let (y0, y1) = (y0.clamp(0, self.height as i64) as usize, y1.clamp(0, self.height as i64) as usize);
        for y in y0..y1 {
            let row = y * self.width as usize;
            for x in x0..x1 {
                let at = (row + x) * 3;
                self.rgb[at..at + 3].copy_from_slice(&color);
            }
        }
    }
}

impl Look {
    /// Chooses glyphs and colours for `game`'s types.
    ///
    /// * Glyphs come from the type name: its first letter (lowercase, then uppercase), then its other letters and
    ///   digits, then digits and symbols, so each drawable type gets its own. As in GVGAI level files, `wall` is
    ///   `w` and the avatar type the level starts with is `A`; the other types choose in reverse draw order, so upper layers
    ///   choose first. The background, i.e. the type other than `wall` that covers most of the level when it is
    ///   built (at least a quarter of the cells), typically a floor, gets [`FILLER_GLYPH`] so the board stays
    ///   readable.
    /// * Colours are the type's VGDL `color` (or its class default), else a fixed palette colour picked from the
    ///   name.
    pub fn new(game: &VgdlGame) -> Look {
        let def = game.def();
        let names: Vec<String> = game.type_names().iter().map(|n| n.to_string()).collect();
        let visible = |t: u16| !game.type_invisible(t);
        let legend: Vec<u16> = def.sprite_order.iter().copied().filter(|&t| visible(t)).collect();
        let filler = background_type(game, &legend);
        let priority: Vec<u16> = legend.iter().rev().copied().collect();
        // `A` goes to the avatar the level starts with, else to the topmost avatar type.
        let is_avatar = |t: u16| def.types[t as usize].class.is_some_and(|c| c.is_avatar());
        let avatar = def
            .level_sprites
            .iter()
            .map(|&(t, _, _)| t)
            .find(|&t| is_avatar(t) && priority.contains(&t))
            .or_else(|| priority.iter().copied().find(|&t| is_avatar(t)));
        let glyphs = assign_glyphs(&names, &priority, avatar, filler);
        let colors =
            (0..names.len()).map(|t| game.type_color(t as u16).unwrap_or_else(|| palette(&names[t]))).collect();
        let mut drawn = vec![false; names.len()];
        for &t in &legend {
            drawn[t as usize] = true;
        }
        Look { names, glyphs, colors, legend, drawn }
    }

    /// The glyph of a type ([`UNKNOWN_GLYPH`] for an unknown id or a type that is never drawn).
    pub fn glyph(&self, type_id: u16) -> char {
        self.glyphs.get(type_id as usize).copied().unwrap_or(UNKNOWN_GLYPH)
    }

    /// The colour of a type (black for an unknown id).
    pub fn color(&self, type_id: u16) -> [u8; 3] {
        self.colors.get(type_id as usize).copied().unwrap_or([0, 0, 0])
    }

    /// The legend as `glyph name` pairs separated by two spaces, in draw order.
    pub fn legend(&self) -> String {
        let items: Vec<String> =
            self.legend.iter().map(|&t| format!("{} {}", self.glyph(t), self.names[t as usize])).collect();
        items.join("  ")
    }

    /// The board as text: one line per level row, one glyph per cell (the topmost sprite whose centre lies in
    /// the cell, a space where there is none), then optionally a legend line and a status line
    /// (`tick 12  score 3  playing`; `WINS`/`LOSES` once decided). Every line ends with `\n`.
    pub fn text(&self, game: &VgdlGame, state: &State, options: &TextOptions) -> String {
        let (w, h) = game.grid_size();
        let cells = self.top_types(game.block_size(), w, h, game.sprites(state));
        let mut out = String::with_capacity((w + 1) * h * if options.ansi { 24 } else { 1 } + 128);
        for row in cells.chunks(w.max(1)) {
            let mut current: Option<Option<u16>> = None;
            for &cell in row {
                if options.ansi && current != Some(cell) {
                    match cell {
                        Some(t) => {
                            let [r, g, b] = self.color(t);
                            let [fr, fg, fb] = contrast(self.color(t));
                            out.push_str(&format!("\x1b[48;2;{r};{g};{b}m\x1b[38;2;{fr};{fg};{fb}m"));
                        }
                        None => out.push_str("\x1b[0m"),
                    }
                    current = Some(cell);
                }
                out.push(cell.map_or(' ', |t| self.glyph(t)));
            }
            if options.ansi && current.is_some_and(|c| c.is_some()) {
                out.push_str("\x1b[0m");
            }
            out.push('\n');
        }
        if options.legend {
            out.push_str("legend: ");
            out.push_str(&self.legend());
            out.push('\n');
        }
        if options.status {
            let verdict = match state.winner() {
                Winner::Wins => "WINS",
                Winner::Loses => "LOSES",
                Winner::None if state.is_ended() => "ended",
                Winner::None => "playing",
            };
            out.push_str(&format!("tick {}  score {}  {}\n", state.game_tick(), state.score(), verdict));
        }
        out
    }

    /// The board as an RGB [`Frame`] with `cell_px` pixels per cell (clamped to at least 1, and lowered so no
    /// side exceeds [`MAX_FRAME_SIDE`]). Each drawn sprite is a rectangle of its type's flat colour at its
    /// scaled pixel position and size (so off-grid and shrunk sprites show as they are); the rest is black.
    pub fn frame(&self, game: &VgdlGame, state: &State, cell_px: u32) -> Frame {
        let (w, h) = game.grid_size();
        let side = w.max(h).max(1) as u32;
        let cell = cell_px.clamp(1, (MAX_FRAME_SIDE / side).max(1));
        let mut frame = Frame::filled(w as u32 * cell, h as u32 * cell, FRAME_BACKGROUND);
        let block = game.block_size().max(1) as i64;
        let scale = |v: i64| (v * cell as i64).div_euclid(block);
        for s in game.sprites(state) {
            if !self.is_drawn(s.type_id) || s.w <= 0 || s.h <= 0 {
                continue;
            }
            let (x0, y0) = (scale(s.x as i64), scale(s.y as i64));
            let x1 = scale(s.x as i64 + s.w as i64).max(x0 + 1);
            let y1 = scale(s.y as i64 + s.h as i64).max(y0 + 1);
            frame.fill_rect(x0, y0, x1, y1, self.color(s.type_id));
        }
        frame
    }

    fn is_drawn(&self, type_id: u16) -> bool {
        self.drawn.get(type_id as usize).copied().unwrap_or(false)
    }

    /// For each cell (row-major), the type of the last drawn sprite whose centre lies in it.
    fn top_types(&self, block: i32, w: usize, h: usize, sprites: impl Iterator<Item = SpriteView>) -> Vec<Option<u16>> {
        let mut cells = vec![None; w * h];
        let block = block.max(1) as i64;
        for s in sprites {
            if !self.is_drawn(s.type_id) {
                continue;
            }
            let cx = (s.x as i64 + s.w as i64 / 2).div_euclid(block);
            let cy = (s.y as i64 + s.h as i64 / 2).div_euclid(block);
            if (0..w as i64).contains(&cx) && (0..h as i64).contains(&cy) {
                cells[cy as usize * w + cx as usize] = Some(s.type_id);
            }
        }
        cells
    }
}

/// The level's background type: the drawn type (other than `wall`) found in most cells when the level is built,
/// if it is in at least [`FILLER_MIN_PERCENT`] of them.
fn background_type(game: &VgdlGame, drawn: &[u16]) -> Option<u16> {
    let def = game.def();
    let (w, h) = game.grid_size();
    let block = game.block_size().max(1);
    let mut cover = vec![0usize; def.types.len()];
    let mut last_cell = vec![usize::MAX; def.types.len()];
    for &(t, x, y) in &def.level_sprites {
        let (cx, cy) = ((x / block) as usize, (y / block) as usize);
        if x < 0 || y < 0 || cx >= w || cy >= h || t as usize >= cover.len() {
            continue;
        }
        // A cell can stack one type twice; level sprites come cell by cell, so comparing with the last cell
        // counts each cell once.
        let cell = cy * w + cx;
        if last_cell[t as usize] != cell {
            last_cell[t as usize] = cell;
            cover[t as usize] += 1;
        }
    }
    drawn
        .iter()
        .copied()
        .filter(|&t| def.types[t as usize].name != "wall")
        .max_by_key(|&t| (cover[t as usize], std::cmp::Reverse(t)))
        .filter(|&t| cover[t as usize] > 0 && cover[t as usize] * 100 >= FILLER_MIN_PERCENT * (w * h).max(1))
}

/// Gives each type in `priority` a unique glyph (see [`Look::new`]); other types get [`UNKNOWN_GLYPH`].
fn assign_glyphs(names: &[String], priority: &[u16], avatar: Option<u16>, filler: Option<u16>) -> Vec<char> {
    let mut glyphs = vec![UNKNOWN_GLYPH; names.len()];
    let mut taken: Vec<char> = vec![' ', FILLER_GLYPH, UNKNOWN_GLYPH];
    if let Some(f) = filler {
        glyphs[f as usize] = FILLER_GLYPH;
    }
    // GVGAI's level files spell walls `w` and the avatar `A`; keep those two letters for them.
    let wall = priority.iter().copied().find(|&t| names[t as usize] == "wall" && Some(t) != filler);
    let avatar = avatar.filter(|&t| Some(t) != filler);
    for (t, c) in [(wall, 'w'), (avatar, 'A')] {
        if let Some(t) = t {
            glyphs[t as usize] = c;
            taken.push(c);
        }
    }
    for &t in priority {
        if Some(t) == filler || glyphs[t as usize] != UNKNOWN_GLYPH {
            continue;
        }
        let name = &names[t as usize];
        let mut candidates: Vec<char> = Vec::new();
        for c in name.chars().filter(|c| c.is_ascii_alphanumeric()) {
            candidates.push(c.to_ascii_lowercase());
            candidates.push(c.to_ascii_uppercase());
        }
        candidates.extend('0'..='9');
        candidates.extend("*+@%&$=~^!<>/|#".chars());
        candidates.extend(('a'..='z').chain('A'..='Z'));
        if let Some(&c) = candidates.iter().find(|c| !taken.contains(c)) {
            glyphs[t as usize] = c;
            taken.push(c);
        }
    }
    glyphs
}

/// A stable palette colour for a type name (FNV-1a hash of the name).
fn palette(name: &str) -> [u8; 3] {
    let mut hash: u32 = 0x811c_9dc5;
    for b in name.bytes() {
        hash = (hash ^ b as u32).wrapping_mul(0x0100_0193);
    }
    PALETTE[hash as usize % PALETTE.len()]
}

/// Black or white, whichever reads better on `bg`.
fn contrast(bg: [u8; 3]) -> [u8; 3] {
    let luma = 299 * bg[0] as u32 + 587 * bg[1] as u32 + 114 * bg[2] as u32;
    if luma > 128_000 { [0, 0, 0] } else { [255, 255, 255] }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn glyphs_come_from_names_and_stay_unique() {
        let n = names(&["wall", "avatar", "alien", "Alien2", "alienBlue", "floor", "aa", "parent"]);
        // Priority: upper layers first; `parent` (7) is never drawn.
        let g = assign_glyphs(&n, &[1, 4, 3, 2, 6, 5, 0], Some(1), Some(5));
        assert_eq!(g, ['w', 'A', 'L', 'l', 'a', '.', '0', UNKNOWN_GLYPH]);
    }

    #[test]
    fn wall_and_avatar_keep_their_level_file_letters() {
        let n = names(&["wall", "avatar", "waiter", "Wolf", "angel"]);
        // Upper layers first: angel, Wolf and waiter would otherwise take `a`/`A` and `w`/`W` before the others.
        let g = assign_glyphs(&n, &[4, 3, 2, 1, 0], Some(1), None);
        assert_eq!(g, ['w', 'A', 'i', 'W', 'a']);
    }

    #[test]
    fn many_similar_names_still_get_unique_glyphs() {
        let n: Vec<String> = (0..60).map(|i| format!("x{i}")).collect();
        let order: Vec<u16> = (0..60).collect();
        let g = assign_glyphs(&n, &order, None, None);
        let mut sorted = g.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), 60);
        assert!(!g.contains(&' ') && !g.contains(&FILLER_GLYPH) && !g.contains(&UNKNOWN_GLYPH));
    }

    #[test]
    fn palette_is_stable_and_contrast_readable() {
        assert_eq!(palette("butterfly"), palette("butterfly"));
        assert_eq!(contrast([250, 250, 250]), [0, 0, 0]);
        assert_eq!(contrast([0, 0, 0]), [255, 255, 255]);
    }

    #[test]
    fn frame_pixels_and_clipping() {
        let mut f = Frame::filled(4, 3, [1, 2, 3]);
        f.fill_rect(-5, 1, 2, 99, [9, 9, 9]);
        assert_eq!(f.pixel(0, 0), Some([1, 2, 3]));
        assert_eq!(f.pixel(1, 2), Some([9, 9, 9]));
        assert_eq!(f.pixel(2, 2), Some([1, 2, 3]));
        assert_eq!(f.pixel(4, 0), None);
        assert_eq!(f.rgb.len(), 36);
    }
}
