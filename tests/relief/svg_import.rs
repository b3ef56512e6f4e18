//! `relief import-svg` on the test drawings in `tests/svg/` (a snowman in a
//! front, a side and a top view, written for these tests).

use super::cli::relief;
use relief::math::DVec2;
use relief::math::contour_path::ContourPath;
use relief::math::orientation::Orientation;
use relief::math::polygon::{bounding_box, signed_area};
use relief::model::Model;
use relief::scene::format::{FillRule, StrokeUnits};
use relief::scene::load_scene_file;
use std::path::PathBuf;

const FRONT: &str = "front=0,0:tests/svg/snowman_front.svg";
const SIDE: &str = "side=0,90:tests/svg/snowman_side.svg";
const TOP: &str = "top=90,0:tests/svg/snowman_top.svg";

fn output(name: &str) -> PathBuf {
    let folder = super::support::temp_folder("import");
    folder.join(name)
}

fn import(extra: &[&str], name: &str) -> PathBuf {
    let out = output(name);
    let mut args = vec!["import-svg", "--view", FRONT, "--view", SIDE, "--view", TOP];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["-o", out.to_str().unwrap()]);
    let result = relief(&args);
    assert_eq!(
        result.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    out
}

#[test]
fn the_snowman_imports_with_matching_styles_and_groups() {
    let out = import(&[], "snowman.scene.ron");
    let check = relief(&["check", out.to_str().unwrap()]);
    assert_eq!(
        check.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    let scene = load_scene_file(&out).unwrap().def;
    let names: Vec<&str> = scene.shapes.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "body",
            "belt",
            "buttons",
            "buttons#2",
            "head parts/head",
            "head parts/face/eye_left",
            "head parts/face/eye_right",
            "head parts/face/nose",
            "head parts/face/mouth",
            "head parts/hat_group/hat",
            "arm"
        ]
    );
    let shape = |name: &str| scene.shapes.iter().find(|s| s.name == name).unwrap();
    let views_of = |name: &str| {
        shape(name)
            .contours
            .iter()
            .map(|(v, _)| v.to_string())
            .collect::<Vec<_>>()
    };
    // Matched by inkscape:label (front, side) and by the shown name (top's id).
    assert_eq!(views_of("body"), ["front", "side", "top"]);
    assert_eq!(
        views_of("head parts/face/eye_left"),
        ["front"],
        "absent from the side and top views"
    );
    assert_eq!(views_of("buttons#2"), ["front", "side"]);
    assert_eq!(views_of("arm"), ["front"]);
    assert!(!shape("head parts/face/mouth").closed, "an open stroke");
    assert!(!shape("arm").closed, "a <line> is a stroke");
    assert!(
        shape("belt").closed && !shape("belt").filled,
        "an unfilled closed outline"
    );
    assert_eq!(shape("head parts/face/nose").fill_rule, FillRule::EvenOdd);
    assert_eq!(shape("head parts/head").groups, ["head parts"]);
    assert_eq!(
        shape("head parts/face/eye_left").groups,
        ["head parts", "face"]
    );
    // A 2 px stroke, in model units: the body (a circle 100 px across) sets the scale.
    let outline = shape("body").outline.as_ref().unwrap();
    let body = ContourPath::parse_svg(shape("body").contours.get("front").unwrap(), true).unwrap();
    let xs: Vec<f64> = body
        .segments
        .iter()
        .flat_map(|c| [c.p0.x, c.p3.x])
        .collect();
    let scale = (xs.iter().copied().fold(f64::MIN, f64::max)
        - xs.iter().copied().fold(f64::MAX, f64::min))
        / 100.0;
    assert_eq!(outline.units, StrokeUnits::Model);
    assert!(
        (outline.width - 2.0 * scale).abs() < 1e-4,
        "{} vs {}",
        outline.width,
        2.0 * scale
    );
    assert_eq!(outline.color.to_string(), "#8090a0");
    // The snowman's layers and groups are parts, but not the layer around everything.
    assert_eq!(
        scene.parts,
        ["head parts", "head parts/face", "head parts/hat_group"]
    );
    let material = |name: &str| {
        scene
            .materials
            .iter()
            .find(|m| m.name == shape(name).material)
            .unwrap()
    };
    assert_eq!(material("body").base_color.to_string(), "#f4f7fb");
    assert_eq!(
        material("arm").base_color.to_string(),
        "#6b3518",
        "strokes take the stroke colour"
    );
    assert_eq!(scene.materials.len(), 6, "one material per distinct colour");
}

#[test]
fn key_views_reproduce_the_drawings_in_model_space() {
    // Page origin, 0.01 model units per pixel: page (x, y) ↦ (0.01 x, −0.01 y).
    let out = import(
        &["--origin", "page", "--scale", "0.01"],
        "snowman_page.scene.ron",
    );
    let loaded = load_scene_file(&out).unwrap();
    let model = Model::build(&loaded).unwrap();
    let index = |name: &str| model.names.iter().position(|n| n == name).unwrap();
    let points = |pitch: f64, yaw: f64, name: &str| {
        model.pose(Orientation::from_degrees(pitch, yaw)).shapes[index(name)]
            .points
            .clone()
    };
    // usvg draws circles with cubic arcs, within 3e-4 of the radius.
    const TOLERANCE: f64 = 5e-4;
    let ellipse_error = |points: &[DVec2], center: DVec2, radii: DVec2| {
        points
            .iter()
            .map(|p| ((*p - center) / radii).length() - 1.0)
            .map(f64::abs)
            .fold(0.0, f64::max)
    };
    // Front: <circle cx=100 cy=140 r=50>.
    let front = points(0.0, 0.0, "body");
    assert!(ellipse_error(&front, DVec2::new(1.0, -1.4), DVec2::splat(0.5)) < TOLERANCE);
    // Side: <ellipse cx=100 cy=140 rx=45 ry=50>.
    let side = points(0.0, 90.0, "body");
    assert!(ellipse_error(&side, DVec2::new(1.0, -1.4), DVec2::new(0.45, 0.5)) < TOLERANCE);
    // Top: the page is 52.92 mm with a 200-unit viewBox, i.e. 200 px.
    let top = points(90.0, 0.0, "body");
    assert!(ellipse_error(&top, DVec2::new(1.0, -1.0), DVec2::splat(0.5)) < TOLERANCE);
    // The hat sits in translate(100 30): x 80..120, y 5..30.
    let (lo, hi) = bounding_box(&points(0.0, 0.0, "head parts/hat_group/hat")).unwrap();
    assert!(
        (lo - DVec2::new(0.8, -0.3)).length() < 1e-6
            && (hi - DVec2::new(1.2, -0.05)).length() < 1e-6,
        "{lo} {hi}"
    );
}

#[test]
fn drawings_with_different_nodes_interpolate_without_twisting() {
    // The head is a circle (4 arcs) in front and a 9-point polygon that starts
    // at its bottom in the side view.
    let out = import(&[], "snowman_twist.scene.ron");
    let model = Model::build(&load_scene_file(&out).unwrap()).unwrap();
    let head = model
        .names
        .iter()
        .position(|n| n == "head parts/head")
        .unwrap();
    let area = |yaw: f64| {
        signed_area(&model.pose(Orientation::from_degrees(0.0, yaw)).shapes[head].points)
    };
    let smallest_key = area(0.0).min(area(90.0));
    for yaw in [15.0, 30.0, 45.0, 60.0, 75.0] {
        assert!(
            area(yaw) > 0.95 * smallest_key,
            "head area {} at yaw {yaw} (keys {smallest_key})",
            area(yaw)
        );
    }
}

#[test]
fn bad_imports_are_explained_with_exit_code_2() {
    let out = output("never.scene.ron");
    let out = out.to_str().unwrap();
    let cases: [(&[&str], &str); 7] = [
        (
            &["--view", "front=0,0:tests/svg/missing.svg"],
            "tests/svg/missing.svg: cannot read the file",
        ),
        (
            &["--view", "front=0,0:tests/svg/bad/not_svg.svg"],
            "tests/svg/bad/not_svg.svg: not an SVG file",
        ),
        (
            &["--view", "front=0,0:tests/svg/bad/html.svg"],
            "tests/svg/bad/html.svg: not an SVG file: the document's root element is <html>",
        ),
        (
            &["--view", "front=0,0:tests/svg/bad/nothing_drawable.svg"],
            "tests/svg/bad/nothing_drawable.svg: no drawable elements",
        ),
        (
            &[
                "--view",
                FRONT,
                "--view",
                "side=0,90:tests/svg/bad/other_ids.svg",
            ],
            "no element is shared between the views",
        ),
        (
            &["--view", "front:tests/svg/snowman_front.svg"],
            "relief import-svg: bad --view \"front:tests/svg/snowman_front.svg\"",
        ),
        (
            &[
                "--view",
                "front=0,0:tests/svg/snowman_front.svg",
                "--scale",
                "-1",
            ],
            "relief import-svg: --scale -1 must be a positive number",
        ),
    ];
    for (views, expected) in cases {
        let mut args = vec!["import-svg"];
        args.extend_from_slice(views);
        args.extend_from_slice(&["-o", out]);
        let result = relief(&args);
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert_eq!(result.status.code(), Some(2), "{views:?}: {stderr}");
        assert!(
            stderr.starts_with(expected),
            "{views:?}\n  expected {expected}\n  got      {stderr}"
        );
        assert!(
            !std::path::Path::new(out).exists(),
            "nothing is written on failure"
        );
    }
}

#[test]
fn relief_render_draws_the_imported_snowman() {
    require_gpu!();
    let scene = import(&[], "snowman_render.scene.ron");
    let png = output("snowman.png");
    let result = relief(&[
        "render",
        scene.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
        "--size",
        "160x160",
        "--pitch",
        "15",
        "--yaw",
        "30",
        "--background",
        "#4080c0",
    ]);
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let image = image::open(&png).unwrap().to_rgb8();
    let count = |rgb: [u8; 3]| {
        image
            .pixels()
            .filter(|p| p.0.iter().zip(rgb).all(|(&a, b)| a.abs_diff(b) <= 6))
            .count()
    };
    // Snow (body and head), the hat, the orange nose, the brown arm (a stroke).
    for (what, rgb, at_least) in [
        ("snow", [0xf4, 0xf7, 0xfb], 1000),
        ("hat", [0x20, 0x20, 0x20], 30),
        ("nose", [0xf0, 0x80, 0x20], 3),
        ("arm", [0x6b, 0x35, 0x18], 5),
    ] {
        let n = count(rgb);
        assert!(
            n >= at_least,
            "{what}: {n} pixels, expected at least {at_least}"
        );
    }
}
