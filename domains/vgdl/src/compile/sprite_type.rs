//! One sprite type from its registry node: the class, GVGAI's `loadDefaults` for it, the parameters it reads
//! (inherited ones included) and `postProcess`.

use super::registry::{Node, Registry, WALL};
use super::{Diag, located, supported_list};
use crate::ast::Param;
use crate::classes::{COMMON_PARAMS, SpriteClass};
use crate::def::{ContProps, Props, SpriteLoop, TypeDef};
use crate::error::VgdlError;
use crate::state::Sprite;
use crate::values::{Dir, ValueReader, color_by_name};

/// What the parameter loop reads besides [`Props`].
struct Read<'p> {
    color: Option<[u8; 3]>,
    hidden: bool,
    invisible: bool,
    hp: i32,
    max_hp: i32,
    orientation: Dir,
    stype: Option<&'p Param>,
    ammo: Option<&'p Param>,
    /// Parameters the class does not have (GVGAI logs each once per sprite it creates).
    unknown: usize,
}

/// Builds type `t`, adding the resource types its avatar class uses as ammunition to `res_types`.
pub(super) fn build_type(
    vr: &ValueReader,
    reg: &Registry,
    t: u16,
    lookup: &dyn Fn(&str) -> Option<u16>,
    res_types: &mut Vec<u16>,
    diag: &mut Diag,
) -> Result<TypeDef, VgdlError> {
    let mut node = reg.node(t);
    if !node.subtypes.contains(&t) {
        node.subtypes.push(t);
    }
    let class = match &node.class {
        None => None,
        Some((c, cpos)) => match SpriteClass::by_name(c) {
            Some(k) => Some(k),
            None => {
                return Err(located(
                    vr.file,
                    *cpos,
                    format!(
                        "sprite class `{c}` of `{}` is not supported (supported: {})",
                        node.name,
                        supported_list(SpriteClass::ALL.iter().map(|(n, _)| *n))
                    ),
                ));
            }
        },
    };
    // A class-less parent: never instantiated, parameters only inherited.
    let Some(class) = class else { return Ok(parent_only(node)) };
    let mut props = default_props(class);
    let mut tpl = Sprite { ttl: -1, ..Sprite::default() };
    let mut read = read_params(vr, class, &node, lookup, &mut props, &mut tpl, diag)?;
    if read.unknown > 0 {
        diag.unknown_fields.push((t, read.unknown));
    }
    if t == WALL && reg.nodes[t as usize].is_none() {
        // GVGAI's built-in wall: `Immovable color=DARKGRAY solid=True`.
        read.color = color_by_name("DARKGRAY").or(read.color);
        props.cont.solid = true;
    }
    if !resolve_stypes(vr, class, &node, &read, lookup, &mut props, res_types)? {
        return Ok(parent_only(node));
    }
    if let SpriteClass::SpawnPoint
    | SpriteClass::Bomber
    | SpriteClass::RandomBomber
    | SpriteClass::BomberRandomMissile = class
    {
        props.is_stochastic_spawn = props.prob > 0.0 && props.prob < 1.0;
    }
    // postProcess: an orientation makes a sprite oriented; maxHP defaults to HP; cooldown >= 1.
    if !read.orientation.is_none() {
        props.is_oriented = true;
    }
    if read.max_hp == 0 {
        read.max_hp = read.hp;
    }
    if read.hp > read.max_hp {
        read.hp = read.max_hp;
    }
    if props.cooldown < 1 {
        props.cooldown = 1;
    }
    tpl.ori = read.orientation;
    tpl.speed = props.speed;
    tpl.hp = read.hp;
    tpl.max_hp = read.max_hp;
    tpl.start = -1;
    tpl.flags = Sprite::FIRST_TICK;
    if class == SpriteClass::WizardAvatar {
        // WizardAvatar's `last_block_time` (0) and `facing_dir` (right), kept in fields it has no other use for.
        tpl.start = 0;
        tpl.prev = crate::values::Step::Right;
    }
    Ok(TypeDef {
        name: node.name,
        class: Some(class),
        itypes: node.itypes,
        subtypes: node.subtypes,
        is_leaf: node.is_leaf,
        singleton: node.singleton,
        color: read.color,
        hidden: read.hidden,
        invisible: read.invisible,
        props,
        inert: false,
        sprite_loop: SpriteLoop::General,
        template: tpl,
        unknown_params: 0,
    })
}

/// The orientation a class starts with before any `orientation` parameter.
fn default_orientation(class: SpriteClass) -> Dir {
    match class {
        SpriteClass::OrientedAvatar
        | SpriteClass::ShootAvatar
        | SpriteClass::MissileAvatar
        | SpriteClass::OngoingAvatar
        | SpriteClass::OngoingShootAvatar
        | SpriteClass::ShootOnlyAvatar
        | SpriteClass::Bomber
        | SpriteClass::BomberRandomMissile
        | SpriteClass::RandomBomber
        | SpriteClass::SpawnPointMultiSprite
        | SpriteClass::OngoingTurningAvatar
        | SpriteClass::AimedAvatar
        | SpriteClass::BirdAvatar
        | SpriteClass::CarAvatar => Dir::RIGHT,
        // GVGAI's DNIL: "no direction chosen yet".
        SpriteClass::RandomMissile => Dir { x: -1.0, y: -1.0 },
        _ => Dir::NONE,
    }
}

fn read_params<'p>(
    vr: &ValueReader,
    class: SpriteClass,
    node: &Node<'p>,
    lookup: &dyn Fn(&str) -> Option<u16>,
    props: &mut Props,
    tpl: &mut Sprite,
    diag: &mut Diag,
) -> Result<Read<'p>, VgdlError> {
    let name = &node.name;
    let mut r = Read {
        color: class.default_color(),
        hidden: false,
        invisible: false,
        hp: 0,
        max_hp: 0,
        orientation: default_orientation(class),
        stype: None,
        ammo: None,
        unknown: 0,
    };
    let first_true = |p: &Param| p.value.split(',').next().is_some_and(|v| v.eq_ignore_ascii_case("true"));
    for &p in &node.params {
        let key = p.key.as_str();
        if !COMMON_PARAMS.contains(&key) && !class.own_params().contains(&key) {
            let e = vr.err(
                p,
                format!(
                    "unknown parameter `{key}` for sprite `{name}` of class {} (supported: {})",
                    class.name(),
                    supported_list(COMMON_PARAMS.iter().chain(class.own_params().iter()).copied())
                ),
            );
            diag.lenient(e, "ignored, as GVGAI does")?;
            r.unknown += 1;
            continue;
        }
        match key {
            "color" => r.color = color_by_name(&p.value).or(r.color),
            "hidden" => r.hidden = first_true(p),
            "invisible" => r.invisible = first_true(p),
            "speed" => props.speed = vr.real(p)?,
            "cooldown" => props.cooldown = vr.int(p)?,
            "orientation" => r.orientation = vr.dir(p)?,
            "is_static" => props.is_static = vr.bool(p)?,
            "only_active" => props.only_active = vr.bool(p)?,
            "stationary" => props.stationary = vr.bool(p)?,
            "portal" => props.portal = vr.bool(p)?,
            "is_npc" => props.is_npc = vr.bool(p)?,
            "rotateInPlace" => props.rotate_in_place = vr.bool(p)?,
            "is_oriented" => props.is_oriented = vr.bool(p)?,
            "healthPoints" => r.hp = vr.int(p)?,
            "maxHealthPoints" => r.max_hp = vr.int(p)?,
            "limitHealthPoints" => props.limit_hp = vr.int(p)?,
            "timeToLive" => tpl.ttl = vr.int(p)?,
            "singleton" | "autotiling" | "draw_arrow" => {
                vr.bool(p)?;
            }
            // GVGAI reads `GRID`/`CONT` as its `Types` constants (or the ints 0 and 1).
            "physicstype" => props.cont.on = physics_type(vr, p)?,
            "mass" => props.cont.mass = vr.real(p)?,
            "gravity" => props.cont.gravity = vr.real(p)?,
            "friction" => props.cont.friction = vr.real(p)?,
            "max_speed" => props.cont.max_speed = vr.real(p)?,
            "jump_strength" => props.cont.jump_strength = vr.real(p)?,
            "angle_diff" => props.cont.angle_diff = vr.real(p)?,
            "wMult" => props.cont.w_mult = size_mult(vr, p)?,
            "hMult" => props.cont.h_mult = size_mult(vr, p)?,
            "ground_speedup_factor" => props.cont.ground_speedup = vr.real(p)?,
            "air_slowdown_factor" => props.cont.air_slowdown = vr.real(p)?,
            "airsteering" => props.cont.airsteering = vr.bool(p)?,
            "probability" => props.cont.jump_prob = vr.real(p)?,
            "facing" => tpl.counter = vr.real(p)? as i32,
            "solid" => props.cont.solid = vr.bool(p)?,
            "rotation" => tpl.rotation = vr.real(p)?,
            "shrinkfactor" | "randomtiling" | "frameRate" => {
                vr.real(p)?;
            }
            "stype" => r.stype = Some(p),
            "ammo" => r.ammo = Some(p),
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
            "randomTarget" => props.random_target = vr.bool(p)?,
            "epsilon" => props.epsilon = vr.real(p)?,
            "maxDistance" => props.max_distance = vr.real(p)?,
            "limit" => props.limit = vr.int(p)?,
            "value" => props.value = vr.int(p)?,
            "minAmmo" => props.min_ammo = vr.int(p)?,
            "ammoCost" => props.ammo_cost = vr.int(p)?,
            _ => {}
        }
    }
    Ok(r)
}

/// `physicstype`: whether it names continuous physics (`CONT`, 1) rather than the grid (`GRID`, 0).
fn physics_type(vr: &ValueReader, p: &Param) -> Result<bool, VgdlError> {
    match p.value.as_str() {
        "0" | "GRID" | "GridPhysics" => Ok(false),
        "1" | "CONT" => Ok(true),
        v => Err(vr.err(p, format!("physicstype `{v}` is not one of GRID, CONT"))),
    }
}

/// `wMult`/`hMult`: a sprite's size in cells, positive and at most 100 (a sprite larger than 100 cells is
/// refused rather than risking overflow in pixel arithmetic).
fn size_mult(vr: &ValueReader, p: &Param) -> Result<f64, VgdlError> {
    let m = vr.real(p)?;
    if !(m > 0.0 && m <= 100.0) {
        return Err(vr.err(p, format!("parameter `{}` is {m}, outside its range (0, 100]", p.key)));
    }
    Ok(m)
}

/// Resolves the class's `stype` and `ammo` into type ids. `Ok(false)`: a parent node whose class needs an
/// `stype` only its children give.
fn resolve_stypes(
    vr: &ValueReader,
    class: SpriteClass,
    node: &Node,
    read: &Read,
    lookup: &dyn Fn(&str) -> Option<u16>,
    props: &mut Props,
    res_types: &mut Vec<u16>,
) -> Result<bool, VgdlError> {
    let name = &node.name;
    let unknown = |p: &Param, n: &str| vr.err(p, format!("unknown sprite `{n}` in `{}` of `{name}`", p.key));
    let needs = |what: &str| -> Result<bool, VgdlError> {
        if !node.is_leaf {
            return Ok(false);
        }
        Err(located(vr.file, node.pos, format!("{what} `{name}` needs stype")))
    };
    let needs_stype1 = || -> Result<bool, VgdlError> {
        if !node.is_leaf {
            return Ok(false);
        }
        Err(located(vr.file, node.pos, format!("{} `{name}` needs stype1", class.name())))
    };
    match class {
        SpriteClass::ShootAvatar
        | SpriteClass::OngoingShootAvatar
        | SpriteClass::ShootOnlyAvatar
        | SpriteClass::AimedAvatar
        | SpriteClass::SpaceshipAvatar
        | SpriteClass::WizardAvatar => {
            let Some(p) = read.stype else { return needs("ShootAvatar") };
            for s in p.value.split(',') {
                props.shoot_types.push(lookup(s).ok_or_else(|| unknown(p, s))?);
            }
            if let Some(a) = read.ammo {
                if a.value.contains(',') {
                    return Err(vr.err(a, "one ammo type per avatar is supported (GVGAI allows one per weapon)"));
                }
                let id = lookup(&a.value).ok_or_else(|| unknown(a, &a.value))?;
                props.ammo = Some(id);
                res_types.push(id);
            }
        }
        SpriteClass::FlakAvatar => {
            let Some(p) = read.stype else { return needs("FlakAvatar") };
            props.itype = Some(lookup(&p.value).ok_or_else(|| unknown(p, &p.value))?);
            if let Some(a) = read.ammo {
                let id = lookup(&a.value).ok_or_else(|| unknown(a, &a.value))?;
                props.ammo = Some(id);
                res_types.push(id);
            }
        }
        SpriteClass::SpawnPointMultiSprite => {
            // GVGAI's `explode`: names that are not sprites are -1 and spawn nothing.
            if let Some(p) = node.params.iter().rev().find(|p| p.key == "stypes") {
                props.shoot_types.extend(p.value.split(',').filter_map(lookup));
            }
        }
        SpriteClass::PathAltChaser
        | SpriteClass::RandomPathAltChaser
        | SpriteClass::AlternateChaser
        | SpriteClass::RandomAltChaser => {
            // GVGAI splits `stype1` into types. Without one its `postProcess` fails on the missing string, and
            // a name that is no sprite (-1) fails its first update, when it counts that type's sprites.
            let Some(p) = node.params.iter().rev().find(|p| p.key == "stype1") else { return needs_stype1() };
            for s in p.value.split(',') {
                props.shoot_types.push(lookup(s).ok_or_else(|| unknown(p, s))?);
            }
        }
        SpriteClass::OngoingTurningAvatar => {
            // Without `spawnBehind` GVGAI's int field stays 0: the wall type.
            props.itype = Some(match node.params.iter().rev().find(|p| p.key == "spawnBehind") {
                Some(p) => lookup(&p.value).ok_or_else(|| unknown(p, &p.value))?,
                None => 0,
            });
        }
        SpriteClass::Chaser
        | SpriteClass::Fleeing
        | SpriteClass::Portal
        | SpriteClass::PathChaser
        | SpriteClass::LosChaser => {
            let Some(p) = read.stype else { return needs(class.name()) };
            props.itype = Some(lookup(&p.value).ok_or_else(|| unknown(p, &p.value))?);
        }
        SpriteClass::SpawnPoint
        | SpriteClass::Bomber
        | SpriteClass::RandomBomber
        | SpriteClass::BomberRandomMissile
        | SpriteClass::Spreader => {
            if let Some(p) = read.stype {
                props.itype = Some(lookup(&p.value).ok_or_else(|| unknown(p, &p.value))?);
            }
        }
        _ => {}
    }
    if class == SpriteClass::BomberRandomMissile && props.shoot_types.is_empty() && node.is_leaf {
        return Err(located(vr.file, node.pos, format!("BomberRandomMissile `{name}` needs stypeMissile")));
    }
    Ok(true)
}

/// A parent node that cannot be instantiated (no class, or a class that needs parameters only its children
/// give): it keeps its parameters for inheritance.
fn parent_only(node: Node) -> TypeDef {
    TypeDef {
        name: node.name,
        class: None,
        itypes: node.itypes,
        subtypes: node.subtypes,
        is_leaf: node.is_leaf,
        singleton: node.singleton,
        color: None,
        hidden: false,
        invisible: false,
        props: default_props(SpriteClass::Immovable),
        inert: false,
        sprite_loop: SpriteLoop::General,
        template: Sprite::default(),
        unknown_params: 0,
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
        random_target: false,
        epsilon: 0.0,
        max_distance: -1.0,
        limit: 0,
        value: 0,
        is_stochastic_spawn: false,
        cont: ContProps::default(),
    };
    match class {
        Immovable => p.is_static = true,
        Door => {
            p.is_static = true;
            p.portal = true;
        }
        Passive | SpriteProducer => {}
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
        Missile | RandomMissile | ErraticMissile => {
            p.speed = 1.0;
            p.is_oriented = true;
        }
        RandomNPC | Chaser | PathChaser | LosChaser | PathAltChaser | RandomPathAltChaser | AlternateChaser
        | RandomAltChaser => {
            p.speed = 1.0;
            p.is_npc = true;
        }
        RandomInertial => {
            p.speed = 1.0;
            p.is_npc = true;
            p.is_oriented = true;
            p.cont.on = true;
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
        SpawnPointMultiSprite => {
            p.cooldown = 1;
            p.is_static = true;
            p.is_oriented = true;
            p.is_npc = true;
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
        OrientedAvatar | ShootAvatar | MissileAvatar | OngoingAvatar | OngoingShootAvatar | ShootOnlyAvatar
        | OngoingTurningAvatar => {
            p.speed = 1.0;
            p.is_oriented = true;
            p.rotate_in_place = true;
        }
        AimedAvatar | BirdAvatar | CarAvatar | LanderAvatar | SpaceshipAvatar => {
            p.is_oriented = true;
            p.rotate_in_place = true;
            (p.speed, p.cont.angle_diff) = match class {
                AimedAvatar => (0.0, 0.15),
                BirdAvatar => (1.0, 0.0),
                CarAvatar => (0.0, 0.15),
                _ => (5.0, 0.3),
            };
            p.stationary = class == AimedAvatar;
            if class == BirdAvatar {
                p.cont.jump_strength = 10.0;
            }
        }
        PlatformerAvatar | WizardAvatar => {
            p.speed = if class == WizardAvatar { 0.0 } else { 1.0 };
            p.cont.jump_strength = 10.0;
            p.cont.max_speed = 30.0;
        }
        Walker | WalkerJumper => {
            p.speed = 5.0;
            p.cont.max_speed = 5.0;
            p.is_oriented = true;
            if class == WalkerJumper {
                p.cont.jump_strength = 1.0;
            }
        }
    }
    p
}
