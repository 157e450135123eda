//! `rhea play`: one episode of one agent on one game.

use std::path::PathBuf;

use anyhow::Result;
use rhea_lab::domains::{AnyGame, GameOptions};
use rhea_lab::play;

/// Arguments of `rhea play`.
#[derive(clap::Args)]
pub struct PlayArgs {
    /// The agent pipeline: a TOML path, or a bundled config name such as `a-vanilla`.
    #[arg(long, value_name = "FILE")]
    pub agent: String,
    /// The game: `gridwalk`, `gridwalk-slip`.
    #[arg(long, value_name = "GAME")]
    pub game: String,
    /// The level (for domains with levels).
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub level: usize,
    /// The run seed (the real game and the agent draw from separate streams of it).
    #[arg(long, default_value_t = 0, value_name = "S")]
    pub seed: u64,
    /// Forward-model calls per decision, replacing the pipeline's `budget`.
    #[arg(long, value_name = "CALLS")]
    pub budget: Option<u64>,
    /// Population size P, replacing the pipeline's.
    #[arg(long, value_name = "P")]
    pub population: Option<usize>,
    /// Individual length L, replacing the pipeline's.
    #[arg(long, value_name = "L")]
    pub length: Option<usize>,
    /// A GVGAI-style games folder (default: `RHEA_GVGAI_DIR` if set, else the bundled games).
    #[arg(long, value_name = "DIR")]
    pub games_dir: Option<PathBuf>,
}

/// Plays the episode and prints the result line.
pub fn run(args: &PlayArgs) -> Result<()> {
    let spec = crate::agents::load(&args.agent)?.with_overrides(args.population, args.length);
    let mut agent = play::build_agent(&spec, args.budget)?;
    let options = GameOptions { games_dir: args.games_dir.clone() };
    let game = AnyGame::resolve(&args.game, args.level, &options)?;
    let r = play::play_any(&game, &mut *agent, args.seed);
    println!("result: {} score={} ticks={} fm_calls={}", r.outcome.as_str(), r.score, r.ticks, r.fm_calls);
    Ok(())
}
