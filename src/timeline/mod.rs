//! The timeline in the app: the scene's keys (see [`crate::math::timeline`])
//! drive each model's orientation and light from the [`SceneTime`].
//!
//! Whoever owns the clock sets [`SceneTime`]: playback (wall-clock seconds
//! while [`Playback::playing`]), a scrub, or the headless renderer (frame n
//! at n / fps). Whenever the time or the keys change, [`apply_timeline`]
//! writes the keyed channels (pitch, yaw, roll, light direction) into the model;
//! channels without keys keep what the user set. The same systems run in
//! the viewer, the editor and headless, so a frame depends on its time only.

use crate::math::orientation::Orientation;
use crate::math::part_turn::SceneTurn;
use crate::math::timeline::{frame_count, frame_time, sample_direction, sample_track, sample_yaw};
use crate::model::{ModelOrientation, ModelParameters, ModelRoll, ModelSystems, PartTurns};
use crate::model::{SceneLight, ScenePaintOrder, SceneTimeline, SceneTurns};
use crate::scene::format::TimelineDef;
use crate::view::SceneTime;
use bevy::math::DVec3;
use bevy::platform::collections::HashMap;
use bevy::prelude::*;
use follow_through::{FollowBase, followed_turns};

pub mod follow_through;
pub mod physics;
pub mod physics_apply;

/// The keyed channels of a timeline at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TimelineSample {
    /// Pitch, degrees, when the pitch track has keys.
    pub pitch: Option<f64>,
    /// Yaw, degrees (unwrapped), when the yaw track has keys.
    pub yaw: Option<f64>,
    /// Roll, degrees, when the roll track has keys.
    pub roll: Option<f64>,
    /// Unit light direction, when the light track has keys.
    pub light: Option<DVec3>,
}

/// Every keyed parameter's value at time `t`, as (name, value), in the
/// timeline's order.
pub fn sample_parameters(timeline: &TimelineDef, t: f64) -> impl Iterator<Item = (&str, f64)> {
    timeline
        .parameters
        .iter()
        .filter_map(move |(name, keys)| sample_track(keys, t).map(|v| (name, v)))
}

/// `timeline`'s channels at time `t` seconds.
pub fn sample_timeline(timeline: &TimelineDef, t: f64) -> TimelineSample {
    TimelineSample {
        pitch: sample_track(&timeline.pitch, t),
        yaw: sample_yaw(&timeline.yaw, t),
        roll: sample_track(&timeline.roll, t),
        light: sample_direction(&timeline.light, t),
    }
}

/// Writes the keyed channels of every part's turn at time `t` into
/// `turns` (a part not turned yet is added, its pivot the default),
/// only where a value moves.
pub fn apply_turn_keys(timeline: &TimelineDef, t: f64, turns: &mut Mut<PartTurns>) {
    for (part, keys) in timeline.turns.iter() {
        let Some(index) = turns_part_index(turns, part) else {
            continue;
        };
        let channels = [
            sample_track(&keys.pitch, t),
            sample_track(&keys.yaw, t),
            sample_track(&keys.roll, t),
        ];
        let found = turns.turns.iter().position(|r| r.part == index);
        let current = found
            .map(|i| turns.turns[i])
            .unwrap_or(SceneTurn::unturned(index));
        let mut next = current;
        if let Some(v) = channels[0] {
            next.pitch = v.to_radians();
        }
        if let Some(v) = channels[1] {
            next.yaw = v.to_radians();
        }
        if let Some(v) = channels[2] {
            next.roll = v.to_radians();
        }
        match found {
            Some(i) if next != current => turns.turns[i] = next,
            None => turns.turns.push(next),
            _ => {}
        }
    }
}

/// Writes the follow-through's turns (part index, degrees) into `turns`,
/// only where one moves.
fn apply_followed_turns(followed: &[(usize, [f64; 3])], turns: &mut Mut<PartTurns>) {
    for &(part, [pitch, yaw, roll]) in followed {
        let radians = [pitch, yaw, roll].map(f64::to_radians);
        let at = turns.turns.iter().position(|t| t.part == part);
        match at {
            Some(i) => {
                if turns.turns[i].angles() != radians {
                    turns.turns[i].set_angles(radians);
                }
            }
            None => turns.turns.push(SceneTurn::new(part, radians, None)),
        }
    }
}

/// The index of `part` among the scene's parts, as the turns hold them:
/// carried by the root's `PartTurns::parts`.
fn turns_part_index(turns: &PartTurns, part: &str) -> Option<usize> {
    turns.parts.iter().position(|p| p == part)
}

/// Whether `timeline` keys anything.
pub fn is_animated(timeline: &TimelineDef) -> bool {
    !(timeline.pitch.is_empty()
        && timeline.yaw.is_empty()
        && timeline.roll.is_empty()
        && timeline.light.is_empty()
        && timeline.parameters.iter().all(|(_, keys)| keys.is_empty())
        && timeline
            .turns
            .iter()
            .all(|(_, t)| t.pitch.is_empty() && t.yaw.is_empty() && t.roll.is_empty()))
}

/// Frames of `timeline` (see [`frame_count`]).
pub fn timeline_frames(timeline: &TimelineDef) -> u32 {
    frame_count(timeline.duration, timeline.fps)
}

/// Who drives the clock.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct Playback {
    /// Advance [`SceneTime`] by the wall clock every frame.
    pub playing: bool,
    /// At the end, start again (else stop at the end).
    pub looping: bool,
    /// Let the timeline set the models' orientation and light. Off for
    /// renders that pose the model themselves (`relief render --orbit`).
    pub drives_model: bool,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            playing: false,
            looping: true,
            drives_model: true,
        }
    }
}

impl Playback {
    /// Plays or pauses; returns the time to start from when playing is
    /// asked for at (or past) the end, `duration`.
    pub fn toggle(&mut self, time: f64, duration: f64) -> Option<f64> {
        let restart = (!self.playing && time >= duration).then_some(0.0);
        self.playing = !self.playing;
        restart
    }
}

/// The time `step` frames on from the frame nearest `time` (back when
/// negative), kept within `timeline`'s frames.
pub fn stepped_time(timeline: &TimelineDef, time: f64, step: i64) -> f64 {
    let last = i64::from(timeline_frames(timeline) - 1);
    let frame = (time * timeline.fps).round() as i64 + step;
    frame_time(frame.clamp(0, last) as u32, timeline.fps)
}

/// The timeline's systems, in `Update` before the model is posed.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TimelineSystems {
    /// Advances the clock while playing.
    Advance,
    /// Writes the keyed channels into the models.
    Apply,
}

/// Playback and the timeline's hold on the models.
pub struct TimelinePlugin;

impl Plugin for TimelinePlugin {
    fn build(&self, app: &mut App) {
        app.init_resource::<Playback>()
            .configure_sets(
                Update,
                (TimelineSystems::Advance, TimelineSystems::Apply)
                    .chain()
                    .before(ModelSystems::Pose),
            )
            .add_systems(
                Update,
                (
                    advance_playback.in_set(TimelineSystems::Advance),
                    apply_timeline.in_set(TimelineSystems::Apply),
                    // Over the keyed turns and parameters, once the space is built.
                    physics_apply::apply_timeline_physics
                        .in_set(TimelineSystems::Apply)
                        .after(apply_timeline)
                        .after(ModelSystems::BuildSpace),
                ),
            );
    }
}

/// The time `elapsed` seconds after `time` on a timeline `duration` long:
/// wrapped when looping, else held at the end (then `false`: stop).
pub fn advance_time(time: f64, elapsed: f64, duration: f64, looping: bool) -> (f64, bool) {
    let next = time + elapsed;
    if duration <= 0.0 {
        return (0.0, false);
    }
    if next < duration {
        (next, true)
    } else if looping {
        (next.rem_euclid(duration), true)
    } else {
        (duration, false)
    }
}

/// While playing, moves the scene time on by the frame's wall-clock time
/// (the timeline of the first animated root sets the length).
pub fn advance_playback(
    mut playback: ResMut<Playback>,
    mut time: ResMut<SceneTime>,
    clock: Option<Res<Time<Real>>>,
    timelines: Query<&SceneTimeline>,
) {
    let Some(clock) = clock.filter(|_| playback.playing) else {
        return;
    };
    let duration = timelines
        .iter()
        .find(|t| is_animated(&t.0))
        .map_or(0.0, |t| t.0.duration);
    let (next, still) = advance_time(time.0, clock.delta_secs_f64(), duration, playback.looping);
    time.0 = next;
    if !still {
        playback.playing = false;
    }
}

/// The channels of its scene's timeline that pose one model, on its root.
///
/// A root without one is posed by every channel: the viewer, the editor
/// and headless renders play the scene as it was keyed. An instance an app
/// draws ([`crate::render::model_image::spawn_model_image`]) carries
/// [`TimelineChannels::NONE`]: the app turns it, lights it, sets its
/// parameters and turns its parts, and the timeline (yaw 0 at its start,
/// say) does not undo that unless the app asks for channels back.
#[derive(Component, Clone, Copy, Debug, PartialEq, Eq)]
pub struct TimelineChannels {
    /// Pitch, yaw and roll of the model.
    pub orientation: bool,
    /// The light's direction.
    pub light: bool,
    /// The expression parameters' keys.
    pub parameters: bool,
    /// The parts' turn keys and their follow-through.
    pub turns: bool,
}

impl TimelineChannels {
    /// Every channel: the model plays its timeline.
    pub const ALL: Self = Self {
        orientation: true,
        light: true,
        parameters: true,
        turns: true,
    };
    /// No channel: the app poses the model alone.
    pub const NONE: Self = Self {
        orientation: false,
        light: false,
        parameters: false,
        turns: false,
    };
}

impl Default for TimelineChannels {
    fn default() -> Self {
        Self::ALL
    }
}

/// What the timeline writes on one root, by channel.
type TimelineRoot<'a> = (
    Entity,
    Ref<'a, SceneTimeline>,
    &'a mut ModelOrientation,
    &'a mut ModelRoll,
    &'a mut SceneLight,
    Option<&'a mut ModelParameters>,
    Option<&'a mut PartTurns>,
    (
        Option<&'a ScenePaintOrder>,
        Option<Ref<'a, SceneTurns>>,
        Option<&'a TimelineChannels>,
    ),
);

/// Writes every animated root's keyed channels (those its
/// [`TimelineChannels`] lets through) when the time or its keys changed
/// (keys re-inserted unchanged, as when an edit respawns the scene, leave
/// the model alone).
pub fn apply_timeline(
    time: Res<SceneTime>,
    playback: Res<Playback>,
    mut roots: Query<TimelineRoot>,
    mut applied: Local<HashMap<Entity, (TimelineDef, Vec<SceneTurn>)>>,
) {
    if !playback.drives_model {
        return;
    }
    for (
        root,
        timeline,
        mut orientation,
        mut roll,
        mut light,
        parameters,
        turns,
        (paint, declared, channels),
    ) in &mut roots
    {
        let channels = channels.copied().unwrap_or_default();
        if channels == TimelineChannels::NONE {
            continue;
        }
        // Keys (or the scene's own turns, a lagged part's goal) re-inserted
        // unchanged, as by a respawn, are no reason to pose the model.
        let scene_turns = declared.as_ref().map_or(&[][..], |d| d.0.as_slice());
        let keys_changed = (timeline.is_changed()
            || declared.as_ref().is_some_and(|d| d.is_changed()))
            && applied
                .get(&root)
                .is_none_or(|(keys, turns)| *keys != timeline.0 || turns != scene_turns);
        if !(time.is_changed() || keys_changed) || !is_animated(&timeline.0) {
            continue;
        }
        if let Some(mut parameters) = parameters.filter(|_| channels.parameters) {
            apply_parameter_keys(&timeline.0, time.0, &mut parameters);
        }
        if let Some(mut turns) = turns.filter(|_| channels.turns) {
            apply_turn_keys(&timeline.0, time.0, &mut turns);
            let model = [orientation.0.pitch, orientation.0.yaw, roll.0].map(f64::to_degrees);
            let parents = paint.map_or(&[][..], |p| p.0.part_parents.as_slice());
            let declared = declared.as_deref().map_or(&[][..], |d| d.0.as_slice());
            apply_follow_through(&timeline.0, time.0, (model, parents, declared), &mut turns);
        }
        applied.insert(root, (timeline.0.clone(), scene_turns.to_vec()));
        let sample = sample_timeline(&timeline.0, time.0);
        if channels.orientation {
            apply_orientation_keys(&sample, &mut orientation, &mut roll);
        }
        if let Some(d) = sample.light.filter(|_| channels.light) {
            let direction = (d.x, d.y, d.z);
            if light.0.direction != direction {
                light.0.direction = direction;
            }
        }
    }
}

/// Writes every keyed parameter's value at `t`, only where one moves, so
/// a still parameter re-poses nothing.
fn apply_parameter_keys(timeline: &TimelineDef, t: f64, parameters: &mut Mut<ModelParameters>) {
    for (name, value) in sample_parameters(timeline, t) {
        if let Ok(i) = parameters.index(name)
            && parameters.values[i] != value
        {
            parameters.values[i] = value;
        }
    }
}

/// Writes the lagged parts' turns at `t` into `turns`, from the model's
/// (pitch, yaw, roll) in degrees, the parts' parents and the scene's own
/// turns (`base`).
fn apply_follow_through(
    timeline: &TimelineDef,
    t: f64,
    (model, parents, scene_turns): ([f64; 3], &[Option<usize>], &[SceneTurn]),
    turns: &mut Mut<PartTurns>,
) {
    let declared: Vec<(usize, [f64; 3])> = scene_turns
        .iter()
        .map(|r| (r.part, [r.pitch, r.yaw, r.roll].map(f64::to_degrees)))
        .collect();
    let base = FollowBase {
        parts: &turns.parts,
        parents,
        model,
        declared: &declared,
    };
    let followed = followed_turns(timeline, &base, t);
    apply_followed_turns(&followed, turns);
}

/// Writes the keyed pitch, yaw and roll of `sample`, only where they move;
/// a channel without keys keeps what the user set.
fn apply_orientation_keys(
    sample: &TimelineSample,
    orientation: &mut Mut<ModelOrientation>,
    roll: &mut Mut<ModelRoll>,
) {
    let current = orientation.0;
    let pitch = sample.pitch.unwrap_or(current.pitch.to_degrees());
    let yaw = sample.yaw.unwrap_or(current.yaw.to_degrees());
    let keyed = Orientation::from_degrees(pitch, yaw);
    if (sample.pitch.is_some() || sample.yaw.is_some()) && keyed != current {
        orientation.0 = keyed;
    }
    if let Some(r) = sample.roll.map(f64::to_radians)
        && roll.0 != r
    {
        roll.0 = r;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toggling_at_the_end_restarts_and_steps_stay_within_the_frames() {
        let mut playback = Playback::default();
        assert_eq!(playback.toggle(4.0, 4.0), Some(0.0));
        assert!(playback.playing);
        assert_eq!(playback.toggle(2.0, 4.0), None);
        assert!(!playback.playing);
        assert_eq!(playback.toggle(1.0, 4.0), None);
        let timeline = TimelineDef {
            fps: 24.0,
            duration: 4.0,
            ..Default::default()
        };
        assert_eq!(stepped_time(&timeline, 1.0, 1), 25.0 / 24.0);
        assert_eq!(stepped_time(&timeline, 0.0, -1), 0.0);
        assert_eq!(stepped_time(&timeline, 3.99, 1), 95.0 / 24.0);
    }

    #[test]
    fn playback_wraps_when_looping_and_stops_at_the_end_otherwise() {
        assert_eq!(advance_time(1.0, 0.5, 4.0, true), (1.5, true));
        assert_eq!(advance_time(3.75, 0.5, 4.0, true), (0.25, true));
        assert_eq!(advance_time(3.75, 0.5, 4.0, false), (4.0, false));
        assert_eq!(advance_time(0.0, 0.5, 0.0, true), (0.0, false));
    }
}
