//! The scene being edited: its definition, where it is saved, what changed
//! since, and the undo history. Every edit is checked as a whole scene
//! (the checks of loading a file, made on the typed scene, with no text
//! round trip; an edit that only moves drawings has only those parsed
//! again); an edit that would make the scene invalid is refused with the
//! validator's message and changes nothing. Saving is atomic
//! ([`save_scene_file`]).

use crate::editor::edit_error::EditError;
use crate::editor::history::History;
use crate::scene::validate::ParsedScene;
use crate::scene::{
    LoadedScene, SceneDef, SceneErrors, load_scene_file, save_scene_file, validate_edit,
    validate_scene,
};
use std::path::{Path, PathBuf};

/// An open scene.
#[derive(Clone, Debug)]
pub struct Document {
    scene: SceneDef,
    path: Option<PathBuf>,
    saved: Option<SceneDef>,
    history: History<SceneDef>,
    revision: u64,
    /// The current scene's drawings as parsed by the checks of the last
    /// edit (so that showing it, or checking the next edit, does not parse
    /// them again); `None` after undo, redo or a new document.
    validated: Option<ParsedScene>,
}

impl Document {
    /// A document for `scene`, never saved (or saved at `path`, as it is there).
    pub fn new(scene: SceneDef, path: Option<PathBuf>) -> Self {
        let saved = path.as_ref().map(|_| scene.clone());
        Self {
            scene,
            path,
            saved,
            history: History::default(),
            revision: 0,
            validated: None,
        }
    }

    /// Opens the scene file at `path`.
    pub fn open(path: &Path) -> Result<Self, String> {
        let loaded = load_scene_file(path).map_err(|e| e.to_string())?;
        Ok(Self::new(loaded.def, Some(path.to_path_buf())))
    }

    /// The scene as it is now.
    pub fn scene(&self) -> &SceneDef {
        &self.scene
    }

    /// Where it is saved, if anywhere.
    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    /// Changed since it was opened or last saved (a new document always is,
    /// until saved).
    pub fn is_modified(&self) -> bool {
        self.saved.as_ref() != Some(&self.scene)
    }

    /// Goes up by one with every change (undo and redo included).
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// The twins of the scene as its last check found them (by name, by
    /// hand and by geometry), when it has been checked since the last undo.
    pub fn pairing(&self) -> Option<&crate::scene::mirror_pairs::Pairing> {
        self.validated.as_ref()?.pairing.as_ref()
    }

    /// The scene validated, with its drawings parsed, for the model systems
    /// (kept from the edit that made it, checked again only after undo or
    /// redo).
    pub fn loaded(&mut self) -> Result<LoadedScene, EditError> {
        let file = self.file_name();
        if let Some(parsed) = &self.validated {
            return Ok(LoadedScene::without_text(
                &file,
                self.scene.clone(),
                parsed.clone(),
            ));
        }
        let loaded = checked(&self.scene, &file)?;
        self.validated = Some(loaded.parsed.clone());
        Ok(loaded)
    }

    fn file_name(&self) -> String {
        self.path
            .as_ref()
            .map_or_else(|| "untitled".to_string(), |p| p.display().to_string())
    }

    /// Applies `edit` as one undo step; refused (document unchanged) when the
    /// edit fails or leaves the scene invalid.
    pub fn apply(
        &mut self,
        edit: impl FnOnce(&mut SceneDef) -> Result<(), EditError>,
    ) -> Result<(), EditError> {
        let mut next = self.scene.clone();
        edit(&mut next)?;
        let unchanged = next == self.scene;
        if unchanged && self.validated.is_some() {
            return Ok(());
        }
        let file = self.file_name();
        match &mut self.validated {
            Some(parsed) => validate_edit(&self.scene, parsed, &next, &file).map_err(invalid)?,
            None => self.validated = Some(checked(&next, &file)?.parsed),
        }
        if !unchanged {
            let before = std::mem::replace(&mut self.scene, next);
            if self.history.in_gesture() {
                // Part of a gesture: its one step is recorded when it ends.
            } else {
                self.history.record(before);
            }
            self.revision += 1;
        }
        Ok(())
    }

    /// Whether a gesture is under way (a drag's edits, one step at its end).
    pub fn in_gesture(&self) -> bool {
        self.history.in_gesture()
    }

    /// Starts a gesture: the edits until [`Self::end_gesture`] are one step.
    pub fn begin_gesture(&mut self) {
        self.history.begin_gesture(&self.scene);
    }

    /// Ends the gesture (one undo step if anything changed).
    pub fn end_gesture(&mut self) {
        self.history.end_gesture(&self.scene);
    }

    /// Aborts the gesture: the scene goes back to where it began, no step
    /// is recorded; `false` when no gesture was under way.
    pub fn abort_gesture(&mut self) -> bool {
        let before = self.scene.clone();
        let done = self.history.abort_gesture(&mut self.scene);
        if done && self.scene != before {
            self.revision += 1;
            self.validated = None;
        }
        done
    }

    /// Undoes the last step; `false` when there is none.
    pub fn undo(&mut self) -> bool {
        let done = self.history.undo(&mut self.scene);
        if done {
            self.revision += 1;
            self.validated = None;
        }
        done
    }

    /// Redoes the last undone step; `false` when there is none.
    pub fn redo(&mut self) -> bool {
        let done = self.history.redo(&mut self.scene);
        if done {
            self.revision += 1;
            self.validated = None;
        }
        done
    }

    /// Steps that can be undone and redone.
    pub fn history_depth(&self) -> (usize, usize) {
        self.history.depth()
    }

    /// Saves where it was opened or last saved.
    pub fn save(&mut self) -> Result<(), String> {
        let path = self
            .path
            .clone()
            .ok_or_else(|| "the scene has no file yet: save it as a new file".to_string())?;
        self.save_as(&path)
    }

    /// Saves to `path` (atomically) and keeps that as its file.
    pub fn save_as(&mut self, path: &Path) -> Result<(), String> {
        save_scene_file(path, &self.scene)
            .map_err(|e| format!("{}: cannot save: {e}", path.display()))?;
        self.path = Some(path.to_path_buf());
        self.saved = Some(self.scene.clone());
        Ok(())
    }
}

/// `scene` validated as if read from a file called `file` (its messages
/// name the value at fault by its path in the scene, not by a line).
pub fn checked(scene: &SceneDef, file: &str) -> Result<LoadedScene, EditError> {
    validate_scene(scene.clone(), file).map_err(invalid)
}

/// The validator's messages as the refusal of an edit.
fn invalid(errors: SceneErrors) -> EditError {
    EditError::Invalid(errors.to_string())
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
