//! Replays GVGAI's reference recordings and compares our trace with the Java engine's, line by line.
//!
//! The recordings live outside the repository (GPL fixtures): set `RHEA_GVGAI_RECORDINGS`, or
//! `RHEA_GVGAI_DIR` to the games folder with `recordings` beside it. Without them the test is skipped.
//! `replay_matching.txt` lists the recordings that must match; the test fails if one of them stops matching.
//! `RHEA_REPLAY_VERBOSE=1` prints the first differing line of every recording that does not match.

use std::path::{Path, PathBuf};

use rhea_core::Game;
use rhea_vgdl::{JavaRandom, Tracer, VgdlGame, actions, parse_actions_file};

fn dirs() -> Option<(PathBuf, PathBuf)> {
    let games = std::env::var_os("RHEA_GVGAI_DIR").map(PathBuf::from);
    let recs = std::env::var_os("RHEA_GVGAI_RECORDINGS")
        .map(PathBuf::from)
        .or_else(|| games.as_ref().and_then(|g| g.parent().map(|p| p.join("recordings"))));
    let recs = recs?;
    let games = games.unwrap_or_else(|| recs.parent().map(|p| p.join("games")).unwrap_or_default());
    (recs.is_dir() && games.is_dir()).then_some((games, recs))
}

/// Replays one recording; `Err` carries the first difference.
fn replay(games: &Path, recs: &Path, stem: &str) -> Result<(), String> {
    let (game_name, rest) = stem.split_once("_lvl").ok_or("bad name")?;
    let (level, _) = rest.split_once("_s").ok_or("bad name")?;
    let game_file = games.join(format!("{game_name}.txt"));
    let level_file = games.join(format!("{game_name}_lvl{level}.txt"));
    let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()));
    let game = VgdlGame::from_sources(
        &read(&game_file)?,
        &game_file.display().to_string(),
        &read(&level_file)?,
        &level_file.display().to_string(),
    )
    .map_err(|e| e.to_string())?;
    let actions_path = recs.join(format!("{stem}.actions.txt"));
    let af =
        parse_actions_file(&read(&actions_path)?, &actions_path.display().to_string()).map_err(|e| e.to_string())?;
    let seed = af.header.as_ref().ok_or("no header")?.seed;
    let expected = read(&recs.join(format!("{stem}.trace.jsonl")))?;
    let mut rng = JavaRandom::new(seed);
    let mut state = game.initial_state(&mut rng);
    let mut tracer = Tracer::new();
    let mut lines = expected.lines();
    let mut acts = af.actions.iter();
    let mut t = -1;
    loop {
        let ours = tracer.line(&game, &state);
        match lines.next() {
            Some(theirs) if theirs == ours => {}
            Some(theirs) => return Err(format!("line t={t}\n  java: {theirs}\n  rhea: {ours}")),
            None => return Err(format!("trace ends before rhea's t={t}")),
        }
        if game.is_over(&state) {
            break;
        }
        // act() is only called when the avatar can act; the action file lists exactly those calls.
        let can_act = game.avatar_alive(&state);
        let a = if can_act {
            let name = acts.next().ok_or_else(|| format!("actions run out at t={}", t + 1))?;
            actions::by_name(name).unwrap_or(actions::NIL)
        } else {
            actions::NIL
        };
        game.advance(&mut state, a, &mut rng);
        t += 1;
    }
    if let Some(extra) = lines.next() {
        return Err(format!("rhea ended at t={t}, java continues: {extra}"));
    }
    Ok(())
}

#[test]
fn recordings_replay() {
    let Some((games, recs)) = dirs() else {
        println!("skipped: set RHEA_GVGAI_DIR (games, with recordings beside it) or RHEA_GVGAI_RECORDINGS");
        return;
    };
    let verbose = std::env::var_os("RHEA_REPLAY_VERBOSE").is_some();
    let filter = std::env::var("RHEA_REPLAY_FILTER").unwrap_or_default();
    let mut stems: Vec<String> = std::fs::read_dir(&recs)
        .expect("recordings folder is readable")
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().to_str().and_then(|n| n.strip_suffix(".actions.txt")).map(str::to_string))
        .filter(|s| s.contains(&filter))
        .collect();
    stems.sort();
    let listed: Vec<&str> = include_str!("replay_matching.txt")
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect();
    let mut matched = Vec::new();
    let mut regressions = Vec::new();
    for stem in &stems {
        match replay(&games, &recs, stem) {
            Ok(()) => matched.push(stem.clone()),
            Err(e) => {
                if verbose {
                    println!("MISMATCH {stem}: {e}");
                }
                if listed.contains(&stem.as_str()) {
                    regressions.push(format!("{stem}: {e}"));
                }
            }
        }
    }
    println!("replay: {} of {} recordings match", matched.len(), stems.len());
    if verbose {
        println!("matching:\n{}", matched.join("\n"));
    }
    assert!(regressions.is_empty(), "recordings on replay_matching.txt no longer match:\n{}", regressions.join("\n"));
}
