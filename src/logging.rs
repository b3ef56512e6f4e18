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

/// Whether this is the process's first app to log: the global logger can
/// be installed once, so a later app in the same process (a normal map
/// rendered after its picture) leaves Bevy's log plugin out.
pub fn first_logging_app() -> bool {
    static INSTALLED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
    !INSTALLED.swap(true, std::sync::atomic::Ordering::SeqCst)
}
