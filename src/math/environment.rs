//! The procedural environment that the environment-map effect reflects: a
//! sky graded from horizon to zenith with two soft studio lights, and a
//! checked ground below the horizon, baked into the six faces of a cube map.
//!
//! Face order and orientation follow the WebGPU cube convention (+x, −x, +y,
//! −y, +z, −z); texel (u, v) ∈ [0, 1]² of face f looks along
//! [`cube_face_direction`]`(f, u, v)`.

use super::DVec3;

/// Texels per cube face side.
pub const CUBE_FACE_SIZE: u32 = 128;

/// The unit direction through texel coordinates (u, v) of cube face `face`.
pub fn cube_face_direction(face: usize, u: f64, v: f64) -> DVec3 {
    let (s, t) = (2.0 * u - 1.0, 2.0 * v - 1.0);
    let d = match face {
        0 => DVec3::new(1.0, -t, -s),
        1 => DVec3::new(-1.0, -t, s),
        2 => DVec3::new(s, 1.0, t),
        3 => DVec3::new(s, -1.0, -t),
        4 => DVec3::new(s, -t, 1.0),
        _ => DVec3::new(-s, -t, -1.0),
    };
    d.normalize()
}

fn mix(a: DVec3, b: DVec3, t: f64) -> DVec3 {
    a + (b - a) * t.clamp(0.0, 1.0)
}

/// Linear RGB seen along unit direction `d` (model space, y up).
pub fn environment_color(d: DVec3) -> DVec3 {
    let horizon = DVec3::new(0.75, 0.83, 0.92);
    if d.y >= 0.0 {
        let zenith = DVec3::new(0.10, 0.30, 0.75);
        let sky = mix(horizon, zenith, d.y.powf(0.6));
        // Two soft lights, up front-left and up behind-right.
        let key = DVec3::new(-0.5, 0.7, 0.5).normalize();
        let rim = DVec3::new(0.6, 0.5, -0.6).normalize();
        let glow = 1.5 * d.dot(key).max(0.0).powf(60.0) + 0.6 * d.dot(rim).max(0.0).powf(40.0);
        return sky + DVec3::splat(glow);
    }
    let g = DVec3::new(d.x, 0.0, d.z) / (-d.y).max(0.05) * 2.0;
    let check = (g.x.floor() as i64 + g.z.floor() as i64).rem_euclid(2) == 1;
    let ground = if check {
        DVec3::new(0.45, 0.38, 0.28)
    } else {
        DVec3::new(0.28, 0.22, 0.16)
    };
    mix(ground, horizon, (1.0 + d.y).powf(8.0))
}

/// The six faces, `CUBE_FACE_SIZE`² texels each, row by row from v = 0, as
/// linear RGB.
pub fn environment_cube() -> Vec<DVec3> {
    let n = CUBE_FACE_SIZE;
    let mut texels = Vec::with_capacity((6 * n * n) as usize);
    for face in 0..6 {
        for j in 0..n {
            for i in 0..n {
                let u = (f64::from(i) + 0.5) / f64::from(n);
                let v = (f64::from(j) + 0.5) / f64::from(n);
                texels.push(environment_color(cube_face_direction(face, u, v)));
            }
        }
    }
    texels
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_centres_look_along_the_axes_and_faces_meet_at_their_edges() {
        let axes = [
            DVec3::X,
            -DVec3::X,
            DVec3::Y,
            -DVec3::Y,
            DVec3::Z,
            -DVec3::Z,
        ];
        for (face, axis) in axes.iter().enumerate() {
            assert!((cube_face_direction(face, 0.5, 0.5) - *axis).length() < 1e-12);
        }
        // +x's left edge (u = 0) is +z's right edge (u = 1): the same directions.
        for v in [0.1, 0.5, 0.9] {
            let a = cube_face_direction(0, 0.0, v);
            let b = cube_face_direction(4, 1.0, v);
            assert!((a - b).length() < 1e-12, "{a} {b}");
        }
        // +y's far edge (v = 0) meets −z's top (v = 0).
        let a = cube_face_direction(2, 0.3, 0.0);
        let b = cube_face_direction(5, 0.7, 0.0);
        assert!((a - b).length() < 1e-12, "{a} {b}");
    }

    #[test]
    fn the_sky_is_blue_above_and_the_ground_brown_below() {
        let up = environment_color(DVec3::Y);
        assert!(up.z > up.x && up.z > 0.5);
        let down = environment_color(-DVec3::Y);
        assert!(down.x > down.z);
        assert_eq!(
            environment_cube().len(),
            (6 * CUBE_FACE_SIZE * CUBE_FACE_SIZE) as usize
        );
    }
}
