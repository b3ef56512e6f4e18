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
//! 2. **Mirrors** (only when some shape is `symmetric`): a key view at
//!    (θ, ψ) gives (θ, −ψ) where no node is yet, and that mirror its reverse.
//!    A symmetric shape's drawing there is its drawing flipped horizontally;
//!    other shapes are interpolated there (step 4). (At pitch 0 the mirror of
//!    a side view is its reverse, which is exact for all shapes and so wins.)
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
//! head. At any orientation the visibility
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
use super::paint_order::{DepthOrder, NodeDepths, PaintOrder, ShownDrawing};
use super::polygon::bounding_box_center;
use super::triangulation::{Blend, OrientationTriangulation};
use super::{DMat2, DVec2, DVec3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt;

/// Spacing of the rotated copies of a pole view, in degrees.
pub const POLE_ROW_STEP_DEGREES: f64 = 10.0;

/// A blended visibility at or above this shows the shape.
pub const VISIBILITY_THRESHOLD: f64 = 0.5;

/// Two nodes closer than this (radians) are the same orientation.
pub const SAME_NODE_TOLERANCE: f64 = 1e-9;

/// One key drawing of a shape: its sampled contour in one key view.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyDrawing {
    /// The contour's samples, already in correspondence with the shape's other views.
    pub points: Vec<DVec2>,
    /// Drawn but hidden in this view: it shapes the interpolation, but is not shown here.
    pub hidden: bool,
}

/// Everything the orientation space needs to know about one shape.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeViews {
    /// One entry per key view; `None` where the shape is not drawn in that view.
    pub drawings: Vec<Option<KeyDrawing>>,
    /// Left/right symmetric: mirrored views may be derived from it.
    pub symmetric: bool,
    /// Closed contour (cyclic correspondence) or open stroke.
    pub closed: bool,
}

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

/// Why an orientation space cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub enum SpaceError {
    /// No key view at all.
    NoViews,
    /// Two key views at the same orientation.
    CoincidentViews(usize, usize),
    /// A shape drawn in no view.
    ShapeNotDrawn(usize),
    /// A shape's drawings have different sample counts.
    SampleCountMismatch(usize),
    /// The drawing list of a shape does not have one entry per view.
    WrongDrawingCount(usize),
}

impl fmt::Display for SpaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoViews => write!(f, "the model has no view"),
            Self::CoincidentViews(a, b) => write!(f, "views {a} and {b} have the same orientation"),
            Self::ShapeNotDrawn(s) => write!(f, "shape {s} is drawn in no view"),
            Self::SampleCountMismatch(s) => {
                write!(f, "shape {s} has contours with different sample counts")
            }
            Self::WrongDrawingCount(s) => {
                write!(f, "shape {s} does not list one drawing slot per view")
            }
        }
    }
}

impl std::error::Error for SpaceError {}

/// A drawing of a shape, relative to its centre.
#[derive(Clone, Debug, PartialEq)]
struct Drawing {
    /// Samples minus the bounding-box centre.
    offsets: Vec<DVec2>,
    /// Centre minus the projected anchor.
    residual: DVec2,
}

/// How a node reads a shape's drawing: `linear · drawing[map(i)]`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Slot {
    drawing: usize,
    linear: DMat2,
    map: IndexMap,
    visibility: f64,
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
        let layout = NodeLayout::build(views, shapes.iter().any(|s| s.symmetric))?;
        let anchors = placement_anchors(&layout.keys, shapes, paint)?;
        let built = shapes
            .iter()
            .enumerate()
            .map(|(s, shape)| ShapeSpace::build(&layout, s, shape, anchors[s]))
            .collect::<Result<_, _>>()?;
        let mut space = Self {
            layout,
            shapes: built,
            order: DepthOrder::default(),
        };
        space.order = space.depth_order_of(shapes, paint);
        Ok(space)
    }

    /// Brings the space up to date after the drawings of the shapes listed in
    /// `changed` changed. When the views, the number of shapes and whether
    /// any is symmetric are as before, only those shapes (and the other
    /// shapes of their parts, whose shared anchor moved) are rebuilt — the
    /// nodes and their triangulation do not depend on the drawings;
    /// otherwise everything is. The depth order is always computed anew.
    /// The result equals [`Self::build_ordered`]'s.
    pub fn update(
        &mut self,
        views: &[Orientation],
        shapes: &[ShapeViews],
        paint: &PaintOrder,
        changed: &[usize],
    ) -> Result<(), SpaceError> {
        let same_layout = shapes.len() == self.shapes.len()
            && self
                .layout
                .matches(views, shapes.iter().any(|s| s.symmetric));
        if !same_layout {
            *self = Self::build_ordered(views, shapes, paint)?;
            return Ok(());
        }
        let anchors = placement_anchors(&self.layout.keys, shapes, paint)?;
        for s in 0..shapes.len() {
            if changed.contains(&s) || anchors[s] != self.shapes[s].anchor {
                self.shapes[s] = ShapeSpace::build(&self.layout, s, &shapes[s], anchors[s])?;
            }
        }
        self.order = self.depth_order_of(shapes, paint);
        Ok(())
    }

    /// Every unit's depth at every node (see [`super::paint_order`]).
    fn depth_order_of(&self, shapes: &[ShapeViews], paint: &PaintOrder) -> DepthOrder {
        let nodes: Vec<(Orientation, NodeDepths)> = self
            .layout
            .base
            .iter()
            .map(|(node, provenance)| {
                let how = match *provenance {
                    Provenance::Key(k) => NodeDepths::Key(k),
                    Provenance::Mirror(source) | Provenance::Pole { source, .. } => {
                        NodeDepths::Corrected(source)
                    }
                    Provenance::Reverse(source) => NodeDepths::Negated(source),
                };
                (node.orientation, how)
            })
            .collect();
        let shown: Vec<Vec<Option<ShownDrawing>>> = shapes
            .iter()
            .map(|shape| {
                shape
                    .drawings
                    .iter()
                    .map(|d| {
                        d.as_ref().filter(|d| !d.hidden).map(|d| ShownDrawing {
                            points: &d.points,
                            closed: shape.closed,
                        })
                    })
                    .collect()
            })
            .collect();
        // A part sorts at its outermost part's anchor, which its shapes move on.
        let mut unit_anchors: Vec<DVec3> = self.shapes.iter().map(|s| s.anchor.position).collect();
        for p in 0..paint.part_parents.len() {
            let outer = paint.outermost_of_part(p);
            let anchor = (0..shapes.len())
                .find(|&s| paint.outermost_part(s) == Some(outer))
                .map_or(DVec3::ZERO, |s| self.shapes[s].anchor.position);
            unit_anchors.push(anchor);
        }
        DepthOrder::build(paint, &self.layout.keys, &shown, &unit_anchors, &nodes)
    }

    /// The depths and levels the pose sorts with.
    pub fn depth_order(&self) -> &DepthOrder {
        &self.order
    }

    /// All nodes, seam copies included, in triangulation order.
    pub fn nodes(&self) -> &[Node] {
        &self.layout.nodes
    }

    /// The Delaunay triangulation of the nodes' (yaw, pitch) positions.
    pub fn triangulation(&self) -> &OrientationTriangulation {
        &self.layout.triangulation
    }

    /// Number of shapes.
    pub fn shape_count(&self) -> usize {
        self.shapes.len()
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
            .map(|shape| {
                let reach = shape
                    .drawings
                    .iter()
                    .map(|d| {
                        let extent = d.offsets.iter().map(|o| o.length()).fold(0.0, f64::max);
                        d.residual.length() + extent
                    })
                    .fold(0.0, f64::max);
                (shape.anchor.position - center).length() + reach
            })
            .fold(0.0, f64::max);
        BoundingSphere { center, radius }
    }

    /// Node weights at an orientation (normalised first).
    pub fn blend_at(&self, orientation: Orientation) -> Blend {
        let o = orientation.normalized();
        self.layout.triangulation.blend(DVec2::new(o.yaw, o.pitch))
    }

    /// Shape `shape` blended with `blend` and placed for `orientation`.
    pub fn blend_shape(
        &self,
        shape: usize,
        blend: &Blend,
        orientation: Orientation,
    ) -> BlendedShape {
        let mut offsets = Vec::new();
        let placed = self.blend_shape_into(shape, blend, orientation, &mut offsets);
        BlendedShape { offsets, ..placed }
    }

    /// [`Self::blend_shape`] with the offsets written into `offsets`
    /// (resized; no allocation once it is large enough); the returned
    /// shape's own `offsets` are empty.
    pub fn blend_shape_into(
        &self,
        shape: usize,
        blend: &Blend,
        orientation: Orientation,
        offsets: &mut Vec<DVec2>,
    ) -> BlendedShape {
        let space = &self.shapes[shape];
        offsets.clear();
        offsets.resize(space.samples, DVec2::ZERO);
        let (residual, visibility) =
            accumulate(&space.drawings, &space.slots, blend.entries(), offsets);
        let basis = orientation.normalized().basis();
        let anchor = space.anchor.position;
        BlendedShape {
            offsets: Vec::new(),
            center: basis.project(anchor) + residual,
            depth: basis.depth(anchor),
            visibility,
        }
    }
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

/// The nodes of the space and their triangulation. They depend only on the
/// key views and on whether any shape is symmetric, not on the drawings.
#[derive(Clone, Debug)]
struct NodeLayout {
    keys: Vec<Orientation>,
    mirrors: bool,
    /// The base nodes (no seam copies), each with how it was made; a node's
    /// source always comes before it.
    base: Vec<(Node, Provenance)>,
    /// All nodes: the base ones, then their copies at yaw −2π, then at +2π.
    nodes: Vec<Node>,
    triangulation: OrientationTriangulation,
}

impl NodeLayout {
    fn build(views: &[Orientation], mirrors: bool) -> Result<Self, SpaceError> {
        if views.is_empty() {
            return Err(SpaceError::NoViews);
        }
        let keys: Vec<Orientation> = views.iter().map(|v| v.normalized()).collect();
        for i in 0..keys.len() {
            for j in i + 1..keys.len() {
                if same_position(keys[i], keys[j]) {
                    return Err(SpaceError::CoincidentViews(i, j));
                }
            }
        }
        let mut layout = Self {
            keys: keys.clone(),
            mirrors,
            base: Vec::new(),
            nodes: Vec::new(),
            triangulation: OrientationTriangulation::new(Vec::new()),
        };
        for (k, &orientation) in keys.iter().enumerate() {
            layout.push(orientation, NodeKind::Key(k), Provenance::Key(k));
        }
        layout.add_reverses(0);
        if mirrors {
            let first_mirror = layout.base.len();
            for (k, key) in keys.iter().enumerate() {
                let target = Orientation {
                    pitch: key.pitch,
                    yaw: wrap_angle(-key.yaw),
                };
                if layout.find(target).is_none() {
                    layout.push(target, NodeKind::Mirror, Provenance::Mirror(k));
                }
            }
            layout.add_reverses(first_mirror);
        }
        layout.add_pole_rows();
        let base: Vec<Node> = layout.base.iter().map(|(n, _)| *n).collect();
        let mut nodes = base.clone();
        for shift in [-TAU, TAU] {
            nodes.extend(base.iter().map(|n| Node {
                orientation: Orientation {
                    yaw: n.orientation.yaw + shift,
                    ..n.orientation
                },
                seam_copy: true,
                ..*n
            }));
        }
        layout.triangulation =
            OrientationTriangulation::new(nodes.iter().map(|n| position(n.orientation)).collect());
        layout.nodes = nodes;
        Ok(layout)
    }

    /// Whether this layout is the one `build(views, mirrors)` would make.
    fn matches(&self, views: &[Orientation], mirrors: bool) -> bool {
        self.mirrors == mirrors
            && self.keys.len() == views.len()
            && self
                .keys
                .iter()
                .zip(views)
                .all(|(a, b)| same_position(*a, b.normalized()))
    }

    fn find(&self, o: Orientation) -> Option<usize> {
        self.base
            .iter()
            .position(|(n, _)| same_position(n.orientation, o))
    }

    fn push(&mut self, orientation: Orientation, kind: NodeKind, provenance: Provenance) {
        self.base.push((
            Node {
                orientation,
                kind,
                seam_copy: false,
            },
            provenance,
        ));
    }

    /// Adds the reverse of every base node from index `first` on.
    fn add_reverses(&mut self, first: usize) {
        for n in first..self.base.len() {
            let target = self.base[n].0.orientation.reversed();
            if self.find(target).is_none() {
                self.push(target, NodeKind::Reverse, Provenance::Reverse(n));
            }
        }
    }

    fn add_pole_rows(&mut self) {
        let steps = (360.0 / POLE_ROW_STEP_DEGREES).round() as usize;
        for pole in [FRAC_PI_2, -FRAC_PI_2] {
            let sources: Vec<usize> = (0..self.base.len())
                .filter(|&n| (self.base[n].0.orientation.pitch - pole).abs() < SAME_NODE_TOLERANCE)
                .collect();
            if sources.is_empty() {
                continue;
            }
            for j in 0..steps {
                let yaw = wrap_angle(-PI + TAU * j as f64 / steps as f64);
                let target = Orientation { pitch: pole, yaw };
                if self.find(target).is_some() {
                    continue;
                }
                let distance = |n: usize| wrap_angle(yaw - self.base[n].0.orientation.yaw).abs();
                let source = sources
                    .iter()
                    .copied()
                    .min_by(|&a, &b| distance(a).total_cmp(&distance(b)))
                    .unwrap_or(sources[0]);
                let from = self.base[source].0.orientation.yaw;
                let angle = pole_image_rotation(pole, from, from + wrap_angle(yaw - from));
                self.push(
                    target,
                    NodeKind::PoleRotation,
                    Provenance::Pole { source, angle },
                );
            }
        }
    }
}

/// One shape's data across all nodes.
#[derive(Clone, Debug)]
struct ShapeSpace {
    drawings: Vec<Drawing>,
    /// One per node of the space.
    slots: Vec<Slot>,
    anchor: Anchor,
    samples: usize,
}

impl ShapeSpace {
    /// The shape's slot at every node of `layout` (steps 1–5 of the module docs).
    fn build(
        layout: &NodeLayout,
        index: usize,
        shape: &ShapeViews,
        anchor: Anchor,
    ) -> Result<Self, SpaceError> {
        let mut build = ShapeBuild::new(index, shape, &layout.keys, anchor)?;
        let mut states: Vec<State> = Vec::with_capacity(layout.base.len());
        for &(_, provenance) in &layout.base {
            let state = match provenance {
                Provenance::Key(k) => match &shape.drawings[k] {
                    Some(drawing) => State::Own(Slot {
                        // Drawings are stored in view order, skipping views without one.
                        drawing: shape.drawings[..k].iter().filter(|d| d.is_some()).count(),
                        linear: DMat2::IDENTITY,
                        map: IndexMap::identity(build.samples),
                        visibility: if drawing.hidden { 0.0 } else { 1.0 },
                    }),
                    None => ABSENT,
                },
                Provenance::Mirror(source) => match (shape.symmetric, states[source]) {
                    (true, State::Own(slot)) => State::Own(build.mirrored(slot)),
                    (true, other) => other,
                    (false, _) => State::Missing(None),
                },
                // Shown from the other side: what the source view hid behind
                // other shapes, the depth order now decides.
                Provenance::Reverse(source) => match states[source] {
                    State::Own(slot) => State::Own(Slot {
                        visibility: 1.0,
                        ..build.mirrored(slot)
                    }),
                    State::Missing(_) => State::Missing(Some(1.0)),
                },
                Provenance::Pole { source, angle } => match states[source] {
                    State::Own(slot) => State::Own(build.rotated(slot, angle)),
                    other => other,
                },
            };
            states.push(state);
        }
        let base_slots = build.fill(layout, &states);
        let slots = (0..3).flat_map(|_| base_slots.iter().copied()).collect();
        Ok(Self {
            drawings: build.drawings,
            slots,
            anchor: build.anchor,
            samples: build.samples,
        })
    }
}

/// Adds Σ w · slot's drawing into `offsets`; returns the blended (residual, visibility).
fn accumulate(
    drawings: &[Drawing],
    slots: &[Slot],
    entries: impl Iterator<Item = (usize, f64)>,
    offsets: &mut [DVec2],
) -> (DVec2, f64) {
    let mut residual = DVec2::ZERO;
    let mut visibility = 0.0;
    for (node, weight) in entries {
        let slot = slots[node];
        let drawing = &drawings[slot.drawing];
        let linear = slot.linear * weight;
        slot.map.add_mapped(linear, &drawing.offsets, offsets);
        residual += linear * drawing.residual;
        visibility += weight * slot.visibility;
    }
    (residual, visibility)
}

fn same_position(a: Orientation, b: Orientation) -> bool {
    (a.yaw - b.yaw).abs() < SAME_NODE_TOLERANCE && (a.pitch - b.pitch).abs() < SAME_NODE_TOLERANCE
}

fn position(o: Orientation) -> DVec2 {
    DVec2::new(o.yaw, o.pitch)
}

struct ShapeBuild {
    drawings: Vec<Drawing>,
    anchor: Anchor,
    samples: usize,
    closed: bool,
    /// Points of the reference contour (the first drawn view), for re-indexing mirrors.
    reference: Vec<DVec2>,
}

/// Each shape's own least-squares anchor (see [`super::anchor`]).
fn own_anchor(
    index: usize,
    shape: &ShapeViews,
    keys: &[Orientation],
) -> Result<Anchor, SpaceError> {
    if shape.drawings.len() != keys.len() {
        return Err(SpaceError::WrongDrawingCount(index));
    }
    let observations: Vec<_> = shape
        .drawings
        .iter()
        .zip(keys)
        .filter_map(|(d, key)| {
            d.as_ref()
                .map(|d| (key.basis(), bounding_box_center(&d.points)))
        })
        .collect();
    if observations.is_empty() {
        return Err(SpaceError::ShapeNotDrawn(index));
    }
    Ok(solve_anchor(&observations))
}

/// The anchor every shape moves on: its own, or, in a part, the mean of the
/// own anchors of all shapes of its outermost part (Rivers et al. §5.2).
fn placement_anchors(
    keys: &[Orientation],
    shapes: &[ShapeViews],
    paint: &PaintOrder,
) -> Result<Vec<Anchor>, SpaceError> {
    let own: Vec<Anchor> = shapes
        .iter()
        .enumerate()
        .map(|(s, shape)| own_anchor(s, shape, keys))
        .collect::<Result<_, _>>()?;
    let mut sums = vec![(DVec3::ZERO, 0usize); paint.part_parents.len()];
    for (s, anchor) in own.iter().enumerate() {
        if let Some(p) = paint.outermost_part(s) {
            sums[p].0 += anchor.position;
            sums[p].1 += 1;
        }
    }
    Ok((0..shapes.len())
        .map(|s| match paint.outermost_part(s) {
            Some(p) => Anchor {
                position: sums[p].0 / sums[p].1 as f64,
                ..own[s]
            },
            None => own[s],
        })
        .collect())
}

impl ShapeBuild {
    fn new(
        index: usize,
        shape: &ShapeViews,
        keys: &[Orientation],
        anchor: Anchor,
    ) -> Result<Self, SpaceError> {
        if shape.drawings.len() != keys.len() {
            return Err(SpaceError::WrongDrawingCount(index));
        }
        let drawn: Vec<(usize, &KeyDrawing)> = shape
            .drawings
            .iter()
            .enumerate()
            .filter_map(|(k, d)| d.as_ref().map(|d| (k, d)))
            .collect();
        let Some(&(_, first)) = drawn.first() else {
            return Err(SpaceError::ShapeNotDrawn(index));
        };
        let samples = first.points.len();
        if samples == 0 || drawn.iter().any(|(_, d)| d.points.len() != samples) {
            return Err(SpaceError::SampleCountMismatch(index));
        }
        let centers: Vec<DVec2> = drawn
            .iter()
            .map(|(_, d)| bounding_box_center(&d.points))
            .collect();
        let drawings = drawn
            .iter()
            .zip(&centers)
            .map(|((k, d), c)| Drawing {
                offsets: d.points.iter().map(|p| *p - *c).collect(),
                residual: *c - keys[*k].basis().project(anchor.position),
            })
            .collect();
        Ok(Self {
            drawings,
            anchor,
            samples,
            closed: shape.closed,
            reference: first.points.clone(),
        })
    }

    /// The points a slot reads (relative to the centre).
    fn read(&self, slot: &Slot) -> Vec<DVec2> {
        remap(&self.drawings[slot.drawing].offsets, slot.linear, slot.map)
    }

    /// The slot seen through a horizontal mirror, re-indexed to match the reference.
    fn mirrored(&self, slot: Slot) -> Slot {
        let current = self.read(&slot);
        let map = best_index_map(
            &current,
            MIRROR_X,
            self.closed,
            &self.reference,
            self.closed,
        );
        Slot {
            drawing: slot.drawing,
            linear: MIRROR_X * slot.linear,
            map: slot.map.after(map),
            visibility: slot.visibility,
        }
    }

    /// The slot rotated by `angle` in the image plane, re-indexed to keep screen angles.
    fn rotated(&self, slot: Slot, angle: f64) -> Slot {
        let map = if self.closed {
            let shift = (-angle / TAU * self.samples as f64).round() as i64;
            slot.map.after(IndexMap::shifted(shift, self.samples))
        } else {
            slot.map
        };
        Slot {
            drawing: slot.drawing,
            linear: rotation_matrix(angle) * slot.linear,
            map,
            visibility: slot.visibility,
        }
    }

    /// Interpolates the shape where it has no drawing of its own (step 4)
    /// and returns its slot at every base node.
    fn fill(&mut self, layout: &NodeLayout, states: &[State]) -> Vec<Slot> {
        let placeholder = Slot {
            drawing: 0,
            linear: DMat2::IDENTITY,
            map: IndexMap::identity(self.samples),
            visibility: 0.0,
        };
        let mut slots: Vec<Slot> = states
            .iter()
            .map(|s| {
                if let State::Own(slot) = s {
                    *slot
                } else {
                    placeholder
                }
            })
            .collect();
        let own: Vec<usize> = (0..states.len())
            .filter(|&n| matches!(states[n], State::Own(_)))
            .collect();
        if own.len() == states.len() {
            return slots;
        }
        // Own nodes plus their seam copies.
        let mut positions = Vec::with_capacity(own.len() * 3);
        let mut owners = Vec::with_capacity(own.len() * 3);
        for &n in &own {
            let o = layout.base[n].0.orientation;
            for shift in [0.0, -TAU, TAU] {
                positions.push(DVec2::new(o.yaw + shift, o.pitch));
                owners.push(n);
            }
        }
        let triangulation = OrientationTriangulation::new(positions);
        for (n, state) in states.iter().enumerate() {
            let State::Missing(fixed) = *state else {
                continue;
            };
            let blend = triangulation.blend(position(layout.base[n].0.orientation));
            let mut offsets = vec![DVec2::ZERO; self.samples];
            // Blends only own nodes, whose slots and drawings stay as they are here.
            let (residual, blended_visibility) = accumulate(
                &self.drawings,
                &slots,
                blend.entries().map(|(i, w)| (owners[i], w)),
                &mut offsets,
            );
            self.drawings.push(Drawing { offsets, residual });
            slots[n] = Slot {
                drawing: self.drawings.len() - 1,
                linear: DMat2::IDENTITY,
                map: IndexMap::identity(self.samples),
                visibility: fixed.unwrap_or(blended_visibility),
            };
        }
        slots
    }
}
