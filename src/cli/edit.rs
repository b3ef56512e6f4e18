//! `relief edit [SCENE]` (and plain `relief`): the editor window.

use super::error::{CliError, CliResult};
use super::window::{BUNDLED_TURTLE, display_problem};
use crate::editor::app::{EditorOptions, empty_scene, run_editor};
use crate::editor::document::Document;
use crate::render::adapter::probe_adapter;
use bevy::math::UVec2;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct EditArgs {
    /// The scene file (*.scene.ron); a new scene when left out.
    scene: Option<PathBuf>,
    /// Window size in pixels.
    #[arg(long, default_value = "1280x800", value_name = "WxH", value_parser = super::image_size::parse_size)]
    size: UVec2,
    /// Quit after this many frames (for scripted screenshots and tests).
    #[arg(long, value_name = "N", hide = true)]
    frames: Option<u32>,
}

/// A new scene's document, or the file's (a file that does not exist yet
/// is created at the first save).
fn document(path: Option<&PathBuf>) -> Result<Document, String> {
    match path {
        Some(p) if p.exists() => Document::open(p),
        Some(p) => {
            let mut doc = Document::new(empty_scene(), None);
            doc.save_as(p)?;
            Ok(doc)
        }
        None => Ok(Document::new(empty_scene(), None)),
    }
}

pub fn run(args: &EditArgs) -> CliResult {
    let document = document(args.scene.as_ref()).map_err(CliError::Input)?;
    open(document, args.size, args.frames)
}

/// Plain `relief`: the editor on the bundled turtle (not tied to a file:
/// saving asks where).
pub fn run_bundled_turtle() -> CliResult {
    match crate::scene::parse_scene(BUNDLED_TURTLE, "turtle.scene.ron (bundled)") {
        Ok(loaded) => open(Document::new(loaded.def, None), UVec2::new(1280, 800), None),
        Err(errors) => Err(errors.into()),
    }
}

fn open(document: Document, size: UVec2, frames: Option<u32>) -> CliResult {
    if let Some(message) = display_problem("edit") {
        return Err(CliError::Failed(message));
    }
    probe_adapter().map_err(|message| CliError::failed("edit", message))?;
    run_editor(document, EditorOptions { size, frames });
    Ok(())
}
