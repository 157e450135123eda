//! Shortest-path distance fields around obstacles, one per waypoint, for route planning and heuristics.
//!
//! A pixel is *clear* when a ship centred on it touches nothing with any of its 16 contact points
//! ([`Physics::is_clear`]). Each field is a Dijkstra over the clear pixels, 8-connected without cutting
//! corners, with steps of 1 and 7/5 (an integer stand-in for the square root of 2), started from the
//! waypoint's pixel and the clear pixels that would collect it. Pixels that are free but not clear (a ship
//! sliding along a wall can be there) then get the distance of their nearest reached neighbour plus the
//! step, by repeated chamfer sweeps. Obstacles and pixels cut off from the waypoint stay unreachable.
//!
//! Distances are kept as integers in fifths of a pixel; [`DistanceField::at`] gives pixels.

use crate::physics::{Physics, WAYPOINT_PICKUP, java_round};

/// An unreachable pixel.
const UNREACHED: u32 = u32::MAX;
/// An orthogonal step, in fifths of a pixel.
const ORTHO: u32 = 5;
/// A diagonal step, in fifths of a pixel.
const DIAG: u32 = 7;
/// Circular buckets of Dial's algorithm: every pending distance lies within `BUCKETS` of the one being
/// expanded (sources are at most `5 * 7` away from the waypoint, steps at most `DIAG`).
const BUCKETS: u32 = 64;
/// Fifths of a pixel per pixel.
const SCALE: f64 = 5.0;

/// The path distance from every pixel to one waypoint.
#[derive(Clone, Debug)]
pub struct DistanceField {
    width: usize,
    height: usize,
    dist: Vec<u32>,
}

/// Which pixels a ship can occupy: clear ones, free ones and obstacles.
#[derive(Clone, Debug)]
pub struct Clearance {
    width: usize,
    height: usize,
    /// 2 clear, 1 free but touching, 0 obstacle.
    class: Vec<u8>,
    /// The indices of the free but touching pixels, ascending.
    touching: Vec<usize>,
}

impl Clearance {
    /// The clearance of every pixel under `physics`, with `is_free(x, y)` telling obstacles apart.
    pub fn new(physics: &Physics, is_free: impl Fn(usize, usize) -> bool) -> Clearance {
        let (w, h) = (physics.width(), physics.height());
        let mut class = vec![0u8; w * h];
        for y in 0..h {
            for x in 0..w {
                class[y * w + x] = if !is_free(x, y) {
                    0
                } else if physics.is_clear(x as f64, y as f64) {
                    2
                } else {
                    1
                };
            }
        }
        let touching = (0..w * h).filter(|&i| class[i] == 1).collect();
        Clearance { width: w, height: h, class, touching }
    }

    /// Whether a ship centred on pixel `(x, y)` touches nothing.
    pub fn is_clear(&self, x: usize, y: usize) -> bool {
        x < self.width && y < self.height && self.class[y * self.width + x] == 2
    }

    /// Whether pixel `(x, y)` is not an obstacle.
    pub fn is_free(&self, x: usize, y: usize) -> bool {
        x < self.width && y < self.height && self.class[y * self.width + x] != 0
    }

    /// The clear pixels reachable from `(x, y)` by 4-connected steps between clear pixels, as a mask.
    ///
    /// Moving one pixel at a time between clear pixels never touches a wall, so any clear pixel in the
    /// mask can be reached by a (slow enough) ship. An empty mask when `(x, y)` is not clear.
    pub fn flood_from(&self, x: usize, y: usize) -> Vec<bool> {
        let (w, h) = (self.width, self.height);
        let mut seen = vec![false; w * h];
        if !self.is_clear(x, y) {
            return seen;
        }
        let mut stack = vec![y * w + x];
        seen[y * w + x] = true;
        while let Some(i) = stack.pop() {
            let (cx, cy) = (i % w, i / w);
            let mut visit = |nx: usize, ny: usize| {
                let j = ny * w + nx;
                if !seen[j] && self.class[j] == 2 {
                    seen[j] = true;
                    stack.push(j);
                }
            };
            if cx > 0 {
                visit(cx - 1, cy);
            }
            if cx + 1 < w {
                visit(cx + 1, cy);
            }
            if cy > 0 {
                visit(cx, cy - 1);
            }
            if cy + 1 < h {
                visit(cx, cy + 1);
            }
        }
        seen
    }
}

impl DistanceField {
    /// The field to the waypoint at pixel `(wx, wy)`.
    pub fn new(clearance: &Clearance, wx: usize, wy: usize) -> DistanceField {
        let (w, h) = (clearance.width, clearance.height);
        let mut dist = vec![UNREACHED; w * h];
        let mut buckets: Vec<Vec<usize>> = vec![Vec::new(); BUCKETS as usize];
        let mut pending = 0usize;
        let mut seed = |dist: &mut Vec<u32>, i: usize, d: u32, buckets: &mut Vec<Vec<usize>>| {
            if d < dist[i] {
                dist[i] = d;
                buckets[(d % BUCKETS) as usize].push(i);
                pending += 1;
            }
        };
        // Sources: the waypoint itself, and every clear pixel close enough to collect it.
        let reach = WAYPOINT_PICKUP.ceil() as usize;
        if clearance.is_free(wx, wy) {
            seed(&mut dist, wy * w + wx, 0, &mut buckets);
        }
        for y in wy.saturating_sub(reach)..(wy + reach + 1).min(h) {
            for x in wx.saturating_sub(reach)..(wx + reach + 1).min(w) {
                let (dx, dy) = (x as f64 - wx as f64, y as f64 - wy as f64);
                let d = (dx * dx + dy * dy).sqrt();
                if d < WAYPOINT_PICKUP && clearance.is_clear(x, y) {
                    seed(&mut dist, y * w + x, java_round(d * SCALE) as u32, &mut buckets);
                }
            }
        }
        // Dial's algorithm over circular buckets.
        let mut current = 0u32;
        while pending > 0 {
            let b = (current % BUCKETS) as usize;
            while let Some(i) = buckets[b].pop() {
                pending -= 1;
                if dist[i] != current {
                    continue;
                }
                let (x, y) = (i % w, i / w);
                for (dx, dy, cost) in STEPS {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                        continue;
                    }
                    let (nx, ny) = (nx as usize, ny as usize);
                    if !clearance.is_clear(nx, ny) {
                        continue;
                    }
                    if dx != 0 && dy != 0 && !(clearance.is_clear(nx, y) && clearance.is_clear(x, ny)) {
                        continue;
                    }
                    let j = ny * w + nx;
                    let nd = current + cost;
                    if nd < dist[j] {
                        dist[j] = nd;
                        buckets[(nd % BUCKETS) as usize].push(j);
                        pending += 1;
                    }
                }
            }
            current += 1;
        }
        let mut field = DistanceField { width: w, height: h, dist };
        field.extend_into_touching(clearance);
        field
    }

    /// Forward and backward chamfer sweeps that give free, non-clear pixels a distance, until stable.
    fn extend_into_touching(&mut self, clearance: &Clearance) {
        let (w, h) = (self.width, self.height);
        if clearance.touching.is_empty() {
            return;
        }
        for _ in 0..64 {
            let mut changed = false;
            for pass in 0..2 {
                let n = clearance.touching.len();
                for k in 0..n {
                    let i = clearance.touching[if pass == 0 { k } else { n - 1 - k }];
                    let (x, y) = (i % w, i / w);
                    let mut best = self.dist[i];
                    for (dx, dy, cost) in STEPS {
                        let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                        if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                            continue;
                        }
                        let d = self.dist[ny as usize * w + nx as usize];
                        if d != UNREACHED && d + cost < best {
                            best = d + cost;
                        }
                    }
                    if best < self.dist[i] {
                        self.dist[i] = best;
                        changed = true;
                    }
                }
            }
            if !changed {
                break;
            }
        }
    }

    /// The path distance in pixels from the pixel nearest `(x, y)` (clamped into the map), or `None`
    /// when that pixel cannot reach the waypoint.
    #[inline]
    pub fn at(&self, x: f64, y: f64) -> Option<f64> {
        let cx = java_round(x).clamp(0, self.width as i64 - 1) as usize;
        let cy = java_round(y).clamp(0, self.height as i64 - 1) as usize;
        let d = self.dist[cy * self.width + cx];
        (d != UNREACHED).then(|| d as f64 / SCALE)
    }

    /// The largest finite distance in the field, in pixels (0 when nothing is reachable).
    pub fn max_finite(&self) -> f64 {
        self.dist.iter().filter(|&&d| d != UNREACHED).max().map_or(0.0, |&d| d as f64 / SCALE)
    }
}

const STEPS: [(i64, i64, u32); 8] = [
    (1, 0, ORTHO),
    (-1, 0, ORTHO),
    (0, 1, ORTHO),
    (0, -1, ORTHO),
    (1, 1, DIAG),
    (1, -1, DIAG),
    (-1, 1, DIAG),
    (-1, -1, DIAG),
];
