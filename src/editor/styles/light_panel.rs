//! The Light section: drag on the disc for the light's direction (seen
//! from the front; a dim dot is behind the model), in front or behind, and
//! its intensity. Each drag is one undo step.

use crate::editor::state::EditorState;
use crate::editor::styles::light::{flip_light, set_light_from_disc, set_light_intensity};
use bevy_egui::egui;
use egui::{Color32, Sense, Vec2};

/// The Light section.
pub fn light_section(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.collapsing("Light", |ui| {
        let light = state.document.scene().light.clone();
        let (x, y, z) = light.direction;
        let length = (x * x + y * y + z * z).sqrt().max(1e-9);
        let (x, y, z) = (x / length, y / length, z / length);
        let size = 90.0;
        let (response, painter) = ui.allocate_painter(Vec2::splat(size), Sense::click_and_drag());
        let c = response.rect.center();
        let r = size * 0.45;
        painter.circle_filled(c, r, Color32::from_gray(70));
        let dot = c + Vec2::new(x as f32, -y as f32) * r;
        painter.circle_filled(
            dot,
            5.0,
            if z >= 0.0 {
                Color32::YELLOW
            } else {
                Color32::from_rgb(120, 100, 0)
            },
        );
        let response = response
            .on_hover_text("Drag: the light's direction (seen from the front; dim dot: behind)");
        if response.drag_started() {
            state.document.begin_gesture();
        }
        if (response.dragged() || response.clicked())
            && let Some(p) = response.interact_pointer_pos()
        {
            let d = (p - c) / r;
            let (dx, dy) = (
                f64::from(d.x).clamp(-1.0, 1.0),
                f64::from(-d.y).clamp(-1.0, 1.0),
            );
            state.edit("light", |scene| set_light_from_disc(scene, dx, dy, z < 0.0));
        }
        if response.drag_stopped() {
            state.document.end_gesture();
        }
        let mut behind = z < 0.0;
        if ui.checkbox(&mut behind, "Behind the model").changed() {
            state.edit("light", flip_light);
        }
        let mut intensity = light.intensity;
        let slider = ui.add(egui::Slider::new(&mut intensity, 0.0..=3.0).text("intensity"));
        if slider.drag_started() {
            state.document.begin_gesture();
        }
        if slider.changed() {
            state.edit("light", |scene| set_light_intensity(scene, intensity));
        }
        if slider.drag_stopped() {
            state.document.end_gesture();
        }
    });
}
