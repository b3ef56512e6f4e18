//! Look-at with follow-through: a model turns towards a goal orientation,
//! one of its parts first (the head) and the rest after it (the body), each
//! a critically damped spring ([`crate::math::spring`]) stepped at a fixed
//! rate, so that a run is deterministic and the same at any frame rate.

use super::part_turns::PartTurns;
use super::{ModelOrientation, ModelRoot};
use crate::math::orientation::Orientation;
use crate::math::spring::{FixedSteps, Spring};
use bevy::prelude::*;

/// Turns the root it is on towards `goal`: the part `part` reaches it
/// with a lag of `part_lag` seconds, the whole model (its
/// [`ModelOrientation`]) with `body_lag`; the part's turn is the
/// difference, written into the root's [`PartTurns`].
#[derive(Component, Clone, Debug, PartialEq)]
#[require(LookAtState)]
pub struct LookAt {
    /// The orientation to face, (pitch, yaw) in degrees.
    pub goal: (f64, f64),
    /// The leading part's group path (one of the scene's parts).
    pub part: String,
    /// Seconds the part lags behind the goal (its spring's 1/ω).
    pub part_lag: f64,
    /// Seconds the body lags behind the goal.
    pub body_lag: f64,
}

impl LookAt {
    /// Part `part` leading by 0.12 s, the body following by 0.45 s.
    pub fn new(part: impl Into<String>) -> Self {
        Self {
            goal: (0.0, 0.0),
            part: part.into(),
            part_lag: 0.12,
            body_lag: 0.45,
        }
    }
}

/// The springs of a [`LookAt`] (pitch, yaw of the body and of the part,
/// degrees) and its fixed steps (computed).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct LookAtState {
    body: [Spring; 2],
    part: [Spring; 2],
    steps: FixedSteps,
    started: bool,
}

/// Steps of the look-at springs per second.
pub const LOOK_AT_RATE: f64 = 120.0;

impl Default for LookAtState {
    fn default() -> Self {
        Self {
            body: [Spring::default(); 2],
            part: [Spring::default(); 2],
            steps: FixedSteps::per_second(LOOK_AT_RATE),
            started: false,
        }
    }
}

impl LookAtState {
    /// Advances `elapsed` seconds towards `look`'s goal from `current`
    /// (the model's orientation, read once at the start); returns the
    /// body's (pitch, yaw) and the part's turn relative to it, degrees.
    pub fn advance(
        &mut self,
        look: &LookAt,
        current: Orientation,
        elapsed: f64,
    ) -> ((f64, f64), (f64, f64)) {
        if !self.started {
            let (p, y) = (current.pitch.to_degrees(), current.yaw.to_degrees());
            self.body = [Spring::at(p), Spring::at(y)];
            self.part = self.body;
            self.started = true;
        }
        let goal = [look.goal.0, look.goal.1];
        for _ in 0..self.steps.advance(elapsed) {
            for ((body, part), goal) in self.body.iter_mut().zip(&mut self.part).zip(goal) {
                body.step(goal, 1.0 / look.body_lag, self.steps.step);
                part.step(goal, 1.0 / look.part_lag, self.steps.step);
            }
        }
        let body = (self.body[0].value, self.body[1].value);
        let part = (self.part[0].value - body.0, self.part[1].value - body.1);
        (body, part)
    }
}

/// Steps every [`LookAt`] by the frame's time and writes the body's
/// orientation and the part's turn where they move.
pub fn follow_look_at(
    time: Option<Res<Time>>,
    mut roots: Query<
        (
            &LookAt,
            &mut LookAtState,
            &mut ModelOrientation,
            Option<&mut PartTurns>,
        ),
        With<ModelRoot>,
    >,
) {
    // An app without Bevy's clock (a bare model app) has nothing to step.
    let Some(time) = time else {
        return;
    };
    let elapsed = time.delta_secs_f64();
    for (look, mut state, mut orientation, turns) in &mut roots {
        let ((pitch, yaw), (part_pitch, part_yaw)) = state.advance(look, orientation.0, elapsed);
        let body = Orientation::from_degrees(pitch.clamp(-90.0, 90.0), yaw);
        if orientation.0 != body {
            orientation.0 = body;
        }
        if let Some(mut turns) = turns {
            let index = turns.parts.iter().position(|p| *p == look.part);
            let current = index.and_then(|i| turns.turns.iter().find(|t| t.part == i));
            let moved = current.is_none_or(|t| {
                (t.pitch - part_pitch.to_radians()).abs() > 1e-12
                    || (t.yaw - part_yaw.to_radians()).abs() > 1e-12
            });
            if index.is_some() && moved {
                let _ = turns.set(&look.part, part_pitch, part_yaw, 0.0);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_head_leads_the_body_catches_up_and_both_settle_on_the_goal() {
        let look = LookAt {
            goal: (10.0, 60.0),
            ..LookAt::new("Head")
        };
        let mut state = LookAtState::default();
        let (body, part) = state.advance(&look, Orientation::FRONT, 0.2);
        // After 0.2 s each has covered 1 − (1 + t/lag)·e^(−t/lag) of the
        // way from the front: the body 7 % (4.4° of 60°), the head 50 %.
        let share = |lag: f64| 1.0 - (1.0 + 0.2 / lag) * (-0.2 / lag).exp();
        assert!((body.1 - 60.0 * share(0.45)).abs() < 1e-9, "{body:?}");
        assert!(
            (body.1 + part.1 - 60.0 * share(0.12)).abs() < 1e-9,
            "{part:?}"
        );
        assert!((body.0 - 10.0 * share(0.45)).abs() < 1e-9);
        let (body, part) = state.advance(&look, Orientation::FRONT, 8.0);
        assert!((body.0 - 10.0).abs() < 1e-3 && (body.1 - 60.0).abs() < 1e-3);
        assert!(part.0.abs() < 1e-3 && part.1.abs() < 1e-3);
    }
}
