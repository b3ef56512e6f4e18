//! Relief inside a Bevy game: two scenes loaded through the AssetServer
//! (the turtle twice, Coconut Head once), each drawn by Relief into an image
//! of its own and shown as an ordinary sprite among Bevy's own sprites in
//! one 2D camera, layered by `z`. Every character turns to face the
//! pointer; the arrow keys move the light; the two turtles are one scene
//! shaded two ways (an [`EffectOverride`] on one of them). A talking face
//! (the expressions scene) blinks at random intervals and moves its mouth
//! while its caption speaks, by setting its [`ModelParameters`]; a
//! character with a body and a head (the ponytail scene) looks at the
//! pointer head first, its body catching up ([`LookAt`]), and its
//! ponytail, a part of its own hung on a pendulum (the scene's `physics`),
//! swings as it turns and settles when it stops: the timeline plays none
//! of an instance's channels, so its drivers are stepped live from the
//! frame times.
//!
//! The captions are drawn with egui, whose fonts Relief already builds for
//! its editor, rather than with Bevy's text stack (`bevy_text`: parley,
//! swash, the ICU data crates), which Relief would otherwise build for this
//! example alone — the tests and the binary share one Bevy build.
//!
//! `cargo run --example game` (the dev profile optimises the dependencies,
//! and reuses the build of `cargo run`; `--release` would build them again)

use bevy::prelude::*;
use bevy_egui::{
    EguiContexts, EguiGlobalSettings, EguiPlugin, EguiPrimaryContextPass, PrimaryEguiContext, egui,
};
use relief::math::orientation::Orientation;
use relief::math::rng::Rng;
use relief::model::{
    EffectOverride, LightOverride, LookAt, ModelOrientation, ModelParameters, SceneExpressions,
};
use relief::render::model_image::spawn_model_image;
use relief::scene::format::LightDef;
use relief::scene::presets::preset_effect;

fn main() {
    App::new()
        .add_plugins((
            DefaultPlugins.set(WindowPlugin {
                primary_window: Some(Window {
                    title: "Relief in a Bevy game".into(),
                    resolution: (1000, 600).into(),
                    ..default()
                }),
                ..default()
            }),
            relief::ReliefPlugins,
            EguiPlugin::default(),
        ))
        // egui draws on the game's camera, not on a character's image.
        .insert_resource(EguiGlobalSettings {
            auto_create_primary_context: false,
            ..default()
        })
        .insert_resource(ClearColor(Color::srgb(0.55, 0.75, 0.95)))
        .init_resource::<Light>()
        .add_systems(Startup, setup)
        .add_systems(
            Update,
            (
                face_the_pointer,
                move_the_light,
                label_the_light,
                blink_and_talk,
            ),
        )
        .add_systems(EguiPrimaryContextPass, draw_captions)
        .run();
}

/// A character: its scene root, and where its sprite stands.
#[derive(Component)]
struct Character {
    root: Entity,
}

/// The light's direction as two angles, degrees.
#[derive(Resource)]
struct Light {
    azimuth: f64,
    elevation: f64,
}

impl Default for Light {
    fn default() -> Self {
        Self {
            azimuth: -30.0,
            elevation: 35.0,
        }
    }
}

/// The talking face: when it blinks next, and what it is saying.
#[derive(Component)]
struct Talker {
    root: Entity,
    /// Seconds of the game's clock at which the next blink starts.
    next_blink: f64,
    rng: Rng,
    /// Which line it says, and since when.
    line: usize,
    since: f64,
}

/// The talking face's words.
#[derive(Component)]
struct Speech;

/// What the face says, one line after another.
const LINES: [&str; 3] = [
    "Hello! I can blink and talk.",
    "Move the pointer and I look at it.",
    "My mouth follows the letters I say.",
];

/// Seconds per letter spoken, and the pause after a line.
const LETTER: f64 = 0.07;
const PAUSE: f64 = 1.2;

/// The caption that shows the light's angles.
#[derive(Component)]
struct LightLabel;

/// A line of text centred on its entity's place in the game's world.
#[derive(Component)]
struct Caption {
    text: String,
    /// Height of the font, logical pixels.
    size: f32,
    color: egui::Color32,
}

impl Caption {
    fn new(text: &str, size: f32, color: egui::Color32) -> Self {
        Self {
            text: text.to_string(),
            size,
            color,
        }
    }
}

/// Pixels of the images the characters are drawn into.
const CHARACTER_SIZE: u32 = 300;

fn setup(mut commands: Commands, assets: Res<AssetServer>, mut images: ResMut<Assets<Image>>) {
    commands.spawn((Camera2d, PrimaryEguiContext));
    // Ordinary Bevy sprites: the ground behind everything, a signpost
    // behind the left turtle, a bush in front of it.
    commands.spawn((
        Sprite::from_color(Color::srgb(0.45, 0.65, 0.3), Vec2::new(1000.0, 220.0)),
        Transform::from_xyz(0.0, -190.0, 0.0),
    ));
    commands.spawn((
        Sprite::from_color(Color::srgb(0.5, 0.35, 0.2), Vec2::new(16.0, 200.0)),
        Transform::from_xyz(-300.0, -20.0, 0.5),
    ));
    commands.spawn((
        Sprite::from_color(Color::srgb(0.6, 0.45, 0.25), Vec2::new(150.0, 50.0)),
        Transform::from_xyz(-300.0, 70.0, 0.5),
    ));
    commands.spawn((
        Sprite::from_color(Color::srgb(0.2, 0.5, 0.2), Vec2::new(180.0, 70.0)),
        Transform::from_xyz(-250.0, -130.0, 2.0),
    ));
    let turtle = assets.load("scenes/turtle.scene.ron");
    let head = assets.load("scenes/coconut_head.scene.ron");
    let cel = preset_effect("cel").ok();
    for (name, scene, x, effect) in [
        ("turtle (its scene's shading)", turtle.clone(), -300.0, None),
        ("the same turtle, cel", turtle, 0.0, cel),
        ("Coconut Head", head, 300.0, None),
    ] {
        let model = spawn_model_image(
            &mut commands,
            &mut images,
            scene,
            UVec2::splat(CHARACTER_SIZE),
        );
        if let Some(effect) = effect {
            commands.entity(model.root).insert(EffectOverride(effect));
        }
        commands.spawn((
            Sprite::from_image(model.image),
            Transform::from_xyz(x, -40.0, 1.0),
            Character { root: model.root },
        ));
        commands.spawn((
            Caption::new(name, 18.0, egui::Color32::BLACK),
            Transform::from_xyz(x, 130.0, 3.0),
        ));
    }
    // The character whose head leads, its ponytail swinging: top left.
    let looker = spawn_model_image(
        &mut commands,
        &mut images,
        assets.load("scenes/ponytail.scene.ron"),
        UVec2::splat(170),
    );
    commands.entity(looker.root).insert(LookAt::new("Head"));
    commands.spawn((
        Sprite::from_image(looker.image),
        Transform::from_xyz(-410.0, 190.0, 1.0),
        Character { root: looker.root },
    ));
    // The talking face, smaller, at the top right.
    let face = spawn_model_image(
        &mut commands,
        &mut images,
        assets.load("scenes/expressions.scene.ron"),
        UVec2::splat(160),
    );
    commands.spawn((
        Sprite::from_image(face.image),
        Transform::from_xyz(410.0, 195.0, 1.0),
        Character { root: face.root },
        Talker {
            root: face.root,
            next_blink: 1.0,
            rng: Rng::new(7),
            line: 0,
            since: 0.5,
        },
    ));
    commands.spawn((
        Caption::new("", 16.0, egui::Color32::BLACK),
        Transform::from_xyz(170.0, 240.0, 3.0),
        Speech,
    ));
    commands.spawn((
        Caption::new(
            "Move the pointer: the characters face it. Arrow keys: move the light.",
            20.0,
            egui::Color32::WHITE,
        ),
        Transform::from_xyz(0.0, -270.0, 3.0),
    ));
    commands.spawn((
        Caption::new("", 16.0, egui::Color32::BLACK),
        Transform::from_xyz(0.0, 270.0, 3.0),
        LightLabel,
    ));
}

/// Draws every caption where its place in the world is on the screen.
fn draw_captions(
    mut contexts: EguiContexts,
    cameras: Query<(&Camera, &GlobalTransform), With<PrimaryEguiContext>>,
    captions: Query<(&Caption, &GlobalTransform)>,
) -> Result {
    let ctx = contexts.ctx_mut()?;
    let Ok((camera, at)) = cameras.single() else {
        return Ok(());
    };
    let layer = egui::LayerId::new(egui::Order::Foreground, egui::Id::new("captions"));
    let painter = ctx.layer_painter(layer);
    for (caption, place) in &captions {
        // Logical pixels from the top left, which egui's points are.
        let Ok(p) = camera.world_to_viewport(at, place.translation()) else {
            continue;
        };
        painter.text(
            egui::pos2(p.x, p.y),
            egui::Align2::CENTER_CENTER,
            &caption.text,
            egui::FontId::proportional(caption.size),
            caption.color,
        );
    }
    Ok(())
}

/// Turns each character towards the pointer: right of it, its front turns
/// right (yaw falls); above it, its front turns up (pitch falls).
fn face_the_pointer(
    windows: Query<&Window>,
    cameras: Query<(&Camera, &GlobalTransform), With<Camera2d>>,
    characters: Query<(&Character, &GlobalTransform)>,
    mut roots: Query<&mut ModelOrientation>,
    mut lookers: Query<&mut LookAt>,
) {
    let Some(cursor) = windows.iter().find_map(Window::cursor_position) else {
        return;
    };
    // The game's camera (the characters' cameras draw into images).
    let Some(pointer) = cameras
        .iter()
        .filter(|(camera, _)| camera.order >= 0)
        .find_map(|(camera, at)| camera.viewport_to_world_2d(at, cursor).ok())
    else {
        return;
    };
    /// How far in front of the screen the characters look, pixels.
    const DISTANCE: f64 = 400.0;
    for (character, at) in &characters {
        let d = pointer - at.translation().truncate();
        let yaw = -f64::from(d.x).atan2(DISTANCE).to_degrees();
        let pitch = (-f64::from(d.y).atan2(DISTANCE).to_degrees()).clamp(-60.0, 60.0);
        // A character with a LookAt turns its head first, its body after.
        if let Ok(mut look) = lookers.get_mut(character.root) {
            if look.goal != (pitch, yaw) {
                look.goal = (pitch, yaw);
            }
            continue;
        }
        if let Ok(mut orientation) = roots.get_mut(character.root) {
            let next = Orientation::from_degrees(pitch, yaw);
            if orientation.0 != next {
                orientation.0 = next;
            }
        }
    }
}

/// The mouth shape (Rhubarb's letters, as the expressions scene names its
/// `mouth` keys) for a letter of the text.
fn mouth_shape(letter: char) -> &'static str {
    match letter.to_ascii_lowercase() {
        'm' | 'b' | 'p' => "A",
        'a' | 'i' => "D",
        'e' => "C",
        'o' => "E",
        'u' | 'w' | 'q' => "F",
        c if c.is_alphabetic() => "B",
        _ => "X",
    }
}

/// Blinks the face at random intervals (a 0.2 s shut-and-open, every 2 to
/// 5 s) and speaks its lines a letter at a time, the caption growing and
/// the mouth taking each letter's shape; between lines it rests.
fn blink_and_talk(
    time: Res<Time>,
    mut talkers: Query<&mut Talker>,
    mut roots: Query<(&mut ModelParameters, &SceneExpressions)>,
    mut speech: Query<&mut Caption, With<Speech>>,
) {
    let now = time.elapsed_secs_f64();
    for mut talker in &mut talkers {
        let Ok((mut parameters, declared)) = roots.get_mut(talker.root) else {
            continue;
        };
        // Blink: up over 0.08 s, down over 0.12 s.
        let t = now - talker.next_blink;
        let blink = if t < 0.0 {
            0.0
        } else if t < 0.08 {
            t / 0.08
        } else if t < 0.2 {
            1.0 - (t - 0.08) / 0.12
        } else {
            let wait = 2.0 + 3.0 * talker.rng.unit();
            talker.next_blink = now + wait;
            0.0
        };
        // Talk: the letters said so far, and the mouth of the last one.
        let line = LINES[talker.line % LINES.len()];
        let said = ((now - talker.since) / LETTER).max(0.0) as usize;
        let letters: Vec<char> = line.chars().collect();
        let shape = match letters.get(said) {
            Some(&c) => mouth_shape(c),
            None => "X",
        };
        if said > letters.len() && now - talker.since > letters.len() as f64 * LETTER + PAUSE {
            talker.line += 1;
            talker.since = now;
        }
        let text: String = letters.iter().take(said).collect();
        for mut caption in &mut speech {
            if caption.text != text {
                caption.text.clone_from(&text);
            }
        }
        let mouth = declared
            .parameters
            .iter()
            .find(|p| p.name == "mouth")
            .and_then(|p| p.value_of(shape))
            .unwrap_or(0.0);
        // Written only when they move, so a still face is not posed again.
        for (name, value) in [("blink", blink), ("mouth", mouth)] {
            if parameters.get(name).is_some_and(|v| v != value) {
                let _ = parameters.set(name, value);
            }
        }
    }
}

/// Arrow keys: left/right turn the light about the vertical, up/down raise
/// and lower it; every character gets it.
fn move_the_light(
    keys: Res<ButtonInput<KeyCode>>,
    time: Res<Time>,
    mut light: ResMut<Light>,
    characters: Query<&Character>,
    mut commands: Commands,
) {
    let step = 90.0 * f64::from(time.delta_secs());
    let axis = |minus, plus| {
        f64::from(u8::from(keys.pressed(plus))) - f64::from(u8::from(keys.pressed(minus)))
    };
    let (across, up) = (
        axis(KeyCode::ArrowLeft, KeyCode::ArrowRight),
        axis(KeyCode::ArrowDown, KeyCode::ArrowUp),
    );
    if across != 0.0 || up != 0.0 {
        light.azimuth += step * across;
        light.elevation = (light.elevation + step * up).clamp(-85.0, 85.0);
    }
    if !light.is_changed() {
        return;
    }
    let (a, e) = (light.azimuth.to_radians(), light.elevation.to_radians());
    let direction = (a.sin() * e.cos(), e.sin(), a.cos() * e.cos());
    for character in &characters {
        commands
            .entity(character.root)
            .insert(LightOverride(LightDef {
                direction,
                intensity: 1.0,
            }));
    }
}

fn label_the_light(light: Res<Light>, mut labels: Query<&mut Caption, With<LightLabel>>) {
    if !light.is_changed() {
        return;
    }
    for mut caption in &mut labels {
        caption.text = format!(
            "light: azimuth {:.0} deg, elevation {:.0} deg",
            light.azimuth, light.elevation
        );
    }
}
