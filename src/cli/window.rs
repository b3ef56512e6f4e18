//! What the window commands (`relief edit`, `relief view`, `relief live`)
//! share: the bundled turtle and the check that a window can be opened.

/// The turtle, built into the binary so plain `relief` works from any folder.
pub(super) const BUNDLED_TURTLE: &str = include_str!("../../assets/scenes/turtle.scene.ron");

/// Whether a window can be opened, with the message to print when not.
pub(super) fn display_problem(command: &str) -> Option<String> {
    let set = |v: &str| std::env::var_os(v).filter(|d| !d.is_empty());
    let (x, wayland) = (set("DISPLAY"), set("WAYLAND_DISPLAY"));
    if x.is_none() && wayland.is_none() {
        return Some(format!(
            "relief {command}: no display (neither DISPLAY nor WAYLAND_DISPLAY is set). \
             Run it in a desktop session or under `xvfb-run`, or render without a window: \
             `relief render SCENE --out picture.png` (see `relief --help`)."
        ));
    }
    // A local X display that nothing serves: say so, rather than let the
    // window system's start-up fail (winit panics on it).
    let display = x.filter(|_| wayland.is_none())?;
    let display = display.to_string_lossy();
    (!local_x_server_answers(&display)?).then(|| {
        format!(
            "relief {command}: DISPLAY={display}, but no X server listens there. \
             Start one (or run under `xvfb-run`), or render without a window: \
             `relief render SCENE --out picture.png`."
        )
    })
}

/// For a local display `:N` or `:N.S`: whether its X server's socket
/// (`/tmp/.X11-unix/XN`, or the abstract socket of that name) accepts a
/// connection; `None` for other displays (remote, or not Linux).
fn local_x_server_answers(display: &str) -> Option<bool> {
    let number = display.strip_prefix(':')?.split('.').next()?;
    if number.is_empty() || !number.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let path = format!("/tmp/.X11-unix/X{number}");
    #[cfg(target_os = "linux")]
    {
        use std::os::linux::net::SocketAddrExt;
        use std::os::unix::net::{SocketAddr, UnixStream};
        let answers = UnixStream::connect(&path).is_ok()
            || SocketAddr::from_abstract_name(path.as_bytes())
                .and_then(|a| UnixStream::connect_addr(&a))
                .is_ok();
        Some(answers)
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = path;
        None
    }
}
