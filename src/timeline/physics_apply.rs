//! The timeline's physics in the app: every root whose drivers the
//! timeline plays gets their outputs at the [`SceneTime`] from its
//! [`PhysicsRun`] (see [`super::physics`]); a root whose parameters and
//! turns the timeline leaves to the app gets [`LivePhysics`] instead,
//! stepped from frame times by [`crate::model::physics::step_live_physics`].

use super::physics::{PhysicsRun, RunInputs, bases_at, timeline_plays_physics};
use super::{Playback, TimelineChannels};
use crate::model::part_turns::TurnBindings;
use crate::model::physics::{LivePhysics, PhysicsDrivers, PhysicsRig, write_outputs};
use crate::model::{BeyondRange, ModelOrientation, ModelParameters, ModelRoll, PartTurns};
use crate::model::{SceneExpressions, ScenePaintOrder, SceneRange, SceneTimeline, SceneTurns};
use crate::view::SceneTime;
use bevy::platform::collections::HashMap;
use bevy::prelude::*;

/// What [`apply_timeline_physics`] reads and writes on a root.
type PhysicsRoot<'a> = (
    Entity,
    (
        &'a PhysicsDrivers,
        Option<&'a PhysicsRig>,
        &'a SceneTimeline,
    ),
    (&'a ModelOrientation, Option<&'a ModelRoll>),
    (Option<&'a mut ModelParameters>, Option<&'a mut PartTurns>),
    (
        Option<&'a SceneTurns>,
        Option<&'a ScenePaintOrder>,
        Option<&'a TurnBindings>,
        Option<&'a SceneExpressions>,
    ),
    (
        Option<&'a SceneRange>,
        Option<&'a BeyondRange>,
        Option<&'a TimelineChannels>,
        Option<&'a LivePhysics>,
        Option<&'a Name>,
    ),
);

/// Writes every timeline-played root's driver outputs at the scene time
/// (when the time or the run's inputs changed), and hands the others to
/// the live stepping.
pub fn apply_timeline_physics(
    mut commands: Commands,
    time: Res<SceneTime>,
    playback: Res<Playback>,
    mut roots: Query<PhysicsRoot>,
    mut runs: Local<HashMap<Entity, (PhysicsRun, f64)>>,
) {
    for (
        root,
        (drivers, rig, timeline),
        (orientation, roll),
        (mut parameters, mut turns),
        (declared, paint, bindings, expressions),
        (range, beyond, channels, live, name),
    ) in &mut roots
    {
        let channels = channels.copied().unwrap_or_default();
        if drivers.0.is_empty() {
            continue;
        }
        if !timeline_plays_physics(channels) {
            if live.is_none() {
                commands.entity(root).insert(LivePhysics::default());
            }
            continue;
        }
        if live.is_some() {
            commands.entity(root).remove::<LivePhysics>();
        }
        let (Some(rig), true) = (rig, playback.drives_model) else {
            continue;
        };
        let keys = &timeline.0;
        let current = [
            orientation.0.pitch.to_degrees(),
            orientation.0.yaw.to_degrees(),
            roll.map_or(0.0, |r| r.0).to_degrees(),
        ];
        let keyed = [
            !keys.pitch.is_empty(),
            !keys.yaw.is_empty(),
            !keys.roll.is_empty(),
        ];
        let rests: Vec<f64> = expressions
            .map(|e| e.parameters.iter().map(|p| p.rest).collect())
            .unwrap_or_default();
        let written = |i: usize| {
            drivers
                .0
                .iter()
                .any(|d| d.output == crate::scene::physics::DriverOutput::Parameter(i))
        };
        let parameter_bases = parameters.as_ref().map_or_else(Vec::new, |p| {
            p.names
                .iter()
                .zip(&p.values)
                .enumerate()
                .map(|(i, (n, v))| {
                    let rest = rests.get(i).copied().unwrap_or(0.0);
                    let fixed = written(i) || keys.parameters.get(n).is_some();
                    (n.clone(), if fixed { rest } else { *v })
                })
                .collect()
        });
        let inputs = RunInputs {
            timeline: keys.clone(),
            drivers: drivers.0.clone(),
            rig: rig.clone(),
            model: [0, 1, 2].map(|c| if keyed[c] { 0.0 } else { current[c] }),
            declared: declared.map_or_else(Vec::new, |d| d.0.clone()),
            parents: paint.map_or_else(Vec::new, |p| p.0.part_parents.clone()),
            parts: turns.as_ref().map_or_else(Vec::new, |t| t.parts.clone()),
            parameters: parameter_bases,
            bindings: bindings.map_or_else(Vec::new, |b| b.0.clone()),
            range: range
                .filter(|_| beyond.copied().unwrap_or_default() != BeyondRange::Derive)
                .map(|r| r.0),
        };
        let fresh = runs
            .get(&root)
            .is_none_or(|(run, _)| *run.inputs() != inputs);
        if !fresh && runs.get(&root).is_some_and(|(_, at)| *at == time.0) {
            continue;
        }
        if fresh {
            runs.insert(root, (PhysicsRun::new(inputs), f64::NAN));
        }
        let Some((run, at)) = runs.get_mut(&root) else {
            continue;
        };
        let (outputs, refused) = run.outputs_at(time.0);
        *at = time.0;
        for driver in refused {
            warn!(
                "{}: physics {driver:?}: a step was refused (a non-finite or huge input); the driver is back at rest (reported once)",
                name.map_or("model", |n| n.as_str())
            );
        }
        let bases = bases_at(run.inputs(), &rests, time.0);
        write_outputs(
            &drivers.0,
            (&outputs, &bases),
            parameters.as_mut().filter(|_| channels.parameters),
            turns.as_mut().filter(|_| channels.turns),
        );
    }
}
