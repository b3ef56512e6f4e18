//! The pen: draws a contour vector-editor style. A click adds a corner; a
//! press dragged before release adds a smooth node whose out handle follows
//! the pointer (its in handle mirrors it); pressing on the first node when
//! there are at least two closes the contour; Enter finishes an open curve,
//! Escape drops it.

use super::tool_input::{PointerEvent, ToolKey};
use crate::math::DVec2;
use crate::math::contour_path::ContourPath;
use kurbo::{CubicBez, Point};

/// A node being drawn: its anchor and its out handle as an offset
/// (the in handle is the opposite offset; zero for a corner).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PenNode {
    /// Where the node is.
    pub anchor: DVec2,
    /// Out handle − anchor.
    pub handle: DVec2,
}

/// What the pen made of an event.
#[derive(Clone, Debug, PartialEq)]
pub enum PenOutcome {
    /// Still drawing (or nothing to do).
    Drawing,
    /// A finished contour, closed or open.
    Finished(ContourPath),
    /// The drawing was dropped.
    Cancelled,
}

/// The pen's state.
#[derive(Clone, Debug, Default)]
pub struct PenTool {
    nodes: Vec<PenNode>,
    /// The button is down on the last node (dragging shapes its handle).
    dragging: bool,
    /// The press was on the first node: closing on release.
    closing: bool,
}

impl PenTool {
    /// The nodes placed so far.
    pub fn nodes(&self) -> &[PenNode] {
        &self.nodes
    }

    /// Feeds one pointer event; `grab` is how near (model units) the
    /// pointer must be to the first node to close the contour.
    pub fn pointer(&mut self, event: PointerEvent, grab: f64) -> PenOutcome {
        match event {
            PointerEvent::Down { at, .. } => {
                if self.nodes.len() >= 2 && self.nodes[0].anchor.distance(at) <= grab {
                    self.closing = true;
                } else {
                    self.nodes.push(PenNode {
                        anchor: at,
                        handle: DVec2::ZERO,
                    });
                    self.dragging = true;
                }
                PenOutcome::Drawing
            }
            PointerEvent::Move { at } => {
                if self.dragging
                    && let Some(last) = self.nodes.last_mut()
                {
                    last.handle = at - last.anchor;
                }
                PenOutcome::Drawing
            }
            PointerEvent::Up { .. } => {
                self.dragging = false;
                if std::mem::take(&mut self.closing) {
                    return self.finish(true);
                }
                PenOutcome::Drawing
            }
        }
    }

    /// Feeds a key: Enter finishes an open curve, Escape drops the drawing.
    pub fn key(&mut self, key: ToolKey) -> PenOutcome {
        match key {
            ToolKey::Confirm => self.finish(false),
            ToolKey::Cancel => {
                self.nodes.clear();
                self.dragging = false;
                PenOutcome::Cancelled
            }
            _ => PenOutcome::Drawing,
        }
    }

    /// The contour drawn so far (for the preview), closed or not.
    pub fn preview(&self, closed: bool) -> Option<ContourPath> {
        let n = self.nodes.len();
        if n < 2 {
            return None;
        }
        let pt = |v: DVec2| Point::new(v.x, v.y);
        let segment = |a: &PenNode, b: &PenNode| {
            CubicBez::new(
                pt(a.anchor),
                pt(a.anchor + a.handle),
                pt(b.anchor - b.handle),
                pt(b.anchor),
            )
        };
        let mut segments: Vec<CubicBez> = self
            .nodes
            .windows(2)
            .map(|w| segment(&w[0], &w[1]))
            .collect();
        if closed {
            segments.push(segment(&self.nodes[n - 1], &self.nodes[0]));
        }
        Some(ContourPath { segments, closed })
    }

    fn finish(&mut self, closed: bool) -> PenOutcome {
        let path = self
            .preview(closed)
            .filter(|p| p.check_degenerate().is_ok());
        self.nodes.clear();
        self.dragging = false;
        match path {
            Some(p) => PenOutcome::Finished(p),
            None => PenOutcome::Cancelled,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::path_edit::{Grip, grip_position, is_smooth, node_count};

    fn click(pen: &mut PenTool, x: f64, y: f64) -> PenOutcome {
        let at = DVec2::new(x, y);
        pen.pointer(PointerEvent::Down { at, shift: false }, 0.1);
        pen.pointer(PointerEvent::Up { at }, 0.1)
    }

    #[test]
    fn clicks_make_corners_and_clicking_the_first_node_closes() {
        let mut pen = PenTool::default();
        for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)] {
            assert_eq!(click(&mut pen, x, y), PenOutcome::Drawing);
        }
        let PenOutcome::Finished(path) = click(&mut pen, 0.02, 0.01) else {
            panic!("not closed");
        };
        assert!(path.closed);
        assert_eq!(node_count(&path), 3);
        assert_eq!(
            grip_position(&path, Grip::Anchor(2)),
            Some(DVec2::new(1.0, 1.0))
        );
        assert!(pen.nodes().is_empty());
        // Written and read back as SVG path data, it is the same contour.
        let again = ContourPath::parse_svg(&path.to_svg(), true).unwrap();
        assert_eq!(node_count(&again), 3);
    }

    #[test]
    fn a_drag_makes_a_smooth_node_and_enter_an_open_curve() {
        let mut pen = PenTool::default();
        click(&mut pen, 0.0, 0.0);
        let at = DVec2::new(2.0, 0.0);
        pen.pointer(PointerEvent::Down { at, shift: false }, 0.1);
        pen.pointer(
            PointerEvent::Move {
                at: DVec2::new(2.5, 1.0),
            },
            0.1,
        );
        pen.pointer(
            PointerEvent::Up {
                at: DVec2::new(3.0, 1.0),
            },
            0.1,
        );
        click(&mut pen, 4.0, 0.0);
        let PenOutcome::Finished(path) = pen.key(ToolKey::Confirm) else {
            panic!("not finished");
        };
        assert!(!path.closed);
        assert_eq!(node_count(&path), 3);
        assert_eq!(
            grip_position(&path, Grip::Out(1)),
            Some(DVec2::new(2.5, 1.0))
        );
        assert_eq!(
            grip_position(&path, Grip::In(1)),
            Some(DVec2::new(1.5, -1.0))
        );
        assert!(is_smooth(&path, 1));
    }

    #[test]
    fn escape_drops_and_too_little_is_no_contour() {
        let mut pen = PenTool::default();
        click(&mut pen, 0.0, 0.0);
        assert_eq!(pen.key(ToolKey::Confirm), PenOutcome::Cancelled, "one node");
        click(&mut pen, 0.0, 0.0);
        click(&mut pen, 1.0, 0.0);
        assert_eq!(pen.key(ToolKey::Cancel), PenOutcome::Cancelled);
        assert!(pen.nodes().is_empty());
    }
}
