//! The compiled, immutable game definition: sprite types with their parameters, orders, terminations, the
//! resource slots and the level. The compiler (`compile/`) builds it; the engine only reads it.

use crate::classes::SpriteClass;
use crate::state::Sprite;
use crate::values::Dir;

/// GVGAI's `MAX_SPRITES`: `addSprite` refuses new sprites beyond this count.
pub const MAX_SPRITES: i32 = 10000;
/// GVGAI's `MAX_TIMESTEPS`: the game is lost when tick 2000 ends without a winner.
pub const MAX_TIMESTEPS: i32 = 2000;

/// A sprite type's behaviour constants, read from its (inherited) parameters.
#[derive(Clone, Debug)]
pub struct Props {
    /// Cells per move (fractions truncate to whole pixels).
    pub speed: f64,
    /// Minimum ticks between moves (clamped to >= 1).
    pub cooldown: i32,
    /// Never moves by itself.
    pub is_static: bool,
    /// Skips passive movement.
    pub only_active: bool,
    /// Has an orientation that passive movement follows.
    pub is_oriented: bool,
    /// A move in a new direction only turns the sprite.
    pub rotate_in_place: bool,
    /// Ignores active movement.
    pub stationary: bool,
    /// GVGAI's `is_npc` (NPC observation category).
    pub is_npc: bool,
    /// GVGAI's `portal` (portal observation category).
    pub portal: bool,
    /// GVGAI's `is_resource`.
    pub is_resource: bool,
    /// Hit-point ceiling for `addHealthPoints` (GVGAI default 1000).
    pub limit_hp: i32,
    /// The type id of `stype`, for classes with an int `itype` field (spawners, chasers, portals, FlakAvatar).
    pub itype: Option<u16>,
    /// A list of types: ShootAvatar's weapons (`stype` order), BomberRandomMissile's `stypeMissile`,
    /// SpawnPointMultiSprite's `stypes`.
    pub shoot_types: Vec<u16>,
    /// The ammunition resource, if any.
    pub ammo: Option<u16>,
    /// FlakAvatar's `minAmmo` (-1: none).
    pub min_ammo: i32,
    /// FlakAvatar's `ammoCost`.
    pub ammo_cost: i32,
    /// Spawn probability per attempt.
    pub prob: f64,
    /// Spawns before a SpawnPoint dies (0: unlimited).
    pub total: i32,
    /// Orientation given to spawned sprites.
    pub spawn_orientation: Dir,
    /// RandomNPC's `cons`.
    pub cons: i32,
    /// Chaser flees instead.
    pub fleeing: bool,
    /// PathAltChaser's `randomTarget`.
    pub random_target: bool,
    /// RandomPathAltChaser's `epsilon`: the chance of a random move.
    pub epsilon: f64,
    /// Chaser's `maxDistance` (-1: unlimited).
    pub max_distance: f64,
    /// Flicker's or Resource's `limit`.
    pub limit: i32,
    /// Resource's `value`.
    pub value: i32,
    /// A spawner whose `prob` is strictly between 0 and 1 (GVGAI `is_stochastic`).
    pub is_stochastic_spawn: bool,
    /// The continuous-physics constants (`physicstype=CONT` and the fields it reads).
    pub cont: ContProps,
}

impl Props {
    /// Whether `VGDLSprite.update` moves the sprite along its orientation: neither static nor only active.
    #[inline]
    pub fn moves_passively(&self) -> bool {
        !self.is_static && !self.only_active
    }
}

/// GVGAI's physics fields of a sprite type that only continuous physics reads (plus the size multipliers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContProps {
    /// `physicstype=CONT`: moves by `ContinuousPhysics` instead of the grid.
    pub on: bool,
    /// Downward pull per tick (`gravity`).
    pub gravity: f64,
    /// Fraction of the speed lost per tick (`friction`).
    pub friction: f64,
    /// `mass` (divides accelerations; scales gravity).
    pub mass: f64,
    /// `max_speed` (-1: unlimited).
    pub max_speed: f64,
    /// `jump_strength`.
    pub jump_strength: f64,
    /// The turn per action of the aiming and steering avatars (`angle_diff`).
    pub angle_diff: f64,
    /// `solid`: other sprites can stand on it.
    pub solid: bool,
    /// Width in cells (`wMult`).
    pub w_mult: f64,
    /// Height in cells (`hMult`).
    pub h_mult: f64,
    /// The platformer avatars' `ground_speedup_factor`.
    pub ground_speedup: f64,
    /// The platformer avatars' `air_slowdown_factor`.
    pub air_slowdown: f64,
    /// Walker's `airsteering`.
    pub airsteering: bool,
    /// WalkerJumper's jump `probability`.
    pub jump_prob: f64,
    /// For a type larger or smaller than a cell, or with unknown parameters, its bit in `State::templated`
    /// (64: none).
    pub template_bit: u8,
}

impl Default for ContProps {
    fn default() -> ContProps {
        ContProps {
            on: false,
            gravity: 0.0,
            friction: 0.0,
            mass: 1.0,
            max_speed: -1.0,
            jump_strength: 0.0,
            angle_diff: 0.0,
            solid: false,
            w_mult: 1.0,
            h_mult: 1.0,
            ground_speedup: 1.0,
            air_slowdown: 2.0,
            airsteering: false,
            jump_prob: 0.1,
            template_bit: 64,
        }
    }
}

/// Every type's subtypes back to back, and which types are avatar types: what the tick's hot loops read
/// (counting for the terminations, EOS and pair lines, chasers' targets) instead of each type's definition,
/// hundreds of bytes apart and with a list of its own.
#[derive(Clone, Debug, Default)]
pub(crate) struct SubtypeTable {
    /// `list[off[t]..off[t + 1]]` are type `t`'s subtypes.
    off: Vec<u32>,
    /// The subtypes, type after type.
    list: Vec<u16>,
    /// Per type: whether its class is an avatar class.
    avatar: Vec<bool>,
}

impl SubtypeTable {
    /// The table of `types`.
    pub(crate) fn of_types(types: &[TypeDef]) -> SubtypeTable {
        let mut table = SubtypeTable { off: vec![0], ..SubtypeTable::default() };
        for td in types {
            table.list.extend_from_slice(&td.subtypes);
            table.off.push(table.list.len() as u32);
            table.avatar.push(td.class.is_some_and(|c| c.is_avatar()));
        }
        table
    }

    /// Type `t`'s subtypes (itself included), as `TypeDef::subtypes`.
    #[inline]
    pub(crate) fn of(&self, t: u16) -> &[u16] {
        self.slice(self.range(t))
    }

    /// Where type `t`'s subtypes are in the table, for [`SubtypeTable::slice`] (empty for no type).
    #[inline]
    pub(crate) fn range(&self, t: u16) -> (u32, u32) {
        match self.off.get(t as usize..t as usize + 2) {
            Some(&[a, b]) => (a, b),
            _ => (0, 0),
        }
    }

    /// The subtypes at `range` (from [`SubtypeTable::range`]).
    #[inline]
    pub(crate) fn slice(&self, range: (u32, u32)) -> &[u16] {
        self.list.get(range.0 as usize..range.1 as usize).unwrap_or(&[])
    }

    /// The [`type_bit`](crate::state::type_bit)s of type `t`'s subtypes.
    pub(crate) fn bits(&self, t: u16) -> u64 {
        self.of(t).iter().fold(0, |m, &s| m | crate::state::type_bit(s))
    }

    /// Whether type `t`'s class is an avatar class.
    #[inline]
    pub(crate) fn is_avatar(&self, t: u16) -> bool {
        self.avatar.get(t as usize).copied().unwrap_or(false)
    }
}

/// One sprite type (a SpriteSet node, or the built-in `wall`/`avatar`).
#[derive(Clone, Debug)]
pub struct TypeDef {
    /// The VGDL name.
    pub name: String,
    /// The class after GVGAI's ancestor-class quirk; `None` for a class-less parent node.
    pub class: Option<SpriteClass>,
    /// Itself and its ancestors, root first, itself last (GVGAI `itypes`).
    pub itypes: Vec<u16>,
    /// GVGAI's `iSubTypes`: its ancestors, itself, then its descendants.
    pub subtypes: Vec<u16>,
    /// A node without children (counted in traces).
    pub is_leaf: bool,
    /// `singleton=True` on the node itself.
    pub singleton: bool,
    /// The `color` parameter or the class default.
    pub color: Option<[u8; 3]>,
    /// `hidden=True`: left out of observations.
    pub hidden: bool,
    /// `invisible=True`: not drawn.
    pub invisible: bool,
    /// Behaviour constants.
    pub props: Props,
    /// Whether the type never moves and never updates, so the tick loop can skip it.
    pub inert: bool,
    /// How the tick loop updates the type's sprites: a loop of its own for the commonest grid-physics
    /// classes, with the type's properties read once, or the general per-sprite dispatch.
    pub sprite_loop: SpriteLoop,
    /// A freshly created sprite of this type (position and id filled in on creation).
    pub template: Sprite,
    /// Parameters the class does not have: GVGAI logs each when it creates the type's first sprite.
    pub unknown_params: u16,
}

/// Which loop the tick runs over a type's sprites ([`TypeDef::sprite_loop`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SpriteLoop {
    /// Each sprite through the class dispatch.
    #[default]
    General,
    /// A grid-physics class whose update is `VGDLSprite.update` alone (passive movement, then the
    /// time-to-live countdown): Immovable, Missile, Resource and the like.
    Passive,
    /// A grid-physics RandomNPC or RandomInertial: passive movement, then a random active move.
    Random,
    /// A grid-physics Chaser, Fleeing or LOSChaser whose targets are of other types: their positions are
    /// gathered once for the type's sprites (none of which moves a target).
    Chase,
}

/// A termination condition.
#[derive(Clone, Debug)]
pub enum TermKind {
    /// Fires when the live count of a type (and subtypes) is `<= limit`.
    SpriteCounter {
        /// The counted type.
        itype: u16,
    },
    /// Fires when the live count of a type (and subtypes) is `>= limit`.
    SpriteCounterMore {
        /// The counted type.
        itype: u16,
    },
    /// Fires when the summed live counts equal `limit` (or exceed it with `min`).
    MultiSpriteCounter {
        /// Up to three counted types.
        itypes: Vec<u16>,
        /// Also fire when the count is above the limit.
        min: bool,
    },
    /// Fires when the live count of a type (and subtypes) equals `limit` and exactly `subtypes` of its
    /// subtypes with a non-empty group of their own have live sprites.
    MultiSpriteCounterSubTypes {
        /// The counted type (`u16::MAX`: none given).
        itype: u16,
        /// GVGAI's `subTypesNum`.
        subtypes: i32,
    },
    /// Fires when the tick reaches `limit`.
    Timeout,
    /// Never fires; each time it is checked it decides whether the counter terminations (the four above)
    /// may fire: while the summed live counts differ from `limit` (or, with `min`, are at most `limit`).
    StopCounter {
        /// Up to three counted types.
        itypes: Vec<u16>,
        /// Compare with `<=` rather than `!=`.
        min: bool,
    },
}

/// A termination with its common fields.
#[derive(Clone, Debug)]
pub struct TermDef {
    /// What it checks.
    pub kind: TermKind,
    /// Its `limit`.
    pub limit: i32,
    /// Whether the player wins when it fires.
    pub win: bool,
}

/// The compiled game and level: shared by every state, never mutated.
#[derive(Clone, Debug)]
pub struct GameDef {
    /// The game file name (for messages).
    pub file: String,
    /// Every type by id.
    pub types: Vec<TypeDef>,
    /// GVGAI's `spriteOrder` (draw order; updates run in reverse).
    pub sprite_order: Vec<u16>,
    /// The types the tick updates after the avatar, in update order (GVGAI's `spriteOrder` reversed), each
    /// with its [`TypeDef::sprite_loop`]: inert and avatar types left out (set with them, `compile::inert`).
    pub(crate) update_order: Vec<(u16, SpriteLoop)>,
    /// The leaf types in draw order (the trace's `n` keys).
    pub leaf_order: Vec<u16>,
    /// Terminations in file order.
    pub terminations: Vec<TermDef>,
    /// Resource type ids that sprites may hold, ascending (index = slot in a sprite's row of the state's
    /// resource table).
    pub resource_slots: Vec<u16>,
    /// Slot of each type id in `resource_slots`, or `NO_RES`.
    pub resource_slot_of: Vec<u8>,
    /// Per-type resource limit (GVGAI `resources_limits`, 0 for non-resources).
    pub resource_limit: Vec<i32>,
    /// Pixels per cell.
    pub block_size: i32,
    /// Level width and height in cells.
    pub grid: (usize, usize),
    /// The sprites the level creates, in creation order (type, x, y), before singleton checks.
    pub level_sprites: Vec<(u16, i32, i32)>,
    /// The type whose sprite is the avatar's class, for the action list (from the level's avatar).
    pub avatar_actions: Vec<u32>,
    /// Level sprites of inert types, grouped by type in creation order: never copied with the state
    /// (the state keeps one alive bit each).
    pub statics: Vec<StaticSprite>,
    /// `statics[static_off[t]..static_off[t+1]]` are type `t`'s.
    pub static_off: Vec<u32>,
    /// Static sprites by type and level cell (row-major), indices into `statics`.
    pub static_cells: Vec<u32>,
    /// Offsets into `static_cells`: for `k = static_slot[t]`, cell `c` of type `t` spans
    /// `cell_off[k*(cells+1)+c]..cell_off[k*(cells+1)+c+1]`.
    pub cell_off: Vec<u32>,
    /// Each type's slot in `cell_off` (`u16::MAX`: the type has no static sprites).
    pub static_slot: Vec<u16>,
    /// Per level cell (row-major), bit `ty % 64` set for each type with a static sprite there: the static
    /// part of the collision search's occupancy masks.
    pub static_cell_types: Vec<u64>,
    /// `static_cell_types` ORed over blocks: for `k` in 0..4, `static_blocks[k * cells + c]` covers cell `c`
    /// and, when bit 0 of `k` is set, the cell right of it, when bit 1 is set, the cell below (and both:
    /// the 2 x 2 block), clamped at the level's border.
    pub static_blocks: Vec<u64>,
    /// `addSprite` refuses new sprites beyond this many ([`MAX_SPRITES`] unless
    /// [`LoadOptions::max_sprites`](crate::LoadOptions::max_sprites) lowers it).
    pub max_sprites: i32,
    /// A number no other definition's static masks had (0: none built yet): caches of mask lookups that
    /// outlive one tick (`engine::cells::MaskCache`) are keyed by it.
    pub mask_uid: u64,
    /// Which type pairs and types the collision search's per-tick touch masks cover (`engine::touch`).
    pub(crate) touch: crate::engine::TouchPlan,
    /// Every type's subtypes in one array, for the tick's hot loops.
    pub(crate) subtypes: SubtypeTable,
    /// The grid pair lines laid out for the collision search (`engine::lines`).
    pub(crate) lines: crate::engine::LinePlan,
    /// What each termination counts, laid out for the end of every tick (`engine::terminate`).
    pub(crate) counted: Vec<crate::engine::Counted>,
    /// Column of each pixel x in `0..screen width` (`x / block_size`), built with `static_cell_types`: a
    /// rectangle's cells clamped into the grid are two table loads per axis instead of divisions.
    pub col_of: Vec<u16>,
    /// Row of each pixel y in `0..screen height`, as `col_of`.
    pub row_of: Vec<u16>,
    /// GVGAI's path finder over the level as built, when the game names obstacles (`obs`).
    pub paths: Option<crate::pathfinder::Paths>,
    /// A game with continuous physics or sprites larger than a cell: the tick runs the continuous engine's
    /// collision search (`continuous::collide`) and no type is static.
    pub continuous: bool,
}

/// A level sprite of an inert type: where it is and which GVGAI sprite id it has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StaticSprite {
    /// Its type.
    pub ty: u16,
    /// Left edge, pixels.
    pub x: i32,
    /// Top edge, pixels.
    pub y: i32,
    /// GVGAI's sprite id.
    pub id: u32,
}

impl GameDef {
    /// The type called `name`.
    pub fn type_id(&self, name: &str) -> Option<u16> {
        self.types.iter().position(|t| t.name == name).map(|i| i as u16)
    }

    /// Screen size in pixels.
    pub fn screen_size(&self) -> (i32, i32) {
        (self.grid.0 as i32 * self.block_size, self.grid.1 as i32 * self.block_size)
    }
}
