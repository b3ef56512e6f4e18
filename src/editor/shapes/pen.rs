//! The pen: draws a contour vector-editor style. A click adds a corner; a
//! press dragged before release adds a smooth node whose out handle follows
//! the pointer (its in handle mirrors it); pressing on the first node when
//! there are at least two closes the contour; Enter finishes an open curve,
//! Escape drops it.

use crate::editor::tool_input::{EditingTool, PointerEvent, ToolContext, ToolKey, ToolOutcome};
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

/// What the pressed button is doing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum Press {
    /// The button is up.
    #[default]
    Up,
    /// Down on the node just placed: dragging shapes its handle.
    Shaping,
    /// Down on the first node: the contour closes on release.
    Closing,
}

/// The pen's state.
#[derive(Clone, Debug, Default)]
pub struct PenTool {
    nodes: Vec<PenNode>,
    press: Press,
}

impl PenTool {
    /// The nodes placed so far.
    pub fn nodes(&self) -> &[PenNode] {
        &self.nodes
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

    fn finish(&mut self, closed: bool) -> ToolOutcome {
        let path = self
            .preview(closed)
            .filter(|p| p.check_degenerate().is_ok());
        self.nodes.clear();
        self.press = Press::Up;
        match path {
            Some(p) => ToolOutcome::Finished(p),
            None => ToolOutcome::Cancelled,
        }
    }
}

impl EditingTool for PenTool {
    /// Presses place nodes (or close on the first one, within `cx.reach`),
    /// drags shape the last node's handle; the document is not touched:
    /// the finished contour is the outcome.
    fn pointer(&mut self, event: PointerEvent, cx: &mut ToolContext) -> ToolOutcome {
        match event {
            PointerEvent::Down { at, .. } => {
                if self.nodes.len() >= 2 && self.nodes[0].anchor.distance(at) <= cx.reach {
                    self.press = Press::Closing;
                } else {
                    self.nodes.push(PenNode {
                        anchor: at,
                        handle: DVec2::ZERO,
                    });
                    self.press = Press::Shaping;
                }
            }
            PointerEvent::Move { at } => {
                if self.press == Press::Shaping
                    && let Some(last) = self.nodes.last_mut()
                {
                    last.handle = at - last.anchor;
                }
            }
            PointerEvent::Up { .. } => {
                if std::mem::take(&mut self.press) == Press::Closing {
                    return self.finish(true);
                }
            }
        }
        ToolOutcome::Working
    }

    fn abort(&mut self, _cx: &mut ToolContext) {
        self.nodes.clear();
        self.press = Press::Up;
    }

    fn busy(&self) -> bool {
        !self.nodes.is_empty()
    }

    /// Enter finishes an open curve, Escape drops the drawing.
    fn key(&mut self, key: ToolKey, cx: &mut ToolContext) -> ToolOutcome {
        match key {
            ToolKey::Confirm => self.finish(false),
            ToolKey::Cancel => {
                self.abort(cx);
                ToolOutcome::Cancelled
            }
            ToolKey::Delete => ToolOutcome::Working,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::shapes::path_edit::{Grip, grip_position, is_smooth, node_count};
    use crate::editor::tool_input::with_empty_context;

    fn feed(pen: &mut PenTool, event: PointerEvent) -> ToolOutcome {
        with_empty_context(0.1, |cx| pen.pointer(event, cx))
    }

    fn press(pen: &mut PenTool, key: ToolKey) -> ToolOutcome {
        with_empty_context(0.1, |cx| pen.key(key, cx))
    }

    fn click(pen: &mut PenTool, x: f64, y: f64) -> ToolOutcome {
        let at = DVec2::new(x, y);
        feed(pen, PointerEvent::Down { at, shift: false });
        feed(pen, PointerEvent::Up { at })
    }

    #[test]
    fn clicks_make_corners_and_clicking_the_first_node_closes() {
        let mut pen = PenTool::default();
        for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)] {
            assert_eq!(click(&mut pen, x, y), ToolOutcome::Working);
        }
        let ToolOutcome::Finished(path) = click(&mut pen, 0.02, 0.01) else {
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
        feed(&mut pen, PointerEvent::Down { at, shift: false });
        let at = DVec2::new(2.5, 1.0);
        feed(&mut pen, PointerEvent::Move { at });
        let at = DVec2::new(3.0, 1.0);
        feed(&mut pen, PointerEvent::Up { at });
        click(&mut pen, 4.0, 0.0);
        let ToolOutcome::Finished(path) = press(&mut pen, ToolKey::Confirm) else {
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
        assert_eq!(
            press(&mut pen, ToolKey::Confirm),
            ToolOutcome::Cancelled,
            "one node"
        );
        click(&mut pen, 0.0, 0.0);
        click(&mut pen, 1.0, 0.0);
        assert_eq!(press(&mut pen, ToolKey::Cancel), ToolOutcome::Cancelled);
        assert!(pen.nodes().is_empty());
    }
}
