//! `relief edit [SCENE]`: the editor window. egui panels around a viewport
//! that shows the shaded model; the panels and the viewport turn user input
//! into the document edits and tool events of the rest of `editor/`.
//!
//! The document is the truth: whenever its revision changes, the scene
//! asset is replaced by it, and the model systems respawn and rebuild the
//! model (keeping the orientation). Autosave writes a copy of a modified
//! scene every [`AUTOSAVE_SECONDS`]; a copy newer than the file is offered
//! at the next open.

use super::document::Document;
use super::files::{
    AUTOSAVE_SECONDS, recent_files, recovery, remember_recent, remove_autosave, write_autosave,
};
use super::live_update::{RootParts, updatable_in_place, update_in_place};
use super::move_tool::MoveTool;
use super::pen::PenTool;
use super::select::SelectTool;
use super::timeline_panel::SelectedKey;
use crate::math::DVec2;
use crate::math::orientation::Orientation;
use crate::model::{ModelOrientation, ShadingMaterial, Shape, ShapeContour};
use crate::render::headless::LOG_FILTER;
use crate::render::{ShapeRenderPlugin, antialiasing};
use crate::scene::format::ConstraintKind;
use crate::scene::{ReliefScene, SceneAsset, SceneDef};
use crate::view::{ModelCamera, ModelFraming};
use bevy::camera::visibility::RenderLayers;
use bevy::camera::{CameraOutputMode, RenderTarget, Viewport};
use bevy::log::LogPlugin;
use bevy::prelude::*;
use bevy::window::{PrimaryWindow, WindowCloseRequested, WindowResolution};
use bevy_egui::input::egui_wants_any_keyboard_input;
use bevy_egui::{EguiGlobalSettings, EguiPlugin, EguiPrimaryContextPass, PrimaryEguiContext};
use std::path::PathBuf;
use std::time::Instant;

/// The editing tools.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    /// Click, Shift-click, box select (V).
    Select,
    /// Drag shapes, anchors and handles (M).
    Move,
    /// Draw open and closed splines (P).
    Pen,
    /// Draw a shading-constraint curve inside the selected shape (C).
    Constraint(ConstraintKind),
}

/// A question the editor is asking.
#[derive(Clone, Debug, PartialEq)]
pub enum Dialog {
    /// Open a scene: the path typed so far.
    Open(String),
    /// Save as: the path typed so far.
    SaveAs(String),
    /// Unsaved changes would be lost by `then`.
    Discard(Then),
    /// An autosaved copy newer than the file exists.
    Recover(Box<SceneDef>),
    /// Save the selected material as a preset: its file name so far.
    SavePreset(String),
}

/// What to do once unsaved changes may be discarded.
#[derive(Clone, Debug, PartialEq)]
pub enum Then {
    /// Start an empty scene.
    New,
    /// Open this file.
    Open(PathBuf),
    /// Close the window.
    Quit,
}

/// Everything the editor holds.
#[derive(Resource)]
pub struct EditorState {
    /// The scene being edited.
    pub document: Document,
    /// The tool in the viewport.
    pub tool: Tool,
    /// The pen's drawing under way.
    pub pen: PenTool,
    /// The selection (and box select).
    pub select: SelectTool,
    /// The move tool's drag.
    pub mover: MoveTool,
    /// The key view being drawn in, if any (the model stands at it).
    pub editing_view: Option<String>,
    /// The selected material (the material window edits it).
    pub material: Option<String>,
    /// A question being asked.
    pub dialog: Option<Dialog>,
    /// The last message for the status bar (errors too).
    pub message: String,
    /// Show the triangulation on the pitch–yaw map.
    pub show_triangulation: bool,
    /// Recently opened files.
    pub recent: Vec<PathBuf>,
    /// The scene root and the camera.
    pub root: Option<Entity>,
    /// The camera showing the model.
    pub camera: Option<Entity>,
    /// The document revision the model shows.
    pub shown_revision: Option<u64>,
    /// The scene the model shows (to tell an in-place update from a respawn).
    pub shown_scene: Option<SceneDef>,
    /// When the scene was last autosaved (or found unmodified).
    pub autosaved: Instant,
    /// Frames per second, smoothed.
    pub fps: f64,
    /// The viewport's rectangle in physical pixels (origin top-left).
    pub viewport: Option<(DVec2, DVec2)>,
    /// Close the window at the next frame.
    pub quit: bool,
    /// Where the camera draws: the window, unless set (tests draw into an image).
    pub target: Option<RenderTarget>,
    /// The timeline key selected in the timeline panel.
    pub timeline_key: Option<SelectedKey>,
    /// The timeline key being dragged.
    pub dragging_key: Option<SelectedKey>,
    /// The Key button keys the light too.
    pub key_light: bool,
    /// Fit the camera to the model again (a new document).
    pub refit: bool,
    /// The drawings of a view sampled for picking, at a document revision.
    pub picks: Option<(u64, String, Vec<super::select::PickShape>)>,
    /// The material library (built-in and saved presets); `None`: read it again.
    pub library: Option<Vec<crate::scene::format::MaterialDef>>,
}

impl EditorState {
    /// A fresh editor on `document`.
    pub fn new(document: Document) -> Self {
        Self {
            document,
            tool: Tool::Select,
            pen: PenTool::default(),
            select: SelectTool::default(),
            mover: MoveTool::default(),
            editing_view: None,
            material: None,
            dialog: None,
            message: String::new(),
            show_triangulation: false,
            recent: recent_files(),
            root: None,
            camera: None,
            shown_revision: None,
            shown_scene: None,
            autosaved: Instant::now(),
            fps: 0.0,
            viewport: None,
            quit: false,
            target: None,
            timeline_key: None,
            dragging_key: None,
            key_light: false,
            refit: false,
            library: None,
            picks: None,
        }
    }

    /// Replaces the document (after New, Open or a recovery), keeping nothing of the old one.
    pub fn replace_document(&mut self, document: Document) {
        self.document = document;
        self.editing_view = None;
        self.select.selection.clear();
        self.pen = PenTool::default();
        self.mover = MoveTool::default();
        self.material = None;
        self.shown_revision = None;
        self.shown_scene = None;
        self.timeline_key = None;
        self.dragging_key = None;
        self.picks = None;
        self.refit = true;
    }

    /// Opens `path`, offering its autosaved copy when there is a newer one.
    pub fn open(&mut self, path: PathBuf) {
        match Document::open(&path) {
            Ok(doc) => {
                let _ = remember_recent(&path);
                self.recent = recent_files();
                self.message = format!("opened {}", path.display());
                self.replace_document(doc);
                if let Some(copy) = recovery(Some(&path)) {
                    self.dialog = Some(Dialog::Recover(Box::new(copy)));
                }
            }
            Err(e) => self.message = e,
        }
    }

    /// Saves (asking for a file when it has none).
    pub fn save(&mut self) {
        match self.document.path().map(PathBuf::from) {
            Some(path) => self.save_to(path),
            None => self.dialog = Some(Dialog::SaveAs("untitled.scene.ron".into())),
        }
    }

    /// Saves to `path`.
    pub fn save_to(&mut self, path: PathBuf) {
        let before = self.document.path().map(PathBuf::from);
        match self.document.save_as(&path) {
            Ok(()) => {
                remove_autosave(before.as_deref());
                remove_autosave(Some(&path));
                let _ = remember_recent(&path);
                self.recent = recent_files();
                self.message = format!("saved {}", path.display());
            }
            Err(e) => self.message = e,
        }
    }

    /// Runs `then`, first asking when unsaved changes would be lost.
    pub fn after_asking(&mut self, then: Then) {
        if self.document.is_modified() {
            self.dialog = Some(Dialog::Discard(then));
        } else {
            self.run(then);
        }
    }

    /// Runs `then` now.
    pub fn run(&mut self, then: Then) {
        match then {
            Then::New => {
                self.replace_document(Document::new(empty_scene(), None));
                self.message = "new scene".into();
            }
            Then::Open(path) => self.open(path),
            Then::Quit => {
                remove_autosave(self.document.path());
                self.quit = true;
            }
        }
    }

    /// Applies an edit, reporting a refusal in the status bar.
    pub fn edit(&mut self, what: &str, edit: impl FnOnce(&mut SceneDef) -> Result<(), String>) {
        match self.document.apply(edit) {
            Ok(()) => self.message = what.to_string(),
            Err(e) => self.message = format!("{what}: {e}"),
        }
    }

    /// Turns the model to `o` and stops editing any key view.
    pub fn look(&mut self, o: Orientation, orientations: &mut Query<&mut ModelOrientation>) {
        self.editing_view = None;
        self.pen = PenTool::default();
        if let Some(mut current) = self.root.and_then(|r| orientations.get_mut(r).ok()) {
            current.0 = o.normalized();
        }
    }
}

/// A scene with one front view, one material and nothing drawn yet.
pub fn empty_scene() -> SceneDef {
    let text = r##"(
    version: 1,
    views: [(name: "front", pitch: 0.0, yaw: 0.0)],
    materials: [(name: "clay", base_color: "#c8845a", effect: Phong())],
)"##;
    crate::scene::parse_scene(text, "new scene")
        .map(|l| l.def)
        .unwrap_or_else(|e| panic!("the built-in empty scene is valid: {e}"))
}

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
                    super::panels::command_shortcuts.run_if(not(egui_wants_any_keyboard_input)),
                ),
            )
            .add_systems(EguiPrimaryContextPass, super::panels::editor_ui);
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
            .set(LogPlugin {
                filter: LOG_FILTER.to_string(),
                ..default()
            }),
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
            state.message = e;
            match crate::editor::document::checked(&empty_scene(), "new scene") {
                Ok(s) => s,
                Err(_) => return,
            }
        }
    };
    state.shown_revision = Some(state.document.revision());
    state.shown_scene = Some(scene.def.clone());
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
            Camera {
                order: 1,
                output_mode: CameraOutputMode::Write {
                    blend_state: Some(wgpu::BlendState::ALPHA_BLENDING),
                    clear_color: ClearColorConfig::None,
                },
                clear_color: ClearColorConfig::Custom(Color::NONE),
                ..default()
            },
        ))
        .id();
    if let Some(target) = state.target.clone() {
        commands.entity(camera).insert(target.clone());
        commands.entity(ui_camera).insert(target);
    }
    state.root = Some(root);
    state.camera = Some(camera);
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
) {
    let revision = state.document.revision();
    let path = state
        .document
        .path()
        .map_or("untitled".to_string(), |p| p.display().to_string());
    if let Ok(mut window) = windows.single_mut() {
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
    if state.shown_revision == Some(revision) {
        return;
    }
    let Some(handle) = state
        .root
        .and_then(|r| roots.get(r).ok())
        .map(|s| s.0.clone())
    else {
        return;
    };
    match state.document.loaded() {
        Ok(scene) => {
            let in_place = state
                .shown_scene
                .as_ref()
                .is_some_and(|shown| updatable_in_place(shown, &scene.def));
            let root = state.root;
            state.shown_scene = Some(scene.def.clone());
            match (in_place, root) {
                (true, Some(root)) => update_in_place(
                    &scene,
                    root,
                    &mut parts,
                    &shapes,
                    &mut contours,
                    &mut materials,
                ),
                _ => {
                    let _ = scenes.insert(&handle, SceneAsset { scene });
                }
            }
            state.shown_revision = Some(revision);
        }
        Err(e) => state.message = e,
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
    let (Some((position, size)), Some(entity)) = (state.viewport, state.camera) else {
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

/// Model units across the viewport of a scene with nothing drawn yet.
pub const EMPTY_SCENE_EXTENT: f64 = 2.5;

/// The framing of the editor's camera (for the viewport's pixel ↔ model mapping).
pub fn camera_framing(
    state: &EditorState,
    framings: &Query<&ModelFraming>,
) -> Option<crate::math::framing::Framing> {
    state.camera.and_then(|c| framings.get(c).ok()).map(|f| f.0)
}
