//! The timeline panel: play, pause, loop, the frame counter, fps and
//! duration, and a track area with the keys of pitch, yaw, roll, light,
//! the expression parameters and the part turns' keyed angles as markers
//! — click one to select it, drag it to move it in time (one undo step),
//! click or drag elsewhere to scrub. Keys: Space plays or pauses, ← and →
//! step a frame, K keys the current orientation at the playhead.

use crate::editor::actions::Action;
use crate::editor::state::{EditorState, SelectedKey};
use crate::editor::timeline::keyframes::{
    Track, delete_key, key_at, move_key, set_duration, set_fps, set_key_interpolation,
};
use crate::editor::ui::shortcuts::shortcut;
use crate::math::orientation::Orientation;
use crate::math::timeline::frame_count;
use crate::scene::format::Interpolation;
use crate::timeline::{Playback, stepped_time};
use crate::view::SceneTime;
use bevy_egui::egui;
use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};

/// Runs a timeline action of the key table (Space, ← and →, K).
pub fn timeline_action(
    action: Action,
    state: &mut EditorState,
    playback: &mut Playback,
    time: &mut SceneTime,
    current: Orientation,
    roll: f64,
) {
    let timeline = &state.document.scene().timeline;
    match action {
        Action::PlayPause => {
            if let Some(start) = playback.toggle(time.0, timeline.duration) {
                time.0 = start;
            }
        }
        Action::NextFrame | Action::PreviousFrame => {
            let step = if action == Action::NextFrame { 1 } else { -1 };
            playback.playing = false;
            time.0 = stepped_time(timeline, time.0, step);
        }
        // With the Turn part tool and a part selected, K keys what it
        // turns: the part's turn; else the model's orientation.
        Action::AddKey if state.keys_part_turn() => {
            state.key_turn(time.0);
        }
        Action::AddKey => add_key(state, time.0, current, roll),
        _ => {}
    }
}

/// Keys the orientation at `t`; the roll (degrees) too once it is used
/// (not zero, or already keyed).
fn add_key(state: &mut EditorState, t: f64, current: Orientation, roll: f64) {
    let light = state
        .key_light
        .then(|| state.document.scene().light.direction);
    let roll = (roll != 0.0 || !state.document.scene().timeline.roll.is_empty()).then_some(roll);
    state.edit(&format!("keyed at {t:.2} s"), |scene| {
        key_at(scene, t, current, roll, light)
    });
}

/// The panel.
pub fn timeline_panel(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    playback: &mut Playback,
    time: &mut SceneTime,
    current: Orientation,
    roll: f64,
) {
    let (fps, duration) = {
        let t = &state.document.scene().timeline;
        (t.fps, t.duration)
    };
    let frames = frame_count(duration, fps);
    ui.horizontal(|ui| {
        let label = if playback.playing {
            "⏸ Pause"
        } else {
            "▶ Play"
        };
        if ui
            .button(label)
            .on_hover_text(shortcut(Action::PlayPause))
            .clicked()
        {
            timeline_action(Action::PlayPause, state, playback, time, current, roll);
        }
        ui.checkbox(&mut playback.looping, "Loop");
        let frame = (time.0 * fps).round() as u32;
        ui.label(format!("frame {frame}/{} · {:.2} s", frames - 1, time.0));
        ui.separator();
        let mut new_fps = fps;
        ui.label("fps");
        let r = ui.add(
            egui::DragValue::new(&mut new_fps)
                .range(1.0..=240.0)
                .speed(0.5),
        );
        if r.changed() {
            state.edit("fps", |scene| set_fps(scene, new_fps));
        }
        let mut new_duration = duration;
        ui.label("duration s");
        let r = ui.add(
            egui::DragValue::new(&mut new_duration)
                .range(0.0..=3600.0)
                .speed(0.05),
        );
        if r.changed() {
            state.edit("duration", |scene| set_duration(scene, new_duration));
        }
        ui.separator();
        if ui
            .button("Key")
            .on_hover_text(format!(
                "{}: key pitch and yaw (and the light, if ticked) at the playhead; \
                 with the Turn part tool and a part selected, {0} keys the part's turn",
                shortcut(Action::AddKey)
            ))
            .clicked()
        {
            add_key(state, time.0, current, roll);
        }
        ui.checkbox(&mut state.key_light, "key the light");
        if let Some(sel) = state.timeline_key {
            let interpolation = sel.track.interpolation(state.document.scene(), sel.index);
            if let Some(mut i) = interpolation {
                let before = i;
                egui::ComboBox::from_id_salt("interpolation")
                    .selected_text(format!("{i:?}"))
                    .show_ui(ui, |ui| {
                        for option in [
                            Interpolation::Linear,
                            Interpolation::Smooth,
                            Interpolation::Step,
                        ] {
                            ui.selectable_value(&mut i, option, format!("{option:?}"));
                        }
                    });
                if i != before {
                    state.edit("interpolation", |scene| {
                        set_key_interpolation(scene, sel.track, sel.index, i)
                    });
                }
                if ui.button("Delete key").clicked() {
                    state.edit("key deleted", |scene| {
                        delete_key(scene, sel.track, sel.index)
                    });
                    state.timeline_key = None;
                }
            } else {
                state.timeline_key = None;
            }
        }
    });
    track_area(ui, state, playback, time, duration.max(1e-3));
}

fn track_area(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    playback: &mut Playback,
    time: &mut SceneTime,
    duration: f64,
) {
    let width = ui.available_width().max(100.0);
    let row = 18.0;
    let label = 72.0;
    let tracks = Track::all(state.document.scene());
    let (response, painter) = ui.allocate_painter(
        Vec2::new(width, row * tracks.len() as f32 + 4.0),
        Sense::click_and_drag(),
    );
    let rect = response.rect;
    let area = Rect::from_min_max(Pos2::new(rect.left() + label, rect.top()), rect.max);
    painter.rect_filled(area, 2.0, Color32::from_gray(35));
    let x_of = |t: f64| area.left() + area.width() * (t / duration).clamp(0.0, 1.0) as f32;
    let t_of = |x: f32| f64::from((x - area.left()) / area.width()).clamp(0.0, 1.0) * duration;
    let times: Vec<Vec<f64>> = tracks
        .iter()
        .map(|t| t.times(state.document.scene()))
        .collect();
    let pointer = response.interact_pointer_pos().or(response.hover_pos());
    let mut under_pointer = None;
    for (r, track) in tracks.iter().enumerate() {
        let y = rect.top() + 2.0 + row * (r as f32 + 0.5);
        painter.text(
            Pos2::new(rect.left() + 2.0, y),
            egui::Align2::LEFT_CENTER,
            track.label(state.document.scene()),
            egui::FontId::proportional(11.0),
            Color32::from_gray(200),
        );
        painter.line_segment(
            [Pos2::new(area.left(), y), Pos2::new(area.right(), y)],
            Stroke::new(1.0, Color32::from_gray(60)),
        );
        for (i, t) in times[r].iter().enumerate() {
            let p = Pos2::new(x_of(*t), y);
            let selected = state.timeline_key
                == Some(SelectedKey {
                    track: *track,
                    index: i,
                });
            let colour = if selected {
                Color32::from_rgb(255, 200, 60)
            } else {
                Color32::from_rgb(120, 200, 255)
            };
            let d = 5.0;
            painter.add(egui::Shape::convex_polygon(
                vec![
                    p + Vec2::new(0.0, -d),
                    p + Vec2::new(d, 0.0),
                    p + Vec2::new(0.0, d),
                    p + Vec2::new(-d, 0.0),
                ],
                colour,
                Stroke::new(1.0, Color32::BLACK),
            ));
            if pointer.is_some_and(|q| q.distance(p) < 7.0) {
                under_pointer = Some(SelectedKey {
                    track: *track,
                    index: i,
                });
            }
        }
    }
    let playhead = x_of(time.0);
    painter.line_segment(
        [
            Pos2::new(playhead, rect.top()),
            Pos2::new(playhead, rect.bottom()),
        ],
        Stroke::new(2.0, Color32::from_rgb(255, 90, 90)),
    );
    let response = response.on_hover_text(
        "Click a key to select it, drag it to move it; click or drag elsewhere to scrub",
    );
    if response.drag_started() || response.clicked() {
        state.dragging_key = under_pointer;
        if let Some(key) = under_pointer {
            state.timeline_key = Some(key);
            if response.drag_started() {
                state.document.begin_gesture();
            }
        }
    }
    if let Some(p) = response.interact_pointer_pos() {
        match state.dragging_key {
            Some(key) if response.dragged() => {
                let t = t_of(p.x);
                state.edit("key moved", |scene| {
                    move_key(scene, key.track, key.index, t)
                });
            }
            None if response.dragged() || response.clicked() => {
                playback.playing = false;
                time.0 = t_of(p.x);
            }
            _ => {}
        }
    }
    if response.drag_stopped() && state.dragging_key.take().is_some() {
        state.document.end_gesture();
    }
}
