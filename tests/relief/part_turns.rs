//! Part turns on the test character (tests/svg/character: a body, two arms
//! and a head as layers, front and side): a head that looks round while
//! the body stays.

use super::cli::{relief, relief_ok};
use super::support::scratch;
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::format::PartTurnDef;
use relief::scene::load_scene_file;
use std::path::PathBuf;

fn import_character(test: &str) -> PathBuf {
    let scene = scratch(test).join("character.scene.ron");
    relief_ok(&[
        "import-svg",
        "--view",
        "front=0,0:tests/svg/character/front.svg",
        "--view",
        "side=0,90:tests/svg/character/side.svg",
        "-o",
        scene.to_str().unwrap(),
    ]);
    scene
}

fn model_with(scene: &std::path::Path, turns: &[(&str, f64, f64, f64)]) -> Model {
    let mut loaded = load_scene_file(scene).unwrap();
    loaded.def.range = relief::scene::format::RangeDef::Everywhere;
    loaded.def.turns = turns
        .iter()
        .map(|&(part, pitch, yaw, roll)| PartTurnDef {
            part: part.into(),
            pitch,
            yaw,
            roll,
            ..Default::default()
        })
        .collect();
    Model::build(&loaded).unwrap()
}

#[test]
fn a_head_turned_30_at_the_front_is_the_heads_pose_at_yaw_30_moved_and_the_rest_stays() {
    let scene = import_character("turn_head");
    let still = model_with(&scene, &[]);
    let turned = model_with(&scene, &[("Head", 0.0, 30.0, 0.0)]);
    let front = Orientation::FRONT;
    let at_front = still.pose(front);
    let at_30 = still.pose(Orientation::from_degrees(0.0, 30.0));
    let pose = turned.pose(front);
    let head: Vec<usize> = (0..still.names.len())
        .filter(|&s| still.names[s].starts_with("Head/"))
        .collect();
    assert_eq!(head.len(), 6, "{:?}", still.names);
    // One translation takes every head shape at yaw 30 onto the turned head.
    let shift = pose.shapes[head[0]].center - at_30.shapes[head[0]].center;
    assert!(shift.length() > 1e-3, "the head moved to stay on its neck");
    for &s in &head {
        for (p, q) in pose.shapes[s].points.iter().zip(&at_30.shapes[s].points) {
            assert!((*p - (*q + shift)).length() < 1e-9, "{}", still.names[s]);
        }
        assert_eq!(pose.shapes[s].visible(), at_30.shapes[s].visible());
    }
    // Every other shape is exactly as at yaw 0.
    for s in (0..still.names.len()).filter(|s| !head.contains(s)) {
        assert_eq!(
            pose.shapes[s].points, at_front.shapes[s].points,
            "{}",
            still.names[s]
        );
    }
    // The pivot (the bottom of the head, on the neck) stays where it is at yaw 0.
    let turn = turned.turns[0];
    let at_model = front.basis().project(turn.pivot);
    let at_head = Orientation::from_degrees(0.0, 30.0)
        .basis()
        .project(turn.pivot)
        + shift;
    assert!((at_model - at_head).length() < 1e-9);
    // The head still paints over the torso.
    let rank = |name: &str| {
        let s = still.names.iter().position(|n| n == name).unwrap();
        pose.draw_order.iter().position(|&d| d == s).unwrap()
    };
    assert!(rank("Body/torso") < rank("Head/head"));
    assert!(rank("Head/head") < rank("Head/Eyes/eye_L"));
}

#[test]
fn nested_turns_compose_the_eyes_turning_with_the_head() {
    let scene = import_character("turn_nested");
    let head_only = model_with(&scene, &[("Head", 0.0, 20.0, 0.0)]);
    let both = model_with(
        &scene,
        &[("Head", 0.0, 20.0, 0.0), ("Head/Eyes", 0.0, 15.0, 0.0)],
    );
    let still = model_with(&scene, &[]);
    let o = Orientation::from_degrees(5.0, 10.0);
    let (a, b) = (head_only.pose(o), both.pose(o));
    let eye = still
        .names
        .iter()
        .position(|n| n == "Head/Eyes/eye_L")
        .unwrap();
    let head = still.names.iter().position(|n| n == "Head/head").unwrap();
    // The head is the same; the eyes turn further: posed at yaw 10 + 20 + 15.
    assert_eq!(a.shapes[head].points, b.shapes[head].points);
    let at_45 = still.pose(Orientation::from_degrees(5.0, 45.0));
    let shift = b.shapes[eye].center - at_45.shapes[eye].center;
    for (p, q) in b.shapes[eye].points.iter().zip(&at_45.shapes[eye].points) {
        assert!((*p - (*q + shift)).length() < 1e-9);
    }
}

#[test]
fn turn_part_on_the_command_line_is_checked_and_reported() {
    let scene = import_character("turn_cli");
    let scene = scene.to_str().unwrap();
    for args in [
        vec!["pose", scene, "--turn-part", "Tail=0,30"],
        vec!["pose", scene, "--turn-part", "Head=0"],
        vec!["pose", scene, "--turn-part", "Head=a,b"],
        vec![
            "render",
            scene,
            "--turn-part",
            "Tail=0,30",
            "--out",
            "/nonexistent/x.png",
        ],
        vec![
            "export",
            scene,
            "--turn-part",
            "Tail=0,30",
            "--out",
            "/nonexistent",
        ],
    ] {
        let out = relief(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains("--turn-part"), "{args:?}: {stderr}");
    }
    let out = relief(&["pose", scene, "--turn-part", "Tail=0,30"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(
            "unknown part \"Tail\" (the scene's parts: Body, ArmLeft, ArmRight, Head, Head/Eyes)"
        ),
        "{stderr}"
    );
    let out = relief_ok(&["pose", scene, "--json", "--turn-part", "Head=5,30,10"]);
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let turn = &json["turns"][0];
    assert_eq!(turn["part"], "Head");
    assert!((turn["yaw"].as_f64().unwrap() - 30.0).abs() < 1e-9);
    assert!((turn["roll"].as_f64().unwrap() - 10.0).abs() < 1e-9);
    assert_eq!(turn["pivot"].as_array().unwrap().len(), 3);
}

#[test]
fn a_parameter_bound_to_the_heads_yaw_turns_it_as_a_turn_would() {
    use relief::scene::format::{BindingDef, ParameterDef, TurnAngle};
    use relief::scene::ordered_map::OrderedMap;
    let scene = import_character("turn_bound");
    let mut loaded = load_scene_file(&scene).unwrap();
    loaded.def.range = relief::scene::format::RangeDef::Everywhere;
    loaded.def.parameters.push(ParameterDef {
        name: "head_yaw".into(),
        min: -1.0,
        max: 1.0,
        rest: 0.0,
        keys: Vec::new(),
        names: OrderedMap::default(),
    });
    loaded.def.bindings.push(BindingDef {
        parameter: "head_yaw".into(),
        part: "Head".into(),
        angle: TurnAngle::Yaw,
        scale: 45.0,
    });
    let bound = Model::build(&loaded).unwrap();
    let turned = model_with(&scene, &[("Head", 0.0, 36.0, 0.0)]);
    let o = Orientation::from_degrees(0.0, 20.0);
    let (a, b) = (bound.pose_with(o, &[0.8]), turned.pose(o));
    for (p, q) in a.shapes.iter().zip(&b.shapes) {
        for (x, y) in p.points.iter().zip(&q.points) {
            assert!((*x - *y).length() < 1e-9);
        }
    }
    assert_eq!(a.draw_order, b.draw_order);
    // At rest the head is not turned.
    let still = model_with(&scene, &[]);
    assert_eq!(bound.pose_with(o, &[0.0]).shapes, still.pose(o).shapes);
}

#[test]
fn an_arms_default_pivot_is_its_shoulder_and_a_heads_its_neck() {
    let scene = import_character("default_pivots");
    let model = model_with(
        &scene,
        &[
            ("ArmLeft", 0.0, 0.0, 40.0),
            ("ArmRight", 0.0, 0.0, -40.0),
            ("Head", 0.0, 0.0, 0.0),
        ],
    );
    let front = Orientation::FRONT.basis();
    let still = model.pose(Orientation::FRONT);
    let named = |name: &str| model.names.iter().position(|n| n == name).unwrap();
    let extent = |s: usize| {
        let ys = still.shapes[s].points.iter().map(|p| p.y);
        let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        });
        (lo, hi)
    };
    let inside =
        |s: usize, p| relief::math::polygon::winding_number(&still.shapes[s].points, p) != 0;
    let (torso, head) = (named("Body/torso"), named("Head/head"));
    for (turn, arm) in model.turns[..2].iter().zip(["ArmLeft/arm", "ArmRight/arm"]) {
        let q = front.project(turn.pivot);
        let (lo, hi) = extent(named(arm));
        // In the arm's upper half, inside both the arm and the torso: the
        // middle of where they overlap, the shoulder, not the hand (the
        // old default, the arm's lowest point). It is 0.42 of the arm's
        // height down from its top.
        assert!(q.y > hi - (hi - lo) / 2.0, "{arm}: {q} in {lo}..{hi}");
        assert!(inside(named(arm), q) && inside(torso, q), "{arm}: {q}");
    }
    // The two arms' pivots mirror each other across the torso's middle.
    let (l, r) = (
        front.project(model.turns[0].pivot),
        front.project(model.turns[1].pivot),
    );
    let middle = still.shapes[torso].center.x;
    assert!(
        ((l.x - middle) + (r.x - middle)).abs() < 0.02,
        "{l} {r} about {middle}"
    );
    assert!((l.y - r.y).abs() < 0.02, "{l} {r}");
    // The head's is at its bottom, where it meets the body.
    let q = front.project(model.turns[2].pivot);
    let (lo, hi) = extent(head);
    assert!(q.y < lo + (hi - lo) / 4.0, "{q} in {lo}..{hi}");
}
