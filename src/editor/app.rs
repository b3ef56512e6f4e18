//! `relief edit [SCENE]`: the editor window. egui panels around a viewport
//! that shows the shaded model; the panels and the viewport turn user input
//! into the document edits and tool events of the rest of `editor/`.
//!
//! The document is the truth: whenever its revision changes, the scene
//! asset is replaced by it, and the model systems respawn and rebuild the
//! model (keeping the orientation). Autosave writes a copy of a modified
//! scene every [`AUTOSAVE_SECONDS`]; a copy newer than the file is offered
//! at the next open.

use crate::editor::document::Document;
use crate::editor::files::{AUTOSAVE_SECONDS, recovery, write_autosave};
use crate::editor::live_update::{RootParts, updatable_in_place, update_in_place};
use crate::editor::part_turns::editing::update_turns_in_place;
pub use crate::editor::state::{
    Dialog, EMPTY_SCENE_EXTENT, EditorState, Then, Tool, camera_framing, empty_scene,
};
use crate::logging::log_plugin;
use crate::model::ReliefScene;
use crate::model::{ShadingMaterial, Shape, ShapeContour};
use crate::render::{ShapeRenderPlugin, antialiasing, overlay_camera};
use crate::scene::SceneAsset;
use crate::view::ModelCamera;
use bevy::camera::Viewport;
use bevy::camera::visibility::RenderLayers;
use bevy::prelude::*;
use bevy::window::{PrimaryWindow, WindowCloseRequested, WindowResolution};
use bevy_egui::input::egui_wants_any_keyboard_input;
use bevy_egui::{EguiGlobalSettings, EguiPlugin, EguiPrimaryContextPass, PrimaryEguiContext};
use std::time::Instant;

/// The editor's systems (add to an app with Relief's and Bevy's plugins).
pub struct EditorPlugin;

impl Plugin for EditorPlugin {
    fn build(&self, app: &mut App) {
        if !app.is_plugin_added::<EguiPlugin>() {
            app.add_plugins(EguiPlugin::default());
        }
        app.insert_resource(EguiGlobalSettings {
            auto_create_primary_context: false,
            ..default()
        });
        app.add_systems(Startup, spawn_editor_scene)
            .add_systems(
                Update,
                (
                    show_document,
                    autosave,
                    close_requests,
                    count_fps,
                    set_camera_viewport,
                    crate::editor::ui::shortcuts::command_shortcuts
                        .run_if(not(egui_wants_any_keyboard_input)),
                ),
            )
            .add_systems(
                Update,
                (
                    crate::editor::parameters::editing::pose_parameters,
                    crate::editor::part_turns::editing::pose_turns.after(show_document),
                )
                    .after(crate::timeline::TimelineSystems::Apply)
                    .after(crate::model::ModelSystems::BuildSpace)
                    .before(crate::model::ModelSystems::Pose),
            )
            .add_systems(EguiPrimaryContextPass, crate::editor::ui::editor_ui);
    }
}

/// Options of the editor window.
#[derive(Clone, Debug)]
pub struct EditorOptions {
    /// Window size in logical pixels.
    pub size: UVec2,
    /// Quit after this many frames (for tests and screenshots).
    pub frames: Option<u32>,
}

/// Opens the editor window on `document`; returns when it is closed.
pub fn run_editor(document: Document, options: EditorOptions) {
    let mut app = App::new();
    app.add_plugins(
        DefaultPlugins
            .set(WindowPlugin {
                primary_window: Some(Window {
                    title: "Relief editor".into(),
                    resolution: WindowResolution::new(options.size.x, options.size.y),
                    ..default()
                }),
                close_when_requested: false,
                ..default()
            })
            .set(log_plugin()),
    )
    .add_plugins((crate::ReliefPlugin, ShapeRenderPlugin, EditorPlugin))
    .insert_resource(offer_recovery(EditorState::new(document)));
    if let Some(frames) = options.frames {
        app.insert_resource(QuitAfter(frames));
        app.add_systems(Update, quit_after);
    }
    app.run();
}

/// The state with the recovery question asked, if the document's autosave is newer.
pub fn offer_recovery(mut state: EditorState) -> EditorState {
    if let Some(copy) = recovery(state.document.path()) {
        state.dialog = Some(Dialog::Recover(Box::new(copy)));
    }
    state
}

/// Quit after this many frames.
#[derive(Resource)]
pub struct QuitAfter(pub u32);

fn quit_after(mut left: ResMut<QuitAfter>, mut exit: MessageWriter<AppExit>) {
    left.0 = left.0.saturating_sub(1);
    if left.0 == 0 {
        exit.write(AppExit::Success);
    }
}

fn spawn_editor_scene(
    mut commands: Commands,
    mut state: ResMut<EditorState>,
    mut scenes: ResMut<Assets<SceneAsset>>,
) {
    let scene = match state.document.loaded() {
        Ok(s) => s,
        Err(e) => {
            state.message = e.to_string();
            match crate::editor::document::checked(&empty_scene(), "new scene") {
                Ok(s) => s,
                Err(_) => return,
            }
        }
    };
    state.shown.revision = Some(state.document.revision());
    state.shown.scene = Some(scene.def.clone());
    let root = commands
        .spawn(ReliefScene(scenes.add(SceneAsset { scene })))
        .id();
    let camera = commands
        .spawn((
            ModelCamera::new(root),
            Camera {
                clear_color: ClearColorConfig::Custom(Color::srgb(0.93, 0.93, 0.92)),
                ..default()
            },
            antialiasing(4),
        ))
        .id();
    // egui draws with a camera of its own over the whole window, after the
    // model's camera (which only gets the viewport the panels leave).
    let ui_camera = commands
        .spawn((
            PrimaryEguiContext,
            Camera2d,
            RenderLayers::none(),
            overlay_camera(1),
        ))
        .id();
    if let Some(target) = state.shown.target.clone() {
        commands.entity(camera).insert(target.clone());
        commands.entity(ui_camera).insert(target);
    }
    state.shown.root = Some(root);
    state.shown.camera = Some(camera);
}

/// The window's title: the scene's path, marked while it has unsaved changes.
fn show_title(state: &EditorState, window: &mut Window) {
    let path = state
        .document
        .path()
        .map_or("untitled".to_string(), |p| p.display().to_string());
    let star = if state.document.is_modified() {
        "• "
    } else {
        ""
    };
    let title = format!("{star}{path} — Relief editor");
    if window.title != title {
        window.title = title;
    }
}

/// Replaces the scene asset when the document changed.
fn show_document(
    mut state: ResMut<EditorState>,
    mut scenes: ResMut<Assets<SceneAsset>>,
    roots: Query<&ReliefScene>,
    mut windows: Query<&mut Window, With<PrimaryWindow>>,
    mut parts: Query<RootParts>,
    shapes: Query<(&Shape, &Children)>,
    mut contours: Query<&mut ShapeContour>,
    mut materials: Query<&mut ShadingMaterial>,
    mut turns: Query<(
        &mut crate::model::PartTurns,
        Option<&mut crate::model::SceneTurns>,
    )>,
) {
    let revision = state.document.revision();
    if let Ok(mut window) = windows.single_mut() {
        show_title(&state, &mut window);
    }
    if state.shown.revision == Some(revision) {
        return;
    }
    let Some(handle) = state
        .shown
        .root
        .and_then(|r| roots.get(r).ok())
        .map(|s| s.0.clone())
    else {
        return;
    };
    match state.document.loaded() {
        Ok(scene) => {
            let in_place = state
                .shown
                .scene
                .as_ref()
                .is_some_and(|shown| updatable_in_place(shown, &scene.def));
            let root = state.shown.root;
            let turned = state
                .shown
                .scene
                .take()
                .filter(|shown| shown.turns != scene.def.turns);
            state.shown.scene = Some(scene.def.clone());
            match (in_place, root) {
                (true, Some(root)) => {
                    update_in_place(
                        &scene,
                        root,
                        &mut parts,
                        &shapes,
                        &mut contours,
                        &mut materials,
                    );
                    if turned.is_some()
                        && let Ok((mut turns, scene_turns)) = turns.get_mut(root)
                    {
                        update_turns_in_place(&state, &mut turns, scene_turns);
                    }
                }
                _ => {
                    let _ = scenes.insert(&handle, SceneAsset { scene });
                }
            }
            state.shown.revision = Some(revision);
        }
        Err(e) => state.message = e.to_string(),
    }
}

/// Writes the autosave copy of a modified scene every [`AUTOSAVE_SECONDS`].
fn autosave(mut state: ResMut<EditorState>) {
    if state.autosaved.elapsed().as_secs_f64() < AUTOSAVE_SECONDS {
        return;
    }
    state.autosaved = Instant::now();
    if state.document.is_modified()
        && let Err(e) = write_autosave(state.document.path(), state.document.scene())
    {
        state.message = format!("autosave failed: {e}");
    }
}

/// The window's close button asks first when there are unsaved changes.
fn close_requests(
    mut requests: MessageReader<WindowCloseRequested>,
    mut state: ResMut<EditorState>,
    mut exit: MessageWriter<AppExit>,
) {
    if requests.read().count() > 0 {
        state.after_asking(Then::Quit);
    }
    if state.quit {
        exit.write(AppExit::Success);
    }
}

fn count_fps(time: Res<Time<Real>>, mut state: ResMut<EditorState>) {
    let dt = time.delta_secs_f64();
    if dt > 0.0 {
        let fps = 1.0 / dt;
        state.fps = if state.fps == 0.0 {
            fps
        } else {
            0.9 * state.fps + 0.1 * fps
        };
    }
}

/// Gives the camera the rectangle the panels leave free.
fn set_camera_viewport(
    state: Res<EditorState>,
    mut cameras: Query<&mut Camera, With<ModelCamera>>,
) {
    let (Some((position, size)), Some(entity)) = (state.shown.viewport, state.shown.camera) else {
        return;
    };
    let Ok(mut camera) = cameras.get_mut(entity) else {
        return;
    };
    if size.x < 8.0 || size.y < 8.0 {
        return;
    }
    let viewport = Viewport {
        physical_position: UVec2::new(position.x as u32, position.y as u32),
        physical_size: UVec2::new(size.x as u32, size.y as u32),
        ..default()
    };
    let same = camera.viewport.as_ref().is_some_and(|v| {
        v.physical_position == viewport.physical_position
            && v.physical_size == viewport.physical_size
    });
    if !same {
        camera.viewport = Some(viewport);
    }
}
