//! The ship's physics against hand-computed trajectories.

use rhea_ptsp::PtspState;
use rhea_ptsp::physics::{FRICTION, TERMINAL_SPEED, THRUST, steps_per_waypoint};

use crate::canvas;

/// A ship already flying (clock started) at `pos` with velocity `vel` and heading `dir`.
fn flying(game: &rhea_ptsp::PtspGame, pos: [f64; 2], vel: [f64; 2], dir: [f64; 2]) -> PtspState {
    PtspState { pos, vel, dir, started: true, ..game.physics().initial_state() }
}

#[test]
fn straight_thrust_follows_the_closed_form_towards_terminal_speed() {
    let game = canvas(40, 1000, (20, 990), &[(20, 5)], |_| {});
    let mut s = game.physics().initial_state();
    game.step(&mut s, 3);
    assert_eq!(s.vel, [0.0, -0.025 * 0.99]);
    assert_eq!(s.pos, [20.0, 990.0 - 0.025 * 0.99]);
    game.step(&mut s, 3);
    assert!((s.vel[1] + (0.025 * 0.99 + 0.025) * 0.99).abs() < 1e-15);
    let mut expected_y = s.pos[1];
    for n in 3..=400u32 {
        game.step(&mut s, 3);
        // v_n = K * L * (1 - L^n) / (1 - L), straight up.
        let v = THRUST * FRICTION * (1.0 - FRICTION.powi(n as i32)) / (1.0 - FRICTION);
        expected_y -= v;
        assert!((s.vel[1] + v).abs() < 1e-12, "tick {n}: {} vs {}", s.vel[1], -v);
        assert_eq!(s.vel[0], 0.0);
        assert!((s.pos[1] - expected_y).abs() < 1e-9);
    }
    assert_eq!(s.collisions, 0);
    assert!((TERMINAL_SPEED - 2.475).abs() < 1e-12);
    assert!(s.speed() > 0.98 * TERMINAL_SPEED && s.speed() < TERMINAL_SPEED, "{}", s.speed());
    assert_eq!(s.time, 400);
}

#[test]
fn turning_rotates_the_heading_three_degrees_per_tick_clockwise_on_screen() {
    let game = canvas(100, 100, (50, 50), &[(10, 10)], |_| {});
    let mut s = game.physics().initial_state();
    for _ in 0..30 {
        game.step(&mut s, 2); // NO_RIGHT
    }
    // Up (0, -1) turned 90 degrees clockwise on screen is right (1, 0).
    assert!((s.dir[0] - 1.0).abs() < 1e-12 && s.dir[1].abs() < 1e-12, "{:?}", s.dir);
    for _ in 0..60 {
        game.step(&mut s, 1); // NO_LEFT
    }
    assert!((s.dir[0] + 1.0).abs() < 1e-12 && s.dir[1].abs() < 1e-12, "{:?}", s.dir);
    assert_eq!(s.pos, [50.0, 50.0]);
}

/// A vertical wall filling columns 57 and beyond.
fn wall_right(map: &mut rhea_ptsp::PtspMap) {
    map.fill_rect(57, 0, 100, 100, b'@');
}

#[test]
fn hitting_a_vertical_wall_keeps_the_position_flips_vx_and_keeps_a_quarter_of_the_speed() {
    let game = canvas(100, 100, (30, 50), &[(10, 10)], wall_right);
    let mut s = flying(&game, [52.0, 50.0], [2.0, 0.4], [1.0, 0.0]);
    game.step(&mut s, 0);
    assert_eq!(s.pos, [52.0, 50.0]);
    assert_eq!(s.vel, [-2.0 * 0.25, 0.4 * 0.25]);
    assert!(s.collided);
    assert_eq!(s.collisions, 1);
    // Bounced away, the ship flies free again next tick.
    game.step(&mut s, 0);
    assert!(!s.collided);
    assert!((s.pos[0] - (52.0 - 0.5 * 0.99)).abs() < 1e-12);
}

#[test]
fn hitting_a_horizontal_wall_flips_vy() {
    let game = canvas(100, 100, (50, 80), &[(10, 90)], |m| m.fill_rect(0, 0, 100, 45, b'@'));
    let mut s = flying(&game, [50.0, 50.0], [0.3, -2.0], [0.0, -1.0]);
    game.step(&mut s, 0);
    assert_eq!(s.pos, [50.0, 50.0]);
    assert_eq!(s.vel, [0.3 * 0.25, 2.0 * 0.25]);
}

#[test]
fn a_ship_flying_along_a_wall_slides_without_colliding() {
    let game = canvas(100, 100, (30, 90), &[(10, 10)], wall_right);
    // The right contact point is inside the wall, but it is 90 degrees off the velocity.
    let mut s = flying(&game, [52.6, 80.0], [0.0, -2.0], [0.0, -1.0]);
    let mut vy = -2.0;
    let mut y = 80.0;
    for _ in 0..20 {
        game.step(&mut s, 0);
        vy *= FRICTION;
        y += vy;
        assert!(!s.collided);
        assert_eq!(s.pos[0], 52.6);
        assert!((s.pos[1] - y).abs() < 1e-9);
    }
    assert_eq!(s.collisions, 0);
}

#[test]
fn the_map_edge_flips_vx_even_at_the_top() {
    // The framework calls points outside the map a collision of type 1, whatever the edge.
    let game = canvas(100, 100, (50, 50), &[(10, 90)], |_| {});
    let mut s = flying(&game, [50.0, 5.0], [0.5, -2.0], [0.0, -1.0]);
    game.step(&mut s, 0);
    assert_eq!(s.pos, [50.0, 5.0]);
    assert_eq!(s.vel, [-0.5 * 0.25, -2.0 * 0.25]);
}

#[test]
fn waypoints_are_collected_strictly_closer_than_seven_pixels() {
    let game = canvas(100, 100, (50, 90), &[(50, 50), (10, 10)], |_| {});
    let mut s = flying(&game, [50.0, 57.0], [0.0, 0.0], [0.0, -1.0]);
    game.step(&mut s, 0);
    assert!(!s.is_collected(0), "at exactly 7.0");
    let mut s = flying(&game, [50.0, 56.99], [0.0, 0.0], [0.0, -1.0]);
    s.steps_left = 10;
    game.step(&mut s, 0);
    assert!(s.is_collected(0), "at 6.99");
    // Collecting resets the counter, then the tick counts.
    assert_eq!(s.steps_left, 999);
    assert!(!s.over);
}

#[test]
fn the_step_limit_ends_the_game_as_a_loss() {
    assert_eq!((steps_per_waypoint(10), steps_per_waypoint(30)), (1000, 700));
    assert_eq!((steps_per_waypoint(40), steps_per_waypoint(50)), (550, 400));
    let game = canvas(100, 100, (50, 50), &[(10, 10)], |_| {});
    let mut s = game.physics().initial_state();
    for t in 1..=1000u32 {
        assert!(!s.over);
        game.step(&mut s, 1);
        assert_eq!(s.time, t);
    }
    assert!(s.over && !s.won);
    assert_eq!(s.steps_left, 0);
    let before = s;
    game.step(&mut s, 3);
    assert_eq!(s, before, "an ended game does not move");
}

#[test]
fn collecting_the_last_waypoint_wins() {
    let game = canvas(100, 100, (50, 60), &[(50, 50)], |_| {});
    let mut s = game.physics().initial_state();
    let mut ticks = 0;
    while !s.over && ticks < 200 {
        game.step(&mut s, 3);
        ticks += 1;
    }
    assert!(s.over && s.won);
    assert!(s.pos[1] > 50.0 && 60.0 - s.pos[1] > 3.0);
}

#[test]
fn the_clock_starts_at_the_first_action_other_than_zero() {
    let game = canvas(100, 100, (50, 50), &[(10, 10)], |_| {});
    let mut s = game.physics().initial_state();
    for _ in 0..5 {
        game.step(&mut s, 0);
    }
    assert_eq!((s.time, s.steps_left, s.idle, s.started), (0, 1000, 5, false));
    assert_eq!(s.pos, [50.0, 50.0]);
    game.step(&mut s, 1);
    assert_eq!((s.time, s.steps_left, s.started), (1, 999, true));
    game.step(&mut s, 0);
    assert_eq!((s.time, s.steps_left), (2, 998), "once started, action 0 counts");
}

#[test]
fn idling_forever_loses_after_the_step_limit() {
    let game = canvas(100, 100, (50, 50), &[(10, 10)], |_| {});
    let mut s = game.physics().initial_state();
    for _ in 0..1000 {
        game.step(&mut s, 0);
    }
    assert!(s.over && !s.won);
    assert_eq!(s.time, 0);
}

#[test]
fn unknown_action_codes_act_as_coasting() {
    let game = canvas(100, 100, (50, 50), &[(10, 10)], |_| {});
    let (mut a, mut b) = (game.physics().initial_state(), game.physics().initial_state());
    for s in [&mut a, &mut b] {
        game.step(s, 3);
    }
    game.step(&mut a, 0);
    game.step(&mut b, 99);
    assert_eq!(a, b);
}

/// A fixed flight through a bundled map, pinned to what the competition's Java framework computes for
/// the same map and actions (2069 ticks, 287 of them colliding, 4 waypoints, then out of steps).
#[test]
fn value_stability_of_a_fixed_flight() {
    let game = rhea_ptsp::bundled_game("rocks").unwrap();
    let mut s = game.physics().initial_state();
    for k in 0..3000u32 {
        game.step(&mut s, [3, 3, 5, 3, 4, 0, 3, 2][(k / 25 % 8) as usize]);
    }
    let got = format!(
        "pos ({:.9}, {:.9}) vel ({:.9}, {:.9}) collected {:#x} time {} collisions {} steps_left {} over {}",
        s.pos[0], s.pos[1], s.vel[0], s.vel[1], s.collected, s.time, s.collisions, s.steps_left, s.over
    );
    let pinned = "pos (24.327165099, 116.658717198) vel (0.205059888, -0.054172514) collected 0x1e time 2069 collisions 287 steps_left 0 over true";
    assert_eq!(got, pinned);
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 40, ..Default::default() })]

    /// Any flight on any generated map keeps the state sane: a unit heading, a speed under the
    /// terminal speed, a position on the map, counters in range.
    #[test]
    fn random_flights_keep_the_state_sane(
        seed in 0u64..1000,
        density in 0.0f64..0.35,
        actions in proptest::collection::vec(0u32..6, 50),
    ) {
        use rand::SeedableRng;
        let config = rhea_ptsp::GeneratorConfig::new(72, 56, density, 5);
        let map = rhea_ptsp::generate(&config, &mut rand_chacha::ChaCha8Rng::seed_from_u64(seed)).unwrap();
        let (w, h) = (map.width() as f64, map.height() as f64);
        let game = rhea_ptsp::PtspGame::new(map, "prop").unwrap();
        let mut s = game.physics().initial_state();
        for (k, &a) in actions.iter().enumerate() {
            for _ in 0..(5 + k % 11) {
                let before = s.time;
                game.step(&mut s, a);
                let norm = (s.dir[0] * s.dir[0] + s.dir[1] * s.dir[1]).sqrt();
                proptest::prop_assert!((norm - 1.0).abs() < 1e-9, "heading {:?}", s.dir);
                proptest::prop_assert!(s.speed() <= TERMINAL_SPEED * (1.0 + 1e-12));
                proptest::prop_assert!(s.pos[0] >= 0.0 && s.pos[0] <= w - 1.0 && s.pos[1] >= 0.0 && s.pos[1] <= h - 1.0, "{:?}", s.pos);
                proptest::prop_assert!(s.steps_left >= 0 && s.steps_left <= 1000);
                proptest::prop_assert!(s.time == before || s.time == before + 1);
                proptest::prop_assert!(s.collected.count_ones() <= 5);
            }
        }
    }
}
