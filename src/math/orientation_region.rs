//! Regions of orientation space: where an overlap or visibility rule holds.
//!
//! A region is drawn on the pitch–yaw map as a polygon of (yaw, pitch)
//! vertices in degrees, or is the whole sphere. Yaw is periodic, so a
//! polygon is read *unwrapped*: each vertex's yaw is moved by a multiple of
//! 360° to lie within 180° of the previous vertex's, which lets one polygon
//! cross the ±180° seam (vertices at yaw 170 and −170 span 20°, not 340°).
//! An orientation (ψ, θ) lies inside when (ψ + 360k, θ) is inside the
//! unwrapped polygon (non-zero rule) for some integer k. Pitch is read a
//! hair inside ±90°, so a region drawn up to a pole holds the pole.

use super::DVec2;
use super::orientation::Orientation;
use super::polygon::winding_number;

/// Degrees inside a pole at which a pole orientation is tested.
const POLE_INSET: f64 = 1e-9;

/// A set of orientations.
#[derive(Clone, Debug, PartialEq)]
pub enum OrientationRegion {
    /// Every orientation.
    Everywhere,
    /// Inside a polygon of (yaw°, pitch°) vertices (unwrapped across the seam).
    Polygon(Vec<DVec2>),
}

impl OrientationRegion {
    /// A polygon region, its vertices unwrapped (see the module docs).
    pub fn polygon(vertices: &[DVec2]) -> Self {
        Self::Polygon(unwrapped(vertices))
    }

    /// Whether `orientation` lies in the region.
    pub fn contains(&self, orientation: Orientation) -> bool {
        match self {
            Self::Everywhere => true,
            Self::Polygon(vertices) => {
                if vertices.len() < 3 {
                    return false;
                }
                let o = orientation.normalized();
                let yaw = o.yaw.to_degrees();
                let pitch = o
                    .pitch
                    .to_degrees()
                    .clamp(-90.0 + POLE_INSET, 90.0 - POLE_INSET);
                // The unwrapped polygon spans at most one turn from its first
                // vertex each way, so three copies of the point suffice.
                let first = vertices[0].x;
                let base = yaw + 360.0 * ((first - yaw) / 360.0).round();
                [-360.0, 0.0, 360.0]
                    .iter()
                    .any(|k| winding_number(vertices, DVec2::new(base + k, pitch)) != 0)
            }
        }
    }

    /// The region's vertices as written in a file: yaw wrapped into [−180, 180).
    pub fn wrapped_vertices(&self) -> Vec<DVec2> {
        match self {
            Self::Everywhere => Vec::new(),
            Self::Polygon(vertices) => vertices
                .iter()
                .map(|v| DVec2::new((v.x + 180.0).rem_euclid(360.0) - 180.0, v.y))
                .collect(),
        }
    }
}

/// `vertices` with each yaw moved by a multiple of 360° to within 180° of
/// the previous vertex's yaw (the first is kept).
pub fn unwrapped(vertices: &[DVec2]) -> Vec<DVec2> {
    let mut out: Vec<DVec2> = Vec::with_capacity(vertices.len());
    for &v in vertices {
        let yaw = match out.last() {
            Some(prev) => v.x + 360.0 * ((prev.x - v.x) / 360.0).round(),
            None => v.x,
        };
        out.push(DVec2::new(yaw, v.y));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(pitch: f64, yaw: f64) -> Orientation {
        Orientation::from_degrees(pitch, yaw)
    }

    fn square(yaw_lo: f64, yaw_hi: f64, pitch_lo: f64, pitch_hi: f64) -> OrientationRegion {
        OrientationRegion::polygon(&[
            DVec2::new(yaw_lo, pitch_lo),
            DVec2::new(yaw_hi, pitch_lo),
            DVec2::new(yaw_hi, pitch_hi),
            DVec2::new(yaw_lo, pitch_hi),
        ])
    }

    #[test]
    fn a_polygon_holds_the_orientations_inside_it() {
        let region = square(-30.0, 30.0, -10.0, 20.0);
        assert!(region.contains(at(0.0, 0.0)));
        assert!(region.contains(at(19.0, -29.0)));
        assert!(!region.contains(at(25.0, 0.0)));
        assert!(!region.contains(at(0.0, 31.0)));
        assert!(!region.contains(at(0.0, 180.0)));
        assert!(OrientationRegion::Everywhere.contains(at(-90.0, 123.0)));
    }

    #[test]
    fn a_polygon_across_the_seam_spans_the_short_way() {
        // Yaw 170 → −170 is the 20° across the back, not 340° through the front.
        let region = square(170.0, -170.0, -45.0, 45.0);
        assert!(region.contains(at(0.0, 180.0)));
        assert!(region.contains(at(0.0, -175.0)));
        assert!(region.contains(at(10.0, 175.0)));
        assert!(region.contains(at(0.0, 540.0)), "yaw 540 is yaw 180");
        assert!(!region.contains(at(0.0, 0.0)));
        assert!(!region.contains(at(0.0, 160.0)));
        assert!(!region.contains(at(0.0, -160.0)));
        assert_eq!(
            region.wrapped_vertices()[1],
            DVec2::new(-170.0, -45.0),
            "written back as drawn"
        );
    }

    #[test]
    fn unwrapping_keeps_each_edge_under_half_a_turn() {
        let v = unwrapped(&[
            DVec2::new(150.0, 0.0),
            DVec2::new(-150.0, 0.0),
            DVec2::new(-90.0, 0.0),
        ]);
        assert_eq!(v[1].x, 210.0);
        assert_eq!(v[2].x, 270.0);
    }

    #[test]
    fn a_degenerate_polygon_holds_nothing() {
        let region = OrientationRegion::polygon(&[DVec2::ZERO, DVec2::X]);
        assert!(!region.contains(at(0.0, 0.0)));
    }
}
