//! The model's entities and what they carry.
//!
//! A scene spawns one root entity ([`crate::model::ReliefScene`]) whose
//! children are its [`KeyView`]s, [`ShadingMaterial`]s and [`Shape`]s; each
//! shape's children are its [`ShapeContour`]s (one per view it is drawn in)
//! and its [`ShadingConstraint`]s. Components below the line "computed" are
//! written by the model systems, never by hand.

use crate::math::DVec2;
use crate::math::contour_path::ContourPath;
use crate::math::contour_sampling::SampledContour;
use crate::math::normal_field::FieldConstraint;
use crate::math::orientation::Orientation;
use crate::math::orientation_range::OrientationRange;
use crate::math::orientation_space::{BoundingSphere, OrientationSpace};
use crate::scene::color::Color;
use crate::scene::format::{ConstraintKind, Effect, FillRule};
use bevy::prelude::*;

/// A key view: the artist drew the model as seen from this orientation.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct KeyView {
    /// Position in the scene's view list; contours refer to views by it.
    pub index: usize,
    /// The orientation, radians.
    pub orientation: Orientation,
}

/// A material that shapes are filled with.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct ShadingMaterial {
    /// The base colour.
    pub base_color: Color,
    /// The shading effect.
    pub effect: Effect,
}

/// One shape of the model.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct Shape {
    /// Position in the scene's shape list (the tie-break of the depth order).
    pub index: usize,
    /// Filled region (true) or open stroke.
    pub closed: bool,
    /// A closed shape's inside is painted (false: only its outline).
    pub filled: bool,
    /// An open shape is also filled, as if closed by a straight line.
    pub open_fill: bool,
    /// Which points of a self-intersecting contour are inside.
    pub fill_rule: FillRule,
    /// Left/right symmetric (gains mirrored views).
    pub symmetric: bool,
    /// Has a 3D anchor (false: placed by 2D interpolation only).
    pub anchored: bool,
    /// Samples per contour.
    pub samples: usize,
}

impl Shape {
    /// Whether its inside is painted ([`crate::scene::format::paints_fill`]).
    pub fn paints_fill(&self) -> bool {
        crate::scene::format::paints_fill(self.closed, self.filled, self.open_fill)
    }
}

/// The region a shape shows, as a boolean expression of shapes by file index.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct ShapeBoolean(pub crate::math::boolean_region::BooleanExpr);

/// Fur over a shape (its parameters as in the scene file).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct Fur(pub crate::scene::format::FurDef);

/// The material entity a shape is filled with.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct ShapeMaterial(pub Entity);

/// An outline stroke around a shape.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Outline {
    /// Width, in `units`.
    pub width: f32,
    /// Stroke colour.
    pub color: Color,
    /// Pixels (any zoom) or model units (scales with the drawing).
    pub units: crate::scene::format::StrokeUnits,
}

/// A shape's contour in one key view (a child of the shape).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct ShapeContour {
    /// Index of the key view it is drawn in.
    pub view: usize,
    /// The drawn cubic Bézier path.
    pub path: ContourPath,
    /// Drawn but not shown in that view.
    pub hidden: bool,
}

/// A shading-constraint curve inside a shape (a child of the shape).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct ShadingConstraint {
    /// Index of the key view it is drawn in.
    pub view: usize,
    /// Ridge, valley, bump or dent.
    pub kind: ConstraintKind,
    /// The curve.
    pub path: ContourPath,
    /// Strength of the effect.
    pub strength: f64,
}

/// The orientation the model is shown at (on the scene root). Default: front.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct ModelOrientation(pub Orientation);

impl Default for ModelOrientation {
    fn default() -> Self {
        Self(Orientation::FRONT)
    }
}

/// Where the model may be turned (on the scene root), from the scene's
/// `range`: the orientation is clamped to it before posing, unless the
/// root's [`BeyondRange`] says to derive.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct SceneRange(pub OrientationRange);

/// What posing does with an orientation outside the [`SceneRange`] (on
/// the scene root). Default: clamp.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BeyondRange {
    /// Move the orientation to the range's nearest edge: a turn stops there.
    #[default]
    Clamp,
    /// Pose it from the derived views, as Rivers et al. do.
    Derive,
}

/// The camera's roll about the view axis, radians, counter-clockwise on
/// screen (on the scene root): the third orientation channel, which turns
/// the whole image and leaves the 2.5D pose alone. Default: 0.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct ModelRoll(pub f64);

// ---- computed ----

/// A shape's contours sampled and in correspondence, one slot per key view.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct SampledContours(pub Vec<Option<SampledContour>>);

/// The orientation space of a scene (on the scene root), with the shape
/// entities in the order the space indexes them.
#[derive(Component, Clone, Debug)]
pub struct ModelSpace {
    /// Key and derived views, triangulated.
    pub space: OrientationSpace,
    /// Shape entity of each space shape index.
    pub shapes: Vec<Entity>,
    /// The scene's view rules, by space shape index.
    pub rules: crate::math::view_rules::ViewRules,
    /// The drawings the space was built from, by space shape index: an
    /// edit copies only the edited shapes' drawings again, not every one
    /// (the price: the samples are held twice, here and in the space).
    pub inputs: Vec<crate::math::orientation_space::ShapeViews>,
}

/// A shape at the current orientation.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct ShapePose {
    /// The final contour, model units, y up.
    pub points: Vec<DVec2>,
    /// Unit outward normals of `points`.
    pub normals: Vec<DVec2>,
    /// Image-space centre.
    pub center: DVec2,
    /// Depth of the anchor; larger is nearer.
    pub depth: f64,
    /// Shown at this orientation.
    pub visible: bool,
    /// How much of it is painted, in [0, 1] (a shape an expression reveals
    /// fades in; see [`crate::math::pose::PosedShape::opacity`]).
    pub opacity: f64,
}

/// A boolean shape's region at the current orientation (computed).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct BooleanFill {
    /// Closed contours, non-zero rule (outer counter-clockwise, holes clockwise).
    pub region: crate::math::boolean_region::Region,
    /// The shape keeps its own normal field, masked (intersection,
    /// difference); else the region shades as one (union).
    pub masks: bool,
}

/// The visible shapes of a scene, back (drawn first) to front (on the scene root).
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct DrawOrder(pub Vec<Entity>);

/// A sphere holding the model's image at every orientation (on the scene
/// root): the framing of every camera that shows it.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct ModelBounds(pub BoundingSphere);

/// A shape's shading constraints placed on its current pose (computed):
/// what the normal field adds to the contour's samples.
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct PlacedConstraints(pub Vec<FieldConstraint>);

/// The model's parts and its key views' drawn orders, by shape index (on the root).
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct ScenePaintOrder(pub crate::math::paint_order::PaintOrder);

/// The scene's own part turns (on the root), as written: what the timeline's
/// follow-through starts from where a part's keys leave a channel unkeyed
/// ([`super::PartTurns`] holds the turns of the moment).
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct SceneTurns(pub Vec<crate::math::part_turn::SceneTurn>);

/// The model's overlap and visibility rules, by shape index (on the root).
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct SceneViewRules(pub crate::math::view_rules::ViewRules);
