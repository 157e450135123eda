//! The level's cell grid, and the static occupancy masks that let the collision search skip first sprites
//! that touch no static sprite of the second list.
//!
//! Each level cell has a bit (`type % 64`) for every type with a static sprite there (types sharing a bit
//! only cost a test). A rectangle's cells are clamped to the grid end by end, so a sprite outside the
//! level is tested against the border cells nearest it, which is a superset of what it can touch.

use crate::def::GameDef;
use crate::state::State;

/// The cells rectangle `r` covers, each end clamped into the level on its own: (x0, x1, y0, y1), inclusive,
/// from the definition's pixel-to-cell tables. A rectangle partly or wholly outside the level maps to the
/// border cells nearest it, so the span holds every cell a static sprite overlapping `r` can be in (static
/// sprites are all inside); callers test the rectangles themselves. `None` for an empty rectangle or a
/// definition without tables (continuous physics).
#[inline(always)]
pub(super) fn clamped_cells(def: &GameDef, r: Rect) -> Option<(usize, usize, usize, usize)> {
    let (cols, rows) = (&def.col_of, &def.row_of);
    if r.2 <= 0 || r.3 <= 0 || cols.is_empty() || rows.is_empty() {
        return None;
    }
    let (xm, ym) = (cols.len() as i32 - 1, rows.len() as i32 - 1);
    let col = |v: i32| cols[v.clamp(0, xm) as usize] as usize;
    let row = |v: i32| rows[v.clamp(0, ym) as usize] as usize;
    Some((col(r.0), col(r.0 + r.2 - 1), row(r.1), row(r.1 + r.3 - 1)))
}

/// The union of the static occupancy masks of the cells rectangle `r` covers (0 for an empty rectangle,
/// every bit when the level has no masks): a static sprite of type `t` may overlap `r` only if bit
/// [`type_bit`]`(t)` is set. Static sprites never move and the level's bits only lose sprites to kills, so
/// the definition's masks stay a superset for the whole episode. Each end of the rectangle is clamped into
/// the level on its own, so a sprite outside it is tested against the border cells nearest it.
#[inline(always)]
pub(super) fn static_mask_of(def: &GameDef, r: Rect) -> u64 {
    // The common case, inline: a rectangle inside the level (its ends index the pixel tables) and no larger
    // than a cell, so its cells are one of the 1x1 to 2x2 blocks.
    let (x, y, w, h) = r;
    let (cols, rows) = (&def.col_of, &def.row_of);
    // Both ends inside the tables (as unsigned, a negative start is out of range too), tested at once and
    // without a branch each; the start indexes at most the end, so its load needs no bounds test of its own.
    let (x1p, y1p) =
        (x.wrapping_add(w).wrapping_sub(1) as u32 as usize, y.wrapping_add(h).wrapping_sub(1) as u32 as usize);
    let (x0p, y0p) = (x as u32 as usize, y as u32 as usize);
    if (w > 0) & (h > 0) & (x0p <= x1p) & (y0p <= y1p) & (x1p < cols.len()) & (y1p < rows.len()) {
        let (x0, x1) = (usize::from(cols[x0p.min(x1p)]), usize::from(cols[x1p]));
        let (y0, y1) = (usize::from(rows[y0p.min(y1p)]), usize::from(rows[y1p]));
        if x1 - x0 <= 1 && y1 - y0 <= 1 {
            return block_mask(def, x0, x1, y0, y1);
        }
    }
    static_mask_general(def, r)
}

/// [`static_mask_of`] for any rectangle: empty, partly or wholly outside the level, or larger than a cell.
#[inline(never)]
fn static_mask_general(def: &GameDef, r: Rect) -> u64 {
    if r.2 <= 0 || r.3 <= 0 {
        return 0;
    }
    let masks = &def.static_cell_types;
    let Some((x0, x1, y0, y1)) = clamped_cells(def, r).filter(|_| masks.len() == def.grid.0 * def.grid.1) else {
        return u64::MAX;
    };
    // A sprite no larger than a cell covers at most 2 x 2 cells: one block mask. The loop is for larger
    // rectangles.
    if x1 - x0 <= 1 && y1 - y0 <= 1 {
        return block_mask(def, x0, x1, y0, y1);
    }
    let w = def.grid.0;
    let mut m = 0;
    for cy in y0..=y1 {
        for cx in x0..=x1 {
            m |= masks.get(cy * w + cx).copied().unwrap_or(u64::MAX);
        }
    }
    m
}

/// The block mask ([`GameDef::static_blocks`]) of cells `x0..=x1` by `y0..=y1`, at most 2 x 2.
#[inline(always)]
fn block_mask(def: &GameDef, x0: usize, x1: usize, y0: usize, y1: usize) -> u64 {
    let k = (x1 - x0 + 2 * (y1 - y0)) * def.static_cell_types.len() + y0 * def.grid.0 + x0;
    def.static_blocks.get(k).copied().unwrap_or(u64::MAX)
}

/// A sprite rectangle (x, y, w, h).
pub(super) type Rect = (i32, i32, i32, i32);

/// Each moving sprite slot's last [`static_mask_of`], with the rectangle it was computed for. A sprite is
/// tested against the static part of several interaction lines per tick, and most sprites do not move
/// between two of them, so the mask is computed once per position. The mask depends only on the game
/// definition and the rectangle, never on the state, so the cache lives beside the states (per thread) and
/// stays valid across states, rollouts and copies; it is emptied when the definition changes.
#[derive(Default)]
pub(super) struct MaskCache {
    def_uid: u64,
    entries: Vec<(Rect, u64)>,
}

/// A key no lookup matches unless its rectangle is empty, whose mask (0) it holds.
const EMPTY: (Rect, u64) = ((0, 0, -1, -1), 0);

impl MaskCache {
    /// Forgets every entry if the cache was filled for another definition.
    pub(super) fn bind(&mut self, def: &GameDef) {
        if self.def_uid != def.mask_uid {
            self.entries.clear();
            self.def_uid = def.mask_uid;
        }
    }

    /// [`static_mask_of`] for moving sprite slot `slot` at rectangle `r`.
    #[inline(always)]
    pub(super) fn mask(&mut self, def: &GameDef, slot: usize, r: Rect) -> u64 {
        if let Some(e) = self.entries.get(slot) {
            // One test, not four: which coordinate of a moving sprite changed is unpredictable.
            if (e.0.0 == r.0) & (e.0.1 == r.1) & (e.0.2 == r.2) & (e.0.3 == r.3) {
                return e.1;
            }
        } else {
            self.entries.resize(slot + 1, EMPTY);
        }
        let m = static_mask_of(def, r);
        self.entries[slot] = (r, m);
        m
    }
}

/// One type's moving sprites bucketed by the column of their left edge (clamped into the level), for the
/// touch masks' pair tests: a sprite can overlap only bucketed sprites whose left edge lies between its
/// own right edge and the widest bucketed sprite's width to its left, a column or two, and a counting sort
/// by column is several times cheaper than sorting by x (a stream of missiles against a few targets).
#[derive(Default)]
pub(super) struct Columns {
    /// `items[off[c]..off[c + 1]]` are column `c`'s sprites.
    off: Vec<u32>,
    /// Positions in the bucketed list, column by column.
    items: Vec<u32>,
    /// The widest bucketed sprite.
    max_w: i32,
    /// The type bucketed now (the state does not change while the masks are built).
    pub(super) of: Option<u16>,
}

impl Columns {
    /// Buckets list `l` (type `t`'s moving sprites). False, and nothing bucketed, when the level has no
    /// pixel tables (continuous physics, which never builds touch masks).
    pub(super) fn fill(&mut self, def: &GameDef, st: &State, l: &[u32], t: u16) -> bool {
        self.of = None;
        let (xs, cols) = (&def.col_of, def.grid.0);
        if xs.is_empty() || cols == 0 {
            return false;
        }
        let xm = xs.len() as i32 - 1;
        let col = |x: i32| xs[x.clamp(0, xm) as usize] as usize;
        self.off.clear();
        self.off.resize(cols + 2, 0);
        self.max_w = 0;
        for &j in l {
            let s = &st.sprites[j as usize];
            self.max_w = self.max_w.max(s.w);
            self.off[col(s.x) + 2] += 1;
        }
        for c in 2..cols + 2 {
            self.off[c] += self.off[c - 1];
        }
        self.items.clear();
        self.items.resize(l.len(), 0);
        for (p, &j) in l.iter().enumerate() {
            let c = col(st.sprites[j as usize].x) + 1;
            self.items[self.off[c] as usize] = p as u32;
            self.off[c] += 1;
        }
        self.of = Some(t);
        true
    }

    /// The positions in the bucketed list of the sprites a rectangle at `x` of width `w` may overlap: those
    /// whose left edge is in the columns from `x - max_w + 1` to `x + w - 1` (clamped, so the column of a
    /// pixel only grows with it). With cell-sized sprites, its own column and its neighbours'.
    #[inline]
    pub(super) fn near(&self, def: &GameDef, x: i32, w: i32) -> &[u32] {
        let xs = &def.col_of;
        let xm = xs.len() as i32 - 1;
        let col = |x: i32| xs.get(x.clamp(0, xm.max(0)) as usize).map_or(0, |&c| c as usize);
        if w <= 0 {
            return &[];
        }
        let (c0, c1) = (col(x.saturating_sub(self.max_w.saturating_sub(1))), col(x.saturating_add(w - 1)));
        let (a, b) = (self.off.get(c0).copied().unwrap_or(0), self.off.get(c1 + 1).copied().unwrap_or(0));
        self.items.get(a as usize..b as usize).unwrap_or(&[])
    }
}

/// The occupancy bit of type `t`.
pub(super) use crate::state::type_bit;

#[cfg(test)]
mod tests {
    use super::clamped_cells;
    use crate::VgdlGame;

    #[test]
    fn clamped_cells_are_floor_division_clamped_into_the_level() {
        for bs in [2, 3, 7, 10, 25, 28, 33, 50, 61, 72] {
            let (gw, gh) = (13usize, 9usize);
            let text = format!("BasicGame square_size={bs}\n  SpriteSet\n    avatar > MovingAvatar\n");
            let level = format!("A{}\n", ".".repeat(gw - 1)) + &format!("{}\n", ".".repeat(gw)).repeat(gh - 1);
            let game = VgdlGame::from_sources(&text, "g.txt", &level, "g_lvl0.txt").unwrap();
            let def = game.def();
            assert_eq!((def.grid, def.block_size), ((gw, gh), bs));
            let clamp = |v: i32, n: usize| (v.max(0) / bs).min(n as i32 - 1) as usize;
            for v in (-3 * bs..20 * bs).step_by(3) {
                let (x0, x1, y0, y1) = clamped_cells(def, (v, v / 2, bs, 2 * bs)).unwrap();
                assert_eq!((x0, x1), (clamp(v, gw), clamp(v + bs - 1, gw)), "v={v} bs={bs}");
                assert_eq!((y0, y1), (clamp(v / 2, gh), clamp(v / 2 + 2 * bs - 1, gh)), "v={v} bs={bs}");
            }
            assert_eq!(clamped_cells(def, (5, 5, 0, bs)), None);
        }
    }

    /// A sprite finds, through the columns, every sprite of the bucketed list that it overlaps: on the
    /// states of random play of the games with crowds, including sprites partly or wholly outside the level,
    /// and in copies where some sprites are two or three cells wide.
    #[test]
    fn the_columns_hold_every_overlapping_sprite() {
        use rand::rngs::SmallRng;
        use rand::{Rng, SeedableRng};
        use rhea_core::Game;
        let dir = std::path::Path::new(crate::BUNDLED_GAMES_DIR);
        let (mut pairs, mut outside, mut wide) = (0, 0, 0);
        for name in ["seaquest", "chopper", "survivezombies", "aliens", "infection"] {
            let text = std::fs::read_to_string(dir.join(format!("{name}.txt"))).unwrap();
            let lt = std::fs::read_to_string(dir.join(format!("{name}_lvl0.txt"))).unwrap();
            let game = VgdlGame::from_sources(&text, name, &lt, name).unwrap();
            let def = game.def();
            let mut rng = SmallRng::seed_from_u64(3);
            let mut s = game.initial_state(&mut rng);
            let mut columns = super::Columns::default();
            for _ in 0..300 {
                if game.is_over(&s) {
                    s = game.initial_state(&mut rng);
                }
                let legal = game.legal_actions(&s);
                let a = legal[rng.random_range(0..legal.len())];
                game.advance(&mut s, a, &mut rng);
                let mut widened = s.clone();
                for (k, sp) in widened.sprites.iter_mut().enumerate().filter(|(k, _)| k % 4 == 0) {
                    sp.w *= 2 + (k % 8 == 0) as i32;
                }
                for st in [&s, &widened] {
                    let all: Vec<u32> = (0..st.sprites.len() as u32).collect();
                    assert!(columns.fill(def, st, &all, 0), "{name}: no pixel tables");
                    for a in &st.sprites {
                        let near = columns.near(def, a.x, a.w);
                        outside += usize::from(a.x < 0 || a.x + a.w > def.grid.0 as i32 * def.block_size);
                        for (p, b) in st.sprites.iter().enumerate() {
                            if crate::world::rects_intersect((a.x, a.y, a.w, a.h), (b.x, b.y, b.w, b.h)) {
                                pairs += 1;
                                wide += usize::from(a.w > def.block_size || b.w > def.block_size);
                                assert!(near.contains(&(p as u32)), "{name}: {a:?} misses {b:?}");
                            }
                        }
                    }
                }
            }
        }
        assert!(
            pairs > 1000 && outside > 10 && wide > 1000,
            "{pairs} overlapping pairs, {outside} outside, {wide} wide"
        );
    }

    /// The block masks and the inline path give exactly the OR of the cell masks a rectangle covers
    /// (clamped into the level), for rectangles of every size around and across the level's edges.
    #[test]
    fn static_masks_are_the_union_of_the_cells_covered() {
        let dir = std::path::Path::new(crate::BUNDLED_GAMES_DIR);
        for name in ["aliens", "escape", "chopper", "plaqueattack"] {
            let text = std::fs::read_to_string(dir.join(format!("{name}.txt"))).unwrap();
            let lt = std::fs::read_to_string(dir.join(format!("{name}_lvl0.txt"))).unwrap();
            let game = VgdlGame::from_sources(&text, name, &lt, name).unwrap();
            let def = game.def();
            let (bs, (gw, gh)) = (def.block_size, def.grid);
            let (w, h) = (gw as i32 * bs, gh as i32 * bs);
            let mut nonzero = 0;
            for y in (-bs..h + bs).step_by((bs / 3).max(1) as usize) {
                for x in (-bs..w + bs).step_by((bs / 3).max(1) as usize) {
                    for (rw, rh) in [(bs, bs), (bs / 2, bs), (bs, bs / 2), (1, 1), (2 * bs, bs), (3 * bs, 2 * bs)] {
                        let r = (x, y, rw.max(1), rh.max(1));
                        let (x0, x1, y0, y1) = clamped_cells(def, r).unwrap();
                        let mut want = 0;
                        for cy in y0..=y1 {
                            for cx in x0..=x1 {
                                want |= def.static_cell_types[cy * gw + cx];
                            }
                        }
                        assert_eq!(super::static_mask_of(def, r), want, "{name} {r:?}");
                        nonzero += usize::from(want != 0);
                    }
                }
            }
            assert!(nonzero > 100, "{name}: only {nonzero} rectangles meet a static sprite");
        }
    }
}
