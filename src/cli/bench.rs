//! `relief bench SCENE`: frame times of the scene with every shape in each
//! effect (the paper's Table 1), with Phong on 0, 1, 2, 7 and all shapes and
//! the rest solid (Table 2), and the grid against the per-pixel normal field.

use super::error::{CliError, CliResult};
use crate::headless::benchmark::{BenchJob, FrameTimes, Spin, time_frames};
use crate::render::adapter::probe_adapter;
use crate::scene::format::{Effect, NormalFieldMode, SceneDef};
use crate::scene::presets::{fur_preset, preset_effect};
use crate::scene::{LoadedScene, load_scene_file, parse_scene, scene_to_ron};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct BenchArgs {
    /// The scene file (*.scene.ron).
    scene: PathBuf,
    #[command(flatten)]
    image: super::image_size::SizeArgs,
    /// Frames timed per run.
    #[arg(long, default_value_t = 60)]
    frames: usize,
    /// Frames drawn before timing, per run.
    #[arg(long, default_value_t = 10)]
    warmup: usize,
    /// Print one JSON object instead of tables.
    #[arg(long)]
    json: bool,
    /// Time only the runs whose label contains this text (e.g. "effect phong");
    /// repeat for several.
    #[arg(long, value_name = "TEXT")]
    only: Vec<String>,
    /// Antialiasing: MSAA samples per pixel, 4 or 1 (off).
    #[arg(long, default_value_t = 4, value_parser = super::value_parsers::parse_msaa)]
    msaa: u32,
}

/// Effects of Table 1, by preset name, and fur over Phong.
const TABLE_1: [&str; 9] = [
    "solid",
    "phong",
    "cel",
    "lava",
    "environment",
    "gooch",
    "hatching",
    "screen_hatching",
    "texture",
];

/// Numbers of Phong shapes in Table 2.
const TABLE_2: [usize; 5] = [0, 1, 2, 7, 15];

/// One run's frame times, summarised.
struct Run {
    label: String,
    times: FrameTimes,
}

/// Minimum, median and maximum of `ms`; `None` when empty.
fn stats(ms: &[f64]) -> Option<(f64, f64, f64)> {
    let mut v = ms.to_vec();
    v.sort_by(f64::total_cmp);
    Some((*v.first()?, v[v.len() / 2], *v.last()?))
}

fn stats_json(ms: &[f64]) -> serde_json::Value {
    match stats(ms) {
        Some((min, median, max)) => serde_json::json!({"min": min, "median": median, "max": max}),
        None => serde_json::Value::Null,
    }
}

impl Run {
    fn fps(&self) -> f64 {
        let ms = &self.times.wall_ms;
        1e3 * ms.len() as f64 / ms.iter().sum::<f64>().max(1e-9)
    }
    fn json(&self) -> serde_json::Value {
        let passes: serde_json::Map<String, serde_json::Value> = self
            .times
            .gpu_passes
            .iter()
            .map(|(name, ms)| (name.clone(), stats_json(ms)))
            .collect();
        serde_json::json!({
            "label": self.label,
            "fps": self.fps(),
            "ms": stats_json(&self.times.wall_ms),
            "gpu_ms": stats_json(&self.times.gpu_ms),
            "gpu_passes_ms": passes,
            "frames_drawn": self.times.frames_drawn,
            "grids_evaluated": self.times.grids_evaluated,
            "spheres_drawn": self.times.spheres_drawn,
        })
    }
}

fn reparsed(def: &SceneDef, file: &str) -> Result<LoadedScene, String> {
    let text = scene_to_ron(def).map_err(|e| e.to_string())?;
    parse_scene(&text, file).map_err(|e| e.to_string())
}

/// Every material with `effect`.
fn all_with(def: &SceneDef, effect: &Effect) -> SceneDef {
    let mut d = def.clone();
    for m in &mut d.materials {
        m.effect = effect.clone();
    }
    d
}

/// Phong on the first `count` shapes (file order), every other shape solid.
fn phong_on(def: &SceneDef, count: usize, phong: &Effect) -> SceneDef {
    let mut d = all_with(def, &Effect::Solid);
    for s in 0..count.min(d.shapes.len()) {
        let name = format!("{}__phong", d.shapes[s].material);
        if !d.materials.iter().any(|m| m.name == name) {
            let mut m = d
                .materials
                .iter()
                .find(|m| m.name == d.shapes[s].material)
                .cloned()
                .unwrap_or_else(|| d.materials[0].clone());
            m.name = name.clone();
            m.effect = phong.clone();
            d.materials.push(m);
        }
        d.shapes[s].material = name;
    }
    d
}

/// A benchmark run to time: its label, the scene, what turns.
type PlannedRun = (String, SceneDef, Spin);

pub fn run(args: &BenchArgs) -> CliResult {
    if args.frames == 0 {
        return Err(CliError::usage("bench", "--frames must be at least 1"));
    }
    let mut loaded = load_scene_file(&args.scene)?;
    // The model turns all the way round, derived views beyond the drawings
    // too: frames clamped to the range's edge would repeat one orientation.
    loaded.def.range = crate::scene::format::RangeDef::Everywhere;
    let adapter = probe_adapter().map_err(|e| CliError::failed("bench", e))?;
    let job = BenchJob {
        size: args.image.size,
        frames: args.frames,
        warmup: args.warmup,
        msaa: args.msaa,
        pitch: 15.0,
        gpu_timestamps: adapter.timestamp_queries,
        spin: Spin::Model,
    };
    let plan = chosen_runs(args, bench_plan(&loaded.def)?)?;
    let runs = time_runs(args, &loaded.file, job, plan)?;
    let method = if adapter.timestamp_queries {
        "wall-clock between frames, and GPU time per frame from timestamp queries (all passes); the model turning 5° per frame"
    } else {
        "wall-clock between frames (this adapter has no timestamp queries, so no GPU time); the model turning 5° per frame"
    };
    if args.json {
        let out = serde_json::json!({
            "scene": args.scene.display().to_string(),
            "adapter": adapter.name,
            "size": [args.image.size.x, args.image.size.y],
            "frames": args.frames,
            "warmup": args.warmup,
            "msaa": args.msaa,
            "method": method,
            "runs": runs.iter().map(Run::json).collect::<Vec<_>>(),
        });
        say!("{out}");
    } else {
        say!(
            "{}: {}x{}, {} frames after {} warm-up, on {}; {method}",
            args.scene.display(),
            args.image.size.x,
            args.image.size.y,
            args.frames,
            args.warmup,
            adapter.name
        );
        print_table(&runs);
    }
    Ok(())
}

/// The runs of `plan` that `--only` picks (all without it), or a usage
/// error listing the runs when it picks none.
fn chosen_runs(args: &BenchArgs, mut plan: Vec<PlannedRun>) -> Result<Vec<PlannedRun>, CliError> {
    if args.only.is_empty() {
        return Ok(plan);
    }
    let labels: Vec<String> = plan.iter().map(|(l, _, _)| l.clone()).collect();
    plan.retain(|(label, _, _)| args.only.iter().any(|o| label.contains(o.as_str())));
    if plan.is_empty() {
        return Err(CliError::usage(
            "bench",
            format!(
                "no run's label contains {}; the runs are: {}",
                args.only.join(" or "),
                labels.join(", ")
            ),
        ));
    }
    Ok(plan)
}

/// Times every run of `plan` (each scene reparsed as if from `file`),
/// saying each one's frame rate on stderr unless `--json`.
fn time_runs(
    args: &BenchArgs,
    file: &str,
    job: BenchJob,
    plan: Vec<PlannedRun>,
) -> Result<Vec<Run>, CliError> {
    let mut runs = Vec::new();
    for (label, scene, spin) in plan {
        let loaded = reparsed(&scene, file)
            .map_err(|e| CliError::failed("bench", format!("{label}: {e}")))?;
        if !args.json {
            eprint!("{label} … ");
        }
        let times = time_frames(loaded, BenchJob { spin, ..job })
            .map_err(|e| CliError::failed("bench", format!("{label}: {e}")))?;
        if times.wall_ms.is_empty() {
            return Err(CliError::failed(
                "bench",
                format!("{label}: no frame timed"),
            ));
        }
        let run = Run { label, times };
        if !args.json {
            eprintln!("{:.1} frames/s", run.fps());
        }
        runs.push(run);
    }
    Ok(runs)
}

/// The runs of the benchmark, each a label, the scene to time and what
/// turns: the paper's Table 1 (every effect, and fur over Phong), Table 2
/// (Phong on some of the shapes), the normal field per pixel, and the
/// light turning alone.
fn bench_plan(def: &SceneDef) -> Result<Vec<PlannedRun>, CliError> {
    let preset = |name: &str| preset_effect(name).map_err(|e| CliError::failed("bench", e));
    let phong = preset("phong")?;
    let mut plan: Vec<(String, SceneDef, Spin)> = Vec::new();
    for name in TABLE_1 {
        let effect = preset(name)?;
        plan.push((
            format!("effect {name}"),
            all_with(def, &effect),
            Spin::Model,
        ));
    }
    let mut furry = all_with(def, &phong);
    if let Ok(fur) = fur_preset("soft") {
        for s in furry.shapes.iter_mut().filter(|s| s.closed) {
            s.fur = Some(fur.clone());
        }
    }
    plan.push(("effect fur (soft, over phong)".into(), furry, Spin::Model));
    let shapes = def.shapes.len();
    for count in TABLE_2 {
        let count = count.min(shapes);
        plan.push((
            format!("phong shapes {count} of {shapes}"),
            phong_on(def, count, &phong),
            Spin::Model,
        ));
    }
    let mut per_pixel = all_with(def, &phong);
    per_pixel.shading.normal_field = NormalFieldMode::PerPixel;
    plan.push((
        "normal field per-pixel (phong)".into(),
        per_pixel,
        Spin::Model,
    ));
    plan.push((
        "light turning only (phong)".into(),
        all_with(def, &phong),
        Spin::Light,
    ));
    Ok(plan)
}

/// The runs as a table: frames/s, wall-clock min, median and max, GPU
/// median, and how many frames evaluated the normal-field grid.
fn print_table(runs: &[Run]) {
    say!(
        "{:<36} {:>9} {:>9} {:>9} {:>9} {:>9} {:>14}",
        "run",
        "frames/s",
        "min ms",
        "median ms",
        "max ms",
        "GPU ms",
        "grids/frames"
    );
    for run in runs {
        let Some((min, median, max)) = stats(&run.times.wall_ms) else {
            continue;
        };
        let gpu = stats(&run.times.gpu_ms).map_or("—".to_string(), |(_, m, _)| format!("{m:.1}"));
        let grids = format!("{}/{}", run.times.grids_evaluated, run.times.frames_drawn);
        say!(
            "{:<36} {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>9} {:>14}",
            run.label,
            run.fps(),
            min,
            median,
            max,
            gpu,
            grids
        );
    }
}
