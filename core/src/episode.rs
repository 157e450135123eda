//! The episode loop: one game played to the end by one agent.

use rand::RngCore;

use crate::agent::Agent;
use crate::game::{Action, Game, Outcome};
use crate::search::Search;

/// What an episode came to.
#[derive(Clone, Debug, PartialEq)]
pub struct EpisodeResult {
    /// Win, loss or none.
    pub outcome: Outcome,
    /// The final score (the domain's `final_score`).
    pub score: f64,
    /// Ticks played.
    pub ticks: u64,
    /// Forward-model calls the agent spent over the whole episode.
    pub fm_calls: u64,
    /// Decisions the agent made.
    pub decisions: u64,
    /// The actions played, in order.
    pub actions: Vec<Action>,
}

/// Limits on an episode beyond the game's own.
#[derive(Clone, Copy, Debug)]
pub struct EpisodeOptions {
    /// Stop after this many decisions even if the game goes on (a guard for domains without a cap).
    pub max_decisions: u64,
}

impl Default for EpisodeOptions {
    fn default() -> EpisodeOptions {
        EpisodeOptions { max_decisions: 1_000_000 }
    }
}

/// Plays `game` from its initial state until it is over.
///
/// The real game advances with `env_rng` only; the agent simulates with `agent_rng` only, so it
/// cannot see the real game's future. `observer` sees the initial state (with `None`) and the state
/// after every tick (with the action played).
pub fn play_episode<G: Game>(
    game: &G,
    agent: &mut dyn Agent,
    env_rng: &mut dyn RngCore,
    agent_rng: Box<dyn RngCore + Send>,
    options: EpisodeOptions,
    observer: &mut dyn FnMut(&G::State, Option<Action>),
) -> EpisodeResult {
    let mut state = game.initial_state(env_rng);
    play_from(game, &mut state, agent, env_rng, agent_rng, options, observer)
}

/// Plays `game` from `state` until it is over (see [`play_episode`]).
pub fn play_from<G: Game>(
    game: &G,
    state: &mut G::State,
    agent: &mut dyn Agent,
    env_rng: &mut dyn RngCore,
    agent_rng: Box<dyn RngCore + Send>,
    options: EpisodeOptions,
    observer: &mut dyn FnMut(&G::State, Option<Action>),
) -> EpisodeResult {
    agent.reset();
    observer(state, None);
    let mut search = Search::new(game, state, agent_rng);
    let mut fm_calls = 0;
    let mut decisions = 0;
    let mut actions = Vec::new();
    while !game.is_over(state) && decisions < options.max_decisions {
        let settings = agent.settings();
        search.begin(state, settings.budget, settings.include_nil);
        let action = if search.actions().is_empty() {
            game.nil_action().unwrap_or(0)
        } else {
            let i = agent.act(&mut search);
            search.action(i).unwrap_or(search.actions()[0])
        };
        fm_calls += crate::search::SearchContext::calls(&search);
        decisions += 1;
        game.advance(state, action, env_rng);
        actions.push(action);
        observer(state, Some(action));
    }
    EpisodeResult {
        outcome: game.outcome(state),
        score: game.final_score(state),
        ticks: game.tick(state),
        fm_calls,
        decisions,
        actions,
    }
}
