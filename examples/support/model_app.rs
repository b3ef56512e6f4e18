//! The ECS with Relief's model systems and no renderer, for the examples
//! that time the model's stages (`scale.rs`, `edit_timing.rs` include this
//! file by path).

use bevy::app::{App, TaskPoolPlugin};
use bevy::asset::{AssetPlugin, Assets};
use bevy::ecs::entity::Entity;
use relief::ReliefPlugin;
use relief::model::{DrawOrder, ModelSpace, ReliefScene};
use relief::scene::{LoadedScene, SceneAsset};

/// An app with the model systems and `scene` spawned (not yet updated), and
/// the scene's root.
fn model_app(scene: LoadedScene) -> (App, Entity) {
    let mut app = App::new();
    app.add_plugins((
        TaskPoolPlugin::default(),
        AssetPlugin {
            watch_for_changes_override: Some(false),
            ..Default::default()
        },
        ReliefPlugin,
    ));
    let handle = app
        .world_mut()
        .resource_mut::<Assets<SceneAsset>>()
        .add(SceneAsset { scene });
    let root = app.world_mut().spawn(ReliefScene(handle)).id();
    (app, root)
}

/// [`model_app`] updated until its model is posed (at most 10 000
/// updates).
pub fn posed_model_app(scene: LoadedScene) -> Result<(App, Entity), String> {
    let (mut app, root) = model_app(scene);
    for _ in 0..10_000 {
        app.update();
        if posed(&app, root) {
            return Ok((app, root));
        }
    }
    Err("the generated scene never got posed".into())
}

/// Whether the model under `root` has its orientation space and a draw order.
fn posed(app: &App, root: Entity) -> bool {
    let world = app.world();
    world.get::<ModelSpace>(root).is_some()
        && world
            .get::<DrawOrder>(root)
            .is_some_and(|o| !o.0.is_empty())
}
