//! Runtime dispatch over the domains: a game name on the command line or in an experiment file
//! becomes an [`AnyGame`].
//!
//! Names:
//! * `gridwalk`, `gridwalk-slip`: the core's test domains (levels ignored);
//! * `ptsp:MAP` or `ptsp:MAP@TICKS`: a bundled PTSP map (`rhea_ptsp::BUNDLED_MAPS`) or a map file path,
//!   with macro-actions of TICKS ticks (default 15; levels ignored);
//! * any other name: a VGDL game `<name>.txt` with level `<name>_lvl<N>.txt`, looked up in
//!   `--games-dir`, else in `RHEA_GVGAI_DIR`, else among the bundled games (`domains/vgdl/games`).
//!   A path to a `.txt` game file also works (its levels sit beside it).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use rhea_core::testing::GridWalk;
use rhea_ptsp::PtspGame;
use rhea_vgdl::VgdlGame;

/// The environment variable naming a GVGAI games folder (`examples/gridphysics` of a GVGAI checkout).
pub const GVGAI_DIR_VAR: &str = "RHEA_GVGAI_DIR";

/// Where games are looked up.
#[derive(Clone, Debug, Default)]
pub struct GameOptions {
    /// A GVGAI-style folder of VGDL games (`--games-dir`); when `None`, `RHEA_GVGAI_DIR`, then the bundled games.
    pub games_dir: Option<PathBuf>,
}

impl GameOptions {
    /// The VGDL folder names resolve in: the option, else `RHEA_GVGAI_DIR`, else the bundled games.
    pub fn vgdl_dir(&self) -> PathBuf {
        if let Some(d) = &self.games_dir {
            return d.clone();
        }
        match std::env::var_os(GVGAI_DIR_VAR) {
            Some(d) if !d.is_empty() => PathBuf::from(d),
            _ => PathBuf::from(rhea_vgdl::BUNDLED_GAMES_DIR),
        }
    }
}

/// A game of any domain, ready to play. Cloning is cheap (definitions are shared).
#[derive(Clone)]
pub enum AnyGame {
    /// A core test domain.
    Grid(GridWalk),
    /// A VGDL game on one level.
    Vgdl(VgdlGame),
    /// A PTSP map with macro-actions.
    Ptsp(PtspGame),
}

/// Calls `$body` with `$g` bound to the concrete game inside an [`AnyGame`].
#[macro_export]
macro_rules! with_game {
    ($any:expr, $g:ident => $body:expr) => {
        match $any {
            $crate::domains::AnyGame::Grid($g) => $body,
            $crate::domains::AnyGame::Vgdl($g) => $body,
            $crate::domains::AnyGame::Ptsp($g) => $body,
        }
    };
}

/// The names of the built-in test domains.
pub const TEST_DOMAINS: &[&str] = &["gridwalk", "gridwalk-slip"];

impl AnyGame {
    /// Resolves `name` at `level` (levels are ignored by domains without them).
    pub fn resolve(name: &str, level: usize, options: &GameOptions) -> Result<AnyGame> {
        match name {
            "gridwalk" => return Ok(AnyGame::Grid(GridWalk::new(8, 8, 60))),
            "gridwalk-slip" => return Ok(AnyGame::Grid(GridWalk::slippery(8, 8, 60, 0.2))),
            _ => {}
        }
        if let Some(spec) = name.strip_prefix("ptsp:") {
            return resolve_ptsp(spec).map(AnyGame::Ptsp);
        }
        resolve_vgdl(name, level, options).map(AnyGame::Vgdl)
    }

    /// The game's name as results record it.
    pub fn name(&self) -> String {
        with_game!(self, g => rhea_core::Game::name(g).to_string())
    }
}

fn resolve_ptsp(spec: &str) -> Result<PtspGame> {
    let (map, ticks) = rhea_ptsp::game::parse_game_spec(spec)?;
    if rhea_ptsp::bundled_map(map).is_some() {
        return Ok(rhea_ptsp::bundled_game(spec)?);
    }
    let path = Path::new(map);
    if !path.exists() {
        let names: Vec<&str> = rhea_ptsp::BUNDLED_MAPS.iter().map(|(n, _)| *n).collect();
        bail!("no PTSP map `{map}`: not a bundled map ({}) and not a file", names.join(", "));
    }
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let label = path.file_stem().map_or(map.to_string(), |s| s.to_string_lossy().into_owned());
    Ok(PtspGame::from_text(&text, &path.display().to_string(), &label)?.with_macro_length(ticks)?)
}

/// The game and level files of VGDL game `name` at `level`.
pub fn vgdl_files(name: &str, level: usize, options: &GameOptions) -> Result<(PathBuf, PathBuf)> {
    let as_path = Path::new(name);
    let (dir, stem) = if name.ends_with(".txt") && as_path.exists() {
        let dir = as_path.parent().map_or(PathBuf::from("."), Path::to_path_buf);
        let stem = as_path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        (dir, stem)
    } else {
        (options.vgdl_dir(), name.to_string())
    };
    let game = dir.join(format!("{stem}.txt"));
    let lvl = dir.join(format!("{stem}_lvl{level}.txt"));
    if !game.exists() {
        let mut known = list_vgdl_games(&dir);
        known.truncate(40);
        bail!(
            "unknown game `{name}`: no {} (known here: {}{}; also {} and ptsp:MAP)",
            game.display(),
            known.join(", "),
            if known.is_empty() { "none" } else { "" },
            TEST_DOMAINS.join(", ")
        );
    }
    if !lvl.exists() {
        bail!("game `{name}` has no level {level}: no {}", lvl.display());
    }
    Ok((game, lvl))
}

/// The VGDL games in `dir` (files `<name>.txt` with a `<name>_lvl0.txt` beside them), sorted.
pub fn list_vgdl_games(dir: &Path) -> Vec<String> {
    let mut out: Vec<String> = std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter_map(|e| e.file_name().to_str().map(str::to_string))
                .filter_map(|n| n.strip_suffix(".txt").map(str::to_string))
                .filter(|n| !n.contains("_lvl") && dir.join(format!("{n}_lvl0.txt")).exists())
                .collect()
        })
        .unwrap_or_default();
    out.sort();
    out
}

fn resolve_vgdl(name: &str, level: usize, options: &GameOptions) -> Result<VgdlGame> {
    let (game_path, level_path) = vgdl_files(name, level, options)?;
    let game_text =
        std::fs::read_to_string(&game_path).with_context(|| format!("cannot read {}", game_path.display()))?;
    let level_text =
        std::fs::read_to_string(&level_path).with_context(|| format!("cannot read {}", level_path.display()))?;
    let game = VgdlGame::from_sources(
        &game_text,
        &game_path.display().to_string(),
        &level_text,
        &level_path.display().to_string(),
    )?;
    let stem = game_path.file_stem().map_or(name.to_string(), |s| s.to_string_lossy().into_owned());
    Ok(game.with_name(stem))
}
