//! Variants that reveal and reorder, on the talker (tests/svg/talker): a
//! head drawn at the front and three-quarter whose teeth and tongue exist
//! only in its `mouth_open` and `tongue_out` drawings, the tongue painted
//! over the lower lip once it sticks out.

use super::cli::relief_ok;
use super::fidelity::{CheckAt, check_views_at, merged};
use super::support::{crate_root, scratch};
use relief::math::orientation::Orientation;
use relief::math::polygon::{distance_to_polyline, winding_number};
use relief::math::pose::ModelPose;
use relief::model::Model;
use relief::scene::load_scene_file;
use std::path::PathBuf;

const TALKER: &str = "tests/svg/talker";

/// The `--view` specs: both rest views and every variant.
fn talker_specs() -> Vec<String> {
    let mut specs = vec![
        format!("front=0,0:{TALKER}/front.svg"),
        format!("threequarter=0,50:{TALKER}/threequarter.svg"),
    ];
    for (view, angles, at, file) in [
        ("front", "0,0", "mouth_open=1", "front_mouth_open"),
        (
            "threequarter",
            "0,50",
            "mouth_open=1",
            "threequarter_mouth_open",
        ),
        ("front", "0,0", "tongue_out=1", "front_tongue_out"),
        (
            "threequarter",
            "0,50",
            "tongue_out=1",
            "threequarter_tongue_out",
        ),
        ("front", "0,0", "blink=1", "front_blink"),
    ] {
        specs.push(format!("{view}={angles}@{at}:{TALKER}/{file}.svg"));
    }
    specs
}

/// The talker imported into a scratch scene file.
pub(super) fn import_talker(test: &str) -> PathBuf {
    let scene = scratch(test).join("talker.scene.ron");
    let mut args = vec!["import-svg".to_string()];
    for spec in talker_specs() {
        args.extend(["--view".to_string(), spec]);
    }
    args.extend(["-o".into(), scene.display().to_string()]);
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    relief_ok(&refs);
    scene
}

/// The model and its poses at parameter values by name (the others at rest).
struct Talker {
    model: Model,
}

impl Talker {
    fn new(test: &str) -> Self {
        let loaded = load_scene_file(&import_talker(test)).unwrap();
        Self {
            model: Model::build(&loaded).unwrap(),
        }
    }

    fn pose(&self, yaw: f64, set: &[(&str, f64)]) -> ModelPose {
        let values: Vec<f64> = (self.model.parameters.iter())
            .map(|n| set.iter().find(|(m, _)| m == n).map_or(0.0, |(_, v)| *v))
            .collect();
        self.model
            .pose_with(Orientation::from_degrees(0.0, yaw), &values)
    }

    fn shape(&self, name: &str) -> usize {
        let names = &self.model.names;
        names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no {name} in {names:?}"))
    }

    /// Where `name` is drawn in `pose`'s order (`None`: not drawn).
    fn rank(&self, pose: &ModelPose, name: &str) -> Option<usize> {
        let s = self.shape(name);
        pose.draw_order.iter().position(|&d| d == s)
    }
}

const REVEALED: [&str; 3] = ["Mouth/teeth_upper", "Mouth/teeth_lower", "Mouth/tongue"];

#[test]
fn the_talkers_import_reveals_teeth_and_tongue_that_only_its_open_mouth_draws() {
    let scene = load_scene_file(&import_talker("talker_import"))
        .unwrap()
        .def;
    for name in REVEALED {
        let shape = scene.shapes.iter().find(|s| s.name == name).unwrap();
        assert_eq!(shape.hidden, ["front", "threequarter"], "{name}");
        assert!(
            shape.variants.iter().all(|v| v.hidden == Some(false)),
            "{name}: every variant shows it"
        );
        assert_eq!(shape.variants.len(), 4, "{name}: two files at two views");
    }
    for view in &scene.views {
        let rank = |n: &str| view.order.iter().position(|o| o == n).unwrap();
        // The open mouth's layer order: mouth, tongue, teeth, lips.
        assert!(rank("Mouth/mouth") < rank("Mouth/tongue"), "{}", view.name);
        assert!(rank("Mouth/tongue") < rank("Mouth/teeth_lower"));
        assert!(rank("Mouth/teeth_upper") < rank("Mouth/lip_upper"));
        assert_eq!(
            view.variant_orders.len(),
            1,
            "{}: tongue_out only",
            view.name
        );
        let order = &view.variant_orders[0];
        assert_eq!(order.at.get("tongue_out"), Some(&1.0));
        assert_eq!(order.order.last().map(String::as_str), Some("Mouth/tongue"));
    }
}

#[test]
fn revealed_shapes_are_absent_at_rest_fade_in_inside_the_mouth_and_are_whole_at_the_key() {
    let talker = Talker::new("talker_reveal");
    let mouth = talker.shape("Mouth/mouth");
    for yaw in [0.0, 25.0, 50.0] {
        let rest = talker.pose(yaw, &[]);
        for name in REVEALED {
            assert_eq!(talker.rank(&rest, name), None, "{name} at rest, yaw {yaw}");
            assert_eq!(rest.shapes[talker.shape(name)].opacity, 0.0);
        }
        let open = talker.pose(yaw, &[("mouth_open", 1.0)]);
        for name in REVEALED {
            let s = talker.shape(name);
            assert_eq!(open.shapes[s].opacity, 1.0, "{name} open, yaw {yaw}");
            let (mine, lip) = (
                talker.rank(&open, name),
                talker.rank(&open, "Mouth/lip_upper"),
            );
            assert!(
                mine > talker.rank(&open, "Mouth/mouth") && mine < lip,
                "{name}"
            );
        }
        // Halfway: half opaque, and grown with the mouth, inside it.
        for w in [0.25, 0.5, 0.75] {
            let half = talker.pose(yaw, &[("mouth_open", w)]);
            let lips = &half.shapes[mouth].points;
            let tolerance = 0.02 * relief::math::polygon::polyline_length(lips, true);
            for name in REVEALED {
                let shape = &half.shapes[talker.shape(name)];
                assert!(
                    (shape.opacity - w).abs() < 1e-9,
                    "{name} at {w}: {}",
                    shape.opacity
                );
                let outside = (shape.points.iter())
                    .filter(|p| winding_number(lips, **p) == 0)
                    .map(|p| distance_to_polyline(lips, true, *p))
                    .fold(0.0, f64::max);
                assert!(
                    outside < tolerance,
                    "{name} at mouth_open {w}, yaw {yaw}: {outside} outside the mouth"
                );
            }
        }
    }
}

#[test]
fn the_tongue_out_order_holds_past_half_its_weight_at_both_views_and_between() {
    let talker = Talker::new("talker_order");
    for yaw in [0.0, 25.0, 50.0] {
        let out = talker.pose(yaw, &[("tongue_out", 1.0)]);
        let tongue = talker.rank(&out, "Mouth/tongue").unwrap();
        for below in ["Mouth/teeth_lower", "Mouth/lip_lower", "Mouth/lip_upper"] {
            assert!(
                talker.rank(&out, below).unwrap() < tongue,
                "{below}, yaw {yaw}"
            );
        }
        // Below half the weight, and in the open mouth: the rest's order.
        for set in [("tongue_out", 0.4), ("mouth_open", 1.0)] {
            let pose = talker.pose(yaw, &[set]);
            let (tongue, teeth) = (
                talker.rank(&pose, "Mouth/tongue").unwrap(),
                talker.rank(&pose, "Mouth/teeth_lower").unwrap(),
            );
            assert!(
                tongue < teeth,
                "{set:?}, yaw {yaw}: the lower teeth cover the tongue"
            );
        }
        let past = talker.pose(yaw, &[("tongue_out", 0.6)]);
        let (tongue, lip) = (
            talker.rank(&past, "Mouth/tongue").unwrap(),
            talker.rank(&past, "Mouth/lip_lower").unwrap(),
        );
        assert!(tongue > lip, "tongue_out 0.6, yaw {yaw}");
    }
}

#[test]
fn the_talkers_key_views_at_each_variant_look_like_its_drawings() {
    require_gpu!();
    let read = |file: &str| std::fs::read_to_string(crate_root().join(TALKER).join(file)).unwrap();
    let check = |view: &str, yaw: f64, variant: Option<(&str, &str)>| {
        let rest = read(&format!("{view}.svg"));
        let (name, svg, params) = match variant {
            Some((at, file)) => (
                format!("{view}_{file}"),
                merged(&rest, &read(&format!("{view}_{file}.svg"))),
                vec![at.to_string()],
            ),
            None => (view.to_string(), rest, Vec::new()),
        };
        CheckAt {
            name,
            pitch: 0.0,
            yaw,
            svg,
            mirrored: false,
            params,
        }
    };
    let mut checks = Vec::new();
    for (view, yaw) in [("front", 0.0), ("threequarter", 50.0)] {
        checks.push(check(view, yaw, None));
        checks.push(check(view, yaw, Some(("mouth_open=1", "mouth_open"))));
        checks.push(check(view, yaw, Some(("tongue_out=1", "tongue_out"))));
    }
    checks.push(check("front", 0.0, Some(("blink=1", "blink"))));
    check_views_at("talker_variants", &talker_specs(), &[], &checks);
}
