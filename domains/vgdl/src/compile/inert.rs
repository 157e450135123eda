//! Which types never change, so that their level sprites can live in the definition instead of the state,
//! and which update by `VGDLSprite.update` alone, so that the tick loop runs them in a tight loop.

use crate::classes::SpriteClass;
use crate::def::{GameDef, SpriteLoop};
use crate::effects::Rules;

/// Marks types whose sprites provably never change: static classes, and passive or resource ones that never
/// move by themselves, with no timer, whose sprites no effect moves or modifies (only kills or reads; EOS
/// effects never reach them). Their level sprites become `StaticSprite`s, outside the state.
pub(super) fn mark_inert(def: &mut GameDef, rules: &Rules) {
    let mut touched = vec![false; def.types.len()];
    let mark = |def: &GameDef, touched: &mut Vec<bool>, t: u16| {
        for &s in &def.types[t as usize].subtypes {
            touched[s as usize] = true;
        }
    };
    for (a, b, efs) in &rules.pairs {
        for &e in efs {
            let reach = rules.effects[e].kind.reach();
            if reach.first {
                mark(def, &mut touched, *a);
            }
            if reach.second {
                mark(def, &mut touched, *b);
            }
        }
    }
    for e in &rules.effects {
        if let Some(t) = e.kind.reach().of_type {
            mark(def, &mut touched, t);
        }
    }
    // EOS effects do not count: they run only on sprites outside the screen, and a level sprite of a type
    // that passes the test below starts inside it and is never moved. Sprites such a type gets later are
    // moving ones, which the EOS search still visits.
    for te in &rules.time_effects {
        if let Some(t) = te.itype {
            mark(def, &mut touched, t);
        }
    }
    let continuous = def.continuous;
    for (t, td) in def.types.iter_mut().enumerate() {
        // The continuous engine keeps every sprite in the state (sizes vary; wall effects move the second sprite).
        // Passive and resource classes update by passive movement alone, which never moves a sprite that
        // is not oriented or has no speed (a `speed` of -1 is read as 1).
        let p = &td.props;
        let never_moves = p.is_static || p.only_active || !p.is_oriented || td.template.speed == 0.0;
        td.inert = !continuous
            && !touched[t]
            && td.template.ttl < 0
            && match td.class {
                Some(SpriteClass::Immovable | SpriteClass::Door | SpriteClass::Portal | SpriteClass::Conveyor) => {
                    p.is_static
                }
                Some(SpriteClass::Passive | SpriteClass::Resource | SpriteClass::ResourcePack) => never_moves,
                _ => false,
            };
        td.sprite_loop = match td.class {
            _ if continuous || td.props.cont.on => SpriteLoop::General,
            Some(c) if c.updates_base_only() => SpriteLoop::Passive,
            Some(SpriteClass::RandomNPC | SpriteClass::RandomInertial) => SpriteLoop::Random,
            Some(SpriteClass::Chaser | SpriteClass::Fleeing | SpriteClass::LosChaser) => SpriteLoop::Chase,
            _ => SpriteLoop::General,
        };
    }
    // A chaser whose targets include its own type would move them during its type's loop (one without a
    // target only moves passively, which the loop does too).
    for t in 0..def.types.len() {
        let td = &def.types[t];
        if td.sprite_loop == SpriteLoop::Chase
            && td.props.itype.is_some_and(|target| def.subtypes.of(target).contains(&(t as u16)))
        {
            def.types[t].sprite_loop = SpriteLoop::General;
        }
    }
    // The avatar moves first; a type's sprites all share its class, so the test is made once per type.
    let skip = |t: u16| def.types[t as usize].inert || def.types[t as usize].class.is_some_and(|c| c.is_avatar());
    def.update_order =
        def.sprite_order.iter().rev().filter(|&&t| !skip(t)).map(|&t| (t, def.types[t as usize].sprite_loop)).collect();
}
