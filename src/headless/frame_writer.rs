//! The headless renderer's writer thread: encodes the captured pictures
//! as PNG files and writes them atomically while the next frames render.

use super::FrameReport;
use crate::scene::file::write_atomically;
use bevy::prelude::*;
use std::path::PathBuf;
use std::sync::mpsc::{Sender, channel};
use std::sync::{Arc, Mutex};

/// The thread that writes the captured pictures sent to it as PNG files
/// (RGBA with `alpha`), counting them in `report` and calling
/// `progress(written, total)` after each; its sender and handle.
pub(super) fn spawn_writer(
    report: Arc<Mutex<FrameReport>>,
    alpha: bool,
    total: usize,
    mut progress: impl FnMut(usize, usize) + Send + 'static,
) -> (Sender<(Image, PathBuf)>, std::thread::JoinHandle<()>) {
    let (to_writer, from_driver) = channel::<(Image, PathBuf)>();
    let writer = std::thread::spawn(move || {
        for (image, path) in from_driver {
            let result = write_png(&image, &path, alpha);
            let Ok(mut r) = report.lock() else {
                return;
            };
            match result {
                Ok(()) => {
                    r.written += 1;
                    let written = r.written;
                    drop(r);
                    progress(written, total);
                }
                Err(e) => {
                    r.error.get_or_insert(e);
                }
            }
        }
    });
    (to_writer, writer)
}

/// Writes `image` as an 8-bit RGB PNG (RGBA with `alpha`), atomically.
fn write_png(image: &Image, path: &std::path::Path, alpha: bool) -> Result<(), String> {
    let dynamic = image
        .clone()
        .try_into_dynamic()
        .map_err(|e| format!("{}: cannot convert the frame: {e}", path.display()))?;
    let picture = if alpha {
        image::DynamicImage::ImageRgba8(dynamic.to_rgba8())
    } else {
        image::DynamicImage::ImageRgb8(dynamic.to_rgb8())
    };
    let mut bytes = Vec::new();
    picture
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| format!("{}: cannot encode the PNG: {e}", path.display()))?;
    write_atomically(path, &bytes)
        .map_err(|e| format!("{}: cannot write the picture: {e}", path.display()))
}
