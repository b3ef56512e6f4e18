//! Shapes that an expression shows or hides fade rather than pop.
//!
//! A shape's visibility blends like its geometry, and it is shown where
//! the blend reaches [`VISIBILITY_THRESHOLD`]: across orientations it
//! switches halfway between a view that shows it and one that hides it
//! (the paper's rule). A shape whose drawings are all shown or all hidden
//! at rest, and which a variant hides or shows (teeth the open mouth
//! reveals), changes visibility only with the expression; it is painted
//! with its blended visibility v as its opacity,
//!
//! `α = v` where `v ≥` [`LEAST_OPACITY`], else 0,
//!
//! so at weight w of a variant that reveals it, α = w: halfway between the
//! keys it is half there, as its contour is half way between its drawings.

use super::*;

/// Below this opacity a fading shape is not drawn at all.
pub const LEAST_OPACITY: f64 = 1.0 / 512.0;

impl ShapeViews {
    /// Whether the shape fades: its rest drawings all shown or all hidden,
    /// and some variant showing or hiding it against its view's rest.
    pub fn fades(&self) -> bool {
        let mut rest = self.drawings.iter().flatten().map(|d| d.hidden);
        let Some(first) = rest.next() else {
            return false;
        };
        rest.all(|h| h == first)
            && self.variants.iter().any(|v| {
                let at_rest = self.drawings.get(v.view).and_then(Option::as_ref);
                at_rest.is_some_and(|d| d.hidden != v.hidden)
            })
    }
}

/// Each shape's [`ShapeViews::fades`].
pub(super) fn fading(shapes: &[ShapeViews]) -> Vec<bool> {
    shapes.iter().map(ShapeViews::fades).collect()
}

impl OrientationSpace {
    /// Whether shape `s` fades with the expression ([`ShapeViews::fades`]).
    pub fn fades(&self, s: usize) -> bool {
        self.fading.get(s).copied().unwrap_or(false)
    }

    /// How much of shape `s` is painted at blended visibility `visibility`
    /// (see the module docs).
    pub fn opacity(&self, s: usize, visibility: f64) -> f64 {
        if self.fades(s) {
            if visibility >= LEAST_OPACITY {
                visibility.min(1.0)
            } else {
                0.0
            }
        } else if visibility >= VISIBILITY_THRESHOLD {
            1.0
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drawing(hidden: bool) -> Option<KeyDrawing> {
        Some(KeyDrawing {
            points: vec![DVec2::ZERO, DVec2::X, DVec2::Y],
            hidden,
        })
    }

    fn shape(rest: [bool; 2], variant: Option<(usize, bool)>) -> ShapeViews {
        ShapeViews {
            drawings: vec![drawing(rest[0]), drawing(rest[1]), None],
            variants: variant
                .map(|(view, hidden)| VariantDrawing {
                    view,
                    channel: 0,
                    points: vec![DVec2::ZERO, DVec2::X, DVec2::Y],
                    hidden,
                })
                .into_iter()
                .collect(),
            symmetric: false,
            closed: true,
            opaque: true,
            anchored: true,
        }
    }

    #[test]
    fn only_a_shape_an_expression_alone_shows_or_hides_fades() {
        assert!(shape([true, true], Some((1, false))).fades(), "revealed");
        assert!(shape([false, false], Some((0, true))).fades(), "concealed");
        assert!(
            !shape([true, true], Some((0, true))).fades(),
            "hidden all along"
        );
        assert!(!shape([true, true], None).fades());
        assert!(
            !shape([false, true], Some((1, false))).fades(),
            "its views differ: it pops across orientations as drawn"
        );
    }
}
