//! Physics drivers in the model: the scene's drivers on the root, the rig
//! that finds their points on screen as the model is posed, writing their
//! outputs, and the live stepping of a model the timeline does not play
//! (a game's instance).
//!
//! A driver's point (a part's pivot, a shape's anchor) is placed on
//! screen as the pose places it: the part frames of the turns
//! ([`crate::math::part_turn::frame`], with the parameters' bindings
//! added), the camera's roll turning the picture, and an instance's own
//! translation ([`InstanceTranslation`]) added. A variant drawing does
//! not move a point (anchors come from the rest drawings); a parameter
//! moves it through the turns it drives. Drivers do not feel each other's
//! outputs.

use super::part_turns::{PartTurns, TurnBindings, with_pivots};
use super::{BeyondRange, SceneRange, SceneTurns, Shape};
use super::{
    ModelOrientation, ModelParameters, ModelRoll, ModelRoot, ModelSpace, SceneExpressions,
};
use crate::math::orientation::{Orientation, rotation_matrix};
use crate::math::paint_order::PaintOrder;
use crate::math::part_turn::{PartTurn, SceneTurn, TurnBinding, TurnChannel, TurnFrame};
use crate::math::part_turn::{bound_turns, part_frames};
use crate::math::physics::LiveDriver;
use crate::math::{DVec2, DVec3};
use crate::scene::physics::{DriverInput, DriverOutput, SceneDriver};
use bevy::prelude::*;

/// The scene's physics drivers (on the root), resolved.
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct PhysicsDrivers(pub Vec<SceneDriver>);

/// Where an instance stands in its world, model units, y up (on the root;
/// an app that moves the model's sprite sets it, so that hair swings as
/// the character walks). Default: the origin.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct InstanceTranslation(pub DVec2);

/// One driver's point: model space, and the part whose frame places it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigPoint {
    /// The pivot or anchor, model space.
    pub position: DVec3,
    /// The part whose frame places it (`None`: the model's).
    pub frame_part: Option<usize>,
}

/// What places the drivers' points (on the root, rebuilt with the space).
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct PhysicsRig {
    /// Every part's pivot (given, else its default), by part index.
    pub pivots: Vec<DVec3>,
    /// Each driver's point, in the drivers' order.
    pub points: Vec<RigPoint>,
    /// The parts tree the frames are found in.
    pub parts: PaintOrder,
}

/// A pose as the rig reads it.
#[derive(Clone, Copy)]
pub struct RigPose<'a> {
    /// The model's orientation (clamped by `clamp`).
    pub orientation: Orientation,
    /// The camera's roll, radians.
    pub roll: f64,
    /// The parts' turns (pivots: the turn's, else the rig's).
    pub turns: &'a [SceneTurn],
    /// The parameters' values.
    pub values: &'a [f64],
    /// The parameters that drive turns.
    pub bindings: &'a [TurnBinding],
    /// The instance's translation, model units.
    pub translation: DVec2,
    /// Moves an orientation into the model's range.
    pub clamp: &'a dyn Fn(Orientation) -> Orientation,
}

impl PhysicsRig {
    /// The rig of `drivers` on `model`: every part's pivot (the scene's
    /// `declared` turns give some), each point found; `space_index` maps
    /// a scene shape index to the space's.
    pub fn build(
        model: &ModelSpace,
        declared: &[SceneTurn],
        drivers: &[SceneDriver],
        space_index: &dyn Fn(usize) -> Option<usize>,
    ) -> Self {
        let parts = model.space.depth_order().parts().clone();
        let all: Vec<SceneTurn> = (0..parts.part_parents.len())
            .map(|p| {
                let given = declared.iter().find(|t| t.part == p).and_then(|t| t.pivot);
                SceneTurn::new(p, [0.0; 3], given)
            })
            .collect();
        let pivots: Vec<DVec3> = with_pivots(&model.space, &model.inputs, &parts, &all)
            .iter()
            .map(|t| t.pivot)
            .collect();
        let points = drivers
            .iter()
            .map(|d| match d.input {
                DriverInput::Pivot(p) => RigPoint {
                    position: pivots.get(p).copied().unwrap_or(DVec3::ZERO),
                    frame_part: parts.part_parents.get(p).copied().flatten(),
                },
                DriverInput::Anchor(s) => match space_index(s) {
                    Some(i) if i < model.space.shape_count() => RigPoint {
                        position: model.space.anchor(i).position,
                        frame_part: parts.shape_parts.get(i).copied().flatten(),
                    },
                    _ => RigPoint {
                        position: DVec3::ZERO,
                        frame_part: None,
                    },
                },
            })
            .collect();
        Self {
            pivots,
            points,
            parts,
        }
    }

    /// Every driver's point on screen and its frame's roll (radians) in
    /// `pose`, into `out` (cleared first).
    pub fn points_on_screen(&self, pose: &RigPose, out: &mut Vec<(DVec2, f64)>) {
        out.clear();
        let pivoted: Vec<PartTurn> = pose
            .turns
            .iter()
            .filter(|t| t.part < self.pivots.len())
            .map(|t| t.with_pivot(t.pivot.unwrap_or(self.pivots[t.part])))
            .collect();
        let mut bound = Vec::new();
        bound_turns(&pivoted, pose.bindings, pose.values, &mut bound);
        let orientation = (pose.clamp)(pose.orientation);
        let frames = part_frames(&self.parts, orientation, &bound, pose.clamp);
        let camera = rotation_matrix(pose.roll);
        for point in &self.points {
            let frame = point
                .frame_part
                .and_then(|p| frames.get(p).copied().flatten())
                .unwrap_or(TurnFrame::root(orientation));
            let placed = frame.place(frame.orientation.basis().project(point.position));
            let on_screen = camera * placed + pose.translation;
            let turned = frame.linear.x_axis;
            out.push((on_screen, pose.roll + turned.y.atan2(turned.x)));
        }
    }
}

/// The value each driver's output holds without it: a parameter's rest, a
/// turn's angle in `turns` (radians).
pub fn output_bases(drivers: &[SceneDriver], rests: &[f64], turns: &[SceneTurn]) -> Vec<f64> {
    drivers
        .iter()
        .map(|d| match d.output {
            DriverOutput::Parameter(p) => rests.get(p).copied().unwrap_or(0.0),
            DriverOutput::Turn(part, channel) => turns
                .iter()
                .rev()
                .find(|t| t.part == part)
                .map_or(0.0, |t| channel_of(t, channel)),
        })
        .collect()
}

fn channel_of(turn: &SceneTurn, channel: TurnChannel) -> f64 {
    match channel {
        TurnChannel::Pitch => turn.pitch,
        TurnChannel::Yaw => turn.yaw,
        TurnChannel::Roll => turn.roll,
    }
}

/// Writes each driver's `outputs` (its scale applied) over its `bases`:
/// a parameter clamped to its range, a turn's angle in degrees, only
/// where a value moves.
pub fn write_outputs(
    drivers: &[SceneDriver],
    (outputs, bases): (&[f64], &[f64]),
    parameters: Option<&mut Mut<ModelParameters>>,
    turns: Option<&mut Mut<PartTurns>>,
) {
    let mut parameters = parameters;
    let mut turns = turns;
    for ((driver, out), base) in drivers.iter().zip(outputs).zip(bases) {
        let value = driver.scale * out;
        let value = if value.is_finite() { value } else { 0.0 };
        match driver.output {
            DriverOutput::Parameter(p) => {
                let Some(params) = parameters.as_deref_mut() else {
                    continue;
                };
                let (lo, hi) = params
                    .ranges
                    .get(p)
                    .copied()
                    .unwrap_or((f64::MIN, f64::MAX));
                let next = (base + value).clamp(lo, hi);
                if params.values.get(p).is_some_and(|v| *v != next) {
                    params.values[p] = next;
                }
            }
            DriverOutput::Turn(part, channel) => {
                let Some(turns) = turns.as_deref_mut() else {
                    continue;
                };
                let next = base + value.to_radians();
                let at = turns.turns.iter().rposition(|t| t.part == part);
                let current = at.map(|i| channel_of(&turns.turns[i], channel));
                if current == Some(next) {
                    continue;
                }
                let i = at.unwrap_or_else(|| {
                    turns.turns.push(SceneTurn::unturned(part));
                    turns.turns.len() - 1
                });
                let turn = &mut turns.turns[i];
                match channel {
                    TurnChannel::Pitch => turn.pitch = next,
                    TurnChannel::Yaw => turn.yaw = next,
                    TurnChannel::Roll => turn.roll = next,
                }
            }
        }
    }
}

/// The range clamp of a root: into its [`SceneRange`] unless it derives.
pub fn range_clamp<'a>(
    range: Option<&'a SceneRange>,
    beyond: Option<&BeyondRange>,
) -> impl Fn(Orientation) -> Orientation + 'a {
    let derive = beyond.copied().unwrap_or_default() == BeyondRange::Derive;
    move |o| match range {
        Some(range) if !derive => range.0.clamp(o),
        _ => o,
    }
}

/// (Re)builds the [`PhysicsRig`] of every root with drivers whose space
/// or drivers changed.
pub fn build_physics_rigs(
    mut commands: Commands,
    roots: Query<
        (
            Entity,
            Ref<ModelSpace>,
            Ref<PhysicsDrivers>,
            Option<&SceneTurns>,
        ),
        With<ModelRoot>,
    >,
    shapes: Query<&Shape>,
) {
    for (root, model, drivers, declared) in &roots {
        if drivers.0.is_empty() || !(model.is_changed() || drivers.is_changed()) {
            continue;
        }
        let scene_to_space: Vec<(usize, usize)> = model
            .shapes
            .iter()
            .enumerate()
            .filter_map(|(i, e)| shapes.get(*e).ok().map(|s| (s.index, i)))
            .collect();
        let space_index = |s: usize| scene_to_space.iter().find(|(k, _)| *k == s).map(|p| p.1);
        let declared = declared.map_or(&[][..], |d| d.0.as_slice());
        let rig = PhysicsRig::build(&model, declared, &drivers.0, &space_index);
        commands.entity(root).insert(rig);
    }
}

/// The live drivers of a root the timeline does not play (on the root:
/// the timeline inserts it on roots whose parameters and turns it leaves
/// to the app).
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct LivePhysics {
    /// One per driver, once started.
    pub drivers: Vec<LiveDriver>,
    /// Seconds of the wind's keys played.
    pub time: f64,
}

/// What [`step_live_physics`] reads and writes on a root.
type LiveRoot<'a> = (
    (&'a PhysicsDrivers, &'a PhysicsRig, &'a mut LivePhysics),
    (
        &'a ModelOrientation,
        Option<&'a ModelRoll>,
        Option<&'a InstanceTranslation>,
    ),
    (Option<&'a mut ModelParameters>, Option<&'a mut PartTurns>),
    (
        Option<&'a SceneExpressions>,
        Option<&'a SceneTurns>,
        Option<&'a TurnBindings>,
    ),
    (
        Option<&'a SceneRange>,
        Option<&'a BeyondRange>,
        Option<&'a Name>,
    ),
);

/// Steps every live root's drivers by the frame's time from where its
/// points are now, and writes their outputs over the scene's values (a
/// parameter's rest, a part's declared turn).
pub fn step_live_physics(time: Option<Res<Time>>, mut roots: Query<LiveRoot, With<ModelRoot>>) {
    let Some(time) = time else {
        return;
    };
    let elapsed = time.delta_secs_f64();
    let mut points = Vec::new();
    for (
        (drivers, rig, mut live),
        (orientation, roll, translation),
        (mut parameters, mut turns),
        (expressions, declared, bindings),
        (range, beyond, name),
    ) in &mut roots
    {
        if live.drivers.len() != drivers.0.len() {
            live.drivers = drivers
                .0
                .iter()
                .map(|d| LiveDriver::new(d.params))
                .collect();
        }
        let clamp = range_clamp(range, beyond);
        let values = parameters.as_ref().map_or(&[][..], |p| p.values.as_slice());
        let pose = RigPose {
            orientation: orientation.0,
            roll: roll.map_or(0.0, |r| r.0),
            turns: turns.as_ref().map_or(&[][..], |t| t.turns.as_slice()),
            values,
            bindings: bindings.map_or(&[][..], |b| b.0.as_slice()),
            translation: translation.map_or(DVec2::ZERO, |t| t.0),
            clamp: &clamp,
        };
        rig.points_on_screen(&pose, &mut points);
        live.time += elapsed;
        let t = live.time;
        let mut outputs = Vec::with_capacity(points.len());
        for ((driver, live_driver), (at, frame_roll)) in
            drivers.0.iter().zip(live.drivers.iter_mut()).zip(&points)
        {
            if let Some(refused) = live_driver.advance(*at, driver.wind_at(t), elapsed)
                && refused.first
            {
                warn!(
                    "{}: physics {:?}: a step was refused ({:?}); the driver is back at rest (reported once)",
                    name.map_or("model", |n| n.as_str()),
                    driver.name,
                    refused.why
                );
            }
            outputs.push(live_driver.output(driver.map, *frame_roll));
        }
        let rests: Vec<f64> = expressions
            .map(|e| e.parameters.iter().map(|p| p.rest).collect())
            .unwrap_or_default();
        let declared = declared.map_or(&[][..], |d| d.0.as_slice());
        let bases = output_bases(&drivers.0, &rests, declared);
        write_outputs(
            &drivers.0,
            (&outputs, &bases),
            parameters.as_mut(),
            turns.as_mut(),
        );
    }
}
