//! `relief`: the command line (see `relief --help`).

fn main() -> std::process::ExitCode {
    relief::cli::install_panic_message();
    let runtime_dir = give_graphics_libraries_a_runtime_dir();
    let code = relief::cli::run(std::env::args_os());
    if let Some(dir) = runtime_dir {
        let _ = std::fs::remove_dir(dir);
    }
    code
}

/// Vulkan drivers probe for a Wayland display and print an error per probe
/// when `XDG_RUNTIME_DIR` is unset (headless machines, CI, `sudo`); a private
/// empty folder (removed at exit) silences them without changing what is found.
fn give_graphics_libraries_a_runtime_dir() -> Option<std::path::PathBuf> {
    if std::env::var_os("XDG_RUNTIME_DIR").is_some() {
        return None;
    }
    let dir = std::env::temp_dir().join(format!("relief-runtime-{}", std::process::id()));
    let made = {
        use std::os::unix::fs::DirBuilderExt;
        std::fs::DirBuilder::new().mode(0o700).create(&dir).is_ok()
    };
    if made {
        // SAFETY: this runs first in `main`, before any other thread exists,
        // so nothing can read the environment while it changes.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", &dir) };
        return Some(dir);
    }
    None
}
