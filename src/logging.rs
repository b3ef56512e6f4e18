//! How Relief's apps log (headless renders, benchmarks, the viewer and the
//! editor alike): warnings and errors, without the renderer's note that a
//! software adapter is slow. Below every module that builds an app, so each
//! takes it from here.

use bevy::log::LogPlugin;

/// The log filter of Relief's apps.
pub const LOG_FILTER: &str = "warn,bevy_render::renderer=error,wgpu=error,naga=warn,winit=error";

/// Bevy's log plugin with [`LOG_FILTER`].
pub fn log_plugin() -> LogPlugin {
    LogPlugin {
        filter: LOG_FILTER.to_string(),
        ..Default::default()
    }
}
