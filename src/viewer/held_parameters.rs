//! The expression parameters the viewer holds at the values it was given
//! (`relief view --param NAME=VALUE`), as the headless renderer holds a
//! frame's: written into the model's [`ModelParameters`] before it is posed.

use crate::model::{ModelParameters, ModelSystems};
use crate::timeline::TimelineSystems;
use bevy::prelude::*;

/// Parameters held at these values, by name, on every model shown.
#[derive(Resource, Clone, Debug, Default, PartialEq)]
pub struct HeldParameters(pub Vec<(String, f64)>);

/// Holds the [`HeldParameters`] after the timeline and before the pose.
pub struct HeldParametersPlugin;

impl Plugin for HeldParametersPlugin {
    fn build(&self, app: &mut App) {
        app.init_resource::<HeldParameters>().add_systems(
            Update,
            hold_parameters
                .after(TimelineSystems::Apply)
                .before(ModelSystems::Pose),
        );
    }
}

/// Writes every held parameter into each model's [`ModelParameters`] where
/// it differs (so an unchanged value re-poses nothing); a name the model
/// does not have is skipped.
pub fn hold_parameters(held: Res<HeldParameters>, mut models: Query<&mut ModelParameters>) {
    if held.0.is_empty() {
        return;
    }
    for mut parameters in &mut models {
        for (name, value) in &held.0 {
            if let Ok(i) = parameters.index(name)
                && parameters.values[i] != *value
            {
                parameters.values[i] = *value;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn held_parameters_are_written_into_every_model_and_others_left_alone() {
        let mut app = App::new();
        app.insert_resource(HeldParameters(vec![
            ("smile".into(), 0.5),
            ("nose".into(), 1.0),
        ]));
        app.add_systems(Update, hold_parameters);
        let model = app
            .world_mut()
            .spawn(ModelParameters {
                names: vec!["blink".into(), "smile".into()],
                values: vec![0.25, 0.0],
                ranges: vec![(0.0, 1.0), (-1.0, 1.0)],
            })
            .id();
        app.update();
        let parameters = app.world().get::<ModelParameters>(model).unwrap();
        assert_eq!(parameters.values, vec![0.25, 0.5]);
    }
}
