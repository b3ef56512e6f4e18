//! The move tool: drags an anchor or handle of a selected shape's drawing
//! in the edited view, or whole shapes (the selection, or the shape under
//! the pointer). One drag is one undo step. It edits the rest drawings,
//! or, when [`MoveTool::variant`] is set, the shapes' variants there (a
//! key value or a combination; a shape's variant made from what it shows
//! there when it has none, see [`crate::editor::parameters::variants`]).

use crate::editor::parameters::variants::{set_target_contour, target_contour};
use crate::editor::shapes::path_edit::{Grip, move_handle, pick_grip, translate};
use crate::editor::shapes::select::shape_at;
use crate::editor::tool_input::{EditingTool, PointerEvent, ToolContext, ToolOutcome};
use crate::math::DVec2;
use crate::math::contour_path::ContourPath;
use crate::scene::ordered_map::OrderedMap;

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
    /// The variant drawings it edits (parameter → key value), or `None`:
    /// the rest drawings. Read when a drag starts.
    pub variant: Option<OrderedMap<f64>>,
    /// The variant of the drag under way.
    dragging: Option<OrderedMap<f64>>,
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
                let variant = self.variant.clone();
                let target = variant.as_ref();
                let grip = cx.selection.iter().find_map(|name| {
                    let path = target_contour(cx.document.scene(), name, view, target)?;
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
                            .filter_map(|name| {
                                Some((name.clone(), target_contour(scene, name, view, target)?))
                            })
                            .collect();
                        Some(Drag::Shapes { paths, last: at })
                    }
                    (None, None) => None,
                };
                if self.drag.is_some() {
                    self.dragging = variant;
                    cx.document.begin_gesture();
                }
            }
            PointerEvent::Move { at } => match &mut self.drag {
                Some(Drag::Grip { shape, grip, path }) => {
                    move_handle(path, *grip, at);
                    let target = self.dragging.as_ref();
                    let _ = cx
                        .document
                        .apply(|scene| set_target_contour(scene, shape, view, target, path));
                }
                Some(Drag::Shapes { paths, last }) => {
                    let d = at - *last;
                    *last = at;
                    for (_, path) in paths.iter_mut() {
                        translate(path, d);
                    }
                    let target = self.dragging.as_ref();
                    let _ = cx.document.apply(|scene| {
                        for (name, path) in paths.iter() {
                            set_target_contour(scene, name, view, target, path)?;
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
