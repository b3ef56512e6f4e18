//! The move tool: drags an anchor or handle of a selected shape's drawing
//! in the edited view, or whole shapes (the selection, or the shape under
//! the pointer). One drag is one undo step.

use super::commands::{contour, set_contour};
use super::document::Document;
use super::path_edit::{Grip, move_handle, pick_grip, translate};
use super::select::{PickShape, shape_at};
use super::tool_input::PointerEvent;
use crate::math::DVec2;
use std::collections::BTreeSet;

/// What a drag moves.
#[derive(Clone, Debug, PartialEq)]
enum Drag {
    /// One grip of one shape's drawing.
    Grip { shape: String, grip: Grip },
    /// Whole drawings, from where the pointer was last.
    Shapes { names: Vec<String>, last: DVec2 },
}

/// The move tool's state.
#[derive(Clone, Debug, Default)]
pub struct MoveTool {
    drag: Option<Drag>,
}

impl MoveTool {
    /// Whether a drag is under way.
    pub fn dragging(&self) -> bool {
        self.drag.is_some()
    }

    /// Feeds one pointer event. `shapes` are the drawings of `view` back to
    /// front; `reach` is the grab distance in model units. A press on no
    /// shape does nothing; an edit the scene refuses (e.g. a contour
    /// dragged flat) is skipped and the drag goes on.
    pub fn pointer(
        &mut self,
        event: PointerEvent,
        document: &mut Document,
        view: &str,
        selection: &mut BTreeSet<String>,
        shapes: &[PickShape],
        reach: f64,
    ) {
        match event {
            PointerEvent::Down { at, shift } => {
                let grip = selection.iter().find_map(|name| {
                    let path = contour(document.scene(), name, view)?;
                    pick_grip(&path, at, reach).map(|g| (name.clone(), g))
                });
                self.drag = match (grip, shape_at(shapes, at, reach)) {
                    (Some((shape, grip)), _) => Some(Drag::Grip { shape, grip }),
                    (None, Some(name)) => {
                        if !selection.contains(name) {
                            if !shift {
                                selection.clear();
                            }
                            selection.insert(name.to_string());
                        }
                        Some(Drag::Shapes {
                            names: selection.iter().cloned().collect(),
                            last: at,
                        })
                    }
                    (None, None) => None,
                };
                if self.drag.is_some() {
                    document.begin_gesture();
                }
            }
            PointerEvent::Move { at } => match &mut self.drag {
                Some(Drag::Grip { shape, grip }) => {
                    let (shape, grip) = (shape.clone(), *grip);
                    let _ = document.apply(|scene| {
                        let mut path = contour(scene, &shape, view).ok_or("no drawing")?;
                        move_handle(&mut path, grip, at);
                        set_contour(scene, &shape, view, &path)
                    });
                }
                Some(Drag::Shapes { names, last }) => {
                    let d = at - *last;
                    *last = at;
                    let names = names.clone();
                    let _ = document.apply(|scene| {
                        for name in &names {
                            if let Some(mut path) = contour(scene, name, view) {
                                translate(&mut path, d);
                                set_contour(scene, name, view, &path)?;
                            }
                        }
                        Ok(())
                    });
                }
                None => {}
            },
            PointerEvent::Up { at } => {
                if self.drag.is_some() {
                    self.pointer(
                        PointerEvent::Move { at },
                        document,
                        view,
                        selection,
                        shapes,
                        reach,
                    );
                    self.drag = None;
                    document.end_gesture();
                }
            }
        }
    }
}
