//! `--beyond clamp|derive`: what `render`, `export` and `pose` do with an
//! orientation outside the scene's range, and the one-line warning when
//! they clamp.

use crate::math::orientation::Orientation;
use crate::scene::LoadedScene;
use crate::scene::format::RangeDef;
use crate::scene::range::{describe_range, orientation_range};
use clap::ValueEnum;

/// Beyond the scene's range.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum Beyond {
    /// Move the orientation to the range's nearest edge, where the drawings still hold.
    #[default]
    Clamp,
    /// Pose it from derived views (reverses, the far side's guesses).
    Derive,
}

/// Applies `beyond` to the scene (derive: its range becomes every
/// orientation) and, when clamping, warns once on stderr if any of
/// `orientations` lies outside the range, naming the first.
pub fn apply_beyond(
    beyond: Beyond,
    loaded: &mut LoadedScene,
    orientations: impl IntoIterator<Item = Orientation>,
) {
    if beyond == Beyond::Derive {
        loaded.def.range = RangeDef::Everywhere;
        return;
    }
    let range = orientation_range(&loaded.def);
    let all: Vec<Orientation> = orientations.into_iter().collect();
    let outside: Vec<Orientation> = all
        .iter()
        .copied()
        .filter(|o| !range.contains(*o))
        .collect();
    let Some(first) = outside.first() else {
        return;
    };
    let (o, c) = (first.normalized(), range.clamp(*first));
    let degrees = |o: Orientation| {
        format!(
            "pitch {:.0}, yaw {:.0}",
            o.pitch.to_degrees(),
            o.yaw.to_degrees()
        )
    };
    let which = if all.len() == 1 {
        String::new()
    } else {
        format!(
            "{} of {} frames lie outside it, e.g. ",
            outside.len(),
            all.len()
        )
    };
    eprintln!(
        "warning: {}: the drawings cover {}; {which}{} is clamped to {} (--beyond derive renders it from derived views)",
        loaded.file,
        describe_range(&range),
        degrees(o),
        degrees(c),
    );
}
