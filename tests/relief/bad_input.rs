//! The bad-input corpus: every file under `tests/bad_scenes/` starts with
//! `// expect: LINE:COL: message`, the first line `relief check` must print
//! after the file name, with exit code 2.

use super::cli::relief;
use super::crate_root;

/// The corpus must keep at least this many cases.
const MINIMUM_CASES: usize = 12;

#[test]
fn every_bad_scene_is_reported_with_its_expected_message() {
    let folder = crate_root().join("tests/bad_scenes");
    let mut cases: Vec<_> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    cases.sort();
    assert!(cases.len() >= MINIMUM_CASES, "only {} cases", cases.len());
    let mut failures = Vec::new();
    for path in &cases {
        let text = std::fs::read_to_string(path).unwrap();
        let expected = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("// expect: "))
            .unwrap_or_else(|| panic!("{path:?} has no expectation"));
        let relative = path
            .strip_prefix(crate_root())
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        let output = relief(&["check", &relative]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        let first = stderr.lines().next().unwrap_or("");
        let wanted = format!("{relative}:{expected}");
        if output.status.code() != Some(2) || first != wanted {
            failures.push(format!(
                "{relative}\n   expected {wanted}\n   got      {first} (exit {:?})",
                output.status.code()
            ));
        }
        assert!(output.stdout.is_empty(), "{relative} printed to stdout");
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_bad_scene_never_panics() {
    // Garbage of several kinds: each must be a clean error, not a crash.
    let folder = super::support::temp_folder("garbage");
    let cases: [(&str, &[u8]); 4] = [
        ("empty", b""),
        ("binary", &[0xff, 0xfe, 0x00, 0x41]),
        ("number", b"42"),
        ("unclosed", b"(version: 1, views: ["),
    ];
    let deep = format!("(version: 1, views: {})", "[".repeat(100_000));
    let cases = cases.into_iter().chain([("deep", deep.as_bytes())]);
    for (name, bytes) in cases {
        let path = folder.join(format!("{name}.scene.ron"));
        std::fs::write(&path, bytes).unwrap();
        let output = relief(&["check", path.to_str().unwrap()]);
        assert_eq!(output.status.code(), Some(2), "{name}");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(
            stderr.starts_with(path.to_str().unwrap()),
            "{name}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{name}: {stderr}");
    }
    std::fs::remove_dir_all(&folder).unwrap();
}
