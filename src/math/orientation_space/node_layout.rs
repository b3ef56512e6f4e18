//! The nodes of the orientation space (key views, reverses, mirrors, pole
//! rows, seam copies) and their triangulation.

use super::*;
use crate::math::orientation_range::OrientationRange;

/// Which mirrored views the space derives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Mirrors {
    /// None.
    No,
    /// For the shapes marked symmetric, after the reverses: at pitch 0 a
    /// side view's reverse is at its mirror, and wins.
    SymmetricShapes,
    /// A symmetric model: every key view's mirror where no key view is,
    /// before the reverses, so the mirror (twins swapped) wins over a
    /// reverse at the same place.
    Model,
}

impl Mirrors {
    pub(super) fn of(shapes: &[ShapeViews], paint: &PaintOrder) -> Self {
        if paint.mirror.is_some() {
            Self::Model
        } else if shapes.iter().any(|s| s.symmetric) {
            Self::SymmetricShapes
        } else {
            Self::No
        }
    }
}

/// The nodes of the space and their triangulation. They depend only on the
/// key views and on which mirrors are derived, not on the drawings.
#[derive(Clone, Debug)]
pub(super) struct NodeLayout {
    pub(super) keys: Vec<Orientation>,
    pub(super) mirrors: Mirrors,
    /// The base nodes (no seam copies), each with how it was made; a node's
    /// source always comes before it.
    pub(super) base: Vec<(Node, Provenance)>,
    /// All nodes: the base ones, then their copies at yaw −2π, then at +2π.
    pub(super) nodes: Vec<Node>,
    pub(super) triangulation: OrientationTriangulation,
    /// The drawn and mirrored views' hull, where the order is held beyond.
    pub(super) held: HeldHull,
}

/// The drawn and mirrored views' hull, a pitch interval and a yaw arc
/// ([`OrientationRange::of_views`] with no margin; a drawn pole view counts
/// for pitch only), and the drawn nodes' own triangulation: beyond the
/// hull the depth order and the visibility are held from its nearest
/// orientation and the drawings go on along the drawn nodes' gradient (see
/// [`super::held_order`]).
#[derive(Clone, Debug)]
pub(super) struct HeldHull {
    pub(super) hull: OrientationRange,
    /// Base node indices of the drawn nodes (keys, a symmetric model's
    /// mirrors, a drawn pole view's rotations within the arc).
    pub(super) nodes: Vec<usize>,
    /// The drawn nodes triangulated at their yaws unwrapped about the
    /// hull's arc; `None` when the arc is every yaw.
    pub(super) triangulation: Option<OrientationTriangulation>,
}

impl HeldHull {
    fn of(base: &[(Node, Provenance)], mirrors: Mirrors) -> Self {
        let mut drawn = vec![false; base.len()];
        for (n, (_, provenance)) in base.iter().enumerate() {
            drawn[n] = match *provenance {
                Provenance::Key(_) => true,
                Provenance::Mirror(_) => mirrors == Mirrors::Model,
                Provenance::Pole { source, .. } => drawn[source],
                Provenance::Reverse(_) => false,
            };
        }
        let views: Vec<Orientation> = (0..base.len())
            .filter(|&n| drawn[n] && !matches!(base[n].1, Provenance::Pole { .. }))
            .map(|n| base[n].0.orientation)
            .collect();
        let hull = OrientationRange::of_views(&views, 0.0);
        // A pole view's rotations within the arc only: the arc is unwrapped
        // about its centre, and a row cut at the seam would be lopsided.
        let within = |o: Orientation| {
            hull.yaw.is_none_or(|(centre, half)| {
                wrap_angle(o.yaw - centre).abs() <= half + SAME_NODE_TOLERANCE
            })
        };
        let nodes: Vec<usize> = (0..base.len())
            .filter(|&n| drawn[n] && within(base[n].0.orientation))
            .collect();
        let triangulation = hull.yaw.map(|(centre, _)| {
            OrientationTriangulation::new(
                nodes
                    .iter()
                    .map(|&n| {
                        let o = base[n].0.orientation;
                        DVec2::new(centre + wrap_angle(o.yaw - centre), o.pitch)
                    })
                    .collect(),
            )
        });
        Self {
            hull,
            nodes,
            triangulation,
        }
    }

    /// The drawn nodes' own blend at `o`, linear past their triangles
    /// ([`OrientationTriangulation::extrapolated_blend`]), as base node
    /// weights; `None` without an arc.
    pub(super) fn drawn_blend(&self, o: Orientation) -> Option<Blend> {
        let (triangulation, (centre, _)) = (self.triangulation.as_ref()?, self.hull.yaw?);
        let mut blend = triangulation
            .extrapolated_blend(DVec2::new(centre + wrap_angle(o.yaw - centre), o.pitch));
        for entry in &mut blend.0 {
            entry.0 = self.nodes.get(entry.0).copied().unwrap_or(0);
        }
        Some(blend)
    }
}

impl NodeLayout {
    pub(super) fn build(views: &[Orientation], mirrors: Mirrors) -> Result<Self, SpaceError> {
        if views.is_empty() {
            return Err(SpaceError::NoViews);
        }
        let keys: Vec<Orientation> = views.iter().map(|v| v.normalized()).collect();
        for i in 0..keys.len() {
            for j in i + 1..keys.len() {
                if same_position(keys[i], keys[j]) {
                    return Err(SpaceError::CoincidentViews(i, j));
                }
            }
        }
        let mut layout = Self {
            keys: keys.clone(),
            mirrors,
            base: Vec::new(),
            nodes: Vec::new(),
            triangulation: OrientationTriangulation::new(Vec::new()),
            held: HeldHull {
                hull: OrientationRange::EVERYWHERE,
                nodes: Vec::new(),
                triangulation: None,
            },
        };
        for (k, &orientation) in keys.iter().enumerate() {
            layout.push(orientation, NodeKind::Key(k), Provenance::Key(k));
        }
        match mirrors {
            Mirrors::No => layout.add_reverses(0),
            Mirrors::SymmetricShapes => {
                layout.add_reverses(0);
                let first_mirror = layout.base.len();
                layout.add_mirrors();
                layout.add_reverses(first_mirror);
            }
            Mirrors::Model => {
                layout.add_mirrors();
                layout.add_reverses(0);
            }
        }
        layout.add_pole_rows();
        let base: Vec<Node> = layout.base.iter().map(|(n, _)| *n).collect();
        let mut nodes = base.clone();
        for shift in [-TAU, TAU] {
            nodes.extend(base.iter().map(|n| Node {
                orientation: Orientation {
                    yaw: n.orientation.yaw + shift,
                    ..n.orientation
                },
                seam_copy: true,
                ..*n
            }));
        }
        layout.triangulation =
            OrientationTriangulation::new(nodes.iter().map(|n| position(n.orientation)).collect());
        layout.nodes = nodes;
        layout.held = HeldHull::of(&layout.base, mirrors);
        Ok(layout)
    }

    /// Adds the mirror (θ, −ψ) of every key view where no node is yet.
    fn add_mirrors(&mut self) {
        for k in 0..self.keys.len() {
            let key = self.keys[k];
            let target = Orientation {
                pitch: key.pitch,
                yaw: wrap_angle(-key.yaw),
            };
            if self.find(target).is_none() {
                self.push(target, NodeKind::Mirror, Provenance::Mirror(k));
            }
        }
    }

    /// Whether this layout is the one `build(views, mirrors)` would make.
    pub(super) fn matches(&self, views: &[Orientation], mirrors: Mirrors) -> bool {
        self.mirrors == mirrors
            && self.keys.len() == views.len()
            && self
                .keys
                .iter()
                .zip(views)
                .all(|(a, b)| same_position(*a, b.normalized()))
    }

    pub(super) fn find(&self, o: Orientation) -> Option<usize> {
        self.base
            .iter()
            .position(|(n, _)| same_position(n.orientation, o))
    }

    pub(super) fn push(
        &mut self,
        orientation: Orientation,
        kind: NodeKind,
        provenance: Provenance,
    ) {
        self.base.push((
            Node {
                orientation,
                kind,
                seam_copy: false,
            },
            provenance,
        ));
    }

    /// Adds the reverse of every base node from index `first` on.
    pub(super) fn add_reverses(&mut self, first: usize) {
        for n in first..self.base.len() {
            let target = self.base[n].0.orientation.reversed();
            if self.find(target).is_none() {
                self.push(target, NodeKind::Reverse, Provenance::Reverse(n));
            }
        }
    }

    pub(super) fn add_pole_rows(&mut self) {
        let steps = (360.0 / POLE_ROW_STEP_DEGREES).round() as usize;
        for pole in [FRAC_PI_2, -FRAC_PI_2] {
            let sources: Vec<usize> = (0..self.base.len())
                .filter(|&n| (self.base[n].0.orientation.pitch - pole).abs() < SAME_NODE_TOLERANCE)
                .collect();
            if sources.is_empty() {
                continue;
            }
            for j in 0..steps {
                let yaw = wrap_angle(-PI + TAU * j as f64 / steps as f64);
                let target = Orientation { pitch: pole, yaw };
                if self.find(target).is_some() {
                    continue;
                }
                let distance = |n: usize| wrap_angle(yaw - self.base[n].0.orientation.yaw).abs();
                let source = sources
                    .iter()
                    .copied()
                    .min_by(|&a, &b| distance(a).total_cmp(&distance(b)))
                    .unwrap_or(sources[0]);
                let from = self.base[source].0.orientation.yaw;
                let angle = pole_image_rotation(pole, from, from + wrap_angle(yaw - from));
                self.push(
                    target,
                    NodeKind::PoleRotation,
                    Provenance::Pole { source, angle },
                );
            }
        }
    }
}
