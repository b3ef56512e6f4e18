//! Reducing a densely sampled track to few keys: Ramer–Douglas–Peucker
//! (Ramer 1972; Douglas & Peucker 1973) on the points (tᵢ, vᵢ), measured
//! vertically, so the polyline through the kept keys is within `tolerance`
//! of every dropped sample *in value*:
//!
//! ```text
//! keep(i..j): k = argmax_{i<k<j} |v_k − lerp(v_i, v_j, (t_k − t_i)/(t_j − t_i))|
//!             if that distance > tolerance: keep(i..k), keep(k..j); else keep i, j
//! ```
//!
//! *Accuracy*: the linear interpolation of the kept samples differs from
//! every input sample by at most `tolerance` (the first and last are kept).
//! Iterative (an explicit stack), so a long take cannot overflow the stack.

/// The indices of `samples` (time, value; times increasing) to keep.
pub fn reduce_track(samples: &[(f64, f64)], tolerance: f64) -> Vec<usize> {
    let n = samples.len();
    if n <= 2 {
        return (0..n).collect();
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0usize, n - 1)];
    while let Some((i, j)) = stack.pop() {
        if j <= i + 1 {
            continue;
        }
        let (ti, vi) = samples[i];
        let (tj, vj) = samples[j];
        let span = tj - ti;
        let mut worst = (0.0f64, i);
        for (k, &(t, v)) in samples.iter().enumerate().take(j).skip(i + 1) {
            let u = if span > 0.0 { (t - ti) / span } else { 0.0 };
            let d = (v - (vi + (vj - vi) * u)).abs();
            if d > worst.0 {
                worst = (d, k);
            }
        }
        if worst.0 > tolerance {
            keep[worst.1] = true;
            stack.push((i, worst.1));
            stack.push((worst.1, j));
        }
    }
    (0..n).filter(|&k| keep[k]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest vertical distance of `samples` from the polyline of `kept`.
    fn error(samples: &[(f64, f64)], kept: &[usize]) -> f64 {
        let mut worst = 0.0f64;
        for w in kept.windows(2) {
            let ((ti, vi), (tj, vj)) = (samples[w[0]], samples[w[1]]);
            for &(t, v) in &samples[w[0]..=w[1]] {
                let u = if tj > ti { (t - ti) / (tj - ti) } else { 0.0 };
                worst = worst.max((v - (vi + (vj - vi) * u)).abs());
            }
        }
        worst
    }

    #[test]
    fn a_straight_line_keeps_only_its_ends() {
        let s: Vec<_> = (0..50).map(|k| (k as f64, 2.0 * k as f64 + 1.0)).collect();
        assert_eq!(reduce_track(&s, 1e-9), vec![0, 49]);
    }

    #[test]
    fn a_corner_is_kept() {
        let s: Vec<_> = (0..21)
            .map(|k| (k as f64, (k as f64 - 10.0).abs()))
            .collect();
        assert_eq!(reduce_track(&s, 0.01), vec![0, 10, 20]);
    }

    #[test]
    fn a_sine_is_kept_within_the_tolerance_with_far_fewer_keys() {
        let s: Vec<_> = (0..600)
            .map(|k| {
                let t = k as f64 / 60.0;
                (t, 30.0 * (t * 2.0).sin())
            })
            .collect();
        for (tol, most) in [(0.01, 600), (0.1, 150), (1.0, 50)] {
            let kept = reduce_track(&s, tol);
            assert!(error(&s, &kept) <= tol + 1e-12);
            assert!(kept.len() <= most, "{tol}: {}", kept.len());
        }
    }

    #[test]
    fn short_tracks_are_kept_whole() {
        assert_eq!(reduce_track(&[], 0.1), Vec::<usize>::new());
        assert_eq!(reduce_track(&[(0.0, 1.0)], 0.1), vec![0]);
        assert_eq!(reduce_track(&[(0.0, 1.0), (1.0, 5.0)], 0.1), vec![0, 1]);
    }
}
