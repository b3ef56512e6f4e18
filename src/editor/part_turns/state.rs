//! The editor's part-turn state: the selected part, the turn tool, the
//! poses at the playhead, and the model's default pivots kept for a scene.

use crate::editor::part_turns::commands::TurnAngles;
use crate::editor::part_turns::turn_tool::TurnTool;
use crate::math::DVec3;
use crate::math::orientation_range::OrientationRange;
use crate::math::paint_order::PaintOrder;
use crate::math::part_turn::TurnBinding;
use crate::model::Model;
use crate::scene::SceneDef;
use crate::scene::format::PartTurnDef;
use std::collections::{BTreeMap, BTreeSet};

/// The editor's part-turn state (none of it is saved).
#[derive(Default)]
pub struct PartsState {
    /// The selected part, by path.
    pub selected: Option<String>,
    /// The turn tool's drag.
    pub tool: TurnTool,
    /// Keyed parts posed at the playhead and not keyed yet (degrees).
    pub poses: BTreeMap<String, TurnAngles>,
    /// The Parts panel's last refusal.
    pub error: Option<String>,
    /// The shape selection the part last followed.
    pub(super) followed: BTreeSet<String>,
    /// The model's default pivots, kept for a scene.
    pub(super) pivots: Option<DefaultPivots>,
}

/// What the model makes of a scene's parts: each part's default pivot,
/// the parts' tree, the range the parts turn in, the bindings.
pub(super) struct DefaultPivots {
    /// The document revision it was found at.
    pub(super) revision: u64,
    /// The scene it was found for, without its turns and timeline.
    pub(super) key: SceneDef,
    /// By part index.
    pub(super) pivots: Vec<DVec3>,
    pub(super) paint: PaintOrder,
    pub(super) range: OrientationRange,
    pub(super) bindings: Vec<TurnBinding>,
}

/// `scene` without what the default pivots do not depend on.
pub(super) fn pivot_key(scene: &SceneDef) -> SceneDef {
    let mut key = scene.clone();
    key.turns.clear();
    key.timeline = Default::default();
    key
}

impl DefaultPivots {
    /// Builds the model of `scene` with every part turned by nothing at
    /// its default pivot, and keeps those pivots.
    pub(super) fn find(scene: &SceneDef, revision: u64) -> Result<Self, String> {
        let key = pivot_key(scene);
        let mut probe = key.clone();
        probe.turns = scene
            .parts
            .iter()
            .map(|part| PartTurnDef {
                part: part.clone(),
                ..Default::default()
            })
            .collect();
        let loaded =
            crate::editor::document::checked(&probe, "the scene").map_err(|e| e.to_string())?;
        let model = Model::build(&loaded).map_err(|e| e.to_string())?;
        let pivots = (0..scene.parts.len())
            .map(|i| {
                model
                    .turns
                    .iter()
                    .find(|t| t.part == i)
                    .map_or(DVec3::ZERO, |t| t.pivot)
            })
            .collect();
        Ok(Self {
            revision,
            key,
            pivots,
            paint: loaded.parsed.paint,
            range: model.range,
            bindings: model.bindings,
        })
    }
}
