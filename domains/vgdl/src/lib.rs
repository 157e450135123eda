//! A GVGAI-compatible VGDL engine (work in progress: see the VGDL issue).
#![deny(missing_docs)]

// VGDL front-end (parsing, levels, Java RNG, action files): owned by the front-end engineer.
pub mod actions_file;
pub mod ast;
pub mod error;
pub mod java_random;
pub mod level;
pub mod parse;

pub use actions_file::{ActionsFile, ActionsHeader, parse_actions_file};
pub use ast::{GameAst, Interaction, Mapping, Param, Pos, SpriteNode, Termination};
pub use error::VgdlError;
pub use java_random::{JavaDraws, JavaRandom};
pub use level::{LevelText, parse_level};
pub use parse::parse_game;
