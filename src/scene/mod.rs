//! Scene files: the versioned RON format, its validation, the Bevy asset
//! loader, the atomic saver, and spawning a scene as entities.

pub mod boolean_shapes;
pub mod color;
pub mod diagnostic;
pub mod effect;
pub mod effect_table;
pub mod file;
pub mod format;
pub mod fur;
pub mod generated;
pub mod group_paths;
pub mod lip_sync;
pub mod loader;
pub mod mirror_geometry;
pub mod mirror_names;
pub mod mirror_pairs;
pub mod ordered_map;
pub mod part_turns;
pub mod parts;
pub mod physics;
pub mod presets;
pub mod range;
pub mod reveal;
pub mod source_map;
pub mod svg_export;
pub mod svg_import;
pub mod timeline_format;
pub mod unknown_name;
pub mod validate;
pub mod view_rules;

pub use diagnostic::{Diagnostic, SceneError, SceneErrors};
pub use file::{
    LoadedScene, load_scene_file, parse_scene, save_scene_file, scene_to_ron, validate_edit,
    validate_scene,
};
pub use format::SceneDef;
pub use loader::{SceneAsset, SceneAssetLoader};

use bevy::prelude::*;

/// Registers the scene asset and its loader (the model spawns loaded scenes
/// as entities: [`crate::model::spawn`]).
pub struct ScenePlugin;

impl Plugin for ScenePlugin {
    fn build(&self, app: &mut App) {
        app.init_asset::<SceneAsset>()
            .init_asset_loader::<SceneAssetLoader>();
    }
}
