//! Beyond the drawings: the depth order and the visibility held from the
//! nearest orientation of the drawn (and mirrored) views' hull; the
//! geometry carries on — below and above the drawn pitches along the drawn
//! views' own gradient, past the last side from the derived views.
//!
//! **Order and visibility.** Below a head drawn from the front, one side
//! and above, or past its last side, the nearest nodes are derived ones: a
//! reverse view's order is the drawing's seen from behind (the face over
//! the eyes), and blending towards it, across a triangle that spans the
//! back of the head, paints the face over the eyes long before the reverse
//! itself. What the artist drew nearest is the best guess of what covers
//! what there, so beyond the hull H ([`super::node_layout::HeldHull`]: the
//! pitch interval and yaw arc of the drawn and mirrored views,
//! [`crate::math::orientation_range::OrientationRange::of_views`] without a
//! margin) an orientation o takes its depths and visibilities from the
//! blend at o* = H's nearest orientation, mixed with its own blend by the
//! hold weight h(d) of its distance d past H (the larger of its yaw's and
//! its pitch's, radians, as a range's margin is per axis):
//!
//! ```text
//! depth, visibility at o = h·(blend at o*) + (1 − h)·(blend at o)
//! h(d) = 1                       for 0 < d ≤ reach  (20°, the default range's margin)
//!        1 − (d − reach)/d_out   up to reach + d_out (20°), then 0
//! ```
//!
//! As o leaves H, o* is o, so the order is continuous at H's edge. Inside H
//! nothing changes, the default range's margin holds the order at its edge
//! entirely, and a model turned further (a wider margin, `--beyond
//! derive`) comes back to its derived views' order — from behind, the
//! reverse's order is the right one — within another 20°. A model whose
//! derived views are declared good (`range: Everywhere`) holds nothing
//! ([`OrientationSpace::set_holds_beyond_hull`]).
//!
//! **Drawings.** Below (or above) the drawn pitches the nearest derived
//! node is the top's reverse, 145° of yaw away, and its blend turns a
//! chin-up into a blob of hair over the eyes. There each shape keeps its
//! drawing at o′, the orientation at the hull's nearest pitch (same yaw),
//! and its place goes on as it came:
//!
//! ```text
//! centre(o) = centre of [G(o′) + G_d(o′) − G_d(r)],   offsets(o) = offsets of G(o′)
//! ```
//!
//! with G the model's own blend, G_d the drawn nodes' blend (their own
//! triangulation, linear past it), r the reflection of o through o′ (no
//! farther than the reach: a straight line goes astray beyond): what moves
//! from the top view to the front moves on as far, the eyes up the face
//! under a chin-up, the nose more. Measured on the test portrait against
//! the 3D sketch it was drawn from (the shapes' mean overlap with their
//! true outlines, `tests/relief/portrait.rs`): at pitch −20, 62 % (derived
//! views: 11 %; shapes held at o′ and moved by the anchors alone: 22 %;
//! every sample extrapolated, shapes too: 59 %, but thin locks poked past
//! the crown); between two drawn views, at yaw 20, 65 %. The drawings'
//! hold is the pitch's distance past H's alone, reaching 0 over 70° past
//! the reach, so turning further never jumps: the two guesses part ways,
//! and a short ramp would move a shape by their difference in a few
//! degrees. Past the last side the geometry stays the derived views' (an
//! extrapolation in yaw, measured 45 % against 27 % there, parted from
//! the derived views so fast beyond the range that a model turned on
//! round, `--beyond derive`, moved 4 % of its size per 2°).
//!
//! Rejected for the order: the blend of the drawn nodes alone at o* (in
//! H's corners, outside the drawn nodes' triangles, it differs from the
//! model's own blend there, so the order jumped at H's edge); holding the
//! order of the nearest drawn *view* (a jump wherever the nearest view
//! changes).

use super::*;

/// How far past the hull the order is held entirely (radians: 20°, the
/// default range's margin).
pub const HELD_REACH: f64 = 20.0 * PI / 180.0;

/// Beyond the reach the order's hold falls back to 0 over this distance
/// (radians: 20°).
pub const ORDER_RAMP_OUT: f64 = 20.0 * PI / 180.0;

/// Beyond the reach the drawings' hold falls back to 0 over this distance
/// (radians: 70°, so 90° past the hull they are the derived views' again):
/// the two guesses part ways fast, and a short ramp would move a shape by
/// their difference in a few degrees.
pub const DRAWINGS_RAMP_OUT: f64 = 70.0 * PI / 180.0;

/// The weights the depth order and the visibility are blended with at one
/// orientation: `hold` times the blend at the hull's nearest orientation,
/// and 1 − `hold` times the orientation's own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrderBlend {
    /// The node weights at the hull's nearest orientation.
    pub held: Blend,
    /// The orientation's own node weights.
    pub own: Blend,
    /// h, in [0, 1], for the order and the visibility; 0 inside the hull.
    pub hold: f64,
    /// h for the drawings, in [0, 1]; 0 inside the hull.
    pub hold_drawings: f64,
    /// The weights the drawings are extrapolated with beyond the hull:
    /// the blend at the nearest orientation plus the drawn nodes' change
    /// from its reflection to it; the orientation's own inside it.
    pub drawings: [(usize, f64); 9],
}

impl OrderBlend {
    /// The orientation's own blend, unheld.
    pub fn own(blend: &Blend) -> Self {
        let [a, b, c] = blend.0;
        let none = (a.0, 0.0);
        Self {
            held: *blend,
            own: *blend,
            hold: 0.0,
            hold_drawings: 0.0,
            drawings: [a, b, c, none, none, none, none, none, none],
        }
    }

    /// The (node, weight) pairs, held then own, each scaled (some may weigh 0).
    pub fn pairs(&self) -> [(usize, f64); 6] {
        let (h, o) = (self.held.0, self.own.0);
        let k = self.hold;
        [
            (h[0].0, k * h[0].1),
            (h[1].0, k * h[1].1),
            (h[2].0, k * h[2].1),
            (o[0].0, (1.0 - k) * o[0].1),
            (o[1].0, (1.0 - k) * o[1].1),
            (o[2].0, (1.0 - k) * o[2].1),
        ]
    }

    /// The entries with non-zero weight.
    pub fn entries(&self) -> impl Iterator<Item = (usize, f64)> {
        self.pairs().into_iter().filter(|(_, w)| *w != 0.0)
    }

    /// Whether it is the orientation's own blend (nothing held).
    pub fn is_own(&self) -> bool {
        self.hold == 0.0 && self.hold_drawings == 0.0
    }
}

thread_local! {
    /// A shape's own offsets beyond the hull, per thread (allocated once).
    static HELD_OFFSETS: std::cell::RefCell<Vec<DVec2>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// The hold weight h(d) for a distance `d` past the hull, held entirely up
/// to `reach` and back to 0 over `ramp` (see the module docs).
pub fn hold_weight(d: f64, reach: f64, ramp: f64) -> f64 {
    if d.is_nan() || d <= 0.0 {
        0.0
    } else if d <= reach {
        1.0
    } else {
        (1.0 - (d - reach) / ramp).max(0.0)
    }
}

impl OrientationSpace {
    /// Whether the space holds the order and the drawings beyond the drawn
    /// views' hull (true when built; a model whose every view reads well,
    /// a range `Everywhere`, turns off).
    pub fn set_holds_beyond_hull(&mut self, holds: bool) {
        self.holds = holds;
    }

    /// The weights the depth order and the visibility are blended with at
    /// `orientation`, whose own node weights are `blend` (see the module docs).
    pub fn order_blend_at(&self, orientation: Orientation, blend: &Blend) -> OrderBlend {
        let held = &self.layout.held;
        let o = orientation.normalized();
        let inside = held.hull.clamp(o);
        // As far past as the farther of the two: a range's margin is per axis.
        let d = wrap_angle(o.yaw - inside.yaw)
            .abs()
            .max((o.pitch - inside.pitch).abs());
        let hold = hold_weight(d, HELD_REACH, ORDER_RAMP_OUT);
        // The drawings: past the hull's pitches only (see the module docs).
        let level = Orientation {
            pitch: o.pitch.clamp(held.hull.pitch.0, held.hull.pitch.1),
            ..o
        };
        let below = o.pitch - level.pitch;
        let hold_drawings = hold_weight(below.abs(), HELD_REACH, DRAWINGS_RAMP_OUT);
        if !self.holds || (hold == 0.0 && hold_drawings == 0.0) {
            return OrderBlend::own(blend);
        }
        let held_blend = self.blend_at(inside);
        // G(o) = G(o′) + G_d(o′) − G_d(r): o′ at the hull's nearest pitch,
        // r its reflection (no farther than the reach: a straight line goes
        // astray beyond), G_d the drawn nodes' own blend.
        let back = Orientation {
            pitch: level.pitch - below.clamp(-HELD_REACH, HELD_REACH),
            ..o
        };
        let [x, y, z] = self.blend_at(level).0;
        let none = (x.0, 0.0);
        let drawings = match (held.drawn_blend(level), held.drawn_blend(back)) {
            (Some(here), Some(there)) if hold_drawings > 0.0 => {
                let [a, b, c] = here.0;
                let minus = |(n, k): (usize, f64)| (n, -k);
                let [u, v, w] = there.0;
                [x, y, z, a, b, c, minus(u), minus(v), minus(w)]
            }
            _ => [x, y, z, none, none, none, none, none, none],
        };
        OrderBlend {
            held: held_blend,
            own: *blend,
            hold,
            hold_drawings,
            drawings,
        }
    }

    /// Shape `shape` posed at `orientation` with `order`
    /// ([`Self::order_blend_at`]): past the hull's pitches its drawing at
    /// the nearest drawn pitch, its centre carried on along the drawn
    /// nodes' gradient (by `order.hold_drawings`), placed by the anchor at
    /// `orientation`; its visibility held like its depth; inside the hull
    /// exactly [`Self::blend_shape_expressed_into`] with `order.own`.
    pub fn blend_shape_beyond_into(
        &self,
        shape: usize,
        order: &OrderBlend,
        orientation: Orientation,
        weights: &[f64],
        offsets: &mut Vec<DVec2>,
    ) -> BlendedShape {
        let h = order.hold_drawings;
        if order.is_own() || h == 0.0 {
            let own =
                self.blend_shape_expressed_into(shape, &order.own, orientation, weights, offsets);
            if order.is_own() {
                return own;
            }
            return BlendedShape {
                visibility: self.shape_visibility(shape, order.entries(), weights),
                ..own
            };
        }
        // The shape as drawn at the nearest drawn pitch; its place goes on
        // along the drawn nodes' gradient (a residual alone).
        let level = order.drawings[..3]
            .iter()
            .copied()
            .filter(|(_, k)| *k != 0.0);
        let at_level = self.blend_shape_weighted_into(shape, level, orientation, weights, offsets);
        let gradient = order.drawings[3..]
            .iter()
            .copied()
            .filter(|(_, k)| *k != 0.0);
        let held_centre = at_level.center + self.blended_residual(shape, gradient, weights);
        let centre = if h == 1.0 {
            held_centre
        } else {
            HELD_OFFSETS.with_borrow_mut(|own_offsets| {
                let own = self.blend_shape_expressed_into(
                    shape,
                    &order.own,
                    orientation,
                    weights,
                    own_offsets,
                );
                for (o, mine) in offsets.iter_mut().zip(own_offsets.iter()) {
                    *o = *mine * (1.0 - h) + *o * h;
                }
                own.center * (1.0 - h) + held_centre * h
            })
        };
        BlendedShape {
            offsets: Vec::new(),
            center: centre,
            depth: at_level.depth,
            visibility: self.shape_visibility(shape, order.entries(), weights),
        }
    }

    /// Σ w·(the slot's residual plus its channels' weighted differences')
    /// over `entries`: the part of a blended centre the drawings give.
    fn blended_residual(
        &self,
        shape: usize,
        entries: impl Iterator<Item = (usize, f64)>,
        weights: &[f64],
    ) -> DVec2 {
        let space = &self.shapes[shape];
        let mut residual = DVec2::ZERO;
        for (node, w) in entries {
            let Some(slot) = space.slots.get(node) else {
                continue;
            };
            let Some(drawing) = space.drawings.get(slot.drawing) else {
                continue;
            };
            let linear = slot.linear * w;
            residual += linear * drawing.residual;
            for (delta, &c) in drawing.deltas.iter().zip(&space.channels) {
                let channel = weights.get(c).copied().unwrap_or(0.0);
                if channel != 0.0 {
                    residual += linear * (channel * delta.residual);
                }
            }
        }
        residual
    }

    /// Shape `shape`'s visibility blended with `entries` (node, weight),
    /// with the expression's channel `weights` (empty: at rest), as
    /// [`Self::blend_shape_expressed_into`] blends it.
    pub fn shape_visibility(
        &self,
        shape: usize,
        entries: impl Iterator<Item = (usize, f64)>,
        weights: &[f64],
    ) -> f64 {
        let space = &self.shapes[shape];
        let mut visibility = 0.0;
        for (node, w) in entries {
            let Some(slot) = space.slots.get(node) else {
                continue;
            };
            visibility += w * slot.visibility;
            if !slot.varies || weights.is_empty() {
                continue;
            }
            let Some(drawing) = space.drawings.get(slot.drawing) else {
                continue;
            };
            for (delta, &c) in drawing.deltas.iter().zip(&space.channels) {
                let channel = weights.get(c).copied().unwrap_or(0.0);
                if channel != 0.0 {
                    visibility += w * channel * delta.visibility;
                }
            }
        }
        if weights.is_empty() {
            visibility
        } else {
            visibility.clamp(0.0, 1.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn degrees(d: f64) -> f64 {
        d.to_radians()
    }

    #[test]
    fn the_hold_is_whole_past_the_hull_up_to_the_reach_and_fades_beyond() {
        let (reach, ramp) = (HELD_REACH, ORDER_RAMP_OUT);
        assert_eq!(hold_weight(0.0, reach, ramp), 0.0);
        assert_eq!(hold_weight(degrees(0.1), reach, ramp), 1.0);
        assert_eq!(hold_weight(degrees(2.0), reach, ramp), 1.0);
        assert_eq!(hold_weight(degrees(20.0), reach, ramp), 1.0);
        assert!((hold_weight(degrees(30.0), reach, ramp) - 0.5).abs() < 1e-12);
        assert_eq!(hold_weight(degrees(40.0), reach, ramp), 0.0);
        assert_eq!(hold_weight(degrees(90.0), reach, ramp), 0.0);
        assert_eq!(hold_weight(f64::NAN, reach, ramp), 0.0);
        // The drawings come back to the derived views' 90° past the hull.
        let drawings = DRAWINGS_RAMP_OUT;
        assert!((hold_weight(degrees(55.0), reach, drawings) - 0.5).abs() < 1e-12);
        assert_eq!(hold_weight(degrees(90.0), reach, drawings), 0.0);
    }

    fn circle(r: f64, c: DVec2) -> Vec<DVec2> {
        (0..16)
            .map(|i| {
                let t = i as f64 / 16.0 * TAU;
                c + DVec2::new(r * t.cos(), r * t.sin())
            })
            .collect()
    }

    fn drawn(points: Vec<DVec2>) -> Option<KeyDrawing> {
        Some(KeyDrawing {
            points,
            hidden: false,
        })
    }

    /// A face and an eye drawn at the front and from above (pitch 40):
    /// below the equator the nearest derived node is the top's reverse.
    fn face_and_eye() -> OrientationSpace {
        let views = [
            Orientation::from_degrees(0.0, 0.0),
            Orientation::from_degrees(40.0, 0.0),
            Orientation::from_degrees(0.0, 60.0),
        ];
        let face = ShapeViews {
            drawings: vec![
                drawn(circle(1.0, DVec2::ZERO)),
                drawn(circle(1.0, DVec2::ZERO)),
                drawn(circle(1.0, DVec2::ZERO)),
            ],
            variants: Vec::new(),
            symmetric: false,
            closed: true,
            opaque: true,
            anchored: true,
        };
        let eye = ShapeViews {
            drawings: vec![
                drawn(circle(0.2, DVec2::new(0.3, 0.2))),
                drawn(circle(0.2, DVec2::new(0.3, -0.3))),
                drawn(circle(0.15, DVec2::new(0.6, 0.2))),
            ],
            ..face.clone()
        };
        let paint = PaintOrder {
            views: vec![vec![0, 1], vec![0, 1], vec![0, 1]],
            ..PaintOrder::default()
        };
        OrientationSpace::build_ordered(&views, &[face, eye], &paint).unwrap()
    }

    #[test]
    fn inside_the_hull_the_order_blend_is_the_orientations_own() {
        let space = face_and_eye();
        for (p, y) in [
            (0.0, 0.0),
            (20.0, 30.0),
            (40.0, 0.0),
            (0.0, 60.0),
            (10.0, 10.0),
        ] {
            let o = Orientation::from_degrees(p, y);
            let blend = space.blend_at(o);
            assert!(space.order_blend_at(o, &blend).is_own(), "({p}, {y})");
        }
    }

    #[test]
    fn below_the_hull_depths_and_visibility_are_the_nearest_drawn_orientations() {
        let space = face_and_eye();
        let below = Orientation::from_degrees(-15.0, 20.0);
        let edge = Orientation::from_degrees(0.0, 20.0);
        let order = space.order_blend_at(below, &space.blend_at(below));
        // Held entirely: the edge's own blend.
        assert_eq!(order.held, space.blend_at(edge));
        assert_eq!(order.hold, 1.0);
        assert!(!order.is_own());
        assert!(order.pairs()[3..].iter().all(|(_, w)| *w == 0.0));
        let mut depths = Vec::new();
        space
            .depth_order()
            .blended_depths_into(&order.pairs(), &mut depths);
        let shown = space.shape_visibility(1, order.entries(), &[]);
        assert!((shown - 1.0).abs() < 1e-12);
        // The eye stays over the face.
        assert!(depths[1] > depths[0], "{depths:?}");
        // Far beyond (60° below): the orientation's own order again, and
        // 90° below its own drawings.
        let far = Orientation::from_degrees(-60.0, 20.0);
        let order = space.order_blend_at(far, &space.blend_at(far));
        assert_eq!(order.hold, 0.0);
        assert!(order.hold_drawings > 0.0);
        let mut off = space.clone();
        off.set_holds_beyond_hull(false);
        assert!(off.order_blend_at(below, &off.blend_at(below)).is_own());
    }
}
