//! `--param` and `--turn-part`, shared by `render`, `export`, `pose` and
//! `view`: the expression parameters and part turns the model is posed
//! with, read into a [`PoseRequest`].

use super::error::CliError;
use super::orientation_args::Angles;
use super::pose_request::PoseRequest;
use crate::scene::LoadedScene;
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
    /// The pose these settings ask of `loaded` at `angles`: the parameters
    /// checked and valued, their timeline keys dropped from `loaded` (the
    /// values hold instead). The part turns are applied later, by
    /// [`PoseRequest::turn_parts`].
    pub fn read(
        &self,
        command: &str,
        angles: Angles,
        loaded: &mut LoadedScene,
    ) -> Result<PoseRequest, CliError> {
        let scene = &loaded.def;
        let set = super::params::parameter_assignments(command, scene, &self.params)?;
        let mut parameters: Vec<f64> = scene.parameters.iter().map(|p| p.rest).collect();
        for &(i, value) in &set {
            parameters[i] = value;
        }
        let mut held: Vec<(String, f64)> = Vec::new();
        for &(i, _) in &set {
            let name = &scene.parameters[i].name;
            if !held.iter().any(|(n, _)| n == name) {
                held.push((name.clone(), parameters[i]));
            }
        }
        let timeline = &mut loaded.def.timeline.parameters.0;
        timeline.retain(|(name, _)| !held.iter().any(|(n, _)| n == name));
        Ok(PoseRequest {
            angles,
            parameters,
            held,
            turn_parts: self.turn_parts.clone(),
        })
    }

    /// [`Self::read`], then the part turns applied to `loaded`.
    pub fn request(
        &self,
        command: &str,
        angles: Angles,
        loaded: &mut LoadedScene,
    ) -> Result<PoseRequest, CliError> {
        let request = self.read(command, angles, loaded)?;
        request.turn_parts(command, loaded)?;
        Ok(request)
    }
}
