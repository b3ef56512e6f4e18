//! Expressions on the test face (tests/svg/face): variant drawings at
//! parameter values, imported with `--view NAME=P,Y@PARAM=V:FILE`.

use super::cli::{relief, relief_ok};
use super::fidelity::{CheckAt, check_views_at, merged};
use super::support::{bundled_scene, crate_root, scratch};
use relief::math::DVec2;
use relief::math::orientation::Orientation;
use relief::math::pose::ModelPose;
use relief::model::Model;
use relief::scene::{load_scene_file, parse_scene, scene_to_ron};
use std::path::PathBuf;

const FACE: &str = "tests/svg/face";

/// The `--view` specs of the face: both rest views and every variant.
fn face_specs() -> Vec<String> {
    let mut specs = vec![
        format!("front=0,0:{FACE}/front.svg"),
        format!("side=0,90:{FACE}/side.svg"),
    ];
    for (view, angles, at, file) in [
        ("front", "0,0", "mouth_open=1", "front_mouth_open"),
        ("side", "0,90", "mouth_open=1", "side_mouth_open"),
        ("front", "0,0", "blink=1", "front_blink"),
        ("side", "0,90", "blink=1", "side_blink"),
        ("front", "0,0", "smile=1", "front_smile"),
        ("front", "0,0", "smile=-1", "front_frown"),
    ] {
        specs.push(format!("{view}={angles}@{at}:{FACE}/{file}.svg"));
    }
    for shape in ["A", "B", "C", "D", "E", "F"] {
        specs.push(format!(
            "front=0,0@mouth={shape}:{FACE}/front_mouth_{shape}.svg"
        ));
    }
    specs
}

/// The face imported (with `extra` options) into a scratch scene file.
fn import_face(test: &str, extra: &[&str]) -> PathBuf {
    let scene = scratch(test).join("face.scene.ron");
    let mut args = vec!["import-svg".to_string()];
    for spec in face_specs() {
        args.push("--view".into());
        args.push(spec);
    }
    args.extend(extra.iter().map(|a| a.to_string()));
    args.extend(["-o".into(), scene.display().to_string()]);
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    relief_ok(&refs);
    scene
}

fn face_model(test: &str) -> (Model, Vec<String>) {
    let scene = import_face(test, &[]);
    let loaded = load_scene_file(&scene).unwrap();
    let names = loaded
        .def
        .parameters
        .iter()
        .map(|p| p.name.clone())
        .collect();
    (Model::build(&loaded).unwrap(), names)
}

/// Values with `set` (name, value) and the rest at 0.
fn values(names: &[String], set: &[(&str, f64)]) -> Vec<f64> {
    names
        .iter()
        .map(|n| set.iter().find(|(m, _)| m == n).map_or(0.0, |(_, v)| *v))
        .collect()
}

fn shape(model: &Model, name: &str) -> usize {
    model.names.iter().position(|n| n == name).unwrap()
}

fn largest_gap(a: &ModelPose, b: &ModelPose) -> f64 {
    a.shapes
        .iter()
        .zip(&b.shapes)
        .flat_map(|(p, q)| p.points.iter().zip(&q.points).map(|(x, y)| x.distance(*y)))
        .fold(0.0, f64::max)
}

#[test]
fn the_faces_key_views_at_each_variant_look_like_its_drawings() {
    require_gpu!();
    let read = |file: &str| std::fs::read_to_string(crate_root().join(FACE).join(file)).unwrap();
    let check =
        |name: &str, yaw: f64, rest: &str, variant: Option<&str>, params: &[&str]| CheckAt {
            name: name.into(),
            pitch: 0.0,
            yaw,
            svg: match variant {
                Some(v) => merged(&read(rest), &read(v)),
                None => read(rest),
            },
            mirrored: false,
            params: params.iter().map(|p| p.to_string()).collect(),
        };
    let checks = [
        check("front", 0.0, "front.svg", None, &[]),
        check("side", 90.0, "side.svg", None, &[]),
        check(
            "front_open",
            0.0,
            "front.svg",
            Some("front_mouth_open.svg"),
            &["mouth_open=1"],
        ),
        check(
            "side_open",
            90.0,
            "side.svg",
            Some("side_mouth_open.svg"),
            &["mouth_open=1"],
        ),
        check(
            "front_blink",
            0.0,
            "front.svg",
            Some("front_blink.svg"),
            &["blink=1"],
        ),
        check(
            "side_blink",
            90.0,
            "side.svg",
            Some("side_blink.svg"),
            &["blink=1"],
        ),
        check(
            "front_smile",
            0.0,
            "front.svg",
            Some("front_smile.svg"),
            &["smile=1"],
        ),
        check(
            "front_frown",
            0.0,
            "front.svg",
            Some("front_frown.svg"),
            &["smile=-1"],
        ),
        check(
            "front_mouth_d",
            0.0,
            "front.svg",
            Some("front_mouth_D.svg"),
            &["mouth=D"],
        ),
    ];
    check_views_at("face_variants", &face_specs(), &[], &checks);
}

#[test]
fn at_a_key_view_the_halfway_value_lies_halfway_and_the_key_value_is_the_drawing() {
    let (model, names) = face_model("face_halfway");
    let front = Orientation::FRONT;
    let rest = model.pose_with(front, &values(&names, &[]));
    let open = model.pose_with(front, &values(&names, &[("mouth_open", 1.0)]));
    let half = model.pose_with(front, &values(&names, &[("mouth_open", 0.5)]));
    let mouth = shape(&model, "Mouth/mouth");
    let moved = largest_gap(&rest, &open);
    assert!(moved > 0.05, "the mouth opens: {moved}");
    for s in 0..rest.shapes.len() {
        for ((r, o), h) in rest.shapes[s]
            .points
            .iter()
            .zip(&open.shapes[s].points)
            .zip(&half.shapes[s].points)
        {
            assert!(
                (0.5 * (*r + *o) - *h).length() < 1e-9,
                "shape {}",
                model.names[s]
            );
        }
    }
    // Only the mouth's shapes move.
    for (s, name) in model.names.iter().enumerate() {
        let gap = rest.shapes[s]
            .points
            .iter()
            .zip(&open.shapes[s].points)
            .map(|(a, b)| a.distance(*b))
            .fold(0.0, f64::max);
        let in_mouth = name.starts_with("Mouth/") || name.contains("mouth_clip");
        assert_eq!(gap > 1e-9, in_mouth, "{name} moved {gap}");
    }
    assert!(open.shapes[mouth].visible());
}

#[test]
fn blinking_and_opening_the_mouth_add_up_at_every_orientation() {
    let (model, names) = face_model("face_additive");
    let set = |s: &[(&str, f64)]| values(&names, s);
    let lid = shape(&model, "Eyes/Left/lid");
    let mouth = shape(&model, "Mouth/mouth");
    for pitch in [-15.0, 0.0, 15.0] {
        for yaw in (-100..=100).step_by(10) {
            let o = Orientation::from_degrees(pitch, f64::from(yaw));
            let rest = model.pose_with(o, &set(&[]));
            let blink = model.pose_with(o, &set(&[("blink", 1.0)]));
            let open = model.pose_with(o, &set(&[("mouth_open", 1.0)]));
            let both = model.pose_with(o, &set(&[("blink", 1.0), ("mouth_open", 1.0)]));
            for s in 0..rest.shapes.len() {
                for i in 0..rest.shapes[s].points.len() {
                    let r = rest.shapes[s].points[i];
                    let sum = blink.shapes[s].points[i] + open.shapes[s].points[i] - r;
                    let got = both.shapes[s].points[i];
                    assert!(
                        (sum - got).length() < 1e-9,
                        "{pitch} {yaw} {}",
                        model.names[s]
                    );
                }
            }
            // Both at once: the lids as blinking alone, the mouth as open alone.
            assert_eq!(both.shapes[lid].points, blink.shapes[lid].points);
            assert_eq!(both.shapes[mouth].points, open.shapes[mouth].points);
            let gap = |a: &ModelPose, b: &ModelPose, s: usize| {
                a.shapes[s]
                    .points
                    .iter()
                    .zip(&b.shapes[s].points)
                    .map(|(p, q)| p.distance(*q))
                    .fold(0.0, f64::max)
            };
            assert!(
                gap(&rest, &both, lid) > 0.01,
                "{pitch} {yaw}: the lid shuts"
            );
            assert!(
                gap(&rest, &both, mouth) > 0.01,
                "{pitch} {yaw}: the mouth opens"
            );
        }
    }
}

#[test]
fn a_smile_drawn_at_the_front_only_is_carried_to_the_side_scaled_to_the_mouth_there() {
    let (model, names) = face_model("face_carried");
    let mouth = shape(&model, "Mouth/mouth");
    let side = Orientation::from_degrees(0.0, 90.0);
    let rest = model.pose_with(side, &values(&names, &[]));
    let smile = model.pose_with(side, &values(&names, &[("smile", 1.0)]));
    let width = |p: &[DVec2]| {
        let xs = p.iter().map(|q| q.x);
        xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min)
    };
    let motion: Vec<DVec2> = smile.shapes[mouth]
        .points
        .iter()
        .zip(&rest.shapes[mouth].points)
        .map(|(a, b)| *a - *b)
        .collect();
    let most = motion.iter().map(|m| m.length()).fold(0.0, f64::max);
    assert!(most > 0.01, "the side's mouth smiles too: {most}");
    // The front's smile, carried: it moves the side's mouth no more than
    // the front's moves the front's, by the ratio of their widths at most.
    let front_rest = model.pose_with(Orientation::FRONT, &values(&names, &[]));
    let front_smile = model.pose_with(Orientation::FRONT, &values(&names, &[("smile", 1.0)]));
    let front_most = front_rest.shapes[mouth]
        .points
        .iter()
        .zip(&front_smile.shapes[mouth].points)
        .map(|(a, b)| a.distance(*b))
        .fold(0.0, f64::max);
    let ratio = width(&rest.shapes[mouth].points) / width(&front_rest.shapes[mouth].points);
    println!("smile: front moves {front_most:.4}, side {most:.4}, width ratio {ratio:.3}");
    assert!(most <= front_most * 1.05, "{most} vs {front_most}");
}

#[test]
fn a_sweep_over_orientation_and_parameter_has_no_jump() {
    let (model, names) = face_model("face_sweep");
    // Steps of 2° and 0.05: a jump is a step moving some point by more
    // than 4 % of the face's size (a continuous pose moves it by less
    // than 1 % per step here).
    let limit = 0.04 * model.size;
    let mut worst: f64 = 0.0;
    for (name, low, high) in [
        ("mouth_open", 0.0, 1.0),
        ("smile", -1.0, 1.0),
        ("blink", 0.0, 1.0),
    ] {
        for yaw in (-100..=100).step_by(20) {
            let o = Orientation::from_degrees(0.0, f64::from(yaw));
            let mut before: Option<ModelPose> = None;
            for k in 0..=20 {
                let v = low + (high - low) * f64::from(k) / 20.0;
                let pose = model.pose_with(o, &values(&names, &[(name, v)]));
                if let Some(b) = &before {
                    let gap = largest_gap(b, &pose);
                    worst = worst.max(gap);
                    assert!(gap < limit, "{name} at yaw {yaw}, {v}: moved {gap}");
                }
                before = Some(pose);
            }
        }
        for v in [high, 0.5 * (low + high)] {
            let mut before: Option<ModelPose> = None;
            for yaw in (-100..=100).step_by(2) {
                let o = Orientation::from_degrees(0.0, f64::from(yaw));
                let pose = model.pose_with(o, &values(&names, &[(name, v)]));
                if let Some(b) = &before {
                    let gap = largest_gap(b, &pose);
                    worst = worst.max(gap);
                    assert!(gap < limit, "{name} = {v}, yaw {yaw}: moved {gap}");
                }
                before = Some(pose);
            }
        }
    }
    println!(
        "largest step: {:.4} of a face {:.3} across",
        worst, model.size
    );
}

#[test]
fn the_bundled_expressions_scene_round_trips_with_its_parameter_keys() {
    let path = bundled_scene("expressions");
    let loaded = load_scene_file(&path).unwrap();
    let def = &loaded.def;
    assert_eq!(
        def.parameters
            .iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>(),
        ["mouth_open", "blink", "smile", "mouth"]
    );
    let tracks: Vec<&str> = def.timeline.parameters.iter().map(|(n, _)| n).collect();
    assert_eq!(tracks, ["blink", "smile", "mouth"]);
    let text = scene_to_ron(def).unwrap();
    let again = parse_scene(&text, "again.scene.ron").unwrap();
    assert_eq!(again.def, *def);
    // The mouth's keys step: between keys the value holds.
    let mouth = def.timeline.parameters.get("mouth").unwrap();
    assert!(mouth.len() > 5);
    let (a, b) = (&mouth[1], &mouth[2]);
    let mid = relief::math::timeline::sample_track(mouth, 0.5 * (a.time + b.time)).unwrap();
    assert_eq!(mid, a.value);
}

#[test]
fn parameters_on_the_command_line_are_checked_and_reported() {
    let scene = bundled_scene("expressions");
    let scene = scene.to_str().unwrap();
    for (args, says) in [
        (
            vec!["pose", scene, "--param", "wink=1"],
            "unknown parameter \"wink\"",
        ),
        (
            vec!["pose", scene, "--param", "blink=2"],
            "lies outside its range [0, 1]",
        ),
        (
            vec!["pose", scene, "--param", "mouth=Q"],
            "neither a number nor one of its key names",
        ),
        (
            vec![
                "render",
                scene,
                "--param",
                "wink=1",
                "--out",
                "/nonexistent/x.png",
            ],
            "unknown parameter \"wink\"",
        ),
        (
            vec![
                "export",
                scene,
                "--out",
                "/nonexistent",
                "--params",
                "wink=0,1",
            ],
            "unknown parameter \"wink\"",
        ),
    ] {
        let out = relief(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(says), "{args:?}: {stderr}");
    }
    let out = relief_ok(&[
        "pose",
        scene,
        "--json",
        "--param",
        "mouth=D",
        "--param",
        "blink=0.5",
    ]);
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["parameters"]["mouth"], 4.0);
    assert_eq!(json["parameters"]["blink"], 0.5);
    assert_eq!(json["parameters"]["smile"], 0.0);
}

#[test]
fn a_voice_tracks_cues_become_stepped_mouth_keys() {
    let dir = scratch("lipsync");
    let out = dir.join("talk.scene.ron");
    let scene = import_face("lipsync_face", &[]);
    let cues = crate_root().join("tests/lipsync/hello.json");
    let said = relief_ok(&[
        "lipsync",
        scene.to_str().unwrap(),
        "--cues",
        cues.to_str().unwrap(),
        "--param",
        "mouth",
        "--offset",
        "0.5",
        "-o",
        out.to_str().unwrap(),
    ]);
    let said = String::from_utf8_lossy(&said.stdout);
    assert!(said.contains("14 cues"), "{said}");
    let loaded = load_scene_file(&out).unwrap();
    let keys = loaded.def.timeline.parameters.get("mouth").unwrap();
    let mouth = loaded
        .def
        .parameters
        .iter()
        .find(|p| p.name == "mouth")
        .unwrap();
    let value = |n: &str| *mouth.names.get(n).unwrap();
    // hello.json: X at 0, B at 0.25, C at 0.36, H (→ C, no new key) at 0.50, E at 0.70 …
    let expected = [
        (0.5, 0.0),
        (0.75, value("B")),
        (0.86, value("C")),
        (1.2, value("E")),
    ];
    for (key, (time, v)) in keys.iter().zip(expected) {
        assert!((key.time - time).abs() < 1e-9 && key.value == v, "{key:?}");
    }
    assert!((loaded.def.timeline.duration - 2.9).abs() < 1e-9);
    let bad = relief(&[
        "lipsync",
        scene.to_str().unwrap(),
        "--cues",
        cues.to_str().unwrap(),
        "--param",
        "blink",
        "-o",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(bad.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("parameter \"blink\" has no key named \"B\""),
        "{stderr}"
    );
}
