//! The part turns in the editor without a window, on the bundled
//! character: the turn tool's drags (one undo step, Escape), the pivot
//! dragged in the screen plane, Key turn, the refusals, the part that
//! follows the shape selection, the turn tracks, and a save that keeps it
//! all.

use super::bundled_scene;
use relief::editor::actions::{Action, perform};
use relief::editor::document::Document;
use relief::editor::part_turns::commands::{TurnAngles, part_pivot, part_turn};
use relief::editor::part_turns::turn_tool::TurnView;
use relief::editor::shapes::select::pick_shapes;
use relief::editor::state::{EditorState, Tool};
use relief::editor::timeline::keyframes::{Track, delete_keyframe};
use relief::editor::tool_input::PointerEvent;
use relief::editor::tools::ToolInput;
use relief::math::orientation::Orientation;
use relief::math::{DVec2, DVec3};
use relief::scene::format::TurnAngle;
use relief::scene::load_scene_file;

const TOLERANCE: f64 = 1e-9;

/// Points per model unit of the test's viewport, and the pivot's reach.
const POINTS_PER_UNIT: f64 = 100.0;
const REACH: f64 = 0.05;

/// The editor on the bundled character, the turn tool in hand; `keyed`:
/// with the timeline's turn keys, else without them (the Head turned in
/// the scene itself).
fn character(keyed: bool) -> EditorState {
    let mut scene = load_scene_file(&bundled_scene("character")).unwrap().def;
    if !keyed {
        scene.timeline.turns = Default::default();
    }
    let mut state = EditorState::new(Document::new(scene, None));
    perform(&mut state, Action::UseTool(Tool::TurnPart));
    state
}

/// The test's view at orientation `o` and `time`.
fn view(o: Orientation, time: f64) -> TurnView {
    TurnView {
        orientation: o,
        time,
        points_per_unit: POINTS_PER_UNIT,
        reach: REACH,
    }
}

/// A drag of the turn tool through `path` (press on the first point,
/// release on the last), Shift held when `shift`.
fn drag(state: &mut EditorState, view: &TurnView, path: &[(f64, f64)], shift: bool) {
    let at = |(x, y): (f64, f64)| DVec2::new(x, y);
    state.feed_turn(
        PointerEvent::Down {
            at: at(path[0]),
            shift,
        },
        view,
        &[],
    );
    for &p in &path[1..] {
        state.feed_turn(PointerEvent::Move { at: at(p) }, view, &[]);
    }
    let last = at(path[path.len() - 1]);
    state.feed_turn(PointerEvent::Up { at: last }, view, &[]);
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < TOLERANCE
}

fn close3(a: DVec3, b: DVec3) -> bool {
    (a - b).length() < TOLERANCE
}

#[test]
fn a_turn_drag_yaws_the_head_by_0_4_degrees_a_point_and_one_undo_puts_it_back() {
    let mut state = character(false);
    let before = state.document.scene().clone();
    state.select_part(Some("Head"));
    let front = view(Orientation::FRONT, 0.0);
    // Far from the pivot (under the head, near the origin): 0.5 units
    // right at 100 points a unit is 50 points, −20° of yaw; 0.1 units down
    // is 10 points, +4° of pitch.
    drag(
        &mut state,
        &front,
        &[(1.5, 1.5), (1.6, 1.5), (1.8, 1.45), (2.0, 1.4)],
        false,
    );
    let turn = part_turn(state.document.scene(), "Head");
    assert!(close(turn.yaw, -20.0), "{turn:?}: {}", state.message);
    assert!(close(turn.pitch, 4.0), "{turn:?}");
    assert_eq!(turn.roll, 0.0);
    assert_eq!(
        state.document.history_depth(),
        (1, 0),
        "the drag is one step"
    );
    assert_eq!(
        part_turn(state.document.scene(), "Body"),
        TurnAngles::default()
    );
    perform(&mut state, Action::Undo);
    assert_eq!(*state.document.scene(), before, "one undo puts it back");
    assert_eq!(state.document.history_depth(), (0, 1));
}

#[test]
fn shift_rolls_the_part_by_the_angle_swept_round_its_pivot() {
    let mut state = character(false);
    state.select_part(Some("ArmLeft"));
    let front = view(Orientation::FRONT, 0.0);
    let pivot = DVec3::new(0.3, 0.1, 0.0);
    assert!(state.set_pivot("ArmLeft", Some(pivot)));
    // A quarter circle counter-clockwise round (0.3, 0.1), in three moves.
    let r = 0.5;
    let path: Vec<(f64, f64)> = [0.0f64, 30.0, 60.0, 90.0]
        .iter()
        .map(|a| {
            (
                0.3 + r * a.to_radians().cos(),
                0.1 + r * a.to_radians().sin(),
            )
        })
        .collect();
    drag(&mut state, &front, &path, true);
    let turn = part_turn(state.document.scene(), "ArmLeft");
    assert!((turn.roll - 90.0).abs() < 1e-6, "{turn:?}");
    assert_eq!((turn.pitch, turn.yaw), (0.0, 0.0));
    assert_eq!(state.document.history_depth(), (2, 0));
}

#[test]
fn escape_puts_a_turn_drag_back_and_records_nothing() {
    let mut state = character(false);
    let before = state.document.scene().clone();
    state.select_part(Some("Head"));
    let front = view(Orientation::FRONT, 0.0);
    state.feed_turn(
        PointerEvent::Down {
            at: DVec2::new(1.5, 1.5),
            shift: false,
        },
        &front,
        &[],
    );
    state.feed_turn(
        PointerEvent::Move {
            at: DVec2::new(1.9, 1.5),
        },
        &front,
        &[],
    );
    assert!(close(part_turn(state.document.scene(), "Head").yaw, -16.0));
    perform(&mut state, Action::Cancel);
    assert_eq!(*state.document.scene(), before);
    assert_eq!(state.document.history_depth(), (0, 0));
    assert_eq!(state.message, "cancelled");
    // The release after Escape changes nothing either.
    state.feed_turn(
        PointerEvent::Up {
            at: DVec2::new(2.0, 1.5),
        },
        &front,
        &[],
    );
    assert_eq!(*state.document.scene(), before);
}

#[test]
fn a_pivot_drag_moves_the_pivot_in_the_screen_plane_at_yaw_0_and_at_yaw_90() {
    // At yaw ψ (pitch 0) screen right is (cos ψ, 0, −sin ψ) in model
    // space and screen up is y: at 0 a drag (dx, dy) moves the pivot by
    // (dx, dy, 0), at 90 by (0, dy, −dx).
    let cases = [
        (0.0, DVec2::new(0.1, 0.3), DVec3::new(0.3, 0.2, 0.2)),
        (90.0, DVec2::new(-0.2, 0.3), DVec3::new(0.1, 0.2, 0.0)),
    ];
    for (yaw, image, moved) in cases {
        let mut state = character(false);
        state.select_part(Some("Head"));
        let start = DVec3::new(0.1, 0.3, 0.2);
        assert!(state.set_pivot("Head", Some(start)));
        let o = Orientation::from_degrees(0.0, yaw);
        let plane = state.pivot_plane("Head", o, 0.0).unwrap();
        assert!(
            (plane.image - image).length() < TOLERANCE,
            "yaw {yaw}: {plane:?}"
        );
        let v = view(o, 0.0);
        // Pressed a little off the handle's centre, within its reach.
        let press = image + DVec2::new(0.01, -0.01);
        let d = DVec2::new(0.2, -0.1);
        drag(
            &mut state,
            &v,
            &[
                (press.x, press.y),
                (press.x + 0.5 * d.x, press.y + 0.5 * d.y),
                (press.x + d.x, press.y + d.y),
            ],
            false,
        );
        let pivot = part_pivot(state.document.scene(), "Head").unwrap();
        assert!(
            close3(pivot, moved),
            "yaw {yaw}: {pivot} ({})",
            state.message
        );
        assert_eq!(
            part_turn(state.document.scene(), "Head"),
            TurnAngles::default(),
            "a pivot drag turns nothing"
        );
        assert_eq!(state.document.history_depth(), (2, 0), "one step per drag");
        perform(&mut state, Action::Undo);
        assert_eq!(part_pivot(state.document.scene(), "Head"), Some(start));
    }
}

#[test]
fn a_pivot_dragged_from_the_default_starts_where_the_model_puts_it() {
    let mut state = character(false);
    state.select_part(Some("Head"));
    let (default, given) = state.part_pivot("Head").unwrap();
    assert!(!given);
    // Where the head meets the body: below the eyes (y ≈ 0.51), above
    // the body's origin.
    assert!(default.y < 0.45 && default.y > -0.5, "{default}");
    let front = view(Orientation::FRONT, 0.0);
    let image = state
        .pivot_plane("Head", Orientation::FRONT, 0.0)
        .unwrap()
        .image;
    assert!((image - DVec2::new(default.x, default.y)).length() < TOLERANCE);
    drag(
        &mut state,
        &front,
        &[(image.x, image.y), (image.x - 0.05, image.y + 0.1)],
        false,
    );
    let pivot = part_pivot(state.document.scene(), "Head").unwrap();
    assert!(
        close3(pivot, default + DVec3::new(-0.05, 0.1, 0.0)),
        "{pivot}"
    );
    assert!(state.set_pivot("Head", None));
    assert_eq!(state.part_pivot("Head").unwrap(), (default, false));
}

#[test]
fn a_keyed_head_is_posed_at_the_playhead_and_key_turn_keys_it_there() {
    let mut state = character(true);
    let before = state.document.scene().clone();
    assert!(
        !state.keys_part_turn(),
        "K keys the model until a part is selected"
    );
    state.select_part(Some("Head"));
    assert!(
        state.keys_part_turn(),
        "with the Turn part tool and a part, K keys its turn"
    );
    // The bundled keys: yaw −60 at 2.0 s, pitch 8 at 2.0 s.
    let at_two = view(Orientation::FRONT, 2.0);
    assert!(close(state.shown_turn("Head", 2.0).yaw, -60.0));
    drag(&mut state, &at_two, &[(1.5, 1.5), (2.0, 1.5)], false);
    // Posed, not keyed: the document is untouched, no undo step.
    assert_eq!(*state.document.scene(), before, "{}", state.message);
    assert!(close(state.shown_turn("Head", 2.0).yaw, -80.0));
    assert!(state.message.contains("Key turn"), "{}", state.message);
    assert!(state.key_turn(2.0));
    let keys = state.document.scene().timeline.turns.get("Head").unwrap();
    let at = |k: &Vec<relief::scene::format::KeyDef>| {
        k.iter()
            .filter(|k| (k.time - 2.0).abs() < 1e-9)
            .map(|k| k.value)
            .collect::<Vec<f64>>()
    };
    assert_eq!(at(&keys.yaw), vec![-80.0]);
    assert!(close(at(&keys.pitch)[0], 8.0));
    assert_eq!(at(&keys.roll), vec![0.0], "a roll track is made");
    let yaw_keys = keys.yaw.len();
    assert!(state.parts.poses.is_empty(), "the pose became the key");
    assert_eq!(state.document.history_depth(), (1, 0));
    // A second key at the same time takes the new angles.
    assert!(state.turn_part(
        "Head",
        TurnAngles {
            pitch: 0.0,
            yaw: 10.0,
            roll: 5.0
        }
    ));
    assert!(state.key_turn(2.0));
    let keys = state.document.scene().timeline.turns.get("Head").unwrap();
    assert_eq!(keys.yaw.len(), yaw_keys, "replaced, not added");
    assert_eq!((at(&keys.yaw), at(&keys.roll)), (vec![10.0], vec![5.0]));
    assert_eq!(state.document.history_depth(), (2, 0));
    perform(&mut state, Action::Undo);
    perform(&mut state, Action::Undo);
    assert_eq!(*state.document.scene(), before);
}

#[test]
fn escape_puts_a_keyed_parts_pose_back() {
    let mut state = character(true);
    state.select_part(Some("Head"));
    let v = view(Orientation::FRONT, 1.0);
    let keyed = state.shown_turn("Head", 1.0);
    state.feed_turn(
        PointerEvent::Down {
            at: DVec2::new(1.5, 1.5),
            shift: false,
        },
        &v,
        &[],
    );
    state.feed_turn(
        PointerEvent::Move {
            at: DVec2::new(1.5, 1.0),
        },
        &v,
        &[],
    );
    assert!(close(
        state.shown_turn("Head", 1.0).pitch,
        keyed.pitch + 20.0
    ));
    state.feed(
        ToolInput::Key(relief::editor::tool_input::ToolKey::Cancel),
        &[],
        0.0,
    );
    assert_eq!(state.shown_turn("Head", 1.0), keyed);
    assert!(state.parts.poses.is_empty());
}

#[test]
fn a_turn_without_a_part_is_refused_and_says_why() {
    let mut state = character(false);
    let before = state.document.scene().clone();
    let front = view(Orientation::FRONT, 0.0);
    drag(&mut state, &front, &[(1.5, 1.5), (2.0, 1.5)], false);
    assert_eq!(*state.document.scene(), before);
    assert_eq!(state.document.history_depth(), (0, 0));
    assert!(state.message.contains("select a part"), "{}", state.message);
    assert!(state.parts.error.is_some(), "the Parts panel says it too");
    assert!(!state.key_turn(0.0));
    assert!(state.message.contains("select a part"), "{}", state.message);
    // A scene without parts says so.
    let turtle = load_scene_file(&bundled_scene("turtle")).unwrap().def;
    let mut state = EditorState::new(Document::new(turtle.clone(), None));
    state.select_part(Some("Head"));
    drag(&mut state, &front, &[(1.5, 1.5), (2.0, 1.5)], false);
    assert_eq!(*state.document.scene(), turtle);
    assert!(state.message.contains("no parts"), "{}", state.message);
}

#[test]
fn a_press_on_a_shape_of_another_part_turns_that_part_and_a_selected_shape_selects_its_part() {
    let mut state = character(false);
    state.select_part(Some("Head"));
    let front = view(Orientation::FRONT, 0.0);
    let shapes = pick_shapes(state.document.scene(), "front");
    // The left eye lies in Head/Eyes, inside the selected Head: the Head stays.
    let eye = DVec2::new(0.0517, 0.5115);
    state.feed_turn(
        PointerEvent::Down {
            at: eye,
            shift: false,
        },
        &front,
        &shapes,
    );
    state.feed_turn(PointerEvent::Up { at: eye }, &front, &shapes);
    assert_eq!(state.parts.selected.as_deref(), Some("Head"));
    // A leg lies in Body, outside it: the Body is selected and turned.
    let torso = shapes.iter().find(|s| s.name == "Body/torso").unwrap();
    let body = torso.points.iter().fold(DVec2::ZERO, |s, p| s + *p) / torso.points.len() as f64;
    state.feed_turn(
        PointerEvent::Down {
            at: body,
            shift: false,
        },
        &front,
        &shapes,
    );
    state.feed_turn(
        PointerEvent::Up {
            at: body + DVec2::new(0.1, 0.0),
        },
        &front,
        &shapes,
    );
    assert_eq!(state.parts.selected.as_deref(), Some("Body"));
    assert!(close(part_turn(state.document.scene(), "Body").yaw, -4.0));
    // The select tool in the front view: an eye selects Head/Eyes.
    perform(&mut state, Action::UseTool(Tool::Select));
    state.editing_view = Some("front".into());
    for event in [
        PointerEvent::Down {
            at: eye,
            shift: false,
        },
        PointerEvent::Up { at: eye },
    ] {
        state.feed(ToolInput::Pointer(event), &shapes, REACH);
    }
    assert!(
        state.selection.contains("Head/Eyes/eye_L"),
        "{:?}",
        state.selection
    );
    assert_eq!(state.parts.selected.as_deref(), Some("Head/Eyes"));
}

#[test]
fn the_turn_tracks_show_in_the_timeline_and_a_part_without_keys_leaves_it() {
    let mut state = character(true);
    let scene = state.document.scene();
    let labels: Vec<String> = Track::all(scene).iter().map(|t| t.label(scene)).collect();
    assert!(labels.contains(&"Head yaw".to_string()), "{labels:?}");
    assert!(labels.contains(&"Head pitch".to_string()), "{labels:?}");
    assert!(
        !labels.contains(&"Head roll".to_string()),
        "no roll keys, no roll track"
    );
    let pitch = Track::Turn(0, TurnAngle::Pitch);
    let yaw = Track::Turn(0, TurnAngle::Yaw);
    assert_eq!(pitch.times(scene), vec![0.0, 2.0, 4.0]);
    for track in [pitch, yaw] {
        while !track.times(state.document.scene()).is_empty() {
            state.edit("key deleted", |scene| delete_keyframe(scene, track, 0));
        }
    }
    let scene = state.document.scene();
    let lag_left = scene.timeline.turns.get("Head").is_some();
    let keyed = relief::editor::part_turns::commands::is_turn_keyed(scene, "Head");
    assert!(!keyed, "every key of the Head deleted");
    // The entry stays only while it holds something besides keys (a lag).
    if lag_left {
        assert_ne!(scene.timeline.turns.get("Head"), Some(&Default::default()));
    }
    assert!(
        !Track::all(scene)
            .iter()
            .any(|t| matches!(t, Track::Turn(..)))
    );
}

#[test]
fn turns_pivots_and_turn_keys_are_saved_and_read_back() {
    let mut state = character(true);
    state.select_part(Some("ArmLeft"));
    let front = view(Orientation::FRONT, 0.0);
    drag(&mut state, &front, &[(1.5, 1.5), (1.75, 1.5)], false);
    assert!(state.set_pivot("ArmLeft", Some(DVec3::new(0.3, 0.1, -0.05))));
    assert!(state.turn_part(
        "Head",
        TurnAngles {
            pitch: 3.0,
            yaw: 25.0,
            roll: -2.0
        }
    ));
    state.select_part(Some("Head"));
    assert!(state.key_turn(1.25));
    let dir = super::support::scratch("editor-turns-save");
    let path = dir.join("turned.scene.ron");
    state.save_to(path.clone());
    assert_eq!(state.message, format!("saved {}", path.display()));
    let back = load_scene_file(&path).unwrap().def;
    assert_eq!(back, *state.document.scene(), "the file round-trips");
    assert!(close(part_turn(&back, "ArmLeft").yaw, -10.0));
    assert_eq!(
        part_pivot(&back, "ArmLeft"),
        Some(DVec3::new(0.3, 0.1, -0.05))
    );
    let keys = back.timeline.turns.get("Head").unwrap();
    assert!(keys.yaw.iter().any(|k| k.time == 1.25 && k.value == 25.0));
    assert!(keys.roll.iter().any(|k| k.time == 1.25 && k.value == -2.0));
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(
        text.contains("pivot:") && text.contains("\"ArmLeft\""),
        "{text}"
    );
}

#[test]
fn a_default_pivot_found_before_a_drag_stands_until_the_drag_ends() {
    use relief::editor::shapes::commands::{contour, set_contour};
    use relief::editor::shapes::path_edit::translate;
    let mut state = character(false);
    let (before, _) = state.part_pivot("Head").unwrap();
    // A contour drag (a gesture): the head and its hair up by 0.2 at the
    // front, one edit a frame; the pivots are not found again meanwhile.
    state.document.begin_gesture();
    for step in 1..=4 {
        for shape in ["Head/head", "Head/hair"] {
            state.edit("drag", |scene| {
                let mut path = contour(scene, shape, "front").unwrap();
                translate(&mut path, DVec2::new(0.0, 0.05));
                set_contour(scene, shape, "front", &path)
            });
        }
        assert_eq!(state.part_pivot("Head").unwrap().0, before, "step {step}");
    }
    state.document.end_gesture();
    let (after, given) = state.part_pivot("Head").unwrap();
    assert!(!given);
    assert!(after.y > before.y + 0.01, "{before} → {after}");
}

#[test]
fn a_parts_lag_is_set_in_one_undo_step_checked_and_dropped_at_zero_without_keys() {
    use relief::editor::part_turns::commands::part_lag;
    let mut state = character(false);
    let before = state.document.scene().clone();
    assert!(state.set_lag("ArmLeft", 0.25));
    let scene = state.document.scene();
    assert_eq!(part_lag(scene, "ArmLeft"), 0.25);
    let keys = scene.timeline.turns.get("ArmLeft").unwrap();
    assert!(keys.pitch.is_empty() && keys.yaw.is_empty() && keys.roll.is_empty());
    // Checked: out of range, NaN and unknown parts change nothing and say why.
    for bad in [-0.1, 10.5, f64::NAN] {
        assert!(!state.set_lag("ArmLeft", bad));
        assert!(
            state.message.contains("a lag is 0 to 10 seconds"),
            "{}",
            state.message
        );
    }
    assert!(!state.set_lag("Tail", 0.1));
    assert!(
        state.message.contains("unknown part \"Tail\""),
        "{}",
        state.message
    );
    assert_eq!(part_lag(state.document.scene(), "ArmLeft"), 0.25);
    // Back to 0 on a part without keys: its entry goes, the scene is as before.
    assert!(state.set_lag("ArmLeft", 0.0));
    assert_eq!(*state.document.scene(), before);
    // One undo step each.
    state.document.undo();
    assert_eq!(part_lag(state.document.scene(), "ArmLeft"), 0.25);
    state.document.undo();
    assert_eq!(*state.document.scene(), before);
    // A keyed part keeps its keys when its lag goes to 0.
    let mut keyed = character(true);
    assert!(keyed.set_lag("Head", 0.0));
    let keys = keyed.document.scene().timeline.turns.get("Head").unwrap();
    assert_eq!(keys.lag, 0.0);
    assert!(!keys.yaw.is_empty());
}
