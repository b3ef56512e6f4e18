//! The move tool: drags an anchor or handle of a selected shape's drawing
//! in the edited view, or whole shapes (the selection, or the shape under
//! the pointer). One drag is one undo step.

use super::commands::{contour, set_contour};
use super::edit_error::EditError;
use super::path_edit::{Grip, move_handle, pick_grip, translate};
use super::select::shape_at;
use super::tool_input::{EditingTool, PointerEvent, ToolContext, ToolOutcome};
use crate::math::DVec2;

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

impl EditingTool for MoveTool {
    /// A press on a grip of a selected drawing drags that grip; on a shape,
    /// the selection (the shape joins it first, Shift adds it). A press on
    /// no shape does nothing; an edit the scene refuses (e.g. a contour
    /// dragged flat) is skipped and the drag goes on. One drag is one undo
    /// step.
    fn pointer(&mut self, event: PointerEvent, cx: &mut ToolContext) -> ToolOutcome {
        let view = cx.view;
        match event {
            PointerEvent::Down { at, shift } => {
                let grip = cx.selection.iter().find_map(|name| {
                    let path = contour(cx.document.scene(), name, view)?;
                    pick_grip(&path, at, cx.reach).map(|g| (name.clone(), g))
                });
                self.drag = match (grip, shape_at(cx.shapes, at, cx.reach)) {
                    (Some((shape, grip)), _) => Some(Drag::Grip { shape, grip }),
                    (None, Some(name)) => {
                        if !cx.selection.contains(name) {
                            if !shift {
                                cx.selection.clear();
                            }
                            cx.selection.insert(name.to_string());
                        }
                        Some(Drag::Shapes {
                            names: cx.selection.iter().cloned().collect(),
                            last: at,
                        })
                    }
                    (None, None) => None,
                };
                if self.drag.is_some() {
                    cx.document.begin_gesture();
                }
            }
            PointerEvent::Move { at } => match &mut self.drag {
                Some(Drag::Grip { shape, grip }) => {
                    let (shape, grip) = (shape.clone(), *grip);
                    let _ = cx.document.apply(|scene| {
                        let mut path = contour(scene, &shape, view)
                            .ok_or(EditError::no_such("drawing", &shape))?;
                        move_handle(&mut path, grip, at);
                        set_contour(scene, &shape, view, &path)
                    });
                }
                Some(Drag::Shapes { names, last }) => {
                    let d = at - *last;
                    *last = at;
                    let names = names.clone();
                    let _ = cx.document.apply(|scene| {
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
                    self.pointer(PointerEvent::Move { at }, cx);
                    self.drag = None;
                    cx.document.end_gesture();
                }
            }
        }
        ToolOutcome::Working
    }

    /// Drops the drag: the drawings go back to where it found them.
    fn abort(&mut self, cx: &mut ToolContext) {
        if self.drag.take().is_some() {
            cx.document.abort_gesture();
        }
    }

    fn busy(&self) -> bool {
        self.drag.is_some()
    }
}
