//! Shading effects on a circle through `relief render` (small images, on
//! the machine's Vulkan adapter).

use super::cli::relief;
use super::crate_root;
use image::RgbImage;
use relief::math::DVec2;
use relief::math::framing::Framing;
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::format::{Effect, HatchSpace};
use relief::scene::{load_scene_file, save_scene_file};
use std::collections::HashSet;
use std::path::{Path, PathBuf};

pub const SIZE: u32 = 96;

pub use super::support::scratch;

/// The test circle (radius 1, front view) with its material's effect set.
fn circle_with(dir: &Path, effect: Effect) -> PathBuf {
    circle_in(dir, effect, None)
}

/// … and its base colour, if given.
pub fn circle_in(dir: &Path, effect: Effect, base: Option<&str>) -> PathBuf {
    let mut loaded =
        load_scene_file(&crate_root().join("tests/render_scenes/circle.scene.ron")).unwrap();
    loaded.def.materials[0].effect = effect;
    if let Some(base) = base {
        loaded.def.materials[0].base_color = base.parse().unwrap();
    }
    let path = dir.join("circle.scene.ron");
    save_scene_file(&path, &loaded.def).unwrap();
    path
}

pub fn render(scene: &Path, name: &str, args: &[&str]) -> RgbImage {
    render_sized(scene, name, SIZE, args)
}

/// `relief render` of `scene` at `side`×`side` pixels.
pub fn render_sized(scene: &Path, name: &str, side: u32, args: &[&str]) -> RgbImage {
    let out = scene.with_file_name(format!("{name}.png"));
    let size = format!("{side}x{side}");
    let mut all = vec![
        "render",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--size",
        &size,
    ];
    all.extend_from_slice(args);
    let output = relief(&all);
    assert!(
        output.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    image::open(&out).unwrap().to_rgb8()
}

/// Pixels at least `margin` pixels inside the circle, with their position
/// relative to the centre in radii (x right, y up).
fn inside(scene: &Path, image: &RgbImage, margin: f64) -> Vec<(DVec2, [u8; 3])> {
    let model = Model::build(&load_scene_file(scene).unwrap()).unwrap();
    let size = DVec2::splat(f64::from(SIZE));
    let f = Framing::fit(model.space.bounding_sphere(), Orientation::FRONT, size);
    let (c, r) = (f.to_pixel(DVec2::ZERO), f.pixels_per_unit);
    image
        .enumerate_pixels()
        .filter_map(|(x, y, p)| {
            let d = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5) - c;
            (d.length() < r - margin).then(|| (DVec2::new(d.x, -d.y) / r, p.0))
        })
        .collect()
}

pub fn luminance(p: [u8; 3]) -> f64 {
    0.2126 * f64::from(p[0]) + 0.7152 * f64::from(p[1]) + 0.0722 * f64::from(p[2])
}

pub fn phong() -> Effect {
    Effect::Phong {
        ambient: 0.15,
        diffuse: 0.85,
        specular: 0.5,
        shininess: 32.0,
    }
}

#[test]
fn phong_is_brightest_towards_the_light_and_follows_it() {
    require_gpu!();
    let dir = scratch("phong");
    let scene = circle_with(&dir, phong());
    for (light, expected) in [
        ("-1,1,1", DVec2::new(-1.0, 1.0)),
        ("1,-1,1", DVec2::new(1.0, -1.0)),
    ] {
        let image = render(&scene, &format!("light{light}"), &["--light", light]);
        let pixels = inside(&scene, &image, 2.0);
        let (at, _) = pixels
            .iter()
            .max_by(|a, b| luminance(a.1).total_cmp(&luminance(b.1)))
            .unwrap();
        // The highlight of a light along (x, y, 1)/√3 sits at n_xy = half-vector's xy.
        assert!(at.dot(expected) > 0.3, "light {light}: brightest at {at}");
    }
}

#[test]
fn cel_shows_exactly_its_bands() {
    require_gpu!();
    let dir = scratch("cel");
    let scene = circle_with(
        &dir,
        Effect::Cel {
            bands: 4,
            thresholds: Vec::new(),
            colors: Vec::new(),
        },
    );
    let image = render(&scene, "cel", &["--light", "-1,1,1"]);
    let colors: HashSet<[u8; 3]> = inside(&scene, &image, 2.0).iter().map(|p| p.1).collect();
    assert_eq!(colors.len(), 4, "{colors:?}");
}

#[test]
fn gooch_is_warm_towards_the_light_and_cool_away() {
    require_gpu!();
    let dir = scratch("gooch");
    let scene = circle_in(
        &dir,
        Effect::Gooch {
            warm: "#aaaa00".parse().unwrap(),
            cool: "#0000aa".parse().unwrap(),
            alpha: 0.2,
            beta: 0.6,
        },
        Some("#808080"),
    );
    let image = render(&scene, "gooch", &["--light", "-1,1,0.3"]);
    let pixels = inside(&scene, &image, 2.0);
    // Yellow against blue: (red + green)/2 − blue.
    let warmth = |p: [u8; 3]| 0.5 * (f64::from(p[0]) + f64::from(p[1])) - f64::from(p[2]);
    let lit: Vec<f64> = pixels
        .iter()
        .filter(|(at, _)| at.x < -0.6 && at.y > 0.3)
        .map(|p| warmth(p.1))
        .collect();
    let away: Vec<f64> = pixels
        .iter()
        .filter(|(at, _)| at.x > 0.6 && at.y < -0.3)
        .map(|p| warmth(p.1))
        .collect();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    assert!(
        mean(&lit) > 60.0,
        "towards the light: warmth {}",
        mean(&lit)
    );
    assert!(mean(&away) < -20.0, "away: warmth {}", mean(&away));
}

#[test]
fn hatching_is_denser_where_it_is_darker() {
    require_gpu!();
    for space in [HatchSpace::Object, HatchSpace::Screen] {
        let dir = scratch(&format!("hatch-{space:?}"));
        let scene = circle_in(
            &dir,
            Effect::Hatching {
                space,
                density: 24.0,
                ink: "#202020".parse().unwrap(),
            },
            Some("#f0f0f0"),
        );
        let image = render(&scene, "hatch", &["--light", "-1,1,1"]);
        let pixels = inside(&scene, &image, 2.0);
        let ink_share = |keep: &dyn Fn(DVec2) -> bool| {
            let region: Vec<_> = pixels.iter().filter(|(at, _)| keep(*at)).collect();
            region.iter().filter(|(_, p)| luminance(*p) < 100.0).count() as f64
                / region.len() as f64
        };
        let lit = ink_share(&|at| at.dot(DVec2::new(-1.0, 1.0).normalize()) > 0.5);
        let dark = ink_share(&|at| at.dot(DVec2::new(1.0, -1.0).normalize()) > 0.5);
        assert!(
            dark > lit + 0.15,
            "{space:?}: ink {dark} in the dark, {lit} in the light"
        );
    }
}

pub fn mean_difference(a: &RgbImage, b: &RgbImage) -> f64 {
    let sum: u64 = a
        .pixels()
        .zip(b.pixels())
        .map(|(p, q)| {
            p.0.iter()
                .zip(q.0)
                .map(|(x, y)| u64::from(x.abs_diff(y)))
                .sum::<u64>()
        })
        .sum();
    sum as f64 / (3.0 * f64::from(a.width() * a.height()))
}

#[test]
fn the_environment_map_turns_with_the_yaw() {
    require_gpu!();
    let dir = scratch("env");
    let scene = circle_with(&dir, Effect::Environment { reflectivity: 0.9 });
    let front = render(&scene, "yaw0", &[]);
    let turned = render(&scene, "yaw60", &["--yaw", "60"]);
    assert!(
        mean_difference(&front, &turned) > 3.0,
        "{}",
        mean_difference(&front, &turned)
    );
}

#[test]
fn lava_moves_with_time_and_repeats_for_the_same_time() {
    require_gpu!();
    let dir = scratch("lava");
    let scene = circle_with(
        &dir,
        Effect::Lava {
            speed: 0.3,
            scale: 4.0,
        },
    );
    let a = render(&scene, "t5a", &["--time", "5"]);
    let b = render(&scene, "t5b", &["--time", "5"]);
    let c = render(&scene, "t9", &["--time", "9"]);
    assert!(a == b, "the same time gave different pictures");
    assert!(mean_difference(&a, &c) > 3.0, "{}", mean_difference(&a, &c));
}

#[test]
fn grid_and_per_pixel_fields_shade_alike() {
    require_gpu!();
    let dir = scratch("grid");
    let scene = circle_with(&dir, phong());
    let grid = render(&scene, "grid", &["--normal-field", "grid"]);
    let exact = render(&scene, "exact", &["--normal-field", "per-pixel"]);
    // The grid (12 cells across this 92-pixel circle) is coarsest against the
    // field's steep rise near the contour: stated tolerances, in levels of
    // 255, are a worst 6 beyond 6 px inside, 24 from 2 px, and 0.5 mean.
    let differences = |margin: f64| -> Vec<u8> {
        let (a, b) = (
            inside(&scene, &grid, margin),
            inside(&scene, &exact, margin),
        );
        a.iter()
            .zip(&b)
            .map(|(p, q)| {
                p.1.iter()
                    .zip(q.1)
                    .map(|(x, y)| x.abs_diff(y))
                    .max()
                    .unwrap()
            })
            .collect()
    };
    let near = differences(2.0);
    let deep = differences(6.0);
    let worst = |d: &[u8]| *d.iter().max().unwrap();
    let mean = near.iter().map(|&d| f64::from(d)).sum::<f64>() / near.len() as f64;
    assert!(
        worst(&deep) <= 6,
        "largest difference 6 px inside: {}",
        worst(&deep)
    );
    assert!(
        worst(&near) <= 24,
        "largest difference 2 px inside: {}",
        worst(&near)
    );
    assert!(mean < 0.5, "mean difference {mean}");
}

#[test]
fn a_ridge_changes_the_shading_near_it_and_not_far_away() {
    require_gpu!();
    use relief::scene::format::{ConstraintDef, ConstraintKind};
    let dir = scratch("ridge");
    let plain = circle_with(&dir, phong());
    let mut loaded = load_scene_file(&plain).unwrap();
    loaded.def.shapes[0].constraints.push(ConstraintDef {
        view: "front".into(),
        kind: ConstraintKind::Ridge,
        path: "M -0.6 0.2 C -0.2 0.35 0.2 0.35 0.6 0.2".into(),
        strength: 1.0,
    });
    let ridged = dir.join("ridged.scene.ron");
    save_scene_file(&ridged, &loaded.def).unwrap();
    let before = inside(&plain, &render(&plain, "plain", &[]), 2.0);
    let after = inside(&ridged, &render(&ridged, "ridged", &[]), 2.0);
    let change = |keep: &dyn Fn(DVec2) -> bool| {
        let d: Vec<f64> = before
            .iter()
            .zip(&after)
            .filter(|(p, _)| keep(p.0))
            .map(|(p, q)| luminance(p.1) - luminance(q.1))
            .map(f64::abs)
            .collect();
        d.iter().sum::<f64>() / d.len() as f64
    };
    // Just below the ridge (which bends around y ≈ 0.3): the normals turn down.
    let near = change(&|at| at.x.abs() < 0.4 && (0.15..0.25).contains(&at.y));
    let far = change(&|at| at.y < -0.6);
    assert!(near > 8.0, "near the ridge the shading changed by {near}");
    assert!(far < 1.5, "far from it by {far}");
}

/// `image` at pixel position `q` (y down, pixel centres at +½), bilinear.
fn bilinear(image: &RgbImage, q: DVec2) -> [f64; 3] {
    let (x, y) = (q.x - 0.5, q.y - 0.5);
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let at = |dx: f64, dy: f64, c: usize| {
        let px = (x0 + dx).clamp(0.0, f64::from(image.width() - 1)) as u32;
        let py = (y0 + dy).clamp(0.0, f64::from(image.height() - 1)) as u32;
        f64::from(image.get_pixel(px, py).0[c])
    };
    std::array::from_fn(|c| {
        let top = at(0.0, 0.0, c) * (1.0 - fx) + at(1.0, 0.0, c) * fx;
        let bottom = at(0.0, 1.0, c) * (1.0 - fx) + at(1.0, 1.0, c) * fx;
        top * (1.0 - fy) + bottom * fy
    })
}

#[test]
fn a_small_shape_reads_a_small_sphere_and_shades_as_a_large_one() {
    require_gpu!();
    // The circle at 256² reads a full 256-texel sphere, at 48² one of 48
    // texels (96 for the sharp effects) in a 256-texel array: the small picture
    // must be the large one seen smaller, away from the rim (where the
    // normals turn within a pixel and resampling the large one misleads).
    let dir = scratch("sphere_side");
    // Limits on the mean and the worst difference (of 255) inside: the
    // environment's horizon and the cel bands' edges are sharp, so a pixel
    // there may differ between any two resolutions.
    let cel = Effect::Cel {
        bands: 3,
        thresholds: Vec::new(),
        colors: Vec::new(),
    };
    for (name, effect, mean_limit, worst_limit) in [
        ("phong", phong(), 1.0, 10.0),
        ("cel", cel, 1.0, 64.0),
        (
            "environment",
            Effect::Environment { reflectivity: 0.9 },
            2.0,
            40.0,
        ),
    ] {
        let scene = circle_with(&dir, effect);
        let light = ["--light", "-1,1,1"];
        let large = render_sized(&scene, &format!("{name}_large"), 256, &light);
        let small = render_sized(&scene, &format!("{name}_small"), 48, &light);
        let model = Model::build(&load_scene_file(&scene).unwrap()).unwrap();
        let fit = |side: f64| {
            Framing::fit(
                model.space.bounding_sphere(),
                Orientation::FRONT,
                DVec2::splat(side),
            )
        };
        let (fs, fl) = (fit(48.0), fit(256.0));
        let (centre, radius) = (fs.to_pixel(DVec2::ZERO), fs.pixels_per_unit);
        let (mut sum, mut worst, mut count) = (0.0, 0.0f64, 0);
        for (x, y, p) in small.enumerate_pixels() {
            let q = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
            if (q - centre).length() > radius - 4.0 {
                continue;
            }
            let expected = bilinear(&large, fl.to_pixel(fs.to_model(q)));
            for (&got, want) in p.0.iter().zip(expected) {
                let d = (f64::from(got) - want).abs();
                sum += d;
                worst = worst.max(d);
            }
            count += 3;
        }
        let mean = sum / f64::from(count);
        assert!(count > 3 * 900, "{name}: {count} samples");
        assert!(
            mean < mean_limit && worst < worst_limit,
            "{name}: mean {mean:.2}, worst {worst:.1}"
        );
        eprintln!("{name}: mean {mean:.2}, worst {worst:.1}");
    }
}
