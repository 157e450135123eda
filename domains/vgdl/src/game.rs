//! [`VgdlGame`]: the forward model over a compiled game and level, implementing [`rhea_core::Game`].

use std::sync::Arc;

use rand::RngCore;
use rhea_core::{Action, Game, Outcome};

pub use crate::actions;
use crate::ast::GameAst;
use crate::classes::SpriteClass;
use crate::compile::{Diag, compile};
use crate::def::GameDef;
use crate::effects::Rules;
use crate::engine;
use crate::error::VgdlError;
use crate::level::{LevelText, parse_level};
use crate::parse::parse_game;
use crate::state::{NONE, Sprite, State, Winner};
use crate::values::Dir;
use crate::world;

/// How a game is loaded.
///
/// By default Rhea is as lenient as GVGAI: a parameter a class, effect or termination does not have, a level
/// mapping that names an undefined sprite, a level character without a mapping, characters beyond the first
/// row's width and an effect name GVGAI does not know (GVGAI stops reading the game there) are warnings, and
/// the game plays as in GVGAI. With `strict`, each of them is an error.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// Turn warnings into errors.
    pub strict: bool,
    /// Refuse new sprites beyond this many (`None`: GVGAI's limit of 10,000, [`MAX_SPRITES`]). A lower
    /// limit bounds what a runaway spawner costs (random games, fuzzing); games that stay under it play
    /// exactly as with GVGAI's.
    ///
    /// [`MAX_SPRITES`]: crate::def::MAX_SPRITES
    pub max_sprites: Option<u32>,
}

/// A VGDL game on one level: the shared definition plus the built initial state. Cloning is two `Arc` bumps.
#[derive(Clone, Debug)]
pub struct VgdlGame {
    def: Arc<GameDef>,
    rules: Arc<Rules>,
    initial: Arc<State>,
    warnings: Arc<[VgdlError]>,
    logged: usize,
    name: String,
}

/// One live sprite as the renderer sees it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpriteView {
    /// Type id (index into [`VgdlGame::type_names`]).
    pub type_id: u16,
    /// Left edge, pixels.
    pub x: i32,
    /// Top edge, pixels.
    pub y: i32,
    /// Width, pixels.
    pub w: i32,
    /// Height, pixels.
    pub h: i32,
}

/// A sprite in one of GVGAI's observation categories, with its squared distance to a reference point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observed {
    /// The sprite's type.
    pub type_id: u16,
    /// Its top-left corner.
    pub x: i32,
    /// Top edge.
    pub y: i32,
    /// Squared pixel distance to the reference (GVGAI `sqDist`).
    pub sq_dist: f64,
}

/// GVGAI's observation categories (`Types.TYPE_*`), decided per type as `getSpriteCategory` does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// An avatar.
    Avatar,
    /// A resource.
    Resource,
    /// A portal or door.
    Portal,
    /// A non-player character.
    Npc,
    /// A static sprite.
    Static,
    /// Anything else that moves.
    Movable,
}

impl VgdlGame {
    /// This game with every type's sprites updated one by one through the class dispatch (tests only: the
    /// per-type loops must be the same updates).
    #[cfg(test)]
    pub(crate) fn with_general_loops(&self) -> VgdlGame {
        let mut def = (*self.def).clone();
        for td in &mut def.types {
            td.sprite_loop = crate::def::SpriteLoop::General;
        }
        for entry in &mut def.update_order {
            entry.1 = crate::def::SpriteLoop::General;
        }
        VgdlGame { def: Arc::new(def), ..self.clone() }
    }

    /// Compiles a parsed game and level with GVGAI's leniency (see [`LoadOptions`]); what GVGAI would only
    /// log is in [`VgdlGame::warnings`].
    pub fn new(ast: &GameAst, level: &LevelText) -> Result<VgdlGame, VgdlError> {
        VgdlGame::with_options(ast, level, LoadOptions::default())
    }

    /// Compiles a parsed game and level; with `options.strict`, every warning is an error instead.
    pub fn with_options(ast: &GameAst, level: &LevelText, options: LoadOptions) -> Result<VgdlGame, VgdlError> {
        let mut diag = Diag { strict: options.strict, warnings: Vec::new(), logged: 0, unknown_fields: Vec::new() };
        let (mut def, rules) = compile(ast, level, &mut diag)?;
        if let Some(n) = options.max_sprites {
            def.max_sprites = def.max_sprites.min(i32::try_from(n).unwrap_or(i32::MAX));
        }
        let mut initial = engine::initial_state(&def, &rules);
        engine::split_statics(&mut def, &mut initial);
        def.touch = engine::plan_touch(&def, &rules);
        def.lines = engine::plan_lines(&def, &rules);
        let name = ast.file.rsplit('/').next().unwrap_or(&ast.file).trim_end_matches(".txt").to_string();
        Ok(VgdlGame {
            def: Arc::new(def),
            rules: Arc::new(rules),
            initial: Arc::new(initial),
            warnings: diag.warnings.into(),
            logged: diag.logged,
            name,
        })
    }

    /// Parses and compiles a game and a level from their texts (file names are for error messages), with
    /// GVGAI's leniency.
    pub fn from_sources(
        game_text: &str,
        game_file: &str,
        level_text: &str,
        level_file: &str,
    ) -> Result<VgdlGame, VgdlError> {
        VgdlGame::from_sources_with(game_text, game_file, level_text, level_file, LoadOptions::default())
    }

    /// [`VgdlGame::from_sources`] with options.
    pub fn from_sources_with(
        game_text: &str,
        game_file: &str,
        level_text: &str,
        level_file: &str,
        options: LoadOptions,
    ) -> Result<VgdlGame, VgdlError> {
        let ast = parse_game(game_text, game_file)?;
        let level = parse_level(level_text, level_file)?;
        VgdlGame::with_options(&ast, &level, options)
    }

    /// How many messages GVGAI's `Logger` holds in `state` (the recordings' `w`): those of loading (see
    /// [`VgdlGame::warnings`]) plus the unknown parameters of every type it has created a sprite of.
    pub fn logger_messages(&self, state: &State) -> usize {
        let created: usize = self
            .def
            .types
            .iter()
            .filter(|td| td.unknown_params > 0)
            .filter(|td| {
                let bit = td.props.cont.template_bit;
                bit < 64 && state.templated & (1 << bit) != 0
            })
            .map(|td| usize::from(td.unknown_params))
            .sum();
        self.logged + created
    }

    /// What GVGAI would only have logged while loading: each a located message about something ignored.
    pub fn warnings(&self) -> &[VgdlError] {
        &self.warnings
    }

    /// Renames the game (the name used in logs and results).
    pub fn with_name(mut self, name: impl Into<String>) -> VgdlGame {
        self.name = name.into();
        self
    }

    /// The compiled definition.
    pub fn def(&self) -> &GameDef {
        &self.def
    }

    /// The state after level building (the trace's `t = -1` line).
    pub fn initial(&self) -> &State {
        &self.initial
    }

    /// Pixels per cell.
    pub fn block_size(&self) -> i32 {
        self.def.block_size
    }

    /// Screen width and height in pixels.
    pub fn screen_size(&self) -> (i32, i32) {
        self.def.screen_size()
    }

    /// Level width and height in cells.
    pub fn grid_size(&self) -> (usize, usize) {
        self.def.grid
    }

    /// Every type name, by type id.
    pub fn type_names(&self) -> Vec<&str> {
        self.def.types.iter().map(|t| t.name.as_str()).collect()
    }

    /// A type's VGDL `color` (GVGAI colour names) or its class default; `None` when GVGAI would pick at random.
    pub fn type_color(&self, type_id: u16) -> Option<[u8; 3]> {
        self.def.types.get(type_id as usize).and_then(|t| t.color)
    }

    /// Whether a type is `invisible=True` (not drawn).
    pub fn type_invisible(&self, type_id: u16) -> bool {
        self.def.types.get(type_id as usize).is_some_and(|t| t.invisible)
    }

    /// GVGAI's observation category of a type.
    pub fn category(&self, type_id: u16) -> Category {
        let t = &self.def.types[type_id as usize];
        let p = &t.props;
        if t.class.is_some_and(|c| c.is_avatar()) {
            Category::Avatar
        } else if p.is_resource {
            Category::Resource
        } else if p.portal {
            Category::Portal
        } else if p.is_npc {
            Category::Npc
        } else if p.is_static {
            Category::Static
        } else {
            Category::Movable
        }
    }

    /// Live sprites in draw order (GVGAI `spriteOrder`, creation order within a type), disabled ones left out.
    pub fn sprites<'a>(&'a self, state: &'a State) -> impl Iterator<Item = SpriteView> + 'a {
        self.def.sprite_order.iter().flat_map(move |&t| {
            let mut group = Vec::new();
            world::group_into(&self.def, state, t, &mut group);
            group.into_iter().filter_map(move |r| {
                let s = world::sprite(&self.def, state, r);
                (!s.has(Sprite::DISABLED)).then_some(SpriteView { type_id: s.ty, x: s.x, y: s.y, w: s.w, h: s.h })
            })
        })
    }

    /// Live (not disabled) sprites of type `t` alone, as the trace's `n` counts them.
    pub fn count_own(&self, state: &State, t: u16) -> usize {
        let mut group = Vec::new();
        world::group_into(&self.def, state, t, &mut group);
        group.into_iter().filter(|&r| !world::sprite(&self.def, state, r).has(Sprite::DISABLED)).count()
    }

    /// The avatar's top-left corner in pixels, if there is an avatar.
    pub fn avatar_position(&self, state: &State) -> Option<(i32, i32)> {
        state.avatar().map(|a| (a.x, a.y))
    }

    /// The avatar's orientation.
    pub fn avatar_orientation(&self, state: &State) -> Option<Dir> {
        state.avatar().map(|a| a.ori)
    }

    /// The avatar's hit points.
    pub fn avatar_health(&self, state: &State) -> Option<i32> {
        state.avatar().map(|a| a.hp)
    }

    /// The avatar's type id.
    pub fn avatar_type(&self, state: &State) -> Option<u16> {
        state.avatar().map(|a| a.ty)
    }

    /// Whether the avatar exists and is not disabled (killed).
    pub fn avatar_alive(&self, state: &State) -> bool {
        state.avatar().is_some_and(|a| !a.has(Sprite::DISABLED))
    }

    /// The avatar's resources as (type id, amount), in type-id order, as GVGAI's inventory map holds them.
    pub fn avatar_resources(&self, state: &State) -> Vec<(u16, i32)> {
        if state.avatar().is_none() {
            return Vec::new();
        }
        self.def
            .resource_slots
            .iter()
            .enumerate()
            .filter(|(slot, _)| state.raw_res(state.avatar, *slot) != i32::MIN)
            .map(|(slot, &t)| (t, state.raw_res(state.avatar, slot)))
            .collect()
    }

    /// GVGAI's `getNPCPositions(avatar)` / `getPortalsPositions(avatar)`: one list per visible type of the
    /// category (type-id order), each sorted by squared distance to the avatar; `None` if no such type is known.
    ///
    /// A type is "known" when it has sprites now or at level start (GVGAI remembers every type it has seen).
    pub fn positions_by_type(&self, state: &State, category: Category) -> Option<Vec<Vec<Observed>>> {
        let (rx, ry) = state.avatar().map(|a| (a.x as f64, a.y as f64)).unwrap_or((-1.0, -1.0));
        let mut out = Vec::new();
        for (t, td) in self.def.types.iter().enumerate() {
            let t = t as u16;
            if td.hidden || td.class.is_none() || self.category(t) != category {
                continue;
            }
            if world::group_len(state, t) == 0 && world::group_len(&self.initial, t) == 0 {
                continue;
            }
            let mut group = Vec::new();
            world::group_into(&self.def, state, t, &mut group);
            let mut list: Vec<Observed> = group
                .iter()
                .map(|&r| {
                    let s = world::sprite(&self.def, state, r);
                    let (dx, dy) = (s.x as f64 - rx, s.y as f64 - ry);
                    Observed { type_id: t, x: s.x, y: s.y, sq_dist: dx * dx + dy * dy }
                })
                .collect();
            list.sort_by(|a, b| a.sq_dist.total_cmp(&b.sq_dist));
            out.push(list);
        }
        if out.is_empty() { None } else { Some(out) }
    }

    fn avatar_class(&self, state: &State) -> SpriteClass {
        match state.avatar() {
            Some(a) => self.def.types[a.ty as usize].class.unwrap_or(SpriteClass::MovingAvatar),
            None => SpriteClass::MovingAvatar,
        }
    }

    /// The avatar's win state.
    pub fn winner(&self, state: &State) -> Winner {
        state.winner
    }

    /// The action applied in the last tick, if the avatar acted.
    pub fn last_action(&self, state: &State) -> Option<u32> {
        (state.last_action >= 0).then_some(state.last_action as u32)
    }

    /// The index of the avatar sprite in [`State::sprites`], if any.
    pub fn avatar_index(&self, state: &State) -> Option<usize> {
        (state.avatar != NONE).then_some(state.avatar as usize)
    }
}

impl Game for VgdlGame {
    type State = State;

    fn name(&self) -> &str {
        &self.name
    }

    fn initial_state(&self, _rng: &mut dyn RngCore) -> State {
        (*self.initial).clone()
    }

    fn legal_actions<'a>(&'a self, state: &'a State) -> &'a [Action] {
        self.avatar_class(state).avatar_actions()
    }

    fn nil_action(&self) -> Option<Action> {
        Some(actions::NIL)
    }

    fn action_name(&self, action: Action) -> &str {
        actions::NAMES.get(action as usize).copied().unwrap_or("ACTION_NIL")
    }

    /// One GVGAI game cycle. An action outside the avatar's list is played as `ACTION_NIL`, as in GVGAI's
    /// real game loop (its forward model would turn it into key presses instead).
    fn advance(&self, state: &mut State, action: Action, rng: &mut dyn RngCore) {
        engine::step(&self.def, &self.rules, state, action, rng);
    }

    fn is_over(&self, state: &State) -> bool {
        state.ended
    }

    fn outcome(&self, state: &State) -> Outcome {
        match state.winner {
            Winner::Wins => Outcome::Win,
            Winner::Loses => Outcome::Loss,
            Winner::None => Outcome::None,
        }
    }

    fn score(&self, state: &State) -> f64 {
        state.score
    }

    fn tick(&self, state: &State) -> u64 {
        (state.tick + 1).max(0) as u64
    }

    fn final_score(&self, state: &State) -> f64 {
        if state.winner == Winner::Wins && state.score <= 0.0 { 1.0 } else { state.score }
    }

    /// The avatar's cell (its top-left corner's), as Gaina's RHv2 counts it for phenotype diversity; one
    /// key for no living avatar.
    fn phenotype(&self, state: &State) -> u64 {
        let bs = self.def.block_size.max(1);
        let cell = state
            .avatar()
            .filter(|a| !a.has(Sprite::DISABLED))
            .map(|a| (i64::from(a.x.div_euclid(bs)), i64::from(a.y.div_euclid(bs))));
        rhea_core::rhea::phenotype::cell_key(cell)
    }
}
