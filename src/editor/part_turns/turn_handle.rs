//! The turn tool in the viewport: the left button's presses, moves and
//! releases fed to [`EditorState::feed_turn`] in the current orientation's
//! image plane, with the model's shapes as shown for picking a part; and
//! over the model the selected part's shapes outlined and its pivot drawn
//! as a handle (a ring with a cross) where it shows now.

use crate::editor::part_turns::commands::{innermost_part, part_within};
use crate::editor::part_turns::turn_tool::TurnView;
use crate::editor::state::EditorState;
use crate::editor::tool_input::{PickShape, PointerEvent};
use crate::editor::ui::viewport::{Viewport, to_model, to_screen};
use crate::math::framing::Framing;
use crate::math::orientation::Orientation;
use crate::model::{DrawOrder, Shape, ShapePose};
use bevy::prelude::Query;
use bevy_egui::egui;
use egui::{Color32, Pos2, Stroke, Vec2};

/// Points within which a press grabs the pivot's handle.
pub const HANDLE_POINTS: f64 = 9.0;

/// The handle's colour.
const HANDLE: Color32 = Color32::from_rgb(255, 140, 0);

/// What the turn tool is fed in this viewport at orientation `o` and `time`.
pub fn turn_view(area: &Viewport, framing: &Framing, o: Orientation, time: f64) -> TurnView {
    let points_per_unit = framing.pixels_per_unit / area.ppp;
    TurnView {
        orientation: o,
        time,
        points_per_unit,
        reach: HANDLE_POINTS / points_per_unit,
    }
}

/// Feeds the turn tool this frame's left-button events over the viewport.
pub fn turn_input(
    ctx: &egui::Context,
    response: &egui::Response,
    area: &Viewport,
    framing: &Framing,
    state: &mut EditorState,
    view: &TurnView,
    shapes: &[PickShape],
) {
    let Some(at) = ctx
        .input(|i| i.pointer.latest_pos())
        .map(|p| to_model(framing, area, p))
    else {
        return;
    };
    let (pressed, released, shift, moved) = ctx.input(|i| {
        (
            i.pointer.primary_pressed(),
            i.pointer.primary_released(),
            i.modifiers.shift,
            i.pointer.delta() != Vec2::ZERO,
        )
    });
    if pressed && response.hovered() {
        state.feed_turn(PointerEvent::Down { at, shift }, view, shapes);
    } else if moved && state.parts.tool.busy() {
        state.feed_turn(PointerEvent::Move { at }, view, shapes);
    }
    if released && state.parts.tool.busy() {
        state.feed_turn(PointerEvent::Up { at }, view, shapes);
    }
}

/// The selected part's shapes outlined and its pivot's handle, over the model.
pub fn turn_overlay(
    ctx: &egui::Context,
    area: &Viewport,
    framing: &Framing,
    state: &mut EditorState,
    view: &TurnView,
    shapes: &[PickShape],
) {
    let Ok(part) = state.part_to_turn() else {
        return;
    };
    let painter = ctx
        .layer_painter(egui::LayerId::new(
            egui::Order::Foreground,
            egui::Id::new("turn handle"),
        ))
        .with_clip_rect(area.rect);
    let screen = |p| to_screen(framing, area, p);
    let scene = state.document.scene();
    let outline = Stroke::new(1.5, Color32::from_rgba_unmultiplied(255, 140, 0, 200));
    for shape in shapes {
        let inside =
            innermost_part(scene, &shape.name).is_some_and(|p| part_within(scene, &p, &part));
        if inside {
            let mut points: Vec<Pos2> = shape.points.iter().map(|&p| screen(p)).collect();
            if shape.closed
                && let Some(&first) = points.first()
            {
                points.push(first);
            }
            painter.add(egui::Shape::line(points, outline));
        }
    }
    let Ok(plane) = state.pivot_plane(&part, view.orientation, view.time) else {
        return;
    };
    let c = screen(plane.image);
    let r = 7.0;
    let width = if state.parts.tool.moving_pivot() {
        2.5
    } else {
        1.5
    };
    painter.circle_stroke(
        c,
        r,
        Stroke::new(width + 1.5, Color32::from_black_alpha(140)),
    );
    painter.circle_stroke(c, r, Stroke::new(width, HANDLE));
    for d in [Vec2::new(r + 4.0, 0.0), Vec2::new(0.0, r + 4.0)] {
        painter.line_segment([c - d, c + d], Stroke::new(width, HANDLE));
    }
    painter.text(
        c + Vec2::new(r + 5.0, r + 2.0),
        egui::Align2::LEFT_TOP,
        format!("{part} pivot"),
        egui::FontId::proportional(11.0),
        HANDLE,
    );
}

/// The model's shapes as shown now, back to front (the hidden ones left
/// out), for picking a part and outlining it.
pub fn shown_shapes(
    state: &EditorState,
    orders: &Query<&DrawOrder>,
    poses: &Query<(&Shape, &ShapePose)>,
) -> Vec<PickShape> {
    let Some(order) = state.shown.root.and_then(|r| orders.get(r).ok()) else {
        return Vec::new();
    };
    let scene = state.document.scene();
    order
        .0
        .iter()
        .filter_map(|&e| poses.get(e).ok())
        .filter(|(_, pose)| pose.visible)
        .filter_map(|(shape, pose)| {
            Some(PickShape {
                name: scene.shapes.get(shape.index)?.name.clone(),
                points: pose.points.clone(),
                closed: shape.closed,
            })
        })
        .collect()
}
