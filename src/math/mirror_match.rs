//! Which shapes of a left/right symmetric model mirror each other, by
//! their geometry, where their names do not say.
//!
//! A view whose yaw is 0 or 180° (the front, the back, a top view tilted
//! forward) is its own mirror: the model's reflection X: x ↦ −x maps its
//! picture onto itself by M: (x, y) ↦ (−x, y). So in such a view a shape's
//! twin is drawn where its own drawing mirrored lies, and a shape that is its
//! own mirror (a face, a nose, a centred fringe) lies on its own mirror
//! image. What matters at a mirrored view is how far a shape would travel if
//! it were shown as the mirror of a drawing: the *mismatch* of drawings a
//! and b is the farthest a sample of one lies from the other's outline,
//! M·a against b (their Hausdorff distance), over the size of the model in
//! that view (the diagonal of the box of all its drawings there):
//!
//! ```text
//! m(a, b) = max( maxᵢ d(M·aᵢ, b), maxⱼ d(bⱼ, M·a) ) / model size
//! ```
//!
//! 0 for exact mirror images; for a shape shown as its own mirror image, how
//! far its farthest point would slide across the model. Two shapes are
//! compared in every self-mirror view that draws either; both must be drawn
//! in the same ones, and their mismatch is the largest of these views'.
//!
//! **Deciding.** Pairs (a, b) with m(a, b) below [`MIRROR_MATCH_TOLERANCE`]
//! are taken in increasing mismatch, each shape once, and only where the
//! pair fits better than either shape fits itself (m(a, b) < m(a, a) and
//! m(a, b) < m(b, b)), so a centred, symmetric shape is not married to a
//! neighbour. A shape left over is its own mirror when m(s, s) is below the
//! tolerance — a nose drawn as a line on one side of the middle, a smirk:
//! mirrored, they stay where they are — and *alone* otherwise: an
//! off-centre lock, a parting, a mole — a shape with no counterpart on the
//! other side, which its own mirror image would move across the face. A
//! shape drawn in no self-mirror view cannot be compared.

use super::DVec2;
use super::polygon::distance_to_polyline;

/// Largest mismatch (share of the model's size) of two mirror images: what
/// a hand-drawn pair differs by (measured: 0.03 for two side locks drawn
/// apart, 0.04 for a nose line off the middle, each mirrored), below what a
/// lock drawn across the forehead from an off-centre parting would slide
/// (0.08).
pub const MIRROR_MATCH_TOLERANCE: f64 = 0.05;

/// One shape's drawings as the matcher reads them.
#[derive(Clone, Debug, PartialEq)]
pub struct MirrorCandidate {
    /// Per self-mirror view: its outline there (model units), `None` where
    /// it is not drawn (or not shown).
    pub drawings: Vec<Option<Vec<DVec2>>>,
    /// Whether its outline is closed.
    pub closed: bool,
}

/// What the matcher decided for one shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MirrorFit {
    /// The mirror image of this shape (its index among the candidates).
    Twin(usize),
    /// Its own mirror image.
    Own,
    /// No counterpart: it stays on its side.
    Alone,
    /// Drawn in no self-mirror view: nothing to compare.
    Unknown,
}

/// The largest distance from a sample of M·a to the outline b or of b to
/// M·a (their Hausdorff distance), in model units.
pub fn mirror_reach(a: &[DVec2], a_closed: bool, b: &[DVec2], b_closed: bool) -> f64 {
    if a.is_empty() || b.is_empty() {
        return f64::INFINITY;
    }
    let mirrored: Vec<DVec2> = a.iter().map(|p| DVec2::new(-p.x, p.y)).collect();
    let far = |from: &[DVec2], to: &[DVec2], closed: bool| {
        from.iter()
            .map(|p| distance_to_polyline(to, closed, *p))
            .fold(0.0, f64::max)
    };
    far(&mirrored, b, b_closed).max(far(b, &mirrored, a_closed))
}

/// The largest mismatch over the views (`sizes`: the model's size in
/// each), or `None` when the two are not drawn in the same views (or in none).
fn mismatch(a: &MirrorCandidate, b: &MirrorCandidate, sizes: &[f64]) -> Option<f64> {
    let mut worst: Option<f64> = None;
    for ((x, y), size) in a.drawings.iter().zip(&b.drawings).zip(sizes) {
        match (x, y) {
            (Some(x), Some(y)) => {
                let m = mirror_reach(x, a.closed, y, b.closed) / size.max(f64::MIN_POSITIVE);
                worst = Some(worst.map_or(m, |w| w.max(m)));
            }
            (None, None) => {}
            _ => return None,
        }
    }
    worst
}

/// Decides every candidate (see the module docs); `sizes` is the model's
/// size in each view the candidates' drawings are in; `may_pair(a, b)`
/// says whether two candidates may be twins at all (the same samples,
/// their parts each other's twins). Returns each candidate's fit and
/// mismatch (its twin's, or its own).
pub fn match_mirrors(
    candidates: &[MirrorCandidate],
    sizes: &[f64],
    may_pair: impl Fn(usize, usize) -> bool,
) -> Vec<(MirrorFit, f64)> {
    let n = candidates.len();
    let own: Vec<Option<f64>> = candidates.iter().map(|c| mismatch(c, c, sizes)).collect();
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            if candidates[a].closed != candidates[b].closed || !may_pair(a, b) {
                continue;
            }
            let Some(m) = mismatch(&candidates[a], &candidates[b], sizes) else {
                continue;
            };
            let fits_better = |s: usize| own[s].is_none_or(|o| m < o);
            if m < MIRROR_MATCH_TOLERANCE && fits_better(a) && fits_better(b) {
                pairs.push((m, a, b));
            }
        }
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let mut fit: Vec<Option<(MirrorFit, f64)>> = vec![None; n];
    for (m, a, b) in pairs {
        if fit[a].is_none() && fit[b].is_none() {
            fit[a] = Some((MirrorFit::Twin(b), m));
            fit[b] = Some((MirrorFit::Twin(a), m));
        }
    }
    fit.into_iter()
        .zip(own)
        .map(|(decided, own)| {
            decided.unwrap_or(match own {
                None => (MirrorFit::Unknown, f64::NAN),
                Some(m) if m < MIRROR_MATCH_TOLERANCE => (MirrorFit::Own, m),
                Some(m) => (MirrorFit::Alone, m),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ellipse(cx: f64, cy: f64, rx: f64, ry: f64, tilt: f64) -> Vec<DVec2> {
        (0..48)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / 48.0;
                let (x, y) = (rx * t.cos(), ry * t.sin());
                DVec2::new(
                    cx + x * tilt.cos() - y * tilt.sin(),
                    cy + x * tilt.sin() + y * tilt.cos(),
                )
            })
            .collect()
    }

    fn candidate(points: Vec<DVec2>) -> MirrorCandidate {
        MirrorCandidate {
            drawings: vec![Some(points)],
            closed: true,
        }
    }

    /// A model 10 units across.
    const SIZES: [f64; 2] = [10.0, 10.0];

    #[test]
    fn an_exact_mirror_image_reaches_nothing_and_a_moved_one_as_far_as_it_moved() {
        let left = ellipse(3.0, 1.0, 1.0, 0.5, 0.3);
        let right = ellipse(-3.0, 1.0, 1.0, 0.5, -0.3);
        assert!(mirror_reach(&left, true, &right, true) < 1e-2);
        // A circle moved by 0.5 from its mirror image: its farthest sample
        // is 0.5 from the other circle.
        let circle = ellipse(2.0, 0.0, 1.0, 1.0, 0.0);
        let off = ellipse(-2.5, 0.0, 1.0, 1.0, 0.0);
        let reach = mirror_reach(&circle, true, &off, true);
        assert!((reach - 0.5).abs() < 0.01, "{reach}");
        // A centred symmetric shape is its own mirror image; one 1 off the
        // middle would move by 2.
        let face = ellipse(0.0, 0.0, 2.0, 3.0, 0.0);
        assert!(mirror_reach(&face, true, &face, true) < 1e-2);
        let mole = ellipse(1.0, 0.0, 0.1, 0.1, 0.0);
        assert!((mirror_reach(&mole, true, &mole, true) - 2.0).abs() < 0.01);
    }

    #[test]
    fn mirror_images_pair_a_centred_shape_is_its_own_and_an_off_centre_one_is_alone() {
        let candidates = vec![
            // 0, 1: a lock and its hand-drawn mirror image (a little off).
            candidate(ellipse(-3.0, 2.0, 1.0, 0.3, 0.6)),
            candidate(ellipse(3.05, 2.02, 1.02, 0.3, -0.62)),
            // 2: the face.
            candidate(ellipse(0.0, 0.0, 4.0, 5.0, 0.0)),
            // 3: a lock from an off-centre parting, with nothing opposite.
            candidate(ellipse(1.2, 4.0, 1.4, 0.3, -0.4)),
            // 4: drawn in no self-mirror view.
            MirrorCandidate {
                drawings: vec![None],
                closed: true,
            },
        ];
        let fits: Vec<MirrorFit> = match_mirrors(&candidates, &SIZES, |_, _| true)
            .into_iter()
            .map(|(f, _)| f)
            .collect();
        assert_eq!(
            fits,
            vec![
                MirrorFit::Twin(1),
                MirrorFit::Twin(0),
                MirrorFit::Own,
                MirrorFit::Alone,
                MirrorFit::Unknown
            ]
        );
        // Refused pairs stay apart: the two locks are then each alone.
        let fits = match_mirrors(&candidates[..2], &SIZES, |_, _| false);
        assert_eq!(fits[0].0, MirrorFit::Alone);
    }

    #[test]
    fn a_symmetric_shape_is_not_paired_with_a_neighbour_that_fits_worse_than_itself() {
        // A centred nose, and a small mark just beside the middle whose
        // mirror image lies over the nose's.
        let nose = ellipse(0.0, 0.0, 0.5, 1.0, 0.0);
        let mark = ellipse(0.08, 0.0, 0.5, 1.0, 0.0);
        let fits = match_mirrors(&[candidate(nose), candidate(mark)], &SIZES, |_, _| true);
        assert_eq!(fits[0].0, MirrorFit::Own);
        // The mark would move by 0.16 of 10 mirrored: its own mirror too.
        assert_eq!(fits[1].0, MirrorFit::Own);
    }

    #[test]
    fn shapes_drawn_in_different_self_mirror_views_are_not_compared() {
        let a = MirrorCandidate {
            drawings: vec![Some(ellipse(-3.0, 0.0, 1.0, 1.0, 0.0)), None],
            closed: true,
        };
        let b = MirrorCandidate {
            drawings: vec![
                Some(ellipse(3.0, 0.0, 1.0, 1.0, 0.0)),
                Some(ellipse(3.0, 0.0, 1.0, 1.0, 0.0)),
            ],
            closed: true,
        };
        let fits = match_mirrors(&[a, b], &SIZES, |_, _| true);
        assert_eq!(fits[0].0, MirrorFit::Alone);
        assert_eq!(fits[1].0, MirrorFit::Alone);
    }
}
