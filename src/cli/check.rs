//! `relief check SCENE`.

use crate::model::Model;
use crate::scene::load_scene_file;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The scene file (*.scene.ron).
    scene: PathBuf,
}

pub fn run(args: &CheckArgs) -> ExitCode {
    let loaded = match load_scene_file(&args.scene) {
        Ok(loaded) => loaded,
        Err(errors) => return super::report_scene_errors(&errors),
    };
    let model = match Model::build(&loaded) {
        Ok(model) => model,
        Err(errors) => return super::report_scene_errors(&errors),
    };
    let def = &loaded.def;
    let counts: Vec<usize> = loaded.parsed.shapes.iter().map(|s| s.samples).collect();
    let samples = match (counts.iter().min(), counts.iter().max()) {
        (Some(lo), Some(hi)) if lo == hi => format!("{lo} samples per contour"),
        (Some(lo), Some(hi)) => format!("{lo}–{hi} samples per contour"),
        _ => format!("{} samples per contour", def.samples),
    };
    let contours: usize = loaded
        .parsed
        .shapes
        .iter()
        .map(|s| s.contours.iter().flatten().count())
        .sum();
    let nodes = model.space.nodes().iter().filter(|n| !n.seam_copy).count();
    say!(
        "{}: ok: {} views, {} shapes, {samples} ({contours} contours, {} materials, {nodes} orientation nodes with derived views)",
        args.scene.display(),
        def.views.len(),
        def.shapes.len(),
        def.materials.len(),
    );
    ExitCode::SUCCESS
}
