//! The selected shape's style in the key view being edited: fill and
//! stroke, their colours and opacities, the stroke's width, each change one
//! undoable edit of that view's style; a marker names the views that paint
//! the shape otherwise.

use crate::editor::state::EditorState;
use crate::editor::styles::view_style::{set_view_style, view_style, views_styled_otherwise};
use crate::scene::color::Color;
use bevy_egui::egui;

/// An 8-bit colour as egui's sRGB triple, and back (keeping its alpha).
fn rgb(c: Color) -> [u8; 3] {
    [c.r, c.g, c.b]
}

fn with_rgb(c: Color, [r, g, b]: [u8; 3]) -> Color {
    Color { r, g, b, a: c.a }
}

/// The "Style" section: needs one selected shape and an edited key view.
pub fn style_section(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.collapsing("Style", |ui| {
        let (Some(view), true) = (state.editing_view.clone(), state.selection.len() == 1) else {
            ui.label("Select one shape and edit a key view to style it in that view.");
            return;
        };
        let Some(shape) = state.selection.iter().next().cloned() else {
            return;
        };
        let scene = state.document.scene();
        let Some(style) = view_style(scene, &shape, &view) else {
            return;
        };
        let others = views_styled_otherwise(scene, &shape, &view);
        ui.label(format!("{shape} in {view}"));
        if !others.is_empty() {
            ui.colored_label(
                egui::Color32::from_rgb(220, 140, 20),
                format!("styled otherwise in: {}", others.join(", ")),
            )
            .on_hover_text("This view's style is its own: the other views keep theirs");
        }
        let mut next = style.clone();
        let fill = style.fill.unwrap_or(Color::BLACK);
        let stroke = style.stroke.unwrap_or(Color::BLACK);
        ui.horizontal(|ui| {
            let mut filled = style.fill_opacity.unwrap_or(0.0) > 0.0;
            if ui.checkbox(&mut filled, "Fill").changed() {
                next.fill_opacity = Some(if filled { 1.0 } else { 0.0 });
            }
            let mut c = rgb(fill);
            if ui.color_edit_button_srgb(&mut c).changed() {
                next.fill = Some(with_rgb(fill, c));
            }
            let mut opacity = style.fill_opacity.unwrap_or(0.0);
            if ui
                .add(
                    egui::DragValue::new(&mut opacity)
                        .range(0.0..=1.0)
                        .speed(0.01),
                )
                .on_hover_text("Fill opacity")
                .changed()
            {
                next.fill_opacity = Some(opacity);
            }
        });
        ui.horizontal(|ui| {
            let mut stroked = style.stroke_opacity.unwrap_or(0.0) > 0.0;
            if ui.checkbox(&mut stroked, "Stroke").changed() {
                next.stroke_opacity = Some(if stroked { 1.0 } else { 0.0 });
            }
            let mut c = rgb(stroke);
            if ui.color_edit_button_srgb(&mut c).changed() {
                next.stroke = Some(with_rgb(stroke, c));
            }
            let mut width = style.stroke_width.unwrap_or(0.0);
            if ui
                .add(
                    egui::DragValue::new(&mut width)
                        .range(0.0..=100.0)
                        .speed(0.05),
                )
                .on_hover_text("Stroke width, in the outline's units")
                .changed()
            {
                next.stroke_width = Some(width);
            }
        });
        if next != style {
            state.edit(&format!("style of {shape} in {view}"), |scene| {
                set_view_style(scene, &shape, &view, &next)
            });
        }
    });
}
