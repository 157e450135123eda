//! The compiler: a [`GameAst`] and a [`LevelText`] become the [`GameDef`] and the interaction [`Rules`] the
//! engine runs, with the type ids, orders and parameter inheritance of GVGAI's `VGDLParser`/`VGDLRegistry`
//! (see `ENGINE-NOTES.md` §4.1-4.2).
//!
//! What GVGAI refuses (an unknown class, termination or sprite name, an effect it has but Rhea lacks) is a
//! load error, located at the offending token. What GVGAI only logs and then ignores goes through [`Diag`]:
//! a located warning, or an error in strict mode.

mod inert;
mod level;
mod registry;
mod rules;
mod sprite_type;
mod terms;

use registry::{AVATAR, Registry};

use crate::ast::{GameAst, Param, Pos};
use crate::classes::SpriteClass;
use crate::def::{GameDef, MAX_SPRITES, TypeDef};
use crate::effects::Rules;
pub(crate) use crate::error::Diag;
use crate::error::VgdlError;
use crate::level::LevelText;
use crate::pathfinder::{MAX_PATH_CELLS, Paths};
use crate::state::{MAX_RESOURCES, NO_RES};
use crate::values::ValueReader;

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

const START: Pos = Pos { line: 1, column: 1 };

/// Compiles a parsed game and level.
pub(crate) fn compile(ast: &GameAst, level: &LevelText, diag: &mut Diag) -> Result<(GameDef, Rules), VgdlError> {
    let cut = truncated(ast, diag)?;
    let ast = cut.as_ref().unwrap_or(ast);
    let file = ast.file.as_str();
    let vr = ValueReader { file };
    if ast.class != "BasicGame" {
        return Err(located(
            file,
            START,
            format!("game class `{}` is not supported (supported: BasicGame)", ast.class),
        ));
    }
    let (square_size, obs) = game_params(&vr, ast, diag)?;
    let reg = Registry::new(&ast.sprites);
    let ntypes = reg.names.len();
    if ntypes > u16::MAX as usize / 2 {
        return Err(located(file, START, "too many sprite types"));
    }
    // Draw order: avatar last, the rest as registered (GVGAI `changeSpriteOrder`).
    let mut sprite_order: Vec<u16> = reg.order.iter().copied().filter(|&t| t != AVATAR).collect();
    sprite_order.push(AVATAR);
    let lookup = |name: &str| reg.id(name);

    // Resource slots: every Resource-class type and every type an effect or avatar uses as a resource.
    let mut res_types: Vec<u16> = Vec::new();
    let mut types: Vec<TypeDef> = Vec::with_capacity(ntypes);
    for t in 0..ntypes {
        types.push(sprite_type::build_type(&vr, &reg, t as u16, &lookup, &mut res_types, diag)?);
    }
    for (t, td) in types.iter().enumerate() {
        if matches!(td.class, Some(SpriteClass::Resource | SpriteClass::ResourcePack)) {
            res_types.push(t as u16);
        }
    }
    let rules = rules::compile_rules(&vr, ast, &lookup, ntypes, &mut res_types, diag)?;
    let mut terminations = Vec::new();
    for t in &ast.terminations {
        terminations.push(terms::compile_termination(&vr, t, &lookup, diag)?);
    }
    res_types.sort_unstable();
    res_types.dedup();
    if res_types.len() > MAX_RESOURCES {
        return Err(located(
            file,
            START,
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

    let mapping = level::char_map(ast, &lookup, diag)?;
    let (w, h) = (level.width, level.height);
    let block_size = match square_size {
        Some(s) if s >= 1 => s,
        Some(s) => return Err(located(file, START, format!("square_size {s} must be at least 1"))),
        None => (800 / w.max(h).max(1) as i32).max(2),
    };
    let level_sprites = level::level_sprites(ast, level, &types, &mapping, block_size, diag)?;
    check_created(ast, &types, &rules)?;

    let first_avatar = level_sprites.iter().find(|(t, _, _)| types[*t as usize].class.is_some_and(|c| c.is_avatar()));
    let avatar_actions = match first_avatar {
        Some((t, _, _)) => types[*t as usize].class.map(|c| c.avatar_actions().to_vec()).unwrap_or_default(),
        None => SpriteClass::MovingAvatar.avatar_actions().to_vec(),
    };
    let paths = path_table(&vr, obs, &types, &level_sprites, (w, h, block_size), &avatar_actions, &lookup)?;
    let leaf_order = sprite_order.iter().copied().filter(|&t| types[t as usize].is_leaf).collect();
    for (t, td) in types.iter_mut().enumerate() {
        let tpl = &mut td.template;
        tpl.ty = t as u16;
        // GVGAI's postProcess: `(int)(width * wMult)`, `(int)(height * hMult)`; the last rectangle was taken
        // before that, so it keeps one cell's size until the sprite's first tick.
        let c = td.props.cont;
        let (w, h) = ((block_size as f64 * c.w_mult) as i32, (block_size as f64 * c.h_mult) as i32);
        (tpl.w, tpl.h, tpl.lw, tpl.lh) = (w, h, block_size, block_size);
    }
    for &(t, n) in &diag.unknown_fields {
        types[t as usize].unknown_params = n.min(u16::MAX as usize) as u16;
    }
    // Types whose first creation matters get a bit in `State::templated`: a multi-cell type's first sprite
    // keeps a one-cell last rectangle, and GVGAI logs a type's unknown parameters when it creates its first.
    let mut bits = 0u8;
    for td in types.iter_mut() {
        let tpl = &td.template;
        if (tpl.w, tpl.h) != (tpl.lw, tpl.lh) || td.unknown_params > 0 {
            if bits < 64 {
                td.props.cont.template_bit = bits;
                bits += 1;
            } else {
                // Beyond 64 such types, every sprite gets its full last rectangle (GVGAI's first one would not).
                td.template.lw = td.template.w;
                td.template.lh = td.template.h;
            }
        }
    }
    let continuous = types.iter().any(|td| {
        let c = td.props.cont;
        td.class.is_some() && (c.on || c.w_mult != 1.0 || c.h_mult != 1.0)
    }) || types.iter().any(|td| td.class.is_some_and(|c| c.is_continuous_only()))
        || rules.effects.iter().any(|e| e.batched());
    let mut def = GameDef {
        file: file.to_string(),
        types,
        sprite_order,
        update_order: Vec::new(),
        leaf_order,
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
        static_cell_types: Vec::new(),
        static_blocks: Vec::new(),
        max_sprites: MAX_SPRITES,
        mask_uid: 0,
        touch: Default::default(),
        lines: Default::default(),
        counted: Vec::new(),
        subtypes: Default::default(),
        col_of: Vec::new(),
        row_of: Vec::new(),
        paths,
        continuous,
    };
    def.subtypes = crate::def::SubtypeTable::of_types(&def.types);
    def.counted = crate::engine::plan_counts(&def);
    inert::mark_inert(&mut def, &rules);
    Ok((def, rules))
}

/// The game's own parameters; returns `square_size` if given.
fn game_params<'a>(
    vr: &ValueReader,
    ast: &'a GameAst,
    diag: &mut Diag,
) -> Result<(Option<i32>, Option<&'a Param>), VgdlError> {
    let mut square_size = None;
    let mut obs = None;
    for p in &ast.params {
        match p.key.as_str() {
            "square_size" => square_size = Some(vr.int(p)?),
            "obs" => obs = Some(p),
            "key_handler" => {}
            "no_players" if p.value == "1" => {}
            _ => {
                diag.lenient(
                    vr.err(p, format!("unknown game parameter `{}` (supported: square_size, key_handler, obs)", p.key)),
                    "ignored, as GVGAI does",
                )?;
                diag.logged += 1;
            }
        }
    }
    Ok((square_size, obs))
}

/// GVGAI's path finder over the level as built: the cells holding a visible sprite of an `obs` type are
/// obstacles (names that are not sprites block nothing, as GVGAI's `explode` gives -1 for them).
fn path_table(
    vr: &ValueReader,
    obs: Option<&Param>,
    types: &[TypeDef],
    level_sprites: &[(u16, i32, i32)],
    (w, h, block_size): (usize, usize, i32),
    avatar_actions: &[u32],
    lookup: &dyn Fn(&str) -> Option<u16>,
) -> Result<Option<Paths>, VgdlError> {
    let chaser = types.iter().find(|t| {
        matches!(t.class, Some(SpriteClass::PathChaser | SpriteClass::PathAltChaser | SpriteClass::RandomPathAltChaser))
    });
    let Some(obs) = obs else {
        if let Some(t) = chaser {
            return Err(located(
                vr.file,
                START,
                format!(
                    "`{}` uses GVGAI's path finder, which needs the game parameter obs (GVGAI has no path finder without it)",
                    t.name
                ),
            ));
        }
        return Ok(None);
    };
    // Only the path-finding chasers read the table, so a game without them does not pay for it.
    if chaser.is_none() {
        return Ok(None);
    }
    if w * h > MAX_PATH_CELLS {
        return Err(
            vr.err(obs, format!("the level has {} cells; the path finder supports at most {MAX_PATH_CELLS}", w * h))
        );
    }
    let ids: Vec<u16> = obs.value.split(',').filter_map(lookup).collect();
    let mut blocked = vec![false; w * h];
    for &(t, x, y) in level_sprites {
        let (cx, cy) = (x / block_size, y / block_size);
        if ids.contains(&t) && !types[t as usize].hidden && (cx as usize) < w && (cy as usize) < h {
            blocked[cy as usize * w + cx as usize] = true;
        }
    }
    Ok(Some(Paths::build(w, h, &blocked, avatar_actions.len() == 3)))
}

/// GVGAI stops reading a game at an interaction whose effect it does not know (the parser's exception ends
/// `parseNodes`): the lines from there on, and every section after, are never read. Returns that shorter
/// game, if any line names such an effect.
fn truncated(ast: &GameAst, diag: &mut Diag) -> Result<Option<GameAst>, VgdlError> {
    let Some(ia) = ast.interactions.iter().find(|ia| {
        crate::effects::name_id(&ia.effect).is_none() && !crate::effects::GVGAI_EFFECTS.contains(&ia.effect.as_str())
    }) else {
        return Ok(None);
    };
    let at = ia.effect_pos;
    diag.lenient(
        VgdlError::new(
            &ast.file,
            at.line,
            at.column,
            format!(
                "effect `{}` does not exist in GVGAI (supported: {})",
                ia.effect,
                crate::effects::supported().map(|(n, _)| n).collect::<Vec<_>>().join(", ")
            ),
        ),
        "GVGAI stops reading the game here, so this line, the rest of the InteractionSet and the sections after \
         it are ignored",
    )?;
    // GVGAI's parseGame logs the factory's exception ("[PARSE ERROR] ... Error creating effect ...").
    diag.logged += 1;
    let line = ia.pos.line;
    let mut cut = ast.clone();
    cut.interactions.retain(|i| i.pos.line < line);
    cut.mappings.retain(|m| m.pos.line < line);
    cut.terminations.retain(|t| t.pos.line < line);
    cut.sprites.retain(|n| n.pos.line < line);
    Ok(Some(cut))
}

/// Every type a spawn, a transform or a spawning sprite may create must have a class.
fn check_created(ast: &GameAst, types: &[TypeDef], rules: &Rules) -> Result<(), VgdlError> {
    let file = ast.file.as_str();
    for ef in &rules.effects {
        for t in ef.kind.reach().creates {
            if types[t as usize].class.is_none() {
                let name = &types[t as usize].name;
                let pos = if ef.pos.line == 0 { sprite_pos(ast, name) } else { ef.pos };
                return Err(located(file, pos, format!("sprite `{name}` has no class, so it cannot be created")));
            }
        }
    }
    for ef in &rules.effects {
        if let crate::effects::EffectKind::UpdateSpawnType(u) = &ef.kind {
            let subs = &types[u.spawner as usize].subtypes;
            if let Some(&t) = subs.iter().find(|&&t| types[t as usize].class == Some(SpriteClass::BomberRandomMissile))
            {
                let name = &types[t as usize].name;
                return Err(located(
                    file,
                    ef.pos,
                    format!("updateSpawnType on the BomberRandomMissile `{name}` is not supported"),
                ));
            }
        }
    }
    for td in types {
        for t in td.props.itype.iter().chain(td.props.shoot_types.iter()) {
            if td.class.is_some_and(|c| {
                c.is_avatar() || matches!(c, SpriteClass::SpawnPoint | SpriteClass::Bomber | SpriteClass::RandomBomber)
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
    Ok(())
}
