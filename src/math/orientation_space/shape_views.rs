//! What a space is built from: each shape's drawings in the key views,
//! and its variant drawings.

use super::*;

/// One key drawing of a shape: its sampled contour in one key view.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyDrawing {
    /// The contour's samples, already in correspondence with the shape's other views.
    pub points: Vec<DVec2>,
    /// Drawn but hidden in this view: it shapes the interpolation, but is not shown here.
    pub hidden: bool,
}

/// A variant drawing of a shape in one key view, at one channel of the
/// model's [`Expressions`] (a parameter's key value, or a combination).
#[derive(Clone, Debug, PartialEq)]
pub struct VariantDrawing {
    /// The key view it varies.
    pub view: usize,
    /// Its channel in the model's expressions.
    pub channel: usize,
    /// The contour's samples, in correspondence with the view's rest drawing.
    pub points: Vec<DVec2>,
    /// Not shown at that channel (it may show what the rest hides).
    pub hidden: bool,
}

/// Everything the orientation space needs to know about one shape.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeViews {
    /// One entry per key view; `None` where the shape is not drawn in that view.
    pub drawings: Vec<Option<KeyDrawing>>,
    /// Its variant drawings, in views where it has a rest drawing.
    pub variants: Vec<VariantDrawing>,
    /// Left/right symmetric: mirrored views may be derived from it.
    pub symmetric: bool,
    /// Closed contour (cyclic correspondence) or open stroke.
    pub closed: bool,
    /// Its fill hides what lies under it (a filled region), so it can
    /// cover other drawings (see [`super::paint_order::covered_in_view`]).
    pub opaque: bool,
    /// Has a 3D anchor (true), or is placed by 2D interpolation of its
    /// drawn centres alone, at depth 0 before the drawn order's correction
    /// (false; Rivers et al. §5.2's anchorless strokes).
    pub anchored: bool,
}

impl ShapeViews {
    /// The drawing key view `k` orders and covers with: the shape's own
    /// where it shows there; where it is hidden at rest, that of the first
    /// variant there that shows it (teeth the open mouth reveals are drawn
    /// between its lips, whatever their squeezed rest drawing overlaps);
    /// `None` where nothing shows it.
    pub fn ordering_drawing(&self, k: usize) -> Option<&[DVec2]> {
        let rest = self.drawings.get(k)?.as_ref()?;
        if !rest.hidden {
            return Some(&rest.points);
        }
        self.variants
            .iter()
            .filter(|v| v.view == k && !v.hidden && v.points.len() == rest.points.len())
            .min_by_key(|v| v.channel)
            .map(|v| v.points.as_slice())
    }
}
