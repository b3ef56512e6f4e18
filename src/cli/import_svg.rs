//! `relief import-svg --view NAME=PITCH,YAW:FILE … -o OUT.scene.ron`.

use super::error::{CliError, CliResult};
use crate::model::Model;
use crate::scene::LoadedScene;
use crate::scene::format::{DEFAULT_SAMPLES, SceneDef};
use crate::scene::svg_import::{
    GroupMode, ImportOptions, Origin, Scale, SvgVariant, SvgView, import_svg_with_variants,
};
use crate::scene::{parse_scene, save_scene_file, scene_to_ron};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ImportSvgArgs {
    /// A key view: its name, orientation in degrees and SVG file, as NAME=PITCH,YAW:FILE
    /// (e.g. front=0,0:front.svg side=0,90:side.svg top=90,0:top.svg). Repeat for each view.
    /// NAME=PITCH,YAW@PARAM=VALUE[,PARAM=VALUE…]:FILE adds that file's drawings as
    /// variants of view NAME at those parameter values (front=0,0@mouth_open=1:open.svg;
    /// a value that is not a number names a key, as mouth=A); shapes it leaves out keep
    /// their drawing, and each parameter is declared with rest 0.
    #[arg(
        long = "view",
        value_name = "NAME=PITCH,YAW[@PARAM=VALUE,…]:FILE",
        required = true
    )]
    views: Vec<String>,
    /// Samples per contour.
    #[arg(long, default_value_t = DEFAULT_SAMPLES)]
    samples: usize,
    /// Where the model's origin sits on each page.
    #[arg(long, value_enum, default_value_t = OriginArg::Bbox)]
    origin: OriginArg,
    /// Model units per SVG pixel; by default the largest drawing becomes 2 units across.
    #[arg(long, value_name = "FACTOR", allow_negative_numbers = true)]
    scale: Option<f64>,
    /// What the drawing's groups (Inkscape layers, `<g>`) become: parts that
    /// hold together (one anchor, their drawn order kept inside), or folders
    /// that only organise. A group around the whole drawing is always a folder.
    #[arg(long, value_enum, default_value_t = GroupsArg::Parts)]
    groups: GroupsArg,
    /// The model is left/right symmetric: each drawn view gains its mirror
    /// where no view is drawn, each shape shown there as its twin's mirrored
    /// drawing (twins found by name: LeftEye/RightEye, ear_l/ear_r, arm.L/arm.R).
    #[arg(long)]
    mirror: bool,
    /// The scene file to write (atomically).
    #[arg(short = 'o', long = "output", value_name = "OUT.scene.ron")]
    output: PathBuf,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum GroupsArg {
    /// Every named group is a part.
    Parts,
    /// Groups only organise.
    Folders,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum OriginArg {
    /// The centre of each view's drawing.
    Bbox,
    /// The centre of each page.
    PageCenter,
    /// Each page's own origin, its top-left corner.
    Page,
}

/// A variant's drawings with the pitch and yaw its `--view` gives.
type PlacedVariant = (SvgVariant, f64, f64);

pub fn run(args: &ImportSvgArgs) -> CliResult {
    let (views, variants) = read_views(args)?;
    check_variants_match_views(&views, &variants)?;
    let variants: Vec<SvgVariant> = variants.into_iter().map(|(v, _, _)| v).collect();
    let options = import_options(args)?;
    let imported = import_svg_with_variants(&views, &variants, &options)
        .map_err(|e| CliError::Input(e.to_string()))?;
    for warning in &imported.warnings {
        eprintln!("warning: {warning}");
    }
    let output = args.output.display().to_string();
    let loaded = checked_scene(&imported.scene, &output)?;
    let (assumed, assumption_warnings) = super::assumptions::assumptions(&loaded);
    for warning in &assumption_warnings {
        eprintln!("warning: {warning}");
    }
    if let Err(e) = save_scene_file(&args.output, &imported.scene) {
        return Err(CliError::Failed(format!(
            "{output}: cannot write the scene: {e}"
        )));
    }
    let scene = &imported.scene;
    say!(
        "{output}: imported {} views, {} shapes, {} parts, {} materials",
        scene.views.len(),
        scene.shapes.len(),
        scene.parts.len(),
        scene.materials.len()
    );
    for line in assumed {
        say!("{line}");
    }
    Ok(())
}

/// Every `--view`'s file read: the plain views, and the variants with the
/// pitch and yaw their spec gives.
fn read_views(args: &ImportSvgArgs) -> Result<(Vec<SvgView>, Vec<PlacedVariant>), CliError> {
    let mut views = Vec::with_capacity(args.views.len());
    let mut variants: Vec<PlacedVariant> = Vec::new();
    for spec in &args.views {
        let (name, pitch, yaw, at, file) = parse_view_spec(spec)
            .map_err(|message| CliError::Input(format!("relief import-svg: {message}")))?;
        let text = read_svg(&file)?;
        if at.is_empty() {
            views.push(SvgView {
                name,
                pitch,
                yaw,
                file,
                text,
            });
        } else {
            let variant = SvgVariant {
                view: name,
                at,
                file,
                text,
            };
            variants.push((variant, pitch, yaw));
        }
    }
    Ok((views, variants))
}

/// The text of the SVG file `file`, refused when too large or not UTF-8.
fn read_svg(file: &str) -> Result<String, CliError> {
    let fail = |message: String| Err(CliError::Input(message));
    let size = std::fs::metadata(file).map(|m| m.len()).unwrap_or(0);
    if let Some(message) = crate::scene::file::too_large(size) {
        return fail(format!("{file}: {message}"));
    }
    match std::fs::read(file) {
        Ok(bytes) => match String::from_utf8(bytes) {
            Ok(text) => Ok(text),
            Err(_) => fail(format!("{file}: not an SVG file: it is not UTF-8 text")),
        },
        Err(e) => fail(format!("{file}: cannot read the file: {e}")),
    }
}

/// Refuses a variant whose pitch and yaw are not those of its plain view.
fn check_variants_match_views(views: &[SvgView], variants: &[PlacedVariant]) -> CliResult {
    for (variant, pitch, yaw) in variants {
        let view = views.iter().find(|v| v.name == variant.view);
        if let Some(view) = view.filter(|v| v.pitch != *pitch || v.yaw != *yaw) {
            return Err(CliError::Input(format!(
                "relief import-svg: --view {}: view {:?} is at {},{} ({}), not {pitch},{yaw}",
                variant.label(),
                variant.view,
                view.pitch,
                view.yaw,
                view.file
            )));
        }
    }
    Ok(())
}

/// The importer's options from the command's (`--scale` checked).
fn import_options(args: &ImportSvgArgs) -> Result<ImportOptions, CliError> {
    if let Some(scale) = args.scale.filter(|s| !s.is_finite() || *s <= 0.0) {
        return Err(CliError::Input(format!(
            "relief import-svg: --scale {scale} must be a positive number"
        )));
    }
    Ok(ImportOptions {
        samples: args.samples,
        origin: match args.origin {
            OriginArg::Bbox => Origin::BoundingBox,
            OriginArg::PageCenter => Origin::PageCenter,
            OriginArg::Page => Origin::Page,
        },
        scale: args.scale.map_or(Scale::Unit, Scale::Factor),
        groups: match args.groups {
            GroupsArg::Parts => GroupMode::Parts,
            GroupsArg::Folders => GroupMode::Folders,
        },
        mirror: args.mirror,
    })
}

/// The imported `scene` loaded as the loader would load it from `output`
/// and its model built: the result must pass `relief check`.
fn checked_scene(scene: &SceneDef, output: &str) -> Result<LoadedScene, CliError> {
    scene_to_ron(scene)
        .map_err(|e| e.to_string())
        .and_then(|text| parse_scene(&text, output).map_err(|e| e.to_string()))
        .and_then(|loaded| {
            Model::build(&loaded)
                .map(|_| loaded)
                .map_err(|e| e.to_string())
        })
        .map_err(|e| {
            CliError::Input(format!(
                "relief import-svg: the imported scene is not valid:\n{e}"
            ))
        })
}

/// A parsed `--view`: name, pitch, yaw, parameter values (none for a
/// plain view), file.
type ViewSpec = (String, f64, f64, Vec<(String, String)>, String);

/// Parses a `--view` spec, `NAME=PITCH,YAW[@PARAM=VALUE,…]:FILE`.
fn parse_view_spec(spec: &str) -> Result<ViewSpec, String> {
    let bad = |why: &str| {
        format!(
            "bad --view {spec:?}: {why}; expected NAME=PITCH,YAW:FILE, e.g. front=0,0:front.svg, \
             or NAME=PITCH,YAW@PARAM=VALUE:FILE for a variant"
        )
    };
    let (name, rest) = spec.split_once('=').ok_or_else(|| bad("no '='"))?;
    let (angles, file) = rest
        .split_once(':')
        .ok_or_else(|| bad("no ':' before the file"))?;
    let (angles, at) = match angles.split_once('@') {
        None => (angles, Vec::new()),
        Some((angles, values)) => {
            let mut at = Vec::new();
            for pair in values.split(',') {
                let (p, v) = pair
                    .split_once('=')
                    .filter(|(p, v)| !p.trim().is_empty() && !v.trim().is_empty())
                    .ok_or_else(|| bad(&format!("`{pair}` after '@' is not PARAM=VALUE")))?;
                if at.iter().any(|(q, _): &(String, String)| q == p.trim()) {
                    return Err(bad(&format!("parameter {} is given twice", p.trim())));
                }
                at.push((p.trim().to_string(), v.trim().to_string()));
            }
            (angles, at)
        }
    };
    let (pitch, yaw) = angles
        .split_once(',')
        .ok_or_else(|| bad("no ',' between pitch and yaw"))?;
    let pitch: f64 = pitch
        .trim()
        .parse()
        .map_err(|_| bad("the pitch is not a number"))?;
    let yaw: f64 = yaw
        .trim()
        .parse()
        .map_err(|_| bad("the yaw is not a number"))?;
    if name.trim().is_empty() {
        return Err(bad("the name is empty"));
    }
    if file.is_empty() {
        return Err(bad("the file is empty"));
    }
    if !pitch.is_finite() || !(-90.0..=90.0).contains(&pitch) {
        return Err(bad("the pitch must be within [-90, 90]"));
    }
    if !yaw.is_finite() {
        return Err(bad("the yaw must be a finite number"));
    }
    Ok((name.trim().to_string(), pitch, yaw, at, file.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn view_specs_parse_or_explain() {
        assert_eq!(
            parse_view_spec("front=0,0:a/front.svg"),
            Ok(("front".into(), 0.0, 0.0, Vec::new(), "a/front.svg".into()))
        );
        assert_eq!(
            parse_view_spec("top=90,-30:c:/x.svg").unwrap().4,
            "c:/x.svg"
        );
        let at = |p: &str, v: &str| (p.to_string(), v.to_string());
        assert_eq!(
            parse_view_spec("front=0,0@mouth_open=1,blink=0.5:o.svg")
                .unwrap()
                .3,
            vec![at("mouth_open", "1"), at("blink", "0.5")]
        );
        for bad in [
            "front",
            "front=0,0",
            "front=0:f.svg",
            "front=a,0:f.svg",
            "front=100,0:f.svg",
            "=0,0:f.svg",
            "front=0,0:",
            "front=0,0@:f.svg",
            "front=0,0@mouth:f.svg",
            "front=0,0@a=1,a=2:f.svg",
        ] {
            let e = parse_view_spec(bad).unwrap_err();
            assert!(e.starts_with(&format!("bad --view {bad:?}")), "{e}");
        }
    }
}
