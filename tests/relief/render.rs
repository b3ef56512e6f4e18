//! Headless rendering through `relief render`, on whatever adapter the
//! machine has (Mesa's lavapipe on CI). Images are small and few.

use super::cli::{relief, relief_ok};
use super::{bundled_scene, crate_root};
use image::RgbImage;
use relief::math::DVec2;
use relief::math::framing::Framing;
use relief::math::orientation::Orientation;
use relief::math::polygon::{distance_to_polyline, winding_number};
use relief::model::Model;
use relief::scene::color::Color;
use relief::scene::format::FillRule;
use relief::scene::{load_scene_file, save_scene_file};
use std::path::{Path, PathBuf};

pub(super) fn render_scene(name: &str) -> PathBuf {
    crate_root()
        .join("tests/render_scenes")
        .join(format!("{name}.scene.ron"))
}

pub use super::support::scratch;

/// Runs `relief render SCENE --out OUT ARGS…`, which must succeed.
pub(super) fn render(scene: &Path, out: &Path, args: &[&str]) {
    let mut all = vec![
        "render",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    all.extend_from_slice(args);
    relief_ok(&all);
}

pub(super) fn render_one(scene: &Path, dir: &Path, size: &str, pitch: f64, yaw: f64) -> RgbImage {
    let out = dir.join(format!("p{pitch}_y{yaw}.png"));
    let (p, y) = (pitch.to_string(), yaw.to_string());
    render(scene, &out, &["--size", size, "--pitch", &p, "--yaw", &y]);
    image::open(&out).unwrap().to_rgb8()
}

/// The framing the renderer uses for `scene` at an orientation.
pub(super) fn framing(model: &Model, orientation: Orientation, image: &RgbImage) -> Framing {
    let size = DVec2::new(f64::from(image.width()), f64::from(image.height()));
    Framing::fit(model.space.bounding_sphere(), orientation, size)
}

pub(super) fn model(scene: &Path) -> Model {
    Model::build(&load_scene_file(scene).unwrap()).unwrap()
}

/// Centre of pixel (x, y) in image coordinates.
pub(super) fn centre(x: u32, y: u32) -> DVec2 {
    DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5)
}

const WHITE: [u8; 3] = [255, 255, 255];

#[test]
fn a_circle_is_filled_inside_background_outside_and_antialiased_on_its_edge() {
    require_gpu!();
    let dir = scratch("circle");
    let scene = render_scene("circle");
    let image = render_one(&scene, &dir, "64x64", 0.0, 0.0);
    let model = model(&scene);
    let f = framing(&model, Orientation::FRONT, &image);
    let centre_px = f.to_pixel(DVec2::ZERO);
    let radius_px = f.pixels_per_unit;
    let fill = [0x20, 0x50, 0xc0];
    let (mut edge, mut edge_mixed) = (0, 0);
    for (x, y, p) in image.enumerate_pixels() {
        let d = centre(x, y).distance(centre_px) - radius_px;
        let mixed = p.0 != fill && p.0 != WHITE;
        if d < -1.5 {
            assert_eq!(p.0, fill, "inside pixel ({x}, {y})");
        } else if d > 1.5 {
            assert_eq!(p.0, WHITE, "outside pixel ({x}, {y})");
        } else if d.abs() < 0.3 {
            edge += 1;
            edge_mixed += usize::from(mixed);
        }
    }
    // Pixels the edge passes through are partly covered: neither colour.
    assert!(edge > 20, "{edge} edge pixels");
    assert!(
        edge_mixed * 10 >= edge * 8,
        "only {edge_mixed} of {edge} edge pixels are blended"
    );
}

#[test]
fn on_a_transparent_background_the_picture_is_rgba_with_straight_colour() {
    require_gpu!();
    let dir = scratch("straight_alpha");
    let out = dir.join("circle.png");
    let args = ["--size", "64x64", "--background", "#00000000"];
    render(&render_scene("circle"), &out, &args);
    let image = image::open(&out).unwrap();
    assert!(image.color().has_alpha(), "{:?}", image.color());
    let image = image.to_rgba8();
    let fill = [0x20, 0x50, 0xc0];
    let (mut rim, mut worst) = (0, 0);
    for p in image.pixels() {
        match p.0[3] {
            0 => assert_eq!(p.0, [0, 0, 0, 0]),
            255 => assert_eq!(p.0[..3], fill),
            // Partly covered: the fill's own colour, not darkened towards
            // the transparent black behind it (premultiplied).
            a => {
                rim += 1;
                if a >= 32 {
                    for (c, f) in p.0[..3].iter().zip(fill) {
                        worst = worst.max((i32::from(*c) - i32::from(f)).abs());
                    }
                }
            }
        }
    }
    assert!(rim > 20, "{rim} partly covered pixels");
    assert!(
        worst <= 3,
        "a rim pixel's colour is {worst}/255 off the fill"
    );
}

#[test]
fn the_nearer_of_two_overlapping_shapes_flips_between_front_and_back() {
    require_gpu!();
    let dir = scratch("overlap");
    let scene = render_scene("overlap");
    let red = [0xd0, 0x20, 0x20];
    let blue = [0x20, 0x40, 0xd0];
    let front = render_one(&scene, &dir, "96x72", 0.0, 0.0);
    let back = render_one(&scene, &dir, "96x72", 0.0, 180.0);
    let model = model(&scene);
    for (image, yaw, on_top) in [(&front, 0.0, red), (&back, 180.0, blue)] {
        let f = framing(&model, Orientation::from_degrees(0.0, yaw), image);
        // The overlap is around the model's origin in both views.
        let p = f.to_pixel(DVec2::ZERO);
        assert_eq!(
            image.get_pixel(p.x as u32, p.y as u32).0,
            on_top,
            "yaw {yaw}"
        );
    }
    // Seen from the back the picture is mirrored: red is on the right.
    let f = framing(&model, Orientation::from_degrees(0.0, 180.0), &back);
    let right = f.to_pixel(DVec2::new(0.6, 0.0));
    assert_eq!(back.get_pixel(right.x as u32, right.y as u32).0, red);
}

fn distance_to_segments(points: &[DVec2], p: DVec2) -> f64 {
    distance_to_polyline(points, true, p)
}

#[test]
fn at_a_key_view_the_coverage_matches_a_cpu_rasterisation_of_its_polygons() {
    require_gpu!();
    let dir = scratch("coverage");
    // The turtle in black without outlines: each pixel's grey level is
    // then its coverage by the union of the fills (sRGB compositing blends
    // the encoded values linearly: half covered is 127 or 128).
    let mut loaded = load_scene_file(&bundled_scene("turtle")).unwrap();
    for shape in &mut loaded.def.shapes {
        shape.outline = None;
    }
    for material in &mut loaded.def.materials {
        material.base_color = Color::BLACK;
    }
    let scene = dir.join("turtle_fills.scene.ron");
    save_scene_file(&scene, &loaded.def).unwrap();
    let model = model(&scene);
    let rules: Vec<FillRule> = loaded.def.shapes.iter().map(|s| s.fill_rule).collect();
    for view in &loaded.def.views {
        let orientation = Orientation::from_degrees(view.pitch, view.yaw);
        let image = render_one(&scene, &dir, "160x120", view.pitch, view.yaw);
        let f = framing(&model, orientation, &image);
        let pose = model.pose(orientation);
        let polygons: Vec<(Vec<DVec2>, FillRule)> = pose
            .draw_order
            .iter()
            .map(|&s| {
                let pixels = pose.shapes[s]
                    .points
                    .iter()
                    .map(|&p| f.to_pixel(p))
                    .collect();
                (pixels, rules[s])
            })
            .collect();
        let mut mismatched = 0;
        for (x, y, p) in image.enumerate_pixels() {
            let c = centre(x, y);
            let inside = polygons.iter().any(|(poly, rule)| {
                let w = winding_number(poly, c);
                match rule {
                    FillRule::NonZero => w != 0,
                    FillRule::EvenOdd => w % 2 != 0,
                }
            });
            if inside != (p.0[0] < 128) {
                mismatched += 1;
                let edge = polygons
                    .iter()
                    .map(|(poly, _)| distance_to_segments(poly, c))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    edge < 1.0,
                    "view {}: pixel ({x}, {y}) is {} px from any edge but rendered {}",
                    view.name,
                    edge,
                    if inside { "empty" } else { "covered" }
                );
            }
        }
        let total = (image.width() * image.height()) as usize;
        assert!(
            mismatched * 100 < total,
            "view {}: {mismatched} of {total} pixels differ",
            view.name
        );
    }
}

#[test]
fn the_bundled_scenes_render_at_twelve_orientations_including_poles_and_seam() {
    require_gpu!();
    for stem in super::BUNDLED_SCENES {
        let dir = scratch(&format!("twelve-{stem}"));
        let scene = bundled_scene(stem);
        // Six around the equator (yaw 180 is the seam), four at 45° up,
        // and both poles.
        let equator = dir.join("equator");
        render(&scene, &equator, &["--size", "96x72", "--orbit", "6"]);
        let raised = dir.join("raised");
        render(
            &scene,
            &raised,
            &[
                "--size", "96x72", "--orbit", "4", "--pitch", "45", "--yaw", "45",
            ],
        );
        let mut files: Vec<PathBuf> = (0..6)
            .map(|k| equator.join(format!("frame_{k:04}.png")))
            .chain((0..4).map(|k| raised.join(format!("frame_{k:04}.png"))))
            .collect();
        for pitch in ["90", "-90"] {
            let out = dir.join(format!("pole{pitch}.png"));
            render(&scene, &out, &["--size", "96x72", "--pitch", pitch]);
            files.push(out);
        }
        assert_eq!(files.len(), 12);
        for file in &files {
            let image = image::open(file).unwrap().to_rgb8();
            assert_eq!(image.dimensions(), (96, 72));
            let drawn = image.pixels().filter(|p| p.0 != WHITE).count();
            assert!(
                drawn > 96 * 72 / 50,
                "{}: only {drawn} pixels drawn",
                file.display()
            );
        }
    }
}

#[test]
fn an_outline_is_drawn_where_asked_and_nowhere_else() {
    require_gpu!();
    let dir = scratch("outline");
    let scene = render_scene("outline");
    let image = render_one(&scene, &dir, "192x96", 0.0, 0.0);
    let model = model(&scene);
    let f = framing(&model, Orientation::FRONT, &image);
    let square = |x0: f64, x1: f64| -> Vec<DVec2> {
        [(x0, -0.5), (x1, -0.5), (x1, 0.5), (x0, 0.5)]
            .iter()
            .map(|&(x, y)| f.to_pixel(DVec2::new(x, y)))
            .collect()
    };
    let outlined = square(-1.1, -0.1);
    let plain = square(0.1, 1.1);
    let half_width = 2.0;
    let mut on_line = 0;
    for (x, y, p) in image.enumerate_pixels() {
        let c = centre(x, y);
        let dark = p.0.iter().all(|&v| v < 128);
        let from_outlined = distance_to_segments(&outlined, c);
        if dark {
            assert!(
                from_outlined < half_width + 1.0,
                "dark pixel ({x}, {y}) {from_outlined} px from the outlined square"
            );
        }
        if from_outlined < half_width - 1.0 {
            assert!(dark, "pixel ({x}, {y}) on the outline is {:?}", p.0);
            on_line += 1;
        }
        if distance_to_segments(&plain, c) < 3.0 {
            assert!(
                !dark,
                "dark pixel ({x}, {y}) near the square without outline"
            );
        }
    }
    assert!(on_line > 100, "{on_line} pixels on the outline");
}

#[test]
fn render_reports_bad_arguments_and_missing_adapters_without_a_panic() {
    let dir = scratch("errors");
    let scene = render_scene("circle");
    let s = scene.to_str().unwrap();
    let out = dir.join("x.png");
    let o = out.to_str().unwrap();
    for (args, message) in [
        (
            vec!["render", s, "--out", o, "--size", "0x10"],
            "is not a side of 1 to 8192 pixels",
        ),
        (
            vec!["render", s, "--out", o, "--pitch", "91"],
            "--pitch 91 is outside [-90, 90]",
        ),
        (
            vec!["render", s, "--out", o, "--background", "blue"],
            "blue",
        ),
        (vec!["render", s, "--out", "x.jpg"], "must end in .png"),
        (
            vec!["render", s, "--out", o, "--orbit", "0"],
            "--orbit needs at least 1 frame",
        ),
    ] {
        let output = relief(&args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
    }
    // No Vulkan driver at all: a sentence saying what to install.
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_relief"))
        .args(["render", s, "--out", o])
        .env("VK_ICD_FILENAMES", dir.join("no-driver.json"))
        .env("VK_DRIVER_FILES", dir.join("no-driver.json"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("mesa-vulkan-drivers"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.exists());
}

/// A test scene (one shape) rendered at 128×96 from the front, its framing,
/// and its shape's contour in pixels.
fn render_front_of_first_shape(name: &str) -> (RgbImage, Framing, Vec<DVec2>) {
    let dir = scratch(name);
    let scene = render_scene(name);
    let image = render_one(&scene, &dir, "128x96", 0.0, 0.0);
    let model = model(&scene);
    let f = framing(&model, Orientation::FRONT, &image);
    let curve = model.pose(Orientation::FRONT).shapes[0]
        .points
        .iter()
        .map(|&p| f.to_pixel(p))
        .collect();
    (image, f, curve)
}

#[test]
fn an_open_curve_is_stroked_not_filled() {
    require_gpu!();
    let (image, _, curve) = render_front_of_first_shape("open_curve");
    let mut on_curve = 0;
    for (x, y, p) in image.enumerate_pixels() {
        let d = distance_to_polyline(&curve, false, centre(x, y));
        if d > 2.0 {
            // Under the arch too: an open curve has no inside.
            assert_eq!(p.0, WHITE, "pixel ({x}, {y}) {d} px from the curve");
        } else if d < 0.25 {
            on_curve += 1;
            assert!(
                p.0[0] > 200 && p.0[1] < 170,
                "pixel ({x}, {y}) on the curve is {:?}",
                p.0
            );
        }
    }
    assert!(on_curve > 30, "{on_curve} pixels on the curve");
}

#[test]
fn a_translucent_stroke_covers_its_width_once_round_its_sharp_corners_and_ends() {
    require_gpu!();
    let (image, _, curve) = render_front_of_first_shape("sharp_strokes");
    let half_width = 4.0;
    let reach = relief::math::stroke::MITER_LIMIT * half_width + 1.0;
    let mut stroke = Vec::new();
    for (x, y, p) in image.enumerate_pixels() {
        let d = distance_to_polyline(&curve, false, centre(x, y));
        if d < half_width - 1.0 {
            stroke.push(((x, y), p.0));
        } else if d > reach {
            assert_eq!(p.0, WHITE, "pixel ({x}, {y}) {d} px from the zigzag");
        }
    }
    assert!(stroke.len() > 300, "{} pixels on the stroke", stroke.len());
    // Translucent blue over white, the same everywhere: painted once
    // where quads and joins overlap, and nowhere left out (the outer side
    // of each sharp corner is its round join's alone).
    let (_, first) = stroke[0];
    assert!(
        first[0] > 60 && first[0] < 200 && first[2] > 240,
        "{first:?}"
    );
    for ((x, y), p) in &stroke {
        let off = (0..3).map(|i| p[i].abs_diff(first[i])).max().unwrap();
        assert!(off <= 1, "stroke pixel ({x}, {y}) is {p:?}, not {first:?}");
    }
}

#[test]
fn an_open_path_with_open_fill_is_filled_to_its_chord_and_stroked_open() {
    require_gpu!();
    let (image, f, curve) = render_front_of_first_shape("open_fill");
    // The outline is 0.06 model units wide, whatever the image size.
    let half = 0.03 * f.pixels_per_unit;
    let chord = [curve[0], curve[curve.len() - 1]];
    let (mut inside, mut on_stroke, mut on_chord) = (0, 0, 0);
    for (x, y, p) in image.enumerate_pixels() {
        let c = centre(x, y);
        let to_curve = distance_to_polyline(&curve, false, c);
        let to_chord = distance_to_polyline(&chord, false, c);
        if to_curve < half - 1.0 {
            on_stroke += 1;
            assert!(
                p.0.iter().all(|&v| v < 90),
                "stroke pixel ({x}, {y}) is {:?}",
                p.0
            );
        } else if winding_number(&curve, c) != 0 && to_curve > half + 1.0 && to_chord > 1.0 {
            inside += 1;
            assert_eq!(p.0, [224, 16, 16], "inside pixel ({x}, {y})");
        } else if to_chord < 0.5 && to_curve > half + 2.0 {
            // On the chord, away from the curve's ends: fill or background, never stroke.
            on_chord += 1;
            assert!(p.0[0] > 200, "chord pixel ({x}, {y}) is {:?}", p.0);
        } else if winding_number(&curve, c) == 0 && to_curve > half + 1.0 && to_chord > 1.0 {
            assert_eq!(p.0, WHITE, "outside pixel ({x}, {y})");
        }
    }
    assert!(
        inside > 500 && on_stroke > 30 && on_chord > 20,
        "{inside} {on_stroke} {on_chord}"
    );
}

#[test]
fn orbit_frames_are_the_single_frames_at_their_yaws() {
    require_gpu!();
    let dir = scratch("orbit");
    let scene = render_scene("overlap");
    let orbit = dir.join("orbit");
    render(
        &scene,
        &orbit,
        &["--size", "64x48", "--orbit", "4", "--pitch", "20"],
    );
    for k in 0..4 {
        let streamed = image::open(orbit.join(format!("frame_{k:04}.png"))).unwrap();
        let single = render_one(&scene, &dir, "64x48", 20.0, 90.0 * f64::from(k));
        assert!(
            streamed.to_rgb8() == single,
            "frame {k} differs from its single render"
        );
    }
}

#[test]
fn bench_times_every_effect_and_prints_json() {
    require_gpu!();
    let scene = render_scene("overlap");
    let output = relief(&[
        "bench",
        scene.to_str().unwrap(),
        "--size",
        "48x36",
        "--frames",
        "2",
        "--warmup",
        "1",
        "--json",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let runs = json["runs"].as_array().unwrap();
    let labels: Vec<&str> = runs.iter().map(|r| r["label"].as_str().unwrap()).collect();
    for expected in [
        "effect solid",
        "effect phong",
        "effect lava",
        "effect fur (soft, over phong)",
        "phong shapes 0 of 2",
        "phong shapes 2 of 2",
        "normal field per-pixel (phong)",
    ] {
        assert!(
            labels.contains(&expected),
            "{expected} missing from {labels:?}"
        );
    }
    for run in runs {
        let fps = run["fps"].as_f64().unwrap();
        assert!(fps.is_finite() && fps > 0.0, "{run}");
        let ms = |key: &str| {
            run["ms"][key]
                .as_f64()
                .unwrap_or_else(|| panic!("{run}: no ms.{key}"))
        };
        assert!(ms("min") <= ms("max"), "{run}");
    }
    let method = json["method"].as_str().unwrap();
    assert!(method.contains("wall-clock"));
    let run = |label: &str| runs.iter().find(|r| r["label"] == label).unwrap();
    if method.contains("timestamp queries") {
        assert!(run("effect phong")["gpu_ms"]["median"].as_f64().unwrap() > 0.0);
    }
    // Turning the light redraws spheres but evaluates each grid once, at the
    // first frame; turning the model evaluates them again every frame.
    let light = run("light turning only (phong)");
    assert_eq!(light["grids_evaluated"], 2, "{light}");
    let turning = run("effect phong")["grids_evaluated"].as_u64().unwrap();
    assert!(turning > 2, "{turning}");
}
