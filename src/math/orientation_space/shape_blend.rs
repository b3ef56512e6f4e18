//! Step 5 of the module docs at run time: a shape's drawing at any
//! orientation, blended from the nodes around it and placed.

use super::*;

impl OrientationSpace {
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
        self.blend_shape_expressed_into(shape, blend, orientation, &[], offsets)
    }

    /// [`Self::blend_shape_into`] with the expression: `weights` are the
    /// channels' weights ([`Expressions::weights_into`]; empty: at rest),
    /// each adding its difference, blended with the same node weights.
    pub fn blend_shape_expressed_into(
        &self,
        shape: usize,
        blend: &Blend,
        orientation: Orientation,
        weights: &[f64],
        offsets: &mut Vec<DVec2>,
    ) -> BlendedShape {
        self.blend_shape_weighted_into(shape, blend.entries(), orientation, weights, offsets)
    }

    /// [`Self::blend_shape_expressed_into`] with any (node, weight) pairs
    /// (some may be negative, as where drawings are extrapolated).
    pub fn blend_shape_weighted_into(
        &self,
        shape: usize,
        entries: impl Iterator<Item = (usize, f64)>,
        orientation: Orientation,
        weights: &[f64],
        offsets: &mut Vec<DVec2>,
    ) -> BlendedShape {
        let space = &self.shapes[shape];
        offsets.clear();
        offsets.resize(space.samples, DVec2::ZERO);
        let expression = ChannelWeights {
            channels: &space.channels,
            weights,
        };
        let (residual, mut visibility) =
            accumulate(&space.drawings, &space.slots, entries, expression, offsets);
        if !weights.is_empty() {
            visibility = visibility.clamp(0.0, 1.0);
        }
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
