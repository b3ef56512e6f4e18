//! What moves a model besides its orientation: expression parameters and
//! their variant drawings, part turns and the parameters bound to them.

use super::*;

/// An expression parameter: `(name: "mouth_open", min: 0.0, max: 1.0, keys: [1.0])`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterDef {
    /// Unique name (what `--param NAME=VALUE` and the timeline name).
    pub name: String,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// The value at which every shape is its rest drawing, in
    /// `[min, max]`. Default: 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub rest: f64,
    /// The values at which variants are drawn (besides the rest), in
    /// `[min, max]`. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub keys: Vec<f64>,
    /// Names of key values (the rest's included), e.g. Rhubarb's mouth
    /// shapes `{"X": 0.0, "A": 1.0}`; usable wherever a value is. Default: none.
    #[serde(default, skip_serializing_if = "OrderedMap::is_empty")]
    pub names: OrderedMap<f64>,
}

impl ParameterDef {
    /// `text` as a value of this parameter: a number or a key's name.
    pub fn value_of(&self, text: &str) -> Option<f64> {
        self.names
            .get(text.trim())
            .copied()
            .or_else(|| text.trim().parse::<f64>().ok())
    }
}

/// A variant drawing: `(view: "front", at: {"mouth_open": 1.0}, contour: "M …")`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariantDef {
    /// The key view it varies (the shape must have a contour there).
    pub view: String,
    /// Parameter name → key value; several: a combination drawing, which
    /// corrects the sum of its parameters' own variants.
    pub at: OrderedMap<f64>,
    /// SVG path data of the contour (one subpath, as the shape's contours).
    pub contour: String,
    /// Shown or not at these values. Default: as in the rest drawing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hidden: Option<bool>,
}

/// A key view's paint order at parameters' key values:
/// `(at: {"tongue_out": 1.0}, order: ["teeth_lower", "lip_lower", "tongue"])`,
/// shape names back to front (those the variant's drawing shows; others
/// keep the view's `order`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariantOrderDef {
    /// Parameter name → key value; several: a combination's order.
    pub at: OrderedMap<f64>,
    /// Shape names, back to front.
    pub order: Vec<String>,
}

/// A part's turn: `(part: "Head", yaw: 30.0)`, degrees, relative to its
/// parent (the model or the part around it). Its runtime form is
/// [`crate::math::part_turn::SceneTurn`] ([`PartTurnDef::to_turn`]).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartTurnDef {
    /// The part's group path (one of `parts`).
    pub part: String,
    /// Pitch offset, degrees. Default: 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub pitch: f64,
    /// Yaw offset, degrees. Default: 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub yaw: f64,
    /// Roll about the pivot, degrees, counter-clockwise on screen. Default: 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub roll: f64,
    /// Where the part meets its parent, model space. Default: where its
    /// drawings meet the parent's other shapes' in the key views (a head's
    /// neck, an arm's shoulder; see `math::part_turn::default_pivot`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pivot: Option<(f64, f64, f64)>,
}

/// A parameter driving an angle of a part's turn:
/// `(parameter: "head_yaw", part: "Head", angle: Yaw, scale: 1.0)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BindingDef {
    /// The parameter's name.
    pub parameter: String,
    /// The part's group path.
    pub part: String,
    /// The angle driven.
    pub angle: TurnAngle,
    /// Degrees per unit of the parameter. Default: 1.
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub scale: f64,
}

/// An angle of a part's turn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TurnAngle {
    /// Its pitch.
    Pitch,
    /// Its yaw.
    Yaw,
    /// Its roll.
    Roll,
}
