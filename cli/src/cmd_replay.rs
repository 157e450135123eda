//! `rhea replay`: replay an action list on a VGDL game and write GVGAI's per-tick trace.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use rhea_lab::domains::{AnyGame, GameOptions};

/// Arguments of `rhea replay`.
#[derive(clap::Args)]
pub struct ReplayArgs {
    /// The VGDL game (bundled name, a name in --games-dir, or a path to the game file).
    #[arg(long, value_name = "GAME")]
    pub game: String,
    /// The level.
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub level: usize,
    /// The actions: GVGAI's action file (`seed win score ticks` header, then ACTION_* lines) or a bare list.
    #[arg(long, value_name = "FILE")]
    pub actions: PathBuf,
    /// The java.util.Random seed of the game, replacing the action file's.
    #[arg(long, value_name = "S")]
    pub seed: Option<i64>,
    /// Write the trace here, one JSON line per tick (GVGAI's recording format); `-` for standard output.
    #[arg(long, value_name = "FILE")]
    pub trace: Option<PathBuf>,
    /// A GVGAI-style games folder (default: `RHEA_GVGAI_DIR` if set, else the bundled games).
    #[arg(long, value_name = "DIR")]
    pub games_dir: Option<PathBuf>,
}

/// Replays and prints the result line.
pub fn run(args: &ReplayArgs) -> Result<()> {
    let options = GameOptions { games_dir: args.games_dir.clone() };
    let AnyGame::Vgdl(game) = AnyGame::resolve(&args.game, args.level, &options)? else {
        bail!("`rhea replay` plays VGDL games; `{}` is not one", args.game);
    };
    let text =
        std::fs::read_to_string(&args.actions).with_context(|| format!("cannot read {}", args.actions.display()))?;
    let file = rhea_vgdl::parse_actions_file(&text, &args.actions.display().to_string())?;
    let r = rhea_vgdl::replay::replay(&game, &file, args.seed)
        .map_err(|e| anyhow::anyhow!("{}: {e}", args.actions.display()))?;
    if let Some(path) = &args.trace {
        let mut body = r.trace.join("\n");
        body.push('\n');
        if path.as_os_str() == "-" {
            std::io::stdout().write_all(body.as_bytes())?;
        } else {
            std::fs::write(path, body).with_context(|| format!("cannot write {}", path.display()))?;
        }
    }
    // GVGAI's header counts ticks from 0 (the last cycle's number); Rhea counts cycles played.
    if let Some(h) = &file.header {
        let matches =
            (h.win == (r.outcome == rhea_core::Outcome::Win)) && h.ticks + 1 == r.ticks as i64 && h.score == r.score;
        eprintln!(
            "header: win={} score={} ticks={} ({})",
            h.win as u8,
            h.score,
            h.ticks,
            if matches { "matches" } else { "differs" }
        );
    }
    if r.unused_actions > 0 {
        eprintln!("note: the game ended with {} actions of the list unused", r.unused_actions);
    }
    println!("result: {} score={} ticks={} fm_calls=0", r.outcome.as_str(), r.score, r.ticks);
    Ok(())
}
