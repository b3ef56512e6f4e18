//! The long fuzzing run: `cargo run --example fuzz -- --iterations N
//! [--seed S] [--target scene|svg|material|fur|recent|args] [--crashes DIR]`.
//! Prints executions per second as it goes; every crashing input is
//! written to DIR (default `fuzz-crashes/`) as `TARGET-K.bin`, to be added
//! to `tests/fuzz/TARGET/` once fixed. Exits 1 when anything crashed.

// The harness lives with the tests; the test binary uses the parts this
// run does not.
#[allow(dead_code)]
#[path = "../tests/relief/fuzz_harness/mod.rs"]
mod fuzz_harness;

use fuzz_harness::{Target, campaign, seed_corpus};
use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut iterations = 100_000u64;
    let mut seed = 1u64;
    let mut only: Option<String> = None;
    let mut crashes = PathBuf::from("fuzz-crashes");
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().unwrap_or_default();
        match arg.as_str() {
            "--iterations" => iterations = value().parse().unwrap_or(iterations),
            "--seed" => seed = value().parse().unwrap_or(seed),
            "--target" => only = Some(value()),
            "--crashes" => crashes = PathBuf::from(value()),
            other => {
                eprintln!("fuzz: unknown argument {other:?} (see the file's doc comment)");
                return ExitCode::from(2);
            }
        }
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let seeds: Vec<_> = seed_corpus(&root)
        .into_iter()
        .filter(|s| only.as_deref().is_none_or(|t| s.target.name() == t))
        .collect();
    if seeds.is_empty() {
        eprintln!("fuzz: no seed for target {only:?}");
        return ExitCode::from(2);
    }
    eprintln!(
        "fuzz: {} seeds, {iterations} mutants, seed {seed}",
        seeds.len()
    );
    let every = (iterations / 20).max(1);
    let report = campaign(&seeds, iterations, seed, every, |r| {
        let s = r.elapsed.as_secs_f64();
        eprintln!(
            "  {:>9} executions, {:>7.0}/s, {} crashes",
            r.total(),
            r.total() as f64 / s.max(1e-9),
            r.crashes.len()
        );
    });
    let seconds = report.elapsed.as_secs_f64();
    println!(
        "fuzz: {} executions in {seconds:.1} s ({:.0}/s), {} crashes",
        report.total(),
        report.total() as f64 / seconds.max(1e-9),
        report.crashes.len()
    );
    for target in Target::ALL {
        if let Some(n) = report.executions.get(&target) {
            println!("  {:<9} {n}", target.name());
        }
    }
    if let Some((target, took)) = report.slowest {
        println!(
            "  slowest execution: {} {:.3} s",
            target.name(),
            took.as_secs_f64()
        );
    }
    if report.crashes.is_empty() {
        return ExitCode::SUCCESS;
    }
    let _ = std::fs::create_dir_all(&crashes);
    for (k, crash) in report.crashes.iter().enumerate() {
        let file = crashes.join(format!("{}-{k}.bin", crash.target.name()));
        let _ = std::fs::write(&file, &crash.input);
        println!(
            "crash: {} {} (a mutant of {}): {}",
            crash.target.name(),
            file.display(),
            crash.seed,
            crash.message
        );
    }
    ExitCode::FAILURE
}
