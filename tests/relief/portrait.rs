//! The test portrait of `tests/svg/portrait/` (a front, one three-quarter
//! view at yaw −42, a top view at pitch 35; locks of hair with no names, an
//! off-centre parting, a nose open at the front and filled at
//! three-quarter), imported with `--mirror`: the other side and below the
//! drawings, as drawn.

use super::character_head::import_views;
use super::cli::relief;
use super::crate_root;
use super::fidelity::{CheckAt, PageOrigin, check_views_placed};
use super::render::{framing, render, scratch};
use image::RgbImage;
use relief::math::DVec2;
use relief::math::orientation::Orientation;
use relief::math::paint_order::drawings_overlap;
use relief::math::polygon::winding_number;
use relief::model::Model;
use relief::scene::{LoadedScene, load_scene_file};
use std::path::PathBuf;

/// The three views, as `--view` takes them.
pub(super) const VIEWS: [&str; 3] = [
    "front=0,0:tests/svg/portrait/front.svg",
    "three_quarter=0,-42:tests/svg/portrait/three_quarter.svg",
    "top=35,0:tests/svg/portrait/top.svg",
];

/// Imports the portrait with `--mirror` (and `extra`) into `name`; the
/// scene file and what import printed on stdout.
pub(super) fn import_portrait(extra: &[&str], name: &str) -> (PathBuf, String) {
    let options: Vec<&str> = std::iter::once("--mirror")
        .chain(extra.iter().copied())
        .collect();
    let (out, stdout, _) = import_views("portrait", &VIEWS, &options, name);
    (out, stdout)
}

fn portrait() -> (LoadedScene, Model) {
    let (out, _) = import_portrait(&[], "portrait.scene.ron");
    let loaded = load_scene_file(&out).unwrap();
    let model = Model::build(&loaded).unwrap();
    (loaded, model)
}

/// The unnamed locks from the parting, and the two side locks.
const PARTING_LOCKS: [&str; 5] = [
    "Hair front/path1042",
    "Hair front/path1044",
    "Hair front/path1046",
    "Hair front/path1048",
    "Hair front/path1050",
];

#[test]
fn import_pairs_the_side_locks_by_geometry_and_leaves_the_locks_of_the_parting_alone() {
    let (_, stdout) = import_portrait(&[], "portrait_summary.scene.ron");
    assert!(
        stdout.contains("9 twin pairs (1 by geometry), 7 shapes their own mirror, 5 alone"),
        "{stdout}"
    );
    assert!(
        stdout.contains(
            "paired by geometry (their mirrored drawings match): Hair front/path2201 ↔ Hair front/path2203"
        ),
        "{stdout}"
    );
    let alone = stdout
        .lines()
        .find(|l| l.trim_start().starts_with("alone"))
        .unwrap_or_else(|| panic!("{stdout}"));
    for lock in PARTING_LOCKS {
        assert!(alone.contains(lock), "{alone}");
    }
    // The nose (a line drawn beside the middle) and the face are their own mirror.
    assert!(
        !alone.contains("Nose") && !alone.contains("face"),
        "{alone}"
    );
    // Named twins are found by name as before.
    assert!(stdout.contains("LeftEye ↔ Head/Eyes/RightEye"), "{stdout}");
}

/// How the sweep frames the head: zoom and the model point at the image's
/// middle, the same for every orientation.
struct HeadFrame {
    zoom: f64,
    centre: DVec2,
}

/// The head and hair at the front, filling 90 % of a `size` image, centred
/// on the model's plane x = 0: mirroring such an image left to right
/// mirrors the model.
fn head_frame(loaded: &LoadedScene, model: &Model, size: u32) -> HeadFrame {
    let pose = model.pose(Orientation::FRONT);
    let points: Vec<DVec2> = (0..loaded.def.shapes.len())
        .filter(|&s| {
            let name = &loaded.def.shapes[s].name;
            name.starts_with("Head") || name.starts_with("Hair")
        })
        .flat_map(|s| pose.shapes[s].points.iter().copied())
        .collect();
    let (lo, hi) = relief::math::polygon::bounding_box(&points).unwrap();
    let fitted = framing(model, Orientation::FRONT, &RgbImage::new(size, size));
    let extent = (hi - lo)
        .x
        .max(2.0 * lo.x.abs().max(hi.x.abs()))
        .max((hi - lo).y);
    HeadFrame {
        zoom: 0.9 * f64::from(size) / (extent * fitted.pixels_per_unit),
        centre: DVec2::new(0.0, 0.5 * (lo.y + hi.y)),
    }
}

/// A Solid render of the portrait at (pitch, yaw), framed by `frame`.
fn framed_render(
    scene: &std::path::Path,
    model: &Model,
    frame: &HeadFrame,
    yaw: f64,
    size: u32,
) -> RgbImage {
    let dir = scratch("portrait_sweep");
    let o = Orientation::from_degrees(0.0, yaw);
    let fitted = framing(model, o, &RgbImage::new(size, size));
    let pan = (fitted.center - frame.centre) * fitted.pixels_per_unit * frame.zoom;
    let out = dir.join(format!("y{yaw}.png"));
    let (y, s, z) = (
        yaw.to_string(),
        format!("{size}x{size}"),
        frame.zoom.to_string(),
    );
    let pan = format!("{},{}", pan.x, pan.y);
    render(
        scene,
        &out,
        &["--size", &s, "--yaw", &y, "--zoom", &z, "--pan", &pan],
    );
    image::open(&out).unwrap().to_rgb8()
}

/// Hair and skin colours of the drawings (fills only: outlines are neither).
const HAIR: [[u8; 3]; 3] = [[0x4e, 0x30, 0x1a], [0x6b, 0x44, 0x26], [0x5c, 0x39, 0x20]];
const SKIN: [[u8; 3]; 3] = [[0xf2, 0xc9, 0xa0], [0xee, 0xc0, 0x96], [0xe6, 0xb8, 0x8e]];

fn near(p: [u8; 3], palette: &[[u8; 3]]) -> bool {
    palette.iter().any(|c| {
        let d: i32 = (0..3)
            .map(|i| (i32::from(p[i]) - i32::from(c[i])).pow(2))
            .sum();
        d < 20 * 20
    })
}

/// Pixels that are hair in `a` where `b` has skin.
fn hair_over_skin(a: &RgbImage, b: &RgbImage) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| near(p.0, &HAIR) && near(q.0, &SKIN))
        .count()
}

fn mirrored_image(image: &RgbImage) -> RgbImage {
    image::imageops::flip_horizontal(image)
}

#[test]
fn on_the_mirrored_side_hair_covers_the_face_no_more_than_on_the_drawn_side() {
    require_gpu!();
    let (scene, _) = import_portrait(&[], "portrait_sweep.scene.ron");
    let loaded = load_scene_file(&scene).unwrap();
    let model = Model::build(&loaded).unwrap();
    let frame = head_frame(&loaded, &model, 256);
    let mut report = Vec::new();
    for psi in [0.0, 5.0, 10.0, 15.0, 20.0, 30.0, 45.0, 60.0] {
        // The drawn side is at negative yaw; its mirror at positive yaw.
        let mirrored_side = framed_render(&scene, &model, &frame, psi, 256);
        let drawn_side = mirrored_image(&framed_render(&scene, &model, &frame, -psi, 256));
        let over = hair_over_skin(&mirrored_side, &drawn_side);
        let under = hair_over_skin(&drawn_side, &mirrored_side);
        report.push(format!("ψ = {psi}: {over} / {under}"));
        assert!(
            over as f64 <= 1.3 * under as f64,
            "yaw ±{psi}: hair over skin on the mirrored side {over}, on the drawn side {under}: {report:?}"
        );
    }
    println!(
        "hair over skin, mirrored side / drawn side: {}",
        report.join("; ")
    );
}

#[test]
fn the_mirrored_three_quarter_view_looks_like_its_drawing_mirrored() {
    require_gpu!();
    let specs: Vec<String> = VIEWS.iter().map(|v| v.to_string()).collect();
    let svg = |file: &str| std::fs::read_to_string(crate_root().join(file)).unwrap();
    let check = |name: &str, pitch: f64, yaw: f64, file: &str, mirrored: bool| CheckAt {
        name: name.into(),
        pitch,
        yaw,
        svg: svg(file),
        mirrored,
        params: Vec::new(),
    };
    check_views_placed(
        "portrait_mirrored",
        &specs,
        &["--mirror"],
        &[
            check("front", 0.0, 0.0, "tests/svg/portrait/front.svg", false),
            check(
                "three_quarter",
                0.0,
                -42.0,
                "tests/svg/portrait/three_quarter.svg",
                false,
            ),
            check("top", 35.0, 0.0, "tests/svg/portrait/top.svg", false),
            check(
                "other_three_quarter",
                0.0,
                42.0,
                "tests/svg/portrait/three_quarter.svg",
                true,
            ),
        ],
        // Each page's middle is the model's plane of symmetry (the front's is).
        PageOrigin::Centre,
    );
}

/// Whether `over` is drawn after `under` in `pose`.
fn drawn_after(pose: &relief::math::pose::ModelPose, over: usize, under: usize) -> bool {
    let rank = |x: usize| pose.draw_order.iter().position(|&y| y == x);
    matches!((rank(over), rank(under)), (Some(a), Some(b)) if a > b)
}

/// Whether shape `a`'s outline lies mostly inside `b`'s in `pose` (half its samples or more).
fn mostly_inside(pose: &relief::math::pose::ModelPose, a: usize, b: usize) -> bool {
    let points = &pose.shapes[a].points;
    let inside = points
        .iter()
        .filter(|p| winding_number(&pose.shapes[b].points, **p) != 0)
        .count();
    2 * inside >= points.len()
}

#[test]
fn below_the_drawings_and_past_the_last_side_what_the_nearest_drawn_view_shows_stays_shown() {
    let (loaded, model) = portrait();
    let shapes = loaded.def.shapes.len();
    let closed: Vec<bool> = loaded.def.shapes.iter().map(|s| s.closed).collect();
    let name = |s: usize| loaded.def.shapes[s].name.as_str();
    // Orientations past the drawn and mirrored views' hull (pitch 0…35,
    // yaw −42…42), within the default range, every 2°, with the nearest
    // orientation of the hull.
    let mut sweep: Vec<((f64, f64), (f64, f64))> = Vec::new();
    for pitch in (-20..=0).step_by(2) {
        for yaw in (-60..=60).step_by(2) {
            let (p, y) = (f64::from(pitch), f64::from(yaw));
            sweep.push(((p, y), (p.max(0.0), y.clamp(-42.0, 42.0))));
        }
    }
    for pitch in (0..=34).step_by(2) {
        for yaw in (44..=62).step_by(2) {
            let (p, y) = (f64::from(pitch), f64::from(yaw));
            sweep.push(((p, y), (p, 42.0)));
            sweep.push(((p, -y), (p, -42.0)));
        }
    }
    let mut checked = 0;
    let mut lost = Vec::new();
    for ((pitch, yaw), (hp, hy)) in sweep {
        let here = model.pose(Orientation::from_degrees(pitch, yaw));
        let held = model.pose(Orientation::from_degrees(hp, hy));
        for s in 0..shapes {
            if !held.shapes[s].visible() {
                continue;
            }
            checked += 1;
            if !here.shapes[s].visible() {
                lost.push(format!("{} hidden at ({pitch}, {yaw})", name(s)));
                continue;
            }
            // Not covered by a shape it was drawn over there.
            for t in 0..shapes {
                if t == s
                    || !held.shapes[t].visible()
                    || !drawn_after(&held, s, t)
                    || !drawings_overlap(
                        &held.shapes[s].points,
                        closed[s],
                        &held.shapes[t].points,
                        closed[t],
                    )
                {
                    continue;
                }
                if drawn_after(&here, t, s) && closed[t] && mostly_inside(&here, s, t) {
                    lost.push(format!(
                        "{} covered by {} at ({pitch}, {yaw})",
                        name(s),
                        name(t)
                    ));
                }
            }
        }
    }
    println!("held sweep: {checked} shapes shown at the hull, none lost");
    assert!(checked > 10_000, "{checked}");
    assert!(
        lost.is_empty(),
        "{} lost: {:?}",
        lost.len(),
        &lost[..lost.len().min(12)]
    );
}

/// Orientations beyond the drawings where `tests/svg/portrait/beyond/`
/// holds the portrait's 3D sketch as seen from there.
const BEYOND: [(f64, f64); 7] = [
    (-20.0, 0.0),
    (-20.0, -30.0),
    (-20.0, 30.0),
    (-10.0, 15.0),
    (0.0, -60.0),
    (0.0, 60.0),
    (15.0, 58.0),
];

/// The share of the union of two closed outlines that both cover, on a
/// 160 × 160 grid over their boxes.
fn overlap_share(a: &[DVec2], b: &[DVec2]) -> f64 {
    let (alo, ahi) = relief::math::polygon::bounding_box(a).unwrap();
    let (blo, bhi) = relief::math::polygon::bounding_box(b).unwrap();
    let (lo, hi) = (alo.min(blo), ahi.max(bhi));
    let (mut both, mut either) = (0usize, 0usize);
    const CELLS: usize = 160;
    for i in 0..CELLS {
        for j in 0..CELLS {
            let p = lo
                + (hi - lo)
                    * DVec2::new(
                        (i as f64 + 0.5) / CELLS as f64,
                        (j as f64 + 0.5) / CELLS as f64,
                    );
            let (x, y) = (winding_number(a, p) != 0, winding_number(b, p) != 0);
            both += usize::from(x && y);
            either += usize::from(x || y);
        }
    }
    both as f64 / either.max(1) as f64
}

#[test]
fn beyond_the_drawings_the_shapes_keep_close_to_the_sketch_they_were_drawn_from() {
    let (scene, _) = import_portrait(
        &["--origin", "page-center", "--scale", "0.01"],
        "portrait_truth.scene.ron",
    );
    let loaded = load_scene_file(&scene).unwrap();
    let model = Model::build(&loaded).unwrap();
    let folder = super::support::temp_folder("portrait");
    let mut report = Vec::new();
    let (mut worst, mut worst_below) = (1.0f64, 1.0f64);
    for (pitch, yaw) in BEYOND {
        let file = format!("tests/svg/portrait/beyond/p{pitch}_y{yaw}.svg");
        let out = folder.join(format!("truth_p{pitch}_y{yaw}.scene.ron"));
        let view = format!("truth={pitch},{yaw}:{file}");
        let imported = relief(&[
            "import-svg",
            "--view",
            &view,
            "--origin",
            "page-center",
            "--scale",
            "0.01",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(
            imported.status.success(),
            "{}",
            String::from_utf8_lossy(&imported.stderr)
        );
        let truth = load_scene_file(&out).unwrap();
        let pose = model.pose(Orientation::from_degrees(pitch, yaw));
        // Truth outlines by name, sampled.
        let outlines: Vec<(usize, Vec<DVec2>)> = truth
            .def
            .shapes
            .iter()
            .zip(&truth.parsed.shapes)
            .filter(|(s, _)| s.closed)
            .filter_map(|(s, parsed)| {
                let index = loaded.def.shapes.iter().position(|t| t.name == s.name)?;
                let path = &parsed.contours[0].as_ref()?.path;
                let sampled = relief::math::contour_sampling::sample_contour(path, 128).ok()?;
                Some((index, sampled.points))
            })
            .collect();
        // Aligned on the drawings' boxes (each view's page is placed on its own).
        let box_of = |points: &mut dyn Iterator<Item = DVec2>| {
            let all: Vec<DVec2> = points.collect();
            let (lo, hi) = relief::math::polygon::bounding_box(&all).unwrap();
            0.5 * (lo + hi)
        };
        // Aligned on the face (each view's page is placed on its own).
        let face = loaded
            .def
            .shapes
            .iter()
            .position(|s| s.name == "Head/face")
            .unwrap();
        let (_, truth_face) = outlines.iter().find(|(s, _)| *s == face).unwrap();
        let shift = box_of(&mut pose.shapes[face].points.iter().copied())
            - box_of(&mut truth_face.iter().copied());
        let mut shares = Vec::new();
        for (s, points) in &outlines {
            let moved: Vec<DVec2> = points.iter().map(|p| *p + shift).collect();
            let share = if pose.shapes[*s].visible() {
                overlap_share(&pose.shapes[*s].points, &moved)
            } else {
                0.0
            };
            shares.push(share);
        }
        let mean = shares.iter().sum::<f64>() / shares.len().max(1) as f64;
        worst = worst.min(mean);
        if pitch < 0.0 {
            worst_below = worst_below.min(mean);
        }
        report.push(format!(
            "({pitch}, {yaw}): {:.1} % over {} shapes",
            100.0 * mean,
            shares.len()
        ));
    }
    println!(
        "beyond the drawings, mean overlap with the sketch: {}",
        report.join("; ")
    );
    // Below the drawings, three times what the derived views give (11 % at
    // pitch −20); past the last side, as the derived views.
    assert!(worst_below >= 0.33, "{report:?}");
    assert!(worst > 0.1, "{report:?}");
}

/// `def` with every per-view fill colour at `view` made its shape's
/// material colour (a copy of its material, of that base colour) and the
/// styles' colours taken out: at `view` it must look like `def` itself,
/// whatever the effect.
fn baked_at(def: &relief::scene::format::SceneDef, view: &str) -> relief::scene::format::SceneDef {
    let mut baked = def.clone();
    for (i, shape) in def.shapes.iter().enumerate() {
        let Some(colour) = shape.styles.get(view).and_then(|s| s.fill) else {
            continue;
        };
        let own = def
            .materials
            .iter()
            .find(|m| m.name == shape.material)
            .unwrap();
        let name = format!("baked_{i}");
        baked.materials.push(relief::scene::format::MaterialDef {
            name: name.clone(),
            base_color: colour,
            effect: own.effect.clone(),
        });
        baked.shapes[i].material = name;
        for (_, style) in baked.shapes[i].styles.0.iter_mut() {
            style.fill = None;
        }
    }
    baked
}

/// Share of pixels whose colours are within `tolerance` of each other.
fn agreement(a: &RgbImage, b: &RgbImage, tolerance: i32) -> f64 {
    let close = a
        .pixels()
        .zip(b.pixels())
        .filter(|(p, q)| (0..3).all(|i| (i32::from(p.0[i]) - i32::from(q.0[i])).abs() <= tolerance))
        .count();
    close as f64 / (a.width() * a.height()) as f64
}

#[test]
fn a_views_own_fill_colour_shows_under_phong_and_cel_as_its_material_lit_in_that_colour() {
    require_gpu!();
    let (scene, _) = import_portrait(&[], "portrait_fill.scene.ron");
    let def = load_scene_file(&scene).unwrap().def;
    // The face is darker at three-quarter, the nose filled there only.
    let face = def.shapes.iter().find(|s| s.name == "Head/face").unwrap();
    assert!(
        face.styles
            .get("three_quarter")
            .and_then(|s| s.fill)
            .is_some()
    );
    let dir = scratch("portrait_fill");
    let mut report = Vec::new();
    for effect in ["phong", "cel"] {
        for (view, pitch, yaw) in [("front", 0.0, 0.0), ("three_quarter", 0.0, -42.0)] {
            let baked = dir.join(format!("baked_{view}.scene.ron"));
            relief::scene::save_scene_file(&baked, &baked_at(&def, view)).unwrap();
            let shot = |file: &std::path::Path, name: &str| {
                let out = dir.join(format!("{name}_{effect}_{view}.png"));
                let (p, y) = (f64::to_string(&pitch), f64::to_string(&yaw));
                render(
                    file,
                    &out,
                    &[
                        "--size", "256x256", "--pitch", &p, "--yaw", &y, "--effect", effect,
                    ],
                );
                image::open(&out).unwrap().to_rgb8()
            };
            let styled = shot(&scene, "styled");
            let lit = shot(&baked, "baked");
            let share = agreement(&styled, &lit, 3);
            report.push(format!("{effect} at {view}: {:.2} %", 100.0 * share));
            assert!(share >= 0.98, "{report:?}");
        }
    }
    println!(
        "a view's fill under shading, like its material lit in that colour: {}",
        report.join("; ")
    );
}

#[test]
fn at_the_mirrored_view_a_twin_brings_its_own_style() {
    let (scene, _) = import_portrait(&[], "portrait_twin_style.scene.ron");
    let mut def = load_scene_file(&scene).unwrap().def;
    // The right brow is drawn red at three-quarter (its near side).
    let red = relief::scene::color::Color::rgb(0xd0, 0x20, 0x20);
    let right = def
        .shapes
        .iter()
        .position(|s| s.name == "Head/Brows/RightBrow/brow")
        .unwrap();
    let left = def
        .shapes
        .iter()
        .position(|s| s.name == "Head/Brows/LeftBrow/brow")
        .unwrap();
    def.shapes[right].styles.0.push((
        "three_quarter".into(),
        relief::scene::format::ViewStyleDef {
            fill: Some(red),
            ..Default::default()
        },
    ));
    let file = scene.with_file_name("portrait_red_brow.scene.ron");
    relief::scene::save_scene_file(&file, &def).unwrap();
    let loaded = load_scene_file(&file).unwrap();
    let model = Model::build(&loaded).unwrap();
    let posed = |s: usize, yaw: f64| {
        let styles =
            relief::model::view_styles::resolve_shape_styles(&loaded.def, &loaded.parsed, s)
                .expect("the brows have styles");
        let blend = model.space.blend_at(Orientation::from_degrees(0.0, yaw));
        let weights = model.space.style_weights(s, &blend);
        relief::math::view_style::blend_view_styles(&styles.0, &weights).fill
    };
    let linear = |c: relief::scene::color::Color| {
        relief::math::DVec3::new(
            relief::scene::color::srgb_to_linear(c.r),
            relief::scene::color::srgb_to_linear(c.g),
            relief::scene::color::srgb_to_linear(c.b),
        )
    };
    let close = |a: relief::math::DVec3, b: relief::math::DVec3| (a - b).abs().max_element() < 1e-9;
    // At the drawn view the right brow is red, the left its own colour.
    assert!(close(posed(right, -42.0), linear(red)));
    assert!(!close(posed(left, -42.0), linear(red)));
    // At the mirrored view the left brow shows the right brow's drawing,
    // and so its red; the right brow shows the left's, in the left's colour.
    assert!(
        close(posed(left, 42.0), linear(red)),
        "{:?}",
        posed(left, 42.0)
    );
    assert!(!close(posed(right, 42.0), linear(red)));
    // At the front both are their own.
    assert!(!close(posed(left, 0.0), linear(red)) && !close(posed(right, 0.0), linear(red)));
}
