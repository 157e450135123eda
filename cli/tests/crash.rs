//! Crash safety: `rhea run` killed with SIGKILL at random moments, many times over, loses no finished
//! run and duplicates none; a second runner on the same results file is refused.

use std::collections::HashMap;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const REPS: usize = 400;

fn experiment(dir: &Path) -> std::path::PathBuf {
    let agents = concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/agents/a-vanilla.toml");
    let text = format!(
        "seed = 9\nrepetitions = {REPS}\ngames = [\"gridwalk\", \"gridwalk-slip\"]\nlevels = [0]\nbudget = 2000\n\
         [[agents]]\nconfig = \"{agents}\"\nconfigs = [[4, 8]]\n"
    );
    let path = dir.join("exp.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn spawn(exp: &str, out: &str) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_rhea"))
        .args(["run", exp, "--out", out, "--threads", "2", "--no-report", "--resume"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Counts of each run key among the complete rows; panics on a complete line that is not a row.
fn keys(path: &Path) -> HashMap<String, usize> {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let mut counts = HashMap::new();
    let complete = text.rfind('\n').map_or("", |i| &text[..i]);
    for line in complete.lines().skip(1) {
        let rest = line.strip_prefix("{\"key\":\"").unwrap_or_else(|| panic!("not a row: {line}"));
        *counts.entry(rest[..rest.find('"').unwrap()].to_string()).or_insert(0) += 1;
    }
    counts
}

#[test]
fn repeated_kills_lose_and_duplicate_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let exp = experiment(dir.path());
    let out = dir.path().join("r.jsonl");
    let (exp_s, out_s) = (exp.to_str().unwrap(), out.to_str().unwrap());
    let total = 2 * REPS;
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let mut kills = 0;
    let mut finished_before = 0;
    for _ in 0..8 {
        let mut child = spawn(exp_s, out_s);
        let wait = Duration::from_millis(rng.random_range(30..400));
        let start = Instant::now();
        while start.elapsed() < wait {
            if child.try_wait().unwrap().is_some() {
                break;
            }
            std::thread::sleep(Duration::from_millis(5));
        }
        if child.try_wait().unwrap().is_none() {
            child.kill().unwrap(); // SIGKILL on Unix
            kills += 1;
        }
        let _ = child.wait();
        let counts = keys(&out);
        assert!(counts.values().all(|&c| c == 1), "a run appears twice after a kill: {counts:?}");
        assert!(counts.len() >= finished_before, "finished runs were lost: {} < {finished_before}", counts.len());
        finished_before = counts.len();
        if counts.len() == total {
            break;
        }
    }
    assert!(kills >= 3, "only {kills} kills landed mid-run: the experiment finished too fast to test");
    let status = spawn(exp_s, out_s).wait_with_output().unwrap();
    assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stderr));
    let counts = keys(&out);
    assert_eq!(counts.len(), total, "after {kills} kills and a resume");
    assert!(counts.values().all(|&c| c == 1));
}

#[test]
fn a_second_runner_on_the_same_file_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let exp = experiment(dir.path());
    let out = dir.path().join("r.jsonl");
    let (exp_s, out_s) = (exp.to_str().unwrap(), out.to_str().unwrap());
    let mut first = spawn(exp_s, out_s);
    // Wait for the first runner to take the lock (its header is written once it holds it).
    let start = Instant::now();
    while !out.exists() && start.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(10));
    }
    let second = spawn(exp_s, out_s).wait_with_output().unwrap();
    let still_running = first.try_wait().unwrap().is_none();
    let _ = first.kill();
    let _ = first.wait();
    assert!(still_running, "the first runner finished before the second started: nothing was tested");
    {
        assert!(!second.status.success(), "a second runner was allowed on a locked results file");
        let err = String::from_utf8_lossy(&second.stderr);
        assert!(err.contains("lock"), "{err}");
    }
}
