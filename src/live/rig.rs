//! The scene's `tracking` bindings applied to a tracked face, frame by
//! frame: each head angle and parameter mapped ([`RangeMap`]), smoothed
//! ([`OneEuro`]), and on tracking loss held for `loss.hold` seconds, then
//! eased to rest over `loss.ease` (smoothstep), then at rest.

use super::face::TrackedFace;
use crate::math::one_euro::OneEuro;
use crate::math::orientation::Orientation;
use crate::math::tracking_map::RangeMap;
use crate::model::look_at::{LookAt, LookAtState};
use crate::scene::format::{AxisBindingDef, SceneDef, SmoothingDef, TrackingDef};

/// Seconds without a packet still reported as tracking (packets come at
/// 30–60 per second; a short gap is no loss).
pub const TRACKING_GAP: f64 = 0.1;

/// Where the tracking stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackingStatus {
    /// Nothing received yet: the model at rest.
    Waiting,
    /// Packets arriving.
    Tracking,
    /// No packet lately: the last pose held.
    Holding,
    /// Easing from the last pose to rest.
    Easing,
    /// Lost: at rest.
    Lost,
}

impl TrackingStatus {
    /// Its word on screen and in logs.
    pub fn name(self) -> &'static str {
        match self {
            TrackingStatus::Waiting => "waiting",
            TrackingStatus::Tracking => "tracking",
            TrackingStatus::Holding => "lost: holding",
            TrackingStatus::Easing => "lost: easing to rest",
            TrackingStatus::Lost => "lost: at rest",
        }
    }
}

/// The pose the rig gives for one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct LivePose {
    /// Yaw, pitch and roll, degrees: of the model, or of `part`'s turn
    /// on the body.
    pub head: [f64; 3],
    /// The part the head turns, if not the model.
    pub part: Option<String>,
    /// With a `part`: the body's (the model's) yaw and pitch, degrees,
    /// following the head with the look-at spring ([`LookAt`]).
    pub body: Option<[f64; 2]>,
    /// Each bound parameter's value, by name.
    pub parameters: Vec<(String, f64)>,
    /// Where the tracking stands.
    pub status: TrackingStatus,
}

/// One mapped, smoothed channel.
#[derive(Clone, Debug)]
struct Channel {
    map: RangeMap,
    filter: Option<OneEuro>,
    rest: f64,
    clamp: (f64, f64),
    /// The last value given while tracked (held on loss).
    held: f64,
}

impl Channel {
    fn new(map: RangeMap, smoothing: &SmoothingDef, rest: f64, clamp: (f64, f64)) -> Self {
        Self {
            map,
            filter: smoothing.settings().map(OneEuro::new),
            rest,
            clamp,
            held: rest,
        }
    }

    /// Follows raw input `x` (if any) for a frame of `dt` s.
    fn track(&mut self, x: Option<f64>, dt: f64) {
        let Some(target) = x.and_then(|x| self.map.apply(x)) else {
            return;
        };
        let y = match &mut self.filter {
            Some(f) => f.filter(target, dt),
            None => target,
        };
        self.held = y.clamp(
            self.clamp.0.min(self.clamp.1),
            self.clamp.0.max(self.clamp.1),
        );
    }

    /// Restarts the filter from what is shown, `shown`.
    fn resume_from(&mut self, shown: f64) {
        if let Some(f) = &mut self.filter {
            f.reset();
            f.filter(shown, 1.0);
        }
        self.held = shown;
    }

    fn eased(&self, e: f64) -> f64 {
        self.held + (self.rest - self.held) * e
    }
}

/// A parameter's channel and what feeds it.
#[derive(Clone, Debug)]
struct ParameterChannel {
    name: String,
    sources: Vec<String>,
    channel: Channel,
}

/// The default bindings of parameters by their name (lower case): the
/// sources tried, first found first (OpenSeeFace's names, VRM 0's, ARKit's).
const DEFAULT_SOURCES: &[(&[&str], &[&str])] = &[
    (&["blink", "eyes_closed"], &["blink", "eyeblinkleft"]),
    (
        &["mouth_open", "mouthopen", "jaw_open", "jawopen"],
        &["mouth_open", "a", "aa", "jawopen"],
    ),
    (&["smile", "joy"], &["joy", "happy", "mouthsmileleft"]),
    (
        &["mouth_wide"],
        &["mouth_wide", "i", "ih", "mouthstretchleft"],
    ),
];

/// Bindings and state.
#[derive(Clone, Debug)]
pub struct TrackingRig {
    part: Option<String>,
    /// With a part: the look-at springs (head leading, body following).
    look: Option<(LookAt, LookAtState)>,
    axes: [Option<Channel>; 3],
    parameters: Vec<ParameterChannel>,
    hold: f64,
    ease: f64,
    /// Seconds since the last news; `None` before the first.
    since: Option<f64>,
    /// The ease reached when the last frame was shown (0: none).
    shown_ease: f64,
}

impl TrackingRig {
    /// The rig of a validated `scene` (its `tracking`, or the defaults).
    pub fn new(scene: &SceneDef) -> Self {
        let default = TrackingDef::default();
        let def = scene.tracking.as_ref().unwrap_or(&default);
        let axis = |a: &AxisBindingDef| {
            a.enabled.then(|| {
                let map = RangeMap {
                    input: a.input,
                    output: a.output,
                    invert: a.invert,
                };
                let smoothing = a.smoothing.as_ref().unwrap_or(&def.smoothing);
                Channel::new(map, smoothing, 0.0, a.output)
            })
        };
        let head = &def.head;
        let axes = [axis(&head.yaw), axis(&head.pitch), axis(&head.roll)];
        let mut parameters = Vec::new();
        for p in &scene.parameters {
            let explicit = def.parameters.iter().filter(|b| b.parameter == p.name);
            let mut bound = false;
            for b in explicit {
                bound = true;
                let map = RangeMap {
                    input: b.input,
                    output: b.output.unwrap_or((p.rest, p.max)),
                    invert: b.invert,
                };
                let smoothing = b.smoothing.as_ref().unwrap_or(&def.parameter_smoothing);
                parameters.push(ParameterChannel {
                    name: p.name.clone(),
                    sources: vec![b.source.trim().to_ascii_lowercase()],
                    channel: Channel::new(map, smoothing, p.rest, (p.min, p.max)),
                });
            }
            let lower = p.name.to_ascii_lowercase();
            let by_name = DEFAULT_SOURCES
                .iter()
                .find(|(names, _)| names.contains(&lower.as_str()));
            if let (false, true, Some((_, sources))) = (bound, def.parameters.is_empty(), by_name) {
                let map = RangeMap {
                    input: (0.0, 1.0),
                    output: (p.rest, p.max),
                    invert: false,
                };
                parameters.push(ParameterChannel {
                    name: p.name.clone(),
                    sources: sources.iter().map(|s| s.to_string()).collect(),
                    channel: Channel::new(map, &def.parameter_smoothing, p.rest, (p.min, p.max)),
                });
            }
        }
        Self {
            part: head.part.clone(),
            look: head
                .part
                .as_ref()
                .map(|p| (LookAt::new(p.clone()), LookAtState::default())),
            axes,
            parameters,
            hold: def.loss.hold,
            ease: def.loss.ease,
            since: None,
            shown_ease: 0.0,
        }
    }

    /// The parameters bound, by name, in the scene's order.
    pub fn parameter_names(&self) -> Vec<&str> {
        self.parameters.iter().map(|p| p.name.as_str()).collect()
    }

    /// Steps a frame of `dt` seconds; `news` says whether `face` changed
    /// since the last frame.
    pub fn step(&mut self, face: &TrackedFace, news: bool, dt: f64) -> LivePose {
        let dt = if dt.is_finite() && dt > 0.0 {
            dt
        } else {
            1.0 / 60.0
        };
        if news {
            if self.shown_ease > 0.0 {
                // Back from a loss: start from what is shown, not a jump.
                let e = self.shown_ease;
                for c in self.channels_mut() {
                    let shown = c.eased(e);
                    c.resume_from(shown);
                }
            }
            self.since = Some(0.0);
        } else if let Some(s) = &mut self.since {
            *s += dt;
        }
        let status = match self.since {
            None => TrackingStatus::Waiting,
            Some(s) if s <= TRACKING_GAP.min(self.hold) => TrackingStatus::Tracking,
            Some(s) if s <= self.hold => TrackingStatus::Holding,
            Some(s) if s < self.hold + self.ease => TrackingStatus::Easing,
            Some(_) => TrackingStatus::Lost,
        };
        if matches!(status, TrackingStatus::Tracking | TrackingStatus::Holding) {
            let head = face.head;
            let raw = [
                head.map(|h| h.yaw),
                head.map(|h| h.pitch),
                head.map(|h| h.roll),
            ];
            for (axis, x) in self.axes.iter_mut().zip(raw) {
                if let Some(axis) = axis {
                    axis.track(x, dt);
                }
            }
            for p in &mut self.parameters {
                p.channel.track(face.blend(&p.sources), dt);
            }
        }
        let e = match (status, self.since) {
            (TrackingStatus::Easing, Some(s)) => smoothstep((s - self.hold) / self.ease.max(1e-9)),
            (TrackingStatus::Lost, _) => 1.0,
            _ => 0.0,
        };
        self.shown_ease = e;
        let mut head = [0, 1, 2].map(|k| self.axes[k].as_ref().map_or(0.0, |a| a.eased(e)));
        // A part: the tracked angles are the look's goal; the head (the
        // part) leads, the body follows, the part's turn is the difference.
        let body = self.look.as_mut().map(|(look, state)| {
            look.goal = (head[1], head[0]);
            let ((body_pitch, body_yaw), (pitch, yaw)) =
                state.advance(look, Orientation::FRONT, dt);
            (head[0], head[1]) = (yaw, pitch);
            [body_yaw, body_pitch]
        });
        LivePose {
            head,
            part: self.part.clone(),
            body,
            parameters: self
                .parameters
                .iter()
                .map(|p| (p.name.clone(), p.channel.eased(e)))
                .collect(),
            status,
        }
    }

    fn channels_mut(&mut self) -> impl Iterator<Item = &mut Channel> {
        self.axes
            .iter_mut()
            .flatten()
            .chain(self.parameters.iter_mut().map(|p| &mut p.channel))
    }
}

/// 3u² − 2u³ of `u` clamped to [0, 1].
fn smoothstep(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::live::events::TrackEvent;
    use crate::math::tracking_map::HeadAngles;
    use crate::scene::format::LossDef;

    const DT: f64 = 1.0 / 60.0;

    fn scene() -> SceneDef {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/assets/scenes/expressions.scene.ron"
        ))
        .unwrap();
        crate::scene::parse_scene(&text, "expressions.scene.ron")
            .unwrap()
            .def
    }

    fn face(yaw: f64, blink: f64) -> TrackedFace {
        let mut f = TrackedFace::default();
        f.apply(&[
            TrackEvent::Head(HeadAngles {
                yaw,
                pitch: 0.0,
                roll: 0.0,
            }),
            TrackEvent::Blend("Blink".into(), blink),
            TrackEvent::ApplyBlends,
        ]);
        f
    }

    #[test]
    fn the_defaults_bind_the_head_and_the_parameters_found_by_name() {
        let rig = TrackingRig::new(&scene());
        assert_eq!(rig.parameter_names(), vec!["mouth_open", "blink", "smile"]);
    }

    #[test]
    fn a_held_input_is_reached_then_held_then_eased_to_rest() {
        let mut def = scene();
        def.tracking = Some(TrackingDef {
            loss: LossDef {
                hold: 0.5,
                ease: 1.0,
            },
            ..Default::default()
        });
        let mut rig = TrackingRig::new(&def);
        let f = face(70.0, 1.0);
        let mut pose = rig.step(&f, true, DT);
        for _ in 0..120 {
            pose = rig.step(&f, true, DT);
        }
        assert!((pose.head[0] - 70.0).abs() < 0.01, "{pose:?}");
        assert_eq!(pose.status, TrackingStatus::Tracking);
        let blink = |p: &LivePose| p.parameters.iter().find(|(n, _)| n == "blink").unwrap().1;
        assert!((blink(&pose) - 1.0).abs() < 0.01);
        // 0.45 s without news: held.
        for _ in 0..27 {
            pose = rig.step(&f, false, DT);
        }
        assert_eq!(pose.status, TrackingStatus::Holding);
        assert!((pose.head[0] - 70.0).abs() < 0.01);
        // 1 s without news, half-way through the ease: half-way to rest.
        for _ in 0..33 {
            pose = rig.step(&f, false, DT);
        }
        assert_eq!(pose.status, TrackingStatus::Easing);
        assert!((pose.head[0] - 35.0).abs() < 2.0, "{pose:?}");
        for _ in 0..40 {
            pose = rig.step(&f, false, DT);
        }
        assert_eq!(pose.status, TrackingStatus::Lost);
        assert_eq!(pose.head[0], 0.0);
        assert_eq!(blink(&pose), 0.0);
        // Back: from rest through the filter, not a jump to 70°.
        pose = rig.step(&f, true, DT);
        assert!(pose.head[0] > 0.0 && pose.head[0] < 50.0, "{pose:?}");
        assert_eq!(pose.status, TrackingStatus::Tracking);
    }

    #[test]
    fn an_explicit_binding_maps_inverts_and_clamps_to_the_parameter() {
        let mut def = scene();
        def.tracking = Some(TrackingDef {
            parameters: vec![crate::scene::format::ParameterBindingDef {
                parameter: "blink".into(),
                source: "eye_l".into(),
                input: (0.2, 0.8),
                output: None,
                invert: true,
                smoothing: Some(SmoothingDef::Off),
            }],
            ..Default::default()
        });
        let mut rig = TrackingRig::new(&def);
        assert_eq!(rig.parameter_names(), vec!["blink"]);
        let mut f = TrackedFace::default();
        for (open, want) in [(0.8, 0.0), (0.5, 0.5), (0.0, 1.0), (5.0, 0.0)] {
            f.apply(&[
                TrackEvent::Blend("eye_l".into(), open),
                TrackEvent::ApplyBlends,
            ]);
            let pose = rig.step(&f, true, DT);
            assert!(
                (pose.parameters[0].1 - want).abs() < 1e-9,
                "{open}: {pose:?}"
            );
        }
    }
}
