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
        let reader = NodeStates {
            layout,
            index,
            shape,
            context,
            own_deltas: &own_deltas,
            twin_deltas: twin_deltas.as_deref(),
        };
        let states = reader.states(&mut build)?;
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

/// What one shape's state at each base node is read from.
struct NodeStates<'a> {
    /// The nodes.
    layout: &'a NodeLayout,
    /// The shape's index.
    index: usize,
    /// Its drawings.
    shape: &'a ShapeViews,
    /// What else it reads.
    context: ShapeContext<'a>,
    /// Its drawings' differences per key view.
    own_deltas: &'a [Option<Vec<Delta>>],
    /// Its twin's, on the channels this shape's mirror drives.
    twin_deltas: Option<&'a [Option<Vec<Delta>>]>,
}

impl NodeStates<'_> {
    /// The shape's state at every base node, in order (a node derived from
    /// another reads the other's, earlier).
    fn states(&self, build: &mut ShapeBuild) -> Result<Vec<State>, SpaceError> {
        let base = &self.layout.base;
        let mut states: Vec<State> = Vec::with_capacity(base.len());
        // Per base node: the shape is fully covered in the drawing the node shows.
        let mut covered: Vec<bool> = Vec::with_capacity(base.len());
        for (n, &(node, provenance)) in base.iter().enumerate() {
            let (state, hidden_under) =
                self.state(build, (n, node, provenance), &states, &covered)?;
            states.push(state);
            covered.push(hidden_under);
        }
        Ok(states)
    }

    /// The shape's state at base node n (`at`: n, the node, its provenance)
    /// and whether it is fully covered there, from the earlier nodes'
    /// `states` and `covered`.
    fn state(
        &self,
        build: &mut ShapeBuild,
        (n, node, provenance): (usize, Node, Provenance),
        states: &[State],
        covered: &[bool],
    ) -> Result<(State, bool), SpaceError> {
        let (layout, shape, context) = (self.layout, self.shape, self.context);
        Ok(match provenance {
            Provenance::Key(k) => (
                self.key_state(build, k),
                context.covered.get(k).copied().unwrap_or(false),
            ),
            // A lone shape: carried from its nearest drawn view.
            Provenance::Mirror(_)
                if layout.mirrors == Mirrors::Model && context.carried.is_some() =>
            {
                (self.carried_state(build, n, node)?, false)
            }
            // A symmetric model: the twin's drawing in key view k, mirrored.
            Provenance::Mirror(k) if layout.mirrors == Mirrors::Model => (
                self.twin_state(build, k, states)?,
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
        })
    }

    /// The shape's own drawing in key view `k`, or absent.
    fn key_state(&self, build: &ShapeBuild, k: usize) -> State {
        let shape = self.shape;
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
        }
    }

    /// A lone shape's drawing carried to mirror node n, or missing.
    fn carried_state(
        &self,
        build: &mut ShapeBuild,
        n: usize,
        node: Node,
    ) -> Result<State, SpaceError> {
        let carried = self
            .context
            .carried
            .and_then(|c| c.at.get(n))
            .and_then(Option::as_ref);
        Ok(match carried {
            Some(carried) => State::Own(build.carried_drawing(
                self.index,
                self.shape,
                carried,
                self.own_deltas,
                node.orientation,
            )?),
            None => State::Missing(None),
        })
    }

    /// In a symmetric model, the twin's drawing in key view `k`, mirrored
    /// (the shape's own when it is its own twin, else the key node's state).
    fn twin_state(
        &self,
        build: &mut ShapeBuild,
        k: usize,
        states: &[State],
    ) -> Result<State, SpaceError> {
        let (layout, index) = (self.layout, self.index);
        Ok(match self.context.twin {
            // Its own mirror image: its own drawing, placed as a twin's.
            None => match &self.shape.drawings[k] {
                Some(drawing) => {
                    let deltas = self
                        .own_deltas
                        .get(k)
                        .cloned()
                        .flatten()
                        .unwrap_or_default();
                    let slot = build.twin_drawing(index, drawing, deltas, k, layout.keys[k])?;
                    State::Own(build.mirrored(slot))
                }
                None => states[k],
            },
            Some(twin) => match twin.drawings.get(k).and_then(Option::as_ref) {
                Some(drawing) => {
                    let deltas = self
                        .twin_deltas
                        .and_then(|d| d.get(k).cloned().flatten())
                        .unwrap_or_default();
                    // Styled as the twin is there (style slot V + k).
                    let style = layout.keys.len() + k;
                    let slot = build.twin_drawing(index, drawing, deltas, style, layout.keys[k])?;
                    State::Own(build.mirrored(slot))
                }
                None => ABSENT,
            },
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
pub(super) fn accumulate_delta(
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
