//! Shapes alone on a symmetric model (no mirror image, see
//! [`super::mirror_twins`]): their drawing and depth at each mirrored view.
//!
//! At the mirror m = (θ, −ψ) of key view k the model shows every other
//! shape as its twin's drawing at k, mirrored: the model seen from the
//! other side. A lone shape L (an off-centre lock) has no such drawing —
//! its own, mirrored, would put it on the other side of the face, and
//! between the views it would slide across. So at m, L is what its *own*
//! drawings say it looks like from there: a small planar patch lying on
//! the model, placed at its own 3D anchor (its drawings' centres alone, no
//! mirror), turned with the model.
//!
//! **The patch.** Take L's drawing at its nearest drawn view d (the key
//! view whose direction is closest to m's), with samples at offsets uᵢ from
//! its centre and the camera frame (r, u, b) of d. The patch's point for
//! offset u is X(u) = r·uₓ + u·u_y + b·(g·u): the drawing, tilted in depth by
//! the gradient g. Every other view v that draws L sees its samples at
//! P_v X(uᵢ) from its centre, which is linear in g; g is their least-squares
//! fit (with a small ridge, so a direction no view sees stays flat):
//!
//! ```text
//! g = argmin Σ_v Σᵢ |β_v (g·uᵢ) − (p_vᵢ − c_v − P_v(r uᵢₓ + u uᵢ_y))|² + λ|g|²,
//! β_v = P_v b
//! ```
//!
//! At m the samples are P_m X(uᵢ) about P_m(anchor) (plus the drawing's
//! residual at d): a lock drawn at the front and at three-quarter turns on
//! the surface it was drawn on, foreshortened as the two drawings say, on
//! its own side. Its variants' differences are carried by the same linear
//! map A = P_m·[X(e₁) X(e₂)], it is painted in d's style, and it is hidden
//! at m when the patch faces away from m (the far side of the head), shown
//! as at d otherwise.
//!
//! **Depth.** At m, L keeps its place in depth among the units of its
//! level it overlaps at d: its depth there is its depth at d moved by the
//! mean change, from d to m, of theirs (see [`CarriedDepth`]); where it
//! overlaps none it keeps its own depth at k, as every unit at a mirror.
//!
//! Rejected: carrying L's drawing at d by the affine map that best takes
//! its neighbours' drawings at d to theirs at m (measured on the test
//! portrait: a lock at the temple, carried with the head's outline, left
//! the head at yaw 42°: outlines are silhouettes, not marks on the
//! surface, and the far side's squeeze is not affine); filling L in from
//! its own drawings at the other nodes, as for a shape missing from a view
//! (the nearest are the front and the side's reverse, 138° away, whose
//! blend puts an off-centre lock near the middle); holding it in its part's
//! frame (a part is painted in its own drawings, mirrored at m).

use super::*;
use crate::math::paint_order::{CarriedDepth, shown_drawings_overlap};

/// A lone shape's carried drawing at one mirrored node.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct CarriedDrawing {
    /// The key view it is carried from (its nearest drawn view).
    pub(super) from: usize,
    /// The linear part of the map that carries its drawing there (image
    /// plane), which carries its variants' differences too.
    pub(super) linear: DMat2,
    /// Its samples at the node, in correspondence with its drawings.
    pub(super) points: Vec<DVec2>,
    /// Its patch faces the node's viewer.
    pub(super) facing: bool,
}

/// A lone shape's carried drawing at each base node (`None` but at the
/// mirrors of a symmetric model's key views).
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct LoneCarry {
    pub(super) at: Vec<Option<CarriedDrawing>>,
}

/// Relative weight of the ridge λ that keeps a direction no view sees flat.
const RIDGE: f64 = 1e-3;

/// The key view nearest `node` (largest cosine between the view
/// directions) among those where `shape` is drawn.
fn nearest_drawn(layout: &NodeLayout, shape: &ShapeViews, node: Orientation) -> Option<usize> {
    let direction = node.basis().back;
    (0..layout.keys.len())
        .filter(|&k| shape.drawings[k].is_some())
        .max_by(|&a, &b| {
            let (ca, cb) = (
                layout.keys[a].basis().back.dot(direction),
                layout.keys[b].basis().back.dot(direction),
            );
            ca.total_cmp(&cb).then(b.cmp(&a))
        })
}

/// A lone shape's patch (see the module docs): the frame of view d and
/// the depth gradient g.
struct Patch {
    basis: crate::math::orientation::ViewBasis,
    gradient: DVec2,
}

impl Patch {
    /// The patch's 3D offset for drawing offset `u` at d.
    fn point(&self, u: DVec2) -> DVec3 {
        self.basis.right * u.x + self.basis.up * u.y + self.basis.back * self.gradient.dot(u)
    }

    /// The fit of g from every view drawing the shape but d.
    fn fit(keys: &[Orientation], shape: &ShapeViews, d: usize) -> Option<Self> {
        let at_d = shape.drawings[d].as_ref()?;
        let basis = keys[d].basis();
        let centre = bounding_box_center(&at_d.points);
        let offsets: Vec<DVec2> = at_d.points.iter().map(|p| *p - centre).collect();
        let (mut normal, mut rhs) = (DMat2::ZERO, DVec2::ZERO);
        for (v, drawing) in shape.drawings.iter().enumerate() {
            let Some(drawing) = drawing.as_ref().filter(|_| v != d) else {
                continue;
            };
            if drawing.points.len() != offsets.len() {
                continue;
            }
            let view = keys[v].basis();
            let beta = view.project(basis.back);
            let c = bounding_box_center(&drawing.points);
            for (u, p) in offsets.iter().zip(&drawing.points) {
                let flat = view.project(basis.right * u.x + basis.up * u.y);
                let r = *p - c - flat;
                let b2 = beta.length_squared();
                normal += DMat2::from_cols(*u * (b2 * u.x), *u * (b2 * u.y));
                rhs += *u * beta.dot(r);
            }
        }
        let lambda = RIDGE * 0.5 * (normal.x_axis.x + normal.y_axis.y) + f64::MIN_POSITIVE;
        let regularised = normal + DMat2::IDENTITY * lambda;
        let gradient = if regularised.determinant().abs() > 0.0 {
            regularised.inverse() * rhs
        } else {
            DVec2::ZERO
        };
        Some(Self {
            basis,
            gradient: if gradient.is_finite() {
                gradient
            } else {
                DVec2::ZERO
            },
        })
    }
}

/// Every lone shape's carried drawings (`None` for the others).
pub(super) fn carry_lone_shapes(
    layout: &NodeLayout,
    shapes: &[ShapeViews],
    paint: &PaintOrder,
) -> Vec<Option<LoneCarry>> {
    let Some(twins) = paint
        .mirror
        .as_ref()
        .filter(|_| layout.mirrors == Mirrors::Model)
    else {
        return vec![None; shapes.len()];
    };
    let mirror_nodes: Vec<usize> = layout
        .base
        .iter()
        .enumerate()
        .filter(|(_, (_, p))| matches!(p, Provenance::Mirror(_)))
        .map(|(n, _)| n)
        .collect();
    (0..shapes.len())
        .map(|l| {
            if !twins.is_lone(l) {
                return None;
            }
            // Its own anchor: its drawings alone, no mirror.
            let anchor = own_anchor(l, shapes, &layout.keys, l, &[]).ok()?;
            let mut at = vec![None; layout.base.len()];
            for &n in &mirror_nodes {
                let node = layout.base[n].0.orientation;
                let Some(d) = nearest_drawn(layout, &shapes[l], node) else {
                    continue;
                };
                let (Some(drawing), Some(patch)) = (
                    shapes[l].drawings[d].as_ref(),
                    Patch::fit(&layout.keys, &shapes[l], d),
                ) else {
                    continue;
                };
                let there = node.basis();
                let centre_d = bounding_box_center(&drawing.points);
                // The drawing's own offset from its anchor at d, kept.
                let residual = centre_d - layout.keys[d].basis().project(anchor.position);
                let centre = there.project(anchor.position) + residual;
                let (x, y) = (patch.point(DVec2::X), patch.point(DVec2::Y));
                let linear = DMat2::from_cols(there.project(x), there.project(y));
                let facing = x.cross(y).normalize_or_zero().dot(there.back) > 0.0;
                at[n] = Some(CarriedDrawing {
                    from: d,
                    linear,
                    points: drawing
                        .points
                        .iter()
                        .map(|p| centre + linear * (*p - centre_d))
                        .collect(),
                    facing,
                });
            }
            Some(LoneCarry { at })
        })
        .collect()
}

/// The depths the lone shapes carry to the mirror nodes (see the module
/// docs): for each lone shape with a carried drawing at node n, the units
/// of its level (the shapes and parts directly in its part, or at the top)
/// whose shown drawings at d overlap its own there (`shown[s][k]`: shape
/// s's drawing in key view k, when shown).
pub(super) fn carried_depths(
    shapes: &[ShapeViews],
    paint: &PaintOrder,
    carried: &[Option<LoneCarry>],
    shown: &[Vec<Option<ShownDrawing>>],
) -> Vec<CarriedDepth> {
    let part_of = |s: usize| paint.shape_parts.get(s).copied().flatten();
    let lone = |s: usize| paint.mirror.as_ref().is_some_and(|m| m.is_lone(s));
    // Whether part q lies in part p (or is it).
    let within = |mut q: usize, p: usize| {
        for _ in 0..=paint.part_parents.len() {
            if q == p {
                return true;
            }
            match paint.part_parents.get(q).copied().flatten() {
                Some(parent) => q = parent,
                None => return false,
            }
        }
        false
    };
    let mut out = Vec::new();
    for (l, carry) in carried.iter().enumerate() {
        let Some(carry) = carry else { continue };
        let level = part_of(l);
        // The units beside it: (unit index, its member shapes).
        let mut units: Vec<(usize, Vec<usize>)> = (0..shapes.len())
            .filter(|&s| s != l && part_of(s) == level)
            .map(|s| (s, vec![s]))
            .collect();
        for (q, parent) in paint.part_parents.iter().enumerate() {
            if *parent != level {
                continue;
            }
            let members = (0..shapes.len())
                .filter(|&s| part_of(s).is_some_and(|p| within(p, q)))
                .collect();
            units.push((shapes.len() + q, members));
        }
        for (n, drawing) in carry.at.iter().enumerate() {
            let Some(drawing) = drawing else { continue };
            let d = drawing.from;
            let Some(own) = shown.get(l).and_then(|v| v.get(d)).and_then(Option::as_ref) else {
                continue;
            };
            let with: Vec<usize> = units
                .iter()
                .filter(|(_, members)| {
                    members.iter().any(|&s| {
                        !lone(s)
                            && shown
                                .get(s)
                                .and_then(|v| v.get(d))
                                .and_then(Option::as_ref)
                                .is_some_and(|other| shown_drawings_overlap(own, other))
                    })
                })
                .map(|(u, _)| *u)
                .collect();
            if !with.is_empty() {
                out.push(CarriedDepth {
                    node: n,
                    unit: l,
                    from: d,
                    with,
                });
            }
        }
    }
    out
}
