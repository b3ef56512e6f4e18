//! The model at one orientation: every shape blended, placed, and sorted back to front.

use super::DVec2;
use super::orientation::Orientation;
use super::orientation_space::OrientationSpace;
pub use super::paint_order::DEPTH_TIE_TOLERANCE;
use super::paint_order::SortScratch;
use super::variant_order::variant_constraints_into;
use super::view_rules::{LevelConstraint, RuleVisibility, ViewRules};

mod turned;
pub use turned::pose_model_turned_into;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_mirror;
#[cfg(test)]
mod tests_order;

/// One shape of a posed model.
#[derive(Clone, Debug, PartialEq)]
pub struct PosedShape {
    /// Index of the shape in the model (file order).
    pub shape: usize,
    /// Final contour in model units, y up.
    pub points: Vec<DVec2>,
    /// Image-space placement of the shape's centre.
    pub center: DVec2,
    /// The shape's depth among the shapes of its level (its part's, or the
    /// model's top level): its anchor's depth with the drawn order's
    /// correction, blended over the nodes; larger is nearer the viewer.
    pub depth: f64,
    /// Blended visibility in [0, 1].
    pub visibility: f64,
    /// How much of it is painted, in [0, 1]: 1 where the visibility reaches
    /// the threshold, else 0 — but a shape that only an expression shows or
    /// hides (see [`OrientationSpace::fades`]) is painted with its
    /// visibility as its opacity, so it fades in and out.
    pub opacity: f64,
}

impl PosedShape {
    /// Whether the shape is drawn at this orientation.
    pub fn visible(&self) -> bool {
        self.opacity > 0.0
    }
}

/// The whole model at one orientation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModelPose {
    /// The orientation, normalised (pitch clamped, yaw in [−π, π)).
    pub orientation: Orientation,
    /// Every shape, in file order.
    pub shapes: Vec<PosedShape>,
    /// Indices of the visible shapes, back (drawn first) to front.
    pub draw_order: Vec<usize>,
    /// Blended depth of every unit, shapes then parts (see [`super::paint_order`]).
    pub unit_depths: Vec<f64>,
    /// Buffers of the sort, kept so that posing again allocates nothing.
    pub sort_scratch: SortScratch,
    /// What the view rules say of each shape here (buffer).
    pub rule_visibility: Vec<RuleVisibility>,
    /// The overlap rules active here, as level constraints (buffer).
    pub active_overlaps: Vec<(LevelConstraint, usize)>,
    /// Per shape, the region a boolean shape shows (closed contours,
    /// non-zero), when the caller evaluated it (see
    /// [`super::boolean_region`]); empty or `None`: the shape's own contour.
    pub regions: Vec<Option<super::boolean_region::Region>>,
}

/// Poses every shape of `space` at `orientation`.
pub fn pose_model(space: &OrientationSpace, orientation: Orientation) -> ModelPose {
    let mut pose = ModelPose {
        orientation,
        ..ModelPose::default()
    };
    pose_model_into(space, orientation, &mut pose);
    pose
}

/// [`pose_model`] written into `pose`, reusing its vectors: once they have
/// held this model, posing it again allocates nothing.
pub fn pose_model_into(space: &OrientationSpace, orientation: Orientation, pose: &mut ModelPose) {
    pose_model_with_rules_into(space, &ViewRules::default(), orientation, pose);
}

/// [`pose_model_into`] under the artist's view `rules` (shape indices of
/// `space`): visibility rules override the blended visibility (to 1 or 0),
/// active overlap rules reorder the sort (see [`super::view_rules`]).
pub fn pose_model_with_rules_into(
    space: &OrientationSpace,
    rules: &ViewRules,
    orientation: Orientation,
    pose: &mut ModelPose,
) {
    pose_model_expressed_into(space, rules, orientation, &[], pose);
}

/// [`pose_model_with_rules_into`] with the expression's channel `weights`
/// ([`super::expression::Expressions::weights_into`]; empty: at rest):
/// every shape adds its variants' differences, weighted, at every node
/// (see [`super::expression`]). The depth order is the rest's.
pub fn pose_model_expressed_into(
    space: &OrientationSpace,
    rules: &ViewRules,
    orientation: Orientation,
    weights: &[f64],
    pose: &mut ModelPose,
) {
    pose_unsorted_into(space, rules, orientation, weights, &|_| false, pose);
    sort_pose(space, rules, weights, pose);
}

/// Everything of [`pose_model_expressed_into`] but the sort; the shapes
/// `elsewhere` says are posed by the caller (a turned part's) keep their
/// points and centre from before.
fn pose_unsorted_into(
    space: &OrientationSpace,
    rules: &ViewRules,
    orientation: Orientation,
    weights: &[f64],
    elsewhere: &dyn Fn(usize) -> bool,
    pose: &mut ModelPose,
) {
    let orientation = orientation.normalized();
    let blend = space.blend_at(orientation);
    // Beyond the drawn views' hull the order, the visibility and the
    // drawings are held; the anchors carry on.
    let held = space.order_blend_at(orientation, &blend);
    pose.orientation = orientation;
    pose.shapes.truncate(space.shape_count());
    for s in 0..space.shape_count() {
        if s == pose.shapes.len() {
            pose.shapes.push(PosedShape {
                shape: s,
                points: Vec::new(),
                center: DVec2::ZERO,
                depth: 0.0,
                visibility: 0.0,
                opacity: 0.0,
            });
        }
        let posed = &mut pose.shapes[s];
        posed.shape = s;
        if elsewhere(s) {
            continue;
        }
        let blended =
            space.blend_shape_beyond_into(s, &held, orientation, weights, &mut posed.points);
        for p in &mut posed.points {
            *p += blended.center;
        }
        posed.center = blended.center;
        posed.visibility = blended.visibility;
    }
    let order = space.depth_order();
    rules.visibility_into(orientation, space.shape_count(), &mut pose.rule_visibility);
    for (posed, said) in pose.shapes.iter_mut().zip(&pose.rule_visibility) {
        match said {
            RuleVisibility::Drawn => {}
            RuleVisibility::Shown => posed.visibility = 1.0,
            RuleVisibility::Hidden => posed.visibility = 0.0,
        }
    }
    order.blended_depths_into(&held.pairs(), &mut pose.unit_depths);
    for posed in &mut pose.shapes {
        posed.depth = pose.unit_depths.get(posed.shape).copied().unwrap_or(0.0);
    }
    rules.active_constraints_into(order.parts(), orientation, &mut pose.active_overlaps);
}

/// Gives every posed shape its opacity, then sorts the visible ones back
/// to front by their units' depths, under the active overlap rules and
/// the variant orders that hold at `weights`.
fn sort_pose(space: &OrientationSpace, rules: &ViewRules, weights: &[f64], pose: &mut ModelPose) {
    for posed in &mut pose.shapes {
        posed.opacity = space.opacity(posed.shape, posed.visibility);
    }
    let order = space.depth_order();
    let tag = rules.overlaps.len();
    let (parts, o) = (order.parts(), pose.orientation);
    variant_constraints_into(
        &rules.variant_orders,
        parts,
        o,
        weights,
        tag,
        &mut pose.active_overlaps,
    );
    let shapes = &pose.shapes;
    space.depth_order().draw_order_into(
        &pose.unit_depths,
        |s| shapes[s].visible(),
        &pose.active_overlaps,
        &mut pose.sort_scratch,
        &mut pose.draw_order,
    );
}

/// Unit outward normals of a polyline by central differences: the right
/// normal of pᵢ₊₁ − pᵢ₋₁ (one-sided at the ends of an open polyline). For a
/// counter-clockwise closed contour they point outward.
pub fn polyline_normals(points: &[DVec2], closed: bool) -> Vec<DVec2> {
    let mut normals = Vec::new();
    polyline_normals_into(points, closed, &mut normals);
    normals
}

/// [`polyline_normals`] written into `normals`.
pub fn polyline_normals_into(points: &[DVec2], closed: bool, normals: &mut Vec<DVec2>) {
    let n = points.len();
    normals.clear();
    if n == 0 {
        return;
    }
    let normal = |prev: DVec2, next: DVec2| {
        let d = next - prev;
        DVec2::new(d.y, -d.x).try_normalize().unwrap_or(DVec2::ZERO)
    };
    let (first, last) = if closed {
        (points[n - 1], points[0])
    } else {
        (points[0], points[n - 1])
    };
    normals.push(normal(first, points[1.min(n - 1)]));
    normals.extend(points.windows(3).map(|w| normal(w[0], w[2])));
    if n > 1 {
        normals.push(normal(points[n - 2], last));
    }
}
