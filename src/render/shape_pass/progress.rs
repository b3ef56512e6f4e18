//! Which frames the shape pass drew completely, for the apps that wait for
//! them (the headless renders).

use bevy::prelude::*;
use std::collections::HashSet;
use std::sync::{Arc, Mutex};

/// The [`FrameTag`](crate::view::FrameTag)s the shape pass drew completely
/// (every pipeline compiled, every shape on the GPU) and nobody asked about
/// yet; shared by the main and render worlds. A tag whose frame was skipped
/// or drawn without some shape is never in it.
#[derive(Resource, Clone, Default)]
pub struct ShapePassProgress(Arc<Mutex<HashSet<u64>>>);

impl ShapePassProgress {
    /// Records that the frame tagged `tag` was drawn completely.
    pub fn record_complete(&self, tag: u64) {
        if let Ok(mut tags) = self.0.lock() {
            tags.insert(tag);
        }
    }

    /// Whether the frame tagged `tag` was drawn completely.
    pub fn is_complete(&self, tag: u64) -> bool {
        self.0.lock().is_ok_and(|tags| tags.contains(&tag))
    }

    /// Forgets tags up to `tag` (they will not be asked about again).
    pub fn forget_through(&self, tag: u64) {
        if let Ok(mut tags) = self.0.lock() {
            tags.retain(|&t| t > tag);
        }
    }
}
