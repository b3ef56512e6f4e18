//! The move tool: drags an anchor or handle of a selected shape's drawing
//! in the edited view, or whole shapes (the selection, or the shape under
//! the pointer). One drag is one undo step.

use super::commands::{contour, set_contour};
use super::path_edit::{Grip, move_handle, pick_grip, translate};
use super::select::shape_at;
use super::tool_input::{EditingTool, PointerEvent, ToolContext, ToolOutcome};
use crate::math::DVec2;
use crate::math::contour_path::ContourPath;

/// What a drag moves. The drawings are parsed once, when it starts, and
/// moved in memory; each pointer event writes them back as path data.
#[derive(Clone, Debug, PartialEq)]
enum Drag {
    /// One grip of one shape's drawing.
    Grip {
        shape: String,
        grip: Grip,
        path: ContourPath,
    },
    /// The selected shapes' drawings in the view, from where the pointer
    /// was last.
    Shapes {
        paths: Vec<(String, ContourPath)>,
        last: DVec2,
    },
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
                    let grip = pick_grip(&path, at, cx.reach)?;
                    Some((name.clone(), grip, path))
                });
                self.drag = match (grip, shape_at(cx.shapes, at, cx.reach)) {
                    (Some((shape, grip, path)), _) => Some(Drag::Grip { shape, grip, path }),
                    (None, Some(name)) => {
                        if !cx.selection.contains(name) {
                            if !shift {
                                cx.selection.clear();
                            }
                            cx.selection.insert(name.to_string());
                        }
                        let scene = cx.document.scene();
                        let paths = cx
                            .selection
                            .iter()
                            .filter_map(|name| Some((name.clone(), contour(scene, name, view)?)))
                            .collect();
                        Some(Drag::Shapes { paths, last: at })
                    }
                    (None, None) => None,
                };
                if self.drag.is_some() {
                    cx.document.begin_gesture();
                }
            }
            PointerEvent::Move { at } => match &mut self.drag {
                Some(Drag::Grip { shape, grip, path }) => {
                    move_handle(path, *grip, at);
                    let _ = cx
                        .document
                        .apply(|scene| set_contour(scene, shape, view, path));
                }
                Some(Drag::Shapes { paths, last }) => {
                    let d = at - *last;
                    *last = at;
                    for (_, path) in paths.iter_mut() {
                        translate(path, d);
                    }
                    let _ = cx.document.apply(|scene| {
                        for (name, path) in paths.iter() {
                            set_contour(scene, name, view, path)?;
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
