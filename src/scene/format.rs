//! The scene file format, version 1 (`*.scene.ron`), as typed values.
//!
//! Documented for users in `docs/scene-format.md`. Angles are degrees;
//! drawings are SVG path data in model units, y up. Optional fields have the
//! defaults stated on each; the saver omits fields that hold their default.

use super::color::Color;
pub use super::effect::{Effect, HatchSpace, Pattern};
pub use super::fur::FurDef;
use super::ordered_map::OrderedMap;
use super::timeline_format::{direction_key_list, key_list};
use serde::{Deserialize, Serialize};

/// The format version this build reads and writes.
pub const SCENE_FORMAT_VERSION: u32 = 1;

/// Samples per contour when a scene does not say (the paper's choice).
pub const DEFAULT_SAMPLES: usize = 500;

/// A whole scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneDef {
    /// Format version; must be [`SCENE_FORMAT_VERSION`].
    pub version: u32,
    /// Display name of the model. Default: empty.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub name: String,
    /// Samples per contour for every shape that does not set its own. Default: 500.
    #[serde(
        default = "default_samples",
        skip_serializing_if = "is_default_samples"
    )]
    pub samples: usize,
    /// The key views, at least one.
    pub views: Vec<ViewDef>,
    /// Named materials that shapes refer to.
    #[serde(default)]
    pub materials: Vec<MaterialDef>,
    /// The shapes, in painter's order for equal depths (earlier is behind).
    #[serde(default)]
    pub shapes: Vec<ShapeDef>,
    /// The groups that are *parts*, as paths of group names joined by `/`
    /// (`"Head/RightEye"`): a part's shapes move on one anchor (the mean of
    /// theirs), sort against the rest as one unit and keep their own order
    /// inside it. Groups not listed only organise. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parts: Vec<String>,
    /// The model is left/right symmetric about its plane x = 0: every key
    /// view gains its mirror (pitch, −yaw) where no view is drawn, and each
    /// shape shows there as its twin's mirrored drawing, at its twin's depth
    /// (see `pairs`). Default: false.
    #[serde(default, skip_serializing_if = "is_false")]
    pub mirror: bool,
    /// Mirror twins given by hand: pairs of shape names or of group paths,
    /// over those found by name (`LeftEye` ↔ `RightEye`, `ear_l` ↔ `ear_r`).
    /// Only read when `mirror` is set. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pairs: Vec<(String, String)>,
    /// The orientations the model turns to; beyond them renders clamp to
    /// the range. Default: `Drawn(margin: 20.0)`.
    #[serde(default, skip_serializing_if = "RangeDef::is_default")]
    pub range: RangeDef,
    /// Expression parameters (blink, mouth open, smile): shapes' `variants`
    /// are drawn at their key values. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<ParameterDef>,
    /// Parts turned relative to their parent (a head looking round). Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub turns: Vec<PartTurnDef>,
    /// Parameters that drive a part's turn (`head_yaw` → Head's yaw). Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub bindings: Vec<BindingDef>,
    /// "A above B" over a region of orientations, honoured over the anchors
    /// and the drawn orders. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub overlaps: Vec<OverlapDef>,
    /// Shapes or groups shown or hidden over a region of orientations.
    /// Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub visibility: Vec<VisibilityDef>,
    /// Sets of shapes or groups of which exactly one is shown at every
    /// orientation (checked against the visibility rules). Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub complementary: Vec<Vec<String>>,
    /// Where two overlapping units that swap order between two views swap:
    /// where their depths cross (default), or where they overlap least
    /// along the way (experimental; see `math::swap_placement`).
    #[serde(default, skip_serializing_if = "SwapPlacement::is_crossing")]
    pub swap_placement: SwapPlacement,
    /// The light. Default: see [`LightDef`].
    #[serde(default)]
    pub light: LightDef,
    /// Animation keys. Default: none.
    #[serde(default, skip_serializing_if = "TimelineDef::is_empty")]
    pub timeline: TimelineDef,
    /// How shapes are shaded: the normal field and the reference spheres.
    /// Default: a grid of 8 px cells, spheres of 256².
    #[serde(default, skip_serializing_if = "ShadingDef::is_default")]
    pub shading: ShadingDef,
}

/// A key view: a drawing of the model seen from one orientation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewDef {
    /// Unique name, used by shapes' `contours`.
    pub name: String,
    /// Degrees in [−90, 90]; positive looks from above.
    pub pitch: f64,
    /// Degrees; 0 is the front, 90 looks from +x. Any value (wrapped to [−180, 180)).
    pub yaw: f64,
    /// The drawing's paint order: shape names, back to front. At this view
    /// every two listed shapes that overlap are drawn in this order; shapes
    /// not listed (or without a contour here) are ordered by their anchors.
    /// Default: none (every shape by its anchor, as before).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub order: Vec<String>,
}

/// A material: how the inside of a shape is shaded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialDef {
    /// Unique name, used by shapes' `material`.
    pub name: String,
    /// The base colour every effect starts from.
    pub base_color: Color,
    /// The shading effect. Default: `Solid`.
    #[serde(default, skip_serializing_if = "Effect::is_solid")]
    pub effect: Effect,
}

/// One shape of the model: a filled region (or an open stroke) drawn in some views.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeDef {
    /// Unique name.
    pub name: String,
    /// Name of one of the scene's materials.
    pub material: String,
    /// A closed, filled region (true) or an open stroke (false). Default: true.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub closed: bool,
    /// A closed shape's inside is painted (true) or only its outline (false,
    /// which needs an `outline`). Default: true.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub filled: bool,
    /// An open shape (`closed: false`) is also filled, as SVG fills an open
    /// path: the region closed by the straight line from its end back to its
    /// start. Its outline stays open. Default: false.
    #[serde(default, skip_serializing_if = "is_false")]
    pub open_fill: bool,
    /// Which points a self-intersecting closed contour fills. Default: `NonZero`.
    #[serde(default, skip_serializing_if = "FillRule::is_non_zero")]
    pub fill_rule: FillRule,
    /// Left/right symmetric: its drawing at yaw −ψ is the mirror of yaw ψ. Default: false.
    #[serde(default, skip_serializing_if = "is_false")]
    pub symmetric: bool,
    /// Has a 3D anchor (true), or moves by 2D interpolation of its drawn
    /// centres only, like ears that always face the camera (false). Its
    /// depth then comes from its part or from overlap rules; a part whose
    /// shapes are all anchorless is anchorless. Default: true.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub anchored: bool,
    /// Samples per contour, overriding the scene's. Default: the scene's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<usize>,
    /// Outline stroke. Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outline: Option<OutlineDef>,
    /// View name → how that key view paints the shape, where it differs
    /// from the shape's own fill and outline; blended between views with
    /// the contour's weights. Default: none (every view as the shape).
    #[serde(default, skip_serializing_if = "OrderedMap::is_empty")]
    pub styles: OrderedMap<ViewStyleDef>,
    /// View name → SVG path data of the contour in that view (one subpath).
    /// A view not listed does not show the shape.
    pub contours: OrderedMap<String>,
    /// Views whose contour is kept for interpolation but not shown. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub hidden: Vec<String>,
    /// Its drawings at parameters' key values, each in one key view where
    /// the shape has a contour. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub variants: Vec<VariantDef>,
    /// Shading-constraint curves inside the shape. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub constraints: Vec<ConstraintDef>,
    /// Optional: fur drawn over the shape's effect. Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fur: Option<FurDef>,
    /// The region shown, as a boolean expression of closed shapes posed at
    /// the current orientation (usually naming this shape itself, e.g.
    /// `Intersection([Shape("Tongue"), Shape("Mouth")])` keeps a tongue in
    /// its mouth). An `Intersection` or `Difference` masks the shape: it
    /// keeps its own normal field, cut to the region; a `Union` shades as
    /// one new region, its field and outline taken from the union's
    /// boundary, with no seam or outline inside. Default: none (the shape's
    /// own contour).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<BooleanDef>,
    /// The groups the shape belongs to, outermost first (e.g. from SVG `<g>`
    /// elements). Those listed in the scene's `parts` hold it together with
    /// their other shapes; the others only organise. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub groups: Vec<String>,
}

/// Where the model can be turned.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum RangeDef {
    /// The drawn views (and their mirrors in a symmetric model): pitch
    /// from the lowest to the highest, yaw over the shortest arc holding
    /// them all (views at a pole count for pitch only), each widened by
    /// `margin` degrees.
    Drawn {
        /// Degrees added on every side, ≥ 0.
        margin: f64,
    },
    /// Every orientation: derived views everywhere.
    Everywhere,
    /// Explicit limits in degrees: pitch min ≤ max within [−90, 90]; yaw
    /// from `yaw.0` increasing to `yaw.1` (which may pass ±180: `(150.0,
    /// 210.0)` is the back).
    Limits {
        /// (min, max).
        pitch: (f64, f64),
        /// (from, to), going up.
        yaw: (f64, f64),
    },
}

/// The margin of the default range, degrees.
pub const DEFAULT_RANGE_MARGIN: f64 = 20.0;

impl Default for RangeDef {
    fn default() -> Self {
        Self::Drawn {
            margin: DEFAULT_RANGE_MARGIN,
        }
    }
}

impl RangeDef {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// Where order swaps between views happen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SwapPlacement {
    /// Where the blended depths cross.
    #[default]
    Crossing,
    /// Where the two overlap least along the edge of the orientation space.
    LeastOverlap,
}

impl SwapPlacement {
    fn is_crossing(&self) -> bool {
        *self == SwapPlacement::Crossing
    }
}

/// A region of orientation space, drawn on the pitch–yaw map.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum RegionDef {
    /// Every orientation.
    #[default]
    Everywhere,
    /// Inside a polygon of `(yaw, pitch)` vertices in degrees; an edge goes
    /// the short way round in yaw, so a polygon may cross the ±180° seam.
    Polygon(Vec<(f64, f64)>),
}

impl RegionDef {
    fn is_everywhere(&self) -> bool {
        *self == RegionDef::Everywhere
    }
}

/// "`above` is drawn over `below`" wherever `region` holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OverlapDef {
    /// The shape (or group) drawn over.
    pub above: String,
    /// The shape (or group) drawn under.
    pub below: String,
    /// Where the rule holds. Default: `Everywhere`.
    #[serde(default, skip_serializing_if = "RegionDef::is_everywhere")]
    pub region: RegionDef,
}

/// A visibility rule.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum VisibilityDef {
    /// `target` (a shape, or every shape of a group) is shown exactly where
    /// its `Shown` regions hold, whatever its drawings say.
    Shown {
        /// Shape name or group path.
        target: String,
        /// Where it shows.
        region: RegionDef,
    },
    /// `target` is hidden wherever `region` holds (over any `Shown`).
    Hidden {
        /// Shape name or group path.
        target: String,
        /// Where it hides.
        region: RegionDef,
    },
}

/// A region built from named shapes (see [`ShapeDef::boolean`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum BooleanDef {
    /// The region of a closed shape, by name.
    Shape(String),
    /// Where every operand is (at least one operand).
    Intersection(Vec<BooleanDef>),
    /// Where any operand is (at least one operand).
    Union(Vec<BooleanDef>),
    /// The first without the second.
    Difference(Box<BooleanDef>, Box<BooleanDef>),
}

/// The fill rule of a closed contour (as in SVG's `fill-rule`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FillRule {
    /// Inside where the contour winds around the point a non-zero number of times.
    #[default]
    NonZero,
    /// Inside where a ray from the point crosses the contour an odd number of times.
    EvenOdd,
}

impl FillRule {
    fn is_non_zero(&self) -> bool {
        *self == FillRule::NonZero
    }
}

/// An outline stroke around a shape.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutlineDef {
    /// Width, > 0, in `units`.
    pub width: f64,
    /// Stroke colour.
    pub color: Color,
    /// What the width is measured in. Default: `Pixels`.
    #[serde(default, skip_serializing_if = "StrokeUnits::is_pixels")]
    pub units: StrokeUnits,
}

/// How one key view paints a shape (see [`ShapeDef::styles`]); a field
/// left out is the shape's own.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewStyleDef {
    /// Fill colour (its alpha times `fill_opacity` is the fill's opacity).
    /// Default: the material's base colour.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fill: Option<Color>,
    /// Fill opacity in [0, 1]; 0: the inside is not painted in this view.
    /// Default: 1 where the shape is filled (`filled`, or `open_fill`), else 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fill_opacity: Option<f64>,
    /// Stroke colour (its alpha times `stroke_opacity` is the stroke's
    /// opacity). Default: the outline's colour (an open curve without an
    /// outline: the material's base colour).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke: Option<Color>,
    /// Stroke opacity in [0, 1]; 0: no stroke in this view. Default: 1
    /// where the shape has a stroke, else 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke_opacity: Option<f64>,
    /// Stroke width, ≥ 0, in the outline's `units` (pixels without an
    /// outline). Default: the outline's width (an open curve without an
    /// outline: 2 pixels; else 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke_width: Option<f64>,
}

/// The unit of an outline's width.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum StrokeUnits {
    /// Screen pixels: the same width at any zoom (hand-made scenes).
    #[default]
    Pixels,
    /// Model units: the stroke scales with the drawing, as in SVG.
    Model,
}

impl StrokeUnits {
    fn is_pixels(&self) -> bool {
        *self == StrokeUnits::Pixels
    }
}

/// A curve inside a shape that adds its own normals to the normal field (paper Fig. 9).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintDef {
    /// The view the curve is drawn in.
    pub view: String,
    /// What the curve does to the relief.
    pub kind: ConstraintKind,
    /// SVG path data, in the same units as the contours.
    pub path: String,
    /// How strongly it bends the normals; finite. Default: 1.
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub strength: f64,
}

/// The kinds of shading constraints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ConstraintKind {
    /// A raised crest along an open curve.
    Ridge,
    /// A crease along an open curve.
    Valley,
    /// A closed curve whose inside bulges out.
    Bump,
    /// A closed curve whose inside sinks in.
    Dent,
}

/// A directional light.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightDef {
    /// Direction towards the light in model space (x right, y up, z towards
    /// the front view's camera); need not be unit length, must not be zero.
    /// Default: (−0.4, 0.6, 1.0), from the upper left and in front.
    pub direction: (f64, f64, f64),
    /// Intensity, ≥ 0. Default: 1.
    #[serde(default = "one")]
    pub intensity: f64,
}

impl Default for LightDef {
    fn default() -> Self {
        Self {
            direction: (-0.4, 0.6, 1.0),
            intensity: 1.0,
        }
    }
}

/// Keys of the model's orientation over time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimelineDef {
    /// Frames per second, > 0. Default: 24.
    #[serde(default = "default_fps")]
    pub fps: f64,
    /// Length in seconds, ≥ 0. Default: 0.
    #[serde(default)]
    pub duration: f64,
    /// Pitch keys, degrees, in increasing time.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub pitch: Vec<KeyDef>,
    /// Yaw keys, degrees, in increasing time; from each key to the next
    /// along the shortest arc unless the key says `path: Unwrapped`.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub yaw: Vec<KeyDef>,
    /// Roll keys, degrees (the camera about its view axis, counter-clockwise
    /// on screen), in increasing time; interpolated as plain numbers, so a
    /// roll may wind past ±180°.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub roll: Vec<KeyDef>,
    /// Keys of the light's direction (model space), in increasing time.
    #[serde(
        default,
        with = "direction_key_list",
        skip_serializing_if = "Vec::is_empty"
    )]
    pub light: Vec<LightKeyDef>,
    /// Parameter name → its keys (values, as the parameter's), in
    /// increasing time. Default: none.
    #[serde(
        default,
        with = "crate::scene::timeline_format::parameter_key_lists",
        skip_serializing_if = "OrderedMap::is_empty"
    )]
    pub parameters: OrderedMap<Vec<KeyDef>>,
    /// Part (group path) → keys of its turn's pitch, yaw and roll,
    /// degrees, relative to its parent. Default: none.
    #[serde(default, skip_serializing_if = "OrderedMap::is_empty")]
    pub turns: OrderedMap<TurnKeysDef>,
}

/// A part turn's tracks: `(yaw: [(time: 0.0, value: 0.0), (time: 1.0, value: 40.0)])`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TurnKeysDef {
    /// Pitch offset keys, degrees.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub pitch: Vec<KeyDef>,
    /// Yaw offset keys, degrees.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub yaw: Vec<KeyDef>,
    /// Roll keys, degrees.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub roll: Vec<KeyDef>,
    /// Follow-through: seconds by which the part trails its parent's turn
    /// (and its own keys), a critically damped spring (see
    /// [`crate::math::spring`]); 0: none. Default: 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub lag: f64,
}

impl Default for TimelineDef {
    fn default() -> Self {
        Self {
            fps: default_fps(),
            duration: 0.0,
            pitch: Vec::new(),
            yaw: Vec::new(),
            roll: Vec::new(),
            light: Vec::new(),
            parameters: OrderedMap::default(),
            turns: OrderedMap::default(),
        }
    }
}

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

/// A part's turn: `(part: "Head", yaw: 30.0)`, degrees, relative to its
/// parent (the model or the part around it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl TimelineDef {
    fn is_empty(&self) -> bool {
        *self == Self::default()
    }
}

/// One key of the light's direction track (written as
/// [`super::timeline_format`] says).
pub use crate::math::timeline::DirectionKey as LightKeyDef;
/// One key of a pitch or yaw track (see [`crate::math::timeline`]).
pub use crate::math::timeline::Key as KeyDef;
pub use crate::math::timeline::{Interpolation, YawPath};

/// Whether a shape's inside is painted: a closed one when `filled`, an
/// open one when `open_fill` (the region closed by its chord).
pub fn paints_fill(closed: bool, filled: bool, open_fill: bool) -> bool {
    if closed { filled } else { open_fill }
}

impl ShapeDef {
    /// Whether its inside is painted ([`paints_fill`]).
    pub fn paints_fill(&self) -> bool {
        paints_fill(self.closed, self.filled, self.open_fill)
    }

    /// A shape called `name` of `material`, drawn in no view yet, every
    /// other field at the default a file that omits it gets (closed, filled,
    /// anchored, no outline, …): the value of
    /// `(name: NAME, material: MATERIAL, contours: {})`.
    pub fn new(name: impl Into<String>, material: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            material: material.into(),
            closed: yes(),
            filled: yes(),
            open_fill: false,
            fill_rule: FillRule::default(),
            symmetric: false,
            anchored: yes(),
            samples: None,
            outline: None,
            styles: OrderedMap::default(),
            contours: OrderedMap::default(),
            hidden: Vec::new(),
            variants: Vec::new(),
            constraints: Vec::new(),
            fur: None,
            boolean: None,
            groups: Vec::new(),
        }
    }

    /// Whether `self` differs from `was` at most in its drawings' path data
    /// (drawn in the same views, in the same order) and its groups. Every
    /// field is named, so that a new one cannot be forgotten here.
    pub fn same_but_path_data_and_groups(&self, was: &ShapeDef) -> bool {
        let ShapeDef {
            name,
            material,
            closed,
            filled,
            open_fill,
            fill_rule,
            symmetric,
            anchored,
            samples,
            outline,
            styles,
            contours,
            hidden,
            variants,
            constraints,
            fur,
            boolean,
            groups: _,
        } = self;
        *name == was.name
            && *material == was.material
            && *closed == was.closed
            && *filled == was.filled
            && *open_fill == was.open_fill
            && *fill_rule == was.fill_rule
            && *symmetric == was.symmetric
            && *anchored == was.anchored
            && *samples == was.samples
            && *outline == was.outline
            && *styles == was.styles
            && contours.len() == was.contours.len()
            && contours
                .iter()
                .zip(was.contours.iter())
                .all(|((view, _), (was_view, _))| view == was_view)
            && *hidden == was.hidden
            && *variants == was.variants
            && *constraints == was.constraints
            && *fur == was.fur
            && *boolean == was.boolean
    }

    /// The number of samples per contour for this shape in `scene`.
    pub fn sample_count(&self, scene: &SceneDef) -> usize {
        self.samples.unwrap_or(scene.samples)
    }
}

fn default_samples() -> usize {
    DEFAULT_SAMPLES
}
fn is_default_samples(n: &usize) -> bool {
    *n == DEFAULT_SAMPLES
}
fn default_fps() -> f64 {
    24.0
}
fn yes() -> bool {
    true
}
fn is_true(b: &bool) -> bool {
    *b
}
fn is_false(b: &bool) -> bool {
    !*b
}
fn one() -> f64 {
    1.0
}
fn is_one(x: &f64) -> bool {
    *x == 1.0
}

/// Scene-wide shading settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShadingDef {
    /// Where eq. 1–3 is evaluated. Default: Grid.
    #[serde(default)]
    pub normal_field: NormalFieldMode,
    /// Screen pixels per grid cell on a shape's longest side, 1 to 512;
    /// grids have 4 to 64 cells per side. Default: 8 (64 cells for 512 px,
    /// the paper's).
    #[serde(default = "default_cell_pixels")]
    pub grid_cell_pixels: f64,
    /// Largest side of a material's reference sphere in texels, 16 to 2048
    /// (each is drawn only as large as its shapes are seen, at least 32).
    /// Default: 256.
    #[serde(default = "default_sphere_size")]
    pub sphere_size: u32,
}

/// Where the normal field is evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum NormalFieldMode {
    /// At the vertices of a grid over each shape, interpolated per pixel (fast).
    #[default]
    Grid,
    /// At every pixel (the paper's baseline).
    PerPixel,
}

impl Default for ShadingDef {
    fn default() -> Self {
        Self {
            normal_field: NormalFieldMode::Grid,
            grid_cell_pixels: default_cell_pixels(),
            sphere_size: default_sphere_size(),
        }
    }
}

impl ShadingDef {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

fn default_cell_pixels() -> f64 {
    crate::math::normal_field::DEFAULT_CELL_PIXELS
}

fn default_sphere_size() -> u32 {
    256
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_shape_holds_the_defaults_of_a_file_that_names_only_the_required_fields() {
        let options = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let read: ShapeDef = options
            .from_str(r#"(name: "x", material: "clay", contours: {})"#)
            .unwrap();
        assert_eq!(ShapeDef::new("x", "clay"), read);
    }
}
