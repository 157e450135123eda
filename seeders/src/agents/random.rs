//! GVGAI's `simpleRandom`: a uniformly random action, no forward-model call.

use rand::Rng;
use rhea_core::registry::{Build, Descriptor, Params};
use rhea_core::{Agent, AgentSettings, AgentSpec, ConfigError, SearchContext};

use crate::spec;

/// Plays a uniformly random action index; spends nothing. `include_nil` defaults to `false`
/// (`getAvailableActions()`).
#[derive(Clone, Debug)]
pub struct RandomAgent {
    settings: AgentSettings,
}

impl RandomAgent {
    /// An agent with these settings (the budget is kept only to be reported).
    pub fn new(settings: AgentSettings) -> RandomAgent {
        RandomAgent { settings }
    }

    /// Builds the agent from a pipeline.
    pub fn from_spec(s: &AgentSpec, _p: &Params) -> Result<RandomAgent, ConfigError> {
        spec::reject_rhea_parts(s)?;
        Ok(RandomAgent::new(spec::settings(s, false)))
    }
}

impl Agent for RandomAgent {
    fn settings(&self) -> AgentSettings {
        self.settings
    }

    fn act(&mut self, ctx: &mut dyn SearchContext) -> usize {
        let n = ctx.num_actions();
        if n == 0 { 0 } else { ctx.rng().random_range(0..n) }
    }

    fn set_budget(&mut self, budget: u64) {
        self.settings.budget = budget;
    }
}

inventory::submit! {
    Descriptor {
        name: "random",
        summary: "GVGAI sample: a uniformly random action; no forward-model calls",
        params: &[],
        build: Build::Agent(|s, p| Ok(Box::new(RandomAgent::from_spec(s, p)?))),
    }
}
