//! The untyped syntax tree of a VGDL game file, as [`crate::parse_game`] returns it.
//!
//! Nothing here is interpreted: class names, effect names and parameter values stay strings, and the engine decides
//! what they mean (and reports unknown ones at the [`Pos`] kept with every item).

/// A 1-based position of a token in its file (columns count chars; a TAB is one column).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Pos {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
}

/// One `key=value` parameter, exactly as written (the value may be any text without blanks, e.g. `True`, `0.5`,
/// `UP`, `a,b`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Param {
    /// Text before the first `=`; never empty.
    pub key: String,
    /// Text after the first `=`; never empty.
    pub value: String,
    /// Position of the key.
    pub pos: Pos,
}

/// A whole game file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GameAst {
    /// The file name given to the parser, for the engine's own located errors.
    pub file: String,
    /// The root line's first token, normally `BasicGame`.
    pub class: String,
    /// The root line's `k=v` parameters (e.g. `square_size=32`), in file order.
    pub params: Vec<Param>,
    /// The SpriteSet tree in file order (parents with their children).
    pub sprites: Vec<SpriteNode>,
    /// LevelMapping lines in file order. The built-in defaults `w > wall` and `A > avatar` are NOT inserted here.
    pub mappings: Vec<Mapping>,
    /// InteractionSet lines in file order (one per line; pairs are not expanded).
    pub interactions: Vec<Interaction>,
    /// TerminationSet lines in file order.
    pub terminations: Vec<Termination>,
}

/// One SpriteSet line `name > [Class] k=v ...` and the lines nested under it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpriteNode {
    /// The sprite type name.
    pub name: String,
    /// The class token after `>`, if the line has one (a token without `=`).
    pub class: Option<String>,
    /// The line's own parameters; inheritance from parents is the engine's job.
    pub params: Vec<Param>,
    /// Nested sprite lines, in file order.
    pub children: Vec<SpriteNode>,
    /// Position of the name.
    pub pos: Pos,
}

/// One LevelMapping line `c > spriteA spriteB ...`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mapping {
    /// The level character.
    pub ch: char,
    /// The sprite names stacked on a cell with this char, in order; never empty.
    pub sprites: Vec<String>,
    /// Position of the char.
    pub pos: Pos,
}

/// One InteractionSet line `a b [c ...] > effect k=v ...`. `EOS` and `TIME` are ordinary names here.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Interaction {
    /// The first sprite name (sprite1 of every pair).
    pub first: String,
    /// The other sprite names; the line stands for the pairs `(first, seconds[i])`. Never empty.
    pub seconds: Vec<String>,
    /// The effect name, e.g. `killSprite`.
    pub effect: String,
    /// The effect's parameters, in file order.
    pub params: Vec<Param>,
    /// Position of the line, i.e. of `first`.
    pub pos: Pos,
    /// Position of the effect name.
    pub effect_pos: Pos,
    /// Positions of the names in `seconds`, index for index (`sprite_pos.len() == seconds.len()`);
    /// the position of `first` is `pos`.
    pub sprite_pos: Vec<Pos>,
}

/// One TerminationSet line `Class k=v ...`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Termination {
    /// The termination class, e.g. `SpriteCounter`.
    pub class: String,
    /// Its parameters, in file order.
    pub params: Vec<Param>,
    /// Position of the class name.
    pub pos: Pos,
}

impl Param {
    /// The value of the first parameter called `key` in `params`, if any (a helper for the engine and tests).
    pub fn find<'a>(params: &'a [Param], key: &str) -> Option<&'a Param> {
        params.iter().find(|p| p.key == key)
    }
}

impl SpriteNode {
    /// Visits this node and all its descendants depth-first in file order (parents before children).
    pub fn walk<'a>(&'a self, visit: &mut dyn FnMut(&'a SpriteNode)) {
        visit(self);
        for child in &self.children {
            child.walk(visit);
        }
    }
}

impl GameAst {
    /// Every SpriteSet node, parents included, depth-first in file order: the order GVGAI registers type ids in
    /// (after the built-in `wall` and `avatar`).
    pub fn all_sprites(&self) -> Vec<&SpriteNode> {
        let mut out = Vec::new();
        for node in &self.sprites {
            node.walk(&mut |n| out.push(n));
        }
        out
    }

    /// The root parameter called `key`, if any.
    pub fn param(&self, key: &str) -> Option<&Param> {
        Param::find(&self.params, key)
    }
}
