//! The editor's state outside the document: the tools, the selection, the
//! edited key view, the open dialog, the timeline panel's keyframe, the camera. The
//! window's systems ([`crate::editor::app`]) and panels ([`crate::editor::ui`])
//! read and change it; it knows none of them. The tools are fed through it
//! ([`crate::editor::tools`]), the shortcut table's actions run on it
//! ([`crate::editor::actions`]).

use crate::editor::document::Document;
pub use crate::editor::document::empty_scene;
use crate::editor::edit_error::EditError;
use crate::editor::files::{recent_files, recovery, remember_recent, remove_autosave};
use crate::editor::part_turns::state::PartsState;
use crate::editor::shapes::move_tool::MoveTool;
use crate::editor::shapes::pen::PenTool;
use crate::editor::shapes::select::SelectTool;
use crate::editor::timeline::keyframes::Track;
use crate::math::DVec2;
use crate::math::orientation::Orientation;
use crate::model::ModelOrientation;
use crate::scene::SceneDef;
use crate::scene::format::ConstraintKind;
use crate::view::ModelFraming;
use bevy::camera::RenderTarget;
use bevy::prelude::*;
use std::collections::{BTreeMap, BTreeSet};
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
    /// Turn the selected part, or drag its pivot (T); see
    /// [`crate::editor::part_turns::turn_tool`].
    TurnPart,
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

/// The model the editor shows: its entities, the document revision and
/// scene it shows, and the viewport it is drawn in.
#[derive(Default)]
pub struct ShownModel {
    /// The scene root.
    pub root: Option<Entity>,
    /// The camera showing the model.
    pub camera: Option<Entity>,
    /// The document revision the model shows.
    pub revision: Option<u64>,
    /// The scene the model shows (to tell an in-place update from a respawn).
    pub scene: Option<SceneDef>,
    /// The viewport's rectangle in physical pixels (origin top-left).
    pub viewport: Option<(DVec2, DVec2)>,
    /// Where the camera draws: the window, unless set (tests draw into an image).
    pub target: Option<RenderTarget>,
    /// The drawings of a view (at a variant, if any) sampled for picking,
    /// at a document revision.
    pub picks: Option<Picks>,
}

/// The drawings of a view sampled for picking: the document revision, the
/// view, the variant edited (or `None`: the rest drawings), the drawings.
pub type Picks = (
    u64,
    String,
    Option<crate::scene::ordered_map::OrderedMap<f64>>,
    Vec<crate::editor::shapes::select::PickShape>,
);

/// Everything the editor holds.
#[derive(Resource)]
pub struct EditorState {
    /// The scene being edited.
    pub document: Document,
    /// The tool in the viewport.
    pub tool: Tool,
    /// The pen's drawing under way.
    pub pen: PenTool,
    /// The selected shapes, by name.
    pub selection: BTreeSet<String>,
    /// The select tool's box.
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
    /// The model on screen: its entities, what it shows, where.
    pub shown: ShownModel,
    /// When the scene was last autosaved (or found unmodified).
    pub autosaved: Instant,
    /// Frames per second, smoothed.
    pub fps: f64,
    /// Close the window at the next frame.
    pub quit: bool,
    /// The timeline key selected in the timeline panel.
    pub timeline_keyframe: Option<SelectedKeyframe>,
    /// The timeline key being dragged.
    pub dragging_keyframe: Option<SelectedKeyframe>,
    /// The Key button keys the light too.
    pub key_light: bool,
    /// Fit the camera to the model again (a new document).
    pub refit: bool,
    /// The material library (built-in and saved presets); `None`: read it again.
    pub library: Option<Vec<crate::scene::format::MaterialDef>>,
    /// The rule whose region the pitch–yaw map shows and edits.
    pub rule: Option<crate::editor::rules::commands::RuleRef>,
    /// The expression parameters' values the model stands at, by name (a
    /// view state, as the orientation is: no undo); one not here stands at
    /// its rest. See [`crate::editor::parameters::editing`].
    pub parameter_values: BTreeMap<String, f64>,
    /// The Parameters panel's last refusal.
    pub parameter_error: Option<String>,
    /// The parameter whose row the refusal is shown by (`None`: the Add row).
    pub parameter_error_row: Option<String>,
    /// The selected part, its poses and the turn tool (see
    /// [`crate::editor::part_turns::editing`]).
    pub parts: PartsState,
}

impl EditorState {
    /// A fresh editor on `document`.
    pub fn new(document: Document) -> Self {
        Self {
            document,
            tool: Tool::Select,
            pen: PenTool::default(),
            selection: BTreeSet::new(),
            select: SelectTool::default(),
            mover: MoveTool::default(),
            editing_view: None,
            material: None,
            dialog: None,
            message: String::new(),
            show_triangulation: false,
            recent: recent_files(),
            shown: ShownModel::default(),
            autosaved: Instant::now(),
            fps: 0.0,
            quit: false,
            timeline_keyframe: None,
            dragging_keyframe: None,
            key_light: false,
            refit: false,
            library: None,
            rule: None,
            parameter_values: BTreeMap::new(),
            parameter_error: None,
            parameter_error_row: None,
            parts: PartsState::default(),
        }
    }

    /// Replaces the document (after New, Open or a recovery), keeping nothing
    /// of the old one.
    pub fn replace_document(&mut self, document: Document) {
        self.document = document;
        self.editing_view = None;
        self.selection.clear();
        self.select = SelectTool::default();
        self.pen = PenTool::default();
        self.mover = MoveTool::default();
        self.material = None;
        self.shown.revision = None;
        self.shown.scene = None;
        self.timeline_keyframe = None;
        self.dragging_keyframe = None;
        self.shown.picks = None;
        self.rule = None;
        self.parameter_values.clear();
        self.parameter_error = None;
        self.parameter_error_row = None;
        self.parts = PartsState::default();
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

    /// Applies an edit, reporting a refusal in the status bar; whether it was done.
    pub fn edit(
        &mut self,
        what: &str,
        edit: impl FnOnce(&mut SceneDef) -> Result<(), EditError>,
    ) -> bool {
        match self.document.apply(edit) {
            Ok(()) => {
                self.message = what.to_string();
                true
            }
            Err(e) => {
                self.message = format!("{what}: {e}");
                false
            }
        }
    }

    /// Turns the model to `o` and stops editing any key view.
    pub fn look(&mut self, o: Orientation, orientations: &mut Query<&mut ModelOrientation>) {
        self.editing_view = None;
        self.pen = PenTool::default();
        if let Some(mut current) = self.shown.root.and_then(|r| orientations.get_mut(r).ok()) {
            current.0 = o.normalized();
        }
    }
}

/// The key selected in the panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SelectedKeyframe {
    /// Its track.
    pub track: Track,
    /// Its index in the track.
    pub index: usize,
}

/// Model units across the viewport of a scene with nothing drawn yet.
pub const EMPTY_SCENE_EXTENT: f64 = 2.5;

/// The framing of the editor's camera (for the viewport's pixel ↔ model mapping).
pub fn camera_framing(
    state: &EditorState,
    framings: &Query<&ModelFraming>,
) -> Option<crate::math::framing::Framing> {
    state
        .shown
        .camera
        .and_then(|c| framings.get(c).ok())
        .map(|f| f.0)
}
