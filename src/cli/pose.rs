//! `relief pose SCENE --pitch P --yaw Y [--roll R] [--json]`.

use super::beyond::{Beyond, apply_beyond};
use super::error::{CliError, CliResult};
use crate::math::orientation::Orientation;
use crate::model::Model;
use crate::scene::file::write_atomically;
use crate::scene::load_scene_file;
use crate::scene::range::orientation_range;
use crate::scene::svg_export::pose_to_svg;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct PoseArgs {
    /// The scene file (*.scene.ron).
    scene: PathBuf,
    /// Pitch in degrees, in [-90, 90]; positive looks from above.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pitch: f64,
    /// Yaw in degrees; 0 is the front, 90 looks from +x.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    yaw: f64,
    /// Roll in degrees: the points are turned counter-clockwise by R about
    /// the view axis through the model origin, as the camera's roll turns
    /// the picture.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    roll: f64,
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

pub fn run(args: &PoseArgs) -> CliResult {
    super::check_orientation("pose", args.pitch, args.yaw, args.roll)?;
    let mut loaded = load_scene_file(&args.scene)?;
    let asked = Orientation::from_degrees(args.pitch, args.yaw);
    apply_beyond(args.beyond, &mut loaded, [asked]);
    let values = args.pose.apply("pose", &mut loaded)?;
    let model = Model::build(&loaded)?;
    let posed = orientation_range(&loaded.def).clamp(asked);
    let (pitch, yaw) = if posed == asked.normalized() {
        (args.pitch, args.yaw)
    } else {
        (posed.pitch.to_degrees(), posed.yaw.to_degrees())
    };
    let mut pose = model.pose_with(posed, &values);
    let turn = crate::math::DMat2::from_angle(args.roll.to_radians());
    for shape in &mut pose.shapes {
        shape.center = turn * shape.center;
        for p in &mut shape.points {
            *p = turn * *p;
        }
    }
    if let Some(path) = &args.svg {
        let svg = pose_to_svg(&loaded.def, &pose, args.svg_width.max(1), None);
        if let Err(e) = write_atomically(path, svg.as_bytes()) {
            let message = format!("{}: cannot write the picture: {e}", path.display());
            return Err(CliError::Failed(message));
        }
    }
    let hidden: Vec<&str> = pose
        .shapes
        .iter()
        .filter(|s| !s.visible())
        .map(|s| model.names[s.shape].as_str())
        .collect();
    if args.json {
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
        let parameters = super::params::parameters_json(&loaded.def, &values);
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
        let out = serde_json::json!({ "pitch": pitch, "yaw": yaw, "roll": args.roll, "parameters": parameters, "turns": turns, "shapes": shapes, "hidden": hidden });
        say!("{out}");
    } else {
        say!(
            "pitch {}°, yaw {}°: {} shapes drawn back to front{}",
            pitch,
            yaw,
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
    Ok(())
}
