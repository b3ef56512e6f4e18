//! What the options of `render` and `export` change in the scene: the
//! normal field, the light, an effect or fur preset, the range's edge and
//! the expression parameters and part turns (read into a [`PoseRequest`]).

use super::beyond::{Beyond, apply_beyond};
use super::error::CliError;
use super::orientation_args::Angles;
use super::pose_request::PoseRequest;
use super::pose_settings::PoseSettings;
use crate::math::orientation::Orientation;
use crate::model::Model;
use crate::scene::format::NormalFieldMode;
use crate::scene::{LoadedScene, load_scene_file};
use clap::Args;

/// What the options of `render` and `export` change in the scene.
#[derive(Args, Debug)]
pub struct SceneOptions {
    /// Where the normal field is evaluated (default: the scene's, normally grid).
    #[arg(long, value_name = "grid|per-pixel", value_parser = parse_normal_field)]
    normal_field: Option<NormalFieldMode>,
    /// Direction towards the light in model space, X,Y,Z (default: the scene's).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_light, allow_hyphen_values = true)]
    light: Option<(f64, f64, f64)>,
    /// Give every closed shape the fur of this preset (assets/fur/NAME.fur.ron): soft, shaggy.
    #[arg(long, value_name = "NAME")]
    fur: Option<String>,
    /// Shade every material with this preset's effect, keeping the base
    /// colours (the help lists the effect table's presets).
    #[arg(long, value_name = "NAME", help = effect_help(false), long_help = effect_help(true))]
    effect: Option<String>,
    /// Orientations outside the scene's range (`relief check` prints it):
    /// clamp them to its nearest edge, or derive them as the paper does.
    #[arg(long, value_enum, default_value_t = Beyond::Clamp)]
    beyond: Beyond,
    /// The expression parameters and part turns.
    #[command(flatten)]
    pose: PoseSettings,
}

/// The help of `--effect`, listing the presets of the effect table (the
/// long help with a line on each).
fn effect_help(long: bool) -> String {
    let head = "Shade every material with this preset's effect \
        (assets/materials/NAME.material.ron), keeping the base colours";
    if long {
        format!("{head}:\n{}", crate::scene::effect_table::described())
    } else {
        format!("{head}: {}", crate::scene::effect_table::names())
    }
}

/// A scene with the options' changes, the pose asked of it, and its model
/// (built to check it).
pub struct PreparedScene {
    /// The scene as changed.
    pub loaded: LoadedScene,
    /// Its model.
    pub model: Model,
    /// The pose the command's options ask for.
    pub request: PoseRequest,
}

impl SceneOptions {
    /// The scene at `path` with these changes, the pose asked of it at
    /// `angles`, and its model; with what `plan` makes of the scene and the
    /// request (the frames to render), whose `orientations` are checked
    /// against the scene's range (a warning when some get clamped). Errors
    /// come in the options' order: the parameters' after the effect's and
    /// the fur's, the plan's after the model's.
    pub fn load<P>(
        &self,
        command: &str,
        path: &std::path::Path,
        angles: Angles,
        plan: impl FnOnce(&LoadedScene, &PoseRequest) -> Result<P, CliError>,
        orientations: impl FnOnce(&LoadedScene, &P) -> Vec<Orientation>,
    ) -> Result<(PreparedScene, P), CliError> {
        let mut loaded = load_scene_file(path)?;
        let read = self.pose.read(command, angles, &mut loaded).map(|request| {
            let planned = plan(&loaded, &request);
            (request, planned)
        });
        let asked = match &read {
            Ok((_, Ok(planned))) => orientations(&loaded, planned),
            _ => Vec::new(),
        };
        apply_beyond(self.beyond, &mut loaded, asked);
        self.change_shading(command, &mut loaded)?;
        let (request, planned) = read?;
        request.turn_parts(command, &mut loaded)?;
        let model = Model::build(&loaded)?;
        let prepared = PreparedScene {
            loaded,
            model,
            request,
        };
        Ok((prepared, planned?))
    }

    /// Gives `loaded` the options' normal field, light, effect and fur.
    fn change_shading(&self, command: &str, loaded: &mut LoadedScene) -> Result<(), CliError> {
        if let Some(mode) = self.normal_field {
            loaded.def.shading.normal_field = mode;
        }
        if let Some(direction) = self.light {
            loaded.def.light.direction = direction;
        }
        super::apply_effect_preset(loaded, self.effect.as_deref())
            .map_err(|message| CliError::usage(command, format!("--effect: {message}")))?;
        super::apply_fur_preset(loaded, self.fur.as_deref())
            .map_err(|message| CliError::usage(command, format!("--fur: {message}")))
    }
}

pub(super) fn parse_normal_field(text: &str) -> Result<NormalFieldMode, String> {
    match text {
        "grid" => Ok(NormalFieldMode::Grid),
        "per-pixel" => Ok(NormalFieldMode::PerPixel),
        _ => Err(format!("`{text}` is not grid or per-pixel")),
    }
}

pub(super) fn parse_light(text: &str) -> Result<(f64, f64, f64), String> {
    let parts = numbers(text).ok_or_else(|| format!("`{text}` is not three numbers X,Y,Z"))?;
    match parts[..] {
        [x, y, z] if [x, y, z].iter().all(|v| v.is_finite()) && (x, y, z) != (0.0, 0.0, 0.0) => {
            Ok((x, y, z))
        }
        _ => Err(format!("`{text}` is not a non-zero direction X,Y,Z")),
    }
}

/// Comma-separated numbers, or `None` when one does not parse.
pub(super) fn numbers(text: &str) -> Option<Vec<f64>> {
    text.split(',')
        .map(|p| p.trim().parse::<f64>().ok())
        .collect()
}
