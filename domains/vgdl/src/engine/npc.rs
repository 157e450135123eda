//! The updates of non-avatar sprites by class: random movers, chasers, spawners, flickers and spreaders.

use rand::RngCore;

use super::Scratch;
use super::chase::{distance, keep_nearest};
use crate::classes::SpriteClass;
use crate::def::{GameDef, Props};
use crate::java_random::JavaDraws;
use crate::physics::{
    active_movement, base_update, grid_active_move, grid_base_update, grid_update_passive, pre_movement, update_passive,
};
use crate::state::{Sprite, State};
use crate::values::{Dir, Step};
use crate::world::{add_sprite, for_each_in_group, group_into, group_len, kill, props, rect};

fn random_move(def: &GameDef, s: &mut Sprite, rng: &mut dyn RngCore) -> Dir {
    random_dir(props(def, s).cons, s, rng)
}

/// RandomNPC's move: the previous one while it has made fewer than `cons` in a row, else a new random one.
#[inline(always)]
fn random_dir(cons: i32, s: &mut Sprite, rng: &mut dyn RngCore) -> Dir {
    if s.counter < cons {
        s.counter += 1;
        s.prev.dir()
    } else {
        let k = rng.java_next_int(4) as usize;
        s.prev = Step::BASE[k];
        s.counter = 0;
        Dir::BASE[k]
    }
}

fn chaser_update(def: &GameDef, st: &mut State, i: u32, rng: &mut dyn RngCore, sc: &mut Scratch, los: bool) {
    // The physics' distance is chosen once, not in the loops over targets and moves.
    if props(def, &st.sprites[i as usize]).cont.on {
        chaser_update_in::<true>(def, st, i, rng, sc, los)
    } else {
        chaser_update_in::<false>(def, st, i, rng, sc, los)
    }
}

fn chaser_update_in<const CONT: bool>(
    def: &GameDef,
    st: &mut State,
    i: u32,
    rng: &mut dyn RngCore,
    sc: &mut Scratch,
    los: bool,
) {
    let p = props(def, &st.sprites[i as usize]);
    if CONT {
        update_passive(def, &mut st.sprites[i as usize]);
    } else {
        grid_update_passive(p, p.moves_passively(), def.block_size, &mut st.sprites[i as usize]);
    }
    // The fields the search reads, not a copy of the whole sprite.
    let me = {
        let s = &st.sprites[i as usize];
        Seer { x: s.x, y: s.y, prev: s.prev }
    };
    let Some(target) = p.itype else { return };
    // closestTargets: the target type's own group, or its subtypes' groups when it is empty.
    let Scratch { targets, dirs, .. } = sc;
    targets.clear();
    let mut best = f64::MAX;
    let mut visit = |j: u32, x: i32, y: i32| {
        if los && !can_see(&me, x, y) {
            // LOSChaser: only what lies straight ahead along its last random move (nothing before one).
            return;
        }
        keep_nearest(targets, &mut best, j, distance(CONT, (me.x, me.y), (x, y)));
    };
    if group_len(st, target) > 0 {
        for_each_in_group(def, st, target, &mut visit);
    } else {
        for &sub in def.subtypes.of(target) {
            for_each_in_group(def, st, sub, &mut visit);
        }
    }
    dirs.clear();
    for &j in targets.iter() {
        let (tx, ty, _, _) = rect(def, st, j);
        if !CONT {
            grid_steps(p, &me, (tx, ty), |k| dirs.push(Dir::BASE[k]));
            continue;
        }
        let dist = distance(CONT, (me.x, me.y), (tx, ty));
        if p.max_distance != -1.0 && dist > p.max_distance as f32 as f64 {
            continue;
        }
        for d in Dir::BASE {
            let nd = distance(CONT, (me.x + d.x as i32, me.y + d.y as i32), (tx, ty));
            if (p.fleeing && dist < nd) || (!p.fleeing && dist > nd) {
                dirs.push(d);
            }
        }
    }
    let s = &mut st.sprites[i as usize];
    let act =
        if dirs.is_empty() { random_move(def, s, rng) } else { dirs[rng.java_next_int(dirs.len() as i32) as usize] };
    let speed = s.speed;
    if CONT {
        active_movement(def, s, act, speed);
    } else {
        grid_active_move(p, def.block_size, s, act, speed);
    }
}

/// What a chaser's search reads of it: its position and its last random move (LOSChaser's `canSee`).
struct Seer {
    x: i32,
    y: i32,
    prev: Step,
}

/// LOSChaser's `canSee`: the target is on its row or column, on the side of its last random move.
fn can_see(me: &Seer, x: i32, y: i32) -> bool {
    match me.prev {
        Step::Down => x == me.x && y >= me.y,
        Step::Up => x == me.x && y <= me.y,
        Step::Left => x <= me.x && y == me.y,
        Step::Right => x >= me.x && y == me.y,
        Step::None => false,
    }
}

/// PathChaser: towards the first of the nearest targets along GVGAI's shortest path (random moves when there
/// is no target at all).
fn path_chaser_update(def: &GameDef, st: &mut State, i: u32, rng: &mut dyn RngCore, sc: &mut Scratch) {
    update_passive(def, &mut st.sprites[i as usize]);
    let me = st.sprites[i as usize];
    let p = props(def, &me);
    let Some(target) = p.itype else { return };
    let group = &mut sc.group;
    group.clear();
    if group_len(st, target) > 0 {
        group_into(def, st, target, group);
    } else {
        for &sub in def.subtypes.of(target) {
            group_into(def, st, sub, group);
        }
    }
    let mut best: Option<(f64, u32)> = None;
    for &j in group.iter() {
        let (x, y, _, _) = rect(def, st, j);
        let d = distance(p.cont.on, (me.x, me.y), (x, y));
        if best.is_none_or(|(b, _)| d < b) {
            best = Some((d, j));
        }
    }
    let s = &mut st.sprites[i as usize];
    let act = match best {
        Some((_, j)) => {
            let (tx, ty, _, _) = rect(def, st, j);
            let act = def.paths.as_ref().map_or(Dir::NONE, |pf| pf.first_step((me.x, me.y), (tx, ty), def.block_size));
            let s = &mut st.sprites[i as usize];
            s.counter = p.cons;
            act
        }
        None => random_move(def, s, rng),
    };
    let s = &mut st.sprites[i as usize];
    let speed = s.speed;
    active_movement(def, s, act, speed);
}

fn spawn_point_update(def: &GameDef, st: &mut State, i: u32, rng: &mut dyn RngCore, types: &[u16]) {
    let tick = st.tick;
    {
        let s = &mut st.sprites[i as usize];
        if s.start == -1 {
            s.start = tick;
        }
    }
    let roll = rng.java_next_float();
    // The few fields the spawn needs, not a copy of the whole sprite (most ticks spawn nothing).
    let (start, x, y, ori, p) = {
        let s = &st.sprites[i as usize];
        (s.start, s.x, s.y, s.ori, props(def, s))
    };
    // The roll first: it rarely passes, and the cooldown test is a division.
    if (roll as f64) < p.prob && (start + tick) % p.cooldown == 0 {
        for &t in types {
            let Some(n) = add_sprite(def, st, t, x as f64, y as f64, false) else { continue };
            st.sprites[i as usize].counter += 1;
            let ns = &mut st.sprites[n as usize];
            if !p.spawn_orientation.is_none() {
                ns.ori = p.spawn_orientation;
            } else if ns.ori.is_none() {
                ns.ori = ori;
            }
        }
    }
    if p.cont.on {
        base_update(def, st, i);
    } else if grid_base_update(p, p.moves_passively(), def.block_size, &mut st.sprites[i as usize]) {
        kill(def, st, i, false);
    }
    let s = &st.sprites[i as usize];
    if p.total > 0 && s.counter >= p.total {
        kill(def, st, i, false);
    }
}

/// The sprite loop of a [`SpriteLoop::Passive`](crate::def::SpriteLoop::Passive) type: what `update_sprite` does for each
/// sprite, with the type's properties read once instead of once per sprite and step (missiles and clouds are
/// most of the sprites of the busy games). Nothing here creates a sprite, and none of these classes is an
/// avatar, so the list does not change and a sprite whose time is up is marked killed as `kill` would.
pub(super) fn base_updates(def: &GameDef, st: &mut State, t: u16) {
    let p = &def.types[t as usize].props;
    let (moves, block) = (p.moves_passively(), def.block_size);
    let mut killed = false;
    each_live(st, t, |s| {
        if grid_base_update(p, moves, block, s) {
            s.set(Sprite::KILLED, true);
            killed = true;
        }
    });
    st.any_killed |= killed;
}

/// Calls `f` on each sprite of type `t` that is not disabled, in creation order, after its `pre_movement`:
/// the start of every per-type loop here (whose bodies neither create nor remove sprites).
#[inline(always)]
fn each_live(st: &mut State, t: u16, mut f: impl FnMut(&mut Sprite)) {
    let State { sprites, order, type_off, .. } = st;
    for &i in &order[type_off[t as usize] as usize..type_off[t as usize + 1] as usize] {
        let s = &mut sprites[i as usize];
        if s.has(Sprite::DISABLED) {
            continue;
        }
        pre_movement(s);
        f(s);
    }
}

/// The sprite loop of a grid-physics RandomNPC or RandomInertial type ([`SpriteLoop::Random`](crate::def::SpriteLoop::Random)): for each
/// sprite, what `update_sprite` does (passive movement, then a random active move), with the type's
/// properties read once. Nothing here creates or kills a sprite, so the list does not change.
pub(super) fn random_updates(def: &GameDef, st: &mut State, t: u16, rng: &mut dyn RngCore) {
    let p = &def.types[t as usize].props;
    let (moves, block) = (p.moves_passively(), def.block_size);
    each_live(st, t, |s| {
        grid_update_passive(p, moves, block, s);
        let d = random_dir(p.cons, s, rng);
        let speed = s.speed;
        grid_active_move(p, block, s, d, speed);
    });
}

/// The sprite loop of a [`SpriteLoop::Chase`](crate::def::SpriteLoop::Chase) type: what `update_sprite`
/// does for each sprite (`chaser_update`), with the type's properties read once and the corners of its
/// candidate targets gathered once. Only this type's sprites move in the loop and none is a target (the
/// compiler checks), nothing is created or killed, so each sprite sees the targets its own search would.
pub(super) fn chaser_updates(def: &GameDef, st: &mut State, t: u16, rng: &mut dyn RngCore, sc: &mut Scratch) {
    let td = &def.types[t as usize];
    let (p, los) = (&td.props, td.class == Some(SpriteClass::LosChaser));
    let (moves, block) = (p.moves_passively(), def.block_size);
    let Scratch { targets, dirs, corners, .. } = sc;
    // closestTargets' candidates: the target type's own group, or its subtypes' groups when it is empty.
    corners.clear();
    if let Some(target) = p.itype {
        if group_len(st, target) > 0 {
            for_each_in_group(def, st, target, |_, x, y| corners.push((x, y)));
        } else {
            for &sub in def.subtypes.of(target) {
                for_each_in_group(def, st, sub, |_, x, y| corners.push((x, y)));
            }
        }
    }
    each_live(st, t, |s| {
        grid_update_passive(p, moves, block, s);
        if p.itype.is_none() {
            return;
        }
        let me = Seer { x: s.x, y: s.y, prev: s.prev };
        // The nearest candidates, as positions in `corners`, in their order.
        targets.clear();
        let mut best = f64::MAX;
        for (k, &(x, y)) in corners.iter().enumerate() {
            if los && !can_see(&me, x, y) {
                continue;
            }
            keep_nearest(targets, &mut best, k as u32, distance(false, (me.x, me.y), (x, y)));
        }
        let act = if let &[k] = targets.as_slice() {
            // One nearest target (the usual chase of the avatar): its steps fit in four bytes.
            let (mut steps, mut n) = ([0u8; 4], 0);
            grid_steps(p, &me, corners[k as usize], |k| {
                steps[n] = k as u8;
                n += 1;
            });
            if n == 0 {
                random_dir(p.cons, s, rng)
            } else {
                Dir::BASE[steps[rng.java_next_int(n as i32) as usize] as usize]
            }
        } else {
            dirs.clear();
            for &k in targets.iter() {
                grid_steps(p, &me, corners[k as usize], |k| dirs.push(Dir::BASE[k]));
            }
            if dirs.is_empty() {
                random_dir(p.cons, s, rng)
            } else {
                dirs[rng.java_next_int(dirs.len() as i32) as usize]
            }
        };
        let speed = s.speed;
        grid_active_move(p, block, s, act, speed);
    });
}

/// A grid chaser's moves for one target at `t` (GVGAI's `movesToward`): calls `step` with the index in
/// `Dir::BASE` (up, left, down, right) of each one-pixel step that shortens the city-block distance
/// (towards the target on that axis) or, for a fleeing one, lengthens it (every other step, also when
/// level with the target on that axis), as comparing the distances themselves would tell; none beyond
/// `max_distance`.
#[inline(always)]
fn grid_steps(p: &Props, me: &Seer, t: (i32, i32), mut step: impl FnMut(usize)) {
    if p.max_distance != -1.0 && distance(false, (me.x, me.y), t) > p.max_distance as f32 as f64 {
        return;
    }
    let (dx, dy) = (t.0 - me.x, t.1 - me.y);
    for (k, closer) in [dy < 0, dx < 0, dy > 0, dx > 0].into_iter().enumerate() {
        if closer != p.fleeing {
            step(k);
        }
    }
}

/// What GVGAI's `update` does for sprite `i`, whose type's class is `class`.
#[inline(always)]
pub(super) fn update_sprite(
    def: &GameDef,
    st: &mut State,
    i: u32,
    class: SpriteClass,
    rng: &mut dyn RngCore,
    sc: &mut Scratch,
) {
    use SpriteClass::*;
    match class {
        Immovable | Passive | SpriteProducer | Door | Resource | ResourcePack | Conveyor | Missile | ErraticMissile
        | Portal => base_update(def, st, i),
        Flicker | OrientedFlicker => {
            base_update(def, st, i);
            let limit = props(def, &st.sprites[i as usize]).limit;
            if st.sprites[i as usize].age > limit {
                kill(def, st, i, false);
            }
            st.sprites[i as usize].age += 1;
        }
        RandomNPC | RandomInertial => {
            let s = &mut st.sprites[i as usize];
            update_passive(def, s);
            let d = random_move(def, s, rng);
            let speed = s.speed;
            active_movement(def, s, d, speed);
        }
        Chaser | Fleeing => chaser_update(def, st, i, rng, sc, false),
        LosChaser => chaser_update(def, st, i, rng, sc, true),
        PathChaser => path_chaser_update(def, st, i, rng, sc),
        PathAltChaser => super::chase::path_alt_update(def, st, i, rng, sc),
        RandomPathAltChaser => super::chase::epsilon_update(def, st, i, rng, sc, super::chase::path_alt_update),
        AlternateChaser => super::chase::alt_update(def, st, i, rng, sc),
        RandomAltChaser => super::chase::epsilon_update(def, st, i, rng, sc, super::chase::alt_update),
        SpawnPointMultiSprite => {
            let types = &props(def, &st.sprites[i as usize]).shoot_types;
            spawn_point_update(def, st, i, rng, types);
        }
        Spreader => {
            base_update(def, st, i);
            let limit = props(def, &st.sprites[i as usize]).limit;
            if st.sprites[i as usize].age > limit {
                kill(def, st, i, false);
            }
            st.sprites[i as usize].age += 1;
            let me = st.sprites[i as usize];
            if me.age == 2 {
                let p = props(def, &me);
                for u in Dir::BASE {
                    if rng.java_next_double() < p.prob {
                        let t = p.itype.unwrap_or(me.ty);
                        let x = me.lx as f64 + u.x * me.lw as f64;
                        let y = me.ly as f64 + u.y * me.lh as f64;
                        add_sprite(def, st, t, x, y, false);
                    }
                }
            }
        }
        RandomMissile => {
            let s = &mut st.sprites[i as usize];
            if s.ori == (Dir { x: -1.0, y: -1.0 }) {
                s.ori = Dir::BASE[rng.java_next_int(4) as usize];
            }
            update_passive(def, s);
        }
        SpawnPoint | Bomber => {
            let t = crate::effects::spawn_type(def, &st.sprites[i as usize]);
            spawn_point_update(def, st, i, rng, t.as_slice());
        }
        BomberRandomMissile => {
            let list = &props(def, &st.sprites[i as usize]).shoot_types;
            let t = if list.is_empty() { None } else { Some(list[rng.java_next_int(list.len() as i32) as usize]) };
            spawn_point_update(def, st, i, rng, t.as_slice());
        }
        RandomBomber => {
            let d = Dir::BASE[rng.java_next_int(4) as usize];
            let s = &mut st.sprites[i as usize];
            let speed = s.speed;
            active_movement(def, s, d, speed);
            let t = crate::effects::spawn_type(def, &st.sprites[i as usize]);
            spawn_point_update(def, st, i, rng, t.as_slice());
        }
        Walker | WalkerJumper => crate::continuous::npc::update(def, st, i, class, rng),
        OngoingTurningAvatar | MovingAvatar | OrientedAvatar | HorizontalAvatar | VerticalAvatar | NullAvatar
        | ShootAvatar | FlakAvatar | MissileAvatar | OngoingAvatar | OngoingShootAvatar | ShootOnlyAvatar
        | AimedAvatar | BirdAvatar | CarAvatar | LanderAvatar | PlatformerAvatar | SpaceshipAvatar | WizardAvatar => {}
    }
}

#[cfg(test)]
mod tests {
    use rand::rngs::SmallRng;
    use rand::{Rng, SeedableRng};
    use rhea_core::Game;

    use crate::VgdlGame;
    use crate::def::SpriteLoop;

    /// The per-type loops (missiles, random movers, chasers) are the updates the class dispatch makes: on
    /// the games with chasers, random play gives the same sprites every tick with and without them.
    #[test]
    fn the_type_loops_are_the_sprite_updates() {
        let dir = std::path::Path::new(crate::BUNDLED_GAMES_DIR);
        let mut chasing = 0;
        // Chasers of one target (chase, survivezombies, lemmings) and of many, with ties (missilecommand's
        // cities, plaqueattack's teeth, waitforbreakfast's tables), beside missiles and random movers.
        let games = ["chase", "survivezombies", "lemmings", "missilecommand", "plaqueattack", "waitforbreakfast"];
        for name in games.into_iter().chain(["infection", "chopper", "seaquest"]) {
            let text = std::fs::read_to_string(dir.join(format!("{name}.txt"))).unwrap();
            for level in 0..5 {
                let lt = std::fs::read_to_string(dir.join(format!("{name}_lvl{level}.txt"))).unwrap();
                let game = VgdlGame::from_sources(&text, name, &lt, name).unwrap();
                chasing += game.def().types.iter().filter(|t| t.sprite_loop == SpriteLoop::Chase).count();
                let general = game.with_general_loops();
                for seed in 0..2 {
                    let (mut ra, mut rb) = (SmallRng::seed_from_u64(seed), SmallRng::seed_from_u64(seed));
                    let (mut a, mut b) = (game.initial_state(&mut ra), general.initial_state(&mut rb));
                    for tick in 0..500 {
                        if game.is_over(&a) {
                            break;
                        }
                        let legal = game.legal_actions(&a);
                        let act = legal[ra.random_range(0..legal.len())];
                        let _ = rb.random_range(0..legal.len());
                        game.advance(&mut a, act, &mut ra);
                        general.advance(&mut b, act, &mut rb);
                        assert!(a.sprites() == b.sprites(), "{name} level {level} seed {seed}: tick {tick} differs");
                        assert_eq!((a.score(), a.is_ended()), (b.score(), b.is_ended()));
                    }
                }
            }
        }
        assert!(chasing >= 10, "only {chasing} chaser types take the type loop");
    }
}
