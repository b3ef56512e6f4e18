//! `--frames` of `render --timeline`, `export --timeline`, `assemble` and
//! `farm`: which of the timeline's frames to write, as people and farm
//! schedulers write them — `N`, `A..B` (or `A..=B`), `A-B` (OpenJD's and
//! OpenCue's chunks), and comma lists of those (`1,5,10-12`).

use super::error::CliError;
use crate::scene::format::TimelineDef;
use crate::timeline::timeline_frames;
use std::fmt;

/// A set of frame numbers: sorted, disjoint inclusive ranges, none
/// touching another (`3..5,6..7` is kept as `3..7`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FrameSet(Vec<(u32, u32)>);

impl FrameSet {
    /// Frames `first` to `last`, both included (`first <= last`).
    pub fn range(first: u32, last: u32) -> Self {
        Self(vec![(first.min(last), first.max(last))])
    }

    /// Its frames, in increasing order.
    pub fn frames(&self) -> impl Iterator<Item = u32> + '_ {
        self.0.iter().flat_map(|&(a, b)| a..=b)
    }

    /// Its smallest frame.
    pub fn first(&self) -> u32 {
        self.0.first().map_or(0, |r| r.0)
    }

    /// Its largest frame.
    pub fn last(&self) -> u32 {
        self.0.last().map_or(0, |r| r.1)
    }

    /// Whether it is one range with no gap.
    pub fn is_contiguous(&self) -> bool {
        self.0.len() == 1
    }

    /// The set in OpenJD's range expression (`0-47`, `1,3-5`).
    pub fn to_range_expression(&self) -> String {
        self.0
            .iter()
            .map(|&(a, b)| {
                if a == b {
                    a.to_string()
                } else {
                    format!("{a}-{b}")
                }
            })
            .collect::<Vec<_>>()
            .join(",")
    }
}

impl fmt::Display for FrameSet {
    /// As `--frames` reads it back: `A..B` ranges and single frames, by commas.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = self
            .0
            .iter()
            .map(|&(a, b)| {
                if a == b {
                    a.to_string()
                } else {
                    format!("{a}..{b}")
                }
            })
            .collect();
        f.write_str(&parts.join(","))
    }
}

/// `N`, `A..B`, `A..=B` or `A-B` (both ends included), or a comma list of
/// them, in any order, overlapping or not.
pub fn parse_frames(text: &str) -> Result<FrameSet, String> {
    let number = |s: &str| {
        s.trim().parse::<u32>().map_err(|_| {
            format!(
                "`{}` in `{text}` is not a frame number (0, 1, 2, …)",
                s.trim()
            )
        })
    };
    let mut ranges = Vec::new();
    for item in text.split(',') {
        let item = item.trim();
        if item.is_empty() {
            return Err(format!("`{text}` has an empty item between its commas"));
        }
        let (a, b) = if let Some((a, b)) = item.split_once("..") {
            (number(a)?, number(b.trim_start_matches('='))?)
        } else if let Some((a, b)) = item.split_once('-') {
            (number(a)?, number(b)?)
        } else {
            let n = number(item)?;
            (n, n)
        };
        if a > b {
            return Err(format!(
                "`{item}` in `{text}`: the first frame comes after the last"
            ));
        }
        ranges.push((a, b));
    }
    ranges.sort_unstable();
    let mut merged: Vec<(u32, u32)> = Vec::with_capacity(ranges.len());
    for (a, b) in ranges {
        match merged.last_mut() {
            Some(last) if a <= last.1.saturating_add(1) => last.1 = last.1.max(b),
            _ => merged.push((a, b)),
        }
    }
    Ok(FrameSet(merged))
}

/// The frames of `timeline` that `frames` asks for (all by default), or a
/// usage error of `command` naming the timeline's frames.
pub fn timeline_frame_set(
    command: &str,
    frames: Option<&FrameSet>,
    timeline: &TimelineDef,
) -> Result<FrameSet, CliError> {
    let count = timeline_frames(timeline);
    let asked = frames.cloned().unwrap_or(FrameSet::range(0, count - 1));
    if asked.last() >= count {
        return Err(CliError::usage(
            command,
            format!(
                "--frames {asked}: the timeline has frames 0..{} ({} s at {} fps)",
                count - 1,
                timeline.duration,
                timeline.fps
            ),
        ));
    }
    Ok(asked)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_read_as_people_and_farms_write_them() {
        let frames = |text: &str| parse_frames(text).map(|s| s.frames().collect::<Vec<_>>());
        assert_eq!(frames("7"), Ok(vec![7]));
        assert_eq!(frames("2..4"), Ok(vec![2, 3, 4]));
        assert_eq!(frames("2..=4"), Ok(vec![2, 3, 4]));
        assert_eq!(frames("10-12"), Ok(vec![10, 11, 12]));
        assert_eq!(frames("9, 1,3-4,2"), Ok(vec![1, 2, 3, 4, 9]));
        assert_eq!(frames("0-3,2..5"), Ok(vec![0, 1, 2, 3, 4, 5]));
        let set = parse_frames("3..5,6-7,9").unwrap();
        assert_eq!(set.to_string(), "3..7,9");
        assert_eq!(set.to_range_expression(), "3-7,9");
        assert!(!set.is_contiguous() && parse_frames("0-9").unwrap().is_contiguous());
        assert_eq!((set.first(), set.last()), (3, 9));
        assert!(
            parse_frames("5..2")
                .unwrap_err()
                .contains("the first frame comes after the last")
        );
        assert!(parse_frames("1,,2").unwrap_err().contains("empty item"));
        assert!(
            parse_frames("a-3")
                .unwrap_err()
                .contains("`a` in `a-3` is not a frame number")
        );
        assert!(parse_frames("-3").is_err());
    }
}
