//! Popping figures: `cargo run --release --example popping -- SCENE
//! [--pitch P] [--step DEGREES] [--list]`. Sweeps the yaw through 360° at
//! pitch P (default 0) in steps of DEGREES (default 0.25) and, at every
//! swap of two overlapping visible shapes in the draw order, measures how
//! much they overlap there (as a share of the smaller shape's area) — with
//! the swaps placed where the pairs overlap least (`math::swap_placement`,
//! "after") and without ("before", where the blended depths cross).

use relief::math::boolean_region::region_area;
use relief::math::orientation::Orientation;
use relief::math::pose::ModelPose;
use relief::math::swap_placement::overlap_area;
use relief::model::Model;
use relief::scene::load_scene_file;
use std::path::PathBuf;
use std::process::ExitCode;

/// One swap seen in the sweep.
struct Swap {
    yaw: f64,
    pair: (usize, usize),
    /// Overlap at the swap, share of the smaller shape's area.
    share: f64,
}

fn rank(pose: &ModelPose, s: usize) -> Option<usize> {
    pose.draw_order.iter().position(|&t| t == s)
}

fn swaps(model: &Model, pitch: f64, step: f64) -> Vec<Swap> {
    let n = (360.0 / step).round() as usize;
    let at = |k: usize| model.pose(Orientation::from_degrees(pitch, -180.0 + k as f64 * step));
    let mut out = Vec::new();
    let mut previous = at(0);
    for k in 1..=n {
        let pose = at(k);
        let shown: Vec<usize> = pose.draw_order.clone();
        for (x, &a) in shown.iter().enumerate() {
            for &b in &shown[x + 1..] {
                let (Some(pa), Some(pb)) = (rank(&previous, a), rank(&previous, b)) else {
                    continue;
                };
                // a is behind b now; was it in front before?
                if pa < pb {
                    continue;
                }
                let area = overlap_area(&pose, &[a], &[b]).max(overlap_area(&previous, &[a], &[b]));
                if area <= 0.0 {
                    continue;
                }
                let size = |s: usize| region_area(&vec![pose.shapes[s].points.clone()]).abs();
                let smaller = size(a).min(size(b)).max(1e-12);
                out.push(Swap {
                    yaw: -180.0 + k as f64 * step,
                    pair: (a.min(b), a.max(b)),
                    share: area / smaller,
                });
            }
        }
        previous = pose;
    }
    out
}

fn summary(label: &str, swaps: &[Swap]) {
    let mut shares: Vec<f64> = swaps.iter().map(|s| s.share).collect();
    shares.sort_by(f64::total_cmp);
    let mean = shares.iter().sum::<f64>() / shares.len().max(1) as f64;
    let median = shares.get(shares.len() / 2).copied().unwrap_or(0.0);
    let max = shares.last().copied().unwrap_or(0.0);
    let large = shares.iter().filter(|&&s| s >= 0.5).count();
    println!(
        "  {label}: {} swaps of overlapping shapes; overlap at the swap: mean {:.1} %, median {:.1} %, max {:.1} %; {large} at ≥ 50 %",
        swaps.len(),
        100.0 * mean,
        100.0 * median,
        100.0 * max
    );
}

fn main() -> ExitCode {
    let mut scene: Option<PathBuf> = None;
    let (mut pitch, mut step, mut list) = (0.0, 0.25, false);
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().and_then(|v| v.parse::<f64>().ok());
        match arg.as_str() {
            "--pitch" => pitch = value().unwrap_or(pitch),
            "--step" => step = value().filter(|s| *s > 0.0).unwrap_or(step),
            "--list" => list = true,
            other if scene.is_none() => scene = Some(PathBuf::from(other)),
            other => {
                eprintln!("popping: unknown argument {other:?} (see the file's doc comment)");
                return ExitCode::from(2);
            }
        }
    }
    let Some(scene) = scene else {
        eprintln!("popping: give a scene file");
        return ExitCode::from(2);
    };
    let loaded = match load_scene_file(&scene) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    let mut before = match Model::build(&loaded) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    before.space.set_depth_bumps(Vec::new());
    let mut after = before.clone();
    let started = std::time::Instant::now();
    let placed = relief::math::swap_placement::place_swaps(&before.space);
    println!(
        "placing the swaps: {:.3} s ({} bumps)",
        started.elapsed().as_secs_f64(),
        placed.len()
    );
    after.space.set_depth_bumps(placed);
    println!(
        "{}: yaw sweep at pitch {pitch}° in {step}° steps ({} depth bumps placed)",
        scene.display(),
        after.space.depth_order().depth_bumps().len()
    );
    let (b, a) = (swaps(&before, pitch, step), swaps(&after, pitch, step));
    summary("before", &b);
    summary("after ", &a);
    if list {
        for (label, all) in [("before", &b), ("after", &a)] {
            for s in all.iter() {
                println!(
                    "    {label} yaw {:7.2}  {} / {}  {:.1} %",
                    s.yaw,
                    after.names[s.pair.0],
                    after.names[s.pair.1],
                    100.0 * s.share
                );
            }
        }
    }
    ExitCode::SUCCESS
}
