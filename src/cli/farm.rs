//! `relief farm SCENE --out DIR [--frames SET] [--chunk N] [--size WxH]
//! [--then FILE] -o JOB.template.yaml`: an Open Job Description template
//! (see [`super::job_template`]) that a farm scheduler — AWS Deadline Cloud,
//! or `openjd run` on one machine — runs to render the scene's timeline in
//! chunks of frames, each frame equal to the same frame of one
//! `relief render --timeline` (a frame depends on its time only).

use super::animation::AnimatedFormat;
use super::error::{CliError, CliResult};
use super::frame_range::{FrameSet, parse_frames, timeline_frame_set};
use super::image_size::parse_size;
use super::job_template::{FarmJob, JobPath, job_template, parameter_values};
use crate::scene::file::write_atomically;
use crate::scene::load_scene_file;
use crate::timeline::is_animated;
use bevy::math::UVec2;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct FarmArgs {
    /// The scene file (*.scene.ron), with a timeline.
    scene: PathBuf,
    /// The folder the workers write the frames in (frame_NNNN.png).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// The frames to render (N, A..B, A-B, comma lists); the whole timeline by default.
    #[arg(long, value_name = "A..B", value_parser = parse_frames)]
    frames: Option<FrameSet>,
    /// Frames per task.
    #[arg(long, default_value_t = 10, value_name = "N")]
    chunk: u32,
    /// The frames' size in pixels.
    #[arg(long, default_value = "800x600", value_name = "WxH", value_parser = parse_size)]
    size: UVec2,
    /// After the frames, make this animated file of them (.gif, .apng, .mp4, .webm).
    #[arg(long, value_name = "FILE")]
    then: Option<PathBuf>,
    /// The relief program on the workers (this one by default).
    #[arg(long, value_name = "PATH")]
    relief: Option<PathBuf>,
    /// The template to write.
    #[arg(short = 'o', long = "output", value_name = "JOB.template.yaml")]
    output: PathBuf,
}

pub fn run(args: &FarmArgs) -> CliResult {
    let usage = |m: String| CliError::usage("farm", m);
    if args.chunk == 0 {
        return Err(usage("--chunk needs at least 1 frame per task".to_string()));
    }
    let loaded = load_scene_file(&args.scene)?;
    let timeline = &loaded.def.timeline;
    if !is_animated(timeline) {
        return Err(usage(format!(
            "{}: the scene's timeline keys nothing; a farm renders a timeline",
            args.scene.display()
        )));
    }
    let frames = timeline_frame_set("farm", args.frames.as_ref(), timeline)?;
    let then = match &args.then {
        Some(file) => Some((
            checked_animation(file, &frames, &args.output)?,
            timeline.fps,
        )),
        None => None,
    };
    let relief = match &args.relief {
        Some(path) => path.clone(),
        None => std::env::current_exe().map_err(|e| {
            CliError::failed("farm", format!("cannot find this program's path: {e}"))
        })?,
    };
    let name = args
        .scene
        .file_name()
        .map_or("scene".into(), |n| n.to_string_lossy().to_string());
    let job = FarmJob {
        name: format!(
            "Relief: {}",
            name.trim_end_matches(".ron").trim_end_matches(".scene")
        ),
        relief: relief.display().to_string(),
        scene: from_template(&args.scene, &args.output)?,
        output_dir: from_template(&args.out, &args.output)?,
        frames: frames.to_range_expression(),
        chunk: args.chunk,
        size: format!("{}x{}", args.size.x, args.size.y),
        then,
    };
    let output = args.output.display().to_string();
    let values = values_file(&args.output);
    for (file, text) in [
        (&args.output, job_template(&job)),
        (&values, parameter_values(&job)),
    ] {
        write_atomically(file, text.as_bytes()).map_err(|e| {
            CliError::failed("farm", format!("{}: cannot write it: {e}", file.display()))
        })?;
    }
    let count = frames.frames().count() as u32;
    say!(
        "{output}: {count} frames ({}) in tasks of up to {} frames into {}{}",
        job.frames,
        args.chunk,
        job.output_dir.absolute,
        job.then
            .as_ref()
            .map_or(String::new(), |(f, _)| format!(", then {}", f.absolute))
    );
    say!(
        "run it on this machine: openjd run {output} --step {} --run-dependencies -p file://{}",
        if job.then.is_some() {
            "Assemble"
        } else {
            "Render"
        },
        values.display()
    );
    Ok(())
}

/// The animated file `--then` names, as an absolute path, if its format
/// can be made of `frames`.
fn checked_animation(file: &Path, frames: &FrameSet, template: &Path) -> Result<JobPath, CliError> {
    let usage = |m: String| CliError::usage("farm", m);
    match AnimatedFormat::of(file) {
        None => Err(usage(format!(
            "--then {}: the animated file ends in .gif, .apng, .mp4 or .webm",
            file.display()
        ))),
        Some(AnimatedFormat::Video) if !frames.is_contiguous() => Err(usage(format!(
            "--then {}: a video's frames are one range, not {frames}",
            file.display()
        ))),
        Some(_) => from_template(file, template),
    }
}

/// The job parameters' values beside the template:
/// `JOB.template.yaml` → `JOB.parameters.json`.
fn values_file(template: &Path) -> PathBuf {
    let name = template
        .file_name()
        .map_or_else(|| "job".to_string(), |n| n.to_string_lossy().to_string());
    let stem = name
        .trim_end_matches(".yaml")
        .trim_end_matches(".yml")
        .trim_end_matches(".json")
        .trim_end_matches(".template");
    template.with_file_name(format!("{stem}.parameters.json"))
}

/// `path`, absolute and from the folder of the template file `template`
/// where it lies inside it: OpenJD joins a PATH parameter's default to
/// the template's folder and lets none walk up out of it.
fn from_template(path: &Path, template: &Path) -> Result<JobPath, CliError> {
    let absolute = |p: &Path| {
        std::path::absolute(p).map_err(|e| CliError::Input(format!("{}: {e}", p.display())))
    };
    let target = absolute(path)?;
    let folder = absolute(template)?
        .parent()
        .map_or_else(|| PathBuf::from("/"), Path::to_path_buf);
    let relative = relative_path(&target, &folder);
    let inside = !relative
        .components()
        .any(|c| c == std::path::Component::ParentDir);
    Ok(JobPath {
        absolute: target.display().to_string(),
        from_template: inside.then(|| relative.display().to_string()),
    })
}

/// `target` as a path from `base` (both absolute): up out of what `base`
/// does not share with it, then down.
fn relative_path(target: &Path, base: &Path) -> PathBuf {
    let (t, b): (Vec<_>, Vec<_>) = (target.components().collect(), base.components().collect());
    let shared = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut out = PathBuf::new();
    for _ in shared..b.len() {
        out.push("..");
    }
    for c in &t[shared..] {
        out.push(c);
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_written_from_the_templates_folder() {
        let rel = |t: &str, b: &str| relative_path(Path::new(t), Path::new(b));
        assert_eq!(
            rel("/shots/a/turtle.ron", "/shots/a"),
            PathBuf::from("turtle.ron")
        );
        assert_eq!(
            rel("/shots/frames", "/shots/jobs/x"),
            PathBuf::from("../../frames")
        );
        assert_eq!(rel("/shots", "/shots"), PathBuf::from("."));
    }
}
