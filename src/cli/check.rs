//! `relief check SCENE`.

use super::error::CliResult;
use crate::model::Model;
use crate::scene::load_scene_file;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The scene file (*.scene.ron).
    scene: PathBuf,
}

pub fn run(args: &CheckArgs) -> CliResult {
    let loaded = load_scene_file(&args.scene)?;
    let model = Model::build(&loaded)?;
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
    let (lines, warnings) = super::assumptions::assumptions(&loaded);
    for line in lines {
        say!("{line}");
    }
    for warning in warnings {
        eprintln!("warning: {warning}");
    }
    Ok(())
}
