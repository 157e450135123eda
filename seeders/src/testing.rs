//! Small crafted domains with known answers, for testing seeders and tree search.
//!
//! * [`Bandit`]: each action adds a fixed payoff to the score for `horizon` ticks; the best arm is known.
//! * [`Trap`]: a combination lock with a bait. The bait (action 0) scores at once and loses the game on
//!   the next tick; entering the key wins. Greedy play takes the bait and loses.

use rand::RngCore;
use rhea_core::{Action, Game, Outcome};

const NAMES: [&str; 8] = ["A0", "A1", "A2", "A3", "A4", "A5", "A6", "A7"];

/// A deterministic multi-armed bandit played for `horizon` ticks.
#[derive(Clone, Debug)]
pub struct Bandit {
    payoffs: Vec<f64>,
    actions: Vec<Action>,
    horizon: u64,
}

/// The state of a [`Bandit`] or a [`Trap`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CraftedState {
    /// Ticks played.
    pub tick: u64,
    /// The score.
    pub score: f64,
    /// Key actions entered in a row ([`Trap`] only).
    pub progress: usize,
    /// Whether the bait was taken ([`Trap`] only): the next tick loses.
    pub doomed: bool,
    /// Win, loss or none.
    pub outcome: Outcome,
    /// Whether the game ended.
    pub over: bool,
}

impl CraftedState {
    fn start() -> CraftedState {
        CraftedState { tick: 0, score: 0.0, progress: 0, doomed: false, outcome: Outcome::None, over: false }
    }
}

impl Bandit {
    /// A bandit with one arm per payoff (at most 8), over at `horizon` ticks (at least 1).
    pub fn new(payoffs: &[f64], horizon: u64) -> Bandit {
        let payoffs: Vec<f64> = payoffs.iter().copied().take(NAMES.len()).collect();
        let actions = (0..payoffs.len() as Action).collect();
        Bandit { payoffs, actions, horizon: horizon.max(1) }
    }
}

impl Game for Bandit {
    type State = CraftedState;

    fn name(&self) -> &str {
        "bandit"
    }
    fn initial_state(&self, _rng: &mut dyn RngCore) -> CraftedState {
        CraftedState::start()
    }
    fn legal_actions<'a>(&'a self, _state: &'a CraftedState) -> &'a [Action] {
        &self.actions
    }
    fn nil_action(&self) -> Option<Action> {
        None
    }
    fn action_name(&self, action: Action) -> &str {
        NAMES.get(action as usize).copied().unwrap_or("?")
    }
    fn advance(&self, s: &mut CraftedState, action: Action, _rng: &mut dyn RngCore) {
        if s.over {
            return;
        }
        s.score += self.payoffs.get(action as usize).copied().unwrap_or(0.0);
        s.tick += 1;
        s.over = s.tick >= self.horizon;
    }
    fn is_over(&self, s: &CraftedState) -> bool {
        s.over
    }
    fn outcome(&self, s: &CraftedState) -> Outcome {
        s.outcome
    }
    fn score(&self, s: &CraftedState) -> f64 {
        s.score
    }
    fn tick(&self, s: &CraftedState) -> u64 {
        s.tick
    }
}

/// A combination lock with a bait; see the module docs.
#[derive(Clone, Debug)]
pub struct Trap {
    key: Vec<Action>,
    actions: Vec<Action>,
    bait: f64,
    prize: f64,
    max_ticks: u64,
}

/// The bait action of a [`Trap`].
pub const BAIT: Action = 0;

impl Trap {
    /// A lock over `num_actions` actions (2 to 8) opened by `key` (actions other than [`BAIT`]); the
    /// bait scores 10, the key 100 and a win, and the game ends without a winner after `max_ticks`.
    pub fn new(num_actions: usize, key: &[Action], max_ticks: u64) -> Trap {
        let n = num_actions.clamp(2, NAMES.len()) as Action;
        let key = key.iter().map(|&a| a.clamp(1, n - 1)).collect();
        Trap { key, actions: (0..n).collect(), bait: 10.0, prize: 100.0, max_ticks: max_ticks.max(1) }
    }

    /// The winning key.
    pub fn key(&self) -> &[Action] {
        &self.key
    }
}

impl Game for Trap {
    type State = CraftedState;

    fn name(&self) -> &str {
        "trap"
    }
    fn initial_state(&self, _rng: &mut dyn RngCore) -> CraftedState {
        CraftedState::start()
    }
    fn legal_actions<'a>(&'a self, _state: &'a CraftedState) -> &'a [Action] {
        &self.actions
    }
    fn nil_action(&self) -> Option<Action> {
        None
    }
    fn action_name(&self, action: Action) -> &str {
        NAMES.get(action as usize).copied().unwrap_or("?")
    }
    fn advance(&self, s: &mut CraftedState, action: Action, _rng: &mut dyn RngCore) {
        if s.over {
            return;
        }
        s.tick += 1;
        if s.doomed {
            s.over = true;
            s.outcome = Outcome::Loss;
            return;
        }
        if action == BAIT {
            s.score += self.bait;
            s.doomed = true;
        } else if self.key.get(s.progress) == Some(&action) {
            s.progress += 1;
        } else {
            s.progress = usize::from(self.key.first() == Some(&action));
        }
        if !self.key.is_empty() && s.progress == self.key.len() {
            s.score += self.prize;
            s.over = true;
            s.outcome = Outcome::Win;
        } else if s.tick >= self.max_ticks {
            s.over = true;
        }
    }
    fn is_over(&self, s: &CraftedState) -> bool {
        s.over
    }
    fn outcome(&self, s: &CraftedState) -> Outcome {
        s.outcome
    }
    fn score(&self, s: &CraftedState) -> f64 {
        s.score
    }
    fn tick(&self, s: &CraftedState) -> u64 {
        s.tick
    }
}
