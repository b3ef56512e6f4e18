//! `relief live SCENE` without `--headless`: checks that a window can open,
//! binds the sockets, runs the live viewer, prints the counters at the end.

use super::error::{CliError, CliResult};
use super::window::display_problem;
use crate::live::Protocol;
use crate::render::adapter::probe_adapter;
use crate::scene::LoadedScene;
use crate::scene::color::Color;
use bevy::math::UVec2;
use std::net::SocketAddr;

/// Opens the live window on `loaded`, listening on `sources`.
pub(super) fn open(
    loaded: LoadedScene,
    sources: &[(SocketAddr, Protocol)],
    size: UVec2,
    background: Color,
) -> CliResult {
    if let Some(message) = display_problem("live") {
        return Err(CliError::Failed(message));
    }
    probe_adapter().map_err(|message| CliError::failed("live", message))?;
    let (source, _) = crate::live::TrackingSource::listen(sources)
        .map_err(|e| CliError::failed("live", format!("cannot listen: {e}")))?;
    for (address, protocol) in source.addresses().iter().zip(sources) {
        say!("live: listening for {} on {address}", protocol.1.name());
    }
    let name = if loaded.def.name.is_empty() {
        loaded.file.clone()
    } else {
        loaded.def.name.clone()
    };
    crate::viewer::live::run_live_viewer(loaded, name, size, source, background);
    Ok(())
}
