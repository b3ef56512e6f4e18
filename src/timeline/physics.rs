//! Physics on the timeline, deterministic: a driver's output at time t is
//! found by simulating from t = 0 in substeps of [`SUBSTEP`] seconds, its
//! point's place on screen sampled from the timeline at every substep's
//! end (the orientation, roll, parameter and turn keys, the
//! follow-through), the output at t interpolated linearly between the two
//! substeps around it. A frame therefore depends on its time only: any
//! frame rate gives the same motion at the same times, and a render of
//! frames A..B equals those frames of the whole render.
//!
//! A [`PhysicsRun`] keeps the simulation where it got to and a checkpoint
//! every [`CHECKPOINT_SUBSTEPS`], so frames asked in order cost O(1)
//! each (the substeps since the last frame), and an earlier time costs at
//! most a checkpoint's substeps.

use super::follow_through::{FollowBase, followed_turns};
use super::{TimelineChannels, sample_parameters};
use crate::math::DVec2;
use crate::math::orientation::Orientation;
use crate::math::part_turn::{SceneTurn, TurnBinding};
use crate::math::physics::{Driver, Forces, PointMotion, SUBSTEP, mapped_output};
use crate::math::timeline::{sample_track, sample_yaw};
use crate::model::physics::{PhysicsRig, RigPose};
use crate::scene::format::TimelineDef;
use crate::scene::physics::SceneDriver;

/// Substeps between two checkpoints of a run (one second).
pub const CHECKPOINT_SUBSTEPS: u64 = 100;

/// Everything a run depends on besides the time: when any changes, the
/// run starts again.
#[derive(Clone, Debug, PartialEq)]
pub struct RunInputs {
    /// The scene's keys.
    pub timeline: TimelineDef,
    /// The drivers.
    pub drivers: Vec<SceneDriver>,
    /// What places their points.
    pub rig: PhysicsRig,
    /// The model's (pitch, yaw, roll), degrees, where the timeline does not key them.
    pub model: [f64; 3],
    /// The scene's own turns.
    pub declared: Vec<SceneTurn>,
    /// Each part's enclosing part.
    pub parents: Vec<Option<usize>>,
    /// The scene's part names.
    pub parts: Vec<String>,
    /// The parameters' names and values where the timeline does not key them.
    pub parameters: Vec<(String, f64)>,
    /// The parameters that drive turns.
    pub bindings: Vec<TurnBinding>,
    /// The model's range as the pose clamps it (`None`: no clamp).
    pub range: Option<crate::math::orientation_range::OrientationRange>,
}

/// The state of every driver after some substeps.
#[derive(Clone, Debug, PartialEq)]
struct RunState {
    /// Substeps done.
    substep: u64,
    drivers: Vec<Driver>,
    motions: Vec<PointMotion>,
    /// Each driver's output at this substep's time.
    outputs: Vec<f64>,
}

/// A simulation from t = 0 on one root's timeline.
#[derive(Clone, Debug)]
pub struct PhysicsRun {
    inputs: RunInputs,
    now: RunState,
    /// The outputs one substep before `now` (when there is one).
    before: Option<Vec<f64>>,
    checkpoints: Vec<RunState>,
    /// Drivers whose refusal was reported.
    reported: Vec<bool>,
    points: Vec<(DVec2, f64)>,
}

impl PhysicsRun {
    /// A run of `inputs` at t = 0, every driver at rest.
    pub fn new(inputs: RunInputs) -> Self {
        let drivers: Vec<Driver> = inputs
            .drivers
            .iter()
            .map(|d| Driver::new(d.params))
            .collect();
        let mut run = Self {
            now: RunState {
                substep: 0,
                drivers,
                motions: Vec::new(),
                outputs: Vec::new(),
            },
            before: None,
            checkpoints: Vec::new(),
            reported: vec![false; inputs.drivers.len()],
            points: Vec::new(),
            inputs,
        };
        run.sample(0.0);
        run.now.motions = run
            .points
            .iter()
            .map(|(p, _)| PointMotion::still(*p))
            .collect();
        run.now.outputs = run.outputs_at_points();
        run.checkpoints.push(run.now.clone());
        run
    }

    /// The inputs the run was made of.
    pub fn inputs(&self) -> &RunInputs {
        &self.inputs
    }

    /// Every driver's output at time `t` (before its scale), and the names
    /// of drivers whose step was refused for the first time on the way.
    pub fn outputs_at(&mut self, t: f64) -> (Vec<f64>, Vec<String>) {
        let t = if t.is_finite() { t.max(0.0) } else { 0.0 };
        let k = (t / SUBSTEP + 1e-9).floor() as u64;
        let along = (t / SUBSTEP - k as f64).clamp(0.0, 1.0);
        let mut refused = Vec::new();
        // Bring the run to k + 1, keeping k's outputs.
        let from_checkpoint =
            self.now.substep > k + 1 || (self.now.substep == k + 1 && self.before.is_none());
        if from_checkpoint {
            let kept = self
                .checkpoints
                .iter()
                .rev()
                .find(|c| c.substep <= k)
                .cloned()
                .unwrap_or_else(|| self.checkpoints[0].clone());
            self.now = kept;
            self.before = None;
        }
        while self.now.substep < k + 1 {
            self.advance(&mut refused);
        }
        let (at_k, at_next) = match self.now.substep.cmp(&(k + 1)) {
            std::cmp::Ordering::Equal => (
                self.before.clone().unwrap_or_default(),
                self.now.outputs.clone(),
            ),
            _ => (self.now.outputs.clone(), self.now.outputs.clone()),
        };
        let outputs = at_k
            .iter()
            .zip(&at_next)
            .map(|(a, b)| a + (b - a) * along)
            .collect();
        (outputs, refused)
    }

    /// One substep: the points at its end sampled, every driver stepped.
    fn advance(&mut self, refused: &mut Vec<String>) {
        let start = self.now.substep as f64 * SUBSTEP;
        let end = (self.now.substep + 1) as f64 * SUBSTEP;
        self.sample(end);
        for (i, driver) in self.now.drivers.iter_mut().enumerate() {
            let (at, _) = self.points[i];
            let forces = Forces {
                acceleration: self.now.motions[i].advance(at, SUBSTEP),
                wind: self.inputs.drivers[i].wind_at(start),
            };
            if let Err(r) = driver.step(&forces) {
                self.now.motions[i] =
                    PointMotion::still(if at.is_finite() { at } else { DVec2::ZERO });
                if r.first && !self.reported[i] {
                    self.reported[i] = true;
                    refused.push(self.inputs.drivers[i].name.clone());
                }
            }
        }
        let outputs = self.outputs_at_points();
        self.before = Some(std::mem::replace(&mut self.now.outputs, outputs));
        self.now.substep += 1;
        if self.now.substep.is_multiple_of(CHECKPOINT_SUBSTEPS)
            && self
                .checkpoints
                .last()
                .is_none_or(|c| c.substep < self.now.substep)
        {
            self.checkpoints.push(self.now.clone());
        }
    }

    /// The drivers' outputs with their points' frames as last sampled.
    fn outputs_at_points(&self) -> Vec<f64> {
        self.now
            .drivers
            .iter()
            .zip(&self.inputs.drivers)
            .zip(&self.points)
            .map(|((driver, def), (_, roll))| {
                mapped_output(&driver.params, &driver.state, def.map, *roll)
            })
            .collect()
    }

    /// Every driver's point on screen at time `t`, into `self.points`.
    fn sample(&mut self, t: f64) {
        let inputs = &self.inputs;
        let model = model_at(&inputs.timeline, inputs.model, t);
        let turns = turns_at(inputs, model, t);
        let values = parameter_values(inputs, t);
        let range = inputs.range;
        let clamp = move |o: Orientation| range.map_or(o, |r| r.clamp(o));
        let pose = RigPose {
            orientation: Orientation::from_degrees(model[0], model[1]),
            roll: model[2].to_radians(),
            turns: &turns,
            values: &values,
            bindings: &inputs.bindings,
            translation: DVec2::ZERO,
            clamp: &clamp,
        };
        inputs.rig.points_on_screen(&pose, &mut self.points);
    }
}

/// The model's (pitch, yaw, roll) at `t`, degrees: keyed, else `base`'s.
pub fn model_at(timeline: &TimelineDef, base: [f64; 3], t: f64) -> [f64; 3] {
    [
        sample_track(&timeline.pitch, t).unwrap_or(base[0]),
        sample_yaw(&timeline.yaw, t).unwrap_or(base[1]),
        sample_track(&timeline.roll, t).unwrap_or(base[2]),
    ]
}

/// Every part's turn at `t` as the timeline poses it: the scene's, its
/// keys over it, the follow-through over those (radians).
pub fn turns_at(inputs: &RunInputs, model: [f64; 3], t: f64) -> Vec<SceneTurn> {
    let mut turns = inputs.declared.clone();
    for (name, keys) in inputs.timeline.turns.iter() {
        let Some(part) = inputs.parts.iter().position(|p| p == name) else {
            continue;
        };
        let at = match turns.iter().position(|r| r.part == part) {
            Some(i) => i,
            None => {
                turns.push(SceneTurn::unturned(part));
                turns.len() - 1
            }
        };
        let turn = &mut turns[at];
        for (track, angle) in [
            (&keys.pitch, &mut turn.pitch),
            (&keys.yaw, &mut turn.yaw),
            (&keys.roll, &mut turn.roll),
        ] {
            if let Some(v) = sample_track(track, t) {
                *angle = v.to_radians();
            }
        }
    }
    let declared: Vec<(usize, [f64; 3])> = inputs
        .declared
        .iter()
        .map(|r| (r.part, r.angles().map(f64::to_degrees)))
        .collect();
    let base = FollowBase {
        parts: &inputs.parts,
        parents: &inputs.parents,
        model,
        declared: &declared,
    };
    for (part, angles) in followed_turns(&inputs.timeline, &base, t) {
        let radians = angles.map(f64::to_radians);
        match turns.iter_mut().find(|r| r.part == part) {
            Some(turn) => turn.set_angles(radians),
            None => turns.push(SceneTurn::new(part, radians, None)),
        }
    }
    turns
}

/// The parameters' values at `t`: keyed, else the run's.
pub fn parameter_values(inputs: &RunInputs, t: f64) -> Vec<f64> {
    let mut values: Vec<f64> = inputs.parameters.iter().map(|(_, v)| *v).collect();
    for (name, value) in sample_parameters(&inputs.timeline, t) {
        if let Some(i) = inputs.parameters.iter().position(|(n, _)| n == name) {
            values[i] = value;
        }
    }
    values
}

/// The values the drivers' outputs hold without them at `t`: a
/// parameter's value then (keyed, else its rest), a turn's angle then
/// (radians).
pub fn bases_at(inputs: &RunInputs, rests: &[f64], t: f64) -> Vec<f64> {
    let model = model_at(&inputs.timeline, inputs.model, t);
    let turns = turns_at(inputs, model, t);
    let mut values: Vec<f64> = rests.to_vec();
    for (name, value) in sample_parameters(&inputs.timeline, t) {
        if let Some(i) = inputs.parameters.iter().position(|(n, _)| n == name)
            && i < values.len()
        {
            values[i] = value;
        }
    }
    crate::model::physics::output_bases(&inputs.drivers, &values, &turns)
}

/// Whether the timeline, through `channels`, plays the drivers of a root
/// (else the app does, live).
pub fn timeline_plays_physics(channels: TimelineChannels) -> bool {
    channels.turns || channels.parameters
}
