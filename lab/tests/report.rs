//! Reports from a small fixed results file match checked-in expectations (`UPDATE_EXPECT=1`
//! rewrites them), do not depend on row order, and the HTML page renders in a browser.

use std::path::{Path, PathBuf};

use rhea_lab::report::Report;
use rhea_lab::store;

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

/// Compares `actual` with the file `name` in tests/data, or rewrites the file under `UPDATE_EXPECT=1`.
fn check(name: &str, actual: &str) {
    let path = data(name);
    if std::env::var_os("UPDATE_EXPECT").is_some() {
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&path).unwrap_or_default();
    if expected != actual {
        let first = expected.lines().zip(actual.lines()).position(|(e, a)| e != a);
        panic!(
            "{} differs from the report (first differing line: {:?}); run with UPDATE_EXPECT=1 to accept:\n{actual}",
            path.display(),
            first.map(|i| i + 1)
        );
    }
}

fn small_report() -> Report {
    let r = store::read(&data("small.jsonl")).unwrap();
    Report::new(r.header, &r.rows)
}

#[test]
fn report_of_a_fixed_file_matches_the_expected_tables() {
    let report = small_report();
    check("small-report.md", &report.markdown());
    check("small-cells.csv", &report.cells_csv());
    check("small-pairs.csv", &report.pairs_csv());
}

#[test]
fn report_does_not_depend_on_row_order() {
    let r = store::read(&data("small.jsonl")).unwrap();
    let mut reversed = r.rows.clone();
    reversed.reverse();
    let a = Report::new(r.header.clone(), &r.rows);
    let b = Report::new(r.header, &reversed);
    assert_eq!(a.markdown(), b.markdown());
    assert_eq!(a.pairs_csv(), b.pairs_csv());
    assert_eq!(a.latex(), b.latex());
}

#[test]
fn report_writes_every_file() {
    let dir = tempfile::tempdir().unwrap();
    let written = small_report().write(dir.path(), true).unwrap();
    let names: Vec<String> =
        written.files.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    assert_eq!(
        names,
        [
            "report.md",
            "tables.tex",
            "cells.csv",
            "pairs.csv",
            "victories-P1-L6.svg",
            "victories-P10-L14.svg",
            "victories-by-configuration.svg",
            "report.html"
        ]
    );
    let svg = std::fs::read_to_string(dir.path().join("victories-P1-L6.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("aliens") && svg.contains("C-MCTS-S"), "{svg}");
    let tex = std::fs::read_to_string(dir.path().join("tables.tex")).unwrap();
    assert!(tex.contains("\\begin{tabular}") && tex.contains("P=10,L=14"));
    let html = std::fs::read_to_string(dir.path().join("report.html")).unwrap();
    assert!(html.contains("<svg") && html.contains("<table>") && !html.contains("src=\""));
}

fn chromium() -> Option<PathBuf> {
    ["chromium", "chromium-browser", "google-chrome"].iter().find_map(|name| {
        std::env::var_os("PATH")?.to_str()?.split(':').map(|d| Path::new(d).join(name)).find(|p| p.is_file())
    })
}

#[test]
fn html_report_renders_in_a_headless_browser() {
    let Some(browser) = chromium() else {
        println!("SKIPPED html_report_renders_in_a_headless_browser: no chromium on PATH (apt-get install chromium)");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let page = dir.path().join("report.html");
    std::fs::write(&page, small_report().html().unwrap()).unwrap();
    let shot = dir.path().join("shot.png");
    let profile = dir.path().join("profile");
    let status = std::process::Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--hide-scrollbars",
            "--window-size=1280,1600",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--screenshot={}", shot.display()))
        .arg(format!("file://{}", page.display()))
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(status.success(), "chromium failed: {status}");
    let img = image::open(&shot).unwrap().to_rgb8();
    let inked = img.pixels().filter(|p| p.0.iter().any(|&c| c < 200)).count();
    let coloured = img.pixels().filter(|p| p.0.iter().max().unwrap() - p.0.iter().min().unwrap() > 60).count();
    let total = (img.width() * img.height()) as usize;
    // Text and table rules ink a few percent of the page; the bar chart adds coloured area.
    assert!(inked * 100 > total, "only {inked} of {total} pixels are not white");
    assert!(coloured > 2000, "only {coloured} coloured pixels: the charts did not render");
}
