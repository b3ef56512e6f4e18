//! The Bevy side of live tracking: a [`TrackingSource`] on a model's root
//! binds its sockets to that instance, and [`LivePlugin`] poses it each
//! frame from the newest packets (after the timeline, before the pose).

use super::events::PacketCounts;
use super::face::TrackedFace;
use super::receiver::{Protocol, TrackingReceiver};
use super::rig::{LivePose, TrackingRig};
use crate::math::orientation::Orientation;
use crate::model::{
    ModelOrientation, ModelParameters, ModelRoll, ModelSystems, PartTurns, ReliefScene,
};
use crate::scene::SceneAsset;
use crate::timeline::{TimelineChannels, TimelineSystems};
use bevy::prelude::*;
use std::net::SocketAddr;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Live tracking's systems (in `Update`).
#[derive(SystemSet, Debug, Clone, PartialEq, Eq, Hash)]
pub enum LiveSystems {
    /// Drains the sockets and writes the pose into the models: after
    /// [`TimelineSystems::Apply`], before [`ModelSystems::Pose`].
    Apply,
}

/// Adds [`LiveSystems::Apply`].
pub struct LivePlugin;

impl Plugin for LivePlugin {
    fn build(&self, app: &mut App) {
        app.configure_sets(
            Update,
            LiveSystems::Apply
                .after(TimelineSystems::Apply)
                .before(ModelSystems::Pose),
        )
        .add_systems(Update, apply_tracking.in_set(LiveSystems::Apply));
    }
}

/// Sockets driving the model whose root holds it (with [`ReliefScene`]).
/// Insert [`TimelineChannels::NONE`] beside it, or the timeline's keys
/// fight the tracker (the constructor's bundle does).
#[derive(Component)]
pub struct TrackingSource {
    receivers: Vec<Mutex<TrackingReceiver>>,
    face: TrackedFace,
    rig: Option<TrackingRig>,
    /// The pose of the last frame, once tracking runs.
    pub pose: Option<LivePose>,
    /// Packet arrival → the frame that posed it, the last one.
    pub latency: Option<Duration>,
}

impl TrackingSource {
    /// Listens on each (address, protocol); the bundle to insert on a root.
    pub fn listen(sources: &[(SocketAddr, Protocol)]) -> std::io::Result<(Self, TimelineChannels)> {
        let receivers = sources
            .iter()
            .map(|&(a, p)| TrackingReceiver::bind(a, p).map(Mutex::new))
            .collect::<Result<_, _>>()?;
        Ok((
            Self {
                receivers,
                face: TrackedFace::default(),
                rig: None,
                pose: None,
                latency: None,
            },
            TimelineChannels::NONE,
        ))
    }

    /// The addresses listened on.
    pub fn addresses(&self) -> Vec<SocketAddr> {
        self.receivers
            .iter()
            .filter_map(|r| r.lock().ok().map(|r| r.address))
            .collect()
    }

    /// Every socket's counts, summed.
    pub fn counts(&self) -> PacketCounts {
        let mut total = PacketCounts::default();
        for r in &self.receivers {
            if let Ok(r) = r.lock() {
                total.add(&r.counts());
            }
        }
        total
    }

    /// Takes the packets waiting; whether any changed the face, and the
    /// newest one's arrival.
    fn take_packets(&mut self) -> (bool, Option<Instant>) {
        let (mut news, mut newest) = (false, None);
        for r in &self.receivers {
            let Ok(r) = r.lock() else { continue };
            for arrival in r.drain() {
                news |= self.face.apply(&arrival.events);
                newest = Some(arrival.at);
            }
        }
        (news, newest)
    }
}

fn apply_tracking(
    time: Res<Time>,
    scenes: Res<Assets<SceneAsset>>,
    mut roots: Query<(
        &ReliefScene,
        &mut TrackingSource,
        &mut ModelOrientation,
        &mut ModelRoll,
        Option<&mut ModelParameters>,
        Option<&mut PartTurns>,
    )>,
) {
    for (scene, mut source, mut orientation, mut roll, parameters, turns) in &mut roots {
        if source.rig.is_none() {
            let Some(asset) = scenes.get(&scene.0) else {
                continue;
            };
            source.rig = Some(TrackingRig::new(&asset.scene.def));
        }
        let (news, newest) = source.take_packets();
        let source = &mut *source;
        let Some(rig) = source.rig.as_mut() else {
            continue;
        };
        let pose = rig.step(&source.face, news, time.delta_secs_f64());
        write_pose(&pose, &mut orientation, &mut roll, parameters, turns);
        if let Some(at) = newest {
            source.latency = Some(at.elapsed());
        }
        source.pose = Some(pose);
    }
}

/// Writes `pose` into a root's components (only those that change, so
/// an unchanged pose costs no repose).
fn write_pose(
    pose: &LivePose,
    orientation: &mut Mut<ModelOrientation>,
    roll: &mut Mut<ModelRoll>,
    parameters: Option<Mut<ModelParameters>>,
    turns: Option<Mut<PartTurns>>,
) {
    let [yaw, pitch, r] = pose.head;
    match (&pose.part, turns) {
        (Some(part), Some(mut turns)) => {
            let _ = turns.set(part, pitch, yaw, r);
            if let Some([body_yaw, body_pitch]) = pose.body {
                let body = Orientation::from_degrees(body_pitch.clamp(-90.0, 90.0), body_yaw);
                orientation.set_if_neq(ModelOrientation(body));
            }
        }
        _ => {
            orientation.set_if_neq(ModelOrientation(Orientation::from_degrees(pitch, yaw)));
            roll.set_if_neq(ModelRoll(r.to_radians()));
        }
    }
    if let Some(mut parameters) = parameters {
        for (name, value) in &pose.parameters {
            if parameters.get(name) != Some(*value) {
                let _ = parameters.set(name, *value);
            }
        }
    }
}
