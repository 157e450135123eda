//! `parse_actions_file` on GVGAI's own recordings (`$RHEA_GVGAI_DIR/../recordings`; skipped with a notice when the
//! variable is unset).

use rhea_vgdl::parse_actions_file;

#[test]
fn every_gvgai_recording_parses_and_matches_its_header() {
    let Some(games) = std::env::var_os("RHEA_GVGAI_DIR") else {
        eprintln!("notice: RHEA_GVGAI_DIR is unset; skipping the GVGAI recordings test");
        return;
    };
    let dir = std::path::Path::new(&games).join("../recordings");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.to_string_lossy().ends_with(".actions.txt"))
        .collect();
    files.sort();
    assert_eq!(files.len(), 200);
    let mut wins = 0;
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).unwrap();
        let parsed = parse_actions_file(&text, &name).unwrap_or_else(|e| panic!("{e}"));
        let header = parsed.header.unwrap_or_else(|| panic!("{name}: no header"));
        // File names are `<game>_lvl<L>_s<seed>.actions.txt`.
        let seed: i64 = name.rsplit("_s").next().unwrap().trim_end_matches(".actions.txt").parse().unwrap();
        assert_eq!(header.seed, seed, "{name}");
        // One act() per cycle at most, and the game ran ticks + 1 cycles.
        assert!(!parsed.actions.is_empty() && parsed.actions.len() as i64 <= header.ticks + 1, "{name}");
        wins += header.win as usize;
    }
    assert_eq!(wins, 22, "the header win counts of the recordings");

    // summary.csv's `act_calls` (column 10) is the number of action lines of `actions_file` (column 7).
    let summary = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    let mut checked = 0;
    for row in summary.lines().skip(1) {
        let cols: Vec<&str> = row.split(',').collect();
        let text = std::fs::read_to_string(dir.join(cols[6])).unwrap();
        let parsed = parse_actions_file(&text, cols[6]).unwrap();
        assert_eq!(parsed.actions.len().to_string(), cols[9], "{}", cols[6]);
        checked += 1;
    }
    assert_eq!(checked, 200);

    let aliens = std::fs::read_to_string(dir.join("aliens_lvl0_s1001.actions.txt")).unwrap();
    let parsed = parse_actions_file(&aliens, "aliens_lvl0_s1001.actions.txt").unwrap();
    let header = parsed.header.unwrap();
    assert_eq!((header.seed, header.win, header.score, header.ticks), (1001, false, 52.0, 525));
    assert_eq!(&parsed.actions[..4], ["ACTION_USE", "ACTION_NIL", "ACTION_LEFT", "ACTION_USE"]);
}
