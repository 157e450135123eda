//! Interaction effects: which ones exist, their parameters and GVGAI defaults (`ontology/effects/...`).
//!
//! The engine (`engine.rs`) runs them; this file only compiles an InteractionSet line into an [`EffectDef`].

use crate::ast::{Interaction, Param, Pos};
use crate::error::VgdlError;
use crate::values::ValueReader;

/// What an effect does, with its parameters resolved to type ids.
#[derive(Clone, Debug, PartialEq)]
pub enum EffectKind {
    /// Kills the first sprite.
    KillSprite,
    /// Kills both sprites.
    KillBoth,
    /// Kills every sprite of `itype`.
    KillAll {
        /// The type killed.
        itype: u16,
    },
    /// Moves the first sprite back to where it was before this tick (or flush against the second).
    StepBack {
        /// Snap flush against the second sprite instead.
        pixel_perfect: bool,
    },
    /// Replaces the first sprite with a new sprite of `itype`.
    TransformTo {
        /// The new type.
        itype: u16,
        /// Also kill the second sprite.
        kill_second: bool,
        /// Always copy the orientation.
        force_orientation: bool,
    },
    /// Transforms every sprite of `itype` into `itype_to`.
    TransformToAll {
        /// The type transformed.
        itype: u16,
        /// The new type.
        itype_to: u16,
        /// Also kill the second sprite.
        kill_second: bool,
        /// Always copy the orientation.
        force_orientation: bool,
    },
    /// Steps back, moves down twice and reverses.
    TurnAround,
    /// Negates the orientation.
    ReverseDirection,
    /// A random base direction.
    FlipDirection,
    /// Jumps to the opposite screen edge.
    WrapAround {
        /// Cells from the edge.
        offset: f64,
    },
    /// Every sprite returns to its previous rectangle.
    UndoAll {
        /// Types left alone.
        not_types: Vec<u16>,
    },
    /// Pushes the first sprite along the second's last move.
    BounceForward,
    /// Changes the first sprite's amount of `resource`.
    ChangeResource {
        /// The resource type.
        resource: u16,
        /// The change.
        value: i32,
        /// Kill the second sprite when applied.
        kill_resource: bool,
    },
    /// The first sprite (a Resource) goes into the second's inventory.
    CollectResource {
        /// Kill the resource when collected.
        kill_resource: bool,
    },
    /// Kills the first sprite if the second holds at least `limit` of `resource`.
    KillIfOtherHasMore {
        /// The resource type.
        resource: u16,
        /// The threshold.
        limit: i32,
        /// Also take `limit` from the second.
        subtract: bool,
    },
    /// Kills the first sprite if it holds at least `limit` of `resource`.
    KillIfHasMore {
        /// The resource type.
        resource: u16,
        /// The threshold.
        limit: i32,
    },
    /// Kills the first sprite if it holds at most `limit` of `resource`.
    KillIfHasLess {
        /// The resource type.
        resource: u16,
        /// The threshold.
        limit: i32,
    },
    /// Spawns `itype` on the first sprite if it holds at least `limit` of `resource`.
    SpawnIfHasMore {
        /// The resource type.
        resource: u16,
        /// The threshold.
        limit: i32,
        /// The spawned type.
        itype: u16,
        /// Amount taken when spawning.
        spend: i32,
    },
    /// Spawns `itype` on the first sprite if it holds at most `limit` of `resource`.
    SpawnIfHasLess {
        /// The resource type.
        resource: u16,
        /// The threshold.
        limit: i32,
        /// The spawned type.
        itype: u16,
    },
    /// With probability `prob`, the first sprite takes the second's orientation (both must be oriented).
    AttractGaze {
        /// Also line up with the second sprite across the new heading.
        align: bool,
    },
    /// Kills the first sprite if it stood still or the two met head-on.
    KillIfFrontal,
    /// Kills the first sprite if it stood still or the two did not meet head-on.
    KillIfNotFrontal,
    /// Kills the first sprite if the second came down onto it from above.
    KillIfFromAbove,
    /// Spawns `itype` where the second sprite was before this tick, if it has left that spot.
    SpawnBehind {
        /// The spawned type.
        itype: u16,
    },
    /// Spawns `itype` one cell from the second sprite (`dx`, `dy` in cells), from its last position with
    /// `step_back` (GVGAI spawnAbove/Below/Left/Right).
    SpawnNextTo {
        /// The spawned type.
        itype: u16,
        /// Cell offset, x.
        dx: i32,
        /// Cell offset, y.
        dy: i32,
        /// Use the second sprite's last position (nothing if it has not left it).
        step_back: bool,
    },
    /// For the rest of this tick, pairs (the first sprite's type, `itype`) skip effects named `effect`.
    ShieldFrom {
        /// The shielded-against type.
        itype: u16,
        /// Index in [`EFFECTS`] of the blocked effect.
        effect: u16,
    },
    /// Moves the first sprite onto the second (and takes its orientation with `orient`).
    Align {
        /// Also copy the orientation.
        orient: bool,
    },
    /// Transforms the first sprite into `itype` when the count of `count_type` is in `[geq, leq]`,
    /// else into `else_type` if given.
    TransformIfCount {
        /// The new type when the count is in range.
        itype: u16,
        /// The counted type (with subtypes, disabled sprites included, as GVGAI's `getNumSprites`).
        count_type: u16,
        /// The new type otherwise.
        else_type: Option<u16>,
        /// Lower bound.
        geq: i32,
        /// Upper bound.
        leq: i32,
        /// Also kill the second sprite.
        kill_second: bool,
        /// Always copy the orientation.
        force_orientation: bool,
    },
    /// Transforms the first sprite into a random other member of `itype`'s subtype list.
    TransformToRandomChild {
        /// The parent type.
        itype: u16,
        /// Also kill the second sprite.
        kill_second: bool,
        /// Always copy the orientation.
        force_orientation: bool,
    },
    /// Adds hit points while they stay below the limit.
    AddHealthPoints {
        /// Points added.
        value: i32,
        /// Kill the second sprite when applied.
        kill_second: bool,
    },
    /// Adds hit points, capped at the limit.
    AddHealthPointsToMax {
        /// Points added.
        value: i32,
        /// Kill the second sprite.
        kill_second: bool,
    },
    /// Removes hit points and kills at `limit`.
    SubtractHealthPoints {
        /// Points removed.
        value: i32,
        /// Apply to the first sprite of this type instead.
        itype: Option<u16>,
        /// Kill threshold.
        limit: i32,
        /// Score when it kills.
        score_if_killed: i32,
    },
    /// Moves to a random exit of the portal's `stype`.
    TeleportToExit,
    /// Adds a copy of the first sprite's type at its position.
    CloneSprite,
    /// Adds `itype` at the first sprite's position.
    Spawn {
        /// The spawned type.
        itype: u16,
    },
}

/// One InteractionSet line's effect object (shared by all pairs on the line, as in GVGAI).
#[derive(Clone, Debug)]
pub struct EffectDef {
    /// What it does.
    pub kind: EffectKind,
    /// `scoreChange` (the first player's value).
    pub score: i32,
    /// `prob` (used by spawn and spawnIfHasMore).
    pub prob: f64,
    /// `repeat`: how many times the pair list holds it.
    pub repeat: i32,
    /// Where the effect name is.
    pub pos: Pos,
    /// Index of the effect's name in [`EFFECTS`] (what `shieldFrom` matches).
    pub name_id: u16,
}

/// Every supported effect with its own parameters.
pub const EFFECTS: &[(&str, &[&str])] = &[
    ("killSprite", &[]),
    ("killBoth", &[]),
    ("killAll", &["stype"]),
    ("stepBack", &["pixelPerfect"]),
    ("transformTo", &["stype", "killSecond", "forceOrientation"]),
    ("transformToAll", &["stype", "stypeTo", "killSecond", "forceOrientation"]),
    ("turnAround", &[]),
    ("reverseDirection", &[]),
    ("flipDirection", &[]),
    ("wrapAround", &["offset"]),
    ("undoAll", &["notStype"]),
    ("bounceForward", &[]),
    ("changeResource", &["resource", "value", "killResource"]),
    ("collectResource", &["killResource"]),
    ("killIfOtherHasMore", &["resource", "limit", "subtract"]),
    ("killIfHasMore", &["resource", "limit"]),
    ("killIfHasLess", &["resource", "limit"]),
    ("spawnIfHasMore", &["resource", "limit", "stype", "spend"]),
    ("spawnIfHasLess", &["resource", "limit", "stype"]),
    ("attractGaze", &["align"]),
    ("killIfFrontal", &[]),
    ("spawnBehind", &["stype"]),
    ("spawnAbove", &["stype", "stepBack"]),
    ("spawnBelow", &["stype", "stepBack"]),
    ("spawnLeft", &["stype", "stepBack"]),
    ("spawnRight", &["stype", "stepBack"]),
    ("shieldFrom", &["stype", "ftype"]),
    ("align", &["orient"]),
    ("transformIfCount", &["stype", "stypeCount", "estype", "geq", "leq", "killSecond", "forceOrientation"]),
    ("transformToRandomChild", &["stype", "killSecond", "forceOrientation"]),
    ("killIfNotFrontal", &[]),
    ("killIfFromAbove", &[]),
    ("addHealthPoints", &["value", "killSecond"]),
    ("addHealthPointsToMax", &["value", "killSecond"]),
    ("subtractHealthPoints", &["value", "stype", "limit", "scoreChangeIfKilled"]),
    ("teleportToExit", &[]),
    ("cloneSprite", &[]),
    ("spawn", &["stype"]),
];

const EFFECT_COMMON: &[&str] = &["scoreChange", "prob", "repeat"];
const TIME_PARAMS: &[&str] = &["timer", "repeating", "nextExecution"];

impl EffectKind {
    /// Whether the effect can change the first sprite other than by killing it (so it cannot be static).
    pub fn mutates_first(&self) -> bool {
        use EffectKind::*;
        matches!(
            self,
            TurnAround
                | ReverseDirection
                | FlipDirection
                | WrapAround { .. }
                | BounceForward
                | ChangeResource { .. }
                | SpawnIfHasMore { .. }
                | AttractGaze { .. }
                | Align { .. }
                | AddHealthPoints { .. }
                | AddHealthPointsToMax { .. }
                | SubtractHealthPoints { .. }
                | TeleportToExit
        )
    }

    /// Whether the effect can change the second sprite other than by killing it.
    pub fn mutates_second(&self) -> bool {
        matches!(self, EffectKind::CollectResource { .. } | EffectKind::KillIfOtherHasMore { subtract: true, .. })
    }

    /// The types the effect may create.
    pub fn created_types(&self) -> Vec<u16> {
        match self {
            EffectKind::TransformTo { itype, .. } | EffectKind::Spawn { itype } => vec![*itype],
            EffectKind::SpawnIfHasMore { itype, .. }
            | EffectKind::SpawnIfHasLess { itype, .. }
            | EffectKind::SpawnBehind { itype }
            | EffectKind::SpawnNextTo { itype, .. } => vec![*itype],
            EffectKind::TransformToAll { itype_to, .. } => vec![*itype_to],
            EffectKind::TransformIfCount { itype, else_type, .. } => {
                std::iter::once(*itype).chain(*else_type).collect()
            }
            _ => Vec::new(),
        }
    }
}

/// The TIME part of a line: (timer, repeating, first run tick, score per run).
pub type TimeParts = (i32, bool, i32, i32);

/// Compiles one InteractionSet line's effect, adding any resource types it uses to `res_types`.
pub(crate) fn compile_effect(
    vr: &ValueReader,
    ia: &Interaction,
    lookup: &dyn Fn(&str) -> Option<u16>,
    is_time: bool,
    res_types: &mut Vec<u16>,
) -> Result<(EffectDef, Option<TimeParts>), VgdlError> {
    let name = ia.effect.as_str();
    let Some((_, own)) = EFFECTS.iter().find(|(n, _)| *n == name) else {
        let all: Vec<&str> = EFFECTS.iter().map(|(n, _)| *n).collect();
        return Err(VgdlError::new(
            vr.file,
            ia.effect_pos.line,
            ia.effect_pos.column,
            format!("effect `{name}` is not supported (supported: {})", all.join(", ")),
        ));
    };
    let get = |k: &str| Param::find(&ia.params, k);
    for p in &ia.params {
        let k = p.key.as_str();
        if !(own.contains(&k) || EFFECT_COMMON.contains(&k) || (is_time && TIME_PARAMS.contains(&k))) {
            let mut allowed: Vec<&str> = own.iter().chain(EFFECT_COMMON.iter()).copied().collect();
            if is_time {
                allowed.extend_from_slice(TIME_PARAMS);
            }
            return Err(
                vr.err(p, format!("unknown parameter `{k}` for effect {name} (supported: {})", allowed.join(", ")))
            );
        }
    }
    let int_or = |k: &str, d: i32| -> Result<i32, VgdlError> { get(k).map(|p| vr.int(p)).unwrap_or(Ok(d)) };
    let bool_or = |k: &str, d: bool| -> Result<bool, VgdlError> { get(k).map(|p| vr.bool(p)).unwrap_or(Ok(d)) };
    let epos = ia.effect_pos;
    let need_type = |k: &str| -> Result<u16, VgdlError> {
        match get(k) {
            Some(p) => {
                lookup(&p.value).ok_or_else(|| vr.err(p, format!("unknown sprite `{}` in `{k}` of {name}", p.value)))
            }
            None => Err(VgdlError::new(vr.file, epos.line, epos.column, format!("effect {name} needs `{k}`"))),
        }
    };
    let score_of = |p: &Param| -> Result<i32, VgdlError> {
        let first = p.value.split(',').next().unwrap_or("");
        first.parse::<i32>().map_err(|_| vr.err(p, format!("`{}` must be an integer, found `{}`", p.key, p.value)))
    };
    let score = get("scoreChange").map(score_of).unwrap_or(Ok(0))?;
    let prob = get("prob").map(|p| vr.real(p)).unwrap_or(Ok(1.0))?;
    let repeat = int_or("repeat", 1)?;
    let mut res = |k: &str| -> Result<u16, VgdlError> {
        let t = need_type(k)?;
        res_types.push(t);
        Ok(t)
    };
    let kind = match name {
        "killSprite" => EffectKind::KillSprite,
        "killBoth" => EffectKind::KillBoth,
        "killAll" => EffectKind::KillAll { itype: need_type("stype")? },
        "stepBack" => EffectKind::StepBack { pixel_perfect: bool_or("pixelPerfect", false)? },
        "transformTo" => EffectKind::TransformTo {
            itype: need_type("stype")?,
            kill_second: bool_or("killSecond", false)?,
            force_orientation: bool_or("forceOrientation", false)?,
        },
        "transformToAll" => EffectKind::TransformToAll {
            itype: need_type("stype")?,
            itype_to: need_type("stypeTo")?,
            kill_second: bool_or("killSecond", false)?,
            force_orientation: bool_or("forceOrientation", false)?,
        },
        "turnAround" => EffectKind::TurnAround,
        "reverseDirection" => EffectKind::ReverseDirection,
        "flipDirection" => EffectKind::FlipDirection,
        "wrapAround" => EffectKind::WrapAround { offset: get("offset").map(|p| vr.real(p)).unwrap_or(Ok(0.0))? },
        "undoAll" => {
            let mut not_types = Vec::new();
            if let Some(p) = get("notStype") {
                for s in p.value.split(',') {
                    not_types.push(lookup(s).ok_or_else(|| vr.err(p, format!("unknown sprite `{s}` in notStype")))?);
                }
            }
            EffectKind::UndoAll { not_types }
        }
        "bounceForward" => EffectKind::BounceForward,
        "changeResource" => EffectKind::ChangeResource {
            resource: res("resource")?,
            value: int_or("value", 1)?,
            kill_resource: bool_or("killResource", false)?,
        },
        "collectResource" => EffectKind::CollectResource { kill_resource: bool_or("killResource", true)? },
        "killIfOtherHasMore" => EffectKind::KillIfOtherHasMore {
            resource: res("resource")?,
            limit: int_or("limit", 0)?,
            subtract: bool_or("subtract", false)?,
        },
        "killIfHasMore" => EffectKind::KillIfHasMore { resource: res("resource")?, limit: int_or("limit", 0)? },
        "killIfHasLess" => EffectKind::KillIfHasLess { resource: res("resource")?, limit: int_or("limit", 0)? },
        "spawnIfHasMore" => EffectKind::SpawnIfHasMore {
            resource: res("resource")?,
            limit: int_or("limit", 0)?,
            itype: need_type("stype")?,
            spend: int_or("spend", 0)?,
        },
        "spawnIfHasLess" => EffectKind::SpawnIfHasLess {
            resource: res("resource")?,
            limit: int_or("limit", 0)?,
            itype: need_type("stype")?,
        },
        "attractGaze" => EffectKind::AttractGaze { align: bool_or("align", false)? },
        "killIfFrontal" => EffectKind::KillIfFrontal,
        "align" => EffectKind::Align { orient: bool_or("orient", true)? },
        "transformIfCount" => EffectKind::TransformIfCount {
            itype: need_type("stype")?,
            count_type: need_type("stypeCount")?,
            else_type: match get("estype") {
                Some(_) => Some(need_type("estype")?),
                None => None,
            },
            geq: int_or("geq", 0)?,
            leq: int_or("leq", crate::def::MAX_SPRITES)?,
            kill_second: bool_or("killSecond", false)?,
            force_orientation: bool_or("forceOrientation", false)?,
        },
        "transformToRandomChild" => EffectKind::TransformToRandomChild {
            itype: need_type("stype")?,
            kill_second: bool_or("killSecond", false)?,
            force_orientation: bool_or("forceOrientation", false)?,
        },
        "spawnBehind" => EffectKind::SpawnBehind { itype: need_type("stype")? },
        "spawnAbove" | "spawnBelow" | "spawnLeft" | "spawnRight" => {
            let (dx, dy) = match name {
                "spawnAbove" => (0, -1),
                "spawnBelow" => (0, 1),
                "spawnLeft" => (-1, 0),
                _ => (1, 0),
            };
            EffectKind::SpawnNextTo { itype: need_type("stype")?, dx, dy, step_back: bool_or("stepBack", false)? }
        }
        "shieldFrom" => {
            let itype = need_type("stype")?;
            let Some(p) = get("ftype") else {
                return Err(VgdlError::new(vr.file, epos.line, epos.column, "effect shieldFrom needs `ftype`"));
            };
            let Some(effect) = EFFECTS.iter().position(|(n, _)| *n == p.value) else {
                return Err(vr.err(p, format!("`ftype` names unknown effect `{}`", p.value)));
            };
            EffectKind::ShieldFrom { itype, effect: effect as u16 }
        }
        "killIfNotFrontal" => EffectKind::KillIfNotFrontal,
        "killIfFromAbove" => EffectKind::KillIfFromAbove,
        "addHealthPoints" => {
            EffectKind::AddHealthPoints { value: int_or("value", 1)?, kill_second: bool_or("killSecond", false)? }
        }
        "addHealthPointsToMax" => {
            EffectKind::AddHealthPointsToMax { value: int_or("value", 1)?, kill_second: bool_or("killSecond", false)? }
        }
        "subtractHealthPoints" => EffectKind::SubtractHealthPoints {
            value: int_or("value", 1)?,
            itype: match get("stype") {
                Some(_) => Some(need_type("stype")?),
                None => None,
            },
            limit: int_or("limit", 0)?,
            score_if_killed: get("scoreChangeIfKilled").map(score_of).unwrap_or(Ok(0))?,
        },
        "teleportToExit" => EffectKind::TeleportToExit,
        "cloneSprite" => EffectKind::CloneSprite,
        "spawn" => EffectKind::Spawn { itype: need_type("stype")? },
        other => {
            return Err(VgdlError::new(
                vr.file,
                epos.line,
                epos.column,
                format!("effect `{other}` is not implemented"),
            ));
        }
    };
    let time = if is_time {
        let timer = int_or("timer", -1)?;
        let repeating = bool_or("repeating", false)?;
        // GVGAI: a given nextExecution is replaced by `timer` (planExecution with no game).
        let first = if get("nextExecution").is_some() && int_or("nextExecution", -1)? != -1 { timer } else { -1 };
        if repeating && timer <= 0 {
            let p = get("timer");
            let (l, c) = p.map(|p| (p.pos.line, p.pos.column)).unwrap_or((epos.line, epos.column));
            return Err(VgdlError::new(vr.file, l, c, "a repeating TIME effect needs timer >= 1"));
        }
        Some((timer, repeating, first, score))
    } else {
        None
    };
    let name_id = EFFECTS.iter().position(|(n, _)| *n == name).unwrap_or(0) as u16;
    Ok((EffectDef { kind, score, prob, repeat, pos: ia.effect_pos, name_id }, time))
}
