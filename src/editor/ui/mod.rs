//! The editor's egui interface, drawn every frame, one file per part of the
//! window: the [`menu`] bar, the [`tool_bar`] and the [`status`] bar; the
//! side panel's [`key_views`], [`shapes`], [`part_turns`], [`parameters`],
//! [`rules`], [`material`] and [`light`] sections; the pitch–yaw [`map`]
//! and the [`timeline`] below; the [`viewport`] with its overlays and the
//! turn tool's [`turn_handle`]; the [`dialogs`]. Keys go through the one
//! key table of [`keys`]. The scene edits themselves are the functions of
//! [`super::commands`]; this module only shows and asks.

pub mod dialogs;
pub mod key_views;
pub mod keys;
pub mod light;
pub mod map;
pub mod material;
pub mod menu;
pub mod parameters;
pub mod part_turns;
pub mod rules;
pub mod shapes;
pub mod status;
pub mod style;
pub mod timeline;
pub mod tool_bar;
pub mod turn_handle;
pub mod viewport;
pub mod widgets;

use super::actions::perform;
use super::state::{EditorState, Tool, camera_framing};
use crate::math::orientation::Orientation;
use crate::math::orientation_space::BoundingSphere;
use crate::math::{DVec2, DVec3};
use crate::model::{DrawOrder, ModelBounds, ModelOrientation, ModelRoll, ModelSpace};
use crate::model::{Shape, ShapePose};
use crate::timeline::Playback;
use crate::view::{ModelCamera, ModelFraming, SceneTime};
use bevy::prelude::*;
use bevy::window::PrimaryWindow;
use bevy_egui::{EguiContexts, egui};

/// The whole interface, once per frame.
pub fn editor_ui(
    mut contexts: EguiContexts,
    mut state: ResMut<EditorState>,
    mut orientations: Query<&mut ModelOrientation>,
    mut rolls: Query<&mut ModelRoll>,
    framings: Query<&ModelFraming>,
    spaces: Query<&ModelSpace>,
    mut cameras: Query<&mut ModelCamera>,
    windows: Query<&Window, With<PrimaryWindow>>,
    mut playback_resource: ResMut<Playback>,
    mut time_resource: ResMut<SceneTime>,
    bounds: Query<&ModelBounds>,
    (orders, poses): (Query<&DrawOrder>, Query<(&Shape, &ShapePose)>),
) -> Result {
    let ctx = contexts.ctx_mut()?.clone();
    let state = &mut *state;
    let ppp = f64::from(windows.single().map_or(1.0, |w| w.scale_factor()));
    let current = state
        .shown
        .root
        .and_then(|r| orientations.get(r).ok())
        .map_or(Orientation::FRONT, |o| o.0);
    let roll = state
        .shown
        .root
        .and_then(|r| rolls.get(r).ok())
        .map_or(0.0, |r| r.0.to_degrees());

    // Copies, written back only when they change (a write marks them changed).
    let mut playback = *playback_resource;
    let mut time = *time_resource;
    for action in keys::pressed_actions(&ctx) {
        if action.is_timeline() {
            timeline::timeline_action(action, state, &mut playback, &mut time, current, roll);
        } else {
            perform(state, action);
        }
    }
    hold_the_view(state, &bounds, &mut cameras);

    let mut root = egui::Ui::new(
        ctx.clone(),
        "editor".into(),
        egui::UiBuilder::new()
            .layer_id(egui::LayerId::background())
            .max_rect(ctx.viewport_rect()),
    );
    egui::Panel::top("menu").show(&mut root, |ui| menu::menu_bar(ui, state));
    egui::Panel::bottom("status").show(&mut root, |ui| status::status_bar(ui, state, current));
    egui::Panel::bottom("timeline").show(&mut root, |ui| {
        timeline::timeline_panel(ui, state, &mut playback, &mut time, current, roll);
    });
    egui::Panel::bottom("map")
        .resizable(false)
        .show(&mut root, |ui| {
            let space = state.shown.root.and_then(|r| spaces.get(r).ok());
            map::map_panel(ui, state, space, current, &mut orientations);
            ui.horizontal(|ui| {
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
                    r.0 = if handle.double_clicked() { 0.0 } else { degrees.to_radians() };
                }
            });
        });
    egui::Panel::left("tools")
        .resizable(false)
        .show(&mut root, |ui| tool_bar::tool_bar(ui, state));
    egui::Panel::right("side")
        .default_size(280.0)
        .show(&mut root, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                if let Some(o) = widgets::view_cube(ui, 110.0, current) {
                    state.look(o, &mut orientations);
                }
                key_views::key_views_section(ui, state, &mut orientations);
                shapes::shapes_section(ui, state);
                part_turns::parts_section(ui, state, time.0);
                parameters::parameters_section(ui, state, time.0);
                rules::rules_section(ui, state, current);
                material::material_section(ui, state);
                style::style_section(ui, state);
                light::light_section(ui, state);
            });
        });

    // The viewport: what the panels leave.
    let rect = root.available_rect_before_wrap();
    let response = root.allocate_rect(rect, egui::Sense::click_and_drag());
    state.shown.viewport = Some((
        DVec2::new(f64::from(rect.min.x), f64::from(rect.min.y)) * ppp,
        DVec2::new(f64::from(rect.width()), f64::from(rect.height())) * ppp,
    ));
    let framing = camera_framing(state, &framings);
    let area = viewport::Viewport { rect, ppp, framing };
    viewport::viewport_input(
        &ctx,
        &response,
        &area,
        state,
        &mut orientations,
        &mut rolls,
        &mut cameras,
    );
    if let Some(framing) = framing {
        viewport::overlays(&ctx, &area, &framing, state);
        if state.tool == Tool::TurnPart {
            let o = state
                .shown
                .root
                .and_then(|r| orientations.get(r).ok())
                .map_or(current, |o| o.0);
            let view = turn_handle::turn_view(&area, &framing, o, time.0);
            let shown = turn_handle::shown_shapes(state, &orders, &poses);
            turn_handle::turn_input(&ctx, &response, &area, &framing, state, &view, &shown);
            turn_handle::turn_overlay(&ctx, &area, &framing, state, &view, &shown);
        }
    }
    dialogs::dialogs(&ctx, state);
    // A clicked button keeps egui's focus, and a focused button is pressed
    // again by Space or Enter — the timeline's and the pen's keys. Only text
    // fields keep the keyboard.
    if !ctx.text_edit_focused()
        && let Some(id) = ctx.memory(|m| m.focused())
    {
        ctx.memory_mut(|m| m.surrender_focus(id));
    }
    if time != *time_resource {
        // The timeline poses the model: the key view is left.
        state.editing_view = None;
        *time_resource = time;
    }
    if playback != *playback_resource {
        *playback_resource = playback;
    }
    Ok(())
}

/// Keeps the camera's fit still while the model is edited: the model's
/// bounds when first known (or a sphere about the origin for an empty
/// scene); [`super::actions::Action::Fit`] (F) fits the model again.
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
                radius: 0.5 * super::state::EMPTY_SCENE_EXTENT,
            }),
            (Some(sphere), false) => Some(sphere),
            (None, false) => None,
        };
        if fit.is_some() && camera.fit != fit {
            camera.fit = fit;
        }
    }
}
