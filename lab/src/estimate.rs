//! What a study will cost before it runs: play a stratified sample of its grid, measure each sampled
//! episode's CPU time, and project the whole grid's CPU-hours and its wall time on N threads.
//!
//! The strata are (agent variant, game): one variant's episodes on one game cost about the same, while
//! agents, (P, L) configurations and games differ by orders of magnitude. Within a stratum the sample is
//! spread evenly over its levels and repetitions (rotated per stratum, so one sampled episode per stratum
//! does not always land on the same level). Sampled runs are real runs of the grid, with their own seeds,
//! so a check against a real run of the same rows compares like with like.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use anyhow::{Result, bail};
use rayon::prelude::*;
use rhea_core::seed::derive_seed;

use crate::domains::{AnyGame, GameOptions};
use crate::experiment::Experiment;
use crate::play;
use crate::runner::{self, Games, Run};
use crate::tune_file::TuningFile;

/// How [`estimate`] samples.
#[derive(Clone, Debug)]
pub struct EstimateOptions {
    /// Share of each stratum's runs to play (at least one run per stratum); `None` plays one per stratum.
    pub share: Option<f64>,
    /// Threads the projected wall time is given for.
    pub threads: usize,
    /// The games folder given on the command line (replacing the file's `games_dir`) and strictness.
    pub games: GameOptions,
}

/// One stratum's measurement and projection.
#[derive(Clone, Debug, PartialEq)]
pub struct Stratum {
    /// The variant's label (agent and configuration).
    pub agent: String,
    /// The (P, L) configuration label.
    pub config: String,
    /// The game.
    pub game: String,
    /// Runs of this stratum in the grid.
    pub runs: usize,
    /// Runs sampled.
    pub sampled: usize,
    /// Mean CPU seconds of a sampled episode.
    pub mean_cpu_s: f64,
    /// Mean forward-model calls of a sampled episode (the cost measure that does not depend on the machine).
    pub mean_fm_calls: f64,
    /// Sampled runs that failed (their time still counts).
    pub errors: usize,
}

/// One game's share of a projection ([`Estimate::by_game`]).
#[derive(Clone, Debug, PartialEq)]
pub struct GameCost {
    /// The game.
    pub game: String,
    /// Its runs in the grid.
    pub runs: usize,
    /// Projected CPU seconds of its runs.
    pub cpu_s: f64,
    /// Projected forward-model calls of its runs.
    pub fm_calls: f64,
}

/// The projection for a whole grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    /// Every stratum, in (variant, game) grid order.
    pub strata: Vec<Stratum>,
    /// Runs in the grid.
    pub total_runs: usize,
    /// CPU seconds the sample took.
    pub sample_cpu_s: f64,
    /// Projected CPU seconds of the whole grid.
    pub projected_cpu_s: f64,
    /// Projected forward-model calls of the whole grid.
    pub projected_fm_calls: f64,
    /// Threads the wall time is given for.
    pub threads: usize,
}

impl Estimate {
    /// Projected wall-clock seconds on `threads` threads, one per core, if runs spread evenly.
    pub fn wall_s(&self) -> f64 {
        self.projected_cpu_s / self.threads.max(1) as f64
    }

    /// The projection per game, in grid order.
    pub fn by_game(&self) -> Vec<GameCost> {
        let mut games: Vec<GameCost> = Vec::new();
        for s in &self.strata {
            let i = games.iter().position(|g| g.game == s.game).unwrap_or_else(|| {
                games.push(GameCost { game: s.game.clone(), runs: 0, cpu_s: 0.0, fm_calls: 0.0 });
                games.len() - 1
            });
            let g = &mut games[i];
            g.runs += s.runs;
            g.cpu_s += s.mean_cpu_s * s.runs as f64;
            g.fm_calls += s.mean_fm_calls * s.runs as f64;
        }
        games
    }

    /// A Markdown table per (agent, configuration), one per game (dearest first: where the time goes and
    /// what a forward-model call costs there), then the totals.
    pub fn markdown(&self) -> String {
        let mut by_variant: BTreeMap<(usize, String, String), (usize, usize, f64)> = BTreeMap::new();
        let mut order: Vec<(String, String)> = Vec::new();
        for s in &self.strata {
            let key = (s.agent.clone(), s.config.clone());
            let idx = order.iter().position(|k| *k == key).unwrap_or_else(|| {
                order.push(key.clone());
                order.len() - 1
            });
            let e = by_variant.entry((idx, key.0, key.1)).or_default();
            e.0 += s.runs;
            e.1 += s.sampled;
            e.2 += s.mean_cpu_s * s.runs as f64;
        }
        let mut out = String::new();
        out.push_str("| agent | configuration | runs | sampled | mean CPU s / episode | projected CPU-hours |\n");
        out.push_str("|---|---|---:|---:|---:|---:|\n");
        for ((_, agent, config), (runs, sampled, cpu)) in &by_variant {
            let _ = writeln!(
                out,
                "| {agent} | {config} | {runs} | {sampled} | {:.3} | {:.2} |",
                cpu / (*runs).max(1) as f64,
                cpu / 3600.0
            );
        }
        let mut games = self.by_game();
        if games.len() > 1 {
            games.sort_by(|a, b| b.cpu_s.total_cmp(&a.cpu_s));
            out.push_str("\n| game | runs | projected CPU-hours | share | µs per forward-model call |\n");
            out.push_str("|---|---:|---:|---:|---:|\n");
            let total = self.projected_cpu_s.max(f64::MIN_POSITIVE);
            for g in &games {
                let per_call =
                    if g.fm_calls > 0.0 { format!("{:.2}", 1e6 * g.cpu_s / g.fm_calls) } else { "-".to_string() };
                let _ = writeln!(
                    out,
                    "| {} | {} | {:.2} | {:.1}% | {per_call} |",
                    g.game,
                    g.runs,
                    g.cpu_s / 3600.0,
                    100.0 * g.cpu_s / total
                );
            }
        }
        let errors: usize = self.strata.iter().map(|s| s.errors).sum();
        let _ = writeln!(
            out,
            "\n{} runs; sample of {} episodes took {:.1} CPU s{}.\nprojected: {:.2} CPU-hours ({}); {} of wall time on {} thread{}; \
             {:.3e} forward-model calls.",
            self.total_runs,
            self.strata.iter().map(|s| s.sampled).sum::<usize>(),
            self.sample_cpu_s,
            if errors > 0 { format!(" ({errors} sampled runs failed)") } else { String::new() },
            self.projected_cpu_s / 3600.0,
            human(self.projected_cpu_s),
            human(self.wall_s()),
            self.threads,
            if self.threads == 1 { "" } else { "s" },
            self.projected_fm_calls,
        );
        out
    }
}

/// A duration for people: seconds, minutes, or hours and minutes.
pub fn human(seconds: f64) -> String {
    if seconds < 90.0 {
        format!("{seconds:.0} s")
    } else if seconds < 5400.0 {
        format!("{:.1} min", seconds / 60.0)
    } else {
        let minutes = (seconds / 60.0).round() as u64;
        format!("{} h {} min", minutes / 60, minutes % 60)
    }
}

/// One stratum of the grid and the runs picked from it.
#[derive(Clone, Debug)]
pub struct Sampled {
    /// Index into [`Experiment::variants`].
    pub variant: usize,
    /// The game.
    pub game: String,
    /// Runs of the stratum in the grid.
    pub runs: usize,
    /// The runs to play.
    pub picked: Vec<Run>,
}

/// The runs [`estimate`] plays for `exp`, grouped by stratum (variant, game) in grid order.
pub fn sample(exp: &Experiment, share: Option<f64>) -> Result<Vec<Sampled>> {
    if let Some(s) = share
        && !(s > 0.0 && s <= 1.0)
    {
        bail!("the sample share must be in (0, 1], got {s}");
    }
    let mut strata: Vec<((usize, String), Vec<Run>)> = Vec::new();
    for run in runner::expand(exp) {
        let key = (run.variant, run.key.game.clone());
        match strata.iter_mut().find(|(k, _)| *k == key) {
            Some((_, v)) => v.push(run),
            None => strata.push((key, vec![run])),
        }
    }
    Ok(strata
        .into_iter()
        .map(|(key, runs)| {
            let n = runs.len();
            let k = share.map_or(1, |s| ((s * n as f64).ceil() as usize).clamp(1, n));
            // Evenly spaced picks, rotated by a per-stratum offset so single picks cover the levels.
            let stride = n / k;
            let offset =
                (derive_seed(exp.seed, &format!("estimate/{}/{}", key.0, key.1)) % stride.max(1) as u64) as usize;
            let picked = (0..k).map(|j| runs[(j * n / k + offset) % n].clone()).collect();
            Sampled { variant: key.0, game: key.1, runs: n, picked }
        })
        .collect())
}

/// Plays the sample of `exp` on the current rayon pool and projects the whole grid's cost.
pub fn estimate(exp: &Experiment, options: &EstimateOptions) -> Result<Estimate> {
    let strata = sample(exp, options.share)?;
    let all: Vec<Run> = strata.iter().flat_map(|s| s.picked.iter().cloned()).collect();
    let game_options = options.games.or_dir(&exp.games_dir);
    let games = Games::resolve(&all, &game_options);
    let timed: Vec<(f64, bool, u64)> = all
        .par_iter()
        .map(|run| {
            let start = thread_cpu_seconds();
            let row = runner::play_run(exp, &games, run);
            (thread_cpu_seconds() - start, row.error.is_some(), row.fm_calls)
        })
        .collect();
    let mut next = 0;
    let mut out = Vec::with_capacity(strata.len());
    let (mut projected, mut projected_calls) = (0.0, 0.0);
    for s in &strata {
        let mine = &timed[next..next + s.picked.len()];
        next += s.picked.len();
        let n = mine.len().max(1) as f64;
        let mean = mine.iter().map(|t| t.0).sum::<f64>() / n;
        let mean_calls = mine.iter().map(|t| t.2 as f64).sum::<f64>() / n;
        projected += mean * s.runs as f64;
        projected_calls += mean_calls * s.runs as f64;
        let v = &exp.variants[s.variant];
        out.push(Stratum {
            agent: v.label.clone(),
            config: v.config(),
            game: s.game.clone(),
            runs: s.runs,
            sampled: s.picked.len(),
            mean_cpu_s: mean,
            mean_fm_calls: mean_calls,
            errors: mine.iter().filter(|t| t.1).count(),
        });
    }
    Ok(Estimate {
        strata: out,
        total_runs: strata.iter().map(|s| s.runs).sum(),
        sample_cpu_s: timed.iter().map(|t| t.0).sum(),
        projected_cpu_s: projected,
        projected_fm_calls: projected_calls,
        threads: options.threads.max(1),
    })
}

/// One sampled tuning episode: its stratum, seed, configuration and level.
struct TuneSample {
    stratum: usize,
    config: rhea_tuner::Config,
    level: usize,
    seed: u64,
}

/// The cost of a tuning file: for every (study, game), `samples` episodes of uniformly random configurations of
/// its space (each on the next level of the evaluation, seeds derived from the file's), projected to the study's
/// search episodes (iterations x levels x episodes) plus its test phase (2 x test episodes).
pub fn estimate_tuning(file: &TuningFile, samples: usize, threads: usize, games: &GameOptions) -> Result<Estimate> {
    use rand::SeedableRng;
    if samples == 0 {
        bail!("the number of sampled episodes per game must be at least 1");
    }
    let game_options = games.or_dir(&file.games_dir);
    let mut strata = Vec::new();
    let mut jobs = Vec::new();
    for study in &file.studies {
        let per_game_search = file.iterations * file.levels.len() * file.episodes;
        for game in &study.games {
            let runs = per_game_search + 2 * file.test_episodes;
            strata.push(Stratum {
                agent: study.name.clone(),
                config: format!("{} evaluations", file.iterations),
                game: game.clone(),
                runs,
                sampled: samples,
                mean_cpu_s: 0.0,
                mean_fm_calls: 0.0,
                errors: 0,
            });
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(derive_seed(
                file.seed,
                &format!("estimate/{}/{game}", study.name),
            ));
            for j in 0..samples {
                let config = rhea_tuner::random_config(&file.space, &mut rng);
                let level = file.levels[j % file.levels.len()];
                let seed = derive_seed(file.seed, &format!("estimate/{}/{game}/{j}", study.name));
                jobs.push(TuneSample { stratum: strata.len() - 1, config, level, seed });
            }
        }
    }
    let mut games: std::collections::HashMap<(String, usize), AnyGame> = std::collections::HashMap::new();
    for job in &jobs {
        let name = &strata[job.stratum].game;
        if let std::collections::hash_map::Entry::Vacant(e) = games.entry((name.clone(), job.level)) {
            e.insert(AnyGame::resolve(name, job.level, &game_options)?);
        }
    }
    let timed: Vec<(usize, f64, bool, u64)> = jobs
        .par_iter()
        .map(|job| {
            let game = &games[&(strata[job.stratum].game.clone(), job.level)];
            let start = thread_cpu_seconds();
            // A configuration whose pipeline does not build costs nothing in the real run either.
            let played = file
                .spec(&job.config)
                .ok()
                .and_then(|spec| play::build_agent(&spec, None).ok())
                .map(|mut agent| play::play_any(game, &mut agent, job.seed));
            (job.stratum, thread_cpu_seconds() - start, played.is_none(), played.map_or(0, |r| r.fm_calls))
        })
        .collect();
    for (i, cpu, failed, calls) in &timed {
        strata[*i].mean_cpu_s += cpu / samples as f64;
        strata[*i].mean_fm_calls += *calls as f64 / samples as f64;
        strata[*i].errors += usize::from(*failed);
    }
    let projected = strata.iter().map(|s| s.mean_cpu_s * s.runs as f64).sum();
    let projected_fm_calls = strata.iter().map(|s| s.mean_fm_calls * s.runs as f64).sum();
    Ok(Estimate {
        total_runs: strata.iter().map(|s| s.runs).sum(),
        sample_cpu_s: timed.iter().map(|t| t.1).sum(),
        projected_cpu_s: projected,
        projected_fm_calls,
        threads: threads.max(1),
        strata,
    })
}

/// CPU seconds this thread has used (user + system). Wall time would count the other processes of a
/// shared machine; thread CPU time is what a study will need of each core.
pub fn thread_cpu_seconds() -> f64 {
    #[cfg(unix)]
    {
        let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
        // SAFETY: `ts` is a valid, writable timespec and the clock id is a constant the platform defines.
        if unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) } == 0 {
            return ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9;
        }
    }
    // No per-thread clock: fall back to a process-wide monotonic clock (wall time).
    static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
    START.get_or_init(std::time::Instant::now).elapsed().as_secs_f64()
}
