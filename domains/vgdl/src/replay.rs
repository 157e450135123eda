//! Replaying an action list on a VGDL game, GVGAI style, with a per-tick trace.

use rhea_core::{Game, Outcome};

use crate::{ActionsFile, JavaRandom, Tracer, VgdlGame, actions};

/// What a replay came to.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    /// One JSON line per tick in GVGAI's recording format, the initial state (`t = -1`) first.
    pub trace: Vec<String>,
    /// Win, loss or none.
    pub outcome: Outcome,
    /// The final score (GVGAI's: a win with a score <= 0 counts 1).
    pub score: f64,
    /// The final tick.
    pub ticks: u64,
    /// Actions of the list that were not used because the game ended first.
    pub unused_actions: usize,
}

/// Replays `file`'s actions on `game` with `java.util.Random` seeded by `seed` (or the file header's).
///
/// As GVGAI's real game loop, an action is consumed only at ticks where the avatar can act; once the
/// list runs out the avatar plays NIL until the game ends. Unknown action names are errors.
pub fn replay(game: &VgdlGame, file: &ActionsFile, seed: Option<i64>) -> Result<Replay, String> {
    let seed = seed.or(file.header.as_ref().map(|h| h.seed)).unwrap_or(0);
    let codes = file
        .actions
        .iter()
        .enumerate()
        .map(|(i, n)| actions::by_name(n).ok_or_else(|| format!("action {} is `{n}`, not an ACTION_* name", i + 1)))
        .collect::<Result<Vec<u32>, String>>()?;
    let mut rng = JavaRandom::new(seed);
    let mut state = game.initial_state(&mut rng);
    let mut tracer = Tracer::new();
    let mut trace = vec![tracer.line(game, &state)];
    let mut next = codes.iter();
    while !game.is_over(&state) {
        let a = if game.avatar_alive(&state) { next.next().copied().unwrap_or(actions::NIL) } else { actions::NIL };
        game.advance(&mut state, a, &mut rng);
        trace.push(tracer.line(game, &state));
    }
    Ok(Replay {
        trace,
        outcome: game.outcome(&state),
        score: game.final_score(&state),
        ticks: game.tick(&state),
        unused_actions: next.count(),
    })
}
