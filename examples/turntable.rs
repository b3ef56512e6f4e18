//! Turns the bundled turtle through a full yaw circle and prints, at each
//! step, the shapes that are drawn, back to front — the 2.5D model's depth
//! order as it changes.
//!
//! `cargo run --example turntable [SCENE] [STEPS]`

use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::load_scene_file;
use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let scene = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/turtle.scene.ron")
    });
    let steps: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(8).max(1);
    let model = match load_scene_file(&scene).and_then(|loaded| Model::build(&loaded)) {
        Ok(model) => model,
        Err(errors) => {
            eprintln!("{errors}");
            return ExitCode::from(2);
        }
    };
    for step in 0..steps {
        let yaw = 360.0 * step as f64 / steps as f64;
        let pose = model.pose(Orientation::from_degrees(15.0, yaw));
        let names: Vec<&str> = pose
            .draw_order
            .iter()
            .map(|&s| model.names[s].as_str())
            .collect();
        println!("yaw {yaw:>5.1}°: {}", names.join(" < "));
    }
    ExitCode::SUCCESS
}
