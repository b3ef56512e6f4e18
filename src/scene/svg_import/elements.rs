//! The elements read from one view: their subpaths, style and names,
//! and what the XML says about them that usvg does not keep.

use super::*;

/// One subpath, in page pixels (y down).
#[derive(Clone, Debug)]
pub(super) struct Subpath {
    pub(super) start: DVec2,
    /// Each segment's control points after the start: 1 (line), 2 (quadratic) or 3 (cubic).
    pub(super) segments: Vec<Vec<DVec2>>,
    pub(super) closed: bool,
}

/// What a subpath becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum SubpathKind {
    /// A closed region (closed with `Z`, or filled with no stroke).
    Region,
    /// An open path with a fill and a stroke: filled as if closed, its
    /// stroke left open (as SVG paints it).
    OpenFilled,
    /// An open stroke.
    Stroke,
}

impl Subpath {
    /// How the subpath is drawn: closed with `Z` → a region; open and
    /// filled, enclosing an area → a region when it has no stroke (nothing
    /// shows the open end), filled-open when it has one; otherwise a stroke
    /// (a `<line>`, which SVG fills black by default but paints only by its
    /// stroke, encloses no area).
    pub(super) fn kind(&self, style: &Style) -> SubpathKind {
        if self.closed {
            return SubpathKind::Region;
        }
        if style.fill.is_none() {
            return SubpathKind::Stroke;
        }
        let mut points = vec![self.start];
        points.extend(self.segments.iter().flatten().copied());
        let area = crate::math::polygon::signed_area(&points).abs();
        let length = crate::math::polygon::polyline_length(&points, true);
        match (style.stroke.is_some(), area > 1e-6 * length * length) {
            (false, _) => SubpathKind::Region,
            (true, true) => SubpathKind::OpenFilled,
            (true, false) => SubpathKind::Stroke,
        }
    }
}

/// The style of an element as the scene needs it.
#[derive(Clone, Debug)]
pub(super) struct Style {
    pub(super) fill: Option<Color>,
    pub(super) fill_rule: FillRule,
    pub(super) stroke: Option<(Color, f64)>,
}

/// One drawable element of one view.
#[derive(Clone, Debug)]
pub(super) struct Element {
    pub(super) id: String,
    pub(super) label: Option<String>,
    /// Names of the groups around it, outermost first, without those that
    /// hold the whole drawing and those without a name of their own.
    pub(super) groups: Vec<String>,
    /// Every `<g>` around it in the XML, outermost first.
    pub(super) group_nodes: Vec<(roxmltree::NodeId, Option<String>)>,
    pub(super) style: Style,
    pub(super) subpaths: Vec<Subpath>,
    /// The ids of the clip paths (and masks) around it, outermost first:
    /// it shows only inside all of them.
    pub(super) clips: Vec<String>,
    /// A clip path's (or mask's) region itself: never shown.
    pub(super) is_clip: bool,
}

impl Element {
    /// The name an editor shows: the label, else the id (without the
    /// `_1_` Illustrator adds to repeated names).
    pub(super) fn display_name(&self) -> Option<&str> {
        self.label
            .as_deref()
            .filter(|l| !l.trim().is_empty())
            .or((!self.id.is_empty()).then(|| illustrator_name(&self.id)))
    }

    /// The name with its groups' names in front, `RightEye/iris`.
    pub(super) fn qualified_name(&self) -> Option<String> {
        let name = self.display_name()?;
        Some(if self.groups.is_empty() {
            name.to_string()
        } else {
            format!("{}/{name}", self.groups.join("/"))
        })
    }
}

/// What the XML says about an element that usvg does not keep.
#[derive(Clone, Debug, Default)]
pub(super) struct XmlInfo {
    pub(super) label: Option<String>,
    /// The `<g>` elements around it, outermost first: (node, name if it has one).
    pub(super) groups: Vec<(roxmltree::NodeId, Option<String>)>,
    /// A `<use>` element: the paths usvg copies into it take its name.
    pub(super) is_use: bool,
}
