//! Turning the test head of `tests/svg/head/` all the way round: one drawn
//! side serving both sides (`--mirror`), features that never show through
//! the back, and the range beyond which renders clamp.

use super::character_head::import_head as import;
use super::cli::relief;
use super::render::scratch;
use relief::math::DVec2;
use relief::math::orientation::Orientation;
use relief::math::polygon::winding_number;
use relief::model::Model;
use relief::scene::{LoadedScene, load_scene_file};

fn head(mirror: bool) -> (LoadedScene, Model) {
    let (extra, name): (&[&str], _) = if mirror {
        (&["--mirror"], "head_mirror.scene.ron")
    } else {
        (&[], "head_plain.scene.ron")
    };
    let (out, _, _) = import(extra, name);
    let loaded = load_scene_file(&out).unwrap();
    let model = Model::build(&loaded).unwrap();
    (loaded, model)
}

fn index(loaded: &LoadedScene, name: &str) -> usize {
    loaded
        .def
        .shapes
        .iter()
        .position(|s| s.name == name)
        .unwrap_or_else(|| panic!("no shape {name:?}"))
}

/// The largest distance from a point of `a` to the nearest point of `b`.
fn farthest_from(a: &[DVec2], b: &[DVec2]) -> f64 {
    a.iter()
        .map(|p| {
            b.iter()
                .map(|q| q.distance(*p))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

fn mirrored(points: &[DVec2]) -> Vec<DVec2> {
    points.iter().map(|p| DVec2::new(-p.x, p.y)).collect()
}

#[test]
fn import_says_which_shapes_are_twins_and_where_the_head_turns() {
    let (_, stdout, stderr) = import(&["--mirror"], "head_summary.scene.ron");
    assert!(!stderr.contains("warning"), "{stderr}");
    assert!(
        stdout.contains("6 twin pairs, 4 shapes their own mirror"),
        "{stdout}"
    );
    assert!(stdout.contains("LeftEye ↔ RightEye"), "{stdout}");
    assert!(
        stdout.contains("RightEye/Iris/pupil ↔ LeftEye/Iris/pupil"),
        "{stdout}"
    );
    assert!(
        stdout.contains("range: pitch -20…90°, yaw -110…110°"),
        "{stdout}"
    );
    // Without --mirror it says what --mirror would do.
    let (plain, stdout, _) = import(&[], "head_summary_plain.scene.ron");
    assert!(
        stdout.contains("mirror: off, though 12 shapes are named as left or right"),
        "{stdout}"
    );
    // A shape named as one side without a twin is named in a warning.
    let text = std::fs::read_to_string(&plain)
        .unwrap()
        .replace("\"Hair/hair\"", "\"Hair/hair_L\"");
    let text = text.replacen("    parts: [", "    mirror: true,\n    parts: [", 1);
    let edited = plain.with_file_name("head_unpaired.scene.ron");
    std::fs::write(&edited, text).unwrap();
    let checked = relief(&["check", edited.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&checked.stderr);
    assert_eq!(checked.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains(
            "warning: \"Hair/hair_L\" is named as one side but has no twin (no shape \"Hair/hair_R\")"
        ),
        "{stderr}"
    );
}

#[test]
fn a_symmetric_head_at_minus_yaw_is_its_plus_yaw_mirrored_where_the_front_is_symmetric() {
    let (loaded, model) = head(true);
    let twins = &loaded.parsed.pairing.as_ref().unwrap().twins;
    let front = model.pose(Orientation::FRONT);
    // Shapes whose front drawing is its twin's mirrored (within 0.5 % of the head).
    let tolerance = 0.005 * model.size;
    let symmetric: Vec<usize> = (0..loaded.def.shapes.len())
        .filter(|&s| {
            let t = twins.shape(s);
            farthest_from(&front.shapes[s].points, &mirrored(&front.shapes[t].points)) < tolerance
        })
        .collect();
    let names: Vec<&str> = symmetric
        .iter()
        .map(|&s| loaded.def.shapes[s].name.as_str())
        .collect();
    println!("symmetric at the front: {names:?}");
    assert!(
        symmetric.len() >= 10,
        "{} of 16 symmetric at the front",
        symmetric.len()
    );
    let mut compared = 0;
    for yaw in (5..=175).step_by(10) {
        let plus = model.pose(Orientation::from_degrees(0.0, f64::from(yaw)));
        let minus = model.pose(Orientation::from_degrees(0.0, -f64::from(yaw)));
        for &s in &symmetric {
            let t = twins.shape(s);
            let gap = farthest_from(&minus.shapes[s].points, &mirrored(&plus.shapes[t].points));
            assert!(
                gap < tolerance,
                "yaw ±{yaw}: {:?} is {gap} from its twin's mirror",
                loaded.def.shapes[s].name
            );
            assert_eq!(
                minus.shapes[s].visible(),
                plus.shapes[t].visible(),
                "yaw ±{yaw}, shape {s}"
            );
            compared += 1;
        }
        // Every two visible twins keep their order, swapped.
        let rank = |order: &[usize], s: usize| order.iter().position(|&x| x == s);
        for &a in &symmetric {
            for &b in &symmetric {
                let (Some(pa), Some(pb)) = (rank(&minus.draw_order, a), rank(&minus.draw_order, b))
                else {
                    continue;
                };
                let (Some(qa), Some(qb)) = (
                    rank(&plus.draw_order, twins.shape(a)),
                    rank(&plus.draw_order, twins.shape(b)),
                ) else {
                    continue;
                };
                let overlap = relief::math::paint_order::drawings_overlap(
                    &minus.shapes[a].points,
                    true,
                    &minus.shapes[b].points,
                    true,
                );
                if overlap && a < b {
                    assert_eq!(pa < pb, qa < qb, "yaw ±{yaw}: shapes {a} and {b}");
                }
            }
        }
    }
    println!("mirror sweep: {compared} shape poses at ±yaw equal their twins' mirrors");
}

/// Whether shape `s` is drawn over the face and overlaps it in `pose`.
fn over_the_face(pose: &relief::math::pose::ModelPose, s: usize, face: usize) -> bool {
    let rank = |x: usize| pose.draw_order.iter().position(|&y| y == x);
    let (Some(rs), Some(rf)) = (rank(s), rank(face)) else {
        return false;
    };
    rs > rf
        && pose.shapes[s]
            .points
            .iter()
            .any(|p| winding_number(&pose.shapes[face].points, *p) != 0)
}

#[test]
fn no_feature_hidden_behind_the_face_at_a_key_view_shows_through_at_its_reverse() {
    // Derived views everywhere (`--beyond derive`): the side view's
    // reverse is the other side, where the far eye must not come forward.
    let (loaded, model) = head(false);
    let face = index(&loaded, "Face/face");
    // The shapes under the face in each key view: drawn before it, inside it.
    let mut hidden_at: Vec<(Orientation, Vec<usize>)> = Vec::new();
    for view in &loaded.def.views {
        let key = Orientation::from_degrees(view.pitch, view.yaw);
        let pose = model.pose(key);
        let rank = |x: usize| pose.draw_order.iter().position(|&y| y == x);
        let under: Vec<usize> = (0..loaded.def.shapes.len())
            .filter(|&s| s != face && rank(s).is_some_and(|r| rank(face).is_some_and(|f| r < f)))
            .filter(|&s| {
                pose.shapes[s]
                    .points
                    .iter()
                    .all(|p| winding_number(&pose.shapes[face].points, *p) != 0)
            })
            .collect();
        hidden_at.push((key, under));
    }
    let far_eye = hidden_at[1].1.len();
    assert!(
        far_eye >= 4,
        "the side view hides the far eye's shapes: {:?}",
        hidden_at[1].1
    );
    let mut poses = 0;
    let mut through = Vec::new();
    for pitch in (-60..=60).step_by(5) {
        for yaw in (-180..=180).step_by(5) {
            let o = Orientation::from_degrees(f64::from(pitch), f64::from(yaw));
            let pose = model.pose(o);
            poses += 1;
            for (key, under) in &hidden_at {
                // Within 45° of the key view's reverse.
                let back = o.normalized().basis().back;
                let reverse = key.reversed().normalized().basis().back;
                if back.dot(reverse) < 45f64.to_radians().cos() {
                    continue;
                }
                for &s in under {
                    if pose.shapes[s].visible() && over_the_face(&pose, s, face) {
                        through.push(format!("{} at ({pitch}, {yaw})", loaded.def.shapes[s].name));
                    }
                }
            }
        }
    }
    println!("reverse sweep: {poses} orientations, {far_eye} shapes under the face at the side");
    assert!(
        through.is_empty(),
        "{:?}",
        &through[..through.len().min(10)]
    );
}

/// Behind the head (derived views: the range stops before them), down to
/// the range's lowest pitch. Lower, the bottom view (the top's reverse)
/// shows the mouth, which the top view leaves out, over the chin from
/// behind at pitch −60: one reason the range stops at −20.
#[test]
fn from_behind_no_feature_of_the_face_shows_over_the_head() {
    for mirror in [false, true] {
        let (loaded, model) = head(mirror);
        let face = index(&loaded, "Face/face");
        let features: Vec<usize> = (0..loaded.def.shapes.len())
            .filter(|&s| {
                let name = &loaded.def.shapes[s].name;
                ["Eye", "Nose", "Mouth"].iter().any(|f| name.contains(f))
            })
            .collect();
        assert!(features.len() >= 12);
        let mut poses = 0;
        for pitch in (-20..=60).step_by(5) {
            for yaw in (-180..=180).step_by(5) {
                if yaw > -150 && yaw < 150 {
                    continue;
                }
                let o = Orientation::from_degrees(f64::from(pitch), f64::from(yaw));
                let pose = model.pose(o);
                poses += 1;
                for &s in &features {
                    assert!(
                        !(pose.shapes[s].visible() && over_the_face(&pose, s, face)),
                        "mirror {mirror}: {} over the face at ({pitch}, {yaw})",
                        loaded.def.shapes[s].name
                    );
                }
            }
        }
        println!("back sweep (mirror {mirror}): {poses} orientations, no feature over the face");
    }
}

#[test]
fn outside_the_range_a_render_is_the_clamped_render_and_says_so() {
    require_gpu!();
    let (scene, _, _) = import(&["--mirror"], "head_range.scene.ron");
    let dir = scratch("turn_round_range");
    let shot = |name: &str, pitch: &str, yaw: &str, extra: &[&str]| {
        let out = dir.join(name);
        let mut args = vec![
            "render",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--size",
            "64x64",
            "--pitch",
            pitch,
            "--yaw",
            yaw,
        ];
        args.extend_from_slice(extra);
        let result = relief(&args);
        assert_eq!(result.status.code(), Some(0));
        let stderr = String::from_utf8_lossy(&result.stderr).to_string();
        (image::open(&out).unwrap().to_rgb8(), stderr)
    };
    // Below the equator: the range ends at pitch −20; behind, at yaw ±110.
    let (below, warned) = shot("below.png", "-50", "30", &[]);
    assert!(
        warned.contains("pitch -50, yaw 30 is clamped to pitch -20, yaw 30"),
        "{warned}"
    );
    assert_eq!(
        warned.lines().filter(|l| l.starts_with("warning:")).count(),
        1
    );
    let (edge, quiet) = shot("edge.png", "-20", "30", &[]);
    assert!(!quiet.contains("warning"), "{quiet}");
    assert_eq!(below, edge, "clamped to the edge");
    let (behind, _) = shot("behind.png", "0", "170", &[]);
    let (side_edge, _) = shot("side_edge.png", "0", "110", &[]);
    assert_eq!(behind, side_edge);
    // --beyond derive poses it from the derived views, and says nothing.
    let (derived, said) = shot("derived.png", "-50", "30", &["--beyond", "derive"]);
    assert!(!said.contains("warning"), "{said}");
    assert_ne!(derived, edge);
}
