//! Finding agent pipeline files: a path, or the name of a bundled config (`a-vanilla`).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use rhea_core::AgentSpec;

/// The bundled agent configs folder of this checkout.
pub const BUNDLED_AGENTS_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/agents");

/// Resolves `name_or_path` to a file: an existing path, else `configs/agents/<name>.toml`.
pub fn find(name_or_path: &str) -> Result<PathBuf> {
    let p = Path::new(name_or_path);
    if p.exists() {
        return Ok(p.to_path_buf());
    }
    let bundled = Path::new(BUNDLED_AGENTS_DIR).join(format!("{name_or_path}.toml"));
    if bundled.exists() {
        return Ok(bundled);
    }
    let mut names: Vec<String> = std::fs::read_dir(BUNDLED_AGENTS_DIR)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter_map(|e| e.file_name().to_str().and_then(|n| n.strip_suffix(".toml")).map(str::to_string))
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    bail!("no agent file `{name_or_path}`: not a path, and not a bundled config (bundled: {})", names.join(", "))
}

/// Reads and parses an agent pipeline file.
pub fn load(name_or_path: &str) -> Result<AgentSpec> {
    let path = find(name_or_path)?;
    let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
    Ok(AgentSpec::parse(&text, &path.display().to_string())?)
}
