//! `rhea merge`: combine shard results files into one.

use std::path::PathBuf;

use anyhow::Result;
use rhea_lab::merge::merge;

/// Arguments of `rhea merge`.
#[derive(clap::Args)]
pub struct MergeArgs {
    /// The merged results file to write.
    #[arg(long, short, value_name = "FILE")]
    pub out: PathBuf,
    /// The results files to combine (shards of one experiment, or partial runs of it).
    #[arg(value_name = "RESULTS", required = true)]
    pub inputs: Vec<PathBuf>,
    /// Replace the output file if it exists.
    #[arg(long)]
    pub force: bool,
}

/// Merges: one row per run key, sorted by key; conflicting rows for one key are an error.
pub fn run(args: &MergeArgs) -> Result<()> {
    let s = merge(&args.inputs, &args.out, args.force)?;
    eprintln!(
        "rhea: merged {} rows from {} files into {} runs ({} duplicates dropped) -> {}",
        s.read,
        args.inputs.len(),
        s.written,
        s.duplicates,
        args.out.display()
    );
    Ok(())
}
