//! Runtime dispatch over the domains: a game name on the command line or in an experiment file
//! becomes an [`AnyGame`].
//!
//! Names: `gridwalk`, `gridwalk-slip` (the core's test domains).

use std::path::PathBuf;

use anyhow::{Result, bail};
use rhea_core::testing::GridWalk;

/// Where games are looked up and how domain options are set.
#[derive(Clone, Debug, Default)]
pub struct GameOptions {
    /// A GVGAI-style folder of VGDL games (`--games-dir`, or `RHEA_GVGAI_DIR`); bundled games otherwise.
    pub games_dir: Option<PathBuf>,
}

/// A game of any domain, ready to play.
#[derive(Clone, Debug)]
pub enum AnyGame {
    /// A core test domain.
    Grid(GridWalk),
}

/// Calls `$body` with `$g` bound to the concrete game inside an [`AnyGame`].
#[macro_export]
macro_rules! with_game {
    ($any:expr, $g:ident => $body:expr) => {
        match $any {
            $crate::domains::AnyGame::Grid($g) => $body,
        }
    };
}

/// The names of the built-in test domains.
pub const TEST_DOMAINS: &[&str] = &["gridwalk", "gridwalk-slip"];

impl AnyGame {
    /// Resolves `name` at `level` (levels are ignored by domains without them).
    pub fn resolve(name: &str, level: usize, options: &GameOptions) -> Result<AnyGame> {
        let _ = (level, options);
        match name {
            "gridwalk" => Ok(AnyGame::Grid(GridWalk::new(8, 8, 60))),
            "gridwalk-slip" => Ok(AnyGame::Grid(GridWalk::slippery(8, 8, 60, 0.2))),
            other => bail!("unknown game `{other}`; known: {}", TEST_DOMAINS.join(", ")),
        }
    }

    /// The game's name as results record it.
    pub fn name(&self) -> String {
        with_game!(self, g => rhea_core::Game::name(g).to_string())
    }
}
