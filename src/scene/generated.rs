//! Generated characters for the scale benchmark (`examples/scale.rs`):
//! `parts` ellipsoids in a body-shaped volume, each drawn in every key view
//! as the exact outline of its orthographic projection, every view's paint
//! order the parts' depths there. The drawings are consistent views of one
//! 3D object, so the model must reproduce them at every key view.
//!
//! The outline of the ellipsoid `(x − c)ᵀ A (x − c) ≤ 1` seen along a view
//! with screen axes `P = [right; up]` is the ellipse
//! `(y − Pc)ᵀ S⁻¹ (y − Pc) ≤ 1`, `S = P A⁻¹ Pᵀ`; with `S = L Lᵀ` (Cholesky)
//! it is `Pc + L·(cos t, sin t)`, written as the image under `L` of the
//! four-arc cubic circle.

use crate::math::orientation::Orientation;
use crate::math::rng::Rng;
use crate::math::{DMat3, DVec2, DVec3};
use std::fmt::Write;

/// The key views' (pitch, yaw) in degrees for `count` views: the front,
/// side and top for 3; eight around and the top for 9; 25 over the upper
/// hemisphere and below it. No view is another's reverse (Relief derives
/// those). Other counts: `count` views around the equator, yaw in [0, 180).
pub fn generated_views(count: usize) -> Vec<(f64, f64)> {
    let ring = |pitch: f64, yaws: &[f64]| -> Vec<(f64, f64)> {
        yaws.iter().map(|y| (pitch, *y)).collect()
    };
    match count {
        3 => vec![(0.0, 0.0), (0.0, 90.0), (90.0, 0.0)],
        9 => [
            ring(0.0, &[0.0, 45.0, 90.0, 135.0]),
            ring(45.0, &[-90.0, 0.0, 90.0, 180.0]),
            vec![(90.0, 0.0)],
        ]
        .concat(),
        25 => [
            ring(0.0, &[0.0, 30.0, 60.0, 90.0, 120.0, 150.0]),
            ring(30.0, &[0.0, 45.0, 90.0, 135.0, 180.0, -135.0, -90.0, -45.0]),
            ring(60.0, &[0.0, 60.0, 120.0, 180.0, -120.0, -60.0]),
            ring(-30.0, &[22.5, 112.5, -157.5, -67.5]),
            vec![(90.0, 0.0)],
        ]
        .concat(),
        n => (0..n).map(|k| (0.0, 180.0 * k as f64 / n as f64)).collect(),
    }
}

/// One generated part: its centre, its axes' directions (columns of a
/// rotation) and its semi-axes.
#[derive(Clone, Copy, Debug)]
pub struct Ellipsoid {
    /// Centre, model units.
    pub center: DVec3,
    /// Rotation whose columns are the axes.
    pub axes: DMat3,
    /// Semi-axis lengths.
    pub radii: DVec3,
}

impl Ellipsoid {
    /// Its outline seen from `orientation`: the centre's image and the
    /// lower-triangular `L` with `L Lᵀ = P A⁻¹ Pᵀ`.
    pub fn outline(&self, orientation: Orientation) -> (DVec2, [[f64; 2]; 2]) {
        let basis = orientation.basis();
        let local = |v: DVec3| self.axes.transpose() * v;
        let (r, u) = (local(basis.right), local(basis.up));
        let d2 = self.radii * self.radii;
        let s11 = (r * r * d2).element_sum();
        let s12 = (r * u * d2).element_sum();
        let s22 = (u * u * d2).element_sum();
        let l11 = s11.sqrt();
        let l21 = s12 / l11;
        let l22 = (s22 - l21 * l21).max(0.0).sqrt();
        (basis.project(self.center), [[l11, 0.0], [l21, l22]])
    }

    /// Depth of the centre at `orientation` (larger is nearer).
    pub fn depth(&self, orientation: Orientation) -> f64 {
        orientation.basis().depth(self.center)
    }
}

/// `parts` ellipsoids of a character about 2.4 units tall, from `seed`.
pub fn generated_parts(parts: usize, seed: u64) -> Vec<Ellipsoid> {
    let mut rng = Rng::new(seed);
    let mut signed = move || 2.0 * rng.unit() - 1.0;
    let size = 0.55 / (parts.max(1) as f64).cbrt();
    (0..parts)
        .map(|_| {
            // Uniform in the body's ellipsoid (radii 0.8, 1.2, 0.5).
            let center = loop {
                let p = DVec3::new(signed(), signed(), signed());
                if p.length_squared() <= 1.0 {
                    break p * DVec3::new(0.8, 1.2, 0.5);
                }
            };
            let radii = DVec3::new(
                size * (1.0 + 0.45 * signed()),
                size * (1.0 + 0.45 * signed()),
                size * (1.0 + 0.45 * signed()),
            );
            let axes = DMat3::from_euler(
                bevy::math::EulerRot::YXZ,
                std::f64::consts::PI * signed(),
                0.5 * std::f64::consts::PI * signed(),
                std::f64::consts::PI * signed(),
            );
            Ellipsoid {
                center,
                axes,
                radii,
            }
        })
        .collect()
}

/// SVG path data of the ellipse `centre + L·(cos t, sin t)`, four cubic arcs.
fn ellipse_path(center: DVec2, l: [[f64; 2]; 2]) -> String {
    const K: f64 = 0.552_284_749_8;
    let circle = [
        (1.0, 0.0),
        (1.0, K),
        (K, 1.0),
        (0.0, 1.0),
        (-K, 1.0),
        (-1.0, K),
        (-1.0, 0.0),
        (-1.0, -K),
        (-K, -1.0),
        (0.0, -1.0),
        (K, -1.0),
        (1.0, -K),
        (1.0, 0.0),
    ];
    let at = |(x, y): (f64, f64)| {
        let p = center + DVec2::new(l[0][0] * x + l[0][1] * y, l[1][0] * x + l[1][1] * y);
        format!("{:.5} {:.5}", p.x, p.y)
    };
    let mut d = format!("M {}", at(circle[0]));
    for arc in circle[1..].chunks(3) {
        let _ = write!(d, " C {} {} {}", at(arc[0]), at(arc[1]), at(arc[2]));
    }
    d.push_str(" Z");
    d
}

/// Colours of the generated materials (all Phong).
const COLORS: [&str; 8] = [
    "#c8a27a", "#8a5a3c", "#d9d0c1", "#4f6d8f", "#a33b3b", "#5b8c4f", "#e0b84c", "#303030",
];

/// A scene file (RON) of [`generated_parts`] drawn in [`generated_views`]
/// with `samples` per contour.
pub fn generated_character(parts: usize, views: usize, samples: usize, seed: u64) -> String {
    let ellipsoids = generated_parts(parts, seed);
    let views: Vec<(String, Orientation)> = generated_views(views)
        .into_iter()
        .enumerate()
        .map(|(i, (pitch, yaw))| (format!("v{i:02}"), Orientation::from_degrees(pitch, yaw)))
        .collect();
    let name = |i: usize| format!("part{i:04}");
    let mut out = String::new();
    let _ = writeln!(
        out,
        "// Generated by relief::scene::generated (seed {seed})."
    );
    let _ = writeln!(out, "(\n    version: 1,");
    let _ = writeln!(
        out,
        "    name: \"Generated character: {parts} parts, {} views\",",
        views.len()
    );
    let _ = writeln!(out, "    samples: {samples},\n    views: [");
    for (view, orientation) in &views {
        let mut order: Vec<usize> = (0..ellipsoids.len()).collect();
        order.sort_by(|a, b| {
            ellipsoids[*a]
                .depth(*orientation)
                .total_cmp(&ellipsoids[*b].depth(*orientation))
        });
        let listed: Vec<String> = order.iter().map(|i| format!("\"{}\"", name(*i))).collect();
        let _ = writeln!(
            out,
            "        (name: \"{view}\", pitch: {:?}, yaw: {:?}, order: [{}]),",
            orientation.pitch.to_degrees(),
            orientation.yaw.to_degrees(),
            listed.join(", ")
        );
    }
    let _ = writeln!(out, "    ],\n    materials: [");
    for (i, color) in COLORS.iter().enumerate() {
        let _ = writeln!(
            out,
            "        (name: \"m{i}\", base_color: \"{color}\", effect: Phong(shininess: 32.0)),"
        );
    }
    let _ = writeln!(out, "    ],\n    shapes: [");
    for (i, e) in ellipsoids.iter().enumerate() {
        let _ = writeln!(
            out,
            "        (name: \"{}\", material: \"m{}\", contours: {{",
            name(i),
            i % COLORS.len()
        );
        for (view, orientation) in &views {
            let (center, l) = e.outline(*orientation);
            let _ = writeln!(
                out,
                "            \"{view}\": \"{}\",",
                ellipse_path(center, l)
            );
        }
        let _ = writeln!(out, "        }}),");
    }
    let _ = writeln!(out, "    ],\n)");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spheres_outline_is_a_circle_of_its_radius_in_every_view() {
        let sphere = Ellipsoid {
            center: DVec3::new(0.3, -0.2, 0.5),
            axes: DMat3::IDENTITY,
            radii: DVec3::splat(0.7),
        };
        for (pitch, yaw) in generated_views(25) {
            let o = Orientation::from_degrees(pitch, yaw);
            let (c, l) = sphere.outline(o);
            assert!((c - o.basis().project(sphere.center)).length() < 1e-12);
            assert!((l[0][0] - 0.7).abs() < 1e-12 && (l[1][1] - 0.7).abs() < 1e-12);
            assert!(l[1][0].abs() < 1e-12);
        }
    }

    #[test]
    fn an_ellipsoids_outline_touches_its_extreme_points() {
        // Along any screen direction w, the outline reaches as far as the
        // ellipsoid: max over the surface of w·P x = |Lᵀ w| = √(wᵀ S w).
        let e = generated_parts(5, 3)[2];
        let o = Orientation::from_degrees(25.0, 40.0);
        let (_, l) = e.outline(o);
        let basis = o.basis();
        for k in 0..12 {
            let t = k as f64 * std::f64::consts::TAU / 12.0;
            let w = DVec2::new(t.cos(), t.sin());
            let screen = basis.right * w.x + basis.up * w.y;
            // The extreme point of the ellipsoid along `screen`:
            // x = c + A⁻¹ s / √(sᵀ A⁻¹ s), A⁻¹ = R D² Rᵀ.
            let local = e.axes.transpose() * screen;
            let spread = e.radii * e.radii * local;
            let reach = (local * spread).element_sum().sqrt();
            let lt_w = DVec2::new(l[0][0] * w.x + l[1][0] * w.y, l[1][1] * w.y);
            assert!((lt_w.length() - reach).abs() < 1e-9, "{k}");
        }
    }

    #[test]
    fn no_generated_view_is_the_reverse_of_another() {
        for n in [3, 9, 25, 7] {
            let views = generated_views(n);
            assert_eq!(views.len(), n);
            for (i, a) in views.iter().enumerate() {
                for b in &views[i + 1..] {
                    let reverse = (-a.0, a.1 + 180.0);
                    let same = |x: (f64, f64), y: (f64, f64)| {
                        (x.0 - y.0).abs() < 1e-9
                            && ((x.1 - y.1).rem_euclid(360.0) < 1e-9
                                || (x.0.abs() - 90.0).abs() < 1e-9)
                    };
                    assert!(!same(*a, *b) && !same(reverse, *b), "{a:?} {b:?}");
                }
            }
        }
    }
}
