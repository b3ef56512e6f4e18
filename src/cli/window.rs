//! What the two window commands (`relief edit`, `relief view`) share: the
//! bundled turtle and the check that a window can be opened.

/// The turtle, built into the binary so plain `relief` works from any folder.
pub(super) const BUNDLED_TURTLE: &str = include_str!("../../assets/scenes/turtle.scene.ron");

/// Whether a window can be opened, with the message to print when not.
pub(super) fn display_problem(command: &str) -> Option<String> {
    let has_display = ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|d| !d.is_empty()));
    (!has_display).then(|| {
        format!(
            "relief {command}: no display (neither DISPLAY nor WAYLAND_DISPLAY is set). \
             Run it in a desktop session or under `xvfb-run`, or render without a window: \
             `relief render SCENE --out picture.png` (see `relief --help`)."
        )
    })
}
