//! Selecting shapes in the edited view: a click picks the frontmost shape
//! under the pointer (inside a closed shape, or within reach of any
//! outline), Shift-click adds or removes it, a drag from empty space draws
//! a box selecting every shape drawn entirely inside it (Shift adds them).

use super::commands::contour;
use super::tool_input::PointerEvent;
use crate::math::DVec2;
use crate::math::contour_sampling::sample_contour;
use crate::math::polygon::{bounding_box, distance_to_polyline, winding_number};
use crate::scene::SceneDef;
use std::collections::BTreeSet;

/// A shape as the selection sees it: its name and its drawing as a polyline.
#[derive(Clone, Debug)]
pub struct PickShape {
    /// The shape's name.
    pub name: String,
    /// Its drawing in the edited view, sampled.
    pub points: Vec<DVec2>,
    /// Closed (pickable inside) or an open curve.
    pub closed: bool,
}

/// Points per drawing sampled for picking.
pub const PICK_SAMPLES: usize = 96;

/// The drawings of `view` in `scene`, sampled, in file order, for picking.
pub fn pick_shapes(scene: &SceneDef, view: &str) -> Vec<PickShape> {
    scene
        .shapes
        .iter()
        .filter_map(|s| {
            let path = contour(scene, &s.name, view)?;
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

/// The box-select tool's state and the selection it edits.
#[derive(Clone, Debug, Default)]
pub struct SelectTool {
    /// The selected shapes, by name.
    pub selection: BTreeSet<String>,
    /// The corner where a box drag began, and whether Shift was held.
    drag: Option<(DVec2, bool)>,
    /// The box being dragged (corner, pointer), for drawing it.
    pub rubber_band: Option<(DVec2, DVec2)>,
}

impl SelectTool {
    /// Feeds one pointer event over `shapes` (back to front).
    pub fn pointer(&mut self, event: PointerEvent, shapes: &[PickShape], reach: f64) {
        match event {
            PointerEvent::Down { at, shift } => match shape_at(shapes, at, reach) {
                Some(name) => {
                    let name = name.to_string();
                    if shift {
                        if !self.selection.remove(&name) {
                            self.selection.insert(name);
                        }
                    } else {
                        self.selection = BTreeSet::from([name]);
                    }
                }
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
                    let inside = shapes.iter().filter(|s| {
                        bounding_box(&s.points)
                            .is_some_and(|(a, b)| a.cmpge(lo).all() && b.cmple(hi).all())
                    });
                    let names = inside.map(|s| s.name.clone());
                    if shift {
                        self.selection.extend(names);
                    } else {
                        self.selection = names.collect();
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        tool.pointer(down(1.5, 1.5, false), &shapes, 0.1);
        assert_eq!(tool.selection, BTreeSet::from(["small".to_string()]));
        tool.pointer(down(3.0, 3.0, false), &shapes, 0.1);
        assert_eq!(tool.selection, BTreeSet::from(["big".to_string()]));
        tool.pointer(down(10.5, 0.5, true), &shapes, 0.1);
        assert_eq!(tool.selection.len(), 2);
        tool.pointer(down(10.5, 0.5, true), &shapes, 0.1);
        assert_eq!(tool.selection, BTreeSet::from(["big".to_string()]));
        // A box from empty space around "small" and "far" but not all of "big".
        tool.pointer(down(0.5, -1.0, false), &shapes, 0.1);
        tool.pointer(
            PointerEvent::Move {
                at: DVec2::new(12.0, 3.0),
            },
            &shapes,
            0.1,
        );
        assert!(tool.rubber_band.is_some());
        tool.pointer(
            PointerEvent::Up {
                at: DVec2::new(12.0, 3.0),
            },
            &shapes,
            0.1,
        );
        let want: BTreeSet<String> = ["far".to_string(), "small".to_string()].into();
        assert_eq!(tool.selection, want);
        // An empty click (a box around nothing) clears the selection.
        tool.pointer(down(20.0, 20.0, false), &shapes, 0.1);
        tool.pointer(
            PointerEvent::Up {
                at: DVec2::new(20.0, 20.0),
            },
            &shapes,
            0.1,
        );
        assert!(tool.selection.is_empty());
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
