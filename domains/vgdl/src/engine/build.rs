//! Building the initial state (GVGAI's `buildStringLevel` and `prepareGame`) and moving the level's inert
//! sprites out of it into the definition.

use crate::def::{GameDef, StaticSprite};
use crate::effects::Rules;
use crate::state::{NONE, Sprite, State};
use crate::world::add_sprite;

/// Builds the state after GVGAI's `buildStringLevel` and `prepareGame`: level sprites, the avatar, TIME queue.
pub(crate) fn initial_state(def: &GameDef, rules: &Rules) -> State {
    let ntypes = def.types.len();
    let mut st = State {
        avatar: NONE,
        tick: -1,
        last_action: -1,
        type_off: vec![0; ntypes + 1],
        static_live: vec![0; ntypes],
        ..State::default()
    };
    st.sprites.reserve(def.level_sprites.len() * 2 + 64);
    let mut avatars_seen = 0usize;
    for &(ty, x, y) in &def.level_sprites {
        if let Some(i) = add_sprite(def, &mut st, ty, x as f64, y as f64, false) {
            let is_av = def.types[ty as usize].class.is_some_and(|c| c.is_avatar());
            if is_av {
                avatars_seen += 1;
                if avatars_seen > 1 {
                    // GVGAI removes avatars beyond the number of players from their groups.
                    st.sprites[i as usize].set(Sprite::KILLED, true);
                }
            }
        }
    }
    if avatars_seen > 1 {
        // GVGAI does not decrement num_sprites for these.
        st.sprites.retain(|s| !s.has(Sprite::KILLED));
        st.rebuild_order(ntypes);
    }
    // createAvatars: collect avatars scanning the sprite order from the end down to index 1, reverse, take
    // the first: the last avatar of the lowest-index type (> 0) that has any.
    let mut found = NONE;
    for idx in 1..def.sprite_order.len() {
        let t = def.sprite_order[idx];
        for &i in st.of_type(t) {
            if def.types[st.sprites[i as usize].ty as usize].class.is_some_and(|c| c.is_avatar()) {
                found = i;
            }
        }
        if found != NONE {
            break;
        }
    }
    st.avatar = found;
    for (i, te) in rules.time_effects.iter().enumerate() {
        if te.native {
            st.queue_time(te.schedule.first, i as u16);
        }
    }
    st
}

/// Moves the level sprites of inert types out of the state into `def.statics` (grouped by type, creation
/// order kept) and indexes them by cell; the state keeps one alive bit per static sprite.
pub(crate) fn split_statics(def: &mut GameDef, st: &mut State) {
    let ntypes = def.types.len();
    let mut statics: Vec<StaticSprite> = Vec::new();
    for t in 0..ntypes as u16 {
        def.static_off[t as usize] = statics.len() as u32;
        if def.types[t as usize].inert {
            for &i in st.of_type(t) {
                let s = &st.sprites[i as usize];
                statics.push(StaticSprite { ty: t, x: s.x, y: s.y, id: s.id });
            }
        }
    }
    def.static_off[ntypes] = statics.len() as u32;
    let avatar_id = st.avatar().map(|a| a.id);
    st.sprites.retain(|s| !def.types[s.ty as usize].inert);
    st.avatar = avatar_id.and_then(|id| st.sprites.iter().position(|s| s.id == id)).map_or(NONE, |i| i as u32);
    st.rebuild_order(ntypes);
    st.reset_resources(def.resource_slots.len());
    let (gw, gh) = def.grid;
    let bs = def.block_size;
    let cell = |s: &StaticSprite| -> Option<usize> {
        let (cx, cy) = (s.x.div_euclid(bs), s.y.div_euclid(bs));
        (cx >= 0 && cy >= 0 && (cx as usize) < gw && (cy as usize) < gh).then(|| cy as usize * gw + cx as usize)
    };
    // Per type, a CSR list of its statics per cell: offsets at `t * (cells + 1) + c`.
    let ncells = gw * gh;
    // Only types that have static sprites get a slot, so big levels with many types stay small.
    let mut slot_of = vec![u16::MAX; ntypes];
    let mut nslots = 0usize;
    for (t, slot) in slot_of.iter_mut().enumerate() {
        if def.static_off[t + 1] > def.static_off[t] {
            *slot = nslots as u16;
            nslots += 1;
        }
    }
    let mut offs = vec![0u32; nslots * (ncells + 1)];
    let mut items = vec![0u32; 0];
    for (t, &slot) in slot_of.iter().enumerate() {
        if slot == u16::MAX {
            continue;
        }
        let base = slot as usize * (ncells + 1);
        let range = def.static_off[t] as usize..def.static_off[t + 1] as usize;
        let start = items.len() as u32;
        let mut counts = vec![0u32; ncells + 1];
        for s in &statics[range.clone()] {
            if let Some(c) = cell(s) {
                counts[c + 1] += 1;
            }
        }
        for c in 0..ncells {
            counts[c + 1] += counts[c];
        }
        let mut cursor = counts.clone();
        items.resize(start as usize + counts[ncells] as usize, 0);
        for k in range {
            if let Some(c) = cell(&statics[k]) {
                items[start as usize + cursor[c] as usize] = k as u32;
                cursor[c] += 1;
            }
        }
        for c in 0..=ncells {
            offs[base + c] = start + counts[c];
        }
    }
    let mut types = vec![0u64; ncells];
    for s in &statics {
        if let Some(c) = cell(s) {
            types[c] |= 1 << (s.ty % 64);
        }
    }
    // The union over each cell's 1x1, 2x1, 1x2 and 2x2 block (right and down, clamped at the border):
    // the mask of a sprite no larger than a cell in one load.
    let (gw, gh) = def.grid;
    let at = |x: usize, y: usize| types[y.min(gh - 1) * gw + x.min(gw - 1)];
    let mut blocks = vec![0u64; 4 * ncells];
    for y in 0..gh {
        for x in 0..gw {
            let c = y * gw + x;
            blocks[c] = at(x, y);
            blocks[ncells + c] = at(x, y) | at(x + 1, y);
            blocks[2 * ncells + c] = at(x, y) | at(x, y + 1);
            blocks[3 * ncells + c] = at(x, y) | at(x + 1, y) | at(x, y + 1) | at(x + 1, y + 1);
        }
    }
    def.static_cell_types = types;
    def.static_blocks = blocks;
    let bs = def.block_size.max(1) as usize;
    def.col_of = (0..def.grid.0 * bs).map(|x| (x / bs) as u16).collect();
    def.row_of = (0..def.grid.1 * bs).map(|y| (y / bs) as u16).collect();
    static NEXT_MASK_UID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    def.mask_uid = NEXT_MASK_UID.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    def.static_slot = slot_of;
    def.cell_off = offs;
    def.static_cells = items;
    let words = statics.len().div_ceil(64);
    st.static_alive = vec![0; words];
    for k in 0..statics.len() {
        st.static_alive[k >> 6] |= 1 << (k & 63);
    }
    st.static_killed = vec![0; words];
    st.static_live = (0..ntypes).map(|t| def.static_off[t + 1] - def.static_off[t]).collect();
    st.set_static_types();
    def.statics = statics;
}
