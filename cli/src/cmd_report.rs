//! `rhea report`: tables, charts and an HTML page from results files.

use std::path::PathBuf;

use anyhow::Result;
use rhea_lab::merge::merge_rows;
use rhea_lab::report::Report;

/// Arguments of `rhea report`.
#[derive(clap::Args)]
pub struct ReportArgs {
    /// Results files (several are combined as shards of one experiment).
    #[arg(value_name = "RESULTS", required = true)]
    pub results: Vec<PathBuf>,
    /// Where the report files go (default: `<first results file without extension>-report/`).
    #[arg(long, short, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Also write `report.html`, one self-contained page with every table and chart.
    #[arg(long)]
    pub html: bool,
    /// Do not print the Markdown report.
    #[arg(long, short)]
    pub quiet: bool,
}

/// Builds the report, prints it as Markdown and writes its files.
pub fn run(args: &ReportArgs) -> Result<()> {
    let (header, rows, _) = merge_rows(&args.results)?;
    let report = Report::new(header, &rows);
    let dir = args.out.clone().unwrap_or_else(|| {
        let first = &args.results[0];
        first.with_file_name(format!("{}-report", first.file_stem().and_then(|s| s.to_str()).unwrap_or("results")))
    });
    let written = report.write(&dir, args.html)?;
    if !args.quiet {
        println!("{}", report.markdown());
    }
    for f in written.files {
        eprintln!("rhea: wrote {}", f.display());
    }
    Ok(())
}
