//! Why an orientation space cannot be built.

use std::fmt;

/// Why an orientation space cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub enum SpaceError {
    /// No key view at all.
    NoViews,
    /// Two key views at the same orientation.
    CoincidentViews(usize, usize),
    /// A shape drawn in no view.
    ShapeNotDrawn(usize),
    /// A shape's drawings have different sample counts.
    SampleCountMismatch(usize),
    /// The drawing list of a shape does not have one entry per view.
    WrongDrawingCount(usize),
    /// A shape's mirror twin has another sample count.
    TwinSampleCountMismatch(usize),
}

impl fmt::Display for SpaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoViews => write!(f, "the model has no view"),
            Self::CoincidentViews(a, b) => write!(f, "views {a} and {b} have the same orientation"),
            Self::ShapeNotDrawn(s) => write!(f, "shape {s} is drawn in no view"),
            Self::SampleCountMismatch(s) => {
                write!(f, "shape {s} has contours with different sample counts")
            }
            Self::WrongDrawingCount(s) => {
                write!(f, "shape {s} does not list one drawing slot per view")
            }
            Self::TwinSampleCountMismatch(s) => {
                write!(
                    f,
                    "shape {s} and its mirror twin have different sample counts"
                )
            }
        }
    }
}

impl std::error::Error for SpaceError {}
