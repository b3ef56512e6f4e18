//! The editor's variant tools without a window, through its state as the
//! panels and the viewport drive it: a variant target chosen (one key
//! value or a combination), the pen drawing a shape revealed there, the
//! move tool editing a combination from what it shows, Hide and Show, and
//! raise and lower in the view's order there — each one undo step that
//! undo and redo give back exactly.

use relief::editor::actions::{Action, perform};
use relief::editor::document::Document;
use relief::editor::parameters::target::target_choices;
use relief::editor::parameters::variants::variant;
use relief::editor::shapes::path_edit::{Grip, grip_position};
use relief::editor::shapes::select::pick_target_shapes;
use relief::editor::state::{EditorState, Tool};
use relief::editor::tool_input::PointerEvent;
use relief::editor::tools::ToolInput;
use relief::math::DVec2;
use relief::math::contour_path::ContourPath;
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::SceneDef;
use relief::scene::ordered_map::OrderedMap;
use relief::scene::parse_scene;

/// A mouth that opens (mouth_open) and widens (smile), a lip over it.
const FACE: &str = r##"(
    version: 1,
    views: [(name: "front", pitch: 0.0, yaw: 0.0, order: ["mouth", "lip"])],
    materials: [(name: "clay", base_color: "#cc8855"), (name: "white", base_color: "#f0f0f0")],
    shapes: [
        (name: "mouth", material: "clay",
            contours: {"front": "M -1 -0.2 L 1 -0.2 L 1 0.2 L -1 0.2 Z"},
            variants: [
                (view: "front", at: {"mouth_open": 1.0}, contour: "M -1 -1 L 1 -1 L 1 0.2 L -1 0.2 Z"),
                (view: "front", at: {"smile": 1.0}, contour: "M -1.5 -0.2 L 1.5 -0.2 L 1.5 0.2 L -1.5 0.2 Z"),
            ]),
        (name: "lip", material: "clay",
            contours: {"front": "M -1.2 0.1 L 1.2 0.1 L 1.2 0.4 L -1.2 0.4 Z"}),
    ],
    parameters: [
        (name: "mouth_open", min: 0.0, max: 1.0, keys: [1.0]),
        (name: "smile", min: 0.0, max: 1.0, keys: [1.0]),
    ],
)"##;

fn face() -> EditorState {
    let scene = parse_scene(FACE, "face").unwrap().def;
    let mut state = EditorState::new(Document::new(scene, None));
    state.editing_view = Some("front".into());
    state
}

fn at(pairs: &[(&str, f64)]) -> OrderedMap<f64> {
    OrderedMap(pairs.iter().map(|&(n, v)| (n.to_string(), v)).collect())
}

fn pointer(state: &mut EditorState, event: PointerEvent) {
    let shapes = pick_target_shapes(state.document.scene(), "front", state.edit_target().at());
    state.feed(ToolInput::Pointer(event), &shapes, 0.05);
}

fn click(state: &mut EditorState, x: f64, y: f64) {
    let at = DVec2::new(x, y);
    pointer(state, PointerEvent::Down { at, shift: false });
    pointer(state, PointerEvent::Up { at });
}

fn drag(state: &mut EditorState, from: (f64, f64), to: (f64, f64)) {
    let (from, to) = (DVec2::new(from.0, from.1), DVec2::new(to.0, to.1));
    pointer(
        state,
        PointerEvent::Down {
            at: from,
            shift: false,
        },
    );
    pointer(state, PointerEvent::Move { at: to });
    pointer(state, PointerEvent::Up { at: to });
}

/// Undo gives back `before`, redo the scene as it is now.
fn undo_and_redo_are_exact(state: &mut EditorState, before: &SceneDef) {
    let after = state.document.scene().clone();
    perform(state, Action::Undo);
    assert_eq!(state.document.scene(), before, "undo");
    perform(state, Action::Redo);
    assert_eq!(*state.document.scene(), after, "redo");
}

#[test]
fn the_pen_at_mouth_open_draws_a_shape_the_open_mouth_reveals() {
    let mut state = face();
    let original = state.document.scene().clone();
    let open = at(&[("mouth_open", 1.0)]);
    state.set_edit_target(Some(&open));
    assert_eq!(state.parameter_value("mouth_open"), 1.0);
    state.tool = Tool::Pen;
    for (x, y) in [
        (-0.8, -0.9),
        (0.8, -0.9),
        (0.8, -0.6),
        (-0.8, -0.6),
        (-0.8, -0.9),
    ] {
        click(&mut state, x, y);
    }
    let scene = state.document.scene().clone();
    assert_eq!(scene.shapes.len(), 3, "{}", state.message);
    assert_eq!(state.message, "shape drawn, revealed at mouth_open=1");
    let teeth = &scene.shapes[2];
    assert_eq!(state.selection.iter().collect::<Vec<_>>(), [&teeth.name]);
    assert_eq!(teeth.hidden, ["front"], "hidden at rest");
    let v = variant(&scene, &teeth.name, "front", &open).unwrap();
    assert_eq!(v.hidden, Some(false), "shown by the open mouth");
    assert_eq!(scene.views[0].order, ["mouth", "lip", teeth.name.as_str()]);
    assert_eq!(state.document.history_depth(), (1, 0), "one step");
    // Posed: not painted at rest, painted open, half faded halfway.
    let model = Model::build(&state.document.loaded().unwrap()).unwrap();
    let opacity = |values: &[f64]| model.pose_with(Orientation::FRONT, values).shapes[2].opacity;
    assert_eq!(opacity(&[0.0, 0.0]), 0.0);
    assert!(opacity(&[1.0, 0.0]) > 0.99, "{}", opacity(&[1.0, 0.0]));
    let half = opacity(&[0.5, 0.0]);
    assert!(half > 0.2 && half < 0.8, "{half}");
    undo_and_redo_are_exact(&mut state, &original);
    // Between keys the pen refuses to start: nothing is drawn.
    state.set_parameter_value("mouth_open", 0.5);
    click(&mut state, 0.0, 0.0);
    assert!(state.pen.nodes().is_empty());
    assert_eq!(
        state.message,
        "put mouth_open on a key value to edit its variant"
    );
    // At rest the pen draws a plain shape, as ever.
    state.set_edit_target(None);
    for (x, y) in [(2.0, 2.0), (3.0, 2.0), (3.0, 3.0), (2.0, 2.0)] {
        click(&mut state, x, y);
    }
    let plain = state.document.scene().shapes.last().unwrap().clone();
    assert!(
        plain.hidden.is_empty() && plain.variants.is_empty(),
        "{plain:?}"
    );
}

#[test]
fn a_combination_is_chosen_and_the_move_tool_edits_it_from_what_it_shows() {
    let mut state = face();
    let original = state.document.scene().clone();
    let both = at(&[("mouth_open", 1.0), ("smile", 1.0)]);
    let choices = target_choices(&original);
    assert!(choices.contains(&both), "{choices:?}");
    state.set_edit_target(Some(&both));
    assert_eq!(
        state.edit_target().describe("front").as_deref(),
        Some("editing variant front @ mouth_open=1, smile=1")
    );
    state.tool = Tool::Move;
    state.selection = ["mouth".to_string()].into();
    // Open and wide: the corner (1, -1) of the open mouth moved 0.5 right.
    drag(&mut state, (1.5, -1.0), (1.5, -1.4));
    let scene = state.document.scene().clone();
    let v = variant(&scene, "mouth", "front", &both).expect(&state.message);
    let drawn = ContourPath::parse_svg(&v.contour, true).unwrap();
    assert_eq!(
        grip_position(&drawn, Grip::Anchor(1)),
        Some(DVec2::new(1.5, -1.4))
    );
    let corner = grip_position(&drawn, Grip::Anchor(0)).unwrap();
    assert!(
        (corner - DVec2::new(-1.5, -1.0)).length() < 1e-9,
        "{corner:?}"
    );
    assert_eq!(
        scene.shapes[0].variants[..2],
        original.shapes[0].variants[..]
    );
    assert_eq!(scene.shapes[0].contours, original.shapes[0].contours);
    // The model draws the combination there, and each parameter alone as before.
    let model = Model::build(&state.document.loaded().unwrap()).unwrap();
    let low = |values: &[f64]| {
        let pose = model.pose_with(Orientation::FRONT, values);
        pose.shapes[0]
            .points
            .iter()
            .map(|p| p.y)
            .fold(f64::MAX, f64::min)
    };
    assert!(
        (low(&[1.0, 1.0]) + 1.4).abs() < 0.05,
        "{}",
        low(&[1.0, 1.0])
    );
    assert!(
        (low(&[1.0, 0.0]) + 1.0).abs() < 0.05,
        "{}",
        low(&[1.0, 0.0])
    );
    assert_eq!(state.document.history_depth(), (1, 0));
    undo_and_redo_are_exact(&mut state, &original);
}

#[test]
fn hide_show_and_raise_at_a_variant_edit_the_variant_and_its_order_only() {
    let mut state = face();
    let original = state.document.scene().clone();
    let open = at(&[("mouth_open", 1.0)]);
    state.set_edit_target(Some(&open));
    let lip = vec!["lip".to_string()];
    assert!(state.shown_at_target("front", "lip"));
    assert!(
        state.hide_at_target("front", &lip, true),
        "{}",
        state.message
    );
    assert!(!state.shown_at_target("front", "lip"));
    let hidden = state.document.scene().clone();
    assert_eq!(
        variant(&hidden, "lip", "front", &open).unwrap().hidden,
        Some(true)
    );
    assert!(hidden.shapes[1].hidden.is_empty(), "shown at rest still");
    undo_and_redo_are_exact(&mut state, &original);
    assert!(state.hide_at_target("front", &lip, false));
    assert_eq!(
        *state.document.scene(),
        original,
        "shown again: the variant goes"
    );
    // Raise the mouth over the lip when it opens; the rest order is left.
    assert!(
        state.restack_at_target("front", "mouth", 1),
        "{}",
        state.message
    );
    let raised = state.document.scene().clone();
    assert_eq!(raised.views[0].order, ["mouth", "lip"]);
    assert_eq!(raised.views[0].variant_orders.len(), 1);
    assert_eq!(raised.views[0].variant_orders[0].order, ["lip", "mouth"]);
    let model = Model::build(&state.document.loaded().unwrap()).unwrap();
    let order = |values: &[f64]| model.pose_with(Orientation::FRONT, values).draw_order;
    assert_eq!(order(&[0.0, 0.0]), [0, 1], "the rest's order at rest");
    assert_eq!(order(&[1.0, 0.0]), [1, 0], "the variant's at the variant");
    perform(&mut state, Action::Undo);
    assert_eq!(*state.document.scene(), original);
    perform(&mut state, Action::Redo);
    assert!(state.restack_at_target("front", "mouth", -1));
    assert_eq!(
        *state.document.scene(),
        original,
        "back as the view's order: it goes"
    );
    // At rest raise edits the view's order.
    state.set_edit_target(None);
    assert!(state.restack_at_target("front", "mouth", 1));
    assert_eq!(state.document.scene().views[0].order, ["lip", "mouth"]);
    assert!(state.document.scene().views[0].variant_orders.is_empty());
    // Between keys both refuse with a message; unknown names are messages.
    state.set_parameter_value("smile", 0.5);
    let before = state.document.scene().clone();
    assert!(!state.restack_at_target("front", "mouth", 1));
    assert!(!state.hide_at_target("front", &lip, true));
    assert_eq!(
        state.message,
        "put smile on a key value to edit its variant"
    );
    state.set_edit_target(Some(&open));
    assert!(!state.hide_at_target("front", &["nose".to_string()], true));
    assert!(
        state.message.contains("there is no shape called `nose`"),
        "{}",
        state.message
    );
    assert_eq!(*state.document.scene(), before);
}
