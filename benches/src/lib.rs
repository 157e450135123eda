//! Shared set-up for Rhea's criterion benchmarks (the benches themselves are in `benches/`):
//! loading the states GVGAI was measured on and the bundled agent pipelines.
#![deny(missing_docs)]

use std::path::{Path, PathBuf};

use rhea_core::AgentSpec;
use rhea_vgdl::VgdlGame;

/// The games of the paper's speed measurements (GVGAI's numbers are for these, level 0).
pub const MEASURED_GAMES: [&str; 4] = ["aliens", "chase", "butterflies", "seaquest"];

/// The paper's four algorithms, by bundled config name.
pub const PAPER_AGENTS: [&str; 4] = ["a-vanilla", "b-1sla-s", "c-mcts-s", "d-mcts"];

/// The folder games load from: `RHEA_GVGAI_DIR` when set (GVGAI's own files), else the bundled games.
pub fn games_dir() -> PathBuf {
    match std::env::var_os("RHEA_GVGAI_DIR") {
        Some(d) if !d.is_empty() => PathBuf::from(d),
        _ => PathBuf::from(rhea_vgdl::BUNDLED_GAMES_DIR),
    }
}

/// Loads VGDL game `name` at `level` from [`games_dir`], or explains why not.
pub fn load_vgdl(name: &str, level: usize) -> Result<VgdlGame, String> {
    let dir = games_dir();
    let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()));
    let g = dir.join(format!("{name}.txt"));
    let l = dir.join(format!("{name}_lvl{level}.txt"));
    VgdlGame::from_sources(&read(&g)?, &g.display().to_string(), &read(&l)?, &l.display().to_string())
        .map(|game| game.with_name(name))
        .map_err(|e| e.to_string())
}

/// Parses bundled agent config `name` (`configs/agents/<name>.toml`).
pub fn agent_spec(name: &str) -> Result<AgentSpec, String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/agents").join(format!("{name}.toml"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    AgentSpec::parse(&text, &path.display().to_string()).map_err(|e| e.to_string())
}
