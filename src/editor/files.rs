//! The editor's files beside the scene: the autosave copy a crash leaves
//! behind (recovered at the next open), and the list of recent files.
//!
//! A scene `DIR/NAME.scene.ron` autosaves to `DIR/.NAME.scene.ron.autosave`
//! (an untitled one to `$XDG_STATE_HOME/relief/untitled.autosave.scene.ron`);
//! saving the scene removes it. Recent files live in
//! `$XDG_CONFIG_HOME/relief/recent.ron`, the user's material presets in
//! `$XDG_CONFIG_HOME/relief/materials/` (never in the project's
//! `assets/`). Every write is atomic.

use crate::scene::file::write_atomically;
use crate::scene::format::MaterialDef;
use crate::scene::{SceneDef, parse_scene, scene_to_ron};
use std::path::{Path, PathBuf};

/// Recent files kept.
pub const RECENT_FILES: usize = 10;

/// Seconds between autosaves of a modified scene.
pub const AUTOSAVE_SECONDS: f64 = 30.0;

fn home_dir(variable: &str, fallback: &str) -> PathBuf {
    std::env::var_os(variable)
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(fallback)))
        .unwrap_or_else(std::env::temp_dir)
        .join("relief")
}

/// The folder of the user's material presets (the library shows them
/// beside the built-in ones).
pub fn preset_folder() -> PathBuf {
    home_dir("XDG_CONFIG_HOME", ".config").join("materials")
}

/// Where a preset named `name` is saved by default.
pub fn preset_path(name: &str) -> PathBuf {
    let file: String = name
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    preset_folder().join(format!("{file}.material.ron"))
}

/// Writes `material` as a preset file at `path` (its folder made if need be).
pub fn write_preset(material: &MaterialDef, path: &Path) -> Result<(), String> {
    let shown = path.display();
    if let Some(folder) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    }
    let text =
        ron::ser::to_string_pretty(material, ron::ser::PrettyConfig::new().struct_names(false))
            .map_err(|e| format!("{shown}: {e}"))?;
    write_atomically(path, format!("{text}\n").as_bytes()).map_err(|e| format!("{shown}: {e}"))
}

/// Where the autosave copy of the scene at `path` (or an untitled one) goes.
pub fn autosave_path(path: Option<&Path>) -> PathBuf {
    match path {
        Some(p) => {
            let name = p
                .file_name()
                .map_or_else(|| "scene".into(), |n| n.to_string_lossy().into_owned());
            p.with_file_name(format!(".{name}.autosave"))
        }
        None => home_dir("XDG_STATE_HOME", ".local/state").join("untitled.autosave.scene.ron"),
    }
}

/// Writes the autosave copy of `scene`.
pub fn write_autosave(path: Option<&Path>, scene: &SceneDef) -> Result<(), String> {
    let target = autosave_path(path);
    if let Some(folder) = target.parent() {
        std::fs::create_dir_all(folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    }
    let text = scene_to_ron(scene).map_err(|e| e.to_string())?;
    write_atomically(&target, text.as_bytes()).map_err(|e| format!("{}: {e}", target.display()))
}

/// Removes the autosave copy (after a save, or when the user declines it).
pub fn remove_autosave(path: Option<&Path>) {
    let _ = std::fs::remove_file(autosave_path(path));
}

/// The autosaved scene to offer when opening `path`: one that is newer than
/// the file, reads as a valid scene and differs from it.
pub fn recovery(path: Option<&Path>) -> Option<SceneDef> {
    let copy = autosave_path(path);
    let copy_time = std::fs::metadata(&copy).and_then(|m| m.modified()).ok()?;
    let text = std::fs::read_to_string(&copy).ok()?;
    let saved = parse_scene(&text, &copy.display().to_string()).ok()?.def;
    if let Some(p) = path {
        let file_time = std::fs::metadata(p).and_then(|m| m.modified()).ok();
        if file_time.is_some_and(|t| t > copy_time) {
            return None;
        }
        let current = std::fs::read_to_string(p)
            .ok()
            .and_then(|t| parse_scene(&t, "").ok())
            .map(|l| l.def);
        if current.as_ref() == Some(&saved) {
            return None;
        }
    }
    Some(saved)
}

fn recent_file() -> PathBuf {
    home_dir("XDG_CONFIG_HOME", ".config").join("recent.ron")
}

/// The recent files, most recent first.
pub fn recent_files() -> Vec<PathBuf> {
    std::fs::read_to_string(recent_file())
        .map(|t| parse_recent(&t))
        .unwrap_or_default()
}

/// The recent-files list in `text`; empty when it is not one (a damaged
/// list is forgotten, never an error).
pub fn parse_recent(text: &str) -> Vec<PathBuf> {
    let mut list: Vec<PathBuf> = ron::from_str(text).unwrap_or_default();
    list.truncate(RECENT_FILES);
    list
}

/// `list` with `path` moved to the front, without repeats, at most [`RECENT_FILES`].
pub fn with_recent(mut list: Vec<PathBuf>, path: &Path) -> Vec<PathBuf> {
    let path = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    list.retain(|p| *p != path);
    list.insert(0, path);
    list.truncate(RECENT_FILES);
    list
}

/// Puts `path` first in the recent files.
pub fn remember_recent(path: &Path) -> Result<(), String> {
    let list = with_recent(recent_files(), path);
    let file = recent_file();
    if let Some(folder) = file.parent() {
        std::fs::create_dir_all(folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    }
    let text = ron::to_string(&list).map_err(|e| e.to_string())?;
    write_atomically(&file, text.as_bytes()).map_err(|e| format!("{}: {e}", file.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn autosave_sits_beside_the_scene_and_is_offered_only_when_newer_and_different() {
        let dir = std::env::temp_dir().join(format!("relief-autosave-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("cup.scene.ron");
        assert_eq!(
            autosave_path(Some(&file)),
            dir.join(".cup.scene.ron.autosave")
        );
        let text = r##"(version: 1, views: [(name: "front", pitch: 0.0, yaw: 0.0)], materials: [(name: "m", base_color: "#ffffff")])"##;
        std::fs::write(&file, text).unwrap();
        let mut scene = parse_scene(text, "cup").unwrap().def;
        // The same scene autosaved: nothing to recover.
        write_autosave(Some(&file), &scene).unwrap();
        assert!(recovery(Some(&file)).is_none());
        // A changed scene autosaved after the file: offered.
        scene.name = "changed".into();
        write_autosave(Some(&file), &scene).unwrap();
        assert_eq!(
            recovery(Some(&file)).map(|s| s.name),
            Some("changed".to_string())
        );
        remove_autosave(Some(&file));
        assert!(recovery(Some(&file)).is_none());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_written_preset_is_read_back_by_the_library() {
        let dir = std::env::temp_dir().join(format!("relief-presets-{}", std::process::id()));
        let scene = crate::editor::document::empty_scene();
        let mut clay = scene.materials[0].clone();
        clay.name = "my clay".into();
        let path = dir.join("nested").join("my_clay.material.ron");
        write_preset(&clay, &path).unwrap();
        let (library, problems) = crate::scene::presets::library(&dir.join("nested"));
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(library.iter().find(|m| m.name == "my clay"), Some(&clay));
        let name = preset_path("a/b c")
            .file_name()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        assert_eq!(
            name, "a_b_c.material.ron",
            "no folder or space from the name"
        );
        assert!(preset_path("x").starts_with(preset_folder()));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn recent_files_put_the_latest_first_once() {
        let list = (0..12)
            .map(|k| PathBuf::from(format!("/s/{k}.scene.ron")))
            .collect();
        let list = with_recent(list, Path::new("/s/5.scene.ron"));
        assert_eq!(list[0], PathBuf::from("/s/5.scene.ron"));
        assert_eq!(list.len(), RECENT_FILES);
        assert_eq!(
            list.iter().filter(|p| p.ends_with("5.scene.ron")).count(),
            1
        );
    }
}
