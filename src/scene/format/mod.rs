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

mod animation;
mod orientation_rules;
mod physics;
mod shape;
mod timeline;
mod tracking;
pub use animation::*;
pub use orientation_rules::*;
pub use physics::*;
pub use shape::*;
pub use timeline::*;
pub use tracking::*;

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
    /// Secondary motion: pendulums hung from points of the model, writing
    /// parameters or part turns. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub physics: Vec<PhysicsDef>,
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
    /// How face tracking drives the model (`relief live`). Default: the
    /// head turns the model, parameters found by name (docs/live.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracking: Option<TrackingDef>,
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
    /// The drawing's paint order at parameters' key values, where it
    /// differs from `order` (the tongue over the lower teeth when it sticks
    /// out): each pair of shapes listed there in the other order than in
    /// `order` swaps once its channel's weight reaches ½ (see
    /// [`VariantOrderDef`]). Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub variant_orders: Vec<VariantOrderDef>,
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

fn is_zero(x: &f64) -> bool {
    *x == 0.0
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
