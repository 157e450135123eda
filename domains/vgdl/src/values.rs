//! Parameter values as GVGAI's reflection parser reads them: booleans, integers, reals, directions and colours.

use crate::ast::Param;
use crate::error::VgdlError;

/// A direction or orientation vector, in GVGAI's double-precision `Direction` form.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Dir {
    /// Horizontal component (+1 right).
    pub x: f64,
    /// Vertical component (+1 down).
    pub y: f64,
}

/// A base direction or none, in one byte: what a sprite keeps of a move in [`Sprite::prev`]
/// (RandomNPC's last random move, WizardAvatar's facing), which is only ever one of these. A sprite is
/// copied with every state, so its fields are kept small.
///
/// [`Sprite::prev`]: crate::Sprite::prev
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Step {
    /// No move yet.
    #[default]
    None,
    /// [`Dir::UP`].
    Up,
    /// [`Dir::LEFT`].
    Left,
    /// [`Dir::DOWN`].
    Down,
    /// [`Dir::RIGHT`].
    Right,
}

impl Step {
    /// [`Dir::BASE`], in its order.
    pub const BASE: [Step; 4] = [Step::Up, Step::Left, Step::Down, Step::Right];

    /// The direction vector.
    pub fn dir(self) -> Dir {
        match self {
            Step::None => Dir::NONE,
            Step::Up => Dir::UP,
            Step::Left => Dir::LEFT,
            Step::Down => Dir::DOWN,
            Step::Right => Dir::RIGHT,
        }
    }
}

impl Dir {
    /// No direction (GVGAI `DNONE`).
    pub const NONE: Dir = Dir { x: 0.0, y: 0.0 };
    /// Up (GVGAI `DUP`).
    pub const UP: Dir = Dir { x: 0.0, y: -1.0 };
    /// Down (GVGAI `DDOWN`).
    pub const DOWN: Dir = Dir { x: 0.0, y: 1.0 };
    /// Left (GVGAI `DLEFT`).
    pub const LEFT: Dir = Dir { x: -1.0, y: 0.0 };
    /// Right (GVGAI `DRIGHT`).
    pub const RIGHT: Dir = Dir { x: 1.0, y: 0.0 };
    /// GVGAI's `DBASEDIRS`, the order random moves are drawn from.
    pub const BASE: [Dir; 4] = [Dir::UP, Dir::LEFT, Dir::DOWN, Dir::RIGHT];

    /// Whether this is the zero vector.
    pub fn is_none(self) -> bool {
        self.x == 0.0 && self.y == 0.0
    }

    /// The unit vector in this direction, or zero for the zero vector (GVGAI `Vector2d.normalise`).
    pub fn normalised(self) -> Dir {
        let mag = (self.x * self.x + self.y * self.y).sqrt();
        if mag == 0.0 { Dir::NONE } else { Dir { x: self.x / mag, y: self.y / mag } }
    }

    /// GVGAI's name for a unit direction (`UP`, `DOWN`, `LEFT`, `RIGHT`, `NONE`), if it is one.
    pub fn name(self) -> Option<&'static str> {
        if self == Dir::NONE {
            Some("NONE")
        } else if self == Dir::UP {
            Some("UP")
        } else if self == Dir::DOWN {
            Some("DOWN")
        } else if self == Dir::LEFT {
            Some("LEFT")
        } else if self == Dir::RIGHT {
            Some("RIGHT")
        } else {
            None
        }
    }
}

/// GVGAI's named colours (`ontology/Types.java`) plus the `java.awt.Color` names its games use.
pub const COLORS: &[(&str, [u8; 3])] = &[
    ("GREEN", [0, 200, 0]),
    ("BLUE", [0, 0, 200]),
    ("RED", [200, 0, 0]),
    ("GRAY", [90, 90, 90]),
    ("WHITE", [250, 250, 250]),
    ("BROWN", [140, 120, 100]),
    ("BLACK", [0, 0, 0]),
    ("ORANGE", [250, 160, 0]),
    ("YELLOW", [250, 250, 0]),
    ("PINK", [250, 200, 200]),
    ("GOLD", [250, 212, 0]),
    ("LIGHTRED", [250, 50, 50]),
    ("LIGHTORANGE", [250, 200, 100]),
    ("LIGHTBLUE", [50, 100, 250]),
    ("LIGHTGREEN", [50, 250, 50]),
    ("DARKGREEN", [35, 117, 29]),
    ("LIGHTYELLOW", [255, 250, 128]),
    ("LIGHTGRAY", [238, 238, 238]),
    ("DARKGRAY", [30, 30, 30]),
    ("DARKBLUE", [20, 20, 100]),
];

/// The RGB value of a GVGAI colour name.
pub fn color_by_name(name: &str) -> Option<[u8; 3]> {
    COLORS.iter().find(|(n, _)| *n == name).map(|(_, c)| *c)
}

/// The largest block size (`square_size`) in pixels. With levels of at most
/// [`crate::level::MAX_LEVEL_SIDE`] cells a side, every pixel coordinate of the level fits in a few
/// million, far from `i32`'s range.
pub const MAX_BLOCK_SIZE: i32 = 1000;

/// The largest magnitude of a `speed`, in cells per tick (GVGAI's games use at most 1).
pub const MAX_SPEED: f64 = 100.0;

/// The largest magnitude of every other integer parameter: cooldowns, limits, resource amounts and
/// values, health points, time to live, totals, costs, score changes, timers.
pub const MAX_INT_PARAM: i32 = 1_000_000;

/// The largest magnitude of every other real parameter (`maxDistance`, `offset`, ...).
pub const MAX_REAL_PARAM: f64 = 1_000_000.0;

/// The most times one interaction line may repeat its effect (`repeat`).
pub const MAX_REPEAT: i32 = 1000;

/// The range an integer parameter named `key` must lie in.
pub fn int_range(key: &str) -> (i32, i32) {
    match key {
        "square_size" => (1, MAX_BLOCK_SIZE),
        "repeat" => (0, MAX_REPEAT),
        _ => (-MAX_INT_PARAM, MAX_INT_PARAM),
    }
}

/// The range a real parameter named `key` must lie in.
pub fn real_range(key: &str) -> (f64, f64) {
    match key {
        "speed" => (-MAX_SPEED, MAX_SPEED),
        "prob" | "spreadprob" => (0.0, 1.0),
        // A fraction of the sprite's size past the edge it wraps to.
        "offset" => (0.0, 1.0),
        _ => (-MAX_REAL_PARAM, MAX_REAL_PARAM),
    }
}

/// Reads typed values out of `k=v` parameters, locating every error at the parameter.
pub(crate) struct ValueReader<'a> {
    pub file: &'a str,
}

impl ValueReader<'_> {
    pub fn err(&self, p: &Param, msg: impl Into<String>) -> VgdlError {
        VgdlError::new(self.file, p.pos.line, p.pos.column, msg)
    }

    /// A boolean, as Java's `Boolean.parseBoolean` after GVGAI's `true`/`false` check.
    pub fn bool(&self, p: &Param) -> Result<bool, VgdlError> {
        if p.value.eq_ignore_ascii_case("true") {
            Ok(true)
        } else if p.value.eq_ignore_ascii_case("false") {
            Ok(false)
        } else {
            Err(self.err(p, format!("parameter `{}` expects True or False, found `{}`", p.key, p.value)))
        }
    }

    /// An integer, as Java's `Integer.parseInt`, within [`int_range`] of its key.
    pub fn int(&self, p: &Param) -> Result<i32, VgdlError> {
        self.int_text(p, &p.value)
    }

    /// `text` (the parameter's value, or a part of it) as an integer within [`int_range`] of `p`'s key.
    pub fn int_text(&self, p: &Param, text: &str) -> Result<i32, VgdlError> {
        let v = text
            .strip_prefix('+')
            .unwrap_or(text)
            .parse::<i64>()
            .map_err(|_| self.err(p, format!("parameter `{}` expects an integer, found `{}`", p.key, p.value)))?;
        let (lo, hi) = int_range(&p.key);
        if v < i64::from(lo) || v > i64::from(hi) {
            return Err(self.err(p, format!("parameter `{}` is {v}, outside its range {lo} to {hi}", p.key)));
        }
        Ok(v as i32)
    }

    /// A real number (an integer is accepted, as Java widens it), within [`real_range`] of its key.
    pub fn real(&self, p: &Param) -> Result<f64, VgdlError> {
        let v = p.value.trim_end_matches(['d', 'D', 'f', 'F']);
        let x = match v.parse::<f64>() {
            Ok(x) if x.is_finite() => x,
            _ => return Err(self.err(p, format!("parameter `{}` expects a number, found `{}`", p.key, p.value))),
        };
        let (lo, hi) = real_range(&p.key);
        if !(lo..=hi).contains(&x) {
            return Err(self.err(p, format!("parameter `{}` is {x}, outside its range {lo} to {hi}", p.key)));
        }
        Ok(x)
    }

    /// A direction constant (`UP`, `DOWN`, `LEFT`, `RIGHT`, `NONE`, or GVGAI's `DUP`... spellings).
    pub fn dir(&self, p: &Param) -> Result<Dir, VgdlError> {
        let v = p.value.strip_prefix('D').filter(|_| p.value.len() > 2 && p.value != "DOWN").unwrap_or(&p.value);
        match v {
            "UP" => Ok(Dir::UP),
            "DOWN" => Ok(Dir::DOWN),
            "LEFT" => Ok(Dir::LEFT),
            "RIGHT" => Ok(Dir::RIGHT),
            "NONE" => Ok(Dir::NONE),
            _ => Err(self.err(
                p,
                format!("parameter `{}` expects a direction (UP, DOWN, LEFT, RIGHT, NONE), found `{}`", p.key, p.value),
            )),
        }
    }
}
