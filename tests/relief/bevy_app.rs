//! The README's Bevy snippet, built as `examples/bevy_app.rs`: its `setup`
//! run headless gives two instances of the turtle, each drawn at its own
//! yaw (30° and -30°, the second in cel) although the turtle's timeline
//! keys yaw 0 at its start — an instance is the app's to turn.

use super::game::{capture, update_until_drawn, windowless_app};
use super::render::render;
use super::{bundled_scene, crate_root};
use bevy::camera::RenderTarget;
use bevy::prelude::*;
use relief::model::ModelOrientation;
use relief::view::{FrameTag, ModelCamera};

#[allow(dead_code)] // its `main`: the test runs `setup` in an app of its own.
#[path = "../../examples/bevy_app.rs"]
mod example;

/// Each instance's yaw and the effect it is drawn in, left then right.
const INSTANCES: [(f64, Option<&str>); 2] = [(30.0, None), (-30.0, Some("cel"))];

/// Mean absolute difference of two RGBA images' channels.
fn mean_difference(a: &image::RgbaImage, b: &image::RgbaImage) -> f64 {
    let sum: f64 = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(&p, &q)| (f64::from(p) - f64::from(q)).abs())
        .sum();
    sum / a.as_raw().len() as f64
}

#[test]
fn the_readme_snippet_is_the_example() {
    let readme = std::fs::read_to_string(crate_root().join("README.md")).unwrap();
    let example = std::fs::read_to_string(crate_root().join("examples/bevy_app.rs")).unwrap();
    // The example's code, without its header comment, is the README's snippet.
    let code = &example[example.find("use bevy::prelude::*;").unwrap()..];
    assert!(
        readme.contains(&format!("```rust\n{code}```")),
        "README.md's Bevy snippet is not examples/bevy_app.rs"
    );
}

#[test]
fn the_readme_snippet_draws_both_instances_at_their_own_yaw() {
    require_gpu!();
    let mut app = windowless_app();
    app.add_systems(Startup, example::setup);
    app.update();
    // Each instance's camera, tagged in the order of its sprite, left first.
    let world = app.world_mut();
    let mut sprites: Vec<(f32, Handle<Image>)> = world
        .query::<(&Sprite, &Transform)>()
        .iter(world)
        .map(|(s, t)| (t.translation.x, s.image.clone()))
        .collect();
    sprites.sort_by(|a, b| a.0.total_cmp(&b.0));
    let cameras: Vec<(Entity, Entity, Handle<Image>)> = world
        .query::<(Entity, &ModelCamera, &RenderTarget)>()
        .iter(world)
        .filter_map(|(e, c, target)| match target {
            RenderTarget::Image(image) => Some((e, c.root, image.handle.clone())),
            _ => None,
        })
        .collect();
    let mut roots = Vec::new();
    for (k, (_, image)) in sprites.iter().enumerate() {
        let (camera, root, _) = cameras.iter().find(|c| c.2 == *image).unwrap();
        world.entity_mut(*camera).insert(FrameTag(k as u64 + 1));
        roots.push(*root);
    }
    assert_eq!(roots.len(), 2, "two instances");
    update_until_drawn(&mut app, &[1, 2]);
    let dir = super::support::scratch("bevy_app");
    let scene = bundled_scene("turtle");
    for (k, ((yaw, effect), (_, image))) in INSTANCES.iter().zip(&sprites).enumerate() {
        let shown = app.world().get::<ModelOrientation>(roots[k]).unwrap().0;
        assert!(
            (shown.yaw.to_degrees() - yaw).abs() < 1e-9,
            "instance {k} stands at yaw {}, not {yaw}",
            shown.yaw.to_degrees()
        );
        let shot = capture(&mut app, image)
            .try_into_dynamic()
            .unwrap()
            .to_rgba8();
        shot.save(dir.join(format!("instance{k}.png"))).unwrap();
        // Its picture is `relief render` at its own yaw, not at the timeline's 0.
        let reference = |at: f64| {
            let out = dir.join(format!("yaw{at}.png"));
            let yaw = at.to_string();
            let mut args = vec![
                "--size",
                "256x256",
                "--yaw",
                &yaw,
                "--background",
                "#00000000",
            ];
            if let Some(effect) = effect {
                args.extend(["--effect", effect]);
            }
            render(&scene, &out, &args);
            image::open(&out).unwrap().to_rgba8()
        };
        let own = mean_difference(&shot, &reference(*yaw));
        let front = mean_difference(&shot, &reference(0.0));
        eprintln!("instance {k}: {own:.2}/255 from its render at yaw {yaw}, {front:.2} at 0");
        assert!(
            own < 1.5,
            "instance {k} differs from its render by {own:.2}/255"
        );
        assert!(
            front > 10.0 * own.max(0.5),
            "instance {k}: {own:.2} against yaw 0's {front:.2}"
        );
    }
}
