//! Prints a fixed flight tick by tick (`tick x y vx vy waypoints steps_left time over`), for comparing
//! with other implementations of the competition's physics.
//!
//! `cargo run --release -p rhea-ptsp --example trace -- MAP TICKS [SEED]`

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let game = rhea_ptsp::bundled_game(args.first().map_or("rocks", String::as_str))?;
    let n: u32 = args.get(1).map_or(Ok(3000), |s| s.parse())?;
    // A negative seed flies the fixed pattern; others a pattern of 20-tick blocks drawn from the seed.
    let seed: i64 = args.get(2).map_or(Ok(-1), |s| s.parse())?;
    let action = |k: u32| -> u32 {
        let b = (k / 20) as i64;
        if seed < 0 {
            return [3, 3, 5, 3, 4, 0, 3, 2][(k / 25 % 8) as usize];
        }
        let a = ((b * b * 31 + b * 17 + seed) % 6) as u32;
        if a < 3 && b % 3 == 0 { a + 3 } else { a }
    };
    let mut s = game.physics().initial_state();
    for k in 0..n {
        if s.over {
            break;
        }
        game.step(&mut s, action(k));
        println!(
            "{k} {:?} {:?} {:?} {:?} {} {} {} {}",
            s.pos[0],
            s.pos[1],
            s.vel[0],
            s.vel[1],
            s.waypoints_collected(),
            s.steps_left,
            s.time,
            s.over
        );
    }
    Ok(())
}
