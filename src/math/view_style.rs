//! A shape's paint per key view, and its blend at any orientation.
//!
//! Each key view may paint a shape differently: another fill or stroke
//! colour, opacity or stroke width ([`ViewStyle`]). At an orientation the
//! style is blended with the same key-view weights as the contour
//! ([`crate::math::orientation_space::OrientationSpace::style_weights`]),
//! so every key view shows exactly its own style.
//!
//! # Interpolation
//!
//! With weights wᵢ (summing to W > 0) over the key views' styles:
//!
//! - opacity: α = Σ wᵢ αᵢ / W (fill and stroke alike);
//! - colour, premultiplied by opacity: c = Σ wᵢ αᵢ cᵢ / Σ wᵢ αᵢ, so a view
//!   that does not paint (α = 0) lends no colour: a fill present in one view
//!   only fades in, in that view's colour (where every αᵢ is 0 the colour is
//!   the plain mean Σ wᵢ cᵢ / W; nothing shows);
//! - stroke width: w = Σ wᵢ widthᵢ / W.
//!
//! Colours are linear light (not sRGB-encoded), as the GPU blends them.
//!
//! # Usage
//!
//! ```
//! use relief::math::DVec3;
//! use relief::math::view_style::{ViewStyle, blend_view_styles};
//! let unfilled = ViewStyle { fill_opacity: 0.0, ..ViewStyle::default() };
//! let filled = ViewStyle { fill: DVec3::new(1.0, 0.5, 0.25), fill_opacity: 1.0, ..unfilled };
//! let half = blend_view_styles(&[unfilled, filled], &[0.5, 0.5]);
//! assert_eq!(half.fill_opacity, 0.5);
//! assert_eq!(half.fill, DVec3::new(1.0, 0.5, 0.25));
//! ```

use super::DVec3;

/// How one key view paints a shape, in linear light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewStyle {
    /// Fill colour, linear RGB in [0, 1]. Default: black.
    pub fill: DVec3,
    /// Fill opacity in [0, 1]; 0 leaves the inside unpainted. Default: 1.
    pub fill_opacity: f64,
    /// Stroke colour, linear RGB in [0, 1]. Default: black.
    pub stroke: DVec3,
    /// Stroke opacity in [0, 1]; 0: no stroke. Default: 0.
    pub stroke_opacity: f64,
    /// Stroke width, ≥ 0, in the shape's stroke units. Default: 0.
    pub stroke_width: f64,
}

impl Default for ViewStyle {
    fn default() -> Self {
        Self {
            fill: DVec3::ZERO,
            fill_opacity: 1.0,
            stroke: DVec3::ZERO,
            stroke_opacity: 0.0,
            stroke_width: 0.0,
        }
    }
}

/// The style blended from `styles` with `weights` (one per style; see the
/// module docs). Weights that are not positive are skipped; with none
/// positive, the first style (the default style when `styles` is empty).
pub fn blend_view_styles(styles: &[ViewStyle], weights: &[f64]) -> ViewStyle {
    let mut total = 0.0;
    let (mut fill, mut fill_alpha, mut fill_plain) = (DVec3::ZERO, 0.0, DVec3::ZERO);
    let (mut stroke, mut stroke_alpha, mut stroke_plain) = (DVec3::ZERO, 0.0, DVec3::ZERO);
    let mut width = 0.0;
    for (style, &w) in styles.iter().zip(weights) {
        if w <= 0.0 || w.is_nan() {
            continue;
        }
        total += w;
        fill += w * style.fill_opacity * style.fill;
        fill_alpha += w * style.fill_opacity;
        fill_plain += w * style.fill;
        stroke += w * style.stroke_opacity * style.stroke;
        stroke_alpha += w * style.stroke_opacity;
        stroke_plain += w * style.stroke;
        width += w * style.stroke_width;
    }
    if total <= 0.0 {
        return styles.first().copied().unwrap_or_default();
    }
    let colour = |premultiplied: DVec3, alpha: f64, plain: DVec3| {
        if alpha > 0.0 {
            premultiplied / alpha
        } else {
            plain / total
        }
    };
    ViewStyle {
        fill: colour(fill, fill_alpha, fill_plain),
        fill_opacity: fill_alpha / total,
        stroke: colour(stroke, stroke_alpha, stroke_plain),
        stroke_opacity: stroke_alpha / total,
        stroke_width: width / total,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOLERANCE: f64 = 1e-12;

    fn close(a: ViewStyle, b: ViewStyle) -> bool {
        (a.fill - b.fill).abs().max_element() < TOLERANCE
            && (a.fill_opacity - b.fill_opacity).abs() < TOLERANCE
            && (a.stroke - b.stroke).abs().max_element() < TOLERANCE
            && (a.stroke_opacity - b.stroke_opacity).abs() < TOLERANCE
            && (a.stroke_width - b.stroke_width).abs() < TOLERANCE
    }

    fn skin() -> ViewStyle {
        ViewStyle {
            fill: DVec3::new(0.9, 0.6, 0.4),
            fill_opacity: 1.0,
            stroke: DVec3::new(0.1, 0.05, 0.02),
            stroke_opacity: 1.0,
            stroke_width: 1.5,
        }
    }

    fn line_only() -> ViewStyle {
        ViewStyle {
            fill: DVec3::new(0.1, 0.05, 0.02),
            fill_opacity: 0.0,
            ..skin()
        }
    }

    #[test]
    fn all_weight_on_one_view_gives_that_views_style_exactly() {
        for (weights, expected) in [([1.0, 0.0], skin()), ([0.0, 1.0], line_only())] {
            assert_eq!(
                blend_view_styles(&[skin(), line_only()], &weights),
                expected
            );
        }
    }

    #[test]
    fn a_fill_present_in_one_view_only_fades_in_in_its_own_colour() {
        // Hand-computed: α = 0.25·1 + 0.75·0 = 0.25; the colour is the
        // filled view's alone (the unfilled one has α = 0).
        let blended = blend_view_styles(&[skin(), line_only()], &[0.25, 0.75]);
        let expected = ViewStyle {
            fill: DVec3::new(0.9, 0.6, 0.4),
            fill_opacity: 0.25,
            ..skin()
        };
        assert!(close(blended, expected), "{blended:?}");
    }

    #[test]
    fn colours_blend_premultiplied_and_widths_plainly() {
        let a = ViewStyle {
            fill: DVec3::new(1.0, 0.0, 0.0),
            fill_opacity: 1.0,
            stroke: DVec3::new(0.0, 0.0, 1.0),
            stroke_opacity: 0.5,
            stroke_width: 2.0,
        };
        let b = ViewStyle {
            fill: DVec3::new(0.0, 1.0, 0.0),
            fill_opacity: 0.5,
            stroke: DVec3::new(0.0, 1.0, 0.0),
            stroke_opacity: 1.0,
            stroke_width: 4.0,
        };
        // Weights 0.5, 0.5 (and one ignored zero-weight style):
        // fill α = 0.75, colour = (0.5·1·red + 0.5·0.5·green) / 0.75 = (2/3, 1/3, 0);
        // stroke α = 0.75, colour = (0.25·blue + 0.5·green) / 0.75 = (0, 2/3, 1/3);
        // width = 3.
        let blended = blend_view_styles(&[a, b, skin()], &[0.5, 0.5, 0.0]);
        let expected = ViewStyle {
            fill: DVec3::new(2.0 / 3.0, 1.0 / 3.0, 0.0),
            fill_opacity: 0.75,
            stroke: DVec3::new(0.0, 2.0 / 3.0, 1.0 / 3.0),
            stroke_opacity: 0.75,
            stroke_width: 3.0,
        };
        assert!(close(blended, expected), "{blended:?}");
    }

    #[test]
    fn weights_that_do_not_sum_to_one_are_normalised() {
        let blended = blend_view_styles(&[skin(), line_only()], &[2.0, 2.0]);
        assert!((blended.fill_opacity - 0.5).abs() < TOLERANCE);
        assert!((blended.stroke_width - 1.5).abs() < TOLERANCE);
    }

    #[test]
    fn where_no_view_paints_the_colour_is_the_plain_mean_and_nothing_shows() {
        let a = ViewStyle {
            fill: DVec3::ZERO,
            fill_opacity: 0.0,
            ..ViewStyle::default()
        };
        let b = ViewStyle {
            fill: DVec3::ONE,
            ..a
        };
        let blended = blend_view_styles(&[a, b], &[0.5, 0.5]);
        assert_eq!(blended.fill_opacity, 0.0);
        assert!((blended.fill - DVec3::splat(0.5)).abs().max_element() < TOLERANCE);
    }

    #[test]
    fn no_positive_weight_gives_the_first_style() {
        assert_eq!(
            blend_view_styles(&[skin(), line_only()], &[0.0, f64::NAN]),
            skin()
        );
        assert_eq!(blend_view_styles(&[], &[]), ViewStyle::default());
    }
}
