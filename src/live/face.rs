//! The tracked face as the frame loop knows it: the newest head angles and
//! blend values, merged from the packets' events in order.

use super::events::TrackEvent;
use crate::math::tracking_map::HeadAngles;

/// Blend names kept, at most (others are ignored until one is forgotten).
pub const MAX_BLENDS: usize = 128;

/// The newest of everything received.
#[derive(Clone, Debug, Default)]
pub struct TrackedFace {
    /// The head's angles, once received.
    pub head: Option<HeadAngles>,
    /// Applied blend values, names in lower case.
    pub blends: Vec<(String, f64)>,
    /// VMC values received but not yet applied.
    pending: Vec<(String, f64)>,
}

/// Sets `name` to `value` in `list` (bounded to [`MAX_BLENDS`]).
fn set(list: &mut Vec<(String, f64)>, name: &str, value: f64) {
    if let Some(entry) = list.iter_mut().find(|(n, _)| n.eq_ignore_ascii_case(name)) {
        entry.1 = value;
    } else if list.len() < MAX_BLENDS {
        list.push((name.to_ascii_lowercase(), value));
    }
}

impl TrackedFace {
    /// Merges one packet's events; true if the head or a blend value changed.
    pub fn apply(&mut self, events: &[TrackEvent]) -> bool {
        let mut news = false;
        for event in events {
            match event {
                TrackEvent::Head(angles) if angles.is_finite() => {
                    self.head = Some(*angles);
                    news = true;
                }
                TrackEvent::Head(_) => {}
                TrackEvent::Blend(name, value) if value.is_finite() => {
                    set(&mut self.pending, name, *value)
                }
                TrackEvent::Blend(..) => {}
                TrackEvent::ApplyBlends => {
                    for (name, value) in self.pending.drain(..) {
                        set(&mut self.blends, &name, value);
                        news = true;
                    }
                }
            }
        }
        news
    }

    /// The applied value of the first of `names` (lower case) received.
    pub fn blend(&self, names: &[String]) -> Option<f64> {
        names
            .iter()
            .find_map(|name| self.blends.iter().find(|(n, _)| n == name).map(|(_, v)| *v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blend_values_wait_for_apply_and_names_match_in_any_case() {
        let mut face = TrackedFace::default();
        assert!(!face.apply(&[TrackEvent::Blend("Blink".into(), 1.0)]));
        assert_eq!(face.blend(&["blink".into()]), None);
        assert!(face.apply(&[TrackEvent::ApplyBlends]));
        assert_eq!(face.blend(&["x".into(), "blink".into()]), Some(1.0));
    }

    #[test]
    fn a_flood_of_names_keeps_at_most_the_limit() {
        let mut face = TrackedFace::default();
        let events: Vec<_> = (0..1000)
            .map(|k| TrackEvent::Blend(format!("n{k}"), 0.5))
            .chain([TrackEvent::ApplyBlends])
            .collect();
        face.apply(&events);
        assert_eq!(face.blends.len(), MAX_BLENDS);
        assert!(face.pending.is_empty());
    }
}
