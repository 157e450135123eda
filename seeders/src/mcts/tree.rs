//! The open-loop UCT tree of GVGAI's sample MCTS (`sampleMCTS/SingleTreeNode.java`), over a flat arena.
//!
//! Nodes store statistics, not states: every iteration resets the context to the root and replays
//! the actions down the tree, so each node stands for an action sequence (open loop). A node's
//! children are one contiguous range of `num_actions` slots, allocated when its first child is
//! expanded; an unexpanded slot is a placeholder. The arena is cleared, not freed, between decisions.

use rand::{Rng, RngCore};
use rhea_core::{Evaluator, Gene, SearchContext};

use crate::common::{EPSILON, noise};

/// Which nodes widen their value bounds, used to normalise mean values in UCT.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bounds {
    /// Every node on the path widens its bounds during backup (GVGAI since commit 289eba6e,
    /// 2017-04-25; the current default).
    Backup,
    /// Only the node a rollout starts from widens its bounds (GVGAI from 2016-10 to 2017-04, the
    /// seed paper's era): interior nodes mostly keep `min == max`, so UCT mostly sees raw values.
    Rollout,
}

impl Bounds {
    /// Parses the `bounds` parameter (`"backup"` or `"rollout"`).
    pub fn parse(s: &str) -> Result<Bounds, String> {
        match s {
            "backup" => Ok(Bounds::Backup),
            "rollout" => Ok(Bounds::Rollout),
            other => Err(format!("bounds `{other}` is not one of: backup, rollout")),
        }
    }
}

/// The search's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MctsConfig {
    /// The UCB1 exploration constant (GVGAI: sqrt 2).
    pub k: f64,
    /// Tree depth plus rollout length, counted from the root (GVGAI: 10; the seed paper: L).
    pub rollout_depth: usize,
    /// Which nodes widen their normalisation bounds.
    pub bounds: Bounds,
}

impl Default for MctsConfig {
    fn default() -> MctsConfig {
        MctsConfig { k: std::f64::consts::SQRT_2, rollout_depth: 10, bounds: Bounds::Backup }
    }
}

const NONE: u32 = u32::MAX;
const ROOT: usize = 0;

/// One node: the statistics of one action sequence from the root.
#[derive(Clone, Copy, Debug)]
struct Node {
    parent: u32,
    action: u32,
    depth: u32,
    /// First slot of the children range, or `NONE` before the first expansion.
    children: u32,
    /// Children created so far (the node is fully expanded at `num_actions`).
    expanded: u32,
    created: bool,
    visits: u32,
    total: f64,
    lo: f64,
    hi: f64,
}

impl Node {
    fn new(parent: u32, action: u32, depth: u32, created: bool) -> Node {
        Node {
            parent,
            action,
            depth,
            children: NONE,
            expanded: 0,
            created,
            visits: 0,
            total: 0.0,
            lo: f64::MAX,
            hi: -f64::MAX,
        }
    }

    fn widen(&mut self, v: f64) {
        if v < self.lo {
            self.lo = v;
        }
        if v > self.hi {
            self.hi = v;
        }
    }

    fn mean(&self) -> f64 {
        self.total / (self.visits as f64 + EPSILON)
    }
}

/// Statistics of one child of a node, for recommendation, seeding and tests.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChildStats {
    /// The node's arena index (pass it to [`OpenLoopTree::children`] to go deeper).
    pub node: usize,
    /// The action index leading to it.
    pub action: usize,
    /// Its visit count.
    pub visits: u32,
    /// Its mean value.
    pub mean: f64,
}

/// GVGAI's open-loop MCTS tree, reused across decisions.
#[derive(Clone, Debug, Default)]
pub struct OpenLoopTree {
    nodes: Vec<Node>,
    num_actions: usize,
    iterations: u64,
}

/// `Utils.normalise`: `(v - lo) / (hi - lo)` when `lo < hi`, else `v` unchanged.
fn normalise(v: f64, lo: f64, hi: f64) -> f64 {
    if lo < hi { (v - lo) / (hi - lo) } else { v }
}

impl OpenLoopTree {
    /// An empty tree.
    pub fn new() -> OpenLoopTree {
        OpenLoopTree::default()
    }

    /// Clears the tree and searches from `ctx`'s root until `ctx`'s budget is spent.
    ///
    /// Each iteration: tree policy (expand a random unexpanded child, else descend by UCT) while the
    /// simulated game goes on and the node is shallower than `rollout_depth`, then a uniformly random
    /// rollout to depth `rollout_depth` from the root or the end of the game, then `value` of the state
    /// reached is backed up. An iteration cut short by the budget backs up the state it reached, as
    /// [`rhea_core::evaluate_sequence`] evaluates a sequence cut short. Returns the iterations run.
    pub fn search(&mut self, ctx: &mut dyn SearchContext, config: &MctsConfig, value: &dyn Evaluator) -> u64 {
        self.nodes.clear();
        self.num_actions = ctx.num_actions();
        self.iterations = 0;
        self.nodes.push(Node::new(NONE, 0, 0, true));
        ctx.reset();
        if self.num_actions == 0 || ctx.is_over() {
            return 0;
        }
        let depth = config.rollout_depth.max(1) as u32;
        while ctx.remaining() > 0 {
            let before = ctx.calls();
            self.iterate(ctx, config, depth, value);
            self.iterations += 1;
            // The root is not over, so every iteration advances at least once; this guards a context
            // that misreports its calls against looping forever.
            if ctx.calls() == before {
                break;
            }
        }
        self.iterations
    }

    fn iterate(&mut self, ctx: &mut dyn SearchContext, config: &MctsConfig, depth: u32, value: &dyn Evaluator) {
        ctx.reset();
        let mut node = ROOT;
        let mut cut = false;
        while !ctx.is_over() && self.nodes[node].depth < depth {
            if (self.nodes[node].expanded as usize) < self.num_actions {
                let a = self.pick_unexpanded(node, ctx.rng());
                if !ctx.advance(a) {
                    cut = true;
                    break;
                }
                node = self.create_child(node, a);
                break;
            }
            let child = self.uct(node, config.k, ctx.rng());
            if !ctx.advance(self.nodes[child].action as usize) {
                cut = true;
                break;
            }
            node = child;
        }
        if !cut {
            let mut d = self.nodes[node].depth;
            let n = self.num_actions;
            while d < depth && !ctx.is_over() {
                let a = ctx.rng().random_range(0..n);
                if !ctx.advance(a) {
                    break;
                }
                d += 1;
            }
        }
        let v = value.evaluate(ctx);
        // GVGAI's rollOut widens the bounds of the node it ran from in both versions.
        self.nodes[node].widen(v);
        let mut at = node as u32;
        while at != NONE {
            let n = &mut self.nodes[at as usize];
            n.visits += 1;
            n.total += v;
            if config.bounds == Bounds::Backup {
                n.widen(v);
            }
            at = n.parent;
        }
    }

    /// GVGAI's `expand`: a random double per child slot, the largest among unexpanded slots wins.
    fn pick_unexpanded(&self, node: usize, rng: &mut dyn RngCore) -> usize {
        let first = self.nodes[node].children;
        let mut best = 0;
        let mut best_v = -1.0;
        for i in 0..self.num_actions {
            let x: f64 = rng.random();
            let open = first == NONE || !self.nodes[first as usize + i].created;
            if x > best_v && open {
                best = i;
                best_v = x;
            }
        }
        best
    }

    fn create_child(&mut self, node: usize, action: usize) -> usize {
        if self.nodes[node].children == NONE {
            let first = self.nodes.len() as u32;
            let depth = self.nodes[node].depth + 1;
            for a in 0..self.num_actions {
                self.nodes.push(Node::new(node as u32, a as u32, depth, false));
            }
            self.nodes[node].children = first;
        }
        let idx = self.nodes[node].children as usize + action;
        self.nodes[idx].created = true;
        self.nodes[node].expanded += 1;
        idx
    }

    /// GVGAI's `uct`: normalised mean (with the parent's bounds) plus the exploration term, plus noise.
    fn uct(&self, node: usize, k: f64, rng: &mut dyn RngCore) -> usize {
        let parent = &self.nodes[node];
        let first = parent.children as usize;
        let ln_n = (parent.visits as f64 + 1.0).ln();
        let mut best = first;
        let mut best_v = f64::NEG_INFINITY;
        for idx in first..first + self.num_actions {
            let c = &self.nodes[idx];
            let v = normalise(c.mean(), parent.lo, parent.hi);
            let u = v + k * (ln_n / (c.visits as f64 + EPSILON)).sqrt();
            let u = noise(u, EPSILON, rng.random());
            if u > best_v {
                best = idx;
                best_v = u;
            }
        }
        best
    }

    /// Iterations run by the last search.
    pub fn iterations(&self) -> u64 {
        self.iterations
    }

    /// The root's arena index.
    pub fn root(&self) -> usize {
        ROOT
    }

    /// The visit count of node `node` (0 for an index outside the tree).
    pub fn visits(&self, node: usize) -> u32 {
        self.nodes.get(node).map_or(0, |n| n.visits)
    }

    /// The created children of `node`, in action order.
    pub fn children(&self, node: usize) -> impl Iterator<Item = ChildStats> + '_ {
        let (first, len) = match self.nodes.get(node) {
            Some(n) if n.children != NONE => (n.children as usize, self.num_actions),
            _ => (0, 0),
        };
        (first..first + len).filter(|&i| self.nodes[i].created).map(move |i| {
            let c = &self.nodes[i];
            ChildStats { node: i, action: c.action as usize, visits: c.visits, mean: c.mean() }
        })
    }

    /// GVGAI's `mostVisitedAction` at `node`: the most visited child, ties broken by noise; when every
    /// created child has the same count, the child with the best mean (`bestAction`). `None` when
    /// `node` has no child.
    pub fn most_visited_child(&self, node: usize, rng: &mut dyn RngCore) -> Option<ChildStats> {
        let mut best: Option<ChildStats> = None;
        let mut best_v = -f64::MAX;
        let mut first_visits = None;
        let mut all_equal = true;
        for c in self.children(node) {
            match first_visits {
                None => first_visits = Some(c.visits),
                Some(v) if v != c.visits => all_equal = false,
                _ => {}
            }
            let v = noise(c.visits as f64, EPSILON, rng.random());
            if v > best_v {
                best_v = v;
                best = Some(c);
            }
        }
        if best.is_some() && all_equal {
            return self.best_mean_child(node, rng);
        }
        best
    }

    /// GVGAI's `bestAction` at `node`: the created child with the highest mean, ties broken by noise.
    pub fn best_mean_child(&self, node: usize, rng: &mut dyn RngCore) -> Option<ChildStats> {
        let mut best = None;
        let mut best_v = -f64::MAX;
        for c in self.children(node) {
            let v = noise(c.mean, EPSILON, rng.random());
            if v > best_v {
                best_v = v;
                best = Some(c);
            }
        }
        best
    }

    /// The action to play: [`most_visited_child`](Self::most_visited_child) at the root, or `None`
    /// when the search expanded nothing (a zero budget).
    pub fn recommended_action(&self, rng: &mut dyn RngCore) -> Option<usize> {
        self.most_visited_child(ROOT, rng).map(|c| c.action)
    }

    /// The most-visited line from the root (C-MCTS-S's seed): at most `max_len` actions, following
    /// [`most_visited_child`](Self::most_visited_child) while the chosen child has at least
    /// `min_visits` visits (the root's chosen child included). Clears `out` first.
    pub fn most_visited_line(&self, max_len: usize, min_visits: u32, rng: &mut dyn RngCore, out: &mut Vec<Gene>) {
        out.clear();
        let mut node = ROOT;
        while out.len() < max_len {
            match self.most_visited_child(node, rng) {
                Some(c) if c.visits >= min_visits => {
                    out.push(c.action as Gene);
                    node = c.node;
                }
                _ => break,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rhea_core::testing::GridWalk;
    use rhea_core::{Game, MctsValue, Search};

    fn searched(bounds: Bounds, budget: u64, seed: u64) -> (OpenLoopTree, u64) {
        let game = GridWalk::new(6, 6, 40);
        let root = game.initial_state(&mut rand_chacha::ChaCha8Rng::seed_from_u64(0));
        let mut ctx = Search::new(&game, &root, Box::new(rand_chacha::ChaCha8Rng::seed_from_u64(seed)));
        ctx.begin(&root, budget, true);
        let mut tree = OpenLoopTree::new();
        let config = MctsConfig { rollout_depth: 6, bounds, ..MctsConfig::default() };
        let iterations = tree.search(&mut ctx, &config, &MctsValue::default());
        (tree, iterations)
    }

    #[test]
    fn visits_add_up_and_every_created_child_was_visited() {
        for bounds in [Bounds::Backup, Bounds::Rollout] {
            let (tree, iterations) = searched(bounds, 500, 1);
            assert_eq!(tree.visits(ROOT) as u64, iterations);
            for (i, n) in tree.nodes.iter().enumerate() {
                if !n.created {
                    assert_eq!(n.visits, 0);
                    continue;
                }
                let below: u32 = tree.children(i).map(|c| c.visits).sum();
                assert!(below <= n.visits, "node {i}: children {below} > {}", n.visits);
                if i == ROOT {
                    assert_eq!(below, n.visits, "the root never rolls out itself");
                }
                assert!(tree.children(i).all(|c| c.visits >= 1));
                assert!(n.depth <= 6);
            }
        }
    }

    #[test]
    fn rollout_bounds_leave_the_root_unnormalised() {
        let (tree, _) = searched(Bounds::Rollout, 300, 2);
        assert!(tree.nodes[ROOT].lo > tree.nodes[ROOT].hi, "the root never widened its bounds");
        let (tree, _) = searched(Bounds::Backup, 300, 2);
        let r = &tree.nodes[ROOT];
        assert!(r.lo <= r.hi);
        for c in tree.children(ROOT) {
            assert!(c.mean >= r.lo - 1e-6 && c.mean <= r.hi + 1e-6);
        }
    }

    #[test]
    fn the_arena_is_reused_across_decisions() {
        let game = GridWalk::new(6, 6, 40);
        let root = game.initial_state(&mut rand_chacha::ChaCha8Rng::seed_from_u64(0));
        let mut ctx = Search::new(&game, &root, Box::new(rand_chacha::ChaCha8Rng::seed_from_u64(3)));
        let mut tree = OpenLoopTree::new();
        let config = MctsConfig { rollout_depth: 6, ..MctsConfig::default() };
        let mut capacity = 0;
        for decision in 0..5 {
            ctx.begin(&root, 300, true);
            tree.search(&mut ctx, &config, &MctsValue::default());
            if decision == 0 {
                capacity = tree.nodes.capacity() * 2;
            }
            assert!(tree.nodes.capacity() <= capacity, "decision {decision} regrew the arena");
        }
    }

    #[test]
    fn normalise_is_identity_without_a_range() {
        assert_eq!(normalise(5.0, f64::MAX, -f64::MAX), 5.0);
        assert_eq!(normalise(5.0, 5.0, 5.0), 5.0);
        assert_eq!(normalise(5.0, 0.0, 10.0), 0.5);
    }

    #[test]
    fn bounds_parse() {
        assert_eq!(Bounds::parse("backup"), Ok(Bounds::Backup));
        assert_eq!(Bounds::parse("rollout"), Ok(Bounds::Rollout));
        assert!(Bounds::parse("none").unwrap_err().contains("backup, rollout"));
    }
}
