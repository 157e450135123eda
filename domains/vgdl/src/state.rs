//! The flat, copyable game state: sprites as plain structs in one vector, per-type index lists, counters.
//!
//! Nothing here owns a string, a box or a reference-counted pointer, and [`State::clone_from`] into a warm
//! state copies vectors into their existing capacity, so copying a state allocates nothing once warm.

use crate::values::{Dir, Step};

/// The most distinct resource types a game may use (slots of a sprite's row in the state's resource table).
pub const MAX_RESOURCES: usize = 12;
/// Marks a type that is not a resource in `GameDef::resource_slot_of`.
pub const NO_RES: u8 = u8::MAX;
/// "No sprite" in index fields.
pub const NONE: u32 = u32::MAX;
/// Marks a sprite reference into `GameDef::statics` (the rest is the static index).
pub const STATIC: u32 = 1 << 31;

/// One sprite: GVGAI's `VGDLSprite` fields that change during play.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Sprite {
    /// Its type id.
    pub ty: u16,
    /// Bit flags ([`Sprite::DISABLED`], ...).
    pub flags: u8,
    /// Rectangle, integer pixels.
    pub x: i32,
    /// Top edge.
    pub y: i32,
    /// Width.
    pub w: i32,
    /// Height.
    pub h: i32,
    /// The rectangle at the start of this tick (GVGAI `lastrect`).
    pub lx: i32,
    /// Last top edge.
    pub ly: i32,
    /// Last width.
    pub lw: i32,
    /// Last height.
    pub lh: i32,
    /// Orientation.
    pub ori: Dir,
    /// RandomNPC's previous random move.
    pub prev: Step,
    /// Cells per move (the type's `speed` until `setSpeedForAll` changes it).
    pub speed: f64,
    /// Ticks since the last move.
    pub lastmove: i32,
    /// Hit points.
    pub hp: i32,
    /// Highest hit points seen.
    pub max_hp: i32,
    /// SpawnPoint spawn count, or RandomNPC repeat counter.
    pub counter: i32,
    /// SpawnPoint's first update tick (-1 before it).
    pub start: i32,
    /// Flicker's and Spreader's age; for a SpawnPoint, Bomber or RandomBomber, 1 + the type
    /// `updateSpawnType` made it spawn (0: its type's `stype`).
    pub age: i32,
    /// Ticks left to live (-1: forever).
    pub ttl: i32,
    /// GVGAI's creation id.
    pub id: u32,
    /// Continuous physics: the heading in radians (GVGAI `rotation`). The continuous avatars also keep
    /// their own fields in ones no avatar otherwise uses: CarAvatar's `facing` in `counter`, WizardAvatar's
    /// `facing_dir` in `prev` and `last_block_time` in `start`.
    pub rotation: f64,
}

impl Sprite {
    /// Killed by an avatar-style kill: stays in its group but takes no further part.
    pub const DISABLED: u8 = 1;
    /// In the kill list: removed at the end of the tick.
    pub const KILLED: u8 = 2;
    /// Has not had its first passive update yet.
    pub const FIRST_TICK: u8 = 4;
    /// Spawned by the avatar.
    pub const FROM_AVATAR: u8 = 8;
    /// Continuous physics: standing on a solid sprite (GVGAI `on_ground`).
    pub const ON_GROUND: u8 = 16;
    /// `waterPhysics` set this sprite's gravity to 0.2 (see `contphysics::gravity`).
    pub const WATER: u8 = 32;

    /// Whether a flag is set.
    #[inline]
    pub fn has(&self, f: u8) -> bool {
        self.flags & f != 0
    }

    /// Sets or clears a flag.
    #[inline]
    pub fn set(&mut self, f: u8, on: bool) {
        if on {
            self.flags |= f;
        } else {
            self.flags &= !f;
        }
    }

    /// AWT `Rectangle.intersects` with another sprite: touching edges do not count.
    #[inline]
    pub fn intersects(&self, o: &Sprite) -> bool {
        self.w > 0
            && self.h > 0
            && o.w > 0
            && o.h > 0
            && self.x < o.x + o.w
            && o.x < self.x + self.w
            && self.y < o.y + o.h
            && o.y < self.y + self.h
    }

    /// `rect.x - lastrect.x`, `rect.y - lastrect.y` (GVGAI `lastDirection`).
    #[inline]
    pub fn last_direction(&self) -> Dir {
        Dir { x: (self.x - self.lx) as f64, y: (self.y - self.ly) as f64 }
    }
}

/// What a PathAltChaser remembers between ticks (GVGAI keeps it in the sprite object).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct AltMemory {
    /// The chaser's sprite id.
    pub id: u32,
    /// The id of its last target, or `NONE`.
    pub target: u32,
    /// That target's rectangle when last seen.
    pub trect: (i32, i32, i32, i32),
    /// The last position it had a path to, if any.
    pub known: Option<(i32, i32)>,
    /// GVGAI's per-sprite `fleeing` flag.
    pub fleeing: bool,
}

/// How a game stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Winner {
    /// Still playing (or ended without a winner).
    #[default]
    None,
    /// The player won.
    Wins,
    /// The player lost.
    Loses,
}

/// The bit of type `t` in a type mask: types share bits beyond 64, so a clear bit is certain and a set one
/// is not.
#[inline]
pub(crate) fn type_bit(t: u16) -> u64 {
    1u64 << (t % 64)
}

/// Whether a game of `types` types gives each its own [`type_bit`], so that a set bit is certain too.
#[inline]
pub(crate) fn type_bits_exact(types: usize) -> bool {
    types <= 64
}

/// The whole per-episode state of a VGDL game.
#[derive(Debug, Default)]
pub struct State {
    /// Sprites in creation order (GVGAI's spriteID order); killed ones are removed at the end of a tick.
    pub(crate) sprites: Vec<Sprite>,
    /// Sprite indices grouped by type, creation order within a type.
    pub(crate) order: Vec<u32>,
    /// `order[type_off[t]..type_off[t+1]]` are type `t`'s sprites.
    pub(crate) type_off: Vec<u32>,
    /// Index of the avatar sprite, or [`NONE`].
    pub(crate) avatar: u32,
    /// The avatar's score.
    pub(crate) score: f64,
    /// GVGAI's `gameTick` (-1 before the first tick).
    pub(crate) tick: i32,
    /// Whether the game has ended.
    pub(crate) ended: bool,
    /// The avatar's win state.
    pub(crate) winner: Winner,
    /// The action applied in the last tick (index into the action table), or -1 if none was.
    pub(crate) last_action: i8,
    /// The next spriteID.
    pub(crate) next_id: u32,
    /// GVGAI's `num_sprites` (for the sprite limit).
    pub(crate) num_sprites: i32,
    /// Scheduled TIME effects: (next execution tick, index into `GameDef::time_effects`), in queue order.
    pub(crate) time_queue: Vec<(i32, u16)>,
    /// Whether a sprite was put on the kill list this tick.
    pub(crate) any_killed: bool,
    /// The last StopCounter checked held the counter terminations back (GVGAI's static
    /// `Termination.canEnd`, negated so that a new state starts with it true).
    pub(crate) cannot_end: bool,
    /// Active `shieldFrom` shields this tick: (first type, second type, effect name index).
    pub(crate) shields: Vec<(u16, u16, u16)>,
    /// PathAltChasers' memories, by chaser id.
    pub(crate) memory: Vec<AltMemory>,
    /// `pullWithIt` lines and the sprites they pulled this tick: (effect index, sprite id).
    pub(crate) pulled: Vec<(u16, u32)>,
    /// One bit per static sprite (`GameDef::statics`): still in the game.
    pub(crate) static_alive: Vec<u64>,
    /// One bit per static sprite: on the kill list this tick.
    pub(crate) static_killed: Vec<u64>,
    /// Static sprites still alive, per type.
    pub(crate) static_live: Vec<u32>,
    /// The [`type_bit`]s of the types with sprites in their lists (killed ones included until the end of
    /// the tick): exact after [`State::rebuild_order`], and [`State::push_sprite`] adds its type's.
    pub(crate) live_types: u64,
    /// The [`type_bit`]s of the types with live static sprites ([`State::set_static_types`]).
    pub(crate) static_types: u64,
    /// Receives writes aimed at a static sprite (none happen for types the compiler marks static).
    pub(crate) dummy: Sprite,
    /// One bit per type with a `ContProps::template_bit`: GVGAI has created one (its template). The first
    /// sprite keeps a one-cell last rectangle until its first tick, later ones are copies of it; creating
    /// the first logs the type's unknown parameters.
    pub(crate) templated: u64,
    /// Resource amounts, one row of `nres` slots per sprite (`res[i * nres + slot]`), `i32::MIN` = not in
    /// the inventory map. Kept beside the sprites rather than in them because most sprites hold none, so
    /// copying a state copies a few bytes per sprite instead of a fixed array.
    pub(crate) res: Vec<i32>,
    /// The game's resource slots (`GameDef::resource_slots.len()`).
    pub(crate) nres: usize,
}

impl Clone for State {
    fn clone(&self) -> State {
        let mut s = State::default();
        s.clone_from(self);
        s
    }

    /// Copies into the existing buffers, so a warm copy allocates nothing (the derived `clone_from` would
    /// build a fresh state). The destructuring makes a new field a compile error until it is copied here.
    fn clone_from(&mut self, o: &State) {
        let State {
            sprites,
            order,
            type_off,
            avatar,
            score,
            tick,
            ended,
            winner,
            last_action,
            next_id,
            num_sprites,
            time_queue,
            any_killed,
            cannot_end,
            shields,
            pulled,
            memory,
            static_alive,
            static_killed,
            static_live,
            live_types,
            static_types,
            dummy: _,
            templated,
            res,
            nres,
        } = o;
        self.sprites.clone_from(sprites);
        self.order.clone_from(order);
        self.type_off.clone_from(type_off);
        self.avatar = *avatar;
        self.score = *score;
        self.tick = *tick;
        self.ended = *ended;
        self.winner = *winner;
        self.last_action = *last_action;
        self.next_id = *next_id;
        self.num_sprites = *num_sprites;
        self.time_queue.clone_from(time_queue);
        self.any_killed = *any_killed;
        self.cannot_end = *cannot_end;
        self.shields.clone_from(shields);
        self.pulled.clone_from(pulled);
        self.memory.clone_from(memory);
        self.static_alive.clone_from(static_alive);
        self.static_killed.clone_from(static_killed);
        self.static_live.clone_from(static_live);
        self.live_types = *live_types;
        self.static_types = *static_types;
        self.templated = *templated;
        self.res.clone_from(res);
        self.nres = *nres;
    }
}

impl State {
    /// The number of sprites of type `t` (own group only, killed-but-not-removed included).
    #[inline]
    pub(crate) fn type_len(&self, t: u16) -> usize {
        (self.type_off[t as usize + 1] - self.type_off[t as usize]) as usize
    }

    /// The sprite index of the `k`th sprite of type `t`.
    #[inline]
    pub(crate) fn type_nth(&self, t: u16, k: usize) -> u32 {
        self.order[self.type_off[t as usize] as usize + k]
    }

    /// Type `t`'s sprite indices.
    #[inline]
    pub(crate) fn of_type(&self, t: u16) -> &[u32] {
        &self.order[self.type_off[t as usize] as usize..self.type_off[t as usize + 1] as usize]
    }

    /// Rebuilds the per-type lists from the sprite vector (a counting sort; no allocation once warm).
    pub(crate) fn rebuild_order(&mut self, ntypes: usize) {
        let off = &mut self.type_off;
        off.clear();
        off.resize(ntypes + 1, 0);
        for s in &self.sprites {
            off[s.ty as usize] += 1;
        }
        // Exclusive prefix sums: off[t] is where type t starts.
        let mut run = 0;
        for o in off.iter_mut() {
            let n = *o;
            *o = run;
            run += n;
        }
        self.order.clear();
        self.order.resize(self.sprites.len(), 0);
        // Filling advances off[t] to the end of type t, which is where type t + 1 starts; shifting by one
        // restores the starts without a second cursor array.
        for (i, s) in self.sprites.iter().enumerate() {
            let c = &mut off[s.ty as usize];
            self.order[*c as usize] = i as u32;
            *c += 1;
        }
        for t in (1..=ntypes).rev() {
            off[t] = off[t - 1];
        }
        off[0] = 0;
        self.live_types = 0;
        for (t, w) in off.windows(2).enumerate() {
            if w[1] > w[0] {
                self.live_types |= type_bit(t as u16);
            }
        }
    }

    /// Recomputes [`State::static_types`] from the per-type counts of live static sprites.
    pub(crate) fn set_static_types(&mut self) {
        self.static_types = 0;
        for (t, &n) in self.static_live.iter().enumerate() {
            if n > 0 {
                self.static_types |= type_bit(t as u16);
            }
        }
    }

    /// Appends a sprite and files it at the end of its type's list.
    pub(crate) fn push_sprite(&mut self, s: Sprite) -> u32 {
        let idx = self.sprites.len() as u32;
        let t = s.ty as usize;
        self.sprites.push(s);
        self.res.extend(std::iter::repeat_n(i32::MIN, self.nres));
        let at = self.type_off[t + 1] as usize;
        self.order.insert(at, idx);
        self.live_types |= type_bit(t as u16);
        for off in &mut self.type_off[t + 1..] {
            *off += 1;
        }
        idx
    }

    /// Files a TIME effect into the queue as GVGAI's TreeSet does: before the first entry due at or after it.
    pub(crate) fn queue_time(&mut self, next: i32, idx: u16) {
        let at = self.time_queue.iter().position(|&(n, _)| n >= next).unwrap_or(self.time_queue.len());
        self.time_queue.insert(at, (next, idx));
    }

    /// Sprite `i`'s raw amount of resource `slot` (`i32::MIN`: not held; static sprites hold none).
    #[inline]
    pub(crate) fn raw_res(&self, i: u32, slot: usize) -> i32 {
        if i & STATIC != 0 || slot >= self.nres {
            return i32::MIN;
        }
        self.res.get(i as usize * self.nres + slot).copied().unwrap_or(i32::MIN)
    }

    /// Sprite `i`'s amount of resource `slot` (0 when absent).
    #[inline]
    pub(crate) fn amount(&self, i: u32, slot: u8) -> i32 {
        match self.raw_res(i, slot as usize) {
            i32::MIN => 0,
            v => v,
        }
    }

    /// Sprite `i`'s resource cell for `slot`, for writing (`None` for static sprites and absent slots).
    #[inline]
    pub(crate) fn res_mut(&mut self, i: u32, slot: usize) -> Option<&mut i32> {
        if i & STATIC != 0 || slot >= self.nres {
            return None;
        }
        self.res.get_mut(i as usize * self.nres + slot)
    }

    /// Sizes the resource table for the sprites the state holds, none held yet (after the level is built).
    pub(crate) fn reset_resources(&mut self, nres: usize) {
        self.nres = nres;
        self.res.clear();
        self.res.resize(self.sprites.len() * nres, i32::MIN);
    }

    /// Whether static sprite `k` is alive.
    #[inline]
    pub(crate) fn static_is_alive(&self, k: usize) -> bool {
        self.static_alive[k >> 6] & (1 << (k & 63)) != 0
    }

    /// Whether static sprite `k` is on the kill list.
    #[inline]
    pub(crate) fn static_is_killed(&self, k: usize) -> bool {
        self.static_killed[k >> 6] & (1 << (k & 63)) != 0
    }

    /// The avatar sprite, if there is one.
    pub fn avatar(&self) -> Option<&Sprite> {
        self.sprites.get(self.avatar as usize)
    }

    /// The avatar's score.
    pub fn score(&self) -> f64 {
        self.score
    }

    /// GVGAI's game tick (-1 before the first tick, then the number of the last tick played).
    pub fn game_tick(&self) -> i32 {
        self.tick
    }

    /// Whether the game has ended.
    pub fn is_ended(&self) -> bool {
        self.ended
    }

    /// The avatar's win state.
    pub fn winner(&self) -> Winner {
        self.winner
    }

    /// The moving (non-static) sprites, in creation order (disabled ones included; check [`Sprite::DISABLED`]).
    /// Static scenery lives in the game definition; use `VgdlGame::sprites` for everything.
    pub fn sprites(&self) -> &[Sprite] {
        &self.sprites
    }
}

#[cfg(test)]
mod tests {
    use super::Sprite;

    /// Every state copy copies its sprites: the direction of the last move is a byte ([`crate::Step`]),
    /// not two doubles, which keeps a sprite at 104 bytes (it was 120).
    #[test]
    fn a_sprite_stays_small() {
        assert!(std::mem::size_of::<Sprite>() <= 104, "{} bytes", std::mem::size_of::<Sprite>());
    }
}
