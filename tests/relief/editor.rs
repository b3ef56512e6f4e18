//! The editor's commands, tools and undo without a window; the expression
//! parameters' edits and the variants the move tool draws.

use super::bundled_scene;
use relief::editor::actions::{Action, perform};
use relief::editor::document::Document;
use relief::editor::edit_error::EditError;
use relief::editor::key_views::commands::{add_key_view, delete_key_view};
use relief::editor::shapes::commands::{add_shape, contour, rename_shape, set_contour};
use relief::editor::shapes::move_tool::MoveTool;
use relief::editor::shapes::path_edit::{Grip, grip_position};
use relief::editor::shapes::pen::PenTool;
use relief::editor::shapes::select::{pick_shapes, pick_target_shapes};
use relief::editor::state::{EditorState, Tool};
use relief::editor::timeline::keyframes::{Track, delete_keyframe, move_keyframe};
use relief::editor::tool_input::{EditingTool, PointerEvent, ToolContext, ToolKey, ToolOutcome};
use relief::editor::tools::ToolInput;
use relief::math::DVec2;
use relief::math::contour_sampling::sample_contour;
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::{load_scene_file, parse_scene};
use std::collections::BTreeSet;

const EMPTY: &str = r##"(
    version: 1,
    views: [(name: "front", pitch: 0.0, yaw: 0.0)],
    materials: [(name: "clay", base_color: "#cc8855")],
)"##;

/// Feeds the pen one event (it leaves the document alone: a scratch one).
fn pen_event(pen: &mut PenTool, event: PointerEvent) -> ToolOutcome {
    let mut scratch = Document::new(parse_scene(EMPTY, "empty").unwrap().def, None);
    let mut selection = BTreeSet::new();
    let mut cx = ToolContext {
        document: &mut scratch,
        view: "front",
        selection: &mut selection,
        shapes: &[],
        reach: 0.05,
    };
    pen.pointer(event, &mut cx)
}

fn click(pen: &mut PenTool, x: f64, y: f64) -> ToolOutcome {
    let at = DVec2::new(x, y);
    pen_event(pen, PointerEvent::Down { at, shift: false });
    pen_event(pen, PointerEvent::Up { at })
}

#[test]
fn draw_a_closed_spline_move_a_point_and_undo_twice_to_the_original() {
    let original = parse_scene(EMPTY, "empty").unwrap().def;
    let mut document = Document::new(original.clone(), None);

    // Pen: three corners and a smooth node, closed on the first.
    let mut pen = PenTool::default();
    click(&mut pen, -1.0, -1.0);
    click(&mut pen, 1.0, -1.0);
    let at = DVec2::new(1.0, 1.0);
    pen_event(&mut pen, PointerEvent::Down { at, shift: false });
    let at = DVec2::new(0.5, 1.5);
    pen_event(&mut pen, PointerEvent::Move { at });
    pen_event(&mut pen, PointerEvent::Up { at });
    click(&mut pen, -1.0, 1.0);
    let ToolOutcome::Finished(path) = click(&mut pen, -1.0, -1.0) else {
        panic!("the contour did not close");
    };
    let mut name = String::new();
    document
        .apply(|scene| {
            name = add_shape(scene, "front", &path, None)?;
            Ok(())
        })
        .unwrap();
    assert_eq!(name, "shape");
    let drawn = document.scene().clone();
    assert!(Model::build(&document.loaded().unwrap()).is_ok());

    // Move: drag node 1's anchor from (1, −1) to (2, −1.5), in many small moves.
    let mut tool = MoveTool::default();
    let mut selection = BTreeSet::from([name.clone()]);
    let shapes = pick_shapes(document.scene(), "front");
    let steps = [(1.0, -1.0), (1.3, -1.2), (1.7, -1.4), (2.0, -1.5)];
    let mut cx = ToolContext {
        document: &mut document,
        view: "front",
        selection: &mut selection,
        shapes: &shapes,
        reach: 0.05,
    };
    let at = DVec2::new(1.0, -1.0);
    tool.pointer(PointerEvent::Down { at, shift: false }, &mut cx);
    for (x, y) in steps {
        let at = DVec2::new(x, y);
        tool.pointer(PointerEvent::Move { at }, &mut cx);
    }
    let at = DVec2::new(2.0, -1.5);
    tool.pointer(PointerEvent::Up { at }, &mut cx);
    let moved = contour(document.scene(), &name, "front").unwrap();
    assert_eq!(
        grip_position(&moved, Grip::Anchor(1)),
        Some(DVec2::new(2.0, -1.5))
    );
    assert_eq!(document.history_depth(), (2, 0), "the drag is one step");

    assert!(document.undo());
    assert_eq!(*document.scene(), drawn);
    assert!(document.undo());
    assert_eq!(*document.scene(), original);
    assert!(!document.undo());
    assert!(document.redo() && document.redo());
    assert_eq!(contour(document.scene(), &name, "front").unwrap(), moved);
}

#[test]
fn escape_aborts_a_drag_and_leaves_the_document_as_it_was() {
    let mut document = Document::open(&bundled_scene("turtle")).unwrap();
    let before = document.scene().clone();
    let shapes = pick_shapes(document.scene(), "front");
    let shell = shapes.iter().find(|s| s.name == "shell").unwrap();
    // The mean of the shell's outline lies inside it, on no other shape's grip.
    let inside = shell.points.iter().copied().sum::<DVec2>() / shell.points.len() as f64;
    let mut selection = BTreeSet::new();
    let mut tool = MoveTool::default();
    let mut cx = ToolContext {
        document: &mut document,
        view: "front",
        selection: &mut selection,
        shapes: &shapes,
        reach: 0.01,
    };
    tool.pointer(
        PointerEvent::Down {
            at: inside,
            shift: false,
        },
        &mut cx,
    );
    assert!(tool.busy(), "a press on a shape starts a drag");
    let at = inside + DVec2::new(0.3, 0.2);
    tool.pointer(PointerEvent::Move { at }, &mut cx);
    assert_ne!(*cx.document.scene(), before, "the drag moved something");
    assert_eq!(tool.key(ToolKey::Cancel, &mut cx), ToolOutcome::Cancelled);
    assert!(!tool.busy());
    // The release after Escape moves nothing.
    tool.pointer(PointerEvent::Up { at }, &mut cx);
    assert_eq!(*document.scene(), before);
    assert_eq!(
        document.history_depth(),
        (0, 0),
        "an aborted drag is no step"
    );
}

#[test]
fn a_refused_edit_changes_nothing_and_says_why() {
    let mut document = Document::open(&bundled_scene("turtle")).unwrap();
    let before = document.scene().clone();
    let error = document
        .apply(|scene| rename_shape(scene, "shell", "head"))
        .unwrap_err();
    assert_eq!(error, EditError::taken("shape", "head"));
    assert!(
        error.to_string().contains("already a shape called `head`"),
        "{error}"
    );
    // A drawing flattened to a line is rejected by the scene's own validation.
    let flat = relief::math::contour_path::ContourPath {
        segments: vec![
            kurbo::CubicBez::new((0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)),
            kurbo::CubicBez::new((3.0, 0.0), (2.0, 0.0), (1.0, 0.0), (0.0, 0.0)),
        ],
        closed: true,
    };
    let error = document
        .apply(|scene| set_contour(scene, "shell", "front", &flat))
        .unwrap_err();
    assert!(matches!(error, EditError::Invalid(_)), "{error:?}");
    assert!(error.to_string().contains("shell"), "{error}");
    assert_eq!(*document.scene(), before);
    assert_eq!(document.history_depth(), (0, 0));
    assert!(!document.is_modified());
}

#[test]
fn save_and_reopen_through_the_editor_keeps_everything() {
    let dir = super::support::temp_folder("editor");
    let file = dir.join("turtle copy.scene.ron");
    let mut document = Document::open(&bundled_scene("turtle")).unwrap();
    let mut view = String::new();
    document
        .apply(|scene| {
            view = add_key_view(scene, Orientation::from_degrees(20.0, 45.0))?;
            Ok(())
        })
        .unwrap();
    assert!(document.is_modified());
    document.save_as(&file).unwrap();
    assert!(!document.is_modified());
    let reopened = Document::open(&file).unwrap();
    assert_eq!(reopened.scene(), document.scene());
    assert_eq!(reopened.path(), Some(file.as_path()));
    // No temporary file is left beside it.
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_new_key_view_is_prefilled_with_the_interpolated_drawing() {
    let turtle = load_scene_file(&bundled_scene("turtle")).unwrap();
    let model = Model::build(&turtle).unwrap();
    let at = Orientation::from_degrees(20.0, 45.0);
    let posed = model.pose(at);
    let mut document = Document::new(turtle.def.clone(), None);
    let mut view = String::new();
    document
        .apply(|scene| {
            view = add_key_view(scene, at)?;
            Ok(())
        })
        .unwrap();
    assert_eq!(view, "view");
    let scene = document.scene();
    assert_eq!(scene.views.len(), 4);
    let shell = posed
        .shapes
        .iter()
        .find(|s| turtle.def.shapes[s.shape].name == "shell")
        .unwrap();
    let drawing = contour(scene, "shell", &view).expect("the shell is drawn in the new view");
    let sampled = sample_contour(&drawing, 200).unwrap().points;
    // Every point of the prefilled drawing lies near the interpolated contour.
    let size = shell
        .points
        .iter()
        .map(|p| (*p - shell.center).length())
        .fold(0.0, f64::max);
    for p in &sampled {
        let d = shell
            .points
            .iter()
            .map(|q| q.distance(*p))
            .fold(f64::INFINITY, f64::min);
        assert!(d < 0.02 * size, "{p} is {d} from the shell (size {size})");
    }
    // The model still builds, and deleting the view gives the turtle back.
    assert!(Model::build(&document.loaded().unwrap()).is_ok());
    document
        .apply(|scene| delete_key_view(scene, &view))
        .unwrap();
    assert_eq!(document.scene().views, turtle.def.views);
    assert_eq!(document.scene().shapes, turtle.def.shapes);
    let mut one = turtle.def.clone();
    one.views.truncate(1);
    for s in &mut one.shapes {
        s.contours.0.truncate(1);
    }
    let only = one.views[0].name.clone();
    assert!(
        delete_key_view(&mut one, &only)
            .unwrap_err()
            .to_string()
            .contains("only view")
    );
}

#[test]
fn an_edit_past_a_resource_limit_is_refused_before_the_model_rebuilds() {
    // The editor rebuilds the model after every accepted edit; one that
    // asks for more work than Relief builds is refused by the scene's own
    // limits first, with the limit and the shape to change, and the
    // document stays as it was.
    let mut document = Document::open(&bundled_scene("turtle")).unwrap();
    let before = document.scene().clone();
    let error = document
        .apply(|scene| {
            for shape in &mut scene.shapes {
                shape.samples = Some(100_000);
            }
            Ok(())
        })
        .unwrap_err();
    let message = error.to_string();
    assert!(matches!(error, EditError::Invalid(_)), "{error:?}");
    assert!(message.contains("sample comparisons"), "{message}");
    assert!(message.contains("use fewer samples"), "{message}");
    let first = format!("{:?}", before.shapes[0].name);
    assert!(message.contains(&first), "{message}");
    assert_eq!(*document.scene(), before);
    assert_eq!(document.history_depth(), (0, 0));
}

#[test]
fn two_thousand_edits_keep_the_undo_history_at_its_limit() {
    // The soak of the editor's memory: every step is a snapshot, so memory
    // is bounded only if the history is.
    let mut document = Document::open(&bundled_scene("turtle")).unwrap();
    for k in 0..2000 {
        let name = format!("shell {k}");
        let old = if k == 0 {
            "shell".to_string()
        } else {
            format!("shell {}", k - 1)
        };
        document
            .apply(|scene| rename_shape(scene, &old, &name))
            .unwrap();
        if k % 10 == 9 {
            assert!(document.undo() && document.redo());
        }
    }
    let limit = relief::editor::history::HISTORY_LIMIT;
    assert_eq!(document.history_depth(), (limit, 0));
    for _ in 0..limit {
        assert!(document.undo());
    }
    assert!(!document.undo(), "no step beyond the limit is kept");
    assert!(contour(document.scene(), "shell 1799", "front").is_some());
}

#[test]
fn a_dragged_scene_is_checked_as_its_file_would_be() {
    // Edits are validated on the typed scene, a drag's drawings parsed
    // again one by one: the result must be what reading the saved text gives.
    let file = bundled_scene("turtle");
    let mut document = Document::open(&file).unwrap();
    let shapes = pick_shapes(document.scene(), "front");
    let shell = shapes.iter().find(|s| s.name == "shell").unwrap();
    let inside = shell.points.iter().copied().sum::<DVec2>() / shell.points.len() as f64;
    let mut selection = BTreeSet::new();
    let mut tool = MoveTool::default();
    let mut cx = ToolContext {
        document: &mut document,
        view: "front",
        selection: &mut selection,
        shapes: &shapes,
        reach: 0.01,
    };
    let down = PointerEvent::Down {
        at: inside,
        shift: false,
    };
    tool.pointer(down, &mut cx);
    for k in 1..=5 {
        let at = inside + DVec2::new(0.05, -0.02) * f64::from(k);
        tool.pointer(PointerEvent::Move { at }, &mut cx);
    }
    tool.pointer(PointerEvent::Up { at: inside }, &mut cx);
    assert_eq!(document.history_depth(), (1, 0), "the drag is one step");
    let text = relief::scene::scene_to_ron(document.scene()).unwrap();
    let read = parse_scene(&text, "copy").unwrap();
    let checked = document.loaded().unwrap();
    assert_eq!(checked.def, read.def);
    assert_eq!(checked.parsed, read.parsed);

    // A refused edit names the file, the shape, the view and the value at
    // fault (by its path in the scene: there is no text, so no line).
    let flat = relief::math::contour_path::ContourPath {
        segments: vec![
            kurbo::CubicBez::new((0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)),
            kurbo::CubicBez::new((3.0, 0.0), (2.0, 0.0), (1.0, 0.0), (0.0, 0.0)),
        ],
        closed: true,
    };
    let message = document
        .apply(|scene| set_contour(scene, "shell", "front", &flat))
        .unwrap_err()
        .to_string();
    let index = document
        .scene()
        .shapes
        .iter()
        .position(|s| s.name == "shell")
        .unwrap();
    assert!(
        message.starts_with(&format!(
            "{}: shape \"shell\", view \"front\": ",
            file.display()
        )),
        "{message}"
    );
    assert!(
        message.ends_with(&format!("(at shapes[{index}].contours[\"front\"])")),
        "{message}"
    );
}

/// A square `mouth` drawn in `front`, and two expression parameters at rest.
const FACE: &str = r##"(
    version: 1,
    views: [(name: "front", pitch: 0.0, yaw: 0.0)],
    materials: [(name: "clay", base_color: "#cc8855")],
    shapes: [(
        name: "mouth",
        material: "clay",
        contours: {"front": "M -1 -1 L 1 -1 L 1 1 L -1 1 Z"},
    )],
    parameters: [
        (name: "mouth_open", min: 0.0, max: 1.0, keys: [1.0]),
        (name: "blink", min: 0.0, max: 1.0, keys: [1.0]),
    ],
)"##;

fn face_editor() -> EditorState {
    let scene = parse_scene(FACE, "face").unwrap().def;
    let mut state = EditorState::new(Document::new(scene, None));
    state.editing_view = Some("front".into());
    state
}

/// Drags with the move tool through the editor, as the viewport does.
fn drag(state: &mut EditorState, path: &[(f64, f64)]) {
    let at = |&(x, y): &(f64, f64)| DVec2::new(x, y);
    let shapes = pick_target_shapes(state.document.scene(), "front", state.edit_target().at());
    state.feed(
        ToolInput::Pointer(PointerEvent::Down {
            at: at(&path[0]),
            shift: false,
        }),
        &shapes,
        0.05,
    );
    for p in &path[1..] {
        state.feed(
            ToolInput::Pointer(PointerEvent::Move { at: at(p) }),
            &shapes,
            0.05,
        );
    }
    let last = at(path.last().unwrap());
    state.feed(
        ToolInput::Pointer(PointerEvent::Up { at: last }),
        &shapes,
        0.05,
    );
}

#[test]
fn parameters_are_added_renamed_and_deleted_each_one_undo_step_restoring_the_scene_exactly() {
    let mut state = face_editor();
    state.tool = Tool::Move;
    state.selection = ["mouth".to_string()].into();
    // A variant and a timeline track of mouth_open, for the rename and delete to carry.
    state.set_parameter_value("mouth_open", 1.0);
    drag(&mut state, &[(1.0, -1.0), (1.5, -1.2), (2.0, -1.5)]);
    assert!(state.key_parameters(0.5, None), "{}", state.message);
    let original = state.document.scene().clone();
    assert_eq!(original.shapes[0].variants.len(), 1, "{}", state.message);
    let depth = state.document.history_depth().0;

    // Add.
    assert_eq!(state.add_parameter(" smile ").as_deref(), Some("smile"));
    let added = state.document.scene().clone();
    let smile = added.parameters.last().unwrap();
    assert_eq!(
        (
            smile.name.as_str(),
            smile.min,
            smile.max,
            smile.rest,
            smile.keys.clone()
        ),
        ("smile", 0.0, 1.0, 0.0, vec![1.0])
    );
    assert_eq!(state.document.history_depth().0, depth + 1);
    // A name taken, or one a scene cannot hold, is refused in the panel and changes nothing.
    assert_eq!(state.add_parameter("blink"), None);
    assert_eq!(
        state.parameter_error.as_deref(),
        Some("there is already a parameter called `blink`")
    );
    assert!(state.add_parameter("a=b").is_none());
    assert!(!state.set_parameter_range("smile", 1.0, 0.0, 0.0));
    assert!(
        state
            .parameter_error
            .as_deref()
            .unwrap()
            .contains("below max")
    );
    assert!(!state.set_parameter_keys("smile", "1, x"));
    assert!(!state.rename_parameter("smile", "mouth_open"));
    assert_eq!(*state.document.scene(), added);
    assert_eq!(state.document.history_depth().0, depth + 1);
    perform(&mut state, Action::Undo);
    assert_eq!(*state.document.scene(), original);
    perform(&mut state, Action::Redo);
    assert_eq!(*state.document.scene(), added);

    // Rename: the variant's `at` and the timeline track follow, the value too.
    assert!(
        state.rename_parameter("mouth_open", "jaw"),
        "{}",
        state.message
    );
    assert!(state.parameter_error.is_none());
    let renamed = state.document.scene().clone();
    assert_eq!(renamed.parameters[0].name, "jaw");
    assert_eq!(renamed.shapes[0].variants[0].at.get("jaw"), Some(&1.0));
    assert!(renamed.timeline.parameters.get("jaw").is_some());
    assert!(renamed.timeline.parameters.get("mouth_open").is_none());
    assert_eq!(state.parameter_value("jaw"), 1.0);
    assert!(Model::build(&state.document.loaded().unwrap()).is_ok());
    perform(&mut state, Action::Undo);
    assert_eq!(*state.document.scene(), added);
    perform(&mut state, Action::Redo);
    assert_eq!(*state.document.scene(), renamed);

    // Range and keys, one step each.
    assert!(state.set_parameter_range("smile", -1.0, 1.0, 0.0));
    assert!(state.set_parameter_keys("smile", "-1, 1"));
    assert_eq!(state.document.scene().parameters[2].keys, vec![-1.0, 1.0]);
    perform(&mut state, Action::Undo);
    perform(&mut state, Action::Undo);
    assert_eq!(*state.document.scene(), renamed);

    // Delete: its variants and its track go with it.
    assert!(state.delete_parameter("jaw"));
    let deleted = state.document.scene().clone();
    assert!(deleted.parameters.iter().all(|p| p.name != "jaw"));
    assert!(deleted.shapes[0].variants.is_empty());
    assert!(deleted.timeline.parameters.is_empty());
    assert!(Model::build(&state.document.loaded().unwrap()).is_ok());
    perform(&mut state, Action::Undo);
    assert_eq!(*state.document.scene(), renamed);
    perform(&mut state, Action::Redo);
    assert_eq!(*state.document.scene(), deleted);
    assert!(!state.delete_parameter("jaw"), "gone");
    assert_eq!(
        state.parameter_error.as_deref(),
        Some("there is no parameter called `jaw`")
    );
}

#[test]
fn a_move_at_mouth_open_1_makes_a_variant_and_leaves_the_rest_drawing() {
    let mut state = face_editor();
    state.tool = Tool::Move;
    state.selection = ["mouth".to_string()].into();
    let original = state.document.scene().clone();
    let rest = contour(&original, "mouth", "front").unwrap();
    state.set_parameter_value("mouth_open", 1.0);
    assert_eq!(
        state.edit_target().describe("front").as_deref(),
        Some("editing variant front @ mouth_open=1")
    );
    drag(&mut state, &[(1.0, -1.0), (1.5, -1.2), (2.0, -1.5)]);
    let scene = state.document.scene().clone();
    assert_eq!(
        contour(&scene, "mouth", "front").unwrap(),
        rest,
        "the rest drawing is left"
    );
    let variants = &scene.shapes[0].variants;
    assert_eq!(variants.len(), 1, "{}", state.message);
    assert_eq!(variants[0].view, "front");
    assert_eq!(variants[0].at.0, vec![("mouth_open".to_string(), 1.0)]);
    let drawn =
        relief::math::contour_path::ContourPath::parse_svg(&variants[0].contour, true).unwrap();
    assert_eq!(
        grip_position(&drawn, Grip::Anchor(1)),
        Some(DVec2::new(2.0, -1.5))
    );
    assert_eq!(
        state.document.history_depth(),
        (1, 0),
        "the drag is one step"
    );
    // The model poses the variant at mouth_open = 1, the rest drawing at 0.
    let model = Model::build(&state.document.loaded().unwrap()).unwrap();
    let reach = |values: &[f64]| {
        let pose = model.pose_with(Orientation::FRONT, values);
        pose.shapes[0]
            .points
            .iter()
            .map(|p| p.x)
            .fold(f64::MIN, f64::max)
    };
    assert!(reach(&[1.0, 0.0]) > 1.9, "{}", reach(&[1.0, 0.0]));
    assert!(reach(&[0.0, 0.0]) < 1.05, "{}", reach(&[0.0, 0.0]));

    // A second drag edits that variant: no new one.
    drag(&mut state, &[(2.0, -1.5), (2.0, -1.0)]);
    let variants = &state.document.scene().shapes[0].variants;
    assert_eq!(variants.len(), 1);
    perform(&mut state, Action::Undo);
    assert_eq!(*state.document.scene(), scene);
    perform(&mut state, Action::Undo);
    assert_eq!(
        *state.document.scene(),
        original,
        "undo takes the variant away"
    );

    // Between keys: refused, nothing changes (two on keys are a
    // combination: tests/relief/editor_variants.rs).
    state.set_parameter_value("mouth_open", 0.5);
    drag(&mut state, &[(1.0, -1.0), (2.0, -1.5)]);
    assert_eq!(
        state.message,
        "put mouth_open on a key value to edit its variant"
    );
    assert_eq!(*state.document.scene(), original);
    // At rest the rest drawing is edited, as ever.
    state.set_parameter_value("mouth_open", 0.0);
    state.set_parameter_value("blink", 0.0);
    assert_eq!(state.edit_target().describe("front"), None);
    drag(&mut state, &[(1.0, -1.0), (2.0, -1.5)]);
    let moved = contour(state.document.scene(), "mouth", "front").unwrap();
    assert_eq!(
        grip_position(&moved, Grip::Anchor(1)),
        Some(DVec2::new(2.0, -1.5))
    );
    assert!(state.document.scene().shapes[0].variants.is_empty());
}

#[test]
fn key_puts_the_parameters_off_rest_on_the_timeline_as_one_step() {
    let mut state = face_editor();
    assert!(!state.key_parameters(1.0, None), "all at rest");
    assert!(state.parameter_error.is_some());
    state.set_parameter_value("mouth_open", 0.75);
    state.set_parameter_value("blink", 1.0);
    assert!(state.key_parameters(1.0, None), "{}", state.message);
    assert!(state.key_parameters(2.0, Some("blink")));
    state.set_parameter_value("blink", 0.25);
    assert!(
        state.key_parameters(2.0, Some("blink")),
        "replaces the key at 2 s"
    );
    let timeline = &state.document.scene().timeline;
    let track = |name: &str| -> Vec<(f64, f64)> {
        timeline
            .parameters
            .get(name)
            .unwrap()
            .iter()
            .map(|k| (k.time, k.value))
            .collect()
    };
    assert_eq!(track("mouth_open"), vec![(1.0, 0.75)]);
    assert_eq!(track("blink"), vec![(1.0, 1.0), (2.0, 0.25)]);
    assert_eq!(timeline.duration, 2.0);
    assert_eq!(state.document.history_depth(), (3, 0));
    assert!(Model::build(&state.document.loaded().unwrap()).is_ok());
    // The timeline panel shows the parameters' tracks: their keys move and go.
    let scene = state.document.scene();
    assert_eq!(Track::all(scene).len(), 6);
    assert_eq!(Track::Parameter(1).label(scene), "blink");
    state.edit("moved", |scene| {
        move_keyframe(scene, Track::Parameter(1), 1, 3.0)
    });
    assert_eq!(
        Track::Parameter(1).times(state.document.scene()),
        vec![1.0, 3.0]
    );
    state.edit("deleted", |scene| {
        delete_keyframe(scene, Track::Parameter(0), 0)
    });
    let scene = state.document.scene();
    assert_eq!(Track::all(scene).len(), 5, "a track without keys goes");
    assert_eq!(Track::Parameter(0).label(scene), "blink");
    assert!(Model::build(&state.document.loaded().unwrap()).is_ok());
    for _ in 0..5 {
        perform(&mut state, Action::Undo);
    }
    assert!(state.document.scene().timeline.parameters.is_empty());
}
