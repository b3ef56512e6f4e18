//! A fuzzing harness on stable Rust, for every input Relief reads (see
//! [`Target`]), built into the test binary and `examples/fuzz.rs` (which
//! includes these files by path), not into the library: structure-aware mutants ([`mutate`]) of a seed corpus (the
//! bundled scenes and presets, `tests/bad_scenes/`, `tests/svg/`, the
//! fuzz regression cases), from a fixed seed, each run with panics caught.
//! A fast slice runs in `cargo test`; the long run is
//! `cargo run --example fuzz -- --iterations N`, which prints executions
//! per second and writes every crashing input to a file for the corpus.

pub mod mutate;
pub use relief::math::rng;
pub mod targets;

pub use rng::Rng;
pub use targets::Target;

use std::collections::HashMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

/// One seed input of a target.
#[derive(Clone, Debug)]
pub struct Seed {
    /// Which reader takes it.
    pub target: Target,
    /// Where it came from (for reports).
    pub name: String,
    /// Its bytes.
    pub bytes: Vec<u8>,
}

/// An input that made a target panic.
#[derive(Clone, Debug)]
pub struct Crash {
    /// The target.
    pub target: Target,
    /// The seed the input was made from (its [`Seed::name`]).
    pub seed: String,
    /// The input.
    pub input: Vec<u8>,
    /// The panic's message.
    pub message: String,
}

/// What a campaign did.
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// Executions per target.
    pub executions: HashMap<Target, u64>,
    /// Wall-clock time.
    pub elapsed: Duration,
    /// The slowest execution, its target and its time.
    pub slowest: Option<(Target, Duration)>,
    /// Every crash, in the order found.
    pub crashes: Vec<Crash>,
}

impl Report {
    /// Executions of all targets.
    pub fn total(&self) -> u64 {
        self.executions.values().sum()
    }
}

/// Runs `input` on `target`, catching a panic (its message is the error).
pub fn run_one(target: Target, input: &[u8], rng: &mut Rng) -> Result<(), String> {
    catch_unwind(AssertUnwindSafe(|| target.run(input, rng)))
        .map_err(|payload| relief::cli::panic_message(&*payload).to_string())
}

/// Runs every seed as it is, then `iterations` mutants, each of a seed
/// picked at random; `on_progress` is called every `every` executions.
/// Panics are caught; this thread's are not printed meanwhile (other
/// threads' still are).
pub fn campaign(
    seeds: &[Seed],
    iterations: u64,
    seed: u64,
    every: u64,
    mut on_progress: impl FnMut(&Report),
) -> Report {
    let mut report = Report::default();
    if seeds.is_empty() {
        return report;
    }
    // Silence the panics of this thread only: other threads (other tests
    // of the same binary) keep their reports.
    let fuzzing = std::thread::current().id();
    let previous = std::sync::Arc::new(std::panic::take_hook());
    let others = previous.clone();
    std::panic::set_hook(Box::new(move |info| {
        if std::thread::current().id() != fuzzing {
            others(info);
        }
    }));
    let start = Instant::now();
    let mut rng = Rng::new(seed);
    let run = |from: &Seed, input: Vec<u8>, rng: &mut Rng, report: &mut Report| {
        let target = from.target;
        let t0 = Instant::now();
        let result = run_one(target, &input, rng);
        let took = t0.elapsed();
        if report.slowest.is_none_or(|(_, d)| took > d) {
            report.slowest = Some((target, took));
        }
        *report.executions.entry(target).or_insert(0) += 1;
        if let Err(message) = result {
            report.crashes.push(Crash {
                target,
                seed: from.name.clone(),
                input,
                message,
            });
        }
    };
    for s in seeds {
        run(s, s.bytes.clone(), &mut rng, &mut report);
    }
    for k in 0..iterations {
        let s = rng.pick(seeds).clone();
        let mutant = mutate::mutate(&s.bytes, &mut rng);
        run(&s, mutant, &mut rng, &mut report);
        if every > 0 && (k + 1) % every == 0 {
            report.elapsed = start.elapsed();
            on_progress(&report);
        }
    }
    report.elapsed = start.elapsed();
    drop(std::panic::take_hook());
    std::panic::set_hook(Box::new(move |info| previous(info)));
    report
}

/// The seed corpus under the crate root `root`: the bundled scenes and
/// presets, the bad scenes, the SVG files, the fuzz regression cases
/// (`tests/fuzz/TARGET/…`), a recent-files list and command lines.
pub fn seed_corpus(root: &std::path::Path) -> Vec<Seed> {
    let mut seeds = Vec::new();
    let add_folder = |folder: &str, ends: &str, target: Target, seeds: &mut Vec<Seed>| {
        let Ok(entries) = std::fs::read_dir(root.join(folder)) else {
            return;
        };
        let mut paths: Vec<_> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        paths.sort();
        for path in paths {
            if path.to_string_lossy().ends_with(ends)
                && let Ok(bytes) = std::fs::read(&path)
            {
                let name = path.display().to_string();
                seeds.push(Seed {
                    target,
                    name,
                    bytes,
                });
            }
        }
    };
    add_folder("assets/scenes", ".scene.ron", Target::Scene, &mut seeds);
    add_folder("tests/bad_scenes", ".scene.ron", Target::Scene, &mut seeds);
    add_folder("tests/svg", ".svg", Target::Svg, &mut seeds);
    add_folder("tests/svg/head", ".svg", Target::Svg, &mut seeds);
    add_folder("tests/svg/portrait", ".svg", Target::Svg, &mut seeds);
    add_folder("tests/svg/talker", ".svg", Target::Svg, &mut seeds);
    add_folder("tests/svg/bad", ".svg", Target::Svg, &mut seeds);
    add_folder(
        "assets/materials",
        ".material.ron",
        Target::Material,
        &mut seeds,
    );
    add_folder("assets/fur", ".fur.ron", Target::Fur, &mut seeds);
    for target in Target::ALL {
        add_folder(
            &format!("tests/fuzz/{}", target.name()),
            "",
            target,
            &mut seeds,
        );
    }
    let text = |target, name: &str, text: &str| Seed {
        target,
        name: name.into(),
        bytes: text.as_bytes().to_vec(),
    };
    let packet = |target, name: &str, bytes: Vec<u8>| Seed {
        target,
        name: name.into(),
        bytes,
    };
    seeds.push(packet(
        Target::Vmc,
        "vmc head",
        relief::live::vmc::encode_head([0.0, 0.38, 0.0, 0.92]),
    ));
    seeds.push(packet(
        Target::Vmc,
        "vmc blends",
        relief::live::vmc::encode_blends(&[("Blink", 1.0), ("A", 0.4)]),
    ));
    seeds.push(packet(
        Target::OpenSeeFace,
        "openseeface face",
        relief::live::openseeface::FaceRecord {
            eyes: [1.0, 0.8],
            euler: relief::live::openseeface::FaceRecord::euler_for(30.0, 5.0, 0.0),
            ..Default::default()
        }
        .encode(),
    ));
    seeds.push(text(
        Target::Recent,
        "recent.ron",
        "[\"/home/a/turtle.scene.ron\", \"relative/chair.scene.ron\"]",
    ));
    for (name, args) in [
        (
            "render",
            "render\nturtle.scene.ron\n--out\nx.png\n--size\n800x600\n--pitch\n10\n--yaw\n-30\n--zoom\n2\n--pan\n5,-3\n--light\n0,1,1\n--background\n#102030\n--msaa\n1",
        ),
        (
            "timeline",
            "render\nturtle.scene.ron\n--out\ndir\n--timeline\n--frames\n3..40\n--normal-field\nper-pixel",
        ),
        (
            "pose",
            "pose\nturtle.scene.ron\n--pitch\n-90\n--yaw\n720\n--json\n--svg\np.svg\n--svg-width\n300",
        ),
        (
            "import",
            "import-svg\n--view\nfront=0,0:a.svg\n--view\nside=0,90:b.svg\n--samples\n300\n--origin\npage-center\n--scale\n0.01\n--groups\nfolders\n-o\nout.scene.ron",
        ),
        (
            "view",
            "view\nturtle.scene.ron\n--size\n640x480\n--benchmark\n2.5\n--effect\ngooch",
        ),
    ] {
        seeds.push(text(Target::Arguments, name, args));
    }
    seeds
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_a_reader_refuses_run_to_the_end() {
        // (How a panic's message is read is tested in `cli::error`.)
        let mut rng = Rng::new(1);
        assert_eq!(run_one(Target::Recent, b"[\"a\"]", &mut rng), Ok(()));
        assert_eq!(run_one(Target::Scene, &[0xff, 0xfe], &mut rng), Ok(()));
    }
}
