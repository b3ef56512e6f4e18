//! Popping (Rivers et al. §6 leave it as future work): two overlapping
//! units that swap order between two nodes of the orientation space swap
//! where their blended depths cross, which may be where they overlap most —
//! the swap then shows as a jump of the picture. This places the swap where
//! they overlap least along the way instead.
//!
//! Along an edge (i, j) of the triangulation the blend is (1 − t)·node i +
//! t·node j, so a pair's depth difference is Δ(t) = (1 − t)Δᵢ + tΔⱼ, which
//! changes sign once, at t* = Δᵢ / (Δᵢ − Δⱼ), when Δᵢ and Δⱼ disagree. The
//! model is posed at [`SWAP_SAMPLES`] points along the edge; where the two
//! units' visible shapes overlap least (ties: nearest t*), at t̂, one of the
//! two units gets a depth bump c·wᵢ·wⱼ ([`DepthBump`]) with
//! c = ∓Δ(t̂) / (t̂(1 − t̂)): the pair's difference then changes sign at t̂,
//! every node (every key view) keeps its depths, and the bump fades to
//! nothing across the edge's two triangles. Because it moves one unit's
//! depth, the order stays one total order; a bump is kept only when it
//! adds no swap, at the samples, with any other unit that unit overlaps
//! along the edge (else the other unit of the pair is tried, else the swap
//! stays at t*). Pairs that never overlap along the edge keep t* (where
//! they swap is not seen).

use super::boolean_region::{combine, region_area};
use super::orientation::Orientation;
use super::orientation_space::OrientationSpace;
use super::paint_order::{DEPTH_TIE_TOLERANCE, DepthBump, DepthOrder, Unit, drawings_overlap};
use super::pose::{ModelPose, pose_model};
use i_overlay::core::overlay_rule::OverlayRule;

/// Poses along each edge where overlaps are measured.
pub const SWAP_SAMPLES: usize = 24;

/// Levels with more units than this are left as they are (the pairs are
/// O(n²) per edge).
pub const MAX_SWAP_UNITS: usize = 256;

/// Points kept of each contour when overlaps are measured (every k-th sample).
const MEASURE_POINTS: usize = 96;

/// Every k-th point of `points`, at most [`MEASURE_POINTS`] of them.
fn thinned(points: &[crate::math::DVec2]) -> Vec<crate::math::DVec2> {
    let step = points.len().div_ceil(MEASURE_POINTS).max(1);
    points.iter().step_by(step).copied().collect()
}

/// The visible region of `members` in `pose` (their union, contours thinned).
fn visible_region(pose: &ModelPose, members: &[usize]) -> Vec<Vec<crate::math::DVec2>> {
    let mut region: Vec<Vec<crate::math::DVec2>> = Vec::new();
    for &s in members {
        let Some(shape) = pose
            .shapes
            .get(s)
            .filter(|p| p.visible() && p.points.len() >= 3)
        else {
            continue;
        };
        region = combine(&region, &vec![thinned(&shape.points)], OverlayRule::Union);
    }
    region
}

/// The area where units `a` and `b` overlap in `pose` (model units²).
pub fn overlap_area(pose: &ModelPose, a: &[usize], b: &[usize]) -> f64 {
    let (ra, rb) = (visible_region(pose, a), visible_region(pose, b));
    if ra.is_empty() || rb.is_empty() {
        return 0.0;
    }
    region_area(&combine(&ra, &rb, OverlayRule::Intersect)).max(0.0)
}

/// Whether any visible shape of `a` overlaps one of `b` in `pose`.
fn touch(pose: &ModelPose, a: &[usize], b: &[usize]) -> bool {
    let shown = |s: usize| {
        pose.shapes
            .get(s)
            .filter(|p| p.visible() && p.points.len() >= 2)
    };
    a.iter().filter_map(|&s| shown(s)).any(|x| {
        let x = thinned(&x.points);
        b.iter()
            .filter_map(|&s| shown(s))
            .any(|y| drawings_overlap(&x, true, &thinned(&y.points), true))
    })
}

/// Sign changes of f over the samples t = 0, 1/S, …, 1.
fn sign_changes(f: impl Fn(f64) -> f64) -> usize {
    let values: Vec<f64> = (0..=SWAP_SAMPLES)
        .map(|k| f(k as f64 / SWAP_SAMPLES as f64))
        .filter(|v| v.abs() > DEPTH_TIE_TOLERANCE)
        .collect();
    values.windows(2).filter(|w| w[0] * w[1] < 0.0).count()
}

/// One edge's units at one level, with what the placement needs.
struct EdgeLevel<'a> {
    order: &'a DepthOrder,
    nodes: (usize, usize),
    units: &'a [Unit],
    /// The poses at t = 1/S … (S − 1)/S along the edge.
    samples: &'a [(f64, ModelPose)],
    /// Each unit's shapes.
    members: Vec<Vec<usize>>,
    /// Which pairs (by position in `units`) overlap somewhere along the edge.
    touching: Vec<Vec<bool>>,
    /// The bump of each unit so far on this edge.
    bumps: Vec<f64>,
    /// Overlap areas of pairs at the samples, measured once.
    areas: std::collections::HashMap<(usize, usize), Vec<f64>>,
}

impl EdgeLevel<'_> {
    /// Δ of units x and y at t along the edge, bumps included.
    fn delta(&self, x: usize, y: usize, t: f64) -> f64 {
        let d = |u: usize| {
            let unit = self.units[u];
            (1.0 - t) * self.order.node_depth(unit, self.nodes.0)
                + t * self.order.node_depth(unit, self.nodes.1)
                + self.bumps[u] * t * (1.0 - t)
        };
        d(x) - d(y)
    }

    /// The overlap areas of units x and y at the samples.
    fn areas(&mut self, x: usize, y: usize) -> &[f64] {
        let key = (x.min(y), x.max(y));
        let (samples, members) = (self.samples, &self.members);
        self.areas.entry(key).or_insert_with(|| {
            samples
                .iter()
                .map(|(_, pose)| overlap_area(pose, &members[key.0], &members[key.1]))
                .collect()
        })
    }

    /// Where Δ of x and y first changes sign along the edge (a sample
    /// index into `samples`), if it does.
    fn crossing(&self, x: usize, y: usize) -> Option<usize> {
        let d0 = self.delta(x, y, 0.0);
        (0..self.samples.len()).find(|&k| self.delta(x, y, self.samples[k].0) * d0 <= 0.0)
    }

    /// Whether raising unit `x`'s bump by `extra` makes a swap of x with a
    /// unit it overlaps along the edge worse: more sign changes, or a
    /// crossing where the two overlap more (unit `except` is the pair
    /// being placed).
    fn worsens(&mut self, x: usize, extra: f64, except: usize) -> bool {
        for y in 0..self.units.len() {
            if y == x || y == except || !self.touching[x][y] {
                continue;
            }
            let (changes, crossing) = (sign_changes(|t| self.delta(x, y, t)), self.crossing(x, y));
            self.bumps[x] += extra;
            let (changes_after, crossing_after) =
                (sign_changes(|t| self.delta(x, y, t)), self.crossing(x, y));
            self.bumps[x] -= extra;
            if changes_after > changes {
                return true;
            }
            if let (Some(k0), Some(k1)) = (crossing, crossing_after)
                && k0 != k1
            {
                let areas = self.areas(x, y);
                if areas[k1] > areas[k0] {
                    return true;
                }
            }
        }
        false
    }
}

/// The depth bumps of `space` that place its swaps where the pairs overlap
/// least along each edge (see the module docs).
pub fn place_swaps(space: &OrientationSpace) -> Vec<DepthBump> {
    let order = space.depth_order();
    let base = order.base_nodes();
    let nodes = space.nodes();
    let mut out = Vec::new();
    if base == 0 {
        return out;
    }
    // An edge and its seam copies (a turn away) are one edge of the sphere.
    let mut done = std::collections::HashSet::new();
    for [i, j] in space.triangulation().edges() {
        let (bi, bj) = (i % base, j % base);
        if bi == bj || !done.insert((bi.min(bj), bi.max(bj))) {
            continue;
        }
        let any_swap = order.levels().iter().any(|units| {
            units.len() <= MAX_SWAP_UNITS
                && (0..units.len())
                    .any(|x| (x + 1..units.len()).any(|y| swapping(order, (bi, bj), units, x, y)))
        });
        if !any_swap {
            continue;
        }
        let samples = edge_samples(space, nodes[i].orientation, nodes[j].orientation);
        for units in order.levels() {
            if units.len() > MAX_SWAP_UNITS {
                continue;
            }
            let Some((mut edge, pairs)) = EdgeLevel::touching(order, (bi, bj), units, &samples)
            else {
                continue;
            };
            for (x, y) in pairs {
                edge.place_swap(x, y);
            }
            for (u, &bump) in edge.bumps.iter().enumerate() {
                if bump != 0.0 {
                    out.push(DepthBump {
                        unit: units[u],
                        nodes: (bi, bj),
                        // wᵢ·wⱼ = t(1 − t) on the edge.
                        bump,
                    });
                }
            }
        }
    }
    out
}

/// Whether units x and y of `units` swap depth along the edge between
/// base nodes `(bi, bj)`, beyond ties.
fn swapping(
    order: &DepthOrder,
    (bi, bj): (usize, usize),
    units: &[Unit],
    x: usize,
    y: usize,
) -> bool {
    let di = order.node_depth(units[x], bi) - order.node_depth(units[y], bi);
    let dj = order.node_depth(units[x], bj) - order.node_depth(units[y], bj);
    di * dj < 0.0 && di.abs() > DEPTH_TIE_TOLERANCE && dj.abs() > DEPTH_TIE_TOLERANCE
}

/// The model's poses at t = 1/S … (S − 1)/S along the edge `from` → `to`.
fn edge_samples(
    space: &OrientationSpace,
    from: Orientation,
    to: Orientation,
) -> Vec<(f64, ModelPose)> {
    let at = |t: f64| Orientation {
        pitch: from.pitch + t * (to.pitch - from.pitch),
        yaw: from.yaw + t * (to.yaw - from.yaw),
    };
    (1..SWAP_SAMPLES)
        .map(|k| {
            let t = k as f64 / SWAP_SAMPLES as f64;
            (t, pose_model(space, at(t)))
        })
        .collect()
}

impl<'a> EdgeLevel<'a> {
    /// One level's `units` on the edge `nodes`, with the pairs that touch
    /// somewhere along it and swap there; `None` without such a pair.
    fn touching(
        order: &'a DepthOrder,
        nodes: (usize, usize),
        units: &'a [Unit],
        samples: &'a [(f64, ModelPose)],
    ) -> Option<(Self, Vec<(usize, usize)>)> {
        let members: Vec<Vec<usize>> = units.iter().map(|&u| order.members(u).to_vec()).collect();
        let n = units.len();
        let mut touching = vec![vec![false; n]; n];
        let mut pairs = Vec::new();
        for x in 0..n {
            for y in x + 1..n {
                let t = samples
                    .iter()
                    .any(|(_, p)| touch(p, &members[x], &members[y]));
                touching[x][y] = t;
                touching[y][x] = t;
                if t && swapping(order, nodes, units, x, y) {
                    pairs.push((x, y));
                }
            }
        }
        if pairs.is_empty() {
            return None;
        }
        let edge = EdgeLevel {
            order,
            nodes,
            units,
            samples,
            members,
            touching,
            bumps: vec![0.0; n],
            areas: Default::default(),
        };
        Some((edge, pairs))
    }

    /// Bumps x or y so that their swap falls where they overlap least,
    /// when that is a real gain and worsens no other pair.
    fn place_swap(&mut self, x: usize, y: usize) {
        let samples = self.samples;
        let areas = self.areas(x, y).to_vec();
        let (di, dj) = (self.delta(x, y, 0.0), self.delta(x, y, 1.0));
        let natural = di / (di - dj);
        let Some(best) = (0..samples.len()).min_by(|&p, &q| {
            areas[p].total_cmp(&areas[q]).then(
                (samples[p].0 - natural)
                    .abs()
                    .total_cmp(&(samples[q].0 - natural).abs()),
            )
        }) else {
            return;
        };
        let t = samples[best].0;
        let now = self.delta(x, y, t);
        // Already crossing within half a sample of the best place.
        let crossing = (0..=SWAP_SAMPLES * 4)
            .map(|k| k as f64 / (SWAP_SAMPLES * 4) as f64)
            .find(|&s| self.delta(x, y, s) * di <= 0.0)
            .unwrap_or(natural);
        if (crossing - t).abs() < 0.5 / SWAP_SAMPLES as f64 {
            return;
        }
        // Only a real gain: less overlap than where they cross now.
        let crossing_sample = self.crossing(x, y).unwrap_or(best);
        if areas[best] >= areas[crossing_sample] {
            return;
        }
        // Δ(t) + c·t(1 − t) = 0, put on x (+c) or on y (−c).
        let c = -now / (t * (1.0 - t));
        if !self.worsens(x, c, y) {
            self.bumps[x] += c;
        } else if !self.worsens(y, -c, x) {
            self.bumps[y] -= c;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::DVec2;
    use crate::math::orientation_space::{KeyDrawing, ShapeViews};
    use crate::math::pose::pose_model;

    fn disc(c: DVec2, r: f64) -> Vec<DVec2> {
        (0..48)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 48.0;
                c + r * DVec2::new(a.cos(), a.sin())
            })
            .collect()
    }

    fn drawn(points: Vec<DVec2>) -> Option<KeyDrawing> {
        Some(KeyDrawing {
            points,
            hidden: false,
        })
    }

    #[test]
    fn a_swap_moves_to_where_the_pair_overlaps_least() {
        // Disc 0 sits still; disc 1 slides from x = −0.6 (front) to x = 0.9
        // (side), overlapping it all the way, most near x = 0. The drawn
        // orders put 1 in front at the front view and 0 in front at the side,
        // so they swap between.
        let views = vec![
            Orientation::from_degrees(0.0, 0.0),
            Orientation::from_degrees(0.0, 90.0),
        ];
        let still = ShapeViews {
            variants: Vec::new(),
            drawings: vec![drawn(disc(DVec2::ZERO, 0.5)), drawn(disc(DVec2::ZERO, 0.5))],
            symmetric: false,
            closed: true,
            anchored: false,
            opaque: true,
        };
        let sliding = ShapeViews {
            variants: Vec::new(),
            drawings: vec![
                drawn(disc(DVec2::new(-0.6, 0.0), 0.5)),
                drawn(disc(DVec2::new(0.9, 0.0), 0.5)),
            ],
            ..still.clone()
        };
        let paint = crate::math::paint_order::PaintOrder {
            least_overlap_swaps: false,
            mirror: None,
            part_parents: Vec::new(),
            shape_parts: Vec::new(),
            views: vec![vec![0, 1], vec![1, 0]],
        };
        let mut space = OrientationSpace::build_ordered(&views, &[still, sliding], &paint).unwrap();
        let swap_yaw = |space: &OrientationSpace| {
            (0..=90)
                .map(f64::from)
                .find(|&yaw| {
                    pose_model(space, Orientation::from_degrees(0.0, yaw)).draw_order == [1, 0]
                })
                .unwrap()
        };
        let area_at = |space: &OrientationSpace, yaw: f64| {
            overlap_area(
                &pose_model(space, Orientation::from_degrees(0.0, yaw)),
                &[0],
                &[1],
            )
        };
        // Both anchorless at depth 0, corrected by the drawn orders by ±½
        // margin: they cross half-way, yaw 45, where disc 1 is at x = 0.15.
        let before = swap_yaw(&space);
        assert!((before - 45.0).abs() <= 1.0, "{before}");
        let bumps = place_swaps(&space);
        // One on the front–side edge (and one on its reverse, behind).
        let on_edge = bumps.iter().filter(|b| b.nodes == (0, 1)).count();
        assert_eq!(on_edge, 1, "{bumps:?}");
        space.set_depth_bumps(bumps);
        // The overlap shrinks towards the side; the last sample before it,
        // t = 23/24 (yaw 86.25), overlaps least.
        let after = swap_yaw(&space);
        assert!((after - 87.0).abs() <= 1.0, "{after}");
        assert!(area_at(&space, after) < 0.5 * area_at(&space, before));
        // The key views keep their drawn orders.
        assert_eq!(pose_model(&space, views[0]).draw_order, [0, 1]);
        assert_eq!(pose_model(&space, views[1]).draw_order, [1, 0]);
    }
}
