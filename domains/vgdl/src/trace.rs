//! The per-tick JSON trace in the layout of GVGAI's reference recordings (`recordings/FORMAT.md`).
//!
//! Written by hand, key by key, so that it matches the Java recorder byte for byte.

use std::fmt::Write;

use crate::game::{VgdlGame, actions};
use crate::state::{State, Winner};

/// Produces trace lines; remembers what it last wrote, because `avt` and `n` appear only when they change.
#[derive(Clone, Debug, Default)]
pub struct Tracer {
    started: bool,
    prev_avt: Option<Option<u16>>,
    prev_counts: Vec<i32>,
    counts: Vec<i32>,
}

impl Tracer {
    /// A tracer whose next line is a first line.
    pub fn new() -> Tracer {
        Tracer::default()
    }

    /// The trace line for `state` (no trailing newline). Call it once for the initial state, then once per tick.
    pub fn line(&mut self, game: &VgdlGame, state: &State) -> String {
        let mut out = String::with_capacity(256);
        let def = game.def();
        let _ = write!(out, "{{\"t\":{}", state.game_tick());
        match game.last_action(state) {
            Some(a) if self.started => {
                let _ = write!(out, ",\"a\":\"{}\"", actions::NAMES[a as usize]);
            }
            _ => out.push_str(",\"a\":null"),
        }
        out.push_str(",\"score\":");
        push_number(&mut out, state.score());
        let _ = write!(out, ",\"over\":{}", state.is_ended());
        let winner = match state.winner() {
            Winner::None => "NO_WINNER",
            Winner::Wins => "WINS",
            Winner::Loses => "LOSES",
        };
        let _ = write!(out, ",\"winner\":\"{winner}\"");
        let avatar = state.avatar();
        match avatar {
            Some(a) => {
                let _ = write!(out, ",\"ax\":{},\"ay\":{},\"ori\":", a.x, a.y);
                match a.ori.name() {
                    Some(n) => {
                        let _ = write!(out, "\"{n}\"");
                    }
                    None => {
                        out.push('[');
                        push_number(&mut out, a.ori.x);
                        out.push(',');
                        push_number(&mut out, a.ori.y);
                        out.push(']');
                    }
                }
                let _ = write!(out, ",\"hp\":{},\"res\":{{", a.hp);
                let mut first = true;
                for (t, amount) in game.avatar_resources(state) {
                    if !first {
                        out.push(',');
                    }
                    first = false;
                    let _ = write!(out, "\"{}\":{amount}", def.types[t as usize].name);
                }
                out.push('}');
            }
            None => out.push_str(",\"ax\":null,\"ay\":null,\"ori\":null,\"hp\":null,\"res\":null"),
        }
        let avt = avatar.map(|a| a.ty);
        if !self.started || self.prev_avt != Some(avt) {
            match avt {
                Some(t) => {
                    let _ = write!(out, ",\"avt\":\"{}\"", def.types[t as usize].name);
                }
                None => out.push_str(",\"avt\":null"),
            }
        }
        self.prev_avt = Some(avt);
        if !self.started {
            out.push_str(",\"w\":0");
        }
        self.counts.clear();
        for &t in &def.leaf_order {
            let n = game.count_own(state, t);
            self.counts.push(n as i32);
        }
        if !self.started || self.counts != self.prev_counts {
            out.push_str(",\"n\":{");
            for (k, &t) in def.leaf_order.iter().enumerate() {
                if k > 0 {
                    out.push(',');
                }
                let _ = write!(out, "\"{}\":{}", def.types[t as usize].name, self.counts[k]);
            }
            out.push('}');
            std::mem::swap(&mut self.prev_counts, &mut self.counts);
        }
        out.push('}');
        self.started = true;
        out
    }
}

/// A double as the recorder writes it: integral values without `.0`.
fn push_number(out: &mut String, v: f64) {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        let _ = write!(out, "{}", v as i64);
    } else {
        let _ = write!(out, "{v}");
    }
}
