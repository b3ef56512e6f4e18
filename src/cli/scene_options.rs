//! What the options of `render` and `export` change in the scene: the
//! normal field, the light, an effect or fur preset, the range's edge and
//! the expression parameters.

use super::beyond::{Beyond, apply_beyond};
use super::error::CliError;
use super::pose_settings::PoseSettings;
use crate::math::orientation::Orientation;
use crate::model::Model;
use crate::scene::format::{NormalFieldMode, SceneDef};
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

impl SceneOptions {
    /// The scene at `path` with these changes, and its model (built to
    /// check it); warns when some of `orientations` get clamped.
    pub fn load(
        &self,
        command: &str,
        path: &std::path::Path,
        orientations: impl FnOnce(&LoadedScene) -> Vec<Orientation>,
    ) -> Result<(LoadedScene, Model), CliError> {
        let mut loaded = load_scene_file(path)?;
        let asked = orientations(&loaded);
        apply_beyond(self.beyond, &mut loaded, asked);
        if let Some(mode) = self.normal_field {
            loaded.def.shading.normal_field = mode;
        }
        if let Some(direction) = self.light {
            loaded.def.light.direction = direction;
        }
        super::apply_effect_preset(&mut loaded, self.effect.as_deref())
            .map_err(|message| CliError::usage(command, format!("--effect: {message}")))?;
        super::apply_fur_preset(&mut loaded, self.fur.as_deref())
            .map_err(|message| CliError::usage(command, format!("--fur: {message}")))?;
        self.pose.apply(command, &mut loaded)?;
        let model = Model::build(&loaded)?;
        Ok((loaded, model))
    }

    /// The parameters' values these options set (the others at rest).
    pub fn parameter_values(&self, command: &str, scene: &SceneDef) -> Result<Vec<f64>, CliError> {
        self.pose.values(command, scene)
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
