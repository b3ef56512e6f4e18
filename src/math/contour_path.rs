//! A contour as drawn: one subpath of SVG path data, held as a chain of cubic Béziers.
//!
//! Lines and quadratic segments are raised to cubics exactly (kurbo's
//! `PathSeg::to_cubic`); arcs are converted by kurbo when the path is parsed.

use kurbo::{BezPath, CubicBez, PathEl, Point};
use std::fmt;

/// A single subpath as a chain of cubic Bézier segments, end to end.
#[derive(Clone, Debug, PartialEq)]
pub struct ContourPath {
    /// The segments; segment i ends where segment i + 1 starts.
    pub segments: Vec<CubicBez>,
    /// Whether the last segment returns to the first point (`Z`, or a closed shape).
    pub closed: bool,
}

/// What can be wrong with a contour's path data.
#[derive(Clone, Debug, PartialEq)]
pub enum ContourPathError {
    /// The SVG path data does not parse; the reason from the parser.
    Syntax(String),
    /// The path data holds no drawing command at all.
    Empty,
    /// More than one `M` subpath; one contour is one subpath.
    SeveralSubpaths(usize),
    /// A coordinate is NaN or infinite.
    NotFinite,
    /// An open shape's path ends with `Z`.
    ClosedButShapeIsOpen,
    /// The total length is zero (all points coincide).
    ZeroLength,
    /// A closed contour that encloses no area (all points on a line).
    ZeroArea,
}

impl fmt::Display for ContourPathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Syntax(reason) => write!(f, "bad SVG path data: {reason}"),
            Self::Empty => write!(f, "empty contour: the path data has no drawing command"),
            Self::SeveralSubpaths(n) => write!(
                f,
                "the path data has {n} subpaths (M commands); a contour is one subpath — draw the others as separate shapes"
            ),
            Self::NotFinite => write!(f, "the path data has a coordinate that is NaN or infinite"),
            Self::ClosedButShapeIsOpen => {
                write!(
                    f,
                    "the path closes with Z but the shape is open (closed: false)"
                )
            }
            Self::ZeroLength => write!(f, "degenerate contour: its length is zero"),
            Self::ZeroArea => write!(f, "degenerate contour: it is closed but encloses no area"),
        }
    }
}

impl std::error::Error for ContourPathError {}

impl ContourPath {
    /// Parses SVG path data (`M x y C … Z`) into one subpath. A closed shape
    /// (`closed = true`) is closed with a straight segment when the data does
    /// not return to its start; an open shape must not end with `Z`.
    pub fn parse_svg(data: &str, closed: bool) -> Result<Self, ContourPathError> {
        let path = BezPath::from_svg(data)
            .map_err(|e| ContourPathError::Syntax(describe_svg_error(&e)))?;
        Self::from_bez_path(&path, closed)
    }

    /// Builds the contour from a parsed kurbo path (see [`Self::parse_svg`]).
    pub fn from_bez_path(path: &BezPath, closed: bool) -> Result<Self, ContourPathError> {
        let elements = path.elements();
        let subpaths = elements
            .iter()
            .filter(|e| matches!(e, PathEl::MoveTo(_)))
            .count();
        if subpaths > 1 {
            // A trailing lone MoveTo (e.g. "M … Z M 0 0") is still a second subpath.
            return Err(ContourPathError::SeveralSubpaths(subpaths));
        }
        let says_closed = elements.iter().any(|e| matches!(e, PathEl::ClosePath));
        if says_closed && !closed {
            return Err(ContourPathError::ClosedButShapeIsOpen);
        }
        let mut segments: Vec<CubicBez> = path.segments().map(|s| s.to_cubic()).collect();
        let all_finite = elements.iter().all(|e| {
            element_points(e)
                .iter()
                .all(|p| p.x.is_finite() && p.y.is_finite())
        });
        if !all_finite {
            return Err(ContourPathError::NotFinite);
        }
        if segments.is_empty() {
            return Err(ContourPathError::Empty);
        }
        // kurbo already emits the closing line for `Z`; close explicitly otherwise.
        if closed {
            let start = segments[0].p0;
            let end = segments[segments.len() - 1].p3;
            if start.distance(end) > 0.0 {
                segments.push(kurbo::Line::new(end, start).into_cubic());
            }
        }
        // Drop zero-length segments (e.g. the closing line of a path that already returned).
        segments.retain(|c| !is_point(c));
        let contour = Self { segments, closed };
        contour.check_degenerate()?;
        Ok(contour)
    }

    /// Rejects a contour of zero length, or a closed one of zero area
    /// (|A| ≤ 10⁻⁹ L², with A = Σ ∮ x dy over the segments, exact for cubics).
    pub fn check_degenerate(&self) -> Result<(), ContourPathError> {
        use kurbo::{ParamCurveArclen, ParamCurveArea};
        let length: f64 = self.segments.iter().map(|c| c.arclen(1e-9)).sum();
        if self.segments.is_empty() || length.is_nan() || length <= 0.0 {
            return Err(ContourPathError::ZeroLength);
        }
        let area: f64 = self.segments.iter().map(|c| c.signed_area()).sum();
        if self.closed && area.abs() <= 1e-9 * length * length {
            return Err(ContourPathError::ZeroArea);
        }
        Ok(())
    }

    /// The path as SVG path data (cubic commands), for saving.
    pub fn to_svg(&self) -> String {
        let mut path = BezPath::new();
        if let Some(first) = self.segments.first() {
            path.move_to(first.p0);
        }
        for c in &self.segments {
            path.curve_to(c.p1, c.p2, c.p3);
        }
        if self.closed {
            path.close_path();
        }
        path.to_svg()
    }

    /// The largest distance of a control point from the origin (a size scale).
    pub fn extent(&self) -> f64 {
        self.segments
            .iter()
            .flat_map(|c| [c.p0, c.p1, c.p2, c.p3])
            .map(|p| p.to_vec2().hypot())
            .fold(0.0, f64::max)
    }
}

trait IntoCubic {
    fn into_cubic(self) -> CubicBez;
}

impl IntoCubic for kurbo::Line {
    fn into_cubic(self) -> CubicBez {
        kurbo::PathSeg::Line(self).to_cubic()
    }
}

fn is_point(c: &CubicBez) -> bool {
    c.p0 == c.p1 && c.p1 == c.p2 && c.p2 == c.p3
}

fn element_points(e: &PathEl) -> Vec<Point> {
    match *e {
        PathEl::MoveTo(p) | PathEl::LineTo(p) => vec![p],
        PathEl::QuadTo(a, b) => vec![a, b],
        PathEl::CurveTo(a, b, c) => vec![a, b, c],
        PathEl::ClosePath => vec![],
    }
}

fn describe_svg_error(e: &kurbo::SvgParseError) -> String {
    match e {
        kurbo::SvgParseError::Wrong => "a number was expected".to_string(),
        kurbo::SvgParseError::UnexpectedEof => {
            "the data ends in the middle of a command".to_string()
        }
        kurbo::SvgParseError::UnknownCommand(c) => format!("unknown command '{c}'"),
        kurbo::SvgParseError::UninitializedPath => {
            "the data must start with a moveto (M)".to_string()
        }
        other => format!("{other:?}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_become_cubics_and_a_closed_shape_is_closed() {
        let c = ContourPath::parse_svg("M 0 0 L 1 0 L 1 1", true).unwrap();
        assert_eq!(c.segments.len(), 3, "two lines plus the closing line");
        assert_eq!(c.segments[2].p3, Point::new(0.0, 0.0));
        assert!(c.closed);
    }

    #[test]
    fn z_does_not_add_a_zero_length_segment() {
        let c = ContourPath::parse_svg("M 0 0 L 1 0 L 1 1 L 0 0 Z", true).unwrap();
        assert_eq!(c.segments.len(), 3);
    }

    #[test]
    fn malformed_paths_are_rejected_with_a_reason() {
        let cases = [
            ("", true, ContourPathError::Empty),
            ("M 0 0", true, ContourPathError::Empty),
            ("M 1 1 L 1 1 Z", true, ContourPathError::ZeroLength),
            (
                "M 0 0 L 1 0 Z M 2 2 L 3 3 Z",
                true,
                ContourPathError::SeveralSubpaths(2),
            ),
            (
                "M 0 0 L 1 0 L 0 1 Z",
                false,
                ContourPathError::ClosedButShapeIsOpen,
            ),
            ("M 0 0 L 1e999 0 L 0 1 Z", true, ContourPathError::NotFinite),
            ("M 0 0 L 1 1 L 2 2 Z", true, ContourPathError::ZeroArea),
            (
                "M 0 0 X 1 1",
                true,
                ContourPathError::Syntax("unknown command 'X'".into()),
            ),
        ];
        for (data, closed, expected) in cases {
            assert_eq!(
                ContourPath::parse_svg(data, closed),
                Err(expected),
                "{data:?}"
            );
        }
    }

    #[test]
    fn relative_and_shorthand_commands_are_understood() {
        // A 2×1 rectangle with h/v, a smooth s, a quadratic t and an arc.
        let c = ContourPath::parse_svg(
            "m 0 0 h 2 v 1 s -0.5 0.5 -1 0 t -0.5 0 a 0.5 0.5 0 0 1 -0.5 -0.5 z",
            true,
        )
        .unwrap();
        let end = c.segments.last().unwrap().p3;
        assert_eq!(end, Point::new(0.0, 0.0), "z returns to the start");
        let points: Vec<Point> = c.segments.iter().map(|s| s.p3).collect();
        for expected in [
            Point::new(2.0, 0.0),
            Point::new(2.0, 1.0),
            Point::new(1.0, 1.0),
            Point::new(0.5, 1.0),
        ] {
            assert!(
                points.iter().any(|p| p.distance(expected) < 1e-9),
                "{expected:?} in {points:?}"
            );
        }
    }

    #[test]
    fn svg_round_trip_keeps_the_geometry() {
        let c = ContourPath::parse_svg("M 0 0 C 1 0 1 1 0 1 Z", true).unwrap();
        let again = ContourPath::parse_svg(&c.to_svg(), true).unwrap();
        assert_eq!(c, again);
    }
}
