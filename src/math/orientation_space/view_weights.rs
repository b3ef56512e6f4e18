//! The styles a shape's blended drawing is painted in, and their weights:
//! what its per-view style ([`crate::math::view_style`]) is blended with.
//!
//! A node reads one drawing of the shape: a key view's own (also through a
//! reverse or a pole rotation, which take their source view's style), its
//! twin's at a symmetric model's mirror (which brings the twin's style in
//! that view), or one filled in from other nodes (step 4), which is made of
//! theirs with the weights that filled it in. There are 2V style slots
//! for V key views: slot k the shape's own style in view k, slot V + k its
//! twin's. The weights at an orientation are the node weights of
//! [`OrientationSpace::blend_at`] passed through that: the contour's
//! weights, so each key view shows exactly its own style, and its mirror
//! the twin's.

use super::*;

impl OrientationSpace {
    /// Shape `shape`'s weight of each style slot (2V entries for V key
    /// views: its own style in each, then its twin's; summing to the
    /// blend's total) for the node weights `blend`.
    pub fn style_weights(&self, shape: usize, blend: &Blend) -> Vec<f64> {
        let mut weights = vec![0.0; 2 * self.layout.keys.len()];
        let space = &self.shapes[shape];
        for (node, w) in blend.entries() {
            let Some(slot) = space.slots.get(node) else {
                continue;
            };
            for &(view, s) in space.sources.get(slot.drawing).into_iter().flatten() {
                if let Some(total) = weights.get_mut(view) {
                    *total += w * s;
                }
            }
        }
        weights
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOLERANCE: f64 = 1e-9;

    fn square(size: f64, dx: f64) -> Vec<DVec2> {
        (0..8)
            .map(|i| {
                let a = i as f64 / 8.0 * TAU;
                DVec2::new(dx + size * a.cos(), size * a.sin())
            })
            .collect()
    }

    fn drawn(points: Vec<DVec2>) -> Option<KeyDrawing> {
        Some(KeyDrawing {
            points,
            hidden: false,
        })
    }

    /// Front (0, 0), side (0, 90°), top (90°, 0): one shape drawn in all
    /// three, one drawn in the front and top only.
    fn space() -> OrientationSpace {
        let views = [
            Orientation::from_degrees(0.0, 0.0),
            Orientation::from_degrees(0.0, 90.0),
            Orientation::from_degrees(90.0, 0.0),
        ];
        let all = ShapeViews {
            variants: Vec::new(),
            drawings: vec![
                drawn(square(1.0, 0.0)),
                drawn(square(0.5, 0.0)),
                drawn(square(0.8, 0.0)),
            ],
            symmetric: false,
            closed: true,
            anchored: true,
            opaque: true,
        };
        let two = ShapeViews {
            variants: Vec::new(),
            drawings: vec![drawn(square(0.3, 0.2)), None, drawn(square(0.3, 0.1))],
            ..all.clone()
        };
        OrientationSpace::build(&views, &[all, two]).unwrap()
    }

    #[test]
    fn each_key_view_weighs_only_itself_there() {
        let space = space();
        for (view, o) in [(0, (0.0, 0.0)), (1, (0.0, 90.0)), (2, (89.999, 0.0))] {
            let blend = space.blend_at(Orientation::from_degrees(o.0, o.1));
            let weights = space.style_weights(0, &blend);
            for (k, w) in weights.iter().enumerate() {
                let expected = if k == view { 1.0 } else { 0.0 };
                assert!((w - expected).abs() < 1e-3, "view {view}: {weights:?}");
            }
        }
    }

    #[test]
    fn halfway_between_two_key_views_weighs_each_one_half() {
        let space = space();
        let blend = space.blend_at(Orientation::from_degrees(0.0, 45.0));
        let weights = space.style_weights(0, &blend);
        assert!((weights[0] - 0.5).abs() < TOLERANCE, "{weights:?}");
        assert!((weights[1] - 0.5).abs() < TOLERANCE, "{weights:?}");
        assert!(weights[2].abs() < TOLERANCE, "{weights:?}");
    }

    #[test]
    fn the_reverse_of_a_view_takes_that_views_style() {
        let space = space();
        // The back (0, 180°) is the reverse of the front.
        let blend = space.blend_at(Orientation::from_degrees(0.0, 180.0));
        let weights = space.style_weights(0, &blend);
        assert!((weights[0] - 1.0).abs() < TOLERANCE, "{weights:?}");
    }

    #[test]
    fn a_view_the_shape_is_missing_from_is_made_of_the_views_it_is_drawn_in() {
        let space = space();
        let blend = space.blend_at(Orientation::from_degrees(0.0, 90.0));
        let weights = space.style_weights(1, &blend);
        assert!(weights[1].abs() < TOLERANCE, "{weights:?}");
        let sum: f64 = weights.iter().sum();
        assert!((sum - 1.0).abs() < TOLERANCE, "{weights:?}");
    }
}
