//! Is there a GPU (or a software driver) to render with? Asked before Bevy
//! starts, so that a machine without one gets a sentence, not a panic.

use bevy::tasks::block_on;

/// What to install when no adapter is found.
pub const NO_ADAPTER_HELP: &str = "no GPU adapter found: Relief needs a Vulkan, Metal or DirectX 12 \
driver. Without a GPU, install Mesa's software Vulkan driver (Debian/Ubuntu: \
`sudo apt-get install mesa-vulkan-drivers`, or run `bash .ci/setup` in the source tree) \
and try again.";

/// The adapter the renderer would get.
#[derive(Clone, Debug)]
pub struct AdapterSummary {
    /// "name (backend)".
    pub name: String,
    /// Whether it has GPU timestamp queries, also between passes (what
    /// Bevy's render diagnostics need to time a pass on the GPU).
    pub timestamp_queries: bool,
}

/// The adapter the renderer would get, or [`NO_ADAPTER_HELP`].
pub fn probe_adapter() -> Result<AdapterSummary, String> {
    let backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY);
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends,
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    });
    match block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default())) {
        Ok(adapter) => {
            let info = adapter.get_info();
            let timestamps =
                wgpu::Features::TIMESTAMP_QUERY | wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS;
            Ok(AdapterSummary {
                name: format!("{} ({:?})", info.name, info.backend),
                timestamp_queries: adapter.features().contains(timestamps),
            })
        }
        Err(_) => Err(NO_ADAPTER_HELP.to_string()),
    }
}
