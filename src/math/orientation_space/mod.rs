//! The orientation space: key views and derived views on the (yaw, pitch)
//! plane, triangulated, with every shape's drawing at every node.
//!
//! Following Rivers et al. §5.3, the artist's key views are completed by
//! derived views, built in this order (a derived view never replaces a view
//! already at its position):
//!
//! 1. **Reverses**: every key view at (θ, ψ) gives (−θ, ψ + 180°), which
//!    sees the model from the opposite side: its image is exactly the
//!    horizontal mirror (see [`super::orientation`]), for every shape.
//! 2. **Mirrors.** In a symmetric model ([`PaintOrder::mirror`]) every key
//!    view at (θ, ψ) gives (θ, −ψ) where no key view is — *before* the
//!    reverses, so at pitch 0 a side view's mirror wins over its reverse —
//!    and each shape's drawing there is its twin's drawing in the source
//!    view flipped horizontally, at its twin's depth and visibility
//!    ([`super::mirror_twins`]), centred exactly at the twin's mirrored
//!    drawn centre (a shape its own mirror likewise); twins' anchors are
//!    solved together. A shape *alone* is carried there instead, a patch
//!    of its own drawings turned with the model ([`lone_carry`]). Without
//!    it, only when some shape is `symmetric`: after the reverses, that
//!    shape's own drawing flipped; other shapes are interpolated there
//!    (step 4).
//! 3. **Pole rows**: a node at pitch ±90° is rotated in the image plane to a
//!    row of yaws every [`POLE_ROW_STEP_DEGREES`], so that turning around the
//!    pole interpolates rotations instead of unrelated drawings. The samples
//!    are re-indexed by the rotation (shift −α·N/2π) so that sample i stays
//!    at about the same screen angle — a circle stays the same circle.
//! 4. **Fill**: where a shape has no drawing (absent from a key view, or not
//!    symmetric at a mirror), its geometry is interpolated from its *own*
//!    drawings at the other nodes — never from another shape.
//! 5. **Seam copies**: every node is repeated at yaw ± 360°, so that
//!    interpolation is continuous across yaw ±180°.
//!
//! Mirrored drawings are read backwards to stay counter-clockwise, from the
//! start offset that best matches the shape's reference contour
//! ([`super::correspondence`]).
//!
//! The nodes and their triangulation depend only on the key views (and on
//! whether any shape is symmetric); each shape's drawings at the nodes are
//! built on their own, so an edit of one shape rebuilds only that shape
//! ([`OrientationSpace::update`]).
//!
//! **Visibility.** Each node carries a visibility per shape: 1 where the shape
//! is drawn and shown, 0 where it is hidden or absent from the drawing; pole
//! rotations and symmetric mirrors keep the visibility of their source view,
//! and at mirror nodes a non-symmetric shape gets the blended visibility of
//! its own nodes. Reverse views show every shape (visibility 1): a drawing
//! leaves out what is occluded from its side, and on the opposite side the
//! depth order decides what covers what — the tail hidden behind the shell
//! in the front view shows in the back view, the eyes there fall behind the
//! head — except a drawing fully covered in its source view by the opaque
//! drawings painted over it (the far eye under the face,
//! [`super::paint_order::covered_in_view`]): it stays hidden there, and a
//! top-level unit covered entirely goes behind everything, so that the
//! reverse never paints it over what covered it. At any orientation the visibility
//! is blended with the same weights as the geometry, and the shape is shown
//! when it is at least [`VISIBILITY_THRESHOLD`] — so it is shown exactly in
//! the key views that show it, and switches over halfway between a view that
//! shows it and one that hides it.
//!
//! **Placement.** A shape's drawing at a node is stored relative to its
//! bounding-box centre c, with the residual ρ = c − P(anchor) of that centre
//! from the projected 3D anchor. At orientation o the shape is placed at
//! P(o)·anchor + Σ wᵢ ρᵢ, so key views reproduce the drawing exactly while
//! the anchor supplies the depth and the motion in between. The shapes of
//! a part (see [`super::paint_order`]) share one anchor, the mean of their
//! own, so they move together; their residuals still reproduce each drawing.

use super::anchor::{Anchor, solve_anchor};
use super::correspondence::{best_index_map, remap};
use super::index_map::IndexMap;
use super::orientation::{MIRROR_X, Orientation, pole_image_rotation, rotation_matrix, wrap_angle};
use super::paint_order::{
    DepthOrder, NodeDepths, OverlapMemo, PaintOrder, ShownDrawing, ViewCover,
};
use super::parallel::parallel_map;
use super::polygon::bounding_box_center;
use super::triangulation::{Blend, OrientationTriangulation};
use super::{DMat2, DVec2, DVec3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

mod depth_and_covers;
mod held_order;
mod lone_carry;
mod node_layout;
mod shape_blend;
mod shape_build;
mod shape_fade;
mod shape_fill;
mod shape_space;
mod shape_views;
mod space_error;
mod variant_deltas;
mod view_weights;

use crate::math::expression::Expressions;
use depth_and_covers::*;
pub use held_order::*;
use lone_carry::*;
use node_layout::*;
use shape_build::*;
pub use shape_fade::LEAST_OPACITY;
use shape_space::*;
pub use shape_views::*;
pub use space_error::SpaceError;
use variant_deltas::*;

/// Spacing of the rotated copies of a pole view, in degrees.
pub const POLE_ROW_STEP_DEGREES: f64 = 10.0;

/// A blended visibility at or above this shows the shape.
pub const VISIBILITY_THRESHOLD: f64 = 0.5;

/// Two nodes closer than this (radians) are the same orientation.
pub const SAME_NODE_TOLERANCE: f64 = 1e-9;

/// How a node came to be (for display and tests).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeKind {
    /// The artist's key view with this index.
    Key(usize),
    /// Horizontal mirror (θ, −ψ) of a key view, for symmetric shapes.
    Mirror,
    /// The reverse view (−θ, ψ + 180°) of another node.
    Reverse,
    /// A pole view rotated to another yaw.
    PoleRotation,
}

/// A point of the orientation plane with a drawing of every shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Node {
    /// Where it sits; yaw may lie outside [−π, π) for seam copies.
    pub orientation: Orientation,
    /// How it was made.
    pub kind: NodeKind,
    /// True for the copies at yaw ± 360°.
    pub seam_copy: bool,
}

/// A drawing of a shape, relative to its centre.
#[derive(Clone, Debug, PartialEq)]
struct Drawing {
    /// Samples minus the bounding-box centre.
    offsets: Vec<DVec2>,
    /// Centre minus the projected anchor.
    residual: DVec2,
    /// Per channel of the shape ([`ShapeSpace::channels`]), its difference here.
    deltas: Vec<Delta>,
}

/// How a node reads a shape's drawing: `linear · drawing[map(i)]`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Slot {
    drawing: usize,
    linear: DMat2,
    map: IndexMap,
    visibility: f64,
    /// The variants' visibility differences apply here (not where the
    /// visibility is set by a rule, as at a reverse).
    varies: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    /// A drawing of the shape's own, read through a slot.
    Own(Slot),
    /// No drawing here: the geometry is filled in (step 4), with this
    /// visibility, or the blended one when `None`.
    Missing(Option<f64>),
}

/// Absent from the drawing this node shows: hidden there.
const ABSENT: State = State::Missing(Some(0.0));

/// A shape blended at one orientation, relative to its placement.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendedShape {
    /// Contour samples relative to the shape's centre.
    pub offsets: Vec<DVec2>,
    /// Image-space centre: P(o)·anchor + blended residual.
    pub center: DVec2,
    /// b(o)·anchor; larger is nearer the viewer.
    pub depth: f64,
    /// Blended visibility in [0, 1].
    pub visibility: f64,
}

/// A sphere in model space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingSphere {
    /// Centre, model units.
    pub center: DVec3,
    /// Radius, model units.
    pub radius: f64,
}

/// Key and derived views, triangulated, with every shape's drawings.
#[derive(Clone, Debug)]
pub struct OrientationSpace {
    layout: NodeLayout,
    shapes: Vec<ShapeSpace>,
    order: DepthOrder,
    /// The drawings' overlaps at the key views, kept for [`Self::update`].
    overlaps: OverlapMemo,
    /// Per shape, per key view: its drawing there is fully covered.
    covered: Vec<Vec<bool>>,
    /// Each key view's covers, kept for [`Self::update`].
    covers: Vec<ViewCover>,
    /// The parameters and channels the shapes' variants use.
    expressions: Expressions,
    /// Each lone shape's carried drawings (see [`lone_carry`]).
    carried: Vec<Option<LoneCarry>>,
    /// Holds the order and the drawings beyond the drawn views' hull
    /// (see [`held_order`]).
    holds: bool,
    /// Each shape's reach about its anchor (see [`shape_reach`]), kept
    /// with the shape for [`Self::bounding_sphere`].
    reaches: Vec<f64>,
    /// Each shape's own anchor, kept for [`Self::update`].
    own_anchors: Vec<OwnAnchor>,
    /// Per shape, whether it fades with the expression ([`shape_fade`]).
    fading: Vec<bool>,
}

impl OrientationSpace {
    /// Builds the space from the key views' orientations and every shape's
    /// drawings, with no parts and no drawn order (depth from the anchors).
    pub fn build(views: &[Orientation], shapes: &[ShapeViews]) -> Result<Self, SpaceError> {
        Self::build_ordered(views, shapes, &PaintOrder::default())
    }

    /// Builds the space with the shapes' parts and the key views' drawn
    /// orders (see [`super::paint_order`]): a part's shapes move on the
    /// mean of their anchors, and every key view paints in its drawn order.
    pub fn build_ordered(
        views: &[Orientation],
        shapes: &[ShapeViews],
        paint: &PaintOrder,
    ) -> Result<Self, SpaceError> {
        Self::build_expressed(views, shapes, paint, Expressions::default())
    }

    /// [`Self::build_ordered`] with the shapes' variant drawings on the
    /// channels of `expressions` (see [`crate::math::expression`]): every
    /// node carries each shape's difference per channel, read through the
    /// node's slot like its drawing.
    pub fn build_expressed(
        views: &[Orientation],
        shapes: &[ShapeViews],
        paint: &PaintOrder,
        expressions: Expressions,
    ) -> Result<Self, SpaceError> {
        let layout = NodeLayout::build(views, Mirrors::of(shapes, paint))?;
        let (anchors, own_anchors) = placement_anchors(&layout, shapes, paint, &[], &[])?;
        let carried = carry_lone_shapes(&layout, shapes, paint);
        let mut overlaps = OverlapMemo::default();
        let (order, covered, covers) = ordered_and_covered(
            &layout,
            shapes,
            paint,
            &anchors,
            &mut overlaps,
            &[],
            &[],
            &carried,
        );
        // Each shape's space on its own, the shapes across the cores.
        let built = parallel_map((0..shapes.len()).collect(), |s| {
            build_shape(
                &layout,
                shapes,
                paint,
                &expressions,
                &covered,
                carried[s].as_ref(),
                s,
                anchors[s],
            )
        })
        .into_iter()
        .collect::<Result<Vec<ShapeSpace>, _>>()?;
        Ok(Self {
            layout,
            reaches: built.iter().map(shape_reach).collect(),
            own_anchors,
            shapes: built,
            order,
            overlaps,
            covered,
            covers,
            expressions,
            carried,
            holds: true,
            fading: shape_fade::fading(shapes),
        })
    }

    /// Brings the space up to date after the drawings of the shapes listed in
    /// `changed` changed. When the views, the number of shapes and the
    /// mirrors derived are as before, only those shapes are rebuilt, with
    /// the shapes whose placement anchor moved (the other shapes of their
    /// parts), whose twin changed, or whose cover at a key view changed —
    /// the nodes and their triangulation do not depend on the drawings;
    /// otherwise everything is. The depth order is always computed anew,
    /// from the overlaps at the key views of the shapes that did not change
    /// as they were and those of the changed ones tested again.
    /// The result equals [`Self::build_ordered`]'s.
    pub fn update(
        &mut self,
        views: &[Orientation],
        shapes: &[ShapeViews],
        paint: &PaintOrder,
        changed: &[usize],
    ) -> Result<(), SpaceError> {
        let same_layout = shapes.len() == self.shapes.len()
            && self.layout.matches(views, Mirrors::of(shapes, paint));
        if !same_layout {
            let expressions = std::mem::take(&mut self.expressions);
            let holds = self.holds;
            *self = Self::build_expressed(views, shapes, paint, expressions)?;
            self.holds = holds;
            return Ok(());
        }
        let (anchors, own_anchors) =
            placement_anchors(&self.layout, shapes, paint, &self.own_anchors, changed)?;
        self.own_anchors = own_anchors;
        for &s in changed {
            self.overlaps.forget(s);
        }
        // A lone shape is carried by the others: any change may move it.
        let carried = if changed.is_empty() {
            std::mem::take(&mut self.carried)
        } else {
            carry_lone_shapes(&self.layout, shapes, paint)
        };
        let (order, covered, covers) = ordered_and_covered(
            &self.layout,
            shapes,
            paint,
            &anchors,
            &mut self.overlaps,
            &self.covers,
            changed,
            &carried,
        );
        self.order = order;
        self.covers = covers;
        let twin = |s: usize| paint.mirror.as_ref().map_or(s, |m| m.shape(s));
        for s in 0..shapes.len() {
            let stale = changed.contains(&s)
                || changed.contains(&twin(s))
                || anchors[s] != self.shapes[s].anchor
                || covered[s] != self.covered[s]
                || covered[twin(s)] != self.covered[twin(s)]
                || carried[s] != self.carried.get(s).cloned().flatten();
            if stale {
                self.shapes[s] = build_shape(
                    &self.layout,
                    shapes,
                    paint,
                    &self.expressions,
                    &covered,
                    carried[s].as_ref(),
                    s,
                    anchors[s],
                )?;
                self.reaches[s] = shape_reach(&self.shapes[s]);
            }
        }
        self.carried = carried;
        self.covered = covered;
        self.fading = shape_fade::fading(shapes);
        Ok(())
    }

    /// The depths and levels the pose sorts with.
    pub fn depth_order(&self) -> &DepthOrder {
        &self.order
    }

    /// Sets the depth bumps that place swaps ([`crate::math::swap_placement`]).
    pub fn set_depth_bumps(&mut self, bumps: Vec<crate::math::paint_order::DepthBump>) {
        self.order.set_depth_bumps(bumps);
    }

    /// All nodes, seam copies included, in triangulation order.
    pub fn nodes(&self) -> &[Node] {
        &self.layout.nodes
    }

    /// The key views' (index, orientation), by increasing index (the index
    /// of the drawings in each [`ShapeViews`]).
    pub fn key_orientations(&self) -> Vec<(usize, Orientation)> {
        let mut keys: Vec<(usize, Orientation)> = self
            .layout
            .nodes
            .iter()
            .filter(|n| !n.seam_copy)
            .filter_map(|n| match n.kind {
                NodeKind::Key(k) => Some((k, n.orientation)),
                _ => None,
            })
            .collect();
        keys.sort_by_key(|(k, _)| *k);
        keys.dedup_by_key(|(k, _)| *k);
        keys
    }

    /// The Delaunay triangulation of the nodes' (yaw, pitch) positions.
    pub fn triangulation(&self) -> &OrientationTriangulation {
        &self.layout.triangulation
    }

    /// Number of shapes.
    pub fn shape_count(&self) -> usize {
        self.shapes.len()
    }

    /// The parameters and channels the variants use.
    pub fn expressions(&self) -> &Expressions {
        &self.expressions
    }

    /// Whether parameter `parameter` moves shape `shape` (some channel of
    /// its drawings depends on it).
    pub fn moved_by(&self, shape: usize, parameter: usize) -> bool {
        self.shapes[shape]
            .channels
            .iter()
            .any(|&c| self.expressions.parameters_of(c).any(|p| p == parameter))
    }

    /// The 3D anchor shape `shape` moves on (its part's, if it is in one).
    pub fn anchor(&self, shape: usize) -> Anchor {
        self.shapes[shape].anchor
    }

    /// A sphere (model space) whose orthographic image holds shape `s`'s
    /// posed contour at every orientation, for every shape.
    ///
    /// A posed point is `P·a + Σ wₖ Lₖ(rₖ + oₖ,ᵢ)` with `P` the orthographic
    /// projection, `a` the anchor, weights `wₖ ≥ 0` summing to 1 and `Lₖ`
    /// rotations or mirrors; so its distance from `P·c` is at most
    /// `|a − c| + maxₖ(|rₖ| + maxᵢ|oₖ,ᵢ|)`. The centre `c` is the middle of
    /// the anchors' bounding box; the radius is the largest such bound.
    pub fn bounding_sphere(&self) -> BoundingSphere {
        let anchors: Vec<DVec3> = self.shapes.iter().map(|s| s.anchor.position).collect();
        let Some(first) = anchors.first() else {
            return BoundingSphere {
                center: DVec3::ZERO,
                radius: 0.0,
            };
        };
        let (low, high) = anchors
            .iter()
            .fold((*first, *first), |(lo, hi), a| (lo.min(*a), hi.max(*a)));
        let center = (low + high) * 0.5;
        let radius = self
            .shapes
            .iter()
            .zip(&self.reaches)
            .map(|(shape, reach)| (shape.anchor.position - center).length() + reach)
            .fold(0.0, f64::max);
        BoundingSphere { center, radius }
    }
}

/// Shape `s`'s space, with its twin, covers and variants (and, alone,
/// its drawings `carried` to the mirrors).
#[allow(clippy::too_many_arguments)]
fn build_shape(
    layout: &NodeLayout,
    shapes: &[ShapeViews],
    paint: &PaintOrder,
    expressions: &Expressions,
    covered: &[Vec<bool>],
    carried: Option<&LoneCarry>,
    s: usize,
    anchor: Anchor,
) -> Result<ShapeSpace, SpaceError> {
    let twin = paint
        .mirror
        .as_ref()
        .map(|m| m.shape(s))
        .filter(|&t| t != s && t < shapes.len());
    let context = ShapeContext {
        twin: twin.map(|t| &shapes[t]),
        covered: &covered[s],
        twin_covered: &covered[twin.unwrap_or(s)],
        expressions,
        carried,
    };
    ShapeSpace::build(layout, s, &shapes[s], context, anchor)
}

/// How a base node was made, which says how each shape's drawing there is read.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Provenance {
    /// Key view k.
    Key(usize),
    /// The mirror of base node n.
    Mirror(usize),
    /// The reverse of base node n.
    Reverse(usize),
    /// Base node `source` rotated in the image plane by `angle`.
    Pole { source: usize, angle: f64 },
}

/// How far a shape's posed points reach from its projected anchor, at
/// most: the largest over its drawings of `|r| + maxᵢ|oᵢ|` plus each
/// channel's reach (its weight lies in [0, 1]).
fn shape_reach(shape: &ShapeSpace) -> f64 {
    shape
        .drawings
        .iter()
        .map(|d| {
            let extent = d.offsets.iter().map(|o| o.length()).fold(0.0, f64::max);
            // Channel weights lie in [0, 1]: each adds at most its reach.
            let varied: f64 = d.deltas.iter().map(Delta::reach).sum();
            d.residual.length() + extent + varied
        })
        .fold(0.0, f64::max)
}
