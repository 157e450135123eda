//! The experiment file: which agents (with a grid of P/L configurations), games, levels and
//! repetitions to run, under which master seed, and where the results go.
//!
//! ```toml
//! name = "quick"                       # optional; the file stem otherwise
//! seed = 2017                          # the master seed every run seed derives from
//! repetitions = 5                      # runs per (agent, configuration, game, level)
//! games = ["aliens", "gridwalk"]       # bundled names, or names in `games_dir`
//! levels = [0, 1]
//! games_dir = "gvgai/games"            # optional: a GVGAI-style folder, relative to this file
//! budget = 900                         # optional: replaces every agent's per-decision budget
//! output = "results/quick.jsonl"       # optional: relative to the current directory
//! configs = [[1, 6], [10, 14]]         # optional: (P, L) pairs for agents that give none
//!
//! [[agents]]
//! config = "../agents/a-vanilla.toml"  # relative to this file
//! label = "A-Vanilla"                  # optional; the pipeline's `name` otherwise
//! configs = [[5, 10]]                  # optional; `[]` runs the pipeline's own P and L
//! ```

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use rhea_core::pipeline::{Source, toml_error};
use rhea_core::{AgentSpec, ConfigError};
use serde::Deserialize;
use toml::Spanned;

/// The most runs one experiment may have: at about [`ROW_BYTES`] per row, 10 million runs are 3 GB of results.
pub const MAX_RUNS: u64 = 10_000_000;

/// A generous size of one result row on disk, for the limit's message.
pub const ROW_BYTES: u64 = 300;

/// A parsed experiment: the agent variants and the rest of the grid.
#[derive(Clone, Debug)]
pub struct Experiment {
    /// The experiment's name (recorded in the results file header).
    pub name: String,
    /// The master seed.
    pub seed: u64,
    /// Repetitions per (variant, game, level).
    pub repetitions: usize,
    /// Game names, in file order.
    pub games: Vec<String>,
    /// Levels, in file order.
    pub levels: Vec<usize>,
    /// A GVGAI-style games folder, already resolved against the experiment file's folder.
    pub games_dir: Option<PathBuf>,
    /// The per-decision budget replacing every agent's, when set.
    pub budget: Option<u64>,
    /// Where results go when the command line names no file.
    pub output: PathBuf,
    /// Every (agent, configuration) pair, in file order.
    pub variants: Vec<Variant>,
}

/// One agent pipeline with one (P, L) configuration applied.
#[derive(Clone, Debug)]
pub struct Variant {
    /// The agent's label in results and reports.
    pub label: String,
    /// The pipeline with P and L already overridden.
    pub spec: AgentSpec,
}

impl Variant {
    /// The configuration's label (`P=10,L=14`, with `-` for a value the pipeline does not set).
    pub fn config(&self) -> String {
        config_label(self.spec.population, self.spec.length)
    }
}

/// The label of configuration (P, L) as results and reports show it.
pub fn config_label(population: Option<usize>, length: Option<usize>) -> String {
    let show = |v: Option<usize>| v.map_or_else(|| "-".to_string(), |v| v.to_string());
    format!("P={},L={}", show(population), show(length))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExperiment {
    name: Option<String>,
    seed: u64,
    repetitions: Spanned<usize>,
    games: Spanned<Vec<String>>,
    levels: Spanned<Vec<usize>>,
    games_dir: Option<String>,
    budget: Option<Spanned<u64>>,
    output: Option<String>,
    configs: Option<Spanned<Vec<Vec<usize>>>>,
    agents: Spanned<Vec<RawAgentEntry>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAgentEntry {
    config: Spanned<String>,
    label: Option<Spanned<String>>,
    configs: Option<Spanned<Vec<Vec<usize>>>>,
}

impl Experiment {
    /// Reads and parses the experiment file at `path`.
    pub fn load(path: &Path) -> anyhow::Result<Experiment> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| anyhow::anyhow!("cannot read experiment {}: {e}", path.display()))?;
        let base = path.parent().unwrap_or(Path::new("."));
        Ok(Experiment::parse(&text, &path.display().to_string(), base)?)
    }

    /// Parses an experiment from `text`; `file` names it in errors and `base` is the folder that
    /// agent config paths and `games_dir` are relative to.
    pub fn parse(text: &str, file: &str, base: &Path) -> Result<Experiment, ConfigError> {
        let source = Arc::new(Source { file: file.to_string(), text: text.to_string() });
        let raw: RawExperiment = toml::from_str(text).map_err(|e| toml_error(&source, &e))?;
        let at = |offset: usize, msg: String| ConfigError::at(Some(source.location(offset)), msg);

        let repetitions = *raw.repetitions.get_ref();
        if repetitions == 0 {
            return Err(at(raw.repetitions.span().start, "`repetitions` must be at least 1".into()));
        }
        if raw.games.get_ref().is_empty() {
            return Err(at(raw.games.span().start, "`games` must name at least one game".into()));
        }
        if raw.levels.get_ref().is_empty() {
            return Err(at(raw.levels.span().start, "`levels` must list at least one level".into()));
        }
        if let Some(b) = &raw.budget
            && *b.get_ref() == 0
        {
            return Err(at(b.span().start, "`budget` must be at least 1 forward-model call".into()));
        }
        if raw.agents.get_ref().is_empty() {
            return Err(at(raw.agents.span().start, "`agents` must list at least one `[[agents]]` entry".into()));
        }
        let default_configs = match &raw.configs {
            Some(c) => Some(parse_configs(c, &source)?),
            None => None,
        };

        let mut variants = Vec::new();
        let mut labels = HashSet::new();
        for entry in raw.agents.into_inner() {
            let rel = entry.config.get_ref();
            let path = base.join(rel);
            let agent_text = std::fs::read_to_string(&path).map_err(|e| {
                at(entry.config.span().start, format!("cannot read agent config `{rel}` ({}): {e}", path.display()))
            })?;
            let spec = AgentSpec::parse(&agent_text, &path.display().to_string())?;
            let label = match &entry.label {
                Some(l) if l.get_ref().trim().is_empty() => {
                    return Err(at(l.span().start, "an agent `label` must not be empty".into()));
                }
                Some(l) => l.get_ref().clone(),
                None => spec.label.clone(),
            };
            let label_at = entry.label.as_ref().map_or(entry.config.span().start, |l| l.span().start);
            if label.contains('|') {
                return Err(at(label_at, format!("agent label `{label}` must not contain `|`")));
            }
            if !labels.insert(label.clone()) {
                return Err(at(
                    label_at,
                    format!("two agents are labelled `{label}`; give one a different `label = \"...\"`"),
                ));
            }
            let configs = match &entry.configs {
                Some(c) => parse_configs(c, &source)?,
                None => default_configs.clone().unwrap_or_default(),
            };
            let mut spec = spec;
            spec.label = label.clone();
            if configs.is_empty() {
                variants.push(Variant { label: label.clone(), spec });
            } else {
                for (p, l) in configs {
                    variants
                        .push(Variant { label: label.clone(), spec: spec.clone().with_overrides(Some(p), Some(l)) });
                }
            }
        }

        for g in raw.games.get_ref() {
            if g.contains('|') || g.trim().is_empty() {
                return Err(at(raw.games.span().start, format!("game name `{g}` must be non-empty and without `|`")));
            }
        }
        // Refuse grids whose results could not reasonably fit a disk before expanding a single run.
        let runs = variants.len() as u128
            * raw.games.get_ref().len() as u128
            * raw.levels.get_ref().len() as u128
            * repetitions as u128;
        if runs > MAX_RUNS as u128 {
            return Err(at(
                raw.repetitions.span().start,
                format!(
                    "the grid has {runs} runs ({} agent configurations x {} games x {} levels x {repetitions} \
                     repetitions), more than the maximum {MAX_RUNS} (about {} GB of results); split it into \
                     several experiments or shards",
                    variants.len(),
                    raw.games.get_ref().len(),
                    raw.levels.get_ref().len(),
                    MAX_RUNS * ROW_BYTES / 1_000_000_000
                ),
            ));
        }
        let name = raw.name.unwrap_or_else(|| {
            Path::new(file).file_stem().and_then(|s| s.to_str()).unwrap_or("experiment").to_string()
        });
        let output = raw.output.map_or_else(|| PathBuf::from(format!("results/{name}.jsonl")), PathBuf::from);
        Ok(Experiment {
            name,
            seed: raw.seed,
            repetitions,
            games: raw.games.into_inner(),
            levels: raw.levels.into_inner(),
            games_dir: raw.games_dir.map(|d| base.join(d)),
            budget: raw.budget.map(|b| b.into_inner()),
            output,
            variants,
        })
    }
}

fn parse_configs(c: &Spanned<Vec<Vec<usize>>>, source: &Source) -> Result<Vec<(usize, usize)>, ConfigError> {
    let mut out = Vec::new();
    for pair in c.get_ref() {
        match pair.as_slice() {
            [p, l] if *p >= 1 && *l >= 1 => out.push((*p, *l)),
            other => {
                return Err(ConfigError::at(
                    Some(source.location(c.span().start)),
                    format!("each configuration must be [P, L] with P >= 1 and L >= 1, found {other:?}"),
                ));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write_agent(dir: &Path) {
        std::fs::write(
            dir.join("a.toml"),
            "name = \"A\"\npopulation = 4\nlength = 5\n[agent]\nname = \"rhea\"\n[seeder]\nname = \"random\"\n",
        )
        .unwrap();
    }

    #[test]
    fn parses_a_grid() {
        let dir = tempfile::tempdir().unwrap();
        write_agent(dir.path());
        let text = "seed = 3\nrepetitions = 2\ngames = [\"gridwalk\"]\nlevels = [0]\nconfigs = [[1, 6], [2, 8]]\n\
                    [[agents]]\nconfig = \"a.toml\"\n[[agents]]\nconfig = \"a.toml\"\nlabel = \"B\"\nconfigs = []\n";
        let e = Experiment::parse(text, "exp.toml", dir.path()).unwrap();
        assert_eq!(e.name, "exp");
        assert_eq!(e.output, PathBuf::from("results/exp.jsonl"));
        let v: Vec<(String, String)> = e.variants.iter().map(|v| (v.label.clone(), v.config())).collect();
        assert_eq!(v, [("A".into(), "P=1,L=6".into()), ("A".into(), "P=2,L=8".into()), ("B".into(), "P=4,L=5".into())]);
    }

    #[test]
    fn errors_are_located() {
        let dir = tempfile::tempdir().unwrap();
        write_agent(dir.path());
        let cases = [
            ("seed = 1\nrepetitions = 1\ngames = [\"g\"]\nlevels = [0]\nbogus = 2\n", "exp.toml:5:1"),
            (
                "seed = 1\nrepetitions = 0\ngames = [\"g\"]\nlevels = [0]\n[[agents]]\nconfig = \"a.toml\"\n",
                "exp.toml:2:15",
            ),
            (
                "seed = 1\nrepetitions = 1\ngames = [\"g\"]\nlevels = [0]\n[[agents]]\nconfig = \"missing.toml\"\n",
                "exp.toml:6:10",
            ),
            (
                "seed = 1\nrepetitions = 1\ngames = [\"g\"]\nlevels = [0]\n[[agents]]\nconfig = \"a.toml\"\nconfigs = [[1]]\n",
                "exp.toml:7:11",
            ),
            (
                "seed = 1\nrepetitions = 1\ngames = [\"g\"]\nlevels = [0]\n[[agents]]\nconfig = \"a.toml\"\n[[agents]]\nconfig = \"a.toml\"\n",
                "exp.toml:8:10",
            ),
        ];
        for (text, want) in cases {
            let err = Experiment::parse(text, "exp.toml", dir.path()).unwrap_err().to_string();
            assert!(err.starts_with(want), "{err} (wanted {want})");
        }
    }
}
