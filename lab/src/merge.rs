//! Merging results files (shards of one experiment, or a run and its resumption) into one.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Result, bail};

use crate::row::{Header, Row};
use crate::store;

/// What [`merge`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MergeSummary {
    /// Rows read over all inputs.
    pub read: usize,
    /// Distinct runs written.
    pub written: usize,
    /// Rows dropped as exact duplicates of a row already taken.
    pub duplicates: usize,
}

/// Combines the rows of `inputs`, one row per key, sorted by key.
///
/// The inputs must share a master seed. A key found twice with the same row (wall time aside) is
/// kept once; a key found with two different rows is an error, since one grid cannot produce both.
pub fn merge_rows(inputs: &[PathBuf]) -> Result<(Header, Vec<Row>, MergeSummary)> {
    let mut header: Option<(Header, &Path)> = None;
    let mut by_key: BTreeMap<String, (Row, &Path)> = BTreeMap::new();
    let mut read = 0;
    let mut duplicates = 0;
    for path in inputs {
        let r = store::read(path)?;
        if r.partial_bytes > 0 {
            eprintln!("rhea: {}: ignored a partial last line ({} bytes)", path.display(), r.partial_bytes);
        }
        match &header {
            Some((h, first)) if h.seed != r.header.seed => bail!(
                "{} has master seed {} but {} has {}: they are not shards of one experiment",
                path.display(),
                r.header.seed,
                first.display(),
                h.seed
            ),
            Some(_) => {}
            None => header = Some((r.header.clone(), path)),
        }
        for row in r.rows {
            read += 1;
            match by_key.get(&row.key) {
                Some((old, from)) => {
                    if old.without_time() != row.without_time() {
                        bail!(
                            "run `{}` has different results in {} and {}; refusing to pick one",
                            row.key,
                            from.display(),
                            path.display()
                        );
                    }
                    duplicates += 1;
                }
                None => {
                    by_key.insert(row.key.clone(), (row, path));
                }
            }
        }
    }
    let Some((header, _)) = header else { bail!("nothing to merge: no input files") };
    let rows: Vec<Row> = by_key.into_values().map(|(r, _)| r).collect();
    let summary = MergeSummary { read, written: rows.len(), duplicates };
    Ok((header, rows, summary))
}

/// Merges `inputs` into the new file `output` (see [`merge_rows`]); `output` must not exist unless `force`.
pub fn merge(inputs: &[PathBuf], output: &Path, force: bool) -> Result<MergeSummary> {
    if output.exists() && !force {
        bail!("{} exists; pass --force to replace it", output.display());
    }
    let (header, rows, summary) = merge_rows(inputs)?;
    store::write_all(output, &header, &rows)?;
    Ok(summary)
}
