//! A point's acceleration from its positions at the substeps' ends: the
//! second difference
//!
//! `a_k = (p_{k+1} − 2·p_k + p_{k−1}) / h²`,
//!
//! held over substep k (from `t_k` to `t_{k+1}`). It is exact for a point
//! moving with constant acceleration, and it sums to the change of the
//! point's velocity, so a pivot that moves and stops leaves its bob with
//! no drift. Before its first position the point is taken as still.

use crate::math::DVec2;

/// The last two positions of a point, one substep apart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMotion {
    before: DVec2,
    now: DVec2,
}

impl PointMotion {
    /// A point still at `position` (a non-finite one is taken as the origin).
    pub fn still(position: DVec2) -> Self {
        let p = if position.is_finite() {
            position
        } else {
            DVec2::ZERO
        };
        Self { before: p, now: p }
    }

    /// Where the point is now.
    pub fn position(&self) -> DVec2 {
        self.now
    }

    /// The acceleration over the substep of `h` seconds that ends at
    /// `next`, and the point moved on to it. A non-finite `next` gives a
    /// non-finite acceleration (which a driver refuses) and leaves the
    /// point where it was.
    pub fn advance(&mut self, next: DVec2, h: f64) -> DVec2 {
        if !next.is_finite() {
            return DVec2::NAN;
        }
        let a = (next - 2.0 * self.now + self.before) / (h * h);
        self.before = self.now;
        self.now = next;
        a
    }
}
