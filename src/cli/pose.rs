//! `relief pose SCENE --pitch P --yaw Y [--roll R] [--json]`.

use super::beyond::{Beyond, apply_beyond};
use super::error::{CliError, CliResult};
use super::orientation_args::OrientationArgs;
use super::pose_request::PoseRequest;
use crate::math::pose::ModelPose;
use crate::model::Model;
use crate::scene::file::write_atomically;
use crate::scene::range::orientation_range;
use crate::scene::svg_export::pose_to_svg;
use crate::scene::{LoadedScene, load_scene_file};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct PoseArgs {
    /// The scene file (*.scene.ron).
    scene: PathBuf,
    #[command(flatten)]
    orientation: OrientationArgs,
    /// Print one JSON object instead of a table:
    /// {"pitch":P,"yaw":Y,"roll":R,"parameters":{name:value},"shapes":[{"name","groups","part","depth","center":[x,y],"points":[[x,y],…]}],"hidden":[names]}.
    #[arg(long)]
    json: bool,
    /// Also write the pose as an SVG picture (shapes in their base colours, back to front).
    #[arg(long, value_name = "FILE.svg")]
    svg: Option<PathBuf>,
    /// Width of the SVG picture in pixels.
    #[arg(long, default_value_t = 400, value_name = "PIXELS")]
    svg_width: u32,
    /// An orientation outside the scene's range (`relief check` prints it):
    /// clamp it to its nearest edge, or derive it as the paper does.
    #[arg(long, value_enum, default_value_t = Beyond::Clamp)]
    beyond: Beyond,
    /// The expression parameters and part turns.
    #[command(flatten)]
    pose: super::pose_settings::PoseSettings,
}

/// The model posed as asked, in the scene as changed, with the pitch and
/// yaw the pose shows (the asked ones, or where they were clamped to).
struct PosedModel {
    loaded: LoadedScene,
    model: Model,
    request: PoseRequest,
    pose: ModelPose,
    pitch: f64,
    yaw: f64,
}

pub fn run(args: &PoseArgs) -> CliResult {
    let posed = pose_model(args)?;
    if let Some(path) = &args.svg {
        let svg = pose_to_svg(&posed.loaded.def, &posed.pose, args.svg_width.max(1), None);
        if let Err(e) = write_atomically(path, svg.as_bytes()) {
            let message = format!("{}: cannot write the picture: {e}", path.display());
            return Err(CliError::Failed(message));
        }
    }
    if args.json {
        say!("{}", pose_json(&posed));
    } else {
        say_table(&posed);
    }
    Ok(())
}

/// Loads the scene, reads the pose asked of it and poses its model (rolled
/// about the view axis through the model origin).
fn pose_model(args: &PoseArgs) -> Result<PosedModel, CliError> {
    let angles = args.orientation.angles("pose")?;
    let mut loaded = load_scene_file(&args.scene)?;
    let asked = angles.orientation();
    apply_beyond(args.beyond, &mut loaded, [asked]);
    let request = args.pose.request("pose", angles, &mut loaded)?;
    let model = Model::build(&loaded)?;
    let posed = orientation_range(&loaded.def).clamp(asked);
    let (pitch, yaw) = if posed == asked.normalized() {
        (angles.pitch, angles.yaw)
    } else {
        (posed.pitch.to_degrees(), posed.yaw.to_degrees())
    };
    let mut pose = model.pose_with(posed, &request.parameters);
    let turn = crate::math::DMat2::from_angle(request.roll());
    for shape in &mut pose.shapes {
        shape.center = turn * shape.center;
        for p in &mut shape.points {
            *p = turn * *p;
        }
    }
    Ok(PosedModel {
        loaded,
        model,
        request,
        pose,
        pitch,
        yaw,
    })
}

/// The names of the shapes the pose hides.
fn hidden_shapes(posed: &PosedModel) -> Vec<&str> {
    posed
        .pose
        .shapes
        .iter()
        .filter(|s| !s.visible())
        .map(|s| posed.model.names[s.shape].as_str())
        .collect()
}

/// The pose as `--json` prints it.
fn pose_json(posed: &PosedModel) -> serde_json::Value {
    let PosedModel {
        loaded,
        model,
        request,
        pose,
        ..
    } = posed;
    let shapes: Vec<serde_json::Value> = pose
        .draw_order
        .iter()
        .map(|&s| {
            let shape = &pose.shapes[s];
            let def = &loaded.def.shapes[s];
            let part = loaded.parsed.paint.shape_parts.get(s).copied().flatten();
            serde_json::json!({
                "name": model.names[s],
                "groups": def.groups,
                "part": part.map(|p| loaded.def.parts[p].clone()),
                "depth": shape.depth,
                "center": [shape.center.x, shape.center.y],
                "points": shape.points.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>(),
            })
        })
        .collect();
    let parameters = super::params::parameters_json(&loaded.def, &request.parameters);
    let turns: Vec<serde_json::Value> = model
        .turns
        .iter()
        .map(|t| {
            serde_json::json!({
                "part": loaded.def.parts[t.part],
                "pitch": t.pitch.to_degrees(),
                "yaw": t.yaw.to_degrees(),
                "roll": t.roll.to_degrees(),
                "pivot": [t.pivot.x, t.pivot.y, t.pivot.z],
            })
        })
        .collect();
    let hidden = hidden_shapes(posed);
    serde_json::json!({ "pitch": posed.pitch, "yaw": posed.yaw, "roll": request.angles.roll, "parameters": parameters, "turns": turns, "shapes": shapes, "hidden": hidden })
}

/// Prints the pose as a table, back to front.
fn say_table(posed: &PosedModel) {
    let PosedModel { model, pose, .. } = posed;
    let hidden = hidden_shapes(posed);
    say!(
        "pitch {}°, yaw {}°: {} shapes drawn back to front{}",
        posed.pitch,
        posed.yaw,
        pose.draw_order.len(),
        if hidden.is_empty() {
            String::new()
        } else {
            format!(" ({} hidden: {})", hidden.len(), hidden.join(", "))
        }
    );
    let width = pose
        .draw_order
        .iter()
        .map(|&s| model.names[s].len())
        .max()
        .unwrap_or(4);
    for (rank, &s) in pose.draw_order.iter().enumerate() {
        let shape = &pose.shapes[s];
        say!(
            "{:>3}. {:<width$}  depth {:>8.4}  center ({:>8.4}, {:>8.4})  {} points",
            rank + 1,
            model.names[s],
            shape.depth,
            shape.center.x,
            shape.center.y,
            shape.points.len(),
        );
    }
}
