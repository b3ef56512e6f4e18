//! The pitch–yaw map, painted with egui: the orientation space as a grid
//! with its key, derived and current views (paper §5 / Rivers et al.), and
//! a rule's region on it, its vertices to drag, add and delete.

use crate::math::orientation::Orientation;
use crate::math::orientation_range::OrientationRange;
use crate::math::orientation_space::{Node, NodeKind};
use bevy_egui::egui;
use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};

/// What the map shows.
pub struct MapContent<'a> {
    /// Key views: name and orientation.
    pub keys: &'a [(String, Orientation)],
    /// Every node of the space (derived views included).
    pub nodes: &'a [Node],
    /// Triangles over `nodes`, drawn when asked.
    pub triangles: Option<&'a [[usize; 3]]>,
    /// The model's orientation now.
    pub current: Orientation,
    /// The key view being edited, if any.
    pub editing: Option<&'a str>,
    /// The selected rule's region: (yaw°, pitch°) vertices as stored
    /// (unwrapped), editable; `None`: no region shown.
    pub region: Option<&'a [(f64, f64)]>,
    /// Where the model turns: outside it the map is dark.
    pub range: OrientationRange,
}

/// Tints of the map's regions: nearest a drawn view, nearest a mirrored
/// one; nearer a derived view the map keeps its ground; beyond the range
/// it is darkened.
const DRAWN_TINT: Color32 = Color32::from_rgba_premultiplied(30, 70, 40, 60);
const MIRRORED_TINT: Color32 = Color32::from_rgba_premultiplied(20, 60, 80, 60);
const DERIVED_TINT: Color32 = Color32::from_rgba_premultiplied(40, 40, 40, 40);
const BEYOND_SHADE: Color32 = Color32::from_rgba_premultiplied(0, 0, 0, 170);
const MIRROR_NODE: Color32 = Color32::from_rgb(80, 190, 210);

/// Cells of 5° shaded by the node nearest their centre (on the sphere):
/// drawn, mirrored or derived (a pole row's rotations count as the view at
/// their pole they turn), and darkened beyond the range.
fn shade_regions(painter: &egui::Painter, rect: Rect, content: &MapContent) {
    let base: Vec<&Node> = content.nodes.iter().filter(|n| !n.seam_copy).collect();
    let pole_kind = |pitch: f64| {
        base.iter()
            .find(|n| {
                n.kind != NodeKind::PoleRotation && (n.orientation.pitch - pitch).abs() < 1e-9
            })
            .map_or(NodeKind::PoleRotation, |n| n.kind)
    };
    let nodes: Vec<(crate::math::DVec3, NodeKind)> = base
        .iter()
        .map(|n| {
            let kind = match n.kind {
                NodeKind::PoleRotation => pole_kind(n.orientation.pitch),
                other => other,
            };
            (n.orientation.basis().back, kind)
        })
        .collect();
    let (columns, rows) = (72, 36);
    let (w, h) = (rect.width() / columns as f32, rect.height() / rows as f32);
    for row in 0..rows {
        for column in 0..columns {
            let o = Orientation::from_degrees(
                90.0 - 5.0 * (f64::from(row) + 0.5),
                -180.0 + 5.0 * (f64::from(column) + 0.5),
            );
            let cell = Rect::from_min_size(
                Pos2::new(rect.left() + w * column as f32, rect.top() + h * row as f32),
                Vec2::new(w + 0.5, h + 0.5),
            );
            if !content.range.contains(o) {
                painter.rect_filled(cell, 0.0, BEYOND_SHADE);
                continue;
            }
            let back = o.basis().back;
            let nearest = nodes
                .iter()
                .max_by(|a, b| a.0.dot(back).total_cmp(&b.0.dot(back)))
                .map(|n| n.1);
            let tint = match nearest {
                Some(NodeKind::Key(_)) => DRAWN_TINT,
                Some(NodeKind::Mirror) => MIRRORED_TINT,
                _ => DERIVED_TINT,
            };
            painter.rect_filled(cell, 0.0, tint);
        }
    }
}

/// What the user did on the map.
pub enum MapAction {
    /// Clicked empty space: go to this orientation.
    GoTo(Orientation),
    /// Clicked a key view: edit it.
    EditKey(usize),
    /// Started dragging region vertex k.
    GrabVertex(usize),
    /// Dragged region vertex k to (yaw°, pitch°) (yaw kept near its old value).
    MoveVertex(usize, (f64, f64)),
    /// Let go of the dragged vertex.
    ReleaseVertex,
    /// Double-clicked near the region's edge from vertex k: a vertex there.
    InsertVertex(usize, (f64, f64)),
    /// Right-clicked region vertex k: delete it.
    DeleteVertex(usize),
}

/// Pixels from a region vertex within which the pointer takes it.
const VERTEX_GRAB: f32 = 7.0;

/// Map position of (yaw°, pitch°), yaw not wrapped (it may lie off the map).
fn map_degrees(rect: Rect, (yaw, pitch): (f64, f64)) -> Pos2 {
    Pos2::new(
        rect.left() + rect.width() * ((yaw + 180.0) / 360.0) as f32,
        rect.top() + rect.height() * ((90.0 - pitch) / 180.0) as f32,
    )
}

/// (yaw°, pitch°) at a map position, yaw moved by whole turns to lie
/// within 180° of `near`.
fn degrees_at(rect: Rect, p: Pos2, near: f64) -> (f64, f64) {
    let yaw = -180.0 + 360.0 * f64::from((p.x - rect.left()) / rect.width());
    let pitch = 90.0 - 180.0 * f64::from((p.y - rect.top()) / rect.height());
    let yaw = yaw + 360.0 * ((near - yaw) / 360.0).round();
    (yaw, pitch.clamp(-90.0, 90.0))
}

/// The region drawn on the map (and its copies a turn to each side, so a
/// polygon across the seam shows on both edges), and what the pointer did
/// to its vertices.
fn region_on_map(
    ui: &egui::Ui,
    painter: &egui::Painter,
    response: &egui::Response,
    rect: Rect,
    region: &[(f64, f64)],
) -> Option<MapAction> {
    let clipped = painter.with_clip_rect(rect);
    let fill = Color32::from_rgba_unmultiplied(255, 170, 60, 40);
    let edge = Stroke::new(1.5, Color32::from_rgb(255, 170, 60));
    for turn in [-360.0, 0.0, 360.0] {
        let points: Vec<Pos2> = region
            .iter()
            .map(|&(y, p)| map_degrees(rect, (y + turn, p)))
            .collect();
        clipped.add(egui::Shape::closed_line(points.clone(), edge));
        // egui fills convex polygons only; the outline is exact, the tint a hint.
        clipped.add(egui::Shape::convex_polygon(points, fill, Stroke::NONE));
    }
    // The vertices, at the copy nearest the map.
    let shown: Vec<Pos2> = region
        .iter()
        .map(|&(y, p)| {
            let wrapped = (y + 180.0).rem_euclid(360.0) - 180.0;
            map_degrees(rect, (wrapped, p))
        })
        .collect();
    for p in &shown {
        painter.circle_filled(*p, 4.0, Color32::from_rgb(255, 170, 60));
    }
    let id = response.id.with("dragged_vertex");
    let pointer = response.interact_pointer_pos().or(response.hover_pos());
    let near = |q: Pos2| {
        shown
            .iter()
            .enumerate()
            .map(|(k, p)| (k, p.distance(q)))
            .filter(|(_, d)| *d < VERTEX_GRAB)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(k, _)| k)
    };
    let dragged: Option<usize> = ui.data(|d| d.get_temp(id));
    // A drag starts a few pixels after the press: take the vertex pressed on.
    let pressed_at = ui.input(|i| i.pointer.press_origin()).or(pointer);
    if response.drag_started()
        && let Some(k) = pressed_at.and_then(near)
    {
        ui.data_mut(|d| d.insert_temp(id, k));
        return Some(MapAction::GrabVertex(k));
    }
    if let Some(k) = dragged {
        if response.drag_stopped() || !response.dragged() {
            ui.data_mut(|d| d.remove::<usize>(id));
            return Some(MapAction::ReleaseVertex);
        }
        if let Some(q) = pointer {
            return Some(MapAction::MoveVertex(k, degrees_at(rect, q, region[k].0)));
        }
    }
    if response.secondary_clicked()
        && let Some(k) = pointer.and_then(near)
    {
        return Some(MapAction::DeleteVertex(k));
    }
    if response.double_clicked()
        && let Some(q) = pointer
    {
        // After the vertex starting the nearest edge (edges at their shown copies).
        let n = shown.len();
        let distance = |k: usize| {
            let (a, b) = (shown[k], shown[(k + 1) % n]);
            let ab = b - a;
            let t = ((q - a).dot(ab) / ab.length_sq().max(1e-6)).clamp(0.0, 1.0);
            (a + ab * t).distance(q)
        };
        let k = (0..n).min_by(|&a, &b| distance(a).total_cmp(&distance(b)))?;
        return Some(MapAction::InsertVertex(k, degrees_at(rect, q, region[k].0)));
    }
    None
}

/// Yaw −180…180 left to right, pitch 90…−90 top to bottom.
fn map_point(rect: Rect, o: Orientation) -> Pos2 {
    let yaw = o.yaw.to_degrees();
    let pitch = o.pitch.to_degrees();
    Pos2::new(
        rect.left() + rect.width() * ((yaw + 180.0) / 360.0) as f32,
        rect.top() + rect.height() * ((90.0 - pitch) / 180.0) as f32,
    )
}

fn map_orientation(rect: Rect, p: Pos2) -> Orientation {
    let yaw = -180.0 + 360.0 * f64::from((p.x - rect.left()) / rect.width());
    let pitch = 90.0 - 180.0 * f64::from((p.y - rect.top()) / rect.height());
    Orientation::from_degrees(pitch.clamp(-90.0, 90.0), yaw)
}

/// Draws the pitch–yaw map `width` wide; returns what was clicked.
pub fn orientation_map(ui: &mut egui::Ui, width: f32, content: &MapContent) -> Option<MapAction> {
    let (response, painter) =
        ui.allocate_painter(Vec2::new(width, width / 2.0), Sense::click_and_drag());
    painter.rect_filled(response.rect, 2.0, Color32::from_gray(30));
    // Inset, so that the poles' and the seam's markers are not cut.
    let rect = response.rect.shrink(7.0);
    paint_grid(&painter, rect);
    shade_regions(&painter, rect, content);
    if let Some(triangles) = content.triangles {
        paint_triangulation(&painter, rect, content, triangles);
    }
    paint_derived_nodes(&painter, rect, content);
    let hovered_key = paint_key_views(&painter, rect, content, response.hover_pos());
    let now = map_point(rect, content.current.normalized());
    painter.circle_stroke(now, 6.0, Stroke::new(2.0, Color32::from_rgb(255, 90, 90)));
    if let Some(region) = content.region.filter(|r| r.len() >= 3)
        && let Some(action) = region_on_map(ui, &painter, &response, rect, region)
    {
        return Some(action);
    }
    let response = response.on_hover_text(
        "Orientation space: key views (green; click to edit), mirrored views (blue), \
         derived views (grey), now (red); the map is tinted by the nearest view, and dark \
         beyond the scene's range, where the model does not turn. Click anywhere to go there. The selected rule's region (orange): \
         drag a vertex, double-click an edge to add one, right-click one to delete it.",
    );
    if response.clicked() {
        return match (hovered_key, response.interact_pointer_pos()) {
            (Some(k), _) => Some(MapAction::EditKey(k)),
            (None, Some(p)) => Some(MapAction::GoTo(map_orientation(rect, p))),
            _ => None,
        };
    }
    None
}

/// The map's grid: every 45° of yaw and of pitch.
fn paint_grid(painter: &egui::Painter, rect: Rect) {
    let grid = Stroke::new(1.0, Color32::from_gray(55));
    for k in 0..=8 {
        let x = rect.left() + rect.width() * k as f32 / 8.0;
        painter.line_segment(
            [Pos2::new(x, rect.top()), Pos2::new(x, rect.bottom())],
            grid,
        );
    }
    for k in 0..=4 {
        let y = rect.top() + rect.height() * k as f32 / 4.0;
        painter.line_segment(
            [Pos2::new(rect.left(), y), Pos2::new(rect.right(), y)],
            grid,
        );
    }
}

/// The orientation space's triangles (of node indices) whose corners all
/// lie within the map's yaw range.
fn paint_triangulation(
    painter: &egui::Painter,
    rect: Rect,
    content: &MapContent,
    triangles: &[[usize; 3]],
) {
    let inside = |o: &Orientation| (-std::f64::consts::PI..=std::f64::consts::PI).contains(&o.yaw);
    let edge = Stroke::new(1.0, Color32::from_rgba_unmultiplied(120, 160, 220, 90));
    for t in triangles {
        let corners = t.map(|i| content.nodes.get(i).map(|n| n.orientation));
        if let [Some(a), Some(b), Some(c)] = corners
            && [a, b, c].iter().all(inside)
        {
            let [a, b, c] = [a, b, c].map(|o| map_point(rect, o));
            painter.line_segment([a, b], edge);
            painter.line_segment([b, c], edge);
            painter.line_segment([c, a], edge);
        }
    }
}

/// The nodes that are not key views (nor seam copies): mirrored views
/// larger and blue, derived ones small and grey.
fn paint_derived_nodes(painter: &egui::Painter, rect: Rect, content: &MapContent) {
    for node in content
        .nodes
        .iter()
        .filter(|n| !n.seam_copy && !matches!(n.kind, NodeKind::Key(_)))
    {
        let (radius, colour) = match node.kind {
            NodeKind::Mirror => (3.5, MIRROR_NODE),
            _ => (2.0, Color32::from_gray(150)),
        };
        painter.circle_filled(map_point(rect, node.orientation), radius, colour);
    }
}

/// The key views as labelled dots (the edited one gold); returns the
/// index of the one under `pointer`.
fn paint_key_views(
    painter: &egui::Painter,
    rect: Rect,
    content: &MapContent,
    pointer: Option<Pos2>,
) -> Option<usize> {
    let mut hovered_key = None;
    for (k, (name, o)) in content.keys.iter().enumerate() {
        let p = map_point(rect, o.normalized());
        let editing = content.editing == Some(name.as_str());
        let colour = if editing {
            Color32::from_rgb(255, 200, 60)
        } else {
            Color32::from_rgb(90, 200, 120)
        };
        painter.circle_filled(p, 5.0, colour);
        painter.text(
            p + Vec2::new(7.0, -7.0),
            egui::Align2::LEFT_BOTTOM,
            name,
            egui::FontId::proportional(11.0),
            Color32::from_gray(220),
        );
        if pointer.is_some_and(|q| q.distance(p) < 7.0) {
            hovered_key = Some(k);
        }
    }
    hovered_key
}
