//! Seeing a game: an SVG picture of a map and a flight, and a one-line status.
//!
//! Both are pure functions returning strings; the caller writes them where it likes. To draw an
//! episode, keep every state the episode passes through (an episode observer receives one per
//! macro-action; [`replay_ticks`] turns the episode's actions into one state per tick for a smooth
//! line) and call [`render_svg`]:
//!
//! ```
//! use rhea_ptsp::{PtspGame, render_svg, status_line};
//! use rhea_core::Game;
//! let text = "type octile\nheight 40\nwidth 40\nmap\n".to_string()
//!     + &format!("{}\n", ".".repeat(40)).repeat(19)
//!     + &format!("{}S{}\n", ".".repeat(20), ".".repeat(19))
//!     + &format!("{}\n", ".".repeat(40)).repeat(9)
//!     + &format!("{}C{}\n", ".".repeat(20), ".".repeat(19))
//!     + &format!("{}\n", ".".repeat(40)).repeat(10);
//! let game = PtspGame::from_text(&text, "tiny.map", "tiny").unwrap();
//! let mut state = game.physics().initial_state();
//! let mut states = vec![state];
//! for _ in 0..30 {
//!     game.step(&mut state, 3);
//!     states.push(state);
//! }
//! let svg = render_svg(&game, &states);
//! assert!(svg.starts_with("<svg"));
//! assert_eq!(status_line(&game, &state), "ptsp:tiny: 0/1 waypoints, 30 ticks, 970 steps left, 0 collisions, playing");
//! ```

use std::fmt::Write;

use crate::game::PtspGame;
use crate::physics::{PtspState, TERMINAL_SPEED};

/// The states a game passes through, tick by tick, when `actions` (macro-actions, as an episode
/// records them) are played from `start`: `start` first, then one state per physics tick.
pub fn replay_ticks(game: &PtspGame, start: &PtspState, actions: &[rhea_core::Action]) -> Vec<PtspState> {
    let mut s = *start;
    let mut out = Vec::with_capacity(actions.len() * game.macro_length() as usize + 1);
    out.push(s);
    for &a in actions {
        for _ in 0..game.macro_length() {
            if s.over {
                return out;
            }
            game.step(&mut s, a);
            out.push(s);
        }
    }
    out
}

/// One line on how a game stands: waypoints collected, time, steps left, collisions and outcome.
pub fn status_line(game: &PtspGame, state: &PtspState) -> String {
    let outcome = match (state.over, state.won) {
        (false, _) => "playing",
        (true, true) => "won",
        (true, false) => "lost",
    };
    format!(
        "{}: {}/{} waypoints, {} ticks, {} steps left, {} collisions, {}",
        rhea_core::Game::name(game),
        state.waypoints_collected(),
        game.map().waypoints().len(),
        state.time,
        state.steps_left.max(0),
        state.collisions,
        outcome
    )
}

/// An SVG picture of `game`'s map with the waypoints numbered in route order (grey once collected in
/// the last state of `trajectory`), the start, and the ship's path through `trajectory` coloured by speed
/// from blue (at rest) to red (terminal speed). One SVG unit is one map pixel.
pub fn render_svg(game: &PtspGame, trajectory: &[PtspState]) -> String {
    let map = game.map();
    let (w, h) = (map.width(), map.height());
    let mut out = String::with_capacity(64 * 1024);
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w} {h}\" width=\"{}\" height=\"{}\">",
        w * 2,
        h * 2
    );
    let _ = writeln!(out, "<rect width=\"{w}\" height=\"{h}\" fill=\"#f8f8f4\"/>");
    out.push_str("<g fill=\"#3a3a3a\">\n");
    // Runs of obstacle pixels per row; a run repeated on the next rows grows into one taller rectangle.
    let mut open: Vec<(usize, usize, usize)> = Vec::new(); // (x0, x1, first row)
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for y in 0..=h {
        runs.clear();
        let mut x = 0;
        while y < h && x < w {
            if map.is_obstacle(x as i64, y as i64) {
                let x0 = x;
                while x < w && map.is_obstacle(x as i64, y as i64) {
                    x += 1;
                }
                runs.push((x0, x));
            } else {
                x += 1;
            }
        }
        open.retain(|&(x0, x1, y0)| {
            let continues = runs.contains(&(x0, x1));
            if !continues {
                let _ = writeln!(out, "<rect x=\"{x0}\" y=\"{y0}\" width=\"{}\" height=\"{}\"/>", x1 - x0, y - y0);
            }
            continues
        });
        for &(x0, x1) in &runs {
            if !open.iter().any(|&(a, b, _)| (a, b) == (x0, x1)) {
                open.push((x0, x1, y));
            }
        }
    }
    out.push_str("</g>\n");
    let last = trajectory.last();
    let font = (w.min(h) as f64 / 40.0).clamp(4.0, 14.0);
    for (rank, &i) in game.route().order.iter().enumerate() {
        let (x, y) = map.waypoints()[i];
        let done = last.is_some_and(|s| s.is_collected(i));
        let fill = if done { "#b0b0b0" } else { "#e0a000" };
        let _ = writeln!(
            out,
            "<circle cx=\"{x}\" cy=\"{y}\" r=\"4\" fill=\"{fill}\" stroke=\"#604000\" stroke-width=\"0.5\"/>"
        );
        let _ = writeln!(
            out,
            "<text x=\"{}\" y=\"{}\" font-size=\"{font:.1}\" font-family=\"sans-serif\" fill=\"#202020\">{}</text>",
            x + 5,
            y.saturating_sub(5),
            rank + 1
        );
    }
    let (sx, sy) = map.start();
    let _ = writeln!(
        out,
        "<rect x=\"{}\" y=\"{}\" width=\"8\" height=\"8\" fill=\"none\" stroke=\"#008000\" stroke-width=\"1\"/>",
        sx as f64 - 4.0,
        sy as f64 - 4.0
    );
    // Consecutive segments of the same colour bucket share one polyline.
    let mut i = 1;
    while i < trajectory.len() {
        let bucket = speed_bucket(&trajectory[i]);
        let _ =
            write!(out, "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1\" points=\"", bucket_colour(bucket));
        let p = trajectory[i - 1].pos;
        let _ = write!(out, "{:.2},{:.2}", p[0], p[1]);
        while i < trajectory.len() && speed_bucket(&trajectory[i]) == bucket {
            let p = trajectory[i].pos;
            let _ = write!(out, " {:.2},{:.2}", p[0], p[1]);
            i += 1;
        }
        out.push_str("\"/>\n");
    }
    if let Some(s) = last {
        let _ = writeln!(
            out,
            "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"3\" fill=\"none\" stroke=\"#000080\" stroke-width=\"1\"/>",
            s.pos[0], s.pos[1]
        );
    }
    out.push_str("</svg>\n");
    out
}

const BUCKETS: usize = 12;

fn speed_bucket(s: &PtspState) -> usize {
    ((s.speed() / TERMINAL_SPEED) * (BUCKETS - 1) as f64).round().clamp(0.0, (BUCKETS - 1) as f64) as usize
}

fn bucket_colour(bucket: usize) -> String {
    let t = bucket as f64 / (BUCKETS - 1) as f64;
    let (r, b) = ((40.0 + 215.0 * t) as u8, (255.0 - 215.0 * t) as u8);
    format!("#{r:02x}30{b:02x}")
}
