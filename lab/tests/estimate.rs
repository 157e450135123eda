//! The study-cost estimator: a stratified sample of the grid's own runs, projected to the whole grid.

use std::collections::HashSet;
use std::path::Path;

use rhea_lab::estimate::{self, EstimateOptions};
use rhea_lab::experiment::Experiment;
use rhea_lab::runner;
use rhea_operators as _;
use rhea_seeders as _;

const AGENT: &str = "name = \"A\"\nbudget = 40\npopulation = 4\nlength = 5\ninclude_nil = true\n\
    [agent]\nname = \"rhea\"\n[seeder]\nname = \"random\"\n\
    [[operators]]\nname = \"elitism\"\ncount = 1\n[[operators]]\nname = \"tournament\"\nsize = 2\n\
    [[operators]]\nname = \"uniform-crossover\"\n[[operators]]\nname = \"one-gene-mutation\"\n\
    [evaluator]\nname = \"win-score\"\n";

fn experiment(dir: &Path) -> Experiment {
    std::fs::write(dir.join("a.toml"), AGENT).unwrap();
    let text = "seed = 5\nrepetitions = 4\ngames = [\"gridwalk\", \"gridwalk-slip\"]\nlevels = [0, 1, 2]\n\
         [[agents]]\nconfig = \"a.toml\"\nconfigs = [[1, 3], [3, 6]]\n\
         [[agents]]\nconfig = \"a.toml\"\nlabel = \"B\"\n";
    Experiment::parse(text, "exp.toml", dir).unwrap()
}

#[test]
fn one_run_per_stratum_by_default_and_a_share_of_each_otherwise() {
    let dir = tempfile::tempdir().unwrap();
    let exp = experiment(dir.path());
    let grid: HashSet<String> = runner::expand(&exp).iter().map(|r| r.key.id()).collect();
    // 3 variants x 2 games = 6 strata of 3 levels x 4 repetitions.
    let one = estimate::sample(&exp, None).unwrap();
    assert_eq!(one.len(), 6);
    for s in &one {
        assert_eq!(s.runs, 12);
        assert_eq!(s.picked.len(), 1);
        assert!(grid.contains(&s.picked[0].key.id()), "a sampled run is a run of the grid");
    }
    // Single picks are rotated per stratum, so they do not all land on one level.
    let levels: HashSet<usize> = one.iter().map(|s| s.picked[0].key.level).collect();
    assert!(levels.len() > 1, "every stratum sampled level {levels:?}");
    let quarter = estimate::sample(&exp, Some(0.25)).unwrap();
    for s in &quarter {
        assert_eq!(s.picked.len(), 3);
        let keys: HashSet<String> = s.picked.iter().map(|r| r.key.id()).collect();
        assert_eq!(keys.len(), 3, "no run is sampled twice");
    }
    assert!(estimate::sample(&exp, Some(0.0)).is_err());
    assert!(estimate::sample(&exp, Some(1.5)).is_err());
}

#[test]
fn the_projection_is_the_sampled_mean_times_each_stratum() {
    let dir = tempfile::tempdir().unwrap();
    let exp = experiment(dir.path());
    let est =
        estimate::estimate(&exp, &EstimateOptions { share: Some(0.5), threads: 2, games: Default::default() }).unwrap();
    assert_eq!(est.total_runs, 72);
    assert_eq!(est.strata.iter().map(|s| s.sampled).sum::<usize>(), 36);
    assert!(est.strata.iter().all(|s| s.errors == 0));
    let sum: f64 = est.strata.iter().map(|s| s.mean_cpu_s * s.runs as f64).sum();
    assert!((sum - est.projected_cpu_s).abs() <= 1e-9 * sum.max(1.0));
    assert!(est.projected_cpu_s > 0.0, "played episodes take CPU time");
    assert!((est.wall_s() * 2.0 - est.projected_cpu_s).abs() < 1e-9);
    let md = est.markdown();
    assert!(md.contains("| A | P=1,L=3 |") && md.contains("projected:") && md.contains("forward-model calls"), "{md}");
    // The per-game table splits the same total.
    let games = est.by_game();
    assert_eq!(games.iter().map(|g| g.game.as_str()).collect::<Vec<_>>(), ["gridwalk", "gridwalk-slip"]);
    assert_eq!(games.iter().map(|g| g.runs).sum::<usize>(), est.total_runs);
    let by_game: f64 = games.iter().map(|g| g.cpu_s).sum();
    assert!((by_game - est.projected_cpu_s).abs() <= 1e-9 * by_game.max(1.0));
    let calls: f64 = games.iter().map(|g| g.fm_calls).sum();
    assert!((calls - est.projected_fm_calls).abs() < 1e-6 * est.projected_fm_calls);
    assert!(md.contains("| game | runs |") && md.contains("| gridwalk-slip | 36 |"), "{md}");
    // Dearest first, each row with its own cost per call.
    let row = |g: &rhea_lab::estimate::GameCost| {
        md.lines().position(|l| l.starts_with(&format!("| {} | {} |", g.game, g.runs))).unwrap()
    };
    let (dear, cheap) = if games[0].cpu_s >= games[1].cpu_s { (&games[0], &games[1]) } else { (&games[1], &games[0]) };
    assert!(row(dear) < row(cheap), "{md}");
    let line = md.lines().nth(row(dear)).unwrap();
    assert!(line.ends_with(&format!("| {:.2} |", 1e6 * dear.cpu_s / dear.fm_calls)), "{line}");
}

/// The projection's accuracy, on the machine-independent cost: forward-model calls projected from half
/// the runs against the calls of the whole grid actually played.
#[test]
fn the_projected_calls_match_the_whole_run() {
    let dir = tempfile::tempdir().unwrap();
    let exp = experiment(dir.path());
    let est =
        estimate::estimate(&exp, &EstimateOptions { share: Some(0.5), threads: 1, games: Default::default() }).unwrap();
    let out = dir.path().join("all.jsonl");
    let options = rhea_lab::runner::RunOptions { output: Some(out.clone()), threads: Some(1), ..Default::default() };
    rhea_lab::runner::run_experiment(&exp, &options).unwrap();
    let rows = rhea_lab::store::read(&out).unwrap().rows;
    assert_eq!(rows.len(), est.total_runs);
    let actual: u64 = rows.iter().map(|r| r.fm_calls).sum();
    let ratio = est.projected_fm_calls / actual as f64;
    assert!((0.8..=1.25).contains(&ratio), "projected {} calls, the whole run made {actual}", est.projected_fm_calls);
}

#[test]
fn a_tuning_file_projects_its_search_and_test_episodes() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("a.toml"), AGENT).unwrap();
    let text = "name = \"t\"\nseed = 3\nmethod = \"random\"\niterations = 7\nbase = \"a.toml\"\n\
         [evaluation]\ngames = [\"gridwalk\", \"gridwalk-slip\"]\nlevels = [0, 1]\nepisodes = 2\n\
         [test]\nepisodes = 5\n\
         [[dimensions]]\nkey = \"population\"\nvalues = [2, 4]\n";
    let file = rhea_lab::tune_file::TuningFile::parse(text, "t.toml", dir.path()).unwrap();
    let est = estimate::estimate_tuning(&file, 3, 1, &Default::default()).unwrap();
    // One study over both games: per game 7 evaluations x 2 levels x 2 episodes, plus 2 arms x 5 test episodes.
    assert_eq!(est.strata.len(), 2);
    for s in &est.strata {
        assert_eq!(s.runs, 7 * 2 * 2 + 2 * 5);
        assert_eq!(s.sampled, 3);
        assert_eq!(s.errors, 0);
    }
    assert!(est.projected_cpu_s > 0.0);
    assert!(estimate::estimate_tuning(&file, 0, 1, &Default::default()).is_err());
}
