//! The editor's egui shell, drawn every frame: the [`menu`] bar, the
//! [`tool_bar`] and the [`status`] bar, the [`viewport`] with its overlays,
//! the [`dialogs`]; the side panel, the map and the timeline laid out with
//! each feature's panel (see [`crate::editor`]); the shared widgets (the
//! [`orientation_map`] and the [`view_cube`]); and the one table of
//! keyboard [`shortcuts`]. The scene edits themselves are each feature's
//! commands; this module only shows and asks.

pub mod dialogs;
pub mod menu;
pub mod orientation_map;
pub mod shortcuts;
pub mod status;
pub mod tool_bar;
pub mod view_cube;
pub mod viewport;

use crate::editor::actions::perform;
use crate::editor::key_views::{map_panel, panel as key_views_panel};
use crate::editor::parameters::panel as parameters_panel;
use crate::editor::part_turns::{panel as parts_panel, turn_handle};
use crate::editor::rules::panel as rules_panel;
use crate::editor::shapes::panel as shapes_panel;
use crate::editor::state::{EditorState, Tool, camera_framing};
use crate::editor::styles::{light_panel, material_panel, style_panel};
use crate::editor::timeline::panel as timeline_panel;
use crate::math::orientation::Orientation;
use crate::math::orientation_space::BoundingSphere;
use crate::math::{DVec2, DVec3};
use crate::model::{DrawOrder, ModelBounds, ModelOrientation, ModelRoll, ModelSpace};
use crate::model::{Shape, ShapePose};
use crate::timeline::Playback;
use crate::view::{ModelCamera, ModelFraming, SceneTime};
use bevy::ecs::system::SystemParam;
use bevy::prelude::*;
use bevy::window::PrimaryWindow;
use bevy_egui::{EguiContexts, egui};

/// The shown model's components the interface reads, turns and frames.
#[derive(SystemParam)]
pub struct ShownComponents<'w, 's> {
    orientations: Query<'w, 's, &'static mut ModelOrientation>,
    rolls: Query<'w, 's, &'static mut ModelRoll>,
    framings: Query<'w, 's, &'static ModelFraming>,
    spaces: Query<'w, 's, &'static ModelSpace>,
    cameras: Query<'w, 's, &'static mut ModelCamera>,
    bounds: Query<'w, 's, &'static ModelBounds>,
    orders: Query<'w, 's, &'static DrawOrder>,
    poses: Query<'w, 's, (&'static Shape, &'static ShapePose)>,
}

/// The timeline's playback and time, which the interface plays and scrubs.
#[derive(SystemParam)]
pub struct TimelineClock<'w> {
    playback: ResMut<'w, Playback>,
    time: ResMut<'w, SceneTime>,
}

/// What every panel of one frame works on: the editor's state, copies of
/// the playback and the time (written back only when they change: a write
/// marks them changed), and the model's orientation and roll (degrees).
struct Frame<'a> {
    state: &'a mut EditorState,
    playback: Playback,
    time: SceneTime,
    current: Orientation,
    roll: f64,
}

/// The whole interface, once per frame.
pub fn editor_ui(
    mut contexts: EguiContexts,
    mut state: ResMut<EditorState>,
    mut shown: ShownComponents,
    windows: Query<&Window, With<PrimaryWindow>>,
    mut clock: TimelineClock,
) -> Result {
    let ctx = contexts.ctx_mut()?.clone();
    let ppp = f64::from(windows.single().map_or(1.0, |w| w.scale_factor()));
    let state = &mut *state;
    let mut frame = Frame {
        current: current_orientation(state, &shown),
        roll: current_roll_degrees(state, &shown),
        state,
        playback: *clock.playback,
        time: *clock.time,
    };
    run_pressed_shortcuts(&ctx, &mut frame);
    hold_the_view(frame.state, &shown.bounds, &mut shown.cameras);
    let mut root = egui::Ui::new(
        ctx.clone(),
        "editor".into(),
        egui::UiBuilder::new()
            .layer_id(egui::LayerId::background())
            .max_rect(ctx.viewport_rect()),
    );
    panels(&mut root, &mut frame, &mut shown);
    viewport_area(&ctx, &mut root, ppp, &mut frame, &mut shown);
    dialogs::dialogs(&ctx, frame.state);
    release_button_focus(&ctx);
    write_back_clock(&mut frame, &mut clock);
    Ok(())
}

/// The shown model's orientation (the front before there is a model).
fn current_orientation(state: &EditorState, shown: &ShownComponents) -> Orientation {
    state
        .shown
        .root
        .and_then(|r| shown.orientations.get(r).ok())
        .map_or(Orientation::FRONT, |o| o.0)
}

/// The camera's roll about the view axis, in degrees.
fn current_roll_degrees(state: &EditorState, shown: &ShownComponents) -> f64 {
    state
        .shown
        .root
        .and_then(|r| shown.rolls.get(r).ok())
        .map_or(0.0, |r| r.0.to_degrees())
}

/// Runs the actions of the plain keys pressed this frame: the timeline's
/// on the frame's playback and time, the others on the editor.
fn run_pressed_shortcuts(ctx: &egui::Context, frame: &mut Frame) {
    for action in shortcuts::pressed_actions(ctx) {
        if action.is_timeline() {
            timeline_panel::timeline_action(
                action,
                frame.state,
                &mut frame.playback,
                &mut frame.time,
                frame.current,
                frame.roll,
            );
        } else {
            perform(frame.state, action);
        }
    }
}

/// The panels around the viewport: menu, status, timeline, map, tools and
/// the side panel of the features' sections.
fn panels(root: &mut egui::Ui, frame: &mut Frame, shown: &mut ShownComponents) {
    let current = frame.current;
    egui::Panel::top("menu").show(root, |ui| menu::menu_bar(ui, frame.state));
    egui::Panel::bottom("status").show(root, |ui| status::status_bar(ui, frame.state, current));
    egui::Panel::bottom("timeline").show(root, |ui| {
        timeline_panel::timeline_panel(
            ui,
            frame.state,
            &mut frame.playback,
            &mut frame.time,
            current,
            frame.roll,
        );
    });
    egui::Panel::bottom("map")
        .resizable(false)
        .show(root, |ui| map_and_roll(ui, frame, shown));
    egui::Panel::left("tools")
        .resizable(false)
        .show(root, |ui| tool_bar::tool_bar(ui, frame.state));
    egui::Panel::right("side")
        .default_size(280.0)
        .show(root, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| side_panel(ui, frame, shown));
        });
}

/// The pitch–yaw map and, under it, the roll slider.
fn map_and_roll(ui: &mut egui::Ui, frame: &mut Frame, shown: &mut ShownComponents) {
    let state = &mut *frame.state;
    let space = state.shown.root.and_then(|r| shown.spaces.get(r).ok());
    map_panel::map_panel(ui, state, space, frame.current, &mut shown.orientations);
    ui.horizontal(|ui| roll_slider(ui, state, frame.roll, &mut shown.rolls));
}

/// The camera's roll as a slider in degrees; a double click puts it back
/// to none.
fn roll_slider(
    ui: &mut egui::Ui,
    state: &EditorState,
    roll: f64,
    rolls: &mut Query<&mut ModelRoll>,
) {
    let mut degrees = roll;
    let handle = ui
        .add(
            egui::Slider::new(&mut degrees, -180.0..=180.0)
                .text("Roll °")
                .fixed_decimals(0),
        )
        .on_hover_text(
            "The camera's roll about the view axis: the picture turns counter-clockwise; K keys it",
        );
    if (handle.changed() || handle.double_clicked())
        && let Some(mut r) = state.shown.root.and_then(|r| rolls.get_mut(r).ok())
    {
        r.0 = if handle.double_clicked() {
            0.0
        } else {
            degrees.to_radians()
        };
    }
}

/// The side panel: the view cube, then each feature's section.
fn side_panel(ui: &mut egui::Ui, frame: &mut Frame, shown: &mut ShownComponents) {
    let (state, time) = (&mut *frame.state, frame.time.0);
    if let Some(o) = view_cube::view_cube(ui, 110.0, frame.current) {
        state.look(o, &mut shown.orientations);
    }
    key_views_panel::key_views_section(ui, state, &mut shown.orientations);
    shapes_panel::shapes_section(ui, state);
    parts_panel::parts_section(ui, state, time);
    parameters_panel::parameters_section(ui, state, time);
    crate::editor::physics::panel::physics_section(ui, state);
    rules_panel::rules_section(ui, state, frame.current);
    material_panel::material_section(ui, state);
    style_panel::style_section(ui, state);
    light_panel::light_section(ui, state);
}

/// The viewport, what the panels leave: the pointer on it goes to the
/// camera or to the tool in use, and the overlays are drawn over it (the
/// turn tool's handle with the turn tool).
fn viewport_area(
    ctx: &egui::Context,
    root: &mut egui::Ui,
    ppp: f64,
    frame: &mut Frame,
    shown: &mut ShownComponents,
) {
    let state = &mut *frame.state;
    let rect = root.available_rect_before_wrap();
    let response = root.allocate_rect(rect, egui::Sense::click_and_drag());
    state.shown.viewport = Some((
        DVec2::new(f64::from(rect.min.x), f64::from(rect.min.y)) * ppp,
        DVec2::new(f64::from(rect.width()), f64::from(rect.height())) * ppp,
    ));
    let framing = camera_framing(state, &shown.framings);
    let area = viewport::Viewport { rect, ppp, framing };
    viewport::viewport_input(
        ctx,
        &response,
        &area,
        state,
        &mut shown.orientations,
        &mut shown.rolls,
        &mut shown.cameras,
    );
    let Some(framing) = framing else {
        return;
    };
    viewport::overlays(ctx, &area, &framing, state);
    if state.tool == Tool::TurnPart {
        // The orientation as the viewport's input left it.
        let o = state
            .shown
            .root
            .and_then(|r| shown.orientations.get(r).ok())
            .map_or(frame.current, |o| o.0);
        let view = turn_handle::turn_view(&area, &framing, o, frame.time.0);
        let parts = turn_handle::shown_shapes(state, &shown.orders, &shown.poses);
        turn_handle::turn_input(ctx, &response, &area, &framing, state, &view, &parts);
        turn_handle::turn_overlay(ctx, &area, &framing, state, &view, &parts);
    }
}

/// A clicked button keeps egui's focus, and a focused button is pressed
/// again by Space or Enter — the timeline's and the pen's keys. Only text
/// fields keep the keyboard.
fn release_button_focus(ctx: &egui::Context) {
    if !ctx.text_edit_focused()
        && let Some(id) = ctx.memory(|m| m.focused())
    {
        ctx.memory_mut(|m| m.surrender_focus(id));
    }
}

/// Writes the frame's playback and time back where they changed; a moved
/// time poses the model from the timeline, so the key view is left.
fn write_back_clock(frame: &mut Frame, clock: &mut TimelineClock) {
    if frame.time != *clock.time {
        frame.state.editing_view = None;
        *clock.time = frame.time;
    }
    if frame.playback != *clock.playback {
        *clock.playback = frame.playback;
    }
}

/// Keeps the camera's fit still while the model is edited: the model's
/// bounds when first known (or a sphere about the origin for an empty
/// scene); [`crate::editor::actions::Action::Fit`] (F) fits the model again.
fn hold_the_view(
    state: &mut EditorState,
    bounds: &Query<&ModelBounds>,
    cameras: &mut Query<&mut ModelCamera>,
) {
    let Some(mut camera) = state.shown.camera.and_then(|c| cameras.get_mut(c).ok()) else {
        return;
    };
    let model = state
        .shown
        .root
        .and_then(|r| bounds.get(r).ok())
        .map(|b| b.0);
    let refit = std::mem::take(&mut state.refit);
    if refit {
        camera.zoom = 1.0;
        camera.pan = DVec2::ZERO;
    }
    if camera.fit.is_none() || refit {
        let empty = state.document.scene().shapes.is_empty();
        let fit = match (model, empty) {
            (_, true) => Some(BoundingSphere {
                center: DVec3::ZERO,
                radius: 0.5 * crate::editor::state::EMPTY_SCENE_EXTENT,
            }),
            (Some(sphere), false) => Some(sphere),
            (None, false) => None,
        };
        if fit.is_some() && camera.fit != fit {
            camera.fit = fit;
        }
    }
}
