//! GVGAI's single-player action files (what `Player.teardown` writes and `ArcadeMachine.replayGame` reads).

use crate::error::VgdlError;

/// The action names GVGAI writes (`ontology/Types.ACTIONS`).
pub const ACTION_NAMES: [&str; 7] =
    ["ACTION_NIL", "ACTION_UP", "ACTION_LEFT", "ACTION_DOWN", "ACTION_RIGHT", "ACTION_USE", "ACTION_ESCAPE"];

/// GVGAI's action file (`seed win score ticks` header, then one ACTION_* per line) or a bare list of names.
#[derive(Clone, Debug, PartialEq)]
pub struct ActionsFile {
    /// The header line, when the file has one.
    pub header: Option<ActionsHeader>,
    /// The actions in order, each one of [`ACTION_NAMES`].
    pub actions: Vec<String>,
}

/// The first line of a GVGAI action file.
#[derive(Clone, Debug, PartialEq)]
pub struct ActionsHeader {
    /// The game seed (`new Random(seed)` of the real game).
    pub seed: i64,
    /// Whether the final state was a win (written as `1`, otherwise `0`).
    pub win: bool,
    /// The final score after GVGAI's `handleResult()` (a winner's score <= 0 becomes 1).
    pub score: f64,
    /// The final game tick; the game ran `ticks + 1` cycles.
    pub ticks: i64,
}

/// Parses an action file. Blank lines and surrounding whitespace (CRLF included) are ignored; the first content
/// line is a header unless it starts with `ACTION_`. Every other line must be exactly one of [`ACTION_NAMES`].
///
/// ```
/// let f = rhea_vgdl::parse_actions_file("1001 0 52.0 525\nACTION_USE\nACTION_NIL\n", "a.txt").unwrap();
/// assert_eq!(f.header.unwrap().ticks, 525);
/// assert_eq!(f.actions, ["ACTION_USE", "ACTION_NIL"]);
/// ```
pub fn parse_actions_file(text: &str, file: &str) -> Result<ActionsFile, VgdlError> {
    let mut header = None;
    let mut actions = Vec::new();
    let mut seen_content = false;
    for (i, raw) in text.split('\n').enumerate() {
        let line = i + 1;
        let toks = tokens(raw);
        let Some(&(first_col, first)) = toks.first() else { continue };
        let is_first_content = !seen_content;
        seen_content = true;
        if is_first_content && !first.starts_with("ACTION_") {
            header = Some(parse_header(&toks, line, file)?);
            continue;
        }
        if let Some(&(col, extra)) = toks.get(1) {
            return Err(VgdlError::new(
                file,
                line,
                col,
                format!("expected one action per line, found `{extra}` after `{first}`"),
            ));
        }
        if !ACTION_NAMES.contains(&first) {
            return Err(VgdlError::new(
                file,
                line,
                first_col,
                format!("expected an action name ({}), found `{first}`", ACTION_NAMES.join(", ")),
            ));
        }
        actions.push(first.to_string());
    }
    Ok(ActionsFile { header, actions })
}

fn parse_header(toks: &[(usize, &str)], line: usize, file: &str) -> Result<ActionsHeader, VgdlError> {
    let what = "expected the header `seed win score ticks` or an ACTION_* name";
    let field = |index: usize, name: &str| -> Result<(usize, &str), VgdlError> {
        toks.get(index).copied().ok_or_else(|| {
            let col = toks.last().map_or(1, |(c, t)| c + t.chars().count());
            VgdlError::new(file, line, col, format!("{what}: missing `{name}`"))
        })
    };
    let bad = |(col, tok): (usize, &str), name: &str, kind: &str| {
        VgdlError::new(file, line, col, format!("{what}: `{name}` must be {kind}, found `{tok}`"))
    };
    let seed_tok = field(0, "seed")?;
    let seed = seed_tok.1.parse::<i64>().map_err(|_| bad(seed_tok, "seed", "an integer"))?;
    let win_tok = field(1, "win")?;
    let win = match win_tok.1 {
        "1" => true,
        "0" => false,
        _ => return Err(bad(win_tok, "win", "0 or 1")),
    };
    let score_tok = field(2, "score")?;
    let score = score_tok.1.parse::<f64>().map_err(|_| bad(score_tok, "score", "a number"))?;
    let ticks_tok = field(3, "ticks")?;
    let ticks = ticks_tok.1.parse::<i64>().map_err(|_| bad(ticks_tok, "ticks", "an integer"))?;
    if let Some(&(col, extra)) = toks.get(4) {
        return Err(VgdlError::new(file, line, col, format!("{what}: unexpected fifth field `{extra}`")));
    }
    Ok(ActionsHeader { seed, win, score, ticks })
}

/// Whitespace-separated tokens with their 1-based char columns.
fn tokens(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (col, (at, c)) in (1..).zip(line.char_indices()) {
        if c.is_whitespace() {
            if let Some((from, from_col)) = start.take() {
                out.push((from_col, &line[from..at]));
            }
        } else if start.is_none() {
            start = Some((at, col));
        }
    }
    if let Some((from, from_col)) = start {
        out.push((from_col, &line[from..]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_and_actions() {
        let f = parse_actions_file("1002 1 -3.5 597\r\nACTION_UP\r\n\r\n  ACTION_ESCAPE  \r\n", "a.txt").unwrap();
        assert_eq!(f.header, Some(ActionsHeader { seed: 1002, win: true, score: -3.5, ticks: 597 }));
        assert_eq!(f.actions, ["ACTION_UP", "ACTION_ESCAPE"]);
    }

    #[test]
    fn bare_list_and_empty_file() {
        let f = parse_actions_file("\nACTION_LEFT\nACTION_RIGHT", "a.txt").unwrap();
        assert_eq!(f.header, None);
        assert_eq!(f.actions.len(), 2);
        assert_eq!(parse_actions_file("", "a.txt").unwrap(), ActionsFile { header: None, actions: vec![] });
    }

    #[test]
    fn java_double_spellings_parse() {
        for (text, score) in [("1.0E10", 1e10), ("-0.0", 0.0), ("63.0", 63.0)] {
            let f = parse_actions_file(&format!("1 0 {text} 3\n"), "a.txt").unwrap();
            assert_eq!(f.header.unwrap().score, score);
        }
    }

    #[test]
    fn errors_are_located() {
        let cases = [
            (
                "1 2 3.0 4\n",
                "a.txt:1:3: expected the header `seed win score ticks` or an ACTION_* name: `win` must be 0 or 1, found `2`",
            ),
            ("1 0 3.0\n", "a.txt:1:8: expected the header `seed win score ticks` or an ACTION_* name: missing `ticks`"),
            (
                "x 0 3.0 4\n",
                "a.txt:1:1: expected the header `seed win score ticks` or an ACTION_* name: `seed` must be an integer, found `x`",
            ),
            (
                "1 0 3.0 4 5\n",
                "a.txt:1:11: expected the header `seed win score ticks` or an ACTION_* name: unexpected fifth field `5`",
            ),
            (
                "1 0 3.0 4\nACTION_UP\n  ACTION_JUMP\n",
                "a.txt:3:3: expected an action name (ACTION_NIL, ACTION_UP, ACTION_LEFT, ACTION_DOWN, ACTION_RIGHT, ACTION_USE, ACTION_ESCAPE), found `ACTION_JUMP`",
            ),
            ("ACTION_UP ACTION_UP\n", "a.txt:1:11: expected one action per line, found `ACTION_UP` after `ACTION_UP`"),
            ("ACTION_UP\n1 0 3.0 4\n", "a.txt:2:3: expected one action per line, found `0` after `1`"),
        ];
        for (text, message) in cases {
            assert_eq!(parse_actions_file(text, "a.txt").unwrap_err().to_string(), message, "{text:?}");
        }
    }
}
