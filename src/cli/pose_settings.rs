//! `--param` and `--turn-part`, shared by `render`, `export`, `pose` and
//! `view`: the expression parameters and part turns the model is posed
//! with.

use super::error::CliError;
use crate::scene::LoadedScene;
use crate::scene::format::SceneDef;
use clap::Args;

/// The parameters and part turns a command sets.
#[derive(Args, Debug, Default)]
pub struct PoseSettings {
    /// Set an expression parameter, NAME=VALUE (repeatable; VALUE a number
    /// or one of its key names, e.g. mouth=A; the others stay at rest); it
    /// holds over the parameter's timeline keys. `relief check` lists the
    /// parameters.
    #[arg(long = "param", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub params: Vec<String>,
    /// Turn a part relative to its parent, PART=PITCH,YAW[,ROLL] in degrees
    /// (repeatable; PART a group path of the scene's parts, e.g. Head=0,30).
    #[arg(
        long = "turn-part",
        value_name = "PART=PITCH,YAW[,ROLL]",
        allow_hyphen_values = true
    )]
    pub turn_parts: Vec<String>,
}

impl PoseSettings {
    /// The parameters' values these settings give, one per parameter in
    /// the scene's order (the others at rest), checked.
    pub fn values(&self, command: &str, scene: &SceneDef) -> Result<Vec<f64>, CliError> {
        super::params::parameter_values(command, scene, &self.params)
    }

    /// Checks the settings against `loaded`, drops the timeline keys of the
    /// parameters set (which then hold their value) and turns the parts;
    /// returns the parameters' values.
    pub fn apply(&self, command: &str, loaded: &mut LoadedScene) -> Result<Vec<f64>, CliError> {
        let values = self.values(command, &loaded.def)?;
        for text in &self.params {
            if let Ok((name, _)) = super::params::split_assignment(text) {
                loaded.def.timeline.parameters.0.retain(|(n, _)| *n != name);
            }
        }
        super::turn_parts::apply_turn_parts(command, loaded, &self.turn_parts)?;
        Ok(values)
    }
}
