//! Selecting shapes in the edited view: a click picks the frontmost shape
//! under the pointer (inside a closed shape, or within reach of any
//! outline), Shift-click adds or removes it, a drag from empty space draws
//! a box selecting every shape drawn entirely inside it (Shift adds them).

use crate::editor::parameters::variants::target_contour;
pub use crate::editor::tool_input::PickShape;
use crate::editor::tool_input::{EditingTool, PointerEvent, ToolContext, ToolOutcome};
use crate::math::DVec2;
use crate::math::contour_sampling::sample_contour;
use crate::math::polygon::{bounding_box, distance_to_polyline, winding_number};
use crate::scene::SceneDef;
use crate::scene::ordered_map::OrderedMap;
use std::collections::BTreeSet;

/// Points per drawing sampled for picking.
pub const PICK_SAMPLES: usize = 96;

/// The drawings of `view` in `scene`, sampled, in file order, for picking.
pub fn pick_shapes(scene: &SceneDef, view: &str) -> Vec<PickShape> {
    pick_target_shapes(scene, view, None)
}

/// The drawings of `view` the tools edit (the variants at `variant`,
/// where drawn, else the rest drawings), sampled, in file order, for picking.
pub fn pick_target_shapes(
    scene: &SceneDef,
    view: &str,
    variant: Option<&OrderedMap<f64>>,
) -> Vec<PickShape> {
    scene
        .shapes
        .iter()
        .filter_map(|s| {
            let path = target_contour(scene, &s.name, view, variant)?;
            Some(PickShape {
                name: s.name.clone(),
                points: sample_contour(&path, PICK_SAMPLES).ok()?.points,
                closed: s.closed,
            })
        })
        .collect()
}

/// The frontmost shape at `p` (`shapes` back to front), within `reach` of
/// an outline or inside a closed shape.
pub fn shape_at(shapes: &[PickShape], p: DVec2, reach: f64) -> Option<&str> {
    shapes
        .iter()
        .rev()
        .find(|s| {
            (s.closed && winding_number(&s.points, p) != 0)
                || distance_to_polyline(&s.points, s.closed, p) <= reach
        })
        .map(|s| s.name.as_str())
}

/// A click on shape `name`: it alone is selected, or with Shift it joins
/// or leaves the selection (the viewport and the Shapes panel alike).
pub fn click_select(selection: &mut BTreeSet<String>, name: &str, shift: bool) {
    if !shift {
        *selection = BTreeSet::from([name.to_string()]);
    } else if !selection.remove(name) {
        selection.insert(name.to_string());
    }
}

/// The select tool's state: the box being dragged (the selection itself
/// is the editor's, in [`ToolContext::selection`]).
#[derive(Clone, Debug, Default)]
pub struct SelectTool {
    /// The corner where a box drag began, and whether Shift was held.
    drag: Option<(DVec2, bool)>,
    /// The box being dragged (corner, pointer), for drawing it.
    pub rubber_band: Option<(DVec2, DVec2)>,
}

impl EditingTool for SelectTool {
    /// A press on a shape selects it (Shift toggles it); a press elsewhere
    /// starts a box, and the release selects the shapes inside it (Shift
    /// adds them).
    fn pointer(&mut self, event: PointerEvent, cx: &mut ToolContext) -> ToolOutcome {
        let selection = &mut *cx.selection;
        match event {
            PointerEvent::Down { at, shift } => match shape_at(cx.shapes, at, cx.reach) {
                Some(name) => click_select(selection, name, shift),
                None => {
                    self.drag = Some((at, shift));
                    self.rubber_band = Some((at, at));
                }
            },
            PointerEvent::Move { at } => {
                if let Some((corner, _)) = self.drag {
                    self.rubber_band = Some((corner, at));
                }
            }
            PointerEvent::Up { at } => {
                if let Some((corner, shift)) = self.drag.take() {
                    self.rubber_band = None;
                    let (lo, hi) = (corner.min(at), corner.max(at));
                    let inside = cx.shapes.iter().filter(|s| {
                        bounding_box(&s.points)
                            .is_some_and(|(a, b)| a.cmpge(lo).all() && b.cmple(hi).all())
                    });
                    let names = inside.map(|s| s.name.clone());
                    if shift {
                        selection.extend(names);
                    } else {
                        *selection = names.collect();
                    }
                }
            }
        }
        ToolOutcome::Working
    }

    /// Drops the box; the selection stays.
    fn abort(&mut self, _cx: &mut ToolContext) {
        self.drag = None;
        self.rubber_band = None;
    }

    fn busy(&self) -> bool {
        self.drag.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::document::Document;
    use crate::editor::tool_input::ToolKey;

    fn square(name: &str, x: f64, y: f64, side: f64) -> PickShape {
        PickShape {
            name: name.into(),
            points: vec![
                DVec2::new(x, y),
                DVec2::new(x + side, y),
                DVec2::new(x + side, y + side),
                DVec2::new(x, y + side),
            ],
            closed: true,
        }
    }

    fn down(x: f64, y: f64, shift: bool) -> PointerEvent {
        PointerEvent::Down {
            at: DVec2::new(x, y),
            shift,
        }
    }

    #[test]
    fn click_picks_the_frontmost_shift_toggles_and_a_box_selects_what_it_holds() {
        // "big" behind, "small" in front inside it, "far" elsewhere.
        let shapes = [
            square("big", 0.0, 0.0, 4.0),
            square("small", 1.0, 1.0, 1.0),
            square("far", 10.0, 0.0, 1.0),
        ];
        let mut tool = SelectTool::default();
        let mut selection = BTreeSet::new();
        let mut document = Document::new(crate::editor::document::empty_scene(), None);
        let mut feed = |tool: &mut SelectTool, event| {
            let mut cx = ToolContext {
                document: &mut document,
                view: "front",
                selection: &mut selection,
                shapes: &shapes,
                reach: 0.1,
            };
            tool.pointer(event, &mut cx);
            cx.selection.clone()
        };
        let one = |name: &str| BTreeSet::from([name.to_string()]);
        assert_eq!(feed(&mut tool, down(1.5, 1.5, false)), one("small"));
        assert_eq!(feed(&mut tool, down(3.0, 3.0, false)), one("big"));
        assert_eq!(feed(&mut tool, down(10.5, 0.5, true)).len(), 2);
        assert_eq!(feed(&mut tool, down(10.5, 0.5, true)), one("big"));
        // A box from empty space around "small" and "far" but not all of "big".
        feed(&mut tool, down(0.5, -1.0, false));
        let at = DVec2::new(12.0, 3.0);
        feed(&mut tool, PointerEvent::Move { at });
        assert!(tool.rubber_band.is_some());
        let selected = feed(&mut tool, PointerEvent::Up { at });
        let want: BTreeSet<String> = ["far".to_string(), "small".to_string()].into();
        assert_eq!(selected, want);
        // An empty click (a box around nothing) clears the selection.
        feed(&mut tool, down(20.0, 20.0, false));
        let at = DVec2::new(20.0, 20.0);
        assert!(feed(&mut tool, PointerEvent::Up { at }).is_empty());
        // Escape drops a box under way and keeps the selection.
        feed(&mut tool, down(1.5, 1.5, false));
        feed(&mut tool, down(20.0, 20.0, false));
        assert!(tool.busy());
        let mut cx_selection = one("small");
        let mut document = Document::new(crate::editor::document::empty_scene(), None);
        let mut cx = ToolContext {
            document: &mut document,
            view: "front",
            selection: &mut cx_selection,
            shapes: &shapes,
            reach: 0.1,
        };
        assert_eq!(tool.key(ToolKey::Cancel, &mut cx), ToolOutcome::Cancelled);
        assert!(tool.rubber_band.is_none() && !tool.busy());
        assert_eq!(*cx.selection, one("small"));
    }

    #[test]
    fn an_open_curve_is_picked_near_its_line_only() {
        let curve = PickShape {
            name: "smile".into(),
            points: vec![DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0)],
            closed: false,
        };
        assert_eq!(
            shape_at(std::slice::from_ref(&curve), DVec2::new(1.0, 0.05), 0.1),
            Some("smile")
        );
        assert_eq!(shape_at(&[curve], DVec2::new(1.0, 0.5), 0.1), None);
    }
}
