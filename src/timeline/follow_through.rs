//! Follow-through on the timeline: a part whose turn keys have a `lag`
//! trails its parent's turn (a head that arrives after the body).
//!
//! Every part has an absolute orientation `a = (pitch, yaw, roll)`, in
//! degrees: its parent's (the model's for a top-level part) plus its turn.
//! A lagged part's `a(t)` follows its goal `g(t) = a_parent(t) + k(t)`, with
//! `k` its keyed turn (or the scene's where a channel has no keys), as the
//! critically damped spring of [`crate::math::spring`] with `ω = 1 / lag`:
//! at rest on `g(0)` at time 0, stepped [`FOLLOW_RATE`] times a second with
//! the goal held at its value at the step's start, the last step cut to
//! reach `t` (in practice from [`MEMORY_LAGS`] lags before `t`, which
//! gives the same to 10⁻²⁰ of a degree). Its turn is then `a(t) − a_parent(t)`. A frame therefore
//! depends on its time only (scrubbing and rendering frame n agree), and a
//! parent that lags itself is followed as it lags. After one lag a part
//! has covered 26 % of a sudden turn of its parent, after three 80 %.

use crate::math::spring::Spring;
use crate::math::timeline::{sample_track, sample_yaw};
use crate::scene::format::{MAX_TURN_LAG, TimelineDef, TurnKeysDef};

/// Steps of the follow-through springs per second.
pub const FOLLOW_RATE: f64 = 120.0;

/// How far back, in lags, a spring remembers: what it did earlier moves
/// it by under (1 + 60)·e^(−60) ≈ 10⁻²⁴ of the distance, so stepping from
/// 60 lags before a frame gives the frame from time 0, and a long timeline
/// costs no more per frame than a short one.
pub const MEMORY_LAGS: f64 = 60.0;

/// What the timeline does not key: where the parts and the model sit.
#[derive(Clone, Copy, Debug)]
pub struct FollowBase<'a> {
    /// The scene's parts (group paths), by index.
    pub parts: &'a [String],
    /// Each part's enclosing part, by index.
    pub parents: &'a [Option<usize>],
    /// The model's (pitch, yaw, roll), degrees, for the channels the
    /// timeline does not key.
    pub model: [f64; 3],
    /// The scene's turns (part index, (pitch, yaw, roll) degrees), for the
    /// channels a part's keys do not key.
    pub declared: &'a [(usize, [f64; 3])],
}

/// The turn, (pitch, yaw, roll) in degrees relative to its parent, at time
/// `t` of every part whose keys in `timeline` have a lag, by part index;
/// empty when none has.
pub fn followed_turns(timeline: &TimelineDef, base: &FollowBase, t: f64) -> Vec<(usize, [f64; 3])> {
    let count = base.parts.len().min(base.parents.len());
    let keys: Vec<Option<&TurnKeysDef>> = base.parts[..count]
        .iter()
        .map(|name| timeline.turns.get(name))
        .collect();
    let lags: Vec<Option<f64>> = keys
        .iter()
        .map(|k| {
            k.map(|k| k.lag)
                .filter(|lag| lag.is_finite() && *lag > 0.0)
                .map(|lag| lag.min(MAX_TURN_LAG))
        })
        .collect();
    if lags.iter().all(Option::is_none) {
        return Vec::new();
    }
    let mut parts = Orienter {
        timeline,
        base,
        keys,
        order: parents_first(base.parents, count),
        absolute: vec![[0.0; 3]; count],
        goals: vec![[0.0; 3]; count],
    };
    let h = 1.0 / FOLLOW_RATE;
    let t = if t.is_finite() { t.max(0.0) } else { 0.0 };
    // At rest on the goal at time 0, or — the same to within
    // (1 + 60)·e^(−60) of the distance then — [`MEMORY_LAGS`] of the
    // longest lag before `t`, on the steps' grid.
    let longest = lags.iter().flatten().fold(0.0, |a: f64, &b| a.max(b));
    let first = ((t - MEMORY_LAGS * longest).max(0.0) * FOLLOW_RATE).floor() as u64;
    parts.orient(first as f64 * h, &[]);
    let mut springs: Vec<Option<[Spring; 3]>> = lags
        .iter()
        .zip(&parts.goals)
        .map(|(lag, goal)| lag.map(|_| goal.map(Spring::at)))
        .collect();
    let whole = ((t * FOLLOW_RATE + 1e-9).floor() as u64).max(first);
    let last = (whole as f64 * h, t - whole as f64 * h);
    let steps = (first..whole)
        .map(|k| (k as f64 * h, h))
        .chain(std::iter::once(last).filter(|(_, dt)| *dt > 1e-12));
    for (start, dt) in steps {
        parts.orient(start, &springs);
        for ((spring, lag), goal) in springs.iter_mut().zip(&lags).zip(&parts.goals) {
            if let (Some(spring), Some(lag)) = (spring, lag) {
                for (s, g) in spring.iter_mut().zip(goal) {
                    s.step(*g, 1.0 / lag, dt);
                }
            }
        }
    }
    parts.orient(t, &springs);
    let model = model_at(timeline, base, t);
    (0..count)
        .filter(|&p| lags[p].is_some())
        .map(|p| {
            let parent = base.parents[p].map_or(model, |q| parts.absolute[q]);
            (p, [0, 1, 2].map(|c| parts.absolute[p][c] - parent[c]))
        })
        .collect()
}

/// Every part's absolute orientation and goal at one time.
struct Orienter<'a> {
    timeline: &'a TimelineDef,
    base: &'a FollowBase<'a>,
    keys: Vec<Option<&'a TurnKeysDef>>,
    order: Vec<usize>,
    absolute: Vec<[f64; 3]>,
    goals: Vec<[f64; 3]>,
}

impl Orienter<'_> {
    /// Both at time `t`, parents first: a part with a spring in `springs`
    /// is where its spring is, any other at its goal.
    fn orient(&mut self, t: f64, springs: &[Option<[Spring; 3]>]) {
        let model = model_at(self.timeline, self.base, t);
        for &p in &self.order {
            let parent = self.base.parents[p].map_or(model, |q| self.absolute[q]);
            let declared = self
                .base
                .declared
                .iter()
                .find(|(part, _)| *part == p)
                .map_or([0.0; 3], |(_, d)| *d);
            let turn = match self.keys[p] {
                Some(k) => {
                    let tracks = [&k.pitch, &k.yaw, &k.roll];
                    [0, 1, 2].map(|c| sample_track(tracks[c], t).unwrap_or(declared[c]))
                }
                None => declared,
            };
            self.goals[p] = [0, 1, 2].map(|c| parent[c] + turn[c]);
            self.absolute[p] = match springs.get(p).copied().flatten() {
                Some(spring) => spring.map(|s| s.value),
                None => self.goals[p],
            };
        }
    }
}

/// The model's (pitch, yaw, roll) at time `t`: keyed, else the base's.
fn model_at(timeline: &TimelineDef, base: &FollowBase, t: f64) -> [f64; 3] {
    [
        sample_track(&timeline.pitch, t).unwrap_or(base.model[0]),
        sample_yaw(&timeline.yaw, t).unwrap_or(base.model[1]),
        sample_track(&timeline.roll, t).unwrap_or(base.model[2]),
    ]
}

/// Part indices with every part after its parents (a cycle, which a
/// checked scene has not, is cut).
fn parents_first(parents: &[Option<usize>], count: usize) -> Vec<usize> {
    let depth = |mut p: usize| {
        let mut d = 0;
        while let Some(q) = parents[p].filter(|&q| q < count && d <= count) {
            p = q;
            d += 1;
        }
        d
    };
    let mut order: Vec<usize> = (0..count).collect();
    order.sort_by_key(|&p| depth(p));
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::timeline::{Interpolation, Key};
    use std::f64::consts::E;

    fn key(time: f64, value: f64, interpolation: Interpolation) -> Key {
        Key::new(time, value, interpolation)
    }

    /// The model's yaw steps from 0 to 60 at 0.5 s; the head lags 0.2 s.
    fn stepped_body(head_lag: f64, eyes_lag: f64) -> TimelineDef {
        let mut timeline = TimelineDef {
            duration: 3.0,
            yaw: vec![
                key(0.0, 0.0, Interpolation::Step),
                key(0.5, 60.0, Interpolation::Step),
            ],
            ..Default::default()
        };
        timeline.turns.0.push((
            "Head".into(),
            TurnKeysDef {
                lag: head_lag,
                ..Default::default()
            },
        ));
        timeline.turns.0.push((
            "Head/Eyes".into(),
            TurnKeysDef {
                lag: eyes_lag,
                ..Default::default()
            },
        ));
        timeline
    }

    const PARTS: [&str; 3] = ["Body", "Head", "Head/Eyes"];

    fn base<'a>(parts: &'a [String], declared: &'a [(usize, [f64; 3])]) -> FollowBase<'a> {
        FollowBase {
            parts,
            parents: &[None, None, Some(1)],
            model: [0.0, 0.0, 0.0],
            declared,
        }
    }

    #[test]
    fn a_lagged_head_trails_a_sudden_body_turn_by_the_closed_form() {
        let parts: Vec<String> = PARTS.map(String::from).to_vec();
        let timeline = stepped_body(0.2, 0.0);
        let at = |t: f64| followed_turns(&timeline, &base(&parts, &[]), t);
        assert_eq!(at(0.3), vec![(1, [0.0, 0.0, 0.0])], "still before the turn");
        // One lag after the jump the head has covered 1 − 2/e of the
        // 60°, so its turn is −60·2/e relative to the body.
        let [(head, turn)] = at(0.7)[..] else {
            panic!("one lagged part");
        };
        assert_eq!(head, 1);
        assert!((turn[1] + 60.0 * 2.0 / E).abs() < 1e-9, "{turn:?}");
        assert_eq!((turn[0], turn[2]), (0.0, 0.0));
        // Between steps the last step is cut: 0.6 + 1/240 s is 0.1 + 1/240
        // after the jump, exactly.
        let t = 0.6 + 0.5 / FOLLOW_RATE;
        let s = (t - 0.5) / 0.2;
        let turn = at(t)[0].1;
        assert!((turn[1] + 60.0 * (1.0 + s) * (-s).exp()).abs() < 1e-9);
        // After 7 lags, 99 % of the way; after 12.5, all but (1 + 12.5)·e^(−12.5) = 5e−5.
        assert!(at(0.5 + 1.4)[0].1[1].abs() < 0.01 * 60.0);
        assert!(at(3.0)[0].1[1].abs() < 60.0 * 6e-5);
        // A function of time only: asking again, or for an earlier time
        // after a later one, gives the same.
        assert_eq!(at(0.7), at(0.7));
    }

    #[test]
    fn late_in_a_long_timeline_the_head_trails_as_it_does_early() {
        let parts: Vec<String> = PARTS.map(String::from).to_vec();
        let mut timeline = stepped_body(0.2, 0.0);
        timeline.duration = 1000.0;
        timeline.yaw = vec![
            key(0.0, 0.0, Interpolation::Step),
            key(0.5, 60.0, Interpolation::Step),
            key(900.5, 0.0, Interpolation::Step),
        ];
        // 0.2 s after the body's jump back at 900.5 s, steps from 60 lags
        // before: −(−60)·2/e, as after the first jump.
        let turn = followed_turns(&timeline, &base(&parts, &[]), 900.7)[0].1;
        assert!((turn[1] - 60.0 * 2.0 / E).abs() < 1e-9, "{turn:?}");
    }

    #[test]
    fn a_lagged_part_inside_a_lagged_part_follows_it_as_it_lags() {
        let parts: Vec<String> = PARTS.map(String::from).to_vec();
        let declared = [(1, [0.0, 20.0, 0.0])];
        let both = followed_turns(&stepped_body(0.2, 0.1), &base(&parts, &declared), 0.7);
        assert_eq!(both.len(), 2);
        // The head: the scene's 20° on top, still 1 − 2/e of the way to the body's 60°.
        assert!((both[0].1[1] - (20.0 - 60.0 * 2.0 / E)).abs() < 1e-9);
        // The eyes trail the head, which moved: their turn is behind but
        // less than the body's whole 60 + 20 jump away.
        let eyes = both[1].1[1];
        assert!(eyes < 0.0 && eyes > -60.0, "{eyes}");
        // Without a lag on the head the eyes follow a sudden jump: their
        // turn one of their lags after it is −(60 + 0)·2/e.
        let only_eyes = followed_turns(&stepped_body(0.0, 0.1), &base(&parts, &declared), 0.6);
        assert_eq!(only_eyes.len(), 1);
        assert!((only_eyes[0].1[1] + 60.0 * 2.0 / E).abs() < 1e-9);
    }

    #[test]
    fn a_part_without_a_parent_turn_lags_its_own_keys_and_nothing_lags_without_a_lag() {
        let parts: Vec<String> = PARTS.map(String::from).to_vec();
        let mut timeline = TimelineDef {
            duration: 2.0,
            ..Default::default()
        };
        timeline.turns.0.push((
            "Head".into(),
            TurnKeysDef {
                roll: vec![
                    key(0.0, 0.0, Interpolation::Step),
                    key(1.0, 10.0, Interpolation::Step),
                ],
                lag: 0.25,
                ..Default::default()
            },
        ));
        let turns = followed_turns(&timeline, &base(&parts, &[]), 1.25);
        assert!((turns[0].1[2] - 10.0 * (1.0 - 2.0 / E)).abs() < 1e-9);
        timeline.turns.0[0].1.lag = 0.0;
        assert!(followed_turns(&timeline, &base(&parts, &[]), 1.25).is_empty());
    }
}
