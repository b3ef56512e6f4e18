//! The artist's controls (issue "overlap and visibility regions, boolean
//! shapes, anchorless strokes, roll") on `assets/scenes/controls.scene.ron`,
//! `tests/render_scenes/union.scene.ron` and the clipped face of
//! `tests/svg/clip/`: posed through the library, rendered through `relief
//! render`.

use super::cli::relief;
use super::render::{framing, render, scratch};
use super::{bundled_scene, crate_root};
use image::RgbImage;
use relief::math::DVec2;
use relief::math::boolean_region::BooleanExpr;
use relief::math::orientation::Orientation;
use relief::math::polygon::{distance_to_polyline, winding_number};
use relief::model::Model;
use relief::scene::load_scene_file;
use std::path::Path;

fn model_of(path: &Path) -> (relief::scene::LoadedScene, Model) {
    let loaded = load_scene_file(path).unwrap();
    let model = Model::build(&loaded).unwrap();
    (loaded, model)
}

fn index(model: &Model, name: &str) -> usize {
    model
        .names
        .iter()
        .position(|n| n == name)
        .unwrap_or_else(|| panic!("no shape {name:?}"))
}

#[test]
fn complementary_mouths_show_exactly_one_at_1000_random_orientations() {
    let (_, model) = model_of(&bundled_scene("controls"));
    let (front, profile) = (index(&model, "MouthFront"), index(&model, "MouthProfile"));
    let mut rng = crate::fuzz_harness::rng::Rng::new(7);
    let (mut fronts, mut profiles) = (0, 0);
    for _ in 0..1000 {
        let pitch = -90.0 + 180.0 * rng.unit();
        let yaw = -180.0 + 360.0 * rng.unit();
        let pose = model.pose(Orientation::from_degrees(pitch, yaw));
        let shown = [front, profile].map(|s| pose.shapes[s].visible());
        assert_eq!(
            shown.iter().filter(|v| **v).count(),
            1,
            "at pitch {pitch:.1}, yaw {yaw:.1}: front {}, profile {}",
            shown[0],
            shown[1]
        );
        fronts += usize::from(shown[0]);
        profiles += usize::from(shown[1]);
    }
    assert!(fronts > 100 && profiles > 100, "{fronts} / {profiles}");
}

#[test]
fn the_overlap_region_puts_the_hair_over_the_ears_only_inside_it() {
    let path = bundled_scene("controls");
    let (_, model) = model_of(&path);
    let (hair, ear) = (index(&model, "Hair"), index(&model, "EarRight"));
    // The same model without the region's rule (the tongue's stays).
    let mut loaded = load_scene_file(&path).unwrap();
    loaded.def.overlaps.retain(|o| o.above != "Hair");
    loaded.parsed.rules.overlaps.retain(|r| r.front != hair);
    let unruled = Model::build(&loaded).unwrap();
    let rank = |m: &Model, yaw: f64, s: usize| {
        let pose = m.pose(Orientation::from_degrees(0.0, yaw));
        pose.draw_order.iter().position(|&t| t == s)
    };
    // Inside the back half (yaw 95–265) the hair is drawn after the ear.
    for yaw in [120.0, 180.0, -150.0] {
        let (h, e) = (rank(&model, yaw, hair), rank(&model, yaw, ear));
        assert!(h > e, "yaw {yaw}: hair {h:?}, ear {e:?}");
    }
    // Somewhere inside, that is the rule's doing: unruled, the ear is on top.
    assert!(
        [120.0, 180.0, -150.0]
            .iter()
            .any(|&yaw| rank(&unruled, yaw, hair) < rank(&unruled, yaw, ear)),
        "the rule changes nothing"
    );
    // Outside the region the order is the unruled one.
    for yaw in [0.0, 45.0, 90.0, -60.0] {
        let pose = model.pose(Orientation::from_degrees(0.0, yaw));
        let plain = unruled.pose(Orientation::from_degrees(0.0, yaw));
        assert_eq!(pose.draw_order, plain.draw_order, "yaw {yaw}");
    }
}

#[test]
fn anchorless_ears_slide_between_their_drawn_centres() {
    let (_, model) = model_of(&bundled_scene("controls"));
    let ear = index(&model, "EarRight");
    assert!(!model.space.anchor(ear).depth_seen);
    let front = model.pose(Orientation::FRONT).shapes[ear].center;
    let side = model.pose(Orientation::from_degrees(0.0, 90.0)).shapes[ear].center;
    assert!(
        (front - DVec2::new(0.95, 0.75)).length() < 1e-3,
        "{front:?}"
    );
    assert!((side - DVec2::new(0.25, 0.78)).length() < 1e-3, "{side:?}");
    // In between, the centre stays between the two (no swing through 3D).
    for yaw in [15.0, 45.0, 75.0] {
        let c = model.pose(Orientation::from_degrees(0.0, yaw)).shapes[ear].center;
        assert!(c.x <= 0.95 + 1e-9 && c.x >= 0.25 - 1e-9, "yaw {yaw}: {c:?}");
    }
}

/// The posed contours of `shapes` at `o`, in the pixels of `image` as the
/// renderer frames it.
fn contours_in_pixels<const N: usize>(
    model: &Model,
    o: Orientation,
    image: &RgbImage,
    shapes: [usize; N],
) -> [Vec<DVec2>; N] {
    let f = framing(model, o, image);
    let pose = model.pose(o);
    shapes.map(|s| {
        pose.shapes[s]
            .points
            .iter()
            .map(|&p| f.to_pixel(p))
            .collect()
    })
}

/// Pixels of `image` within `tolerance` of `color` in every channel.
fn pixels_of(image: &RgbImage, color: [u8; 3], tolerance: u8) -> Vec<(u32, u32)> {
    image
        .enumerate_pixels()
        .filter(|(_, _, p)| (0..3).all(|c| p.0[c].abs_diff(color[c]) <= tolerance))
        .map(|(x, y, _)| (x, y))
        .collect()
}

#[test]
fn the_clipped_tongue_never_shows_outside_its_mouth_over_a_yaw_sweep() {
    require_gpu!();
    let dir = scratch("clipped_tongue");
    let scene = bundled_scene("controls");
    let (loaded, model) = model_of(&scene);
    let (tongue, mouth) = (index(&model, "Tongue"), index(&model, "MouthFront"));
    let tongue_color = loaded
        .def
        .materials
        .iter()
        .find(|m| m.name == "tongue")
        .unwrap();
    let c = tongue_color.base_color;
    for yaw in [-40.0, -15.0, 0.0, 25.0, 50.0] {
        let out = dir.join(format!("y{yaw}.png"));
        let y = yaw.to_string();
        // Flat colours: a tongue pixel is exactly the tongue's colour.
        render(
            &scene,
            &out,
            &["--size", "160x160", "--yaw", &y, "--effect", "solid"],
        );
        let image = image::open(&out).unwrap().to_rgb8();
        let [mouth_px, tongue_px] = contours_in_pixels(
            &model,
            Orientation::from_degrees(0.0, yaw),
            &image,
            [mouth, tongue],
        );
        let centre = |(x, y): (u32, u32)| DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
        let tongue_pixels = pixels_of(&image, [c.r, c.g, c.b], 2);
        assert!(tongue_pixels.len() > 20, "yaw {yaw}: the tongue shows");
        for &p in &tongue_pixels {
            let q = centre(p);
            assert!(
                winding_number(&mouth_px, q) != 0 || distance_to_polyline(&mouth_px, true, q) < 1.0,
                "yaw {yaw}: a tongue pixel at {p:?} lies outside the mouth"
            );
        }
        // The drawn tongue does reach outside the mouth: the clip is at work.
        let outside = image
            .enumerate_pixels()
            .map(|(x, y, _)| centre((x, y)))
            .filter(|&q| winding_number(&tongue_px, q) != 0 && winding_number(&mouth_px, q) == 0)
            .filter(|&q| distance_to_polyline(&mouth_px, true, q) > 1.5)
            .count();
        assert!(
            outside > 10,
            "yaw {yaw}: only {outside} tongue pixels to clip"
        );
    }
}

#[test]
fn a_union_renders_as_one_silhouette_without_an_inner_outline() {
    require_gpu!();
    let dir = scratch("union");
    let scene = crate_root().join("tests/render_scenes/union.scene.ron");
    let (_, model) = model_of(&scene);
    let out = dir.join("union.png");
    render(&scene, &out, &["--size", "128x128"]);
    let image = image::open(&out).unwrap().to_rgb8();
    let f = framing(&model, Orientation::FRONT, &image);
    let at = |x: f64, y: f64| {
        let p = f.to_pixel(DVec2::new(x, y));
        image.get_pixel(p.x as u32, p.y as u32).0
    };
    let fill = [0xe0, 0xc0, 0x20];
    // Where each disc's own outline would cross the other's inside: the fill.
    for (x, y) in [(0.2, 0.0), (-0.2, 0.0), (0.0, 0.3), (0.0, -0.3)] {
        let p = at(x, y);
        assert!(
            (0..3).all(|c| p[c].abs_diff(fill[c]) <= 2),
            "({x}, {y}) inside the union is {p:?}, not the fill"
        );
    }
    // The outside edge is outlined, both discs' parts of it.
    for (x, y) in [(-1.0, 0.0), (1.0, 0.0)] {
        let p = at(x, y);
        assert!(
            p.iter().all(|&v| v < 90),
            "({x}, {y}) on the outline is {p:?}"
        );
    }
}

#[test]
fn a_roll_of_90_degrees_is_the_unrolled_frame_turned() {
    require_gpu!();
    let dir = scratch("roll");
    let scene = bundled_scene("controls");
    let frame = |roll: &str| {
        let out = dir.join(format!("roll{roll}.png"));
        render(
            &scene,
            &out,
            &[
                "--size", "120x120", "--yaw", "30", "--pitch", "10", "--roll", roll,
            ],
        );
        image::open(&out).unwrap().to_rgb8()
    };
    let (flat, rolled) = (frame("0"), frame("90"));
    // Counter-clockwise by 90°: pixel (x, y) of the unrolled frame lands at (y, w − 1 − x).
    let w = flat.width();
    let mut differing = 0;
    for (x, y, p) in flat.enumerate_pixels() {
        let q = rolled.get_pixel(y, w - 1 - x);
        if (0..3).any(|c| p.0[c].abs_diff(q.0[c]) > 24) {
            differing += 1;
        }
    }
    assert!(
        differing * 200 < w * w,
        "{differing} of {} pixels differ",
        w * w
    );
    // And it is not the unrolled frame itself.
    let same = flat
        .pixels()
        .zip(rolled.pixels())
        .filter(|(a, b)| a == b)
        .count() as u32;
    assert!(same < w * w * 95 / 100);
}

#[test]
fn roll_keys_turn_the_picture_on_the_timeline() {
    let mut loaded = load_scene_file(&bundled_scene("controls")).unwrap();
    loaded.def.timeline.fps = 2.0;
    loaded.def.timeline.duration = 1.0;
    loaded.def.timeline.roll = vec![
        relief::scene::format::KeyDef {
            time: 0.0,
            value: 0.0,
            interpolation: Default::default(),
            path: Default::default(),
        },
        relief::scene::format::KeyDef {
            time: 1.0,
            value: 90.0,
            interpolation: relief::scene::format::Interpolation::Linear,
            path: Default::default(),
        },
    ];
    let sample = relief::timeline::sample_timeline(&loaded.def.timeline, 0.5);
    assert_eq!(sample.roll, Some(45.0));
    assert!(relief::timeline::is_animated(&loaded.def.timeline));
    // The file keeps the track.
    let text = relief::scene::scene_to_ron(&loaded.def).unwrap();
    assert!(text.contains("roll:"), "{text}");
    let back = relief::scene::parse_scene(&text, "roll.scene.ron").unwrap();
    assert_eq!(back.def.timeline.roll, loaded.def.timeline.roll);
}

#[test]
fn a_clip_path_shared_by_three_views_imports_and_clips_at_every_orientation() {
    let out = super::support::temp_folder("clip").join("face.scene.ron");
    let result = relief(&[
        "import-svg",
        "--view",
        "front=0,0:tests/svg/clip/front.svg",
        "--view",
        "side=0,90:tests/svg/clip/side.svg",
        "--view",
        "top=90,0:tests/svg/clip/top.svg",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        result.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let (loaded, model) = model_of(&out);
    let def = &loaded.def;
    let clip = def
        .shapes
        .iter()
        .find(|s| s.name == "mouth-clip")
        .expect("the clip path is a shape");
    assert_eq!(clip.hidden, ["front", "side", "top"], "never shown itself");
    assert_eq!(clip.groups, ["Mouth"], "it moves with the mouth it clips");
    let tongue = index(&model, "Mouth/tongue");
    let clip_index = index(&model, "mouth-clip");
    let expr = loaded.parsed.shapes[tongue]
        .boolean
        .clone()
        .expect("the tongue is clipped");
    assert_eq!(
        expr,
        BooleanExpr::Intersection(vec![
            BooleanExpr::Shape(tongue),
            BooleanExpr::Shape(clip_index)
        ])
    );
    // The clip's transform (the tongue's group is translated by 2 mm, the
    // clip drawn 2 mm left to match) lands it on the mouth.
    let mouth = index(&model, "Mouth/mouth");
    let front = model.pose(Orientation::FRONT);
    let gap = front.shapes[mouth]
        .points
        .iter()
        .map(|p| distance_to_polyline(&front.shapes[clip_index].points, true, *p))
        .fold(0.0, f64::max);
    assert!(gap < 1e-3, "the clip is {gap} from the mouth");
    // Turned anywhere, the tongue's region stays inside the clip, and where
    // the mouth shows, so does some tongue.
    for (pitch, yaw) in [
        (0.0, 0.0),
        (0.0, 30.0),
        (0.0, 70.0),
        (40.0, 10.0),
        (75.0, -20.0),
    ] {
        let pose = model.pose(Orientation::from_degrees(pitch, yaw));
        let operand = |s: usize| Some((pose.shapes[s].points.as_slice(), false));
        let region = expr.evaluate(&operand);
        let clip_points = &pose.shapes[clip_index].points;
        assert!(!region.is_empty(), "({pitch}, {yaw}): no tongue");
        for p in region.iter().flatten() {
            assert!(
                winding_number(clip_points, *p) != 0
                    || distance_to_polyline(clip_points, true, *p) < 1e-6,
                "({pitch}, {yaw}): {p:?} outside the clip"
            );
        }
    }
}

#[test]
fn the_pose_and_its_svg_carry_the_tongue_clipped_to_its_mouth() {
    let (_, model) = model_of(&bundled_scene("controls"));
    let (tongue, mouth) = (index(&model, "Tongue"), index(&model, "MouthFront"));
    for yaw in [0.0, 30.0] {
        let pose = model.pose(Orientation::from_degrees(0.0, yaw));
        let region = pose.regions[tongue].as_ref().expect("the tongue's region");
        let mouth_points = &pose.shapes[mouth].points;
        for p in region.iter().flatten() {
            assert!(
                winding_number(mouth_points, *p) != 0
                    || distance_to_polyline(mouth_points, true, *p) < 1e-6,
                "yaw {yaw}: {p:?}"
            );
        }
        assert!(pose.regions[mouth].is_none(), "the mouth is not boolean");
    }
    let out = super::support::temp_folder("pose_svg").join("controls.svg");
    let result = relief(&[
        "pose",
        bundled_scene("controls").to_str().unwrap(),
        "--svg",
        out.to_str().unwrap(),
    ]);
    assert!(result.status.success());
    let svg = std::fs::read_to_string(&out).unwrap();
    let tongue_path = svg.lines().find(|l| l.contains(r#"id="Tongue""#)).unwrap();
    // The clipped tongue ends where the mouth does: no point below the mouth.
    let pose = model.pose(Orientation::FRONT);
    let lowest_mouth = pose.shapes[mouth]
        .points
        .iter()
        .map(|p| p.y)
        .fold(f64::INFINITY, f64::min);
    let d = tongue_path
        .split(" d=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    let ys: Vec<f64> = d
        .split(['M', 'L', 'Z'])
        .filter_map(|xy| {
            xy.split_whitespace()
                .nth(1)
                .and_then(|y| y.parse::<f64>().ok())
        })
        .collect();
    assert!(!ys.is_empty());
    // SVG is y down: −y is the model's y.
    assert!(ys.iter().all(|&y| -y >= lowest_mouth - 2e-3), "{d}");
}

#[test]
fn an_overlap_region_flips_the_rendered_order_only_inside_it() {
    require_gpu!();
    let dir = scratch("overlap_region");
    let scene = bundled_scene("controls");
    let (_, ruled) = model_of(&scene);
    // The same scene without the region's rule.
    let mut loaded = load_scene_file(&scene).unwrap();
    loaded.def.overlaps.retain(|o| o.above != "Hair");
    let plain_scene = dir.join("plain.scene.ron");
    relief::scene::save_scene_file(&plain_scene, &loaded.def).unwrap();
    let (_, plain) = model_of(&plain_scene);
    let (hair, ear) = (index(&ruled, "Hair"), index(&ruled, "EarRight"));
    let rank = |m: &Model, yaw: f64, s: usize| {
        m.pose(Orientation::from_degrees(0.0, yaw))
            .draw_order
            .iter()
            .position(|&t| t == s)
    };
    // A yaw inside the region where, unruled, the ear is drawn over the hair.
    let yaw = [120.0, 150.0, 180.0, -150.0, -120.0]
        .into_iter()
        .find(|&y| rank(&plain, y, ear) > rank(&plain, y, hair))
        .expect("a yaw where the rule matters");
    let frame = |path: &Path, yaw: f64, name: &str| {
        let out = dir.join(name);
        let y = yaw.to_string();
        render(
            path,
            &out,
            &["--size", "160x160", "--yaw", &y, "--effect", "solid"],
        );
        image::open(&out).unwrap().to_rgb8()
    };
    // Outside the region the two scenes render the same picture.
    assert_eq!(
        frame(&scene, 0.0, "ruled_front.png"),
        frame(&plain_scene, 0.0, "plain_front.png")
    );
    // Inside, where ear and hair overlap, the hair shows only with the rule.
    let (with, without) = (
        frame(&scene, yaw, "ruled.png"),
        frame(&plain_scene, yaw, "plain.png"),
    );
    let [hair_px, ear_px] = contours_in_pixels(
        &ruled,
        Orientation::from_degrees(0.0, yaw),
        &with,
        [hair, ear],
    );
    let inside = |poly: &[DVec2], q: DVec2| {
        winding_number(poly, q) != 0 && distance_to_polyline(poly, true, q) > 2.0
    };
    let mut compared = 0;
    for (x, y, p) in with.enumerate_pixels() {
        let q = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
        if inside(&hair_px, q) && inside(&ear_px, q) {
            let hair_colour = [0x6a, 0x3d, 0x22];
            assert!(
                (0..3).all(|c| p.0[c].abs_diff(hair_colour[c]) <= 2),
                "yaw {yaw}: ({x}, {y}) is {:?}, not the hair",
                p.0
            );
            assert_ne!(
                without.get_pixel(x, y).0,
                p.0,
                "yaw {yaw}: ({x}, {y}) unruled"
            );
            compared += 1;
        }
    }
    assert!(
        compared > 5,
        "only {compared} pixels where ear and hair overlap"
    );
}
