//! `relief farm`'s Open Job Description template, run by the reference
//! scheduler (`openjd run`, from PyPI's `openjd-cli`, installed in a
//! virtual environment under the target folder): 48 frames of a character
//! whose head lags its body's turn, in chunks of 10, each equal byte for
//! byte to the same frame of one `relief render --timeline`; a task killed
//! half-way and the job run again completes the set.

use super::cli::{relief, relief_ok};
use super::support::scratch;
use super::timeline::character_with_a_lagging_head;
use relief::scene::scene_to_ron;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// The `openjd` program of a virtual environment under the target folder,
/// made on first use; `Err` says why there is none (no Python, no network).
fn openjd() -> Result<PathBuf, String> {
    let venv = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("openjd-venv");
    let program = venv.join("bin/openjd");
    if program.is_file() {
        return Ok(program);
    }
    let run = |command: &mut Command| match command.output() {
        Ok(out) if out.status.success() => Ok(()),
        Ok(out) => Err(String::from_utf8_lossy(&out.stderr).trim().to_string()),
        Err(e) => Err(e.to_string()),
    };
    run(Command::new("python3").args(["-m", "venv"]).arg(&venv))
        .map_err(|e| format!("python3 -m venv: {e}"))?;
    run(Command::new(venv.join("bin/pip")).args(["install", "-q", "openjd-cli"]))
        .map_err(|e| format!("pip install openjd-cli: {e}"))?;
    Ok(program)
}

/// Runs the template's `step` (and what it depends on) with its values file.
fn run_job(openjd: &Path, dir: &Path, step: &str) {
    let out = Command::new(openjd)
        .args([
            "run",
            "job.template.yaml",
            "--step",
            step,
            "--run-dependencies",
        ])
        .args(["-p", "file://job.parameters.json"])
        .current_dir(dir)
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && log.contains("Session ended successfully"),
        "openjd run failed:\n{log}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `openjd check TEMPLATE`, which must pass.
fn check_template(openjd: &Path, template: &Path) {
    let check = Command::new(openjd)
        .arg("check")
        .arg(template)
        .output()
        .unwrap();
    assert!(
        check.status.success(),
        "{}: {}",
        template.display(),
        String::from_utf8_lossy(&check.stderr)
    );
}

fn frame(dir: &Path, n: u32) -> PathBuf {
    dir.join(format!("frame_{n:04}.png"))
}

#[test]
fn a_farms_chunks_equal_one_machines_frames_and_a_killed_task_resumes() {
    require_gpu!();
    let openjd = match openjd() {
        Ok(program) => program,
        Err(why) => {
            eprintln!("skipped: this test needs openjd-cli from PyPI: {why}");
            return;
        }
    };
    let dir = scratch("farm");
    let scene = dir.join("lagging.scene.ron");
    std::fs::write(
        &scene,
        scene_to_ron(&character_with_a_lagging_head().def).unwrap(),
    )
    .unwrap();
    let scene = scene.to_str().unwrap();
    let job = dir.join("job.template.yaml");
    let (farm, single) = (dir.join("frames"), dir.join("single"));
    relief_ok(&[
        "farm",
        scene,
        "--out",
        farm.to_str().unwrap(),
        "--frames",
        "0-47",
        "--chunk",
        "10",
        "--size",
        "64x64",
        "--then",
        dir.join("lagging.gif").to_str().unwrap(),
        "-o",
        job.to_str().unwrap(),
    ]);
    check_template(&openjd, &job);
    run_job(&openjd, &dir, "Assemble");
    // One machine's render of the same frames, as a folder and as a GIF.
    for out in [single.clone(), dir.join("single.gif")] {
        let out = out.to_str().unwrap();
        let args = ["--timeline", "--frames", "0..47", "--size", "64x64"];
        relief_ok(&[&["render", scene][..], &args, &["--out", out]].concat());
    }
    for n in 0..48 {
        let (a, b) = (
            std::fs::read(frame(&farm, n)).unwrap(),
            std::fs::read(frame(&single, n)).unwrap(),
        );
        assert!(a == b, "frame {n} differs from one machine's");
    }
    assert!(
        !farm.join("frame_0048.png").exists(),
        "no frame past the range"
    );
    assert_eq!(
        std::fs::read(dir.join("lagging.gif")).unwrap(),
        std::fs::read(dir.join("single.gif")).unwrap(),
        "the assembled GIF is the one-machine GIF"
    );
    // A task killed half-way (its chunk's command, as the scheduler runs
    // it), after some of its frames were written: nothing half-written.
    for n in 20..=28 {
        std::fs::remove_file(frame(&farm, n)).unwrap();
    }
    let mut task = Command::new(env!("CARGO_BIN_EXE_relief"))
        .args([
            "render",
            scene,
            "--timeline",
            "--frames",
            "20-28",
            "--size",
            "64x64",
        ])
        .arg("--out")
        .arg(&farm)
        .arg("--skip-existing")
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while !frame(&farm, 20).exists() && start.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    task.kill().unwrap();
    task.wait().unwrap();
    let written = (20..=28).filter(|&n| frame(&farm, n).exists()).count();
    eprintln!("the killed task had written {written} of its 9 frames");
    for n in (20..=28).filter(|&n| frame(&farm, n).exists()) {
        assert!(image::open(frame(&farm, n)).is_ok(), "frame {n} is whole");
    }
    let kept = std::fs::metadata(frame(&farm, 5))
        .unwrap()
        .modified()
        .unwrap();
    run_job(&openjd, &dir, "Render");
    for n in 0..48 {
        assert!(
            std::fs::read(frame(&farm, n)).unwrap() == std::fs::read(frame(&single, n)).unwrap(),
            "frame {n} after the re-run"
        );
    }
    assert_eq!(
        std::fs::metadata(frame(&farm, 5))
            .unwrap()
            .modified()
            .unwrap(),
        kept,
        "the re-run leaves the frames already written"
    );
    // Every bundled scene with a timeline makes a template openjd accepts.
    let bundled = super::crate_root().join("assets/scenes");
    let mut checked = 0;
    for entry in std::fs::read_dir(&bundled).unwrap() {
        let path = entry.unwrap().path();
        let name = path
            .file_name()
            .unwrap()
            .to_string_lossy()
            .replace(".scene.ron", "");
        let loaded = relief::scene::load_scene_file(&path).unwrap();
        if !relief::timeline::is_animated(&loaded.def.timeline) {
            continue;
        }
        checked += 1;
        let template = dir.join(format!("{name}.template.yaml"));
        relief_ok(&[
            "farm",
            path.to_str().unwrap(),
            "--out",
            "frames",
            "-o",
            template.to_str().unwrap(),
        ]);
        check_template(&openjd, &template);
    }
    eprintln!("openjd check passed the templates of the {checked} bundled scenes with a timeline");
    assert!(
        checked >= 2,
        "the bundled scenes with a timeline: {checked}"
    );
    let refused = relief(&["farm", scene, "--out", "f", "--chunk", "0", "-o", "j.yaml"]);
    assert_eq!(refused.status.code(), Some(2));
    let refused = relief(&["render", scene, "--out", "x.png", "--skip-existing"]);
    assert_eq!(
        refused.status.code(),
        Some(2),
        "--skip-existing needs a folder of frames"
    );
    assert!(
        String::from_utf8_lossy(&refused.stderr)
            .contains("--skip-existing keeps the frames of a folder")
    );
}
