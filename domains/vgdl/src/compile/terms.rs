//! The TerminationSet.

use super::{Diag, located};
use crate::ast::Param;
use crate::def::{TermDef, TermKind};
use crate::error::VgdlError;
use crate::values::ValueReader;

pub(super) fn compile_termination(
    vr: &ValueReader,
    t: &crate::ast::Termination,
    lookup: &dyn Fn(&str) -> Option<u16>,
    diag: &mut Diag,
) -> Result<TermDef, VgdlError> {
    let allowed: &[&str] = match t.class.as_str() {
        "SpriteCounter" | "SpriteCounterMore" => &["stype", "limit", "win", "count_score"],
        "MultiSpriteCounter" | "StopCounter" => &["stype1", "stype2", "stype3", "limit", "win", "min", "count_score"],
        "MultiSpriteCounterSubTypes" => &["stype1", "limit", "win", "subTypesNum", "count_score"],
        "Timeout" => &["limit", "win", "count_score"],
        other => {
            return Err(located(
                vr.file,
                t.pos,
                format!(
                    "termination `{other}` is not supported (supported: SpriteCounter, SpriteCounterMore, MultiSpriteCounter, MultiSpriteCounterSubTypes, Timeout, StopCounter)"
                ),
            ));
        }
    };
    let mut limit = 0;
    let mut win = false;
    let mut stypes: [Option<u16>; 4] = [None; 4];
    let mut min = false;
    let mut subtypes_num = -1;
    for p in &t.params {
        if !allowed.contains(&p.key.as_str()) {
            let e =
                vr.err(p, format!("unknown parameter `{}` for {} (supported: {})", p.key, t.class, allowed.join(", ")));
            diag.lenient(e, "ignored, as GVGAI does")?;
            diag.logged += 1;
            continue;
        }
        let st = |p: &Param| {
            lookup(&p.value).ok_or_else(|| vr.err(p, format!("unknown sprite `{}` in {}", p.value, t.class)))
        };
        match p.key.as_str() {
            "limit" => limit = vr.int(p)?,
            "win" => win = p.value.split(',').next().is_some_and(|v| v.eq_ignore_ascii_case("true")),
            "min" => min = vr.bool(p)?,
            "subTypesNum" => subtypes_num = vr.int(p)?,
            "count_score" if vr.bool(p)? => {
                return Err(vr.err(p, "count_score=True is only meaningful with two players and is not supported"));
            }
            "stype" => stypes[0] = Some(st(p)?),
            "stype1" => stypes[1] = Some(st(p)?),
            "stype2" => stypes[2] = Some(st(p)?),
            "stype3" => stypes[3] = Some(st(p)?),
            _ => {}
        }
    }
    let kind = match t.class.as_str() {
        "SpriteCounter" => match stypes[0] {
            Some(itype) => TermKind::SpriteCounter { itype },
            None => return Err(located(vr.file, t.pos, "SpriteCounter needs stype")),
        },
        "SpriteCounterMore" => match stypes[0] {
            Some(itype) => TermKind::SpriteCounterMore { itype },
            None => return Err(located(vr.file, t.pos, "SpriteCounterMore needs stype")),
        },
        "MultiSpriteCounter" => {
            TermKind::MultiSpriteCounter { itypes: stypes[1..].iter().flatten().copied().collect(), min }
        }
        "MultiSpriteCounterSubTypes" => match stypes[1] {
            Some(itype) => TermKind::MultiSpriteCounterSubTypes { itype, subtypes: subtypes_num },
            // GVGAI's count stays 0 without stype1, and no subtype is ever counted.
            None => TermKind::MultiSpriteCounterSubTypes { itype: u16::MAX, subtypes: subtypes_num },
        },
        "Timeout" => TermKind::Timeout,
        "StopCounter" => TermKind::StopCounter { itypes: stypes[1..].iter().flatten().copied().collect(), min },
        other => return Err(located(vr.file, t.pos, format!("termination `{other}` is not supported"))),
    };
    Ok(TermDef { kind, limit, win })
}
