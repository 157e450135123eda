//! `rhea run` killed mid-run and resumed gives every run exactly once; shards merge; reports are written.

use std::collections::HashMap;
use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const REPS: usize = 100;

fn experiment(dir: &Path) -> std::path::PathBuf {
    let agents = concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/agents/a-vanilla.toml");
    let text = format!(
        "seed = 5\nrepetitions = {REPS}\ngames = [\"gridwalk\", \"gridwalk-slip\"]\nlevels = [0]\nbudget = 200\n\
         [[agents]]\nconfig = \"{agents}\"\nconfigs = [[4, 8]]\n"
    );
    let path = dir.join("exp.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn rhea(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rhea")).args(args).output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn keys(path: &Path) -> HashMap<String, usize> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut counts = HashMap::new();
    for line in text.lines().skip(1) {
        let v: serde_like::Key = serde_like::parse(line);
        *counts.entry(v.0).or_insert(0) += 1;
    }
    counts
}

/// The key of a row, read without a JSON dependency: rows start with `{"key":"..."`.
mod serde_like {
    pub struct Key(pub String);
    pub fn parse(line: &str) -> Key {
        let rest = line.strip_prefix("{\"key\":\"").unwrap_or_else(|| panic!("not a row: {line}"));
        Key(rest[..rest.find('"').unwrap()].to_string())
    }
}

#[test]
fn killed_run_resumes_with_every_key_once() {
    let dir = tempfile::tempdir().unwrap();
    let exp = experiment(dir.path());
    let out = dir.path().join("r.jsonl");
    let (exp_s, out_s) = (exp.to_str().unwrap(), out.to_str().unwrap());
    let total = 2 * REPS;

    let mut child = Command::new(env!("CARGO_BIN_EXE_rhea"))
        .args(["run", exp_s, "--out", out_s, "--threads", "2", "--no-report"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let mut lines = 0;
    while start.elapsed() < Duration::from_secs(60) {
        lines = std::fs::read_to_string(&out).map(|t| t.lines().count()).unwrap_or(0);
        if lines > 10 || child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let _ = child.kill();
    // Reap it, so its process id is gone and its lock file is seen as stale.
    child.wait().unwrap();
    let before = keys(&out);
    assert!(lines > 1, "the runner wrote nothing in 60 s");
    assert!(before.len() < total, "the run finished before it could be killed ({} rows); make it longer", before.len());

    // A second runner on the same file while the lock is held would be refused; a crash can also
    // leave half a line, which resume must repair.
    std::fs::OpenOptions::new().append(true).open(&out).unwrap().write_all(b"{\"key\":\"A-Vanilla|P=4").unwrap();
    let (ok, err) = rhea(&["run", exp_s, "--out", out_s]);
    assert!(!ok && err.contains("--resume"), "{err}");
    let (ok, err) = rhea(&["run", exp_s, "--out", out_s, "--resume", "--no-report"]);
    assert!(ok, "{err}");
    assert!(err.contains("partial last line"), "{err}");
    let after = keys(&out);
    assert_eq!(after.len(), total);
    assert!(after.values().all(|&n| n == 1), "a key appears twice");
    for k in before.keys() {
        assert!(after.contains_key(k));
    }

    // Shards of the same grid merge into the same set of runs, and the report writes its files.
    let mut parts = Vec::new();
    for k in 1..=2 {
        let p = dir.path().join(format!("shard{k}.jsonl"));
        let (ok, err) =
            rhea(&["run", exp_s, "--out", p.to_str().unwrap(), "--shard", &format!("{k}/2"), "--no-report"]);
        assert!(ok, "{err}");
        parts.push(p.to_str().unwrap().to_string());
    }
    let merged = dir.path().join("merged.jsonl");
    let mut args = vec!["merge", "-o", merged.to_str().unwrap()];
    args.extend(parts.iter().map(String::as_str));
    let (ok, err) = rhea(&args);
    assert!(ok, "{err}");
    assert_eq!(keys(&merged).keys().collect::<std::collections::BTreeSet<_>>(), after.keys().collect());
    let report_dir = dir.path().join("rep");
    let (ok, err) = rhea(&["report", merged.to_str().unwrap(), "--html", "-q", "-o", report_dir.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(report_dir.join("report.html").exists() && report_dir.join("cells.csv").exists());
}
