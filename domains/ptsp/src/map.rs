//! PTSP maps: the movingai-style text format the 2012 competition used, parsed from a string.
//!
//! ```text
//! type octile
//! height 4
//! width 6
//! map
//! EEEEEE
//! E.S..E
//! E..C.E
//! EEEEEE
//! ```
//!
//! The four header lines come first (`type`, `height`, `width` in any order, each once, then `map`),
//! followed by exactly `height` lines of exactly `width` characters. One character is one pixel:
//! `.` free, `S` the start (exactly one), `C` a waypoint (1 to [`MAX_WAYPOINTS`]), and `@`, `T`, `E`
//! obstacles (the competition draws `E` as the map's edge; all three collide alike). Column `x` of line
//! `y` is the pixel at `(x, y)`, with `y` pointing down. Blank lines after the last row are allowed;
//! `\r\n` line ends are accepted. Waypoints are listed in reading order (line by line, left to right),
//! which is the order the competition numbers them in.

use crate::error::PtspError;

/// The largest width or height a map may have (bounds memory: each waypoint's distance field takes
/// 4 bytes per pixel).
pub const MAX_SIDE: usize = 4096;

/// The most waypoints a map may hold (the state keeps the collected set in a `u64`).
pub const MAX_WAYPOINTS: usize = 64;

/// A map: obstacle pixels, the start and the waypoints.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PtspMap {
    width: usize,
    height: usize,
    /// One byte per pixel, row-major: `b'.'` for free, else the obstacle's character.
    cells: Vec<u8>,
    start: (usize, usize),
    waypoints: Vec<(usize, usize)>,
}

/// Whether map character `c` is an obstacle (`@`, `T`, `E`).
pub fn is_obstacle_char(c: u8) -> bool {
    matches!(c, b'@' | b'T' | b'E')
}

impl PtspMap {
    /// An obstacle-free map of `width` x `height` pixels with the start in the middle and no waypoint
    /// (a canvas for the generator and for hand-made maps).
    pub fn blank(width: usize, height: usize) -> Result<PtspMap, PtspError> {
        check_size(width, height)?;
        Ok(PtspMap {
            width,
            height,
            cells: vec![b'.'; width * height],
            start: (width / 2, height / 2),
            waypoints: vec![],
        })
    }

    /// Parses a map from `text`; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<PtspMap, PtspError> {
        let mut lines = text.split('\n').map(|l| l.strip_suffix('\r').unwrap_or(l)).enumerate();
        let (mut height, mut width, mut kind) = (None, None, None);
        let total_lines = text.split('\n').count();
        loop {
            let Some((i, line)) = lines.next() else {
                return Err(PtspError::parse(file, total_lines, 1, "expected a `map` line after the header"));
            };
            let ln = i + 1;
            let mut words = line.split_whitespace();
            let Some(key) = words.next() else {
                let what = if ln == total_lines {
                    "a `map` line after the header"
                } else {
                    "`type`, `height`, `width` or `map`"
                };
                return Err(PtspError::parse(file, ln, 1, format!("expected {what}")));
            };
            let value = words.next();
            // The key is the line's first word, so the value is the first match after it.
            let key_end = line.find(key).map_or(0, |o| o + key.len());
            let value_col = value.and_then(|v| line[key_end..].find(v)).map_or(1, |o| key_end + o + 1);
            if let Some(extra) = words.next() {
                let col = line.rfind(extra).map_or(1, |o| o + 1);
                return Err(PtspError::parse(file, ln, col, format!("expected the end of the line, found `{extra}`")));
            }
            match key {
                "map" => {
                    if value.is_some() {
                        return Err(PtspError::parse(file, ln, value_col, "expected nothing after `map`"));
                    }
                    break;
                }
                "type" | "height" | "width" => {
                    let slot_taken = match key {
                        "type" => kind.is_some(),
                        "height" => height.is_some(),
                        _ => width.is_some(),
                    };
                    if slot_taken {
                        return Err(PtspError::parse(file, ln, 1, format!("`{key}` is given twice")));
                    }
                    let Some(v) = value else {
                        let what = if key == "type" { "a map type (`octile`)" } else { "a number" };
                        return Err(PtspError::parse(
                            file,
                            ln,
                            line.len() + 1,
                            format!("expected {what} after `{key}`"),
                        ));
                    };
                    if key == "type" {
                        kind = Some(v.to_string());
                        continue;
                    }
                    let n: usize = v.parse().ok().filter(|n| (1..=MAX_SIDE).contains(n)).ok_or_else(|| {
                        PtspError::parse(
                            file,
                            ln,
                            value_col,
                            format!("expected a {key} between 1 and {MAX_SIDE}, found `{v}`"),
                        )
                    })?;
                    if key == "height" {
                        height = Some(n);
                    } else {
                        width = Some(n);
                    }
                }
                other => {
                    return Err(PtspError::parse(
                        file,
                        ln,
                        1,
                        format!("expected `type`, `height`, `width` or `map`, found `{other}`"),
                    ));
                }
            }
        }
        let missing = [("type", kind.is_none()), ("height", height.is_none()), ("width", width.is_none())];
        if let Some((key, _)) = missing.iter().find(|(_, m)| *m) {
            let ln = text.split('\n').position(|l| l.trim_end() == "map").map_or(1, |p| p + 1);
            return Err(PtspError::parse(file, ln, 1, format!("expected a `{key}` line before `map`")));
        }
        let (w, h) = (width.unwrap_or(1), height.unwrap_or(1));
        let mut cells = Vec::with_capacity(w * h);
        let mut start = None;
        let mut waypoints = Vec::new();
        let mut last_line = 0;
        for y in 0..h {
            let Some((i, line)) = lines.next() else {
                return Err(PtspError::parse(file, last_line + 2, 1, format!("expected {h} map rows, found {y}")));
            };
            last_line = i;
            let ln = i + 1;
            if line.is_empty() {
                return Err(PtspError::parse(file, ln, 1, format!("expected {h} map rows, found {y}")));
            }
            let mut x = 0;
            for (col, ch) in line.chars().enumerate() {
                if x == w {
                    return Err(PtspError::parse(
                        file,
                        ln,
                        col + 1,
                        format!("expected the row to end after {w} columns"),
                    ));
                }
                let c = match ch {
                    '.' => b'.',
                    '@' | 'T' | 'E' => ch as u8,
                    'S' => {
                        if start.is_some() {
                            return Err(PtspError::parse(file, ln, col + 1, "expected one start `S`, found a second"));
                        }
                        start = Some((x, y));
                        b'.'
                    }
                    'C' => {
                        if waypoints.len() == MAX_WAYPOINTS {
                            return Err(PtspError::parse(
                                file,
                                ln,
                                col + 1,
                                format!("expected at most {MAX_WAYPOINTS} waypoints `C`"),
                            ));
                        }
                        waypoints.push((x, y));
                        b'.'
                    }
                    other => {
                        return Err(PtspError::parse(
                            file,
                            ln,
                            col + 1,
                            format!("expected one of `. S C @ T E`, found {other:?}"),
                        ));
                    }
                };
                cells.push(c);
                x += 1;
            }
            if x < w {
                return Err(PtspError::parse(
                    file,
                    ln,
                    line.chars().count() + 1,
                    format!("expected {w} columns, found {x}"),
                ));
            }
        }
        for (i, line) in lines {
            if !line.trim().is_empty() {
                return Err(PtspError::parse(file, i + 1, 1, format!("expected the end of the map after {h} rows")));
            }
        }
        let Some(start) = start else {
            return Err(PtspError::parse(file, last_line + 1, 1, "expected a start `S` in the map"));
        };
        if waypoints.is_empty() {
            return Err(PtspError::parse(file, last_line + 1, 1, "expected at least one waypoint `C` in the map"));
        }
        Ok(PtspMap { width: w, height: h, cells, start, waypoints })
    }

    /// The map in its text format (`parse(to_text())` gives the map back).
    pub fn to_text(&self) -> String {
        let mut out = String::with_capacity((self.width + 1) * self.height + 64);
        out.push_str(&format!("type octile\nheight {}\nwidth {}\nmap\n", self.height, self.width));
        let mut row: Vec<u8> = Vec::with_capacity(self.width);
        for y in 0..self.height {
            row.clear();
            row.extend_from_slice(&self.cells[y * self.width..(y + 1) * self.width]);
            for &(wx, wy) in &self.waypoints {
                if wy == y {
                    row[wx] = b'C';
                }
            }
            if self.start.1 == y {
                row[self.start.0] = b'S';
            }
            out.extend(row.iter().map(|&b| b as char));
            out.push('\n');
        }
        out
    }

    /// Width in pixels.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The start pixel `(x, y)`.
    pub fn start(&self) -> (usize, usize) {
        self.start
    }

    /// The waypoint pixels, in the map's order.
    pub fn waypoints(&self) -> &[(usize, usize)] {
        &self.waypoints
    }

    /// The character at `(x, y)`: `b'.'` for free, else the obstacle's; `None` outside the map.
    pub fn cell(&self, x: usize, y: usize) -> Option<u8> {
        if x < self.width && y < self.height { Some(self.cells[y * self.width + x]) } else { None }
    }

    /// Whether `(x, y)` is an obstacle; pixels outside the map count as obstacles.
    pub fn is_obstacle(&self, x: i64, y: i64) -> bool {
        if x < 0 || y < 0 {
            return true;
        }
        self.cell(x as usize, y as usize).is_none_or(is_obstacle_char)
    }

    /// Sets pixel `(x, y)` to `c` (`.`, `@`, `T` or `E`); pixels outside the map are ignored, other
    /// characters leave the pixel unchanged.
    pub fn set(&mut self, x: usize, y: usize, c: u8) {
        if x < self.width && y < self.height && (c == b'.' || is_obstacle_char(c)) {
            self.cells[y * self.width + x] = c;
        }
    }

    /// Sets every pixel of the rectangle `[x0, x1) x [y0, y1)` (clipped to the map) to `c`.
    pub fn fill_rect(&mut self, x0: usize, y0: usize, x1: usize, y1: usize, c: u8) {
        for y in y0..y1.min(self.height) {
            for x in x0..x1.min(self.width) {
                self.set(x, y, c);
            }
        }
    }

    /// Moves the start to `(x, y)` (clamped into the map).
    pub fn set_start(&mut self, x: usize, y: usize) {
        self.start = (x.min(self.width - 1), y.min(self.height - 1));
    }

    /// Adds a waypoint at `(x, y)` (clamped into the map); fails beyond [`MAX_WAYPOINTS`].
    pub fn add_waypoint(&mut self, x: usize, y: usize) -> Result<(), PtspError> {
        if self.waypoints.len() >= MAX_WAYPOINTS {
            return Err(PtspError::Invalid(format!("a map holds at most {MAX_WAYPOINTS} waypoints")));
        }
        self.waypoints.push((x.min(self.width - 1), y.min(self.height - 1)));
        Ok(())
    }

    /// Removes every waypoint.
    pub fn clear_waypoints(&mut self) {
        self.waypoints.clear();
    }

    /// The fraction of pixels that are obstacles.
    pub fn obstacle_density(&self) -> f64 {
        self.cells.iter().filter(|&&c| is_obstacle_char(c)).count() as f64 / self.cells.len() as f64
    }
}

fn check_size(width: usize, height: usize) -> Result<(), PtspError> {
    if !(1..=MAX_SIDE).contains(&width) || !(1..=MAX_SIDE).contains(&height) {
        return Err(PtspError::Invalid(format!("map size {width}x{height} is outside 1x1 to {MAX_SIDE}x{MAX_SIDE}")));
    }
    Ok(())
}
