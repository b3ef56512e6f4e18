//! The fast, deterministic slice of the fuzzing harness (`fuzz_harness`, shared with `examples/fuzz.rs`):
//! every seed and a few thousand mutants of them, through every reader,
//! with no panic; and the regression cases of `tests/fuzz/` refused by the
//! command line with exit 2 and a message. The long run is
//! `cargo run --example fuzz -- --iterations N`.

use super::crate_root;
use crate::fuzz_harness::{Target, campaign, seed_corpus};

#[test]
fn a_fixed_slice_of_mutants_crashes_no_reader() {
    let seeds = seed_corpus(crate_root());
    for target in Target::ALL {
        assert!(
            seeds.iter().any(|s| s.target == target),
            "no seed for {}",
            target.name()
        );
    }
    let report = campaign(&seeds, 3000, 20261215, 0, |_| {});
    let crashes: Vec<String> = report
        .crashes
        .iter()
        .map(|c| {
            format!(
                "{} (from {}): {} on {:?}",
                c.target.name(),
                c.seed,
                c.message,
                String::from_utf8_lossy(&c.input)
            )
        })
        .collect();
    assert!(crashes.is_empty(), "{}", crashes.join("\n\n"));
    assert_eq!(report.total(), seeds.len() as u64 + 3000);
}

#[test]
fn the_regression_cases_are_refused_with_a_message_not_a_panic() {
    let folder = crate_root().join("tests/fuzz/scene");
    let mut cases: Vec<_> = std::fs::read_dir(&folder)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    cases.sort();
    assert!(!cases.is_empty());
    for case in cases {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_relief"))
            .arg("check")
            .arg(&case)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: {stderr}", case.display());
        assert!(
            stderr.contains(&case.display().to_string()) && !stderr.contains("panicked"),
            "{stderr}"
        );
    }
}
