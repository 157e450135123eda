//! A GVGAI-compatible VGDL engine with a fast, flat forward model.
//!
//! * [`parse_game`] and [`parse_level`] read GVGAI's VGDL and level text into a [`GameAst`] and a [`LevelText`].
//! * [`VgdlGame::new`] (or [`VgdlGame::from_sources`]) compiles them into an immutable [`GameDef`] (and the interaction rules) shared
//!   behind an `Arc`, and builds the initial [`State`]. [`VgdlGame`] implements [`rhea_core::Game`].
//! * [`State`] is flat: sprites are plain structs in one vector, indexed per type; copying a warm state
//!   allocates nothing.
//! * The engine follows GVGAI's tick order, physics and effects, drawing randomness from the caller's RNG at
//!   the same points as the Java engine, so a game seeded with [`JavaRandom::new`] replays GVGAI exactly.
//! * [`Tracer`] writes the per-tick JSON lines of GVGAI's reference recordings.
//! * The `simple-state` evaluator (GVGAI's `SimpleStateHeuristic`) is registered with `rhea_core`'s registry.
//!
//! The crate does no file IO and never panics on bad input: every problem in a game or level is a
//! [`VgdlError`] located at `file:line:col`.
//!
//! # What is supported
//!
//! Grid physics, one player, `BasicGame` (parameters `square_size`, `key_handler`, `obs`). The coverage table
//! in the crate's `README.md` lists every class, effect and termination of GVGAI's VGDL, supported or not,
//! with the corpus games that use it; [`SpriteClass::ALL`] and [`effects::supported`] list what this build
//! has.
//!
//! Loading is as lenient as GVGAI's: what GVGAI only logs (a parameter a class does not have, a mapping to an
//! undefined sprite, an unmapped level character, rows longer than the first, an effect name GVGAI does not
//! know) is a located warning in [`VgdlGame::warnings`], and the game plays as in GVGAI.
//! `strict: true` in [`LoadOptions`] makes each of them an error. What GVGAI refuses, or has and Rhea lacks, is
//! always a load error that names it and lists what is supported.
//!
//! ```
//! use rhea_core::Game;
//! use rhea_vgdl::{JavaRandom, VgdlGame};
//!
//! let game = VgdlGame::from_sources(
//!     "BasicGame\n  SpriteSet\n    goal > Immovable\n  InteractionSet\n    avatar wall > stepBack\n    goal avatar > killSprite scoreChange=1\n  LevelMapping\n    g > goal\n  TerminationSet\n    SpriteCounter stype=goal limit=0 win=True\n",
//!     "tiny.txt",
//!     "wwwww\nwA gw\nwwwww\n",
//!     "tiny_lvl0.txt",
//! )
//! .unwrap();
//! let mut rng = JavaRandom::new(1);
//! let mut state = game.initial_state(&mut rng);
//! let right = game.legal_actions(&state)[1];
//! game.advance(&mut state, right, &mut rng);
//! game.advance(&mut state, right, &mut rng);
//! assert!(game.is_over(&state));
//! assert_eq!(game.score(&state), 1.0);
//! ```
#![deny(missing_docs)]

// VGDL front-end (parsing, levels, Java RNG, action files): owned by the front-end engineer.
pub mod actions_file;
pub mod ast;
pub mod error;
pub mod java_random;
pub mod level;
pub mod parse;
pub mod render;
pub mod replay;

pub use actions_file::{ActionsFile, ActionsHeader, parse_actions_file};
pub use ast::{GameAst, Interaction, Mapping, Param, Pos, SpriteNode, Termination};
pub use error::VgdlError;
pub use java_random::{JavaDraws, JavaRandom};
pub use level::{LevelText, parse_level};
pub use parse::parse_game;

// Engine, from the bottom layer up: definitions, sprite access, physics, effects, the tick; the compiler;
// the forward model.
pub mod actions;
pub mod classes;
mod compile;
mod continuous;
mod contphysics;
pub mod def;
pub mod effects;
mod engine;
pub mod game;
pub mod heuristic;
mod jmath;
pub mod pathfinder;
mod physics;
mod shooting;
pub mod state;
pub mod trace;
pub mod values;
mod world;

pub use classes::SpriteClass;
pub use def::GameDef;
pub use game::{Category, LoadOptions, Observed, SpriteView, VgdlGame};
pub use heuristic::SimpleState;
pub use state::{Sprite, State, Winner};
pub use trace::Tracer;
pub use values::{Dir, Step};

/// The 20 games of the seeding paper (Gaina, Lucas, Perez-Liebana, CEC 2017), by their GVGAI file names.
pub const PAPER_GAMES: [&str; 20] = [
    "aliens",
    "bait",
    "butterflies",
    "camelRace",
    "chase",
    "chopper",
    "crossfire",
    "digdug",
    "escape",
    "hungrybirds",
    "infection",
    "intersection",
    "lemmings",
    "missilecommand",
    "modality",
    "plaqueattack",
    "roguelike",
    "seaquest",
    "survivezombies",
    "waitforbreakfast",
];

/// Where the project's own versions of the 20 games live (`<game>.txt`, `<game>_lvl<N>.txt`).
pub const BUNDLED_GAMES_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/games");
