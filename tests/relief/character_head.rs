//! The test head of `tests/svg/head/`, drawn as artists draw: one layer per
//! part, eyes of five nested parts (white, an "Iris" group of iris, pupil and
//! a highlight made with `<use>`, a lid line), per-view layer orders that
//! differ (the far eye and ear behind the face in the side view, the hair
//! over the face at the front and behind the near ear at the side), an open
//! stroked mouth with an invisible fill, the front saved by Illustrator (CSS
//! classes, ids as names with `_1_` suffixes, a group around everything) and
//! the top view in millimetres.

use super::cli::relief;
use relief::math::contour_path::ContourPath;
use relief::math::orientation::Orientation;
use relief::math::paint_order::drawings_overlap;
use relief::model::Model;
use relief::scene::format::StrokeUnits;
use relief::scene::parts::group_path;
use relief::scene::{LoadedScene, load_scene_file};
use std::path::PathBuf;

const VIEWS: [&str; 3] = [
    "front=0,0:tests/svg/head/front.svg",
    "side=0,90:tests/svg/head/side.svg",
    "top=90,0:tests/svg/head/top.svg",
];

/// Imports the head (with `extra` options) into `name` and returns the
/// scene file and what was printed on stdout and on stderr.
pub(super) fn import_head(extra: &[&str], name: &str) -> (PathBuf, String, String) {
    import_views("head", &VIEWS, extra, name)
}

/// Imports the `--view` specs `views` (with `extra` options) into `name`
/// in the temporary folder `tag`; the scene file and what was printed on
/// stdout and on stderr. The import must succeed.
pub(super) fn import_views(
    tag: &str,
    views: &[&str],
    extra: &[&str],
    name: &str,
) -> (PathBuf, String, String) {
    let folder = super::support::temp_folder(tag);
    let out = folder.join(name);
    let mut args = vec!["import-svg"];
    for view in views {
        args.extend(["--view", view]);
    }
    args.extend_from_slice(extra);
    args.extend(["-o", out.to_str().unwrap()]);
    let result = relief(&args);
    let stderr = String::from_utf8_lossy(&result.stderr).to_string();
    assert_eq!(result.status.code(), Some(0), "{stderr}");
    (
        out,
        String::from_utf8_lossy(&result.stdout).to_string(),
        stderr,
    )
}

fn load_head() -> (LoadedScene, Model) {
    let (out, _, _) = import_head(&[], "head.scene.ron");
    let loaded = load_scene_file(&out).unwrap();
    let model = Model::build(&loaded).unwrap();
    (loaded, model)
}

#[test]
fn the_head_imports_its_layers_as_parts_and_each_views_layer_order() {
    let (out, _, stderr) = import_head(&[], "head_import.scene.ron");
    assert!(!stderr.contains("warning"), "{stderr}");
    let scene = load_scene_file(&out).unwrap().def;
    let shape = |name: &str| {
        scene
            .shapes
            .iter()
            .find(|s| s.name == name)
            .unwrap_or_else(|| {
                panic!(
                    "no shape {name:?} in {:?}",
                    scene.shapes.iter().map(|s| &s.name).collect::<Vec<_>>()
                )
            })
    };
    // Named by layer and label (Illustrator's ids without their `_1_`), matched across the views.
    for name in [
        "RightEye/Iris/pupil",
        "LeftEye/Iris/pupil",
        "LeftEye/Iris/highlight",
        "LeftEye/lid",
    ] {
        assert_eq!(shape(name).contours.len(), 2, "{name}: front and side");
    }
    assert_eq!(shape("Face/face").contours.len(), 3);
    assert_eq!(shape("Hair/hair").contours.len(), 3);
    assert_eq!(scene.shapes.len(), 16);
    // Every layer and group is a part; Illustrator's group around the whole drawing is not.
    assert!(
        scene.parts.contains(&"RightEye/Iris".to_string()),
        "{:?}",
        scene.parts
    );
    assert!(
        !scene.parts.iter().any(|p| p.starts_with("Head")),
        "{:?}",
        scene.parts
    );
    assert_eq!(scene.parts.len(), 10, "{:?}", scene.parts);
    // Each view's document order is its paint order.
    let order = |view: usize| scene.views[view].order.clone();
    assert_eq!(order(0).first().map(String::as_str), Some("RightEar/ear"));
    assert_eq!(order(0).last().map(String::as_str), Some("Hair/hair"));
    assert_eq!(order(1).first().map(String::as_str), Some("RightEye/white"));
    let side = order(1);
    let at = |name: &str| side.iter().position(|n| n == name).unwrap();
    assert!(at("Hair/hair") < at("LeftEar/ear") && at("Face/face") < at("Hair/hair"));
    assert_eq!(
        order(2),
        [
            "RightEar/ear",
            "LeftEar/ear",
            "Face/face",
            "Hair/hair",
            "Nose/nose"
        ]
    );
    // The mouth: an open stroke (its fill is invisible), its width in model units.
    let mouth = shape("Mouth/mouth");
    assert!(!mouth.closed && !mouth.open_fill);
    let outline = mouth.outline.as_ref().unwrap();
    assert_eq!(outline.units, StrokeUnits::Model);
    // Model units per page pixel, from the front face (an ellipse 140 px tall).
    let face_path =
        ContourPath::parse_svg(shape("Face/face").contours.get("front").unwrap(), true).unwrap();
    let ys: Vec<f64> = face_path
        .segments
        .iter()
        .flat_map(|c| [c.p0.y, c.p1.y, c.p2.y, c.p3.y])
        .collect();
    let height =
        ys.iter().copied().fold(f64::MIN, f64::max) - ys.iter().copied().fold(f64::MAX, f64::min);
    let scale = height / 140.0;
    assert!(
        (outline.width - 2.5 * scale).abs() < 1e-4,
        "{} vs {}",
        outline.width,
        2.5 * scale
    );
    // The top view in mm draws the same 1.5 px face outline as the others.
    let face = shape("Face/face").outline.as_ref().unwrap();
    assert!((face.width - 1.5 * scale).abs() < 1e-4, "{}", face.width);
    // As folders, the groups only organise.
    let (out, _, _) = import_head(&["--groups", "folders"], "head_folders.scene.ron");
    assert!(load_scene_file(&out).unwrap().def.parts.is_empty());
}

/// Draw-order positions of the shapes in a pose (None: not drawn).
fn positions(order: &[usize], count: usize) -> Vec<Option<usize>> {
    let mut at = vec![None; count];
    for (i, &s) in order.iter().enumerate() {
        at[s] = Some(i);
    }
    at
}

#[test]
fn the_heads_key_views_paint_exactly_in_their_drawn_order() {
    let (loaded, model) = load_head();
    let def = &loaded.def;
    let mut checked = 0;
    for (k, view) in def.views.iter().enumerate() {
        let pose = model.pose(Orientation::from_degrees(view.pitch, view.yaw));
        let at = positions(&pose.draw_order, def.shapes.len());
        let rank = |s: usize| view.order.iter().position(|n| *n == def.shapes[s].name);
        for a in 0..def.shapes.len() {
            for b in 0..def.shapes.len() {
                let (Some(ra), Some(rb), Some(pa), Some(pb)) = (rank(a), rank(b), at[a], at[b])
                else {
                    continue;
                };
                let (sa, sb) = (&pose.shapes[a], &pose.shapes[b]);
                let overlap = drawings_overlap(
                    &sa.points,
                    def.shapes[a].closed,
                    &sb.points,
                    def.shapes[b].closed,
                );
                if ra < rb && overlap {
                    checked += 1;
                    assert!(
                        pa < pb,
                        "view {k}: {:?} must be behind {:?}",
                        def.shapes[a].name,
                        def.shapes[b].name
                    );
                }
            }
        }
    }
    println!("key views: {checked} overlapping pairs, all in their drawn order");
    assert!(checked > 40, "{checked}");
}

#[test]
fn turning_the_head_keeps_its_parts_together_and_swaps_pairs_at_most_once_between_key_views() {
    let (loaded, model) = load_head();
    let def = &loaded.def;
    let count = def.shapes.len();
    // Members of each part, and the pairs of them that overlap in a key view
    // (the pairs whose order shows).
    let front = model.pose(Orientation::FRONT);
    let side = model.pose(Orientation::from_degrees(0.0, 90.0));
    let overlapping = |a: usize, b: usize| {
        [&front, &side].iter().any(|pose| {
            pose.shapes[a].visible()
                && pose.shapes[b].visible()
                && drawings_overlap(
                    &pose.shapes[a].points,
                    def.shapes[a].closed,
                    &pose.shapes[b].points,
                    def.shapes[b].closed,
                )
        })
    };
    let parts: Vec<(String, Vec<usize>, Vec<(usize, usize)>)> = def
        .parts
        .iter()
        .map(|part| {
            let members: Vec<usize> = (0..count)
                .filter(|&s| {
                    let groups = &def.shapes[s].groups;
                    (1..=groups.len()).any(|d| group_path(groups, d) == *part)
                })
                .collect();
            let mut pairs = Vec::new();
            for (i, &a) in members.iter().enumerate() {
                for &b in &members[i + 1..] {
                    if overlapping(a, b) {
                        pairs.push((a, b));
                    }
                }
            }
            (part.clone(), members, pairs)
        })
        .collect();
    let checked_pairs: usize = parts.iter().map(|p| p.2.len()).sum();
    let mut poses = 0;
    let mut broken = Vec::new();
    for pitch in -60..=60 {
        for yaw in -180..=180 {
            let pose = model.pose(Orientation::from_degrees(pitch as f64, yaw as f64));
            poses += 1;
            let at = positions(&pose.draw_order, count);
            for (part, members, pairs) in &parts {
                let mut shown: Vec<usize> = members.iter().filter_map(|&s| at[s]).collect();
                shown.sort_unstable();
                // Together: consecutive in the draw order.
                if shown.windows(2).any(|w| w[1] != w[0] + 1) {
                    broken.push(format!("{part} apart at ({pitch}, {yaw})"));
                }
                // Its overlapping members in their drawn order (file order:
                // every view agrees inside each part), from every side.
                let reversed = pairs
                    .iter()
                    .any(|&(a, b)| matches!((at[a], at[b]), (Some(p), Some(q)) if p > q));
                if reversed {
                    broken.push(format!("{part} out of order at ({pitch}, {yaw})"));
                }
            }
        }
    }
    println!(
        "order sweep: {poses} orientations, {checked_pairs} overlapping pairs inside parts, {} breaks",
        broken.len()
    );
    assert!(broken.is_empty(), "{:?}", &broken[..broken.len().min(10)]);

    // Between adjacent key views (front → side, side → back, front → top)
    // every pair changes order at most once.
    let paths: [(&str, Box<dyn Fn(f64) -> Orientation>); 3] = [
        (
            "front → side",
            Box::new(|t| Orientation::from_degrees(0.0, 90.0 * t)),
        ),
        (
            "side → back",
            Box::new(|t| Orientation::from_degrees(0.0, 90.0 + 90.0 * t)),
        ),
        (
            "front → top",
            Box::new(|t| Orientation::from_degrees(89.0 * t, 0.0)),
        ),
    ];
    for (label, path) in &paths {
        let mut swaps = vec![0usize; count * count];
        let mut previous: Option<Vec<Option<usize>>> = None;
        for step in 0..=180 {
            let pose = model.pose(path(step as f64 / 180.0));
            let at = positions(&pose.draw_order, count);
            if let Some(before) = &previous {
                for a in 0..count {
                    for b in a + 1..count {
                        if let (Some(p0), Some(q0), Some(p1), Some(q1)) =
                            (before[a], before[b], at[a], at[b])
                            && (p0 < q0) != (p1 < q1)
                        {
                            swaps[a * count + b] += 1;
                        }
                    }
                }
            }
            previous = Some(at);
        }
        let swapped = swaps.iter().filter(|&&n| n > 0).count();
        let most = swaps.iter().copied().max().unwrap_or(0);
        println!("{label}: {swapped} pairs change order, at most {most} times");
        assert!(most <= 1, "{label}: a pair changes order {most} times");
    }
}
