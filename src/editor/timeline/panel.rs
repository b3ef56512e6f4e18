//! The timeline panel: play, pause, loop, the frame counter, fps and
//! duration, and a track area with the keys of pitch, yaw, roll, light,
//! the expression parameters and the part turns' keyed angles as markers
//! — click one to select it, drag it to move it in time (one undo step),
//! click or drag elsewhere to scrub. Keys: Space plays or pauses, ← and →
//! step a frame, K keys the current orientation at the playhead.

use crate::editor::actions::Action;
use crate::editor::state::{EditorState, SelectedKeyframe};
use crate::editor::timeline::keyframes::{
    Track, delete_keyframe, keyframe_at, move_keyframe, set_duration, set_fps,
    set_keyframe_interpolation,
};
use crate::editor::ui::shortcuts::shortcut;
use crate::math::orientation::Orientation;
use crate::math::timeline::frame_count;
use crate::scene::format::Interpolation;
use crate::timeline::{Playback, stepped_time};
use crate::view::SceneTime;
use bevy_egui::egui;
use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};

/// Runs a timeline action of the shortcut table (Space, ← and →, K).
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
        Action::AddKeyframe if state.keys_part_turn() => {
            state.key_turn(time.0);
        }
        Action::AddKeyframe => add_keyframe(state, time.0, current, roll),
        _ => {}
    }
}

/// Keys the orientation at `t`; the roll (degrees) too once it is used
/// (not zero, or already keyed).
fn add_keyframe(state: &mut EditorState, t: f64, current: Orientation, roll: f64) {
    let light = state
        .key_light
        .then(|| state.document.scene().light.direction);
    let roll = (roll != 0.0 || !state.document.scene().timeline.roll.is_empty()).then_some(roll);
    state.edit(&format!("keyed at {t:.2} s"), |scene| {
        keyframe_at(scene, t, current, roll, light)
    });
}

/// The panel: the transport, fps and duration, Key, the selected
/// keyframe's interpolation and Delete; the track area under them.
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
        let frames = frame_count(duration, fps);
        ui.label(format!("frame {frame}/{} · {:.2} s", frames - 1, time.0));
        ui.separator();
        fps_and_duration(ui, state, fps, duration);
        ui.separator();
        if ui
            .button("Key")
            .on_hover_text(format!(
                "{}: key pitch and yaw (and the light, if ticked) at the playhead; \
                 with the Turn part tool and a part selected, {0} keys the part's turn",
                shortcut(Action::AddKeyframe)
            ))
            .clicked()
        {
            add_keyframe(state, time.0, current, roll);
        }
        ui.checkbox(&mut state.key_light, "key the light");
        selected_keyframe_controls(ui, state);
    });
    track_area(ui, state, playback, time, duration.max(1e-3));
}

/// The timeline's frame rate and duration, each change one undo step.
fn fps_and_duration(ui: &mut egui::Ui, state: &mut EditorState, fps: f64, duration: f64) {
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
}

/// The selected keyframe's interpolation to the next and Delete key; the
/// selection is dropped when its keyframe is gone.
fn selected_keyframe_controls(ui: &mut egui::Ui, state: &mut EditorState) {
    let Some(sel) = state.timeline_keyframe else {
        return;
    };
    let Some(mut i) = sel.track.interpolation(state.document.scene(), sel.index) else {
        state.timeline_keyframe = None;
        return;
    };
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
            set_keyframe_interpolation(scene, sel.track, sel.index, i)
        });
    }
    if ui.button("Delete key").clicked() {
        state.edit("key deleted", |scene| {
            delete_keyframe(scene, sel.track, sel.index)
        });
        state.timeline_keyframe = None;
    }
}

/// Where the track area lies: the whole painter's rectangle, the time
/// axis right of the labels, a track's row height and the duration shown.
struct TrackLayout {
    rect: Rect,
    area: Rect,
    row: f32,
    duration: f64,
}

impl TrackLayout {
    /// The x of time `t` (clamped to the area).
    fn x_of(&self, t: f64) -> f32 {
        self.area.left() + self.area.width() * (t / self.duration).clamp(0.0, 1.0) as f32
    }

    /// The time at x (clamped to the duration).
    fn t_of(&self, x: f32) -> f64 {
        f64::from((x - self.area.left()) / self.area.width()).clamp(0.0, 1.0) * self.duration
    }

    /// The y of track `r`'s line.
    fn y_of(&self, r: usize) -> f32 {
        self.rect.top() + 2.0 + self.row * (r as f32 + 0.5)
    }
}

/// The track area: a row per track with its keyframes as diamonds and the
/// playhead; click a keyframe to select it, drag it to move it, click or
/// drag elsewhere to scrub.
fn track_area(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    playback: &mut Playback,
    time: &mut SceneTime,
    duration: f64,
) {
    let width = ui.available_width().max(100.0);
    let (row, label) = (18.0, 72.0);
    let tracks = Track::all(state.document.scene());
    let (response, painter) = ui.allocate_painter(
        Vec2::new(width, row * tracks.len() as f32 + 4.0),
        Sense::click_and_drag(),
    );
    let rect = response.rect;
    let layout = TrackLayout {
        rect,
        area: Rect::from_min_max(Pos2::new(rect.left() + label, rect.top()), rect.max),
        row,
        duration,
    };
    painter.rect_filled(layout.area, 2.0, Color32::from_gray(35));
    let pointer = response.interact_pointer_pos().or(response.hover_pos());
    let under_pointer = paint_tracks(&painter, &layout, state, &tracks, pointer);
    let playhead = layout.x_of(time.0);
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
    track_gesture(&response, &layout, state, under_pointer, playback, time);
}

/// Paints each track's label, line and keyframes; returns the keyframe
/// under the pointer.
fn paint_tracks(
    painter: &egui::Painter,
    layout: &TrackLayout,
    state: &EditorState,
    tracks: &[Track],
    pointer: Option<Pos2>,
) -> Option<SelectedKeyframe> {
    let scene = state.document.scene();
    let mut under_pointer = None;
    for (r, track) in tracks.iter().enumerate() {
        let y = layout.y_of(r);
        painter.text(
            Pos2::new(layout.rect.left() + 2.0, y),
            egui::Align2::LEFT_CENTER,
            track.label(scene),
            egui::FontId::proportional(11.0),
            Color32::from_gray(200),
        );
        painter.line_segment(
            [
                Pos2::new(layout.area.left(), y),
                Pos2::new(layout.area.right(), y),
            ],
            Stroke::new(1.0, Color32::from_gray(60)),
        );
        for (index, t) in track.times(scene).iter().enumerate() {
            let p = Pos2::new(layout.x_of(*t), y);
            let key = SelectedKeyframe {
                track: *track,
                index,
            };
            paint_keyframe(painter, p, state.timeline_keyframe == Some(key));
            if pointer.is_some_and(|q| q.distance(p) < 7.0) {
                under_pointer = Some(key);
            }
        }
    }
    under_pointer
}

/// One keyframe's diamond at `p`, gold when selected.
fn paint_keyframe(painter: &egui::Painter, p: Pos2, selected: bool) {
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
}

/// The pointer on the track area: a press on a keyframe selects it and a
/// drag moves it in time (one undo step); elsewhere a click or drag scrubs.
fn track_gesture(
    response: &egui::Response,
    layout: &TrackLayout,
    state: &mut EditorState,
    under_pointer: Option<SelectedKeyframe>,
    playback: &mut Playback,
    time: &mut SceneTime,
) {
    if response.drag_started() || response.clicked() {
        state.dragging_keyframe = under_pointer;
        if let Some(key) = under_pointer {
            state.timeline_keyframe = Some(key);
            if response.drag_started() {
                state.document.begin_gesture();
            }
        }
    }
    if let Some(p) = response.interact_pointer_pos() {
        match state.dragging_keyframe {
            Some(key) if response.dragged() => {
                let t = layout.t_of(p.x);
                state.edit("key moved", |scene| {
                    move_keyframe(scene, key.track, key.index, t)
                });
            }
            None if response.dragged() || response.clicked() => {
                playback.playing = false;
                time.0 = layout.t_of(p.x);
            }
            _ => {}
        }
    }
    if response.drag_stopped() && state.dragging_keyframe.take().is_some() {
        state.document.end_gesture();
    }
}
