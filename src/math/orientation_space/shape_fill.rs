//! Step 4 of the module docs: a shape where it has no drawing of its own,
//! blended from the nodes where it has.

use super::*;

impl ShapeBuild {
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
        let (triangulation, owners) = own_triangulation(layout, &own);
        for (n, state) in states.iter().enumerate() {
            let State::Missing(fixed) = *state else {
                continue;
            };
            let blend = triangulation.blend(position(layout.base[n].0.orientation));
            slots[n] = self.blended_slot(&slots, &blend, &owners, fixed);
        }
        slots
    }

    /// A new drawing blended from the own nodes' `slots` by `blend`
    /// (over `owners`, the node of each triangulation point), and its
    /// slot; `fixed` visibility, else the blended one.
    fn blended_slot(
        &mut self,
        slots: &[Slot],
        blend: &Blend,
        owners: &[usize],
        fixed: Option<f64>,
    ) -> Slot {
        let mut offsets = vec![DVec2::ZERO; self.samples];
        // Blends only own nodes, whose slots and drawings stay as they are here.
        let (residual, blended_visibility) = accumulate(
            &self.drawings,
            slots,
            blend.entries().map(|(i, w)| (owners[i], w)),
            ChannelWeights::default(),
            &mut offsets,
        );
        let deltas = self.blended_deltas(slots, blend, owners);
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
        Slot {
            drawing: self.drawings.len() - 1,
            linear: DMat2::IDENTITY,
            map: IndexMap::identity(self.samples),
            visibility: fixed.unwrap_or(blended_visibility),
            varies: fixed.is_none(),
        }
    }

    /// Each channel's difference, blended from the same own nodes as
    /// [`Self::blended_slot`]'s drawing.
    fn blended_deltas(&self, slots: &[Slot], blend: &Blend, owners: &[usize]) -> Vec<Delta> {
        let channels = self.drawings.first().map_or(0, |d| d.deltas.len());
        (0..channels)
            .map(|local| {
                let mut moved = vec![DVec2::ZERO; self.samples];
                let (residual, visibility) = accumulate_delta(
                    &self.drawings,
                    slots,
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
            .collect()
    }
}

/// The triangulation of the `own` nodes plus their seam copies (±360° in
/// yaw), with the node of each of its points.
fn own_triangulation(layout: &NodeLayout, own: &[usize]) -> (OrientationTriangulation, Vec<usize>) {
    let mut positions = Vec::with_capacity(own.len() * 3);
    let mut owners = Vec::with_capacity(own.len() * 3);
    for &n in own {
        let o = layout.base[n].0.orientation;
        for shift in [0.0, -TAU, TAU] {
            positions.push(DVec2::new(o.yaw + shift, o.pitch));
            owners.push(n);
        }
    }
    (OrientationTriangulation::new(positions), owners)
}
