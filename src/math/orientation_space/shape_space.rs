//! One shape across the orientation space: its drawing at every node
//! (steps 1–5 of the module docs), its anchor, and its depths.

use super::*;

/// One shape's data across all nodes.
#[derive(Clone, Debug)]
pub(super) struct ShapeSpace {
    pub(super) drawings: Vec<Drawing>,
    /// One per node of the space.
    pub(super) slots: Vec<Slot>,
    pub(super) anchor: Anchor,
    pub(super) samples: usize,
    /// Per drawing, the styles it is painted in, as (style slot, weight):
    /// slot k is the shape's own style in key view k, slot V + k its
    /// twin's (V key views; see [`OrientationSpace::style_weights`]).
    pub(super) sources: Vec<Vec<(usize, f64)>>,
    /// The channels its drawings carry a difference for (every drawing's
    /// `deltas` in this order).
    pub(super) channels: Vec<usize>,
}

/// What building one shape's space reads besides its own drawings.
#[derive(Clone, Copy, Debug)]
pub(super) struct ShapeContext<'a> {
    /// Its mirror twin's views, read at the mirrors of a symmetric model;
    /// `None` when it is its own twin.
    pub(super) twin: Option<&'a ShapeViews>,
    /// Per key view: the shape's drawing there is fully covered by shapes
    /// painted over it, so its reverse keeps it hidden.
    pub(super) covered: &'a [bool],
    /// The same for its twin.
    pub(super) twin_covered: &'a [bool],
    /// The model's parameters and channels.
    pub(super) expressions: &'a Expressions,
    /// A lone shape's carried drawings at the mirror nodes (see
    /// [`super::lone_carry`]); `None` for every other shape.
    pub(super) carried: Option<&'a LoneCarry>,
}

impl ShapeSpace {
    /// The shape's slot at every node of `layout` (steps 1–5 of the module docs).
    pub(super) fn build(
        layout: &NodeLayout,
        index: usize,
        shape: &ShapeViews,
        context: ShapeContext,
        anchor: Anchor,
    ) -> Result<Self, SpaceError> {
        let channels = shape_channels(shape, context.twin, context.expressions);
        let own_deltas = view_deltas(shape, &layout.keys, context.expressions, &channels);
        // The twin's differences, on the channels this shape's mirror drives.
        let twin_deltas = context.twin.map(|twin| {
            let mirrored: Vec<usize> = channels
                .iter()
                .map(|&c| context.expressions.mirrored(c))
                .collect();
            view_deltas(twin, &layout.keys, context.expressions, &mirrored)
        });
        let mut build = ShapeBuild::new(index, shape, &layout.keys, anchor, &own_deltas)?;
        let mut states: Vec<State> = Vec::with_capacity(layout.base.len());
        // Per base node: the shape is fully covered in the drawing the node shows.
        let mut covered: Vec<bool> = Vec::with_capacity(layout.base.len());
        for (n, &(node, provenance)) in layout.base.iter().enumerate() {
            let (state, hidden_under) = match provenance {
                Provenance::Key(k) => (
                    match &shape.drawings[k] {
                        Some(drawing) => State::Own(Slot {
                            // Drawings are stored in view order, skipping views without one.
                            drawing: shape.drawings[..k].iter().filter(|d| d.is_some()).count(),
                            linear: DMat2::IDENTITY,
                            map: IndexMap::identity(build.samples),
                            visibility: if drawing.hidden { 0.0 } else { 1.0 },
                            varies: true,
                        }),
                        None => ABSENT,
                    },
                    context.covered.get(k).copied().unwrap_or(false),
                ),
                // A lone shape: carried from its nearest drawn view.
                Provenance::Mirror(_)
                    if layout.mirrors == Mirrors::Model && context.carried.is_some() =>
                {
                    let carried = context
                        .carried
                        .and_then(|c| c.at.get(n))
                        .and_then(Option::as_ref);
                    (
                        match carried {
                            Some(carried) => State::Own(build.carried_drawing(
                                index,
                                shape,
                                carried,
                                &own_deltas,
                                node.orientation,
                            )?),
                            None => State::Missing(None),
                        },
                        false,
                    )
                }
                // A symmetric model: the twin's drawing in key view k, mirrored.
                Provenance::Mirror(k) if layout.mirrors == Mirrors::Model => (
                    match context.twin {
                        // Its own mirror image: its own drawing, placed as a twin's.
                        None => match &shape.drawings[k] {
                            Some(drawing) => {
                                let deltas =
                                    own_deltas.get(k).cloned().flatten().unwrap_or_default();
                                let slot = build.twin_drawing(
                                    index,
                                    drawing,
                                    deltas,
                                    k,
                                    layout.keys[k],
                                )?;
                                State::Own(build.mirrored(slot))
                            }
                            None => states[k],
                        },
                        Some(twin) => match twin.drawings.get(k).and_then(Option::as_ref) {
                            Some(drawing) => {
                                let deltas = twin_deltas
                                    .as_ref()
                                    .and_then(|d| d.get(k).cloned().flatten())
                                    .unwrap_or_default();
                                // Styled as the twin is there (style slot V + k).
                                let slot = build.twin_drawing(
                                    index,
                                    drawing,
                                    deltas,
                                    layout.keys.len() + k,
                                    layout.keys[k],
                                )?;
                                State::Own(build.mirrored(slot))
                            }
                            None => ABSENT,
                        },
                    },
                    context.twin_covered.get(k).copied().unwrap_or(false),
                ),
                Provenance::Mirror(source) => (
                    match (shape.symmetric, states[source]) {
                        (true, State::Own(slot)) => State::Own(build.mirrored(slot)),
                        (true, other) => other,
                        (false, _) => State::Missing(None),
                    },
                    shape.symmetric && covered[source],
                ),
                // Shown from the other side: what the source view hid behind
                // other shapes, the depth order now decides — except a
                // drawing fully covered there, which stays hidden (see the
                // module docs).
                Provenance::Reverse(source) => {
                    let visibility = if covered[source] { 0.0 } else { 1.0 };
                    (
                        match states[source] {
                            State::Own(slot) => State::Own(Slot {
                                visibility,
                                varies: false,
                                ..build.mirrored(slot)
                            }),
                            State::Missing(_) => State::Missing(Some(1.0)),
                        },
                        false,
                    )
                }
                Provenance::Pole { source, angle } => (
                    match states[source] {
                        State::Own(slot) => State::Own(build.rotated(slot, angle)),
                        other => other,
                    },
                    covered[source],
                ),
            };
            states.push(state);
            covered.push(hidden_under);
        }
        let base_slots = build.fill(layout, &states);
        let slots = (0..3).flat_map(|_| base_slots.iter().copied()).collect();
        Ok(Self {
            drawings: build.drawings,
            slots,
            anchor: build.anchor,
            samples: build.samples,
            sources: build.sources,
            channels,
        })
    }
}

/// The expression a blend adds: the weight of every channel of the model
/// (empty: at rest), read for the channels a shape's drawings carry.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct ChannelWeights<'a> {
    /// The shape's channels, in its drawings' `deltas` order.
    pub(super) channels: &'a [usize],
    /// Every channel's weight, by channel index.
    pub(super) weights: &'a [f64],
}

/// Adds Σ w · (slot's drawing + Σ_ch w_ch · its difference) into
/// `offsets`; returns the blended (residual, visibility).
pub(super) fn accumulate(
    drawings: &[Drawing],
    slots: &[Slot],
    entries: impl Iterator<Item = (usize, f64)>,
    expression: ChannelWeights,
    offsets: &mut [DVec2],
) -> (DVec2, f64) {
    let mut residual = DVec2::ZERO;
    let mut visibility = 0.0;
    let varied = !expression.weights.is_empty() && !expression.channels.is_empty();
    for (node, weight) in entries {
        let slot = slots[node];
        let drawing = &drawings[slot.drawing];
        let linear = slot.linear * weight;
        residual += linear * drawing.residual;
        visibility += weight * slot.visibility;
        let active = |c: &usize| expression.weights.get(*c).copied().unwrap_or(0.0) != 0.0;
        let channels = &expression.channels[..drawing.deltas.len().min(expression.channels.len())];
        if !varied || !channels.iter().any(active) {
            slot.map.add_mapped(linear, &drawing.offsets, offsets);
            continue;
        }
        // The drawing plus its weighted differences, summed in place first,
        // then read through the slot once.
        VARIED.with_borrow_mut(|sum| {
            sum.clear();
            sum.extend_from_slice(&drawing.offsets);
            for (delta, &c) in drawing.deltas.iter().zip(expression.channels) {
                let w = expression.weights.get(c).copied().unwrap_or(0.0);
                if w == 0.0 {
                    continue;
                }
                for (s, d) in sum.iter_mut().zip(&delta.offsets) {
                    *s += w * *d;
                }
                residual += linear * (w * delta.residual);
                if slot.varies {
                    visibility += weight * w * delta.visibility;
                }
            }
            slot.map.add_mapped(linear, sum, offsets);
        });
    }
    (residual, visibility)
}

thread_local! {
    /// A drawing with its differences added, per thread (allocated once).
    static VARIED: std::cell::RefCell<Vec<DVec2>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Adds Σ w · the slot's difference on channel `local` (the shape's own
/// index) into `offsets`; returns the blended (residual, visibility).
fn accumulate_delta(
    drawings: &[Drawing],
    slots: &[Slot],
    entries: impl Iterator<Item = (usize, f64)>,
    local: usize,
    offsets: &mut [DVec2],
) -> (DVec2, f64) {
    let mut residual = DVec2::ZERO;
    let mut visibility = 0.0;
    for (node, weight) in entries {
        let slot = slots[node];
        let Some(delta) = drawings[slot.drawing].deltas.get(local) else {
            continue;
        };
        let linear = slot.linear * weight;
        slot.map.add_mapped(linear, &delta.offsets, offsets);
        residual += linear * delta.residual;
        if slot.varies {
            visibility += weight * delta.visibility;
        }
    }
    (residual, visibility)
}

pub(super) fn same_position(a: Orientation, b: Orientation) -> bool {
    (a.yaw - b.yaw).abs() < SAME_NODE_TOLERANCE && (a.pitch - b.pitch).abs() < SAME_NODE_TOLERANCE
}

pub(super) fn position(o: Orientation) -> DVec2 {
    DVec2::new(o.yaw, o.pitch)
}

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

/// The anchor every shape moves on: its own, or, in a part, the mean of the
/// own anchors of the anchored shapes of its outermost part (Rivers et al.
/// §5.2); a part without an anchored shape is anchorless (the origin).
pub(super) fn placement_anchors(
    layout: &NodeLayout,
    shapes: &[ShapeViews],
    paint: &PaintOrder,
) -> Result<Vec<Anchor>, SpaceError> {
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
    let own: Vec<Anchor> = (0..shapes.len())
        .map(|s| {
            let mirrored: &[usize] = if lone(s) { &[] } else { &mirror_keys };
            own_anchor(s, shapes, keys, twin(s), mirrored)
        })
        .collect::<Result<_, _>>()?;
    let mut sums = vec![(DVec3::ZERO, 0usize); paint.part_parents.len()];
    for (s, anchor) in own.iter().enumerate() {
        if let Some(p) = paint.outermost_part(s)
            && shapes[s].anchored
        {
            sums[p].0 += anchor.position;
            sums[p].1 += 1;
        }
    }
    Ok((0..shapes.len())
        .map(|s| match paint.outermost_part(s) {
            Some(p) if sums[p].1 > 0 => Anchor {
                position: sums[p].0 / sums[p].1 as f64,
                ..own[s]
            },
            Some(_) => Anchor {
                position: DVec3::ZERO,
                depth_seen: false,
            },
            None => own[s],
        })
        .collect())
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

    /// Interpolates the shape where it has no drawing of its own (step 4)
    /// and returns its slot at every base node.
    pub(super) fn fill(&mut self, layout: &NodeLayout, states: &[State]) -> Vec<Slot> {
        let placeholder = Slot {
            drawing: 0,
            linear: DMat2::IDENTITY,
            map: IndexMap::identity(self.samples),
            visibility: 0.0,
            varies: false,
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
                ChannelWeights::default(),
                &mut offsets,
            );
            // Each channel's difference, blended from the same own nodes.
            let channels = self.drawings.first().map_or(0, |d| d.deltas.len());
            let deltas = (0..channels)
                .map(|local| {
                    let mut moved = vec![DVec2::ZERO; self.samples];
                    let (residual, visibility) = accumulate_delta(
                        &self.drawings,
                        &slots,
                        blend.entries().map(|(i, w)| (owners[i], w)),
                        local,
                        &mut moved,
                    );
                    Delta {
                        offsets: moved,
                        residual,
                        visibility,
                    }
                })
                .collect();
            self.drawings.push(Drawing {
                offsets,
                residual,
                deltas,
            });
            let sources = blend
                .entries()
                .flat_map(|(i, w)| {
                    let sources = &self.sources[slots[owners[i]].drawing];
                    sources.iter().map(move |&(k, s)| (k, w * s))
                })
                .collect();
            self.sources.push(sources);
            slots[n] = Slot {
                drawing: self.drawings.len() - 1,
                linear: DMat2::IDENTITY,
                map: IndexMap::identity(self.samples),
                visibility: fixed.unwrap_or(blended_visibility),
                varies: fixed.is_none(),
            };
        }
        slots
    }
}
