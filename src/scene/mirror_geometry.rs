//! A symmetric scene's twins where no name or `pairs` entry says: found by
//! geometry ([`crate::math::mirror_match`]) in the views that are their own
//! mirror (yaw 0 or 180°: the front, the back, a top view tilted forward).
//!
//! Every shape that names and `pairs` left undecided is compared: two whose
//! mirrored drawings match each other's there become twins (when their
//! parts are each other's twins, or the same part); one that matches its
//! own mirror image is its own mirror; one that matches neither is *alone*
//! and keeps its side at the mirrored views
//! ([`crate::math::mirror_twins::MirrorTwins::lone`]); one drawn in no such
//! view cannot be compared and stays its own mirror, as before.

use super::format::SceneDef;
use super::mirror_pairs::Pairing;
use crate::math::DVec2;
use crate::math::contour_path::ContourPath;
use crate::math::contour_sampling::sample_contour;
use crate::math::mirror_match::{
    MIRROR_MATCH_TOLERANCE, MirrorCandidate, MirrorFit, match_mirrors,
};
use crate::math::paint_order::PaintOrder;
use crate::math::polygon::bounding_box;

/// Samples per outline the comparison reads.
pub const MATCH_SAMPLES: usize = 64;

/// Whether a view at `yaw_degrees` is its own mirror: yaw 0 or 180°.
pub fn is_self_mirror(yaw_degrees: f64) -> bool {
    yaw_degrees.to_radians().sin().abs() < 1e-9
}

/// The scene's parsed drawings, as the comparison reads them.
pub trait ShapeDrawings {
    /// Shape `shape`'s contour in view `view` and whether it is hidden there.
    fn drawing(&self, shape: usize, view: usize) -> Option<(&ContourPath, bool)>;
    /// Shape `shape`'s samples per contour (twins must have the same).
    fn samples(&self, shape: usize) -> usize;
    /// How many shapes.
    fn shape_count(&self) -> usize;
}

/// Decides `pairing`'s undecided shapes by geometry (see the module docs),
/// recording the pairs it found and the shapes alone.
pub fn pair_by_geometry(
    scene: &SceneDef,
    shapes: &(impl ShapeDrawings + ?Sized),
    paint: &PaintOrder,
    pairing: &mut Pairing,
) {
    let views: Vec<usize> = (0..scene.views.len())
        .filter(|&v| is_self_mirror(scene.views[v].yaw))
        .collect();
    let undecided: Vec<usize> = (0..scene.shapes.len().min(shapes.shape_count()))
        .filter(|&s| pairing.undecided.get(s).copied().unwrap_or(false))
        .collect();
    // Decided afresh each time (the drawings may have changed since).
    for &s in &undecided {
        pairing.twins.shapes[s] = s;
    }
    pairing.by_geometry.clear();
    pairing.alone.clear();
    pairing.twins.lone = vec![false; scene.shapes.len()];
    pairing.off_centre = off_centre(scene, shapes, &views);
    if views.is_empty() || undecided.is_empty() {
        return;
    }
    let candidates: Vec<MirrorCandidate> = undecided
        .iter()
        .map(|&s| MirrorCandidate {
            drawings: views
                .iter()
                .map(|&v| {
                    let (path, hidden) = shapes.drawing(s, v)?;
                    if hidden {
                        return None;
                    }
                    sample_contour(path, MATCH_SAMPLES).ok().map(|c| c.points)
                })
                .collect(),
            closed: scene.shapes[s].closed,
        })
        .collect();
    // Boxes, to skip pairs that cannot be each other's mirror image.
    let boxes: Vec<Vec<Option<(DVec2, DVec2)>>> = candidates
        .iter()
        .map(|c| {
            c.drawings
                .iter()
                .map(|d| d.as_deref().and_then(bounding_box))
                .collect()
        })
        .collect();
    // The Hausdorff distance of two outlines is at least the difference of
    // any edge of their boxes: a pair whose mirrored boxes differ more than
    // the tolerance cannot match, and is not compared.
    let sizes = model_sizes(shapes, &views);
    let near_mirror = |a: usize, b: usize| {
        boxes[a]
            .iter()
            .zip(&boxes[b])
            .zip(&sizes)
            .all(|((x, y), size)| match (x, y) {
                (Some((alo, ahi)), Some((blo, bhi))) => {
                    let (mlo, mhi) = (DVec2::new(-ahi.x, alo.y), DVec2::new(-alo.x, ahi.y));
                    let off = (mlo - *blo).abs().max((mhi - *bhi).abs()).max_element();
                    off <= MIRROR_MATCH_TOLERANCE * size
                }
                (None, None) => true,
                _ => false,
            })
    };
    let part_of = |s: usize| paint.shape_parts.get(s).copied().flatten();
    let twins = pairing.twins.clone();
    let may_pair = |a: usize, b: usize| {
        let (x, y) = (undecided[a], undecided[b]);
        let parts_agree = match (part_of(x), part_of(y)) {
            (None, None) => true,
            (Some(p), Some(q)) => twins.part(p) == q,
            _ => false,
        };
        parts_agree && shapes.samples(x) == shapes.samples(y) && near_mirror(a, b)
    };
    let fits = match_mirrors(&candidates, &sizes, may_pair);
    for (i, (fit, _)) in fits.iter().enumerate() {
        let s = undecided[i];
        match *fit {
            MirrorFit::Twin(j) => {
                let t = undecided[j];
                pairing.twins.shapes[s] = t;
                if s < t {
                    pairing.by_geometry.push((s, t));
                }
            }
            MirrorFit::Alone => {
                pairing.twins.lone[s] = true;
                pairing.alone.push(s);
            }
            MirrorFit::Own | MirrorFit::Unknown => {}
        }
    }
}

/// The model's size in each of `views`: the diagonal of the box of the
/// control points of every drawing there (which holds the curves).
fn model_sizes(shapes: &(impl ShapeDrawings + ?Sized), views: &[usize]) -> Vec<f64> {
    views
        .iter()
        .map(|&v| {
            let points: Vec<DVec2> = (0..shapes.shape_count())
                .filter_map(|s| shapes.drawing(s, v))
                .flat_map(|(path, _)| path.segments.iter())
                .flat_map(|b| [b.p0, b.p1, b.p2, b.p3])
                .map(|p| DVec2::new(p.x, p.y))
                .collect();
            bounding_box(&points).map_or(1.0, |(lo, hi)| (hi - lo).length())
        })
        .collect()
}

/// Farthest a self-mirror view's drawing may be centred off x = 0, as a
/// share of its width, before the summary warns.
const OFF_CENTRE: f64 = 0.1;

/// A warning when a self-mirror view's drawing is centred off the plane
/// of symmetry (its box's middle farther than [`OFF_CENTRE`] of its width
/// from x = 0): the mirror images, and so the geometry's verdicts, are
/// then about the wrong plane.
fn off_centre(
    scene: &SceneDef,
    shapes: &(impl ShapeDrawings + ?Sized),
    views: &[usize],
) -> Option<String> {
    views.iter().find_map(|&v| {
        let points: Vec<DVec2> = (0..shapes.shape_count())
            .filter_map(|s| shapes.drawing(s, v))
            .flat_map(|(path, _)| path.segments.iter())
            .flat_map(|b| [b.p0, b.p3])
            .map(|p| DVec2::new(p.x, p.y))
            .collect();
        let (lo, hi) = bounding_box(&points)?;
        let (middle, width) = (0.5 * (lo.x + hi.x), hi.x - lo.x);
        (width > 0.0 && middle.abs() > OFF_CENTRE * width).then(|| {
            format!(
                "mirror: the {:?} drawing is centred at x = {middle:.3}, {:.0} % of its width off the plane of symmetry x = 0; \
                 the shapes no name pairs are judged by their mirror images about x = 0 (import-svg --origin bbox centres each view on its drawing)",
                scene.views[v].name,
                100.0 * middle.abs() / width
            )
        })
    })
}
