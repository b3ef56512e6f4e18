//! What builds one shape's drawings at the nodes: its reference contour,
//! anchor and the drawings made so far, read, mirrored, rotated, carried.

use super::*;

/// One shape's drawings while its space is built, and what places them.
pub(super) struct ShapeBuild {
    pub(super) drawings: Vec<Drawing>,
    pub(super) anchor: Anchor,
    pub(super) samples: usize,
    pub(super) closed: bool,
    /// Points of the reference contour (the first drawn view), for re-indexing mirrors.
    pub(super) reference: Vec<DVec2>,
    /// Per drawing, the key views it is made of, as (view, weight).
    pub(super) sources: Vec<Vec<(usize, f64)>>,
}

/// Each shape's own least-squares anchor (see [`super::anchor`]), from its
/// drawn centres in the key views and, in a symmetric model, from its
/// twin's mirrored centres M·c at the mirror (θ, −ψ) of each key view in
/// `mirror_keys`: so twins' anchors are each other's reflections.
pub(super) fn own_anchor(
    index: usize,
    shapes: &[ShapeViews],
    keys: &[Orientation],
    twin: usize,
    mirror_keys: &[usize],
) -> Result<Anchor, SpaceError> {
    let shape = &shapes[index];
    if shape.drawings.len() != keys.len() {
        return Err(SpaceError::WrongDrawingCount(index));
    }
    let mut observations: Vec<_> = shape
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
    if !shape.anchored {
        // At the origin, P(o)·0 = 0: the centre is the blended drawn centre.
        return Ok(Anchor {
            position: DVec3::ZERO,
            depth_seen: false,
        });
    }
    for &k in mirror_keys {
        let Some(Some(drawing)) = shapes.get(twin).and_then(|t| t.drawings.get(k)) else {
            continue;
        };
        let mirror = Orientation {
            pitch: keys[k].pitch,
            yaw: wrap_angle(-keys[k].yaw),
        };
        observations.push((
            mirror.basis(),
            MIRROR_X * bounding_box_center(&drawing.points),
        ));
    }
    Ok(solve_anchor(&observations))
}

/// A shape's own anchor, with what it was solved from beyond the shape's
/// drawings: its twin (whose mirrored centres it reads) and whether it is
/// alone (then it reads none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct OwnAnchor {
    anchor: Anchor,
    twin: usize,
    lone: bool,
}

/// The anchor every shape moves on: its own, or, in a part, the mean of the
/// own anchors of the anchored shapes of its outermost part (Rivers et al.
/// §5.2); a part without an anchored shape is anchorless (the origin).
/// With every shape's own anchor: those in `kept` are taken again for the
/// shapes not in `changed` whose twin is not either and whose twin and
/// loneliness are as they were; the others are solved.
pub(super) fn placement_anchors(
    layout: &NodeLayout,
    shapes: &[ShapeViews],
    paint: &PaintOrder,
    kept: &[OwnAnchor],
    changed: &[usize],
) -> Result<(Vec<Anchor>, Vec<OwnAnchor>), SpaceError> {
    let keys = &layout.keys;
    let mirror_keys: Vec<usize> = if layout.mirrors == Mirrors::Model {
        layout
            .base
            .iter()
            .filter_map(|(_, p)| match *p {
                Provenance::Mirror(k) => Some(k),
                _ => None,
            })
            .collect()
    } else {
        Vec::new()
    };
    let twin = |s: usize| paint.mirror.as_ref().map_or(s, |m| m.shape(s));
    // A lone shape is not mirrored: its anchor is its drawings' alone.
    let lone = |s: usize| paint.mirror.as_ref().is_some_and(|m| m.is_lone(s));
    let mut edited = vec![false; shapes.len()];
    for &s in changed.iter().filter(|&&s| s < shapes.len()) {
        edited[s] = true;
    }
    let own: Vec<OwnAnchor> = (0..shapes.len())
        .map(|s| {
            let (twin, lone) = (twin(s), lone(s));
            if let Some(k) = kept.get(s)
                && (k.twin, k.lone) == (twin, lone)
                && !edited[s]
                && !edited.get(twin).copied().unwrap_or(true)
            {
                return Ok(*k);
            }
            let mirrored: &[usize] = if lone { &[] } else { &mirror_keys };
            let anchor = own_anchor(s, shapes, keys, twin, mirrored)?;
            Ok(OwnAnchor { anchor, twin, lone })
        })
        .collect::<Result<_, _>>()?;
    let mut sums = vec![(DVec3::ZERO, 0usize); paint.part_parents.len()];
    for (s, own) in own.iter().enumerate() {
        if let Some(p) = paint.outermost_part(s)
            && shapes[s].anchored
        {
            sums[p].0 += own.anchor.position;
            sums[p].1 += 1;
        }
    }
    let placed = (0..shapes.len())
        .map(|s| match paint.outermost_part(s) {
            Some(p) if sums[p].1 > 0 => Anchor {
                position: sums[p].0 / sums[p].1 as f64,
                ..own[s].anchor
            },
            Some(_) => Anchor {
                position: DVec3::ZERO,
                depth_seen: false,
            },
            None => own[s].anchor,
        })
        .collect();
    Ok((placed, own))
}

impl ShapeBuild {
    pub(super) fn new(
        index: usize,
        shape: &ShapeViews,
        keys: &[Orientation],
        anchor: Anchor,
        deltas: &[Option<Vec<Delta>>],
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
                deltas: deltas.get(*k).cloned().flatten().unwrap_or_default(),
            })
            .collect();
        Ok(Self {
            drawings,
            anchor,
            samples,
            closed: shape.closed,
            reference: first.points.clone(),
            sources: drawn.iter().map(|(k, _)| vec![(*k, 1.0)]).collect(),
        })
    }

    /// A slot reading `drawing`, the twin's drawing in key view `key`, as the
    /// mirror node of `key` needs it before its mirror: centred on its own
    /// centre c, with the residual c − P_key(X·a) of this shape's anchor a
    /// reflected by X: (x, y, z) ↦ (−x, y, z). Mirrored, the centre lands at
    /// P_mirror(a) + M·(c − M·P_mirror(a)) = M·c, the twin's mirrored
    /// centre, since P_mirror(a) = M·P_key(X·a). Painted in style slot
    /// `style` (see [`OrientationSpace::style_weights`]).
    pub(super) fn twin_drawing(
        &mut self,
        index: usize,
        drawing: &KeyDrawing,
        deltas: Vec<Delta>,
        style: usize,
        key: Orientation,
    ) -> Result<Slot, SpaceError> {
        if drawing.points.len() != self.samples {
            return Err(SpaceError::TwinSampleCountMismatch(index));
        }
        let center = bounding_box_center(&drawing.points);
        let a = self.anchor.position;
        let reflected = DVec3::new(-a.x, a.y, a.z);
        self.drawings.push(Drawing {
            offsets: drawing.points.iter().map(|p| *p - center).collect(),
            residual: center - key.basis().project(reflected),
            deltas,
        });
        self.sources.push(vec![(style, 1.0)]);
        Ok(Slot {
            drawing: self.drawings.len() - 1,
            linear: DMat2::IDENTITY,
            map: IndexMap::identity(self.samples),
            visibility: if drawing.hidden { 0.0 } else { 1.0 },
            varies: true,
        })
    }

    /// A slot reading a lone shape's drawing carried to a mirror node at
    /// `node` (see [`super::lone_carry`]): centred on its own centre c,
    /// with the residual c − P_node(a), so the node shows it exactly where
    /// it was carried; its variants' differences carried by the same map,
    /// its visibility and style those of the view it comes from.
    pub(super) fn carried_drawing(
        &mut self,
        index: usize,
        shape: &ShapeViews,
        carried: &CarriedDrawing,
        own_deltas: &[Option<Vec<Delta>>],
        node: Orientation,
    ) -> Result<Slot, SpaceError> {
        if carried.points.len() != self.samples {
            return Err(SpaceError::SampleCountMismatch(index));
        }
        let center = bounding_box_center(&carried.points);
        let linear = carried.linear;
        let deltas = own_deltas
            .get(carried.from)
            .cloned()
            .flatten()
            .unwrap_or_default()
            .into_iter()
            .map(|delta| Delta {
                offsets: delta.offsets.iter().map(|o| linear * *o).collect(),
                residual: linear * delta.residual,
                visibility: delta.visibility,
            })
            .collect();
        let offsets: Vec<DVec2> = carried.points.iter().map(|p| *p - center).collect();
        // A map that mirrors turns the contour clockwise: read it backwards.
        let map = if linear.determinant() < 0.0 {
            best_index_map(
                &offsets,
                DMat2::IDENTITY,
                self.closed,
                &self.reference,
                self.closed,
            )
        } else {
            IndexMap::identity(self.samples)
        };
        self.drawings.push(Drawing {
            offsets,
            residual: center - node.basis().project(self.anchor.position),
            deltas,
        });
        self.sources.push(vec![(carried.from, 1.0)]);
        let hidden = shape.drawings[carried.from]
            .as_ref()
            .is_some_and(|d| d.hidden);
        let hidden = hidden || !carried.facing;
        Ok(Slot {
            drawing: self.drawings.len() - 1,
            linear: DMat2::IDENTITY,
            map,
            visibility: if hidden { 0.0 } else { 1.0 },
            varies: true,
        })
    }

    /// The points a slot reads (relative to the centre).
    pub(super) fn read(&self, slot: &Slot) -> Vec<DVec2> {
        remap(&self.drawings[slot.drawing].offsets, slot.linear, slot.map)
    }

    /// The slot seen through a horizontal mirror, re-indexed to match the reference.
    pub(super) fn mirrored(&self, slot: Slot) -> Slot {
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
            varies: slot.varies,
        }
    }

    /// The slot rotated by `angle` in the image plane, re-indexed to keep screen angles.
    pub(super) fn rotated(&self, slot: Slot, angle: f64) -> Slot {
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
            varies: slot.varies,
        }
    }
}
