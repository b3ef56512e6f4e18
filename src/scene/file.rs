//! Reading and writing scene files: RON parsing with positions, validation,
//! and atomic saves.

use super::diagnostic::{Diagnostic, SceneError, SceneErrors};
use super::format::SceneDef;
use super::source_map::{SourceMap, describe_path};
use super::validate::{ParsedScene, revalidate, validate};
use ron::extensions::Extensions;
use std::io::Write;
use std::path::Path;

/// A scene read from text (or validated without any: [`validate_scene`]):
/// the typed values, their parsed contours, and where each value was in the
/// text (for errors found later).
#[derive(Clone, Debug)]
pub struct LoadedScene {
    /// The file as the user named it.
    pub file: String,
    /// The typed scene.
    pub def: SceneDef,
    /// Its contours, parsed.
    pub parsed: ParsedScene,
    /// Positions of its values (none for a scene without text).
    pub source: SourceMap,
}

impl LoadedScene {
    /// A typed scene that passed [`validate_scene`] (or [`validate_edit`])
    /// as `parsed`, with no text behind it.
    pub fn without_text(file: &str, def: SceneDef, parsed: ParsedScene) -> Self {
        Self {
            file: file.to_string(),
            def,
            parsed,
            source: SourceMap::new(""),
        }
    }
}

/// Parses and validates scene text; `file` names it in messages.
pub fn parse_scene(text: &str, file: &str) -> Result<LoadedScene, SceneErrors> {
    if let Some(message) = too_large(text.len() as u64) {
        return Err(SceneErrors::single(file, message));
    }
    let options = ron::Options::default().with_default_extension(Extensions::IMPLICIT_SOME);
    let source = SourceMap::new(text);
    let def: SceneDef = options.from_str(text).map_err(|e| {
        let (line, col) = (e.span.start.line, e.span.start.col);
        let at = describe_path(&source.path_at(line, col));
        let message = if at.is_empty() {
            e.code.to_string()
        } else {
            format!("{} (at {at})", e.code)
        };
        SceneErrors(vec![SceneError {
            file: file.to_string(),
            position: Some((line, col)),
            message,
        }])
    })?;
    let parsed = validate(&def).map_err(|problems| SceneErrors::locate(file, &source, problems))?;
    Ok(LoadedScene {
        file: file.to_string(),
        def,
        parsed,
        source,
    })
}

/// Validates a scene held as typed values (one made in memory, e.g. by an
/// edit) without writing it as text and reading it back: the checks that
/// [`parse_scene`] makes after reading, with the same messages. There is no
/// text, so no line: each message names the value at fault by its path,
/// `FILE: shape "nose", view "front": … (at shapes[3].contours["front"])`.
pub fn validate_scene(def: SceneDef, file: &str) -> Result<LoadedScene, SceneErrors> {
    let parsed = validate(&def).map_err(|problems| without_text(file, problems))?;
    Ok(LoadedScene::without_text(file, def, parsed))
}

/// [`validate_scene`] for `def`, an edit of `before`, which passed as
/// `parsed`: on success `parsed` becomes `def`'s, on failure it is left as
/// it was. When the edit changed only drawings' path data, only those
/// drawings are parsed again (see [`revalidate`]); the outcome and the
/// messages are the same as [`validate_scene`]'s.
pub fn validate_edit(
    before: &SceneDef,
    parsed: &mut ParsedScene,
    def: &SceneDef,
    file: &str,
) -> Result<(), SceneErrors> {
    revalidate(before, parsed, def).map_err(|problems| without_text(file, problems))
}

/// `problems` of a scene that has no text, each named by its path.
fn without_text(file: &str, problems: Vec<Diagnostic>) -> SceneErrors {
    SceneErrors::locate(file, &SourceMap::new(""), problems)
}

/// The largest scene or SVG file Relief reads: 64 MiB. A drawn scene is
/// kilobytes to a few megabytes; a larger file is refused before it is read
/// rather than filling memory.
pub const MAX_INPUT_BYTES: u64 = 64 << 20;

/// Why a file of `len` bytes is not read, if it is too large.
pub fn too_large(len: u64) -> Option<String> {
    (len > MAX_INPUT_BYTES).then(|| {
        format!(
            "the file is {:.1} MiB, more than the {} MiB Relief reads",
            len as f64 / f64::from(1 << 20),
            MAX_INPUT_BYTES >> 20
        )
    })
}

/// Reads, parses and validates the scene file at `path`.
pub fn load_scene_file(path: &Path) -> Result<LoadedScene, SceneErrors> {
    let file = path.display().to_string();
    if let Some(message) = std::fs::metadata(path)
        .ok()
        .and_then(|m| too_large(m.len()))
    {
        return Err(SceneErrors::single(&file, message));
    }
    let bytes = std::fs::read(path)
        .map_err(|e| SceneErrors::single(&file, format!("cannot read the file: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        SceneErrors::single(
            &file,
            format!(
                "not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })?;
    parse_scene(&text, &file)
}

/// The scene as RON text, the way the saver writes it.
pub fn scene_to_ron(def: &SceneDef) -> Result<String, ron::Error> {
    let config = ron::ser::PrettyConfig::new()
        .struct_names(false)
        .indentor("    ".to_string())
        .extensions(Extensions::IMPLICIT_SOME);
    let mut text = ron::ser::to_string_pretty(def, config)?;
    text.push('\n');
    Ok(text)
}

/// Writes `def` to `path` atomically: the text goes to a temporary file in the
/// same folder, is flushed to disk, and then renamed over `path`, so a crash or
/// a full disk never leaves a half-written scene behind.
pub fn save_scene_file(path: &Path, def: &SceneDef) -> std::io::Result<()> {
    let text = scene_to_ron(def)
        .map_err(|e| std::io::Error::other(format!("cannot serialise the scene: {e}")))?;
    write_atomically(path, text.as_bytes())
}

/// Writes `bytes` to `path` through a temporary sibling and a rename.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let folder = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| std::io::Error::other("the path names no file"))?;
    let temporary = folder.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut file = std::fs::File::create(&temporary)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        std::fs::rename(&temporary, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&temporary);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = r##"(
        version: 1,
        views: [(name: "front", pitch: 0.0, yaw: 0.0)],
        materials: [(name: "m", base_color: "#808080")],
        shapes: [(name: "nose", material: "m", contours: {"front": "M0 0 L1 0 L0 1 Z"})],
    )"##;

    #[test]
    fn a_typed_scene_is_validated_as_its_text_would_be() {
        let read = parse_scene(SCENE, "t").unwrap();
        let typed = validate_scene(read.def.clone(), "t").unwrap();
        assert_eq!((typed.def, typed.parsed), (read.def, read.parsed));
    }

    #[test]
    fn a_typed_scene_s_errors_name_the_culprit_without_a_line() {
        let mut def = parse_scene(SCENE, "t").unwrap().def;
        def.shapes[0].material = "wood".into();
        let errors = validate_scene(def, "untitled").unwrap_err();
        assert_eq!(errors.0.len(), 1);
        assert_eq!(errors.0[0].position, None);
        assert_eq!(
            errors.to_string(),
            "untitled: shape \"nose\": unknown material \"wood\" (the scene's materials: m) \
             (at shapes[0].material)"
        );
    }
}
