//! Animated files from rendered frames: GIF (the `image` crate's encoder,
//! NeuQuant palettes), APNG (the `png` crate's), both looping forever at
//! the timeline's frame rate; MP4 and WebM through `ffmpeg` when it is
//! installed.

use std::path::{Path, PathBuf};

/// The animated formats `relief render --timeline --out FILE` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnimatedFormat {
    /// `.gif`.
    Gif,
    /// `.apng`.
    Apng,
    /// `.mp4` or `.webm`, encoded by `ffmpeg`.
    Video,
}

impl AnimatedFormat {
    /// The format a file name asks for, if it is an animated one.
    pub fn of(path: &Path) -> Option<Self> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        match extension.as_str() {
            "gif" => Some(Self::Gif),
            "apng" => Some(Self::Apng),
            "mp4" | "webm" => Some(Self::Video),
            _ => None,
        }
    }
}

/// A frame delay as a fraction of a second, numerator and denominator
/// within u16, close to 1 / fps: 1/fps exactly for whole rates, else
/// 1000/(1000·fps) reduced.
pub fn frame_delay(fps: f64) -> (u16, u16) {
    if fps.fract() == 0.0 && (1.0..=65535.0).contains(&fps) {
        return (1, fps as u16);
    }
    let (mut num, mut den) = (
        1000u64,
        (1000.0 * fps).round().clamp(1.0, 65_535_000.0) as u64,
    );
    let g = gcd(num, den);
    (num, den) = (num / g, den / g);
    while den > u64::from(u16::MAX) {
        num = (num / 2).max(1);
        den /= 2;
    }
    (num as u16, den.max(1) as u16)
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// The frames `frames` (PNG files, in order) as one file of `format` at
/// `fps`, returned as bytes (GIF, APNG) for an atomic write.
pub fn encode(format: AnimatedFormat, frames: &[PathBuf], fps: f64) -> Result<Vec<u8>, String> {
    let images: Vec<image::RgbaImage> = frames
        .iter()
        .map(|p| {
            image::open(p)
                .map(|i| i.to_rgba8())
                .map_err(|e| format!("{}: cannot read the frame back: {e}", p.display()))
        })
        .collect::<Result<_, _>>()?;
    let Some(first) = images.first() else {
        return Err("no frame to encode".into());
    };
    let (width, height) = first.dimensions();
    let (num, den) = frame_delay(fps);
    let mut out = Vec::new();
    match format {
        AnimatedFormat::Gif => {
            use image::codecs::gif::{GifEncoder, Repeat};
            let mut encoder = GifEncoder::new_with_speed(&mut out, 10);
            encoder
                .set_repeat(Repeat::Infinite)
                .map_err(|e| e.to_string())?;
            let delay =
                image::Delay::from_numer_denom_ms(1000 * u32::from(num), u32::from(den).max(1));
            encoder
                .encode_frames(
                    images
                        .into_iter()
                        .map(|i| image::Frame::from_parts(i, 0, 0, delay)),
                )
                .map_err(|e| format!("cannot encode the GIF: {e}"))?;
        }
        AnimatedFormat::Apng => {
            let mut encoder = png::Encoder::new(&mut out, width, height);
            encoder.set_color(png::ColorType::Rgba);
            encoder.set_depth(png::BitDepth::Eight);
            let fail = |e: png::EncodingError| format!("cannot encode the APNG: {e}");
            encoder.set_animated(images.len() as u32, 0).map_err(fail)?;
            encoder.set_frame_delay(num, den).map_err(fail)?;
            let mut writer = encoder.write_header().map_err(fail)?;
            for image in &images {
                if image.dimensions() != (width, height) {
                    return Err("the frames differ in size".into());
                }
                writer.write_image_data(image.as_raw()).map_err(fail)?;
            }
            writer.finish().map_err(fail)?;
        }
        AnimatedFormat::Video => return Err("videos are encoded by ffmpeg (see `video`)".into()),
    }
    Ok(out)
}

/// Whether `ffmpeg` runs here; a clear message for `out` when it does not.
pub fn require_ffmpeg(out: &Path) -> Result<(), String> {
    let probe = std::process::Command::new("ffmpeg")
        .arg("-version")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status();
    if probe.is_ok_and(|s| s.success()) {
        Ok(())
    } else {
        Err(format!(
            "{}: writing a video needs ffmpeg, which is not installed (e.g. `apt install ffmpeg`); \
             or write an animated .gif or .apng, which Relief encodes itself",
            out.display()
        ))
    }
}

/// Encodes the frames `DIR/frame_NNNN.png` from `first` on into `out` with
/// `ffmpeg` at `fps`; a clear message when ffmpeg is missing or fails.
pub fn video(frames: &Path, first: u32, fps: f64, out: &Path) -> Result<(), String> {
    require_ffmpeg(out)?;
    let output = std::process::Command::new("ffmpeg")
        .args(["-y", "-loglevel", "error", "-framerate", &fps.to_string()])
        .args(["-start_number", &first.to_string(), "-i"])
        .arg(frames.join("frame_%04d.png"))
        .args(["-pix_fmt", "yuv420p"])
        .arg(out)
        .output()
        .map_err(|e| format!("cannot run ffmpeg: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "{}: ffmpeg failed: {}",
            out.display(),
            String::from_utf8_lossy(&output.stderr).trim()
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_are_exact_for_whole_rates_and_close_otherwise() {
        assert_eq!(frame_delay(24.0), (1, 24));
        assert_eq!(frame_delay(12.5), (2, 25));
        let (n, d) = frame_delay(29.97);
        assert!(
            (f64::from(n) / f64::from(d) - 1.0 / 29.97).abs() < 1e-4,
            "{n}/{d}"
        );
    }

    #[test]
    fn formats_come_from_the_extension() {
        assert_eq!(
            AnimatedFormat::of(Path::new("a.GIF")),
            Some(AnimatedFormat::Gif)
        );
        assert_eq!(
            AnimatedFormat::of(Path::new("a.apng")),
            Some(AnimatedFormat::Apng)
        );
        assert_eq!(
            AnimatedFormat::of(Path::new("a.webm")),
            Some(AnimatedFormat::Video)
        );
        assert_eq!(AnimatedFormat::of(Path::new("frames")), None);
    }
}
