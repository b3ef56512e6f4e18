//! The view cube, painted with egui: the model's axes as a cube turned to
//! the current orientation; click a face, an edge or a corner for that
//! view, drag to turn.

use crate::math::DVec3;
use crate::math::orientation::Orientation;
use crate::math::orientation::ViewBasis;
use bevy_egui::egui;
use egui::{Color32, Pos2, Sense, Stroke, Vec2};

/// The cube's six faces: the direction each faces (model space: x right,
/// y up, z towards the front camera) and its label.
const FACES: [([i32; 3], &str); 6] = [
    ([0, 0, 1], "Front"),
    ([0, 0, -1], "Back"),
    ([1, 0, 0], "Right"),
    ([-1, 0, 0], "Left"),
    ([0, 1, 0], "Top"),
    ([0, -1, 0], "Bottom"),
];

/// The 26 views of the cube: faces, edges and corners, as (direction in
/// model space x right, y up, z towards the front camera).
fn cube_directions() -> Vec<[i32; 3]> {
    let mut all = Vec::new();
    for x in -1..=1 {
        for y in -1..=1 {
            for z in -1..=1 {
                if (x, y, z) != (0, 0, 0) {
                    all.push([x, y, z]);
                }
            }
        }
    }
    all
}

/// The orientation looking from direction `d` (model space) at the model.
pub fn orientation_from(d: [i32; 3]) -> Orientation {
    let (x, y, z) = (f64::from(d[0]), f64::from(d[1]), f64::from(d[2]));
    let pitch = y.atan2(x.hypot(z));
    let yaw = if x == 0.0 && z == 0.0 {
        0.0
    } else {
        x.atan2(z)
    };
    Orientation { pitch, yaw }
}

/// The cube as drawn: its centre and size on screen, seen at an orientation.
struct CubeProjection {
    centre: Pos2,
    size: f32,
    basis: ViewBasis,
}

impl CubeProjection {
    /// Screen position of a model direction, and its depth towards the
    /// viewer (positive: it faces the viewer).
    fn project(&self, d: [f64; 3]) -> (Pos2, f64) {
        let v = DVec3::new(d[0], d[1], d[2]);
        let p = self.basis.project(v);
        let depth = self.basis.depth(v);
        (
            self.centre + Vec2::new(p.x as f32, -p.y as f32) * self.size * 0.28,
            depth,
        )
    }

    /// Paints face `d` (facing the viewer by `depth`) with its label `name`:
    /// the square of its centre ± the two other axes, lighter the more it
    /// faces the viewer.
    fn paint_face(&self, painter: &egui::Painter, d: [i32; 3], name: &str, depth: f64) {
        let axes: Vec<[f64; 3]> = (0..3)
            .filter(|&i| d[i] == 0)
            .map(|i| {
                let mut a = [0.0; 3];
                a[i] = 1.0;
                a
            })
            .collect();
        let c = d.map(f64::from);
        let corner = |s: f64, t: f64| {
            self.project([
                c[0] + s * axes[0][0] + t * axes[1][0],
                c[1] + s * axes[0][1] + t * axes[1][1],
                c[2] + s * axes[0][2] + t * axes[1][2],
            ])
            .0
        };
        let points = vec![
            corner(-1.0, -1.0),
            corner(1.0, -1.0),
            corner(1.0, 1.0),
            corner(-1.0, 1.0),
        ];
        let shade = (60.0 + 140.0 * depth.clamp(0.0, 1.0)) as u8;
        painter.add(egui::Shape::convex_polygon(
            points,
            Color32::from_rgb(shade / 2, shade / 2 + 20, shade),
            Stroke::new(1.0, Color32::from_gray(20)),
        ));
        painter.text(
            self.project(c).0,
            egui::Align2::CENTER_CENTER,
            name,
            egui::FontId::proportional(10.0),
            Color32::WHITE,
        );
    }

    /// The view nearest `p` of those facing the viewer: a face centre, an
    /// edge midpoint or a corner.
    fn nearest_view(&self, p: Pos2) -> Option<Orientation> {
        cube_directions()
            .into_iter()
            .map(|d| (d, self.project(d.map(f64::from))))
            .filter(|(_, (_, depth))| *depth > 1e-6)
            .min_by(|a, b| a.1.0.distance(p).total_cmp(&b.1.0.distance(p)))
            .map(|(d, _)| orientation_from(d))
    }
}

/// The orientation `current` turned by a drag of `d` points on the cube.
fn dragged_orientation(current: Orientation, d: Vec2) -> Orientation {
    let pitch = (current.pitch + f64::from(d.y).to_radians() * 0.6)
        .clamp(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
    let yaw = current.yaw - f64::from(d.x).to_radians() * 0.6;
    Orientation { pitch, yaw }.normalized()
}

/// Draws the view cube `size` wide for `current`; returns the orientation
/// clicked (a face, edge or corner) or dragged to.
pub fn view_cube(ui: &mut egui::Ui, size: f32, current: Orientation) -> Option<Orientation> {
    let (response, painter) = ui.allocate_painter(Vec2::splat(size), Sense::click_and_drag());
    let cube = CubeProjection {
        centre: response.rect.center(),
        size,
        basis: current.basis(),
    };
    let mut drawn: Vec<(f64, [i32; 3], &str)> = FACES
        .iter()
        .map(|(d, n)| (cube.project(d.map(f64::from)).1, *d, *n))
        .collect();
    drawn.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (depth, d, name) in drawn {
        if depth > 1e-6 {
            cube.paint_face(&painter, d, name, depth);
        }
    }
    let response =
        response.on_hover_text("View cube: click a face, an edge or a corner; drag to turn");
    if response.dragged() {
        return Some(dragged_orientation(current, response.drag_delta()));
    }
    if response.clicked()
        && let Some(p) = response.interact_pointer_pos()
    {
        return cube.nearest_view(p);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_faces_edges_and_corners_give_their_views() {
        let deg = |o: Orientation| (o.pitch.to_degrees().round(), o.yaw.to_degrees().round());
        assert_eq!(deg(orientation_from([0, 0, 1])), (0.0, 0.0));
        assert_eq!(deg(orientation_from([1, 0, 0])), (0.0, 90.0));
        assert_eq!(deg(orientation_from([0, 1, 0])), (90.0, 0.0));
        assert_eq!(deg(orientation_from([1, 0, 1])), (0.0, 45.0));
        assert_eq!(deg(orientation_from([-1, 1, 1])), (35.0, -45.0));
        assert_eq!(cube_directions().len(), 26);
    }
}
