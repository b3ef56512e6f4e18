//! The Open Job Description template `relief farm` writes
//! (`specificationVersion: jobtemplate-2023-09`, with the `TASK_CHUNKING`
//! extension): job parameters for the program, the scene, the frames'
//! folder, the frames, the chunk size and the picture size; a `Render`
//! step whose tasks are contiguous chunks of frames (`CHUNK[INT]`, each
//! task's `{{Task.Param.Frame}}` a range `start-end`) rendered with
//! `relief render --timeline --frames … --skip-existing`; and, when asked,
//! an `Assemble` step after it making the animated file of the frames.
//!
//! Written as YAML by hand: every string is a double-quoted scalar with
//! JSON's escapes, which YAML reads alike, so no YAML crate is needed.

/// What the template renders, with its defaults (each a job parameter a
/// submitter may change).
#[derive(Clone, Debug, PartialEq)]
pub struct FarmJob {
    /// The job's name.
    pub name: String,
    /// The `relief` program the workers run.
    pub relief: String,
    /// The scene file.
    pub scene: JobPath,
    /// The folder the frames go in.
    pub output_dir: JobPath,
    /// The frames, as an OpenJD range expression (`0-47`, `1,3-5`).
    pub frames: String,
    /// Frames per task.
    pub chunk: u32,
    /// `WxH`.
    pub size: String,
    /// The animated file to assemble after the frames, and the scene's
    /// frame rate.
    pub then: Option<(JobPath, f64)>,
}

/// A double-quoted YAML scalar of `text`.
fn quoted(text: &str) -> String {
    serde_json::to_string(text).unwrap_or_else(|_| "\"\"".to_string())
}

/// A flow sequence of double-quoted scalars.
fn quoted_list(items: &[&str]) -> String {
    let items: Vec<String> = items.iter().map(|s| quoted(s)).collect();
    format!("[{}]", items.join(", "))
}

/// A PATH job parameter; its default (relative to the template's
/// folder, as OpenJD requires) when it has one.
fn path_parameter(name: &str, object: &str, flow: &str, path: &JobPath, about: &str) -> String {
    let default = path
        .from_template
        .as_ref()
        .map_or(String::new(), |d| format!("  default: {}\n", quoted(d)));
    format!(
        "- name: {name}\n  type: PATH\n  objectType: {object}\n  dataFlow: {flow}\n{default}  description: {}\n",
        quoted(about)
    )
}

/// A path the job reads or writes: absolute (for the parameter values
/// file) and, where it lies inside the template's folder, from there (a
/// template's PATH default may not walk up out of its folder).
#[derive(Clone, Debug, PartialEq)]
pub struct JobPath {
    /// The absolute path.
    pub absolute: String,
    /// The path from the template's folder, when inside it.
    pub from_template: Option<String>,
}

/// The job parameters' values as `openjd run -p file://FILE` reads them
/// (a JSON map), every path absolute.
pub fn parameter_values(job: &FarmJob) -> String {
    let mut values = serde_json::Map::new();
    let mut put = |k: &str, v: serde_json::Value| {
        values.insert(k.to_string(), v);
    };
    put("Relief", job.relief.clone().into());
    put("Scene", job.scene.absolute.clone().into());
    put("OutputDir", job.output_dir.absolute.clone().into());
    put("Frames", job.frames.clone().into());
    put("ChunkSize", job.chunk.into());
    put("Size", job.size.clone().into());
    if let Some((animation, _)) = &job.then {
        put("Animation", animation.absolute.clone().into());
    }
    serde_json::to_string_pretty(&serde_json::Value::Object(values)).unwrap_or_default() + "\n"
}

/// The template's text.
pub fn job_template(job: &FarmJob) -> String {
    let mut out = String::new();
    out.push_str("specificationVersion: jobtemplate-2023-09\n");
    out.push_str("extensions:\n- TASK_CHUNKING\n");
    out.push_str(&format!("name: {}\n", quoted(&job.name)));
    out.push_str("parameterDefinitions:\n");
    out.push_str(&format!(
        "- name: Relief\n  type: STRING\n  default: {}\n  description: {}\n",
        quoted(&job.relief),
        quoted("The relief program on the workers.")
    ));
    out.push_str(&path_parameter(
        "Scene",
        "FILE",
        "IN",
        &job.scene,
        "The scene file (*.scene.ron).",
    ));
    out.push_str(&path_parameter(
        "OutputDir",
        "DIRECTORY",
        "OUT",
        &job.output_dir,
        "The folder of frames (frame_NNNN.png).",
    ));
    out.push_str(&format!(
        "- name: Frames\n  type: STRING\n  default: {}\n  description: {}\n",
        quoted(&job.frames),
        quoted("The timeline's frames to render: 0-47, or 1,5,10-12.")
    ));
    out.push_str(&format!(
        "- name: ChunkSize\n  type: INT\n  default: {}\n  minValue: 1\n  description: {}\n",
        job.chunk,
        quoted("Frames per task.")
    ));
    out.push_str(&format!(
        "- name: Size\n  type: STRING\n  default: {}\n  description: {}\n",
        quoted(&job.size),
        quoted("The frames' size in pixels, WxH.")
    ));
    if let Some((animation, _)) = &job.then {
        out.push_str(&path_parameter(
            "Animation",
            "FILE",
            "OUT",
            animation,
            "The animated file made of the frames (.gif, .apng, .mp4, .webm).",
        ));
    }
    out.push_str("steps:\n");
    out.push_str(&render_step());
    if let Some((_, fps)) = &job.then {
        out.push_str(&assemble_step(*fps));
    }
    out
}

/// The step rendering contiguous chunks of frames, one task each.
fn render_step() -> String {
    let args = quoted_list(&[
        "render",
        "{{Param.Scene}}",
        "--timeline",
        "--frames",
        "{{Task.Param.Frame}}",
        "--size",
        "{{Param.Size}}",
        "--out",
        "{{Param.OutputDir}}",
        "--skip-existing",
    ]);
    format!(
        "- name: Render\n  parameterSpace:\n    taskParameterDefinitions:\n    - name: Frame\n      type: CHUNK[INT]\n      range: \"{{{{Param.Frames}}}}\"\n      chunks:\n        defaultTaskCount: \"{{{{Param.ChunkSize}}}}\"\n        rangeConstraint: CONTIGUOUS\n  script:\n    actions:\n      onRun:\n        command: \"{{{{Param.Relief}}}}\"\n        args: {args}\n"
    )
}

/// The step making the animated file once every frame is rendered.
fn assemble_step(fps: f64) -> String {
    let fps = fps.to_string();
    let args = quoted_list(&[
        "assemble",
        "{{Param.OutputDir}}",
        "--fps",
        &fps,
        "--frames",
        "{{Param.Frames}}",
        "--out",
        "{{Param.Animation}}",
    ]);
    format!(
        "- name: Assemble\n  dependencies:\n  - dependsOn: Render\n  script:\n    actions:\n      onRun:\n        command: \"{{{{Param.Relief}}}}\"\n        args: {args}\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path(absolute: &str, from_template: Option<&str>) -> JobPath {
        JobPath {
            absolute: absolute.into(),
            from_template: from_template.map(Into::into),
        }
    }

    #[test]
    fn the_template_renders_chunks_and_assembles_after_them() {
        let job = FarmJob {
            name: "Relief: turtle \"v2\"".into(),
            relief: "/opt/relief".into(),
            scene: path("/shots/turtle.scene.ron", Some("turtle.scene.ron")),
            output_dir: path("/shots/frames", None),
            frames: "0-47".into(),
            chunk: 10,
            size: "320x240".into(),
            then: Some((path("/shots/turtle.gif", Some("turtle.gif")), 24.0)),
        };
        let text = job_template(&job);
        assert!(text.starts_with(
            "specificationVersion: jobtemplate-2023-09\nextensions:\n- TASK_CHUNKING\n"
        ));
        assert!(
            text.contains("name: \"Relief: turtle \\\"v2\\\"\"\n"),
            "{text}"
        );
        assert!(text.contains("      type: CHUNK[INT]\n      range: \"{{Param.Frames}}\"\n"));
        assert!(text.contains("        defaultTaskCount: \"{{Param.ChunkSize}}\"\n        rangeConstraint: CONTIGUOUS\n"));
        assert!(text.contains("\"--frames\", \"{{Task.Param.Frame}}\""));
        assert!(text.contains("\"--skip-existing\"]"));
        assert!(text.contains("  - dependsOn: Render\n"));
        assert!(text.contains("\"--fps\", \"24\""));
        assert!(text.contains("  default: 10\n  minValue: 1\n"));
        // PATH defaults only from inside the template's folder.
        assert!(text.contains("dataFlow: IN\n  default: \"turtle.scene.ron\"\n"));
        assert!(text.contains("dataFlow: OUT\n  description: \"The folder of frames"));
        let values: serde_json::Value = serde_json::from_str(&parameter_values(&job)).unwrap();
        assert_eq!(values["OutputDir"], "/shots/frames");
        assert_eq!(values["ChunkSize"], 10);
        let without = job_template(&FarmJob { then: None, ..job });
        assert!(!without.contains("Assemble") && !without.contains("Animation"));
    }
}
