//! The sprite classes the engine implements, with the parameters each accepts and GVGAI's defaults.

/// A GVGAI sprite class (`ontology/sprites/...`, `ontology/avatar/...`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SpriteClass {
    /// Static scenery.
    Immovable,
    /// Moves only when pushed.
    Passive,
    /// An Immovable portal (counted in the portal observations).
    Door,
    /// A collectible whose type id is the resource id.
    Resource,
    /// Dies when its age passes `limit`.
    Flicker,
    /// An oriented Flicker with speed 0.
    OrientedFlicker,
    /// Moves along its orientation.
    Missile,
    /// Moves in a random direction, repeating it `cons` times.
    RandomNPC,
    /// Moves towards the nearest `stype` sprite.
    Chaser,
    /// Moves away from the nearest `stype` sprite.
    Fleeing,
    /// Spawns `stype` with probability `prob` every `cooldown` ticks.
    SpawnPoint,
    /// A SpawnPoint that moves like a missile.
    Bomber,
    /// A SpawnPoint that moves randomly.
    RandomBomber,
    /// A static teleport entrance whose exit type is `stype`.
    Portal,
    /// The four-direction avatar.
    MovingAvatar,
    /// A MovingAvatar that turns before it moves.
    OrientedAvatar,
    /// A MovingAvatar restricted to left and right.
    HorizontalAvatar,
    /// An OrientedAvatar that shoots `stype` ahead on USE.
    ShootAvatar,
    /// A left/right avatar that spawns `stype` on its own cell on USE.
    FlakAvatar,
    /// A Flicker that, at age 2, spawns copies (or `stype`) on its four neighbours with `spreadprob`.
    Spreader,
    /// A Missile that picks a random direction on its first update.
    RandomMissile,
    /// An avatar that flies along its orientation whatever the action.
    MissileAvatar,
    /// An avatar that keeps moving along its orientation; actions only turn it.
    OngoingAvatar,
    /// A MovingAvatar restricted to up and down.
    VerticalAvatar,
    /// An avatar with no actions but NIL.
    NullAvatar,
    /// An OngoingAvatar that shoots `stype` ahead on USE.
    OngoingShootAvatar,
    /// A ShootAvatar that cannot move: each action fires the weapon at its index in `stype`.
    ShootOnlyAvatar,
    /// A static Resource.
    ResourcePack,
    /// A static, oriented scenery sprite.
    Conveyor,
    /// A Bomber that picks its spawn type at random from `stypeMissile` on every update.
    BomberRandomMissile,
    /// A SpawnPoint that spawns one of each of its `stypes` at a time.
    SpawnPointMultiSprite,
    /// A Chaser that moves along GVGAI's precomputed shortest path to the nearest `stype` (needs `obs`).
    PathChaser,
    /// A Chaser that only sees targets straight ahead along its last random move.
    LosChaser,
    /// An AlternateChaser on GVGAI's shortest paths: chases `stype1`, remembering its target (needs `obs`).
    PathAltChaser,
    /// A PathAltChaser that makes a random move with probability `epsilon`.
    RandomPathAltChaser,
    /// An avatar that keeps moving; actions only turn it sideways, and it leaves `spawnBehind` behind it.
    OngoingTurningAvatar,
    /// A stationary continuous-physics cannon: UP and DOWN turn its aim, USE fires `stype`.
    AimedAvatar,
    /// A continuous-physics avatar that always drifts right; USE flaps upwards.
    BirdAvatar,
    /// A continuous-physics car: LEFT and RIGHT steer, UP and DOWN choose forward or reverse thrust.
    CarAvatar,
    /// A continuous-physics lander: LEFT and RIGHT rotate it, UP thrusts along its heading.
    LanderAvatar,
    /// A continuous-physics platformer avatar: LEFT and RIGHT accelerate it, USE jumps from the ground.
    PlatformerAvatar,
    /// A continuous-physics spaceship: LEFT and RIGHT rotate it, UP and DOWN thrust, USE fires `stype`.
    SpaceshipAvatar,
    /// A PlatformerAvatar that, on UP, places `stype` blocks beside itself.
    WizardAvatar,
    /// A continuous-physics NPC that walks along its orientation, turning when it stops.
    Walker,
    /// A Walker that jumps now and then (with GVGAI's unseeded `Math.random`).
    WalkerJumper,
    /// A Missile under another name (GVGAI's class adds nothing but a console warning).
    ErraticMissile,
    /// A RandomNPC with continuous physics (`physicstype=CONT` unless set otherwise) and an orientation: its
    /// random moves are accelerations, so it drifts.
    RandomInertial,
    /// GVGAI's producer base class: a sprite that moves only when pushed, as Passive (another default colour).
    SpriteProducer,
    /// Chases the nearest sprite of `stype1` by the moves that bring it closer; a random move otherwise.
    AlternateChaser,
    /// An AlternateChaser that makes a random move with probability `epsilon`.
    RandomAltChaser,
}

/// Parameters every sprite accepts. Drawing-only keys are accepted and ignored by the engine.
pub const COMMON_PARAMS: &[&str] = &[
    "img",
    "orientedImg",
    "color",
    "shrinkfactor",
    "autotiling",
    "randomtiling",
    "frameRate",
    "draw_arrow",
    "invisible",
    "hidden",
    "rotation",
    "speed",
    "cooldown",
    "orientation",
    "is_static",
    "only_active",
    "stationary",
    "singleton",
    "portal",
    "is_npc",
    "rotateInPlace",
    "healthPoints",
    "maxHealthPoints",
    "limitHealthPoints",
    "timeToLive",
    "is_oriented",
    "solid",
    "mass",
    "physicstype",
    "gravity",
    "friction",
    "wMult",
    "hMult",
    "max_speed",
    "jump_strength",
];

impl SpriteClass {
    /// Every supported class with its VGDL name.
    pub const ALL: &'static [(&'static str, SpriteClass)] = &[
        ("Immovable", SpriteClass::Immovable),
        ("Passive", SpriteClass::Passive),
        ("Door", SpriteClass::Door),
        ("Resource", SpriteClass::Resource),
        ("Flicker", SpriteClass::Flicker),
        ("OrientedFlicker", SpriteClass::OrientedFlicker),
        ("Missile", SpriteClass::Missile),
        ("RandomNPC", SpriteClass::RandomNPC),
        ("Chaser", SpriteClass::Chaser),
        ("Fleeing", SpriteClass::Fleeing),
        ("SpawnPoint", SpriteClass::SpawnPoint),
        ("Bomber", SpriteClass::Bomber),
        ("RandomBomber", SpriteClass::RandomBomber),
        ("Portal", SpriteClass::Portal),
        ("MovingAvatar", SpriteClass::MovingAvatar),
        ("OrientedAvatar", SpriteClass::OrientedAvatar),
        ("HorizontalAvatar", SpriteClass::HorizontalAvatar),
        ("ShootAvatar", SpriteClass::ShootAvatar),
        ("FlakAvatar", SpriteClass::FlakAvatar),
        ("Spreader", SpriteClass::Spreader),
        ("RandomMissile", SpriteClass::RandomMissile),
        ("MissileAvatar", SpriteClass::MissileAvatar),
        ("OngoingAvatar", SpriteClass::OngoingAvatar),
        ("VerticalAvatar", SpriteClass::VerticalAvatar),
        ("NullAvatar", SpriteClass::NullAvatar),
        ("OngoingShootAvatar", SpriteClass::OngoingShootAvatar),
        ("ShootOnlyAvatar", SpriteClass::ShootOnlyAvatar),
        ("ResourcePack", SpriteClass::ResourcePack),
        ("Conveyor", SpriteClass::Conveyor),
        ("BomberRandomMissile", SpriteClass::BomberRandomMissile),
        ("SpawnPointMultiSprite", SpriteClass::SpawnPointMultiSprite),
        ("PathChaser", SpriteClass::PathChaser),
        ("LOSChaser", SpriteClass::LosChaser),
        ("OngoingTurningAvatar", SpriteClass::OngoingTurningAvatar),
        ("PathAltChaser", SpriteClass::PathAltChaser),
        ("RandomPathAltChaser", SpriteClass::RandomPathAltChaser),
        ("AimedAvatar", SpriteClass::AimedAvatar),
        ("BirdAvatar", SpriteClass::BirdAvatar),
        ("CarAvatar", SpriteClass::CarAvatar),
        ("LanderAvatar", SpriteClass::LanderAvatar),
        ("PlatformerAvatar", SpriteClass::PlatformerAvatar),
        ("SpaceshipAvatar", SpriteClass::SpaceshipAvatar),
        ("WizardAvatar", SpriteClass::WizardAvatar),
        ("Walker", SpriteClass::Walker),
        ("WalkerJumper", SpriteClass::WalkerJumper),
        ("ErraticMissile", SpriteClass::ErraticMissile),
        ("RandomInertial", SpriteClass::RandomInertial),
        ("SpriteProducer", SpriteClass::SpriteProducer),
        ("AlternateChaser", SpriteClass::AlternateChaser),
        ("RandomAltChaser", SpriteClass::RandomAltChaser),
    ];

    /// The class called `name` in VGDL.
    pub fn by_name(name: &str) -> Option<SpriteClass> {
        SpriteClass::ALL.iter().find(|(n, _)| *n == name).map(|(_, c)| *c)
    }

    /// The VGDL name of the class.
    pub fn name(self) -> &'static str {
        SpriteClass::ALL.iter().find(|(_, c)| *c == self).map(|(n, _)| *n).unwrap_or("?")
    }

    /// The class-specific parameters, on top of [`COMMON_PARAMS`].
    pub fn own_params(self) -> &'static [&'static str] {
        use SpriteClass::*;
        match self {
            Immovable | Passive | Door | Missile | RandomMissile | ErraticMissile | SpriteProducer | MovingAvatar
            | OrientedAvatar | HorizontalAvatar | MissileAvatar | OngoingAvatar | VerticalAvatar | NullAvatar
            | BirdAvatar => &[],
            LanderAvatar => &["angle_diff"],
            CarAvatar => &["angle_diff", "facing"],
            AimedAvatar | SpaceshipAvatar => &["stype", "ammo", "angle_diff"],
            PlatformerAvatar => &["ground_speedup_factor", "air_slowdown_factor"],
            WizardAvatar => &["ground_speedup_factor", "air_slowdown_factor", "stype"],
            Walker => &["airsteering"],
            WalkerJumper => &["airsteering", "probability"],
            Spreader => &["limit", "spreadprob", "stype"],
            Resource | ResourcePack => &["value", "limit"],
            Conveyor => &[],
            Flicker | OrientedFlicker => &["limit"],
            RandomNPC | RandomInertial => &["cons"],
            AlternateChaser => &["cons", "stype1", "stype2", "fleeing"],
            RandomAltChaser => &["cons", "stype1", "stype2", "fleeing", "epsilon"],
            Chaser | Fleeing | LosChaser => &["cons", "stype", "fleeing", "maxDistance"],
            PathChaser => &["cons", "stype", "fleeing", "maxDistance"],
            PathAltChaser => &["cons", "stype1", "stype2", "fleeing", "randomTarget"],
            RandomPathAltChaser => &["cons", "stype1", "stype2", "fleeing", "randomTarget", "epsilon"],
            SpawnPointMultiSprite => &["prob", "total", "stypes", "spawnorientation"],
            OngoingTurningAvatar => &["spawnBehind"],
            SpawnPoint | Bomber | RandomBomber => &["prob", "total", "stype", "spawnorientation"],
            BomberRandomMissile => &["prob", "total", "stype", "spawnorientation", "stypeMissile"],
            Portal => &["stype"],
            ShootAvatar | OngoingShootAvatar | ShootOnlyAvatar => &["stype", "ammo"],
            FlakAvatar => &["stype", "ammo", "minAmmo", "ammoCost"],
        }
    }

    /// Whether the class's update is `VGDLSprite.update` alone: passive movement, then the time-to-live
    /// countdown (the classes `engine::npc::update_sprite` sends to `base_update`).
    pub fn updates_base_only(self) -> bool {
        use SpriteClass::*;
        matches!(
            self,
            Immovable
                | Passive
                | SpriteProducer
                | Door
                | Resource
                | ResourcePack
                | Conveyor
                | Missile
                | ErraticMissile
                | Portal
        )
    }

    /// Whether the class is an avatar (a GVGAI `MovingAvatar` subclass).
    pub fn is_avatar(self) -> bool {
        use SpriteClass::*;
        matches!(
            self,
            MovingAvatar
                | OrientedAvatar
                | HorizontalAvatar
                | ShootAvatar
                | FlakAvatar
                | MissileAvatar
                | OngoingAvatar
                | VerticalAvatar
                | NullAvatar
                | OngoingShootAvatar
                | ShootOnlyAvatar
                | OngoingTurningAvatar
        ) || self.is_continuous_avatar()
    }

    /// Whether the class is one of the avatars only continuous-physics games have.
    pub fn is_continuous_avatar(self) -> bool {
        use SpriteClass::*;
        matches!(
            self,
            AimedAvatar | BirdAvatar | CarAvatar | LanderAvatar | PlatformerAvatar | SpaceshipAvatar | WizardAvatar
        )
    }

    /// Whether the class exists only for continuous physics (its game runs the continuous engine).
    pub fn is_continuous_only(self) -> bool {
        self.is_continuous_avatar() || matches!(self, SpriteClass::Walker | SpriteClass::WalkerJumper)
    }

    /// The default colour GVGAI's `loadDefaults` gives the class (`None`: a random colour).
    pub fn default_color(self) -> Option<[u8; 3]> {
        use SpriteClass::*;
        match self {
            Immovable | Door => Some([90, 90, 90]),
            Passive | Flicker | OrientedFlicker | Spreader => Some([200, 0, 0]),
            Resource | ResourcePack => Some([255, 255, 0]),
            Conveyor => Some([0, 0, 200]),
            SpawnPoint | SpawnPointMultiSprite => Some([0, 0, 0]),
            Bomber | RandomBomber | BomberRandomMissile => Some([250, 160, 0]),
            Portal => Some([0, 0, 200]),
            MovingAvatar | OrientedAvatar | HorizontalAvatar | VerticalAvatar | ShootAvatar | MissileAvatar
            | OngoingAvatar | OngoingShootAvatar | ShootOnlyAvatar | OngoingTurningAvatar | AimedAvatar
            | BirdAvatar | CarAvatar | LanderAvatar | PlatformerAvatar | SpaceshipAvatar | WizardAvatar => {
                Some([250, 250, 250])
            }
            FlakAvatar | NullAvatar => Some([0, 200, 0]),
            Missile | RandomMissile | RandomNPC | Chaser | Fleeing | PathChaser | LosChaser | PathAltChaser
            | RandomPathAltChaser | Walker | WalkerJumper | ErraticMissile | RandomInertial | SpriteProducer
            | AlternateChaser | RandomAltChaser => None,
        }
    }

    /// The legal actions GVGAI's `postProcess` gives an avatar of this class (NIL excluded).
    pub fn avatar_actions(self) -> &'static [u32] {
        use crate::actions::*;
        use SpriteClass::*;
        match self {
            ShootAvatar | OngoingShootAvatar | SpaceshipAvatar => &[USE, LEFT, RIGHT, DOWN, UP],
            AimedAvatar => &[USE, DOWN, UP],
            BirdAvatar => &[USE],
            PlatformerAvatar => &[LEFT, RIGHT, USE],
            WizardAvatar => &[LEFT, RIGHT, USE, UP],
            ShootOnlyAvatar => &[LEFT, UP, RIGHT, DOWN, USE],
            FlakAvatar => &[USE, LEFT, RIGHT],
            HorizontalAvatar => &[LEFT, RIGHT],
            VerticalAvatar => &[UP, DOWN],
            NullAvatar => &[NIL],
            _ => &[LEFT, RIGHT, DOWN, UP],
        }
    }
}
