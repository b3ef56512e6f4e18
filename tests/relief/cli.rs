//! The `relief` binary as a user runs it.

use super::{bundled_scene, crate_root};
use std::process::{Command, Output};

pub fn relief(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_relief"))
        .args(args)
        .current_dir(crate_root())
        .output()
        .expect("the relief binary runs")
}

/// Runs `relief ARGS…`, which must succeed (else the test fails with its stderr).
pub fn relief_ok(args: &[&str]) -> Output {
    let output = relief(args);
    assert!(
        output.status.success(),
        "relief {args:?} failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

#[test]
fn check_summarises_the_bundled_scenes() {
    let cases = [
        (
            "assets/scenes/turtle.scene.ron",
            "3 views, 15 shapes, 500 samples per contour",
        ),
        (
            "assets/scenes/chair.scene.ron",
            "3 views, 8 shapes, 400 samples per contour",
        ),
    ];
    for (scene, summary) in cases {
        let output = relief(&["check", scene]);
        assert_eq!(
            output.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        let text = stdout(&output);
        assert!(
            text.starts_with(&format!("{scene}: ok: {summary}")),
            "{text}"
        );
        // Then what it assumes: where it turns.
        assert!(
            text.lines()
                .last()
                .is_some_and(|l| l.starts_with("range: pitch")),
            "{text}"
        );
    }
}

#[test]
fn pose_json_lists_the_shapes_back_to_front() {
    let scene = bundled_scene("turtle");
    let output = relief(&[
        "pose",
        scene.to_str().unwrap(),
        "--pitch",
        "0",
        "--yaw",
        "0",
        "--json",
    ]);
    assert_eq!(output.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_str(&stdout(&output)).expect("valid JSON");
    assert_eq!(json["pitch"], 0.0);
    assert_eq!(json["yaw"], 0.0);
    let shapes = json["shapes"].as_array().unwrap();
    let names: Vec<&str> = shapes.iter().map(|s| s["name"].as_str().unwrap()).collect();
    let rank = |name: &str| {
        names
            .iter()
            .position(|n| *n == name)
            .unwrap_or_else(|| panic!("{name} not drawn: {names:?}"))
    };
    // From the front: back legs behind the shell, the head over the shell, the eyes over the head.
    assert!(rank("leg_back_left") < rank("shell"));
    assert!(rank("shell") < rank("head"));
    assert!(rank("head") < rank("eye_left") && rank("head") < rank("eye_right"));
    assert!(
        !names.contains(&"tail"),
        "the tail is hidden behind the shell from the front"
    );
    let depths: Vec<f64> = shapes
        .iter()
        .map(|s| s["depth"].as_f64().unwrap())
        .collect();
    assert!(
        depths.windows(2).all(|w| w[0] <= w[1]),
        "sorted back to front: {depths:?}"
    );
    for shape in shapes {
        assert_eq!(shape["points"].as_array().unwrap().len(), 500);
        assert_eq!(shape["center"].as_array().unwrap().len(), 2);
    }
    assert!(
        json["hidden"]
            .as_array()
            .unwrap()
            .iter()
            .any(|h| h == "tail")
    );
}

#[test]
fn pose_turns_the_depth_order_around() {
    let scene = bundled_scene("turtle");
    let order = |yaw: &str| -> Vec<String> {
        let output = relief(&["pose", scene.to_str().unwrap(), "--yaw", yaw, "--json"]);
        let json: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
        json["shapes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["name"].as_str().unwrap().to_string())
            .collect()
    };
    let front = order("0");
    let back = order("180");
    let rank = |list: &[String], name: &str| list.iter().position(|n| n == name).unwrap();
    assert!(rank(&front, "head") > rank(&front, "shell"));
    assert!(rank(&back, "head") < rank(&back, "shell"));
    assert!(
        back.contains(&"tail".to_string()),
        "seen from behind, the tail shows: {back:?}"
    );
}

#[test]
fn pose_prints_a_table_without_json() {
    let output = relief(&[
        "pose",
        "assets/scenes/chair.scene.ron",
        "--pitch",
        "30",
        "--yaw",
        "-45",
    ]);
    assert_eq!(output.status.code(), Some(0));
    let text = stdout(&output);
    assert!(text.starts_with("pitch 30°, yaw -45°:"), "{text}");
    assert!(text.contains("seat"));
}

#[test]
fn bad_arguments_exit_with_code_2() {
    for args in [
        &["pose", "assets/scenes/turtle.scene.ron", "--pitch", "95"][..],
        &["pose", "assets/scenes/turtle.scene.ron", "--yaw", "nan"][..],
        &["check"][..],
        &["frobnicate"][..],
    ] {
        let output = relief(args);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert!(!output.stderr.is_empty());
    }
    let missing = relief(&["check", "no/such.scene.ron"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&missing.stderr)
            .starts_with("no/such.scene.ron: cannot read the file")
    );
}

#[test]
fn help_prints_usage_and_a_bare_relief_without_display_says_so() {
    let help = relief(&["--help"]);
    assert_eq!(help.status.code(), Some(0));
    assert!(stdout(&help).contains("Usage: relief"));
    // Plain `relief` opens the editor on the turtle, which needs a display.
    let bare = Command::new(env!("CARGO_BIN_EXE_relief"))
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    assert_eq!(bare.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&bare.stderr);
    assert!(
        stderr.contains("no display") && stderr.contains("relief render"),
        "{stderr}"
    );
    for command in ["check", "pose", "render", "view", "edit"] {
        let help = relief(&[command, "--help"]);
        assert_eq!(help.status.code(), Some(0));
        assert!(stdout(&help).contains(&format!("Usage: relief {command}")));
    }
}
