//! Integration tests of the PTSP domain, one module per area.

mod agents;
mod game;
mod maps;
mod physics;

use rhea_ptsp::{PtspGame, PtspMap};

/// A `w` x `h` map built by `draw` on a blank canvas, with the start and waypoints given.
pub fn canvas(
    w: usize,
    h: usize,
    start: (usize, usize),
    waypoints: &[(usize, usize)],
    draw: impl Fn(&mut PtspMap),
) -> PtspGame {
    let mut map = PtspMap::blank(w, h).unwrap();
    draw(&mut map);
    map.set_start(start.0, start.1);
    for &(x, y) in waypoints {
        map.add_waypoint(x, y).unwrap();
    }
    PtspGame::new(map, "canvas").unwrap()
}
