//! The `ptsp-route` evaluator: progress along the planned route, modelled on Perez's
//! `GameEvaluator.score2` (see `/work/shared/notes/PTSP.md` §1.5).

use rhea_core::registry::{Build, Default, Descriptor, Param};
use rhea_core::{Evaluator, SearchContext, WinScore};

use crate::game::PtspGame;
use crate::physics::PtspState;

/// Scores a PTSP state by its progress along the route; higher is better.
///
/// ```text
/// value = waypoint  * (waypoints collected at the front of the route, in route order)
///       - distance  * (path length still to fly: to the next uncollected waypoint in route order,
///                      then between the remaining ones)
///       - time      * (ticks since the clock started)
///       - collision * (ticks that collided)
///       + win  if every waypoint is collected
///       - loss if the step counter ran out
/// ```
///
/// Collecting a waypoint barely changes the remaining length (the 7-pixel pick-up radius), so the
/// value has no cliff between "almost there" and "collected" and the waypoint term is a pure bonus.
/// Waypoints picked up out of route order shorten the remaining length but earn no bonus, as in
/// Perez's evaluator, which scores waypoints only while the visit order matches the route. On a state
/// of another domain it returns the win-score value (+1000 win, -1000 loss, else the score).
#[derive(Clone, Debug, PartialEq)]
pub struct RouteEvaluator {
    /// Value of each waypoint collected in route order.
    pub waypoint: f64,
    /// Cost per pixel of route still to fly.
    pub distance: f64,
    /// Cost per tick of time.
    pub time: f64,
    /// Cost per tick spent colliding.
    pub collision: f64,
    /// Bonus for collecting every waypoint.
    pub win: f64,
    /// Penalty for running out of steps.
    pub loss: f64,
}

impl std::default::Default for RouteEvaluator {
    fn default() -> RouteEvaluator {
        RouteEvaluator { waypoint: 1000.0, distance: 1.0, time: 1.0, collision: 100.0, win: 10_000.0, loss: 10_000.0 }
    }
}

impl RouteEvaluator {
    /// The value of `state` in `game`.
    pub fn value(&self, game: &PtspGame, state: &PtspState) -> f64 {
        let mut v = self.waypoint * game.route_prefix(state) as f64
            - self.distance * game.remaining_route(state)
            - self.time * state.time as f64
            - self.collision * state.collisions as f64;
        if state.over {
            v += if state.won { self.win } else { -self.loss };
        }
        v
    }
}

impl Evaluator for RouteEvaluator {
    fn evaluate(&self, ctx: &dyn SearchContext) -> f64 {
        match (ctx.game_any().downcast_ref::<PtspGame>(), ctx.state_any().downcast_ref::<PtspState>()) {
            (Some(game), Some(state)) => self.value(game, state),
            _ => WinScore::default().evaluate(ctx),
        }
    }
}

inventory::submit! {
    Descriptor {
        name: "ptsp-route",
        summary: "PTSP progress along the planned route: waypoints in route order, path left to fly, time, collisions",
        params: &[
            Param { name: "waypoint", default: Default::Float(1000.0), doc: "value per waypoint collected in route order" },
            Param { name: "distance", default: Default::Float(1.0), doc: "cost per pixel of route left to fly" },
            Param { name: "time", default: Default::Float(1.0), doc: "cost per tick since the clock started" },
            Param { name: "collision", default: Default::Float(100.0), doc: "cost per tick spent colliding" },
            Param { name: "win", default: Default::Float(10000.0), doc: "bonus for collecting every waypoint" },
            Param { name: "loss", default: Default::Float(10000.0), doc: "penalty for running out of steps" },
        ],
        build: Build::Evaluator(|p| {
            Ok(Box::new(RouteEvaluator {
                waypoint: p.float("waypoint")?,
                distance: p.float("distance")?,
                time: p.float("time")?,
                collision: p.float("collision")?,
                win: p.float("win")?,
                loss: p.float("loss")?,
            }))
        }),
    }
}
