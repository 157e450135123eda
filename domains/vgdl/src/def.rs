//! The compiled, immutable game definition: types, parameters, interactions, terminations and the level.
//!
//! [`GameDef::compile`] turns a [`GameAst`] and a [`LevelText`] into what the engine runs, with the type ids,
//! orders and parameter inheritance of GVGAI's `VGDLParser`/`VGDLRegistry` (see `ENGINE-NOTES.md` §4.1-4.2).
//!
//! Unknown classes, effects, terminations and parameters are load errors, located at the offending token.
//! GVGAI only logs unknown parameters; Rhea refuses them so that a misspelt key never silently does nothing.
//! Keys that matter only for drawing (`img`, `color`, `shrinkfactor`, `autotiling`, ...) are accepted.

use std::collections::HashMap;

use crate::ast::{GameAst, Param, Pos, SpriteNode};
use crate::classes::{COMMON_PARAMS, SpriteClass};
use crate::effects::{EffectDef, EffectKind, compile_effect};
use crate::error::VgdlError;
use crate::level::LevelText;
use crate::state::{MAX_RESOURCES, NO_RES, Sprite};
use crate::values::{Dir, ValueReader, color_by_name};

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
    /// ShootAvatar's weapons, in `stype` order.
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
    /// Chaser's `maxDistance` (-1: unlimited).
    pub max_distance: f64,
    /// Flicker's or Resource's `limit`.
    pub limit: i32,
    /// Resource's `value`.
    pub value: i32,
    /// A spawner whose `prob` is strictly between 0 and 1 (GVGAI `is_stochastic`).
    pub is_stochastic_spawn: bool,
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
    /// A freshly created sprite of this type (position and id filled in on creation).
    pub template: Sprite,
}

/// A TIME effect: a delegate effect run on a type's sprites on a schedule.
#[derive(Clone, Debug)]
pub struct TimeDef {
    /// The type whose sprites it runs on (`None`: runs once without sprites).
    pub itype: Option<u16>,
    /// The delegate effect.
    pub effect: usize,
    /// Ticks between runs.
    pub timer: i32,
    /// Rescheduled after each run.
    pub repeating: bool,
    /// The first tick it runs (GVGAI's `nextExecution`).
    pub first: i32,
    /// Score added per run (the TimeEffect's own `scoreChange`).
    pub score: i32,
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
    /// Fires when the tick reaches `limit`.
    Timeout,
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
    /// The leaf types in draw order (the trace's `n` keys).
    pub leaf_order: Vec<u16>,
    /// Every effect; interactions refer to them by index (one object per VGDL line, as in GVGAI).
    pub effects: Vec<EffectDef>,
    /// Pair effects grouped by pair, pairs in order of first appearance.
    pub pairs: Vec<(u16, u16, Vec<usize>)>,
    /// EOS entries in definition order, one per EOS line (GVGAI's duplicated-list quirk).
    pub eos_order: Vec<u16>,
    /// The EOS effects of each type.
    pub eos_effects: Vec<Vec<usize>>,
    /// TIME effects in file order.
    pub time_effects: Vec<TimeDef>,
    /// Terminations in file order.
    pub terminations: Vec<TermDef>,
    /// Resource type ids that sprites may hold, ascending (index = slot in [`Sprite::res`]).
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

const WALL: u16 = 0;
const AVATAR: u16 = 1;

struct Node<'a> {
    name: String,
    class: Option<(String, Pos)>,
    params: Vec<&'a Param>,
    itypes: Vec<u16>,
    subtypes: Vec<u16>,
    is_leaf: bool,
    singleton: bool,
    pos: Pos,
}

struct Registry<'a> {
    names: Vec<String>,
    nodes: Vec<Option<Node<'a>>>,
    order: Vec<u16>,
}

impl<'a> Registry<'a> {
    fn register(&mut self, name: &str) -> u16 {
        if let Some(i) = self.names.iter().position(|n| n == name) {
            return i as u16;
        }
        self.names.push(name.to_string());
        self.nodes.push(None);
        (self.names.len() - 1) as u16
    }

    fn id(&self, name: &str) -> Option<u16> {
        self.names.iter().position(|n| n == name).map(|i| i as u16)
    }

    fn parse(
        &mut self,
        nodes: &'a [SpriteNode],
        parent_class: Option<&(String, Pos)>,
        parent_args: &[&'a Param],
        parent_types: &[u16],
    ) {
        for el in nodes {
            let id = self.register(&el.name);
            let mut types = parent_types.to_vec();
            types.push(id);
            let own_class = el.class.as_ref().map(|c| (c.clone(), el.pos));
            // GVGAI's quirk: an ancestor's class replaces the node's own.
            let class = parent_class.cloned().or(own_class.clone());
            let mut args: Vec<&'a Param> = parent_args.to_vec();
            for p in &el.params {
                args.retain(|a| a.key != p.key);
                args.push(p);
            }
            let singleton = el.params.iter().any(|p| p.key == "singleton" && p.value.eq_ignore_ascii_case("true"));
            let node = Node {
                name: el.name.clone(),
                class,
                params: args.clone(),
                itypes: types.clone(),
                subtypes: types.clone(),
                is_leaf: el.children.is_empty(),
                singleton,
                pos: el.pos,
            };
            self.nodes[id as usize] = Some(node);
            if el.children.is_empty() {
                self.order.retain(|&t| t != id);
                self.order.push(id);
            } else {
                let child_class = own_class.as_ref().or(parent_class);
                self.parse(&el.children, child_class, &args, &types);
                let mut subs = self.nodes[id as usize].as_ref().map(|n| n.subtypes.clone()).unwrap_or_default();
                for child in &el.children {
                    if let Some(cid) = self.id(&child.name)
                        && let Some(cn) = &self.nodes[cid as usize]
                    {
                        for &s in &cn.subtypes {
                            if !subs.contains(&s) {
                                subs.push(s);
                            }
                        }
                    }
                }
                if let Some(n) = self.nodes[id as usize].as_mut() {
                    n.subtypes = subs;
                }
            }
        }
    }
}

fn located(file: &str, pos: Pos, msg: impl Into<String>) -> VgdlError {
    // Every error names a real place: a position that was never set points at the file's start.
    VgdlError::new(file, pos.line.max(1), pos.column.max(1), msg)
}

/// Where sprite type `name` is defined in the SpriteSet (the file's start for the built-in types).
fn sprite_pos(ast: &GameAst, name: &str) -> Pos {
    ast.all_sprites().into_iter().find(|n| n.name == name).map_or(Pos { line: 1, column: 1 }, |n| n.pos)
}

/// ` (defined at line L)` for a type written in the SpriteSet, or nothing for a built-in one.
fn definition_hint(ast: &GameAst, name: &str) -> String {
    match ast.all_sprites().into_iter().find(|n| n.name == name) {
        Some(n) => format!(" (defined at line {} without a class)", n.pos.line),
        None => String::new(),
    }
}

fn supported_list(names: impl Iterator<Item = &'static str>) -> String {
    names.collect::<Vec<_>>().join(", ")
}

impl GameDef {
    /// Compiles a parsed game and level.
    pub fn compile(ast: &GameAst, level: &LevelText) -> Result<GameDef, VgdlError> {
        let file = ast.file.as_str();
        let vr = ValueReader { file };
        if ast.class != "BasicGame" {
            return Err(located(
                file,
                Pos { line: 1, column: 1 },
                format!("game class `{}` is not supported (supported: BasicGame)", ast.class),
            ));
        }
        let mut square_size: Option<i32> = None;
        for p in &ast.params {
            match p.key.as_str() {
                "square_size" => square_size = Some(vr.int(p)?),
                "key_handler" => {}
                "no_players" if p.value == "1" => {}
                _ => {
                    return Err(
                        vr.err(p, format!("unknown game parameter `{}` (supported: square_size, key_handler)", p.key))
                    );
                }
            }
        }

        let mut reg = Registry { names: Vec::new(), nodes: Vec::new(), order: Vec::new() };
        reg.register("wall");
        reg.register("avatar");
        reg.order.push(WALL);
        reg.order.push(AVATAR);
        reg.parse(&ast.sprites, None, &[], &[]);
        let ntypes = reg.names.len();
        if ntypes > u16::MAX as usize / 2 {
            return Err(located(file, Pos { line: 1, column: 1 }, "too many sprite types"));
        }

        // Draw order: avatar last, the rest as registered (GVGAI `changeSpriteOrder`).
        let mut sprite_order: Vec<u16> = reg.order.iter().copied().filter(|&t| t != AVATAR).collect();
        sprite_order.push(AVATAR);

        // Resource slots: every Resource-class type and every type an effect or avatar uses as a resource.
        let mut res_types: Vec<u16> = Vec::new();
        let class_of = |reg: &Registry, t: u16| -> Option<SpriteClass> {
            match &reg.nodes[t as usize] {
                Some(n) => n.class.as_ref().and_then(|(c, _)| SpriteClass::by_name(c)),
                None if t == WALL => Some(SpriteClass::Immovable),
                None if t == AVATAR => Some(SpriteClass::MovingAvatar),
                None => None,
            }
        };
        for t in 0..ntypes as u16 {
            if matches!(class_of(&reg, t), Some(SpriteClass::Resource | SpriteClass::ResourcePack)) {
                res_types.push(t);
            }
        }
        let lookup = |name: &str| reg.id(name);

        // Types.
        let mut types: Vec<TypeDef> = Vec::with_capacity(ntypes);
        for t in 0..ntypes {
            let td = build_type(&vr, &reg, t as u16, &lookup, &mut res_types)?;
            types.push(td);
        }

        // Interactions.
        let mut effects: Vec<EffectDef> = Vec::new();
        let mut pairs: Vec<(u16, u16, Vec<usize>)> = Vec::new();
        let mut eos_order: Vec<u16> = Vec::new();
        let mut eos_effects: Vec<Vec<usize>> = vec![Vec::new(); ntypes];
        let mut time_effects: Vec<TimeDef> = Vec::new();
        for ia in &ast.interactions {
            let is_time =
                ia.first.eq_ignore_ascii_case("TIME") || ia.seconds.iter().any(|s| s.eq_ignore_ascii_case("TIME"));
            let (ef, time) = compile_effect(&vr, ia, &lookup, is_time, &mut res_types)?;
            let idx = effects.len();
            let repeat = ef.repeat.max(0) as usize;
            effects.push(ef);
            let obj1 = lookup(&ia.first);
            if is_time {
                let (timer, repeating, first, score) = time.unwrap_or((-1, false, -1, 0));
                let target = if ia.first.eq_ignore_ascii_case("TIME") {
                    ia.seconds.first().and_then(|s| lookup(s))
                } else {
                    obj1
                };
                if target.is_none() && !ia.first.eq_ignore_ascii_case("TIME") {
                    return Err(located(file, ia.pos, format!("unknown sprite `{}` in TIME interaction", ia.first)));
                }
                time_effects.push(TimeDef { itype: target, effect: idx, timer, repeating, first, score });
                continue;
            }
            for (k, second) in ia.seconds.iter().enumerate() {
                let spos = ia.sprite_pos.get(k + 1).copied().unwrap_or(ia.pos);
                let obj2 = lookup(second);
                match (obj1, obj2) {
                    (Some(a), Some(b)) => {
                        let entry = match pairs.iter().position(|(x, y, _)| *x == a && *y == b) {
                            Some(i) => i,
                            None => {
                                pairs.push((a, b, Vec::new()));
                                pairs.len() - 1
                            }
                        };
                        for _ in 0..repeat {
                            pairs[entry].2.push(idx);
                        }
                    }
                    (Some(a), None) if second.eq_ignore_ascii_case("EOS") => {
                        eos_order.push(a);
                        eos_effects[a as usize].push(idx);
                    }
                    (None, Some(b)) if ia.first.eq_ignore_ascii_case("EOS") => {
                        eos_order.push(b);
                        eos_effects[b as usize].push(idx);
                    }
                    (None, _) => {
                        return Err(located(file, ia.pos, format!("unknown sprite `{}` in interaction", ia.first)));
                    }
                    (_, None) => {
                        return Err(located(file, spos, format!("unknown sprite `{second}` in interaction")));
                    }
                }
            }
        }

        // Terminations.
        let mut terminations = Vec::new();
        for t in &ast.terminations {
            terminations.push(compile_termination(&vr, t, &lookup)?);
        }

        // Resource slots and limits.
        res_types.sort_unstable();
        res_types.dedup();
        if res_types.len() > MAX_RESOURCES {
            return Err(located(
                file,
                Pos { line: 1, column: 1 },
                format!("the game uses {} resource types; at most {MAX_RESOURCES} are supported", res_types.len()),
            ));
        }
        let mut resource_slot_of = vec![NO_RES; ntypes];
        for (i, &t) in res_types.iter().enumerate() {
            resource_slot_of[t as usize] = i as u8;
        }
        let mut resource_limit = vec![0; ntypes];
        for (t, td) in types.iter().enumerate() {
            if matches!(td.class, Some(SpriteClass::Resource | SpriteClass::ResourcePack)) {
                resource_limit[t] = td.props.limit;
            }
        }

        // Level mapping: defaults first, then the game's lines (a later line for a char replaces it).
        let mut mapping: HashMap<char, (Vec<u16>, Pos)> = HashMap::new();
        mapping.insert('w', (vec![WALL], Pos::default()));
        mapping.insert('A', (vec![AVATAR], Pos::default()));
        for m in &ast.mappings {
            let mut ids = Vec::new();
            for name in &m.sprites {
                match lookup(name) {
                    Some(id) => ids.push(id),
                    None => {
                        return Err(located(
                            file,
                            m.pos,
                            format!("level mapping `{}` names unknown sprite `{name}`", m.ch),
                        ));
                    }
                }
            }
            mapping.insert(m.ch, (ids, m.pos));
        }

        let (w, h) = (level.width, level.height);
        let block_size = match square_size {
            Some(s) if s >= 1 => s,
            Some(s) => {
                return Err(located(file, Pos { line: 1, column: 1 }, format!("square_size {s} must be at least 1")));
            }
            None => (800 / w.max(h).max(1) as i32).max(2),
        };
        let mut level_sprites = Vec::new();
        for (row, line) in level.rows.iter().enumerate() {
            for (col, &c) in line.iter().enumerate() {
                if let Some((ids, mpos)) = mapping.get(&c) {
                    for &id in ids {
                        if types[id as usize].class.is_none() {
                            let name = &types[id as usize].name;
                            // The built-in `w`/`A` mappings have no line in the game file: point at the level.
                            if mpos.line == 0 {
                                return Err(VgdlError::new(
                                    &level.file,
                                    row + 1,
                                    col + 1,
                                    format!(
                                        "`{c}` places sprite `{name}` (the default mapping), which has no class{}",
                                        definition_hint(ast, name)
                                    ),
                                ));
                            }
                            return Err(located(
                                file,
                                *mpos,
                                format!("sprite `{name}` has no class and cannot be placed"),
                            ));
                        }
                        if level_sprites.len() >= MAX_SPRITES as usize {
                            // GVGAI would silently drop the rest of the level; a level it cannot build is broken.
                            return Err(VgdlError::new(
                                &level.file,
                                row + 1,
                                col + 1,
                                format!("the level places more than {MAX_SPRITES} sprites (GVGAI's limit) by here"),
                            ));
                        }
                        level_sprites.push((id, col as i32 * block_size, row as i32 * block_size));
                    }
                } else if c != ' ' {
                    return Err(VgdlError::new(
                        &level.file,
                        row + 1,
                        col + 1,
                        format!("level character `{c}` is not defined in the LevelMapping"),
                    ));
                }
            }
        }
        // Any type a spawn may create must have a class.
        for ef in &effects {
            for t in ef.kind.created_types() {
                if types[t as usize].class.is_none() {
                    let name = &types[t as usize].name;
                    let pos = if ef.pos.line == 0 { sprite_pos(ast, name) } else { ef.pos };
                    return Err(located(file, pos, format!("sprite `{name}` has no class, so it cannot be created")));
                }
            }
        }
        for td in &types {
            for t in td.props.itype.iter().chain(td.props.shoot_types.iter()) {
                if td.class.is_some_and(|c| {
                    c.is_avatar()
                        || matches!(c, SpriteClass::SpawnPoint | SpriteClass::Bomber | SpriteClass::RandomBomber)
                }) && types[*t as usize].class.is_none()
                {
                    let name = &types[*t as usize].name;
                    return Err(located(
                        file,
                        sprite_pos(ast, &td.name),
                        format!("sprite `{}` creates `{name}`, which has no class", td.name),
                    ));
                }
            }
        }

        let first_avatar =
            level_sprites.iter().find(|(t, _, _)| types[*t as usize].class.is_some_and(|c| c.is_avatar()));
        let avatar_actions = match first_avatar {
            Some((t, _, _)) => types[*t as usize].class.map(|c| c.avatar_actions().to_vec()).unwrap_or_default(),
            None => SpriteClass::MovingAvatar.avatar_actions().to_vec(),
        };
        let leaf_order = sprite_order.iter().copied().filter(|&t| types[t as usize].is_leaf).collect();

        let mut def = GameDef {
            file: file.to_string(),
            types,
            sprite_order,
            leaf_order,
            effects,
            pairs,
            eos_order,
            eos_effects,
            time_effects,
            terminations,
            resource_slots: res_types,
            resource_slot_of,
            resource_limit,
            block_size,
            grid: (w, h),
            level_sprites,
            avatar_actions,
            statics: Vec::new(),
            static_off: vec![0; ntypes + 1],
            static_cells: Vec::new(),
            cell_off: Vec::new(),
            static_slot: vec![u16::MAX; ntypes],
        };
        def.finish_templates();
        def.mark_inert();
        Ok(def)
    }

    fn finish_templates(&mut self) {
        let bs = self.block_size;
        for (t, td) in self.types.iter_mut().enumerate() {
            td.template.ty = t as u16;
            td.template.w = bs;
            td.template.h = bs;
            td.template.lw = bs;
            td.template.lh = bs;
        }
    }

    /// Marks types whose sprites provably never change: static classes with no timer whose sprites no
    /// effect moves or modifies (only kills or reads). Their level sprites become [`StaticSprite`]s.
    fn mark_inert(&mut self) {
        let mut touched = vec![false; self.types.len()];
        let mark = |def: &GameDef, touched: &mut Vec<bool>, t: u16| {
            for &s in &def.types[t as usize].subtypes {
                touched[s as usize] = true;
            }
        };
        for (a, b, efs) in &self.pairs {
            for &e in efs {
                let k = &self.effects[e].kind;
                if k.mutates_first() {
                    mark(self, &mut touched, *a);
                }
                if k.mutates_second() {
                    mark(self, &mut touched, *b);
                }
            }
        }
        for e in &self.effects {
            if let EffectKind::SubtractHealthPoints { itype: Some(t), .. } = e.kind {
                mark(self, &mut touched, t);
            }
        }
        for (t, efs) in self.eos_effects.iter().enumerate() {
            if !efs.is_empty() {
                mark(self, &mut touched, t as u16);
            }
        }
        for te in &self.time_effects {
            if let Some(t) = te.itype {
                mark(self, &mut touched, t);
            }
        }
        for (t, td) in self.types.iter_mut().enumerate() {
            td.inert = !touched[t]
                && td.template.ttl < 0
                && matches!(
                    td.class,
                    Some(SpriteClass::Immovable | SpriteClass::Door | SpriteClass::Portal | SpriteClass::Conveyor)
                )
                && td.props.is_static;
        }
    }

    /// The type called `name`.
    pub fn type_id(&self, name: &str) -> Option<u16> {
        self.types.iter().position(|t| t.name == name).map(|i| i as u16)
    }

    /// Screen size in pixels.
    pub fn screen_size(&self) -> (i32, i32) {
        (self.grid.0 as i32 * self.block_size, self.grid.1 as i32 * self.block_size)
    }
}

#[allow(clippy::type_complexity)]
fn build_type(
    vr: &ValueReader,
    reg: &Registry,
    t: u16,
    lookup: &dyn Fn(&str) -> Option<u16>,
    res_types: &mut Vec<u16>,
) -> Result<TypeDef, VgdlError> {
    let file = vr.file;
    // The built-in wall and avatar when the game does not define them.
    let builtin_wall = Param { key: "color".into(), value: "DARKGRAY".into(), pos: Pos::default() };
    let (name, class_name, params, itypes, subtypes, is_leaf, singleton, pos): (
        String,
        Option<(String, Pos)>,
        Vec<&Param>,
        Vec<u16>,
        Vec<u16>,
        bool,
        bool,
        Pos,
    ) = match &reg.nodes[t as usize] {
        Some(n) => (
            n.name.clone(),
            n.class.clone(),
            n.params.clone(),
            n.itypes.clone(),
            n.subtypes.clone(),
            n.is_leaf,
            n.singleton,
            n.pos,
        ),
        None if t == WALL => (
            "wall".into(),
            Some(("Immovable".into(), Pos::default())),
            vec![&builtin_wall],
            vec![WALL],
            vec![WALL],
            true,
            false,
            Pos::default(),
        ),
        None => (
            reg.names[t as usize].clone(),
            Some(("MovingAvatar".into(), Pos::default())),
            vec![],
            vec![t],
            vec![t],
            true,
            false,
            Pos::default(),
        ),
    };
    let mut subtypes = subtypes;
    if !subtypes.contains(&t) {
        subtypes.push(t);
    }
    let class = match &class_name {
        None => None,
        Some((c, cpos)) => match SpriteClass::by_name(c) {
            Some(k) => Some(k),
            None => {
                return Err(located(
                    file,
                    *cpos,
                    format!(
                        "sprite class `{c}` of `{name}` is not supported (supported: {})",
                        supported_list(SpriteClass::ALL.iter().map(|(n, _)| *n))
                    ),
                ));
            }
        },
    };
    let Some(class) = class else {
        // A class-less parent: never instantiated, parameters only inherited.
        return Ok(TypeDef {
            name,
            class: None,
            itypes,
            subtypes,
            is_leaf,
            singleton,
            color: None,
            hidden: false,
            invisible: false,
            props: default_props(SpriteClass::Immovable),
            inert: false,
            template: Sprite::default(),
        });
    };
    let mut props = default_props(class);
    let mut tpl = Sprite { ttl: -1, ..Sprite::default() };
    let mut color = class.default_color();
    let mut hidden = false;
    let mut invisible = false;
    let mut hp = 0;
    let mut max_hp = 0;
    let mut orientation = match class {
        SpriteClass::OrientedAvatar
        | SpriteClass::ShootAvatar
        | SpriteClass::MissileAvatar
        | SpriteClass::OngoingAvatar
        | SpriteClass::OngoingShootAvatar
        | SpriteClass::ShootOnlyAvatar
        | SpriteClass::Bomber
        | SpriteClass::BomberRandomMissile
        | SpriteClass::RandomBomber => Dir::RIGHT,
        // GVGAI's DNIL: "no direction chosen yet".
        SpriteClass::RandomMissile => Dir { x: -1.0, y: -1.0 },
        _ => Dir::NONE,
    };
    let mut stype: Option<&Param> = None;
    let mut ammo: Option<&Param> = None;
    for p in &params {
        let key = p.key.as_str();
        if !COMMON_PARAMS.contains(&key) && !class.own_params().contains(&key) {
            return Err(vr.err(
                p,
                format!(
                    "unknown parameter `{key}` for sprite `{name}` of class {} (supported: {})",
                    class.name(),
                    supported_list(COMMON_PARAMS.iter().chain(class.own_params().iter()).copied())
                ),
            ));
        }
        match key {
            "color" => color = color_by_name(&p.value).or(color),
            "hidden" => hidden = p.value.split(',').next().is_some_and(|v| v.eq_ignore_ascii_case("true")),
            "invisible" => invisible = p.value.split(',').next().is_some_and(|v| v.eq_ignore_ascii_case("true")),
            "speed" => props.speed = vr.real(p)?,
            "cooldown" => props.cooldown = vr.int(p)?,
            "orientation" => orientation = vr.dir(p)?,
            "is_static" => props.is_static = vr.bool(p)?,
            "only_active" => props.only_active = vr.bool(p)?,
            "stationary" => props.stationary = vr.bool(p)?,
            "portal" => props.portal = vr.bool(p)?,
            "is_npc" => props.is_npc = vr.bool(p)?,
            "rotateInPlace" => props.rotate_in_place = vr.bool(p)?,
            "is_oriented" => props.is_oriented = vr.bool(p)?,
            "healthPoints" => hp = vr.int(p)?,
            "maxHealthPoints" => max_hp = vr.int(p)?,
            "limitHealthPoints" => props.limit_hp = vr.int(p)?,
            "timeToLive" => tpl.ttl = vr.int(p)?,
            "singleton" | "solid" => {
                vr.bool(p)?;
            }
            // GVGAI assigns this string to an int field and fails, so only the grid physics exists.
            "physicstype" if !(p.value == "0" || p.value.eq_ignore_ascii_case("GRID") || p.value == "GridPhysics") => {
                return Err(vr.err(p, format!("physicstype `{}` is not supported (only grid physics)", p.value)));
            }
            "mass" | "shrinkfactor" | "randomtiling" | "frameRate" | "rotation" | "jump_strength" => {
                vr.real(p)?;
            }
            "autotiling" | "draw_arrow" => {
                vr.bool(p)?;
            }
            "stype" => stype = Some(p),
            "ammo" => ammo = Some(p),
            "stypeMissile" => {
                for t in p.value.split(',') {
                    let id = lookup(t).ok_or_else(|| vr.err(p, format!("unknown sprite `{t}` in stypeMissile")))?;
                    props.shoot_types.push(id);
                }
            }
            "prob" | "spreadprob" => props.prob = vr.real(p)?,
            "total" => props.total = vr.int(p)?,
            "spawnorientation" => props.spawn_orientation = vr.dir(p)?,
            "cons" => props.cons = vr.int(p)?,
            "fleeing" => props.fleeing = vr.bool(p)?,
            "maxDistance" => props.max_distance = vr.real(p)?,
            "limit" => props.limit = vr.int(p)?,
            "value" => props.value = vr.int(p)?,
            "minAmmo" => props.min_ammo = vr.int(p)?,
            "ammoCost" => props.ammo_cost = vr.int(p)?,
            _ => {}
        }
    }
    let unknown = |p: &Param, n: &str| vr.err(p, format!("unknown sprite `{n}` in `{}` of `{name}`", p.key));
    match class {
        SpriteClass::ShootAvatar | SpriteClass::OngoingShootAvatar | SpriteClass::ShootOnlyAvatar => {
            let Some(p) = stype else {
                if !is_leaf {
                    return Ok(parent_only(name, itypes, subtypes, singleton));
                }
                return Err(located(file, pos, format!("ShootAvatar `{name}` needs stype")));
            };
            for s in p.value.split(',') {
                props.shoot_types.push(lookup(s).ok_or_else(|| unknown(p, s))?);
            }
            if let Some(a) = ammo {
                if a.value.contains(',') {
                    return Err(vr.err(a, "one ammo type per avatar is supported (GVGAI allows one per weapon)"));
                }
                let id = lookup(&a.value).ok_or_else(|| unknown(a, &a.value))?;
                props.ammo = Some(id);
                res_types.push(id);
            }
        }
        SpriteClass::FlakAvatar => {
            let Some(p) = stype else {
                if !is_leaf {
                    return Ok(parent_only(name, itypes, subtypes, singleton));
                }
                return Err(located(file, pos, format!("FlakAvatar `{name}` needs stype")));
            };
            props.itype = Some(lookup(&p.value).ok_or_else(|| unknown(p, &p.value))?);
            if let Some(a) = ammo {
                let id = lookup(&a.value).ok_or_else(|| unknown(a, &a.value))?;
                props.ammo = Some(id);
                res_types.push(id);
            }
        }
        SpriteClass::Chaser | SpriteClass::Fleeing | SpriteClass::Portal => {
            let Some(p) = stype else {
                if !is_leaf {
                    return Ok(parent_only(name, itypes, subtypes, singleton));
                }
                return Err(located(file, pos, format!("{} `{name}` needs stype", class.name())));
            };
            props.itype = Some(lookup(&p.value).ok_or_else(|| unknown(p, &p.value))?);
        }
        SpriteClass::SpawnPoint
        | SpriteClass::Bomber
        | SpriteClass::RandomBomber
        | SpriteClass::BomberRandomMissile
        | SpriteClass::Spreader => {
            if let Some(p) = stype {
                props.itype = Some(lookup(&p.value).ok_or_else(|| unknown(p, &p.value))?);
            }
        }
        _ => {}
    }
    if class == SpriteClass::BomberRandomMissile && props.shoot_types.is_empty() && is_leaf {
        return Err(located(file, pos, format!("BomberRandomMissile `{name}` needs stypeMissile")));
    }
    match class {
        SpriteClass::SpawnPoint
        | SpriteClass::Bomber
        | SpriteClass::RandomBomber
        | SpriteClass::BomberRandomMissile => {
            props.is_stochastic_spawn = props.prob > 0.0 && props.prob < 1.0;
        }
        _ => {}
    }
    // postProcess: an orientation makes a sprite oriented; maxHP defaults to HP; cooldown >= 1.
    if !orientation.is_none() {
        props.is_oriented = true;
    }
    if max_hp == 0 {
        max_hp = hp;
    }
    if hp > max_hp {
        hp = max_hp;
    }
    if props.cooldown < 1 {
        props.cooldown = 1;
    }
    tpl.ori = orientation;
    tpl.hp = hp;
    tpl.max_hp = max_hp;
    tpl.start = -1;
    tpl.flags = Sprite::FIRST_TICK;
    tpl.res = [i32::MIN; MAX_RESOURCES];
    Ok(TypeDef {
        name,
        class: Some(class),
        itypes,
        subtypes,
        is_leaf,
        singleton,
        color,
        hidden,
        invisible,
        props,
        inert: false,
        template: tpl,
    })
}

/// A parent node whose class needs parameters only its children give: it keeps its class for inheritance but
/// cannot be instantiated.
fn parent_only(name: String, itypes: Vec<u16>, subtypes: Vec<u16>, singleton: bool) -> TypeDef {
    TypeDef {
        name,
        class: None,
        itypes,
        subtypes,
        is_leaf: false,
        singleton,
        color: None,
        hidden: false,
        invisible: false,
        props: default_props(SpriteClass::Immovable),
        inert: false,
        template: Sprite::default(),
    }
}

fn default_props(class: SpriteClass) -> Props {
    use SpriteClass::*;
    let mut p = Props {
        speed: 0.0,
        cooldown: 0,
        is_static: false,
        only_active: false,
        is_oriented: false,
        rotate_in_place: false,
        stationary: false,
        is_npc: false,
        portal: false,
        is_resource: false,
        limit_hp: 1000,
        itype: None,
        shoot_types: Vec::new(),
        ammo: None,
        min_ammo: -1,
        ammo_cost: 1,
        prob: 1.0,
        total: 0,
        spawn_orientation: Dir::NONE,
        cons: 0,
        fleeing: false,
        max_distance: -1.0,
        limit: 0,
        value: 0,
        is_stochastic_spawn: false,
    };
    match class {
        Immovable => p.is_static = true,
        Door => {
            p.is_static = true;
            p.portal = true;
        }
        Passive => {}
        Resource | ResourcePack => {
            p.limit = 2;
            p.value = 1;
            p.is_resource = true;
            p.is_static = class == ResourcePack;
        }
        Conveyor => {
            p.is_static = true;
            p.is_oriented = true;
        }
        Flicker | Spreader => p.limit = 1,
        OrientedFlicker => {
            p.limit = 1;
            p.is_oriented = true;
        }
        Missile | RandomMissile => {
            p.speed = 1.0;
            p.is_oriented = true;
        }
        RandomNPC | Chaser => {
            p.speed = 1.0;
            p.is_npc = true;
        }
        Fleeing => {
            p.speed = 1.0;
            p.is_npc = true;
            p.fleeing = true;
        }
        SpawnPoint => {
            p.cooldown = 1;
            p.is_static = true;
        }
        Bomber | BomberRandomMissile => {
            p.cooldown = 1;
            p.is_oriented = true;
            p.is_npc = true;
        }
        RandomBomber => {
            p.cooldown = 1;
            p.is_oriented = true;
            p.is_npc = true;
            p.speed = 1.0;
        }
        Portal => {
            p.is_static = true;
            p.portal = true;
        }
        MovingAvatar | HorizontalAvatar | VerticalAvatar | NullAvatar | FlakAvatar => p.speed = 1.0,
        OrientedAvatar | ShootAvatar | MissileAvatar | OngoingAvatar | OngoingShootAvatar | ShootOnlyAvatar => {
            p.speed = 1.0;
            p.is_oriented = true;
            p.rotate_in_place = true;
        }
    }
    p
}

fn compile_termination(
    vr: &ValueReader,
    t: &crate::ast::Termination,
    lookup: &dyn Fn(&str) -> Option<u16>,
) -> Result<TermDef, VgdlError> {
    let allowed: &[&str] = match t.class.as_str() {
        "SpriteCounter" | "SpriteCounterMore" => &["stype", "limit", "win", "count_score"],
        "MultiSpriteCounter" => &["stype1", "stype2", "stype3", "limit", "win", "min", "count_score"],
        "Timeout" => &["limit", "win", "count_score"],
        other => {
            return Err(located(
                vr.file,
                t.pos,
                format!(
                    "termination `{other}` is not supported (supported: SpriteCounter, MultiSpriteCounter, Timeout)"
                ),
            ));
        }
    };
    let mut limit = 0;
    let mut win = false;
    let mut stypes: [Option<u16>; 4] = [None; 4];
    let mut min = false;
    for p in &t.params {
        if !allowed.contains(&p.key.as_str()) {
            return Err(
                vr.err(p, format!("unknown parameter `{}` for {} (supported: {})", p.key, t.class, allowed.join(", ")))
            );
        }
        let st = |p: &Param| {
            lookup(&p.value).ok_or_else(|| vr.err(p, format!("unknown sprite `{}` in {}", p.value, t.class)))
        };
        match p.key.as_str() {
            "limit" => limit = vr.int(p)?,
            "win" => win = p.value.split(',').next().is_some_and(|v| v.eq_ignore_ascii_case("true")),
            "min" => min = vr.bool(p)?,
            "count_score" if vr.bool(p)? => {
                return Err(vr.err(p, "count_score=True is only meaningful with two players and is not supported"));
            }
            "stype" => stypes[0] = Some(st(p)?),
            "stype1" => stypes[1] = Some(st(p)?),
            "stype2" => stypes[2] = Some(st(p)?),
            "stype3" => stypes[3] = Some(st(p)?),
            _ => {}
        }
    }
    let kind = match t.class.as_str() {
        "SpriteCounter" => match stypes[0] {
            Some(itype) => TermKind::SpriteCounter { itype },
            None => return Err(located(vr.file, t.pos, "SpriteCounter needs stype")),
        },
        "SpriteCounterMore" => match stypes[0] {
            Some(itype) => TermKind::SpriteCounterMore { itype },
            None => return Err(located(vr.file, t.pos, "SpriteCounterMore needs stype")),
        },
        "MultiSpriteCounter" => {
            TermKind::MultiSpriteCounter { itypes: stypes[1..].iter().flatten().copied().collect(), min }
        }
        "Timeout" => TermKind::Timeout,
        other => return Err(located(vr.file, t.pos, format!("termination `{other}` is not supported"))),
    };
    Ok(TermDef { kind, limit, win })
}
