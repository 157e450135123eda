//! Rebuilds the bundled maps in `maps/` from fixed seeds and hand-drawn walls.
//!
//! `cargo run -p rhea-ptsp --example design_maps` rewrites every `maps/<name>.map`; the output is the
//! same on every machine (ChaCha8 seeds), so the checked-in files can be regenerated and diffed.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rhea_ptsp::generator::{self, GeneratorConfig};
use rhea_ptsp::{BUNDLED_MAPS_DIR, PtspMap, unreachable_waypoints};

/// A wall of `@` pixels: the rectangle `[x0, x1) x [y0, y1)`.
type Wall = (usize, usize, usize, usize);

struct Design {
    name: &'static str,
    width: usize,
    height: usize,
    density: f64,
    walls: Vec<Wall>,
    seed: u64,
}

/// Vertical walls at `xs`, full height, each with `gaps` (top y, size) cut out.
fn vertical_walls(h: usize, xs: &[usize], gaps: &[(usize, usize)]) -> Vec<Wall> {
    let mut out = Vec::new();
    for (k, &x) in xs.iter().enumerate() {
        let (gy, gs) = gaps[k % gaps.len()];
        out.push((x, 0, x + 6, gy));
        out.push((x, gy + gs, x + 6, h));
    }
    out
}

fn designs() -> Vec<Design> {
    let mut list = vec![
        Design { name: "open", width: 200, height: 200, density: 0.0, walls: vec![], seed: 1 },
        Design { name: "scatter", width: 300, height: 300, density: 0.05, walls: vec![], seed: 2 },
        Design { name: "rocks", width: 300, height: 300, density: 0.12, walls: vec![], seed: 3 },
    ];
    list.push(Design {
        name: "gates",
        width: 400,
        height: 300,
        density: 0.03,
        walls: vertical_walls(300, &[100, 200, 300], &[(40, 32), (200, 32), (120, 32)]),
        seed: 4,
    });
    let mut rooms = Vec::new();
    // Walls along x = c and y = c cut the map into 3x3 rooms; each wall has a door into every room.
    let cuts = [0usize, 50, 80, 185, 215, 320, 350, 400];
    for &c in &[133usize, 266] {
        for seg in cuts.chunks(2) {
            rooms.push((c, seg[0], c + 6, seg[1]));
            rooms.push((seg[0], c, seg[1], c + 6));
        }
    }
    list.push(Design { name: "rooms", width: 400, height: 400, density: 0.03, walls: rooms, seed: 5 });
    let mut zig = Vec::new();
    for (k, x) in (80..480).step_by(80).enumerate() {
        if k % 2 == 0 { zig.push((x, 0, x + 6, 240)) } else { zig.push((x, 60, x + 6, 300)) }
    }
    list.push(Design { name: "zigzag", width: 500, height: 300, density: 0.02, walls: zig, seed: 6 });
    let mut pillars = Vec::new();
    for y in (30..300).step_by(45) {
        for x in (30..450).step_by(45) {
            pillars.push((x, y, x + 14, y + 14));
        }
    }
    list.push(Design { name: "pillars", width: 450, height: 300, density: 0.0, walls: pillars, seed: 7 });
    let mut spiral = Vec::new();
    // Concentric square rings, 6 px thick, each opened on a different side.
    for (k, m) in [40usize, 100, 160].into_iter().enumerate() {
        let (a, b) = (m, 400 - m);
        let sides: [Wall; 4] = [(a, a, b, a + 6), (b - 6, a, b, b), (a, b - 6, b, b), (a, a, a + 6, b)];
        for (s, &wall) in sides.iter().enumerate() {
            if s != k % 4 {
                spiral.push(wall);
            } else {
                let (x0, y0, x1, y1) = wall;
                let (mx, my) = ((x0 + x1) / 2, (y0 + y1) / 2);
                if x1 - x0 > y1 - y0 {
                    spiral.push((x0, y0, mx - 18, y1));
                    spiral.push((mx + 18, y0, x1, y1));
                } else {
                    spiral.push((x0, y0, x1, my - 18));
                    spiral.push((x0, my + 18, x1, y1));
                }
            }
        }
    }
    list.push(Design { name: "spiral", width: 400, height: 400, density: 0.0, walls: spiral, seed: 8 });
    list.push(Design { name: "dense", width: 300, height: 300, density: 0.22, walls: vec![], seed: 9 });
    list.push(Design { name: "field", width: 500, height: 500, density: 0.25, walls: vec![], seed: 10 });
    list
}

fn build(d: &Design) -> Result<PtspMap, Box<dyn std::error::Error>> {
    let mut rng = ChaCha8Rng::seed_from_u64(d.seed);
    let mut map = PtspMap::blank(d.width, d.height)?;
    generator::draw_border(&mut map);
    for &(x0, y0, x1, y1) in &d.walls {
        map.fill_rect(x0, y0, x1, y1, b'@');
    }
    let config = GeneratorConfig::new(d.width, d.height, d.density, 10);
    generator::scatter_obstacles(&mut map, &config, &mut rng)?;
    let map = generator::populate(map, &config, &mut rng)?;
    let bad = unreachable_waypoints(&map);
    if !bad.is_empty() {
        return Err(format!("{}: unreachable waypoints {bad:?}", d.name).into());
    }
    Ok(map)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    for d in designs() {
        let map = build(&d)?;
        let path = format!("{BUNDLED_MAPS_DIR}/{}.map", d.name);
        std::fs::write(&path, map.to_text())?;
        println!("{path}: {}x{}, density {:.3}", map.width(), map.height(), map.obstacle_density());
    }
    Ok(())
}
