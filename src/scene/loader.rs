//! The Bevy asset loader for `*.scene.ron`: parses, validates, and keeps the
//! source positions so that later errors can still name a line.

use super::diagnostic::SceneErrors;
use super::file::{LoadedScene, parse_scene};
use bevy::asset::io::Reader;
use bevy::asset::{Asset, AssetLoader, LoadContext};
use bevy::reflect::TypePath;

/// A loaded, validated scene.
#[derive(Asset, TypePath, Debug, Clone)]
pub struct SceneAsset {
    /// The scene, its parsed contours and source positions.
    pub scene: LoadedScene,
}

/// Loads `*.scene.ron` files into [`SceneAsset`]s.
#[derive(Default, TypePath)]
pub struct SceneAssetLoader;

impl AssetLoader for SceneAssetLoader {
    type Asset = SceneAsset;
    type Settings = ();
    type Error = SceneErrors;

    async fn load(
        &self,
        reader: &mut dyn Reader,
        _settings: &(),
        load_context: &mut LoadContext<'_>,
    ) -> Result<SceneAsset, SceneErrors> {
        let file = load_context.path().to_string();
        let mut bytes = Vec::new();
        reader
            .read_to_end(&mut bytes)
            .await
            .map_err(|e| SceneErrors::single(&file, format!("cannot read the file: {e}")))?;
        let text =
            String::from_utf8(bytes).map_err(|_| SceneErrors::single(&file, "not UTF-8 text"))?;
        let scene = parse_scene(&text, &file)?;
        Ok(SceneAsset { scene })
    }

    fn extensions(&self) -> &[&str] {
        &["scene.ron"]
    }
}
