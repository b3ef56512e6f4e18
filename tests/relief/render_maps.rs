//! Normal and depth maps through `relief render --normals/--depth`, on
//! whatever adapter the machine has (Mesa's lavapipe on CI).

use super::render::{centre, framing, model, render, render_scene};
use super::support::scratch;
use image::RgbImage;
use relief::math::DVec2;
use relief::math::orientation::Orientation;
use std::path::Path;

/// Renders the circle's normal map (`--normals`), with `extra` options.
fn circle_normals(dir: &Path, name: &str, extra: &[&str]) -> image::RgbaImage {
    let scene = render_scene("circle");
    let normals = dir.join(name);
    let mut args = vec!["--size", "64x64", "--normals", normals.to_str().unwrap()];
    args.extend_from_slice(extra);
    render(&scene, &dir.join(format!("{name}.colour.png")), &args);
    image::open(&normals).unwrap().to_rgba8()
}

#[test]
fn the_circles_normal_map_is_the_hemisphere_and_its_green_can_point_down() {
    require_gpu!();
    let dir = scratch("normal_map");
    let up = circle_normals(&dir, "up.png", &[]);
    let down = circle_normals(&dir, "down.png", &["--normal-y", "down"]);
    let model = model(&render_scene("circle"));
    let rgb = RgbImage::from_raw(64, 64, vec![0; 64 * 64 * 3]).unwrap();
    let f = framing(&model, Orientation::FRONT, &rgb);
    let (c, r) = (f.to_pixel(DVec2::ZERO), f.pixels_per_unit);
    let byte = |v: f64| (v * 0.5 + 0.5) * 255.0;
    let (mut inside, mut worst) = (0, 0.0_f64);
    for (x, y, p) in up.enumerate_pixels() {
        let q = centre(x, y);
        let d = (q - c) / r;
        let length = d.length();
        if length > 1.0 + 1.0 / r {
            assert_eq!(p.0[3], 0, "({x}, {y}) outside is transparent");
            continue;
        }
        if length > 1.0 - 2.0 / r {
            continue; // the antialiased rim
        }
        // Image y is down; the normal's y is up.
        let n = [d.x, -d.y, (1.0 - length * length).sqrt()];
        for (channel, expected) in p.0.iter().zip(n) {
            worst = worst.max((f64::from(*channel) - byte(expected)).abs());
        }
        assert_eq!(p.0[3], 255);
        let g_down = down.get_pixel(x, y).0[1];
        assert!(
            (f64::from(g_down) - byte(-n[1])).abs() <= 2.0,
            "({x}, {y}): green down {g_down}"
        );
        inside += 1;
    }
    assert!(inside > 2000, "{inside} pixels inside");
    assert!(worst <= 2.0, "worst channel error {worst}/255");
}

#[test]
fn the_circles_depth_map_is_its_sphere_in_front_of_the_models_centre() {
    require_gpu!();
    let dir = scratch("depth_map");
    let scene = render_scene("circle");
    let depth = dir.join("depth.png");
    let colour = dir.join("colour.png");
    render(
        &scene,
        &colour,
        &["--size", "64x64", "--depth", depth.to_str().unwrap()],
    );
    let map = image::open(&depth).unwrap().to_rgba8();
    let model = model(&scene);
    let sphere = model.space.bounding_sphere();
    let pose = model.pose(Orientation::FRONT);
    let shape = &pose.shapes[0];
    let (lo, hi) = shape.points.iter().fold(
        (DVec2::splat(f64::MAX), DVec2::splat(f64::MIN)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let rho = 0.5 * (hi - lo).min_element();
    let centre_depth = Orientation::FRONT.basis().depth(sphere.center);
    let rgb = RgbImage::from_raw(64, 64, vec![0; 64 * 64 * 3]).unwrap();
    let f = framing(&model, Orientation::FRONT, &rgb);
    let (c, r) = (f.to_pixel(DVec2::ZERO), f.pixels_per_unit);
    let (mut inside, mut worst) = (0, 0.0_f64);
    for (x, y, p) in map.enumerate_pixels() {
        let d = (centre(x, y) - c) / r;
        let length = d.length();
        if length > 1.0 + 1.0 / r {
            assert_eq!(p.0[3], 0, "({x}, {y}) outside is transparent");
            continue;
        }
        if length > 1.0 - 2.0 / r {
            continue;
        }
        // z + ρ·n_z on the sphere of radius ρ, n_z = √(1 − d²).
        let z = shape.depth + rho * (1.0 - length * length).sqrt();
        let grey = (0.5 + (z - centre_depth) / (2.0 * sphere.radius)).clamp(0.0, 1.0) * 255.0;
        assert_eq!(p.0[0], p.0[1]);
        assert_eq!(p.0[1], p.0[2]);
        worst = worst.max((f64::from(p.0[0]) - grey).abs());
        inside += 1;
    }
    assert!(inside > 2000, "{inside} pixels inside");
    assert!(worst <= 3.0, "worst grey error {worst}/255");
    // Nearer is whiter: the centre is above the rim.
    let mid = map.get_pixel(32, 32).0[0];
    let rim = map.get_pixel(32, (c.y + 0.9 * r) as u32).0[0];
    assert!(mid > rim + 40, "centre {mid}, near the rim {rim}");
}

#[test]
fn a_rolled_normal_map_turns_its_normals_with_the_picture() {
    require_gpu!();
    let dir = scratch("normal_map_roll");
    let flat = circle_normals(&dir, "flat.png", &[]);
    let rolled = circle_normals(&dir, "rolled.png", &["--roll", "90"]);
    // Right of the centre the unrolled normal points right (red high,
    // green middle); turned a quarter counter-clockwise that point is
    // above the centre and its normal points up (green high).
    let right = flat.get_pixel(48, 32).0;
    let above = rolled.get_pixel(32, 15).0;
    assert!(
        right[0] > 180 && (i32::from(right[1]) - 128).abs() < 8,
        "{right:?}"
    );
    assert!(
        above[1] > 180 && (i32::from(above[0]) - 128).abs() < 8,
        "{above:?}"
    );
}
