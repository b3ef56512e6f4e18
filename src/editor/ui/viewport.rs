//! The viewport: the shaded model with the pointer on it — zoom, pan, turn, or,
//! while a key view is edited, the tool in use (fed model coordinates through
//! [`EditorState::feed`]; the turn tool's are
//! [`crate::editor::part_turns::turn_handle`]'s) — and the overlays drawn on it
//! (selection, grips, the pen's curve, the box).

use crate::editor::parameters::target::EditTarget;
use crate::editor::parameters::variants::target_contour;
use crate::editor::shapes::path_edit::{self, grips};
use crate::editor::shapes::select::pick_target_shapes;
use crate::editor::state::{EditorState, Tool};
use crate::editor::tool_input::PointerEvent;
use crate::editor::tools::ToolInput;
use crate::math::DVec2;
use crate::math::contour_sampling::sample_contour;
use crate::math::framing::Framing;
use crate::model::{ModelOrientation, ModelRoll};
use crate::view::camera::PIXELS_PER_LINE;
use crate::view::camera::{DragKind, drag_kind, roll_by_drag, unrolled_drag};
use crate::view::{ModelCamera, orbit};
use bevy::prelude::*;
use bevy_egui::egui;
use egui::{Color32, Pos2, Rect, Stroke, Vec2};

/// Pixels within which the pointer grabs a point or closes a contour.
pub const GRAB_PIXELS: f64 = 7.0;

/// The viewport's rectangle in points, the window's pixels per point, and
/// the camera's framing (model units ↔ pixels), when the camera has one.
pub struct Viewport {
    /// Where it is in the window, in points.
    pub rect: Rect,
    /// Physical pixels per point.
    pub ppp: f64,
    /// The camera's framing.
    pub framing: Option<Framing>,
}

/// The model point under the window point `p`.
pub fn to_model(framing: &Framing, area: &Viewport, p: Pos2) -> DVec2 {
    let q = DVec2::new(
        f64::from(p.x - area.rect.min.x),
        f64::from(p.y - area.rect.min.y),
    );
    framing.to_model(q * area.ppp)
}

/// The window point showing the model point `p`.
pub fn to_screen(framing: &Framing, area: &Viewport, p: DVec2) -> Pos2 {
    let q = framing.to_pixel(p) / area.ppp;
    Pos2::new(area.rect.min.x + q.x as f32, area.rect.min.y + q.y as f32)
}

/// The pointer in the viewport: the wheel zooms, the right or middle
/// button pans; a left drag turns the model (a virtual trackball: a drag
/// that starts outside the ball rolls it), or, while a key view is edited,
/// feeds the tool in use; the turn tool's left drags are its own.
pub fn viewport_input(
    ctx: &egui::Context,
    response: &egui::Response,
    area: &Viewport,
    state: &mut EditorState,
    orientations: &mut Query<&mut ModelOrientation>,
    rolls: &mut Query<&mut ModelRoll>,
    cameras: &mut Query<&mut ModelCamera>,
) {
    zoom_and_pan(ctx, response, area, state, cameras);
    if state.tool == Tool::TurnPart {
        return;
    }
    let (Some(view), Some(framing)) = (state.editing_view.clone(), area.framing) else {
        if response.dragged_by(egui::PointerButton::Primary) {
            turn_by_drag(ctx, response, area, state, orientations, rolls);
        }
        return;
    };
    let reach = GRAB_PIXELS * area.ppp / framing.pixels_per_unit;
    let events = tool_events(ctx, response, area, &framing);
    if !events.is_empty() {
        feed_tool(state, &view, events, reach);
    }
}

/// The wheel over the viewport zooms the camera; a right or middle drag
/// pans it.
fn zoom_and_pan(
    ctx: &egui::Context,
    response: &egui::Response,
    area: &Viewport,
    state: &EditorState,
    cameras: &mut Query<&mut ModelCamera>,
) {
    let Some(mut camera) = state.shown.camera.and_then(|c| cameras.get_mut(c).ok()) else {
        return;
    };
    if response.hovered() {
        let scroll = ctx.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            camera.zoom_by_lines(f64::from(scroll) / PIXELS_PER_LINE);
        }
    }
    if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
    {
        let d = response.drag_delta();
        camera.pan += DVec2::new(f64::from(d.x), -f64::from(d.y)) * area.ppp;
    }
}

/// Not drawing: a left drag turns the model, or rolls it when it started
/// outside the trackball.
fn turn_by_drag(
    ctx: &egui::Context,
    response: &egui::Response,
    area: &Viewport,
    state: &EditorState,
    orientations: &mut Query<&mut ModelOrientation>,
    rolls: &mut Query<&mut ModelRoll>,
) {
    let local = |p: egui::Pos2| {
        DVec2::new(
            f64::from(p.x - area.rect.left()),
            f64::from(p.y - area.rect.top()),
        )
    };
    let size = DVec2::new(f64::from(area.rect.width()), f64::from(area.rect.height()));
    let press = ctx.input(|i| i.pointer.press_origin()).map(local);
    let d = response.drag_delta();
    let drag = DVec2::new(f64::from(d.x), f64::from(d.y));
    let rolling = press.is_some_and(|p| drag_kind(p, size) == DragKind::Roll);
    let root = state.shown.root;
    if rolling {
        if let (Some(at), Some(mut roll)) = (
            response.interact_pointer_pos().map(local),
            root.and_then(|r| rolls.get_mut(r).ok()),
        ) {
            roll.0 = roll_by_drag(roll.0, at - drag, at, size);
        }
    } else if let Some(mut o) = root.and_then(|r| orientations.get_mut(r).ok()) {
        // Points, as before: a drag turns as far at any window scale;
        // on a rolled picture, along the picture's own axes.
        let roll = area.framing.map_or(0.0, |f| f.roll);
        o.0 = orbit(o.0, unrolled_drag(drag, roll));
    }
}

/// This frame's left-button events for the tool, in model coordinates: a
/// press over the viewport, a move, a release. A quick click can press and
/// release within one frame: both count.
fn tool_events(
    ctx: &egui::Context,
    response: &egui::Response,
    area: &Viewport,
    framing: &Framing,
) -> Vec<PointerEvent> {
    let pointer = ctx.input(|i| i.pointer.latest_pos());
    let Some(at) = pointer.map(|p| to_model(framing, area, p)) else {
        return Vec::new();
    };
    let (pressed, released, shift) = ctx.input(|i| {
        (
            i.pointer.primary_pressed(),
            i.pointer.primary_released(),
            i.modifiers.shift,
        )
    });
    let mut events = Vec::new();
    if pressed && response.hovered() {
        events.push(PointerEvent::Down { at, shift });
    } else if ctx.input(|i| i.pointer.delta() != Vec2::ZERO) {
        // Moved since the last frame (egui's `is_moving` is a smoothed
        // velocity, zero at a low frame rate: drags would not show live).
        events.push(PointerEvent::Move { at });
    }
    if released {
        events.push(PointerEvent::Up { at });
    }
    events
}

/// Feeds `events` to the tool in use over the shapes drawn in `view` (or
/// their variants), picked once per document revision.
fn feed_tool(state: &mut EditorState, view: &str, events: Vec<PointerEvent>, reach: f64) {
    let revision = state.document.revision();
    let variant = state.edit_target().at().cloned();
    let picks = match state.shown.picks.take() {
        Some(p) if p.0 == revision && p.1 == view && p.2 == variant => p,
        _ => {
            let shapes = pick_target_shapes(state.document.scene(), view, variant.as_ref());
            (revision, view.to_string(), variant, shapes)
        }
    };
    for event in events {
        state.feed(ToolInput::Pointer(event), &picks.3, reach);
    }
    // Kept for the next event; stale once an edit raises the revision.
    state.shown.picks = Some(picks);
}

/// What the viewport draws over the model while a key view is edited: the
/// selected drawings (with their grips for the move tool), the pen's curve,
/// the select tool's box.
pub fn overlays(ctx: &egui::Context, area: &Viewport, framing: &Framing, state: &EditorState) {
    let painter = ctx
        .layer_painter(egui::LayerId::new(
            egui::Order::Foreground,
            egui::Id::new("overlay"),
        ))
        .with_clip_rect(area.rect);
    let screen = |p: DVec2| to_screen(framing, area, p);
    let Some(view) = &state.editing_view else {
        return;
    };
    let blue = Color32::from_rgb(40, 120, 255);
    let target = state.edit_target();
    for name in &state.selection {
        let Some(path) = target_contour(state.document.scene(), name, view, target.at()) else {
            continue;
        };
        if let Ok(sampled) = sample_contour(&path, 200) {
            let mut points: Vec<Pos2> = sampled.points.iter().map(|&p| screen(p)).collect();
            if path.closed
                && let Some(&first) = points.first()
            {
                points.push(first);
            }
            painter.add(egui::Shape::line(points, Stroke::new(1.5, blue)));
        }
        // No grips where the move tool refuses to edit (a parameter between keys).
        if matches!(state.tool, Tool::Move) && !matches!(target, EditTarget::Refused(_)) {
            let all = grips(&path);
            for (grip, at) in &all {
                let p = screen(*at);
                match grip {
                    path_edit::Grip::Anchor(_) => {
                        painter.rect_filled(
                            Rect::from_center_size(p, Vec2::splat(6.0)),
                            0.0,
                            Color32::WHITE,
                        );
                        painter.rect_stroke(
                            Rect::from_center_size(p, Vec2::splat(6.0)),
                            0.0,
                            Stroke::new(1.0, blue),
                            egui::StrokeKind::Middle,
                        );
                    }
                    path_edit::Grip::In(i) | path_edit::Grip::Out(i) => {
                        if let Some(a) =
                            path_edit::grip_position(&path, path_edit::Grip::Anchor(*i))
                        {
                            painter.line_segment([screen(a), p], Stroke::new(1.0, blue));
                        }
                        painter.circle_filled(p, 3.0, blue);
                    }
                }
            }
        }
    }
    if let Some(preview) = state.pen.preview(false)
        && let Ok(sampled) = sample_contour(&preview, 200)
    {
        let points: Vec<Pos2> = sampled.points.iter().map(|&p| screen(p)).collect();
        painter.add(egui::Shape::line(
            points,
            Stroke::new(1.5, Color32::from_rgb(255, 120, 0)),
        ));
    }
    for node in state.pen.nodes() {
        painter.circle_filled(screen(node.anchor), 3.5, Color32::from_rgb(255, 120, 0));
    }
    if let Some((a, b)) = state.select.rubber_band {
        let r = Rect::from_two_pos(screen(a), screen(b));
        painter.rect_stroke(r, 0.0, Stroke::new(1.0, blue), egui::StrokeKind::Middle);
    }
}
