//! `rhea check`: validate pipeline files by building them.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use rhea_core::{AgentSpec, registry};

/// Arguments of `rhea check`.
#[derive(clap::Args)]
pub struct CheckArgs {
    /// The files to check.
    #[arg(required = true, value_name = "FILE.toml")]
    pub files: Vec<PathBuf>,
}

/// Checks each file and reports every problem found.
pub fn run(args: &CheckArgs) -> Result<()> {
    let mut bad = 0;
    for f in &args.files {
        match check_one(f) {
            Ok(what) => println!("ok: {} ({what})", f.display()),
            Err(e) => {
                bad += 1;
                eprintln!("{e:#}");
            }
        }
    }
    if bad > 0 {
        bail!("{bad} of {} files have problems", args.files.len());
    }
    Ok(())
}

fn check_one(path: &PathBuf) -> Result<String> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let spec = AgentSpec::parse(&text, &path.display().to_string())?;
    registry::build_agent(&spec)?;
    Ok(format!("agent `{}`, kind {}", spec.label, spec.agent.name))
}
