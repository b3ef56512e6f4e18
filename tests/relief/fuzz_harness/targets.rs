//! What the fuzzer feeds: every input Relief reads, each run as the program
//! runs it. A target returns normally whether the input is accepted or
//! refused; a panic is the only failure.

use super::rng::Rng;
use clap::Parser;
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::format::MaterialDef;
use relief::scene::fur::FurDef;
use relief::scene::svg_export::pose_to_svg;
use relief::scene::svg_import::{ImportOptions, SvgVariant, SvgView, import_svg_with_variants};
use relief::scene::{parse_scene, scene_to_ron};

/// An input kind and how it is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// A scene file (and the editor's autosave copy, read the same way):
    /// parse, validate, build the model, pose it at random orientations,
    /// write the pose as SVG.
    Scene,
    /// An SVG key view: import, then build the imported scene.
    Svg,
    /// A material preset file (the library's).
    Material,
    /// A fur preset file.
    Fur,
    /// The editor's list of recent files.
    Recent,
    /// The command line, one argument per line: parsed (with every value
    /// parser), not run.
    Arguments,
    /// A VMC datagram (OSC), read as `relief live` reads it, merged into a face.
    Vmc,
    /// An OpenSeeFace datagram, read as `relief live` reads it.
    OpenSeeFace,
}

impl Target {
    /// Every target.
    pub const ALL: [Target; 8] = [
        Target::Scene,
        Target::Svg,
        Target::Material,
        Target::Fur,
        Target::Recent,
        Target::Arguments,
        Target::Vmc,
        Target::OpenSeeFace,
    ];

    /// Its name on the command line and in crash files.
    pub fn name(self) -> &'static str {
        match self {
            Target::Scene => "scene",
            Target::Svg => "svg",
            Target::Material => "material",
            Target::Fur => "fur",
            Target::Recent => "recent",
            Target::Arguments => "args",
            Target::Vmc => "vmc",
            Target::OpenSeeFace => "openseeface",
        }
    }

    /// Runs `input`; `rng` picks the orientations posed.
    pub fn run(self, input: &[u8], rng: &mut Rng) {
        // Packets are bytes, not text.
        let protocol = match self {
            Target::Vmc => Some(relief::live::Protocol::Vmc),
            Target::OpenSeeFace => Some(relief::live::Protocol::OpenSeeFace),
            _ => None,
        };
        if let Some(protocol) = protocol {
            let (mut events, mut counts) = (Vec::new(), relief::live::PacketCounts::default());
            protocol.read(input, &mut events, &mut counts);
            let mut face = relief::live::face::TrackedFace::default();
            face.apply(&events);
            return;
        }
        let Ok(text) = std::str::from_utf8(input) else {
            // Every reader refuses non-UTF-8 before parsing.
            return;
        };
        match self {
            Target::Scene => scene(text, rng),
            Target::Svg => svg(text, rng),
            Target::Material => {
                if let Ok(m) = ron::from_str::<MaterialDef>(text) {
                    let _ = m.effect.problems();
                }
            }
            Target::Fur => {
                if let Ok(f) = ron::from_str::<FurDef>(text) {
                    let _ = f.problems();
                }
            }
            Target::Recent => {
                let _ = relief::editor::files::parse_recent(text);
            }
            Target::Vmc | Target::OpenSeeFace => {}
            Target::Arguments => {
                let args = std::iter::once("relief").chain(text.lines());
                let _ = relief::cli::Cli::try_parse_from(args);
            }
        }
    }
}

/// A scene's whole path, as `relief check`, `pose` and the renderer's main
/// world take it; the poses at random orientations, beyond the drawings
/// (where the order is held) included.
fn scene(text: &str, rng: &mut Rng) {
    let Ok(mut loaded) = parse_scene(text, "fuzz.scene.ron") else {
        return;
    };
    // Half the time a part of the scene turns, by any angles, as
    // `--turn-part` would turn it.
    if !loaded.def.parts.is_empty() && rng.below(2) == 0 {
        let part = rng.pick(&loaded.def.parts).clone();
        let mut angle = || 720.0 * rng.unit() - 360.0;
        let (pitch, yaw, roll) = (angle(), angle(), angle());
        loaded.def.turns.retain(|t| t.part != part);
        loaded.def.turns.push(relief::scene::format::PartTurnDef {
            part,
            pitch,
            yaw,
            roll,
            ..Default::default()
        });
    }
    // Half the time a shape is revealed at a key value, as the editor's
    // pen drawing into a variant does, with its own drawing or another's.
    if !loaded.def.parameters.is_empty() && !loaded.def.shapes.is_empty() && rng.below(2) == 0 {
        reveal_one(&mut loaded.def, rng);
        match relief::scene::validate::validate(&loaded.def) {
            Ok(parsed) => loaded.parsed = parsed,
            Err(_) => return,
        }
    }
    // Half the time the scene is left/right symmetric, so that its
    // unnamed shapes are paired by geometry, or left alone and carried to
    // the mirrored views.
    if !loaded.def.mirror && rng.below(2) == 0 {
        loaded.def.mirror = true;
        match relief::scene::validate::validate(&loaded.def) {
            Ok(parsed) => loaded.parsed = parsed,
            Err(_) => return,
        }
    }
    let Ok(model) = Model::build(&loaded) else {
        return;
    };
    // A part that trails its parent on the timeline, read at any time
    // (negative, NaN and far past the end included).
    if !loaded.def.parts.is_empty() {
        let mut timeline = loaded.def.timeline.clone();
        let part = rng.pick(&loaded.def.parts).clone();
        timeline.turns.0.retain(|(p, _)| *p != part);
        let lag = 10.0 * rng.unit();
        timeline.turns.0.push((
            part,
            relief::scene::format::TurnKeysDef {
                lag,
                ..Default::default()
            },
        ));
        let parents: Vec<Option<usize>> = loaded.parsed.paint.part_parents.clone();
        let base = relief::timeline::follow_through::FollowBase {
            parts: &loaded.def.parts,
            parents: &parents,
            model: [0.0, 0.0, 0.0],
            declared: &[],
        };
        let t = match rng.below(4) {
            0 => f64::NAN,
            1 => -rng.unit(),
            2 => 1e6 * rng.unit(),
            _ => timeline.duration * rng.unit(),
        };
        let _ = relief::timeline::follow_through::followed_turns(&timeline, &base, t);
    }
    physics(&loaded, &model, rng);
    for _ in 0..3 {
        let o = Orientation::from_degrees(180.0 * rng.unit() - 90.0, 720.0 * rng.unit() - 360.0);
        // Parameters anywhere, out of their range and NaN included.
        let values: Vec<f64> = loaded
            .def
            .parameters
            .iter()
            .map(|p| match rng.below(8) {
                0 => f64::NAN,
                1 => p.max + 10.0,
                _ => p.min + (p.max - p.min) * rng.unit(),
            })
            .collect();
        let pose = model.pose_with(o, &values);
        let _ = pose_to_svg(&loaded.def, &pose, 64, None);
    }
}

/// Reveals a random shape of `scene` in a random view at a random key
/// value of a random parameter (`scene` has both), drawn as a random
/// shape's contour there.
fn reveal_one(scene: &mut relief::scene::format::SceneDef, rng: &mut Rng) {
    let shape = rng.below(scene.shapes.len());
    let drawn = rng
        .pick(&scene.shapes)
        .contours
        .0
        .first()
        .map(|(_, d)| d.clone());
    let (Some(view), Some(drawn)) = (scene.views.first().map(|v| v.name.clone()), drawn) else {
        return;
    };
    let parameter = rng.pick(&scene.parameters).clone();
    let value = match parameter.keys.as_slice() {
        [] => parameter.max,
        keys => *rng.pick(keys),
    };
    let at = relief::scene::ordered_map::OrderedMap(vec![(parameter.name, value)]);
    let _ = relief::scene::reveal::reveal_in_variant(scene, shape, &view, &at, drawn);
}

/// `text` without its last `<path …/>` element (an SVG without one: as it is).
fn without_last_path(text: &str) -> String {
    let Some(start) = text.rfind("<path") else {
        return text.to_string();
    };
    match text[start..].find("/>") {
        Some(end) => format!("{}{}", &text[..start], &text[start + end + 2..]),
        None => text.to_string(),
    }
}

/// An SVG key view imported alone, then built as `relief import-svg` checks it.
fn svg(text: &str, rng: &mut Rng) {
    // Half the time the file is also a variant of itself at a parameter:
    // of the whole file, or of the file less its last path, which the
    // variant then reveals.
    let with_variant = rng.below(2) == 0;
    let rest = if with_variant && rng.below(2) == 0 {
        without_last_path(text)
    } else {
        text.to_string()
    };
    let view = SvgView {
        name: "front".into(),
        pitch: 0.0,
        yaw: 0.0,
        file: "fuzz.svg".into(),
        text: rest,
    };
    let variants = if with_variant {
        vec![SvgVariant {
            view: "front".into(),
            at: vec![("open".into(), "1".into())],
            file: "fuzz_open.svg".into(),
            text: text.to_string(),
        }]
    } else {
        Vec::new()
    };
    let options = ImportOptions {
        mirror: rng.below(2) == 0,
        ..ImportOptions::default()
    };
    let Ok(imported) = import_svg_with_variants(&[view], &variants, &options) else {
        return;
    };
    let Ok(ron) = scene_to_ron(&imported.scene) else {
        return;
    };
    scene(&ron, rng);
}

/// The scene's physics drivers run on its timeline to a few times (NaN,
/// negative and out of order included): every output finite. The points
/// hang from the turned parts' pivots and the shapes' anchors (a part not
/// turned: the origin), as the app's rig would place them.
fn physics(loaded: &relief::scene::LoadedScene, model: &Model, rng: &mut Rng) {
    use relief::math::DVec3;
    use relief::model::physics::{PhysicsRig, RigPoint};
    use relief::scene::physics::{DriverInput, resolve_physics};
    use relief::timeline::physics::{PhysicsRun, RunInputs};
    let Ok(drivers) = resolve_physics(&loaded.def, &loaded.parsed.paint) else {
        return;
    };
    if drivers.is_empty() {
        return;
    }
    let paint = model.space.depth_order().parts().clone();
    let pivots: Vec<DVec3> = (0..paint.part_parents.len())
        .map(|p| {
            model
                .turns
                .iter()
                .find(|t| t.part == p)
                .map_or(DVec3::ZERO, |t| t.pivot)
        })
        .collect();
    let points = drivers
        .iter()
        .map(|d| match d.input {
            DriverInput::Pivot(p) => RigPoint {
                position: pivots.get(p).copied().unwrap_or(DVec3::ZERO),
                frame_part: paint.part_parents.get(p).copied().flatten(),
            },
            DriverInput::Anchor(s) => RigPoint {
                position: if s < model.space.shape_count() {
                    model.space.anchor(s).position
                } else {
                    DVec3::ZERO
                },
                frame_part: paint.shape_parts.get(s).copied().flatten(),
            },
        })
        .collect();
    let inputs = RunInputs {
        timeline: loaded.def.timeline.clone(),
        drivers,
        rig: PhysicsRig {
            pivots,
            points,
            parts: paint.clone(),
        },
        model: [0.0; 3],
        declared: Vec::new(),
        parents: paint.part_parents.clone(),
        parts: loaded.def.parts.clone(),
        parameters: Vec::new(),
        bindings: model.bindings.clone(),
        range: Some(model.range),
    };
    let mut run = PhysicsRun::new(inputs);
    for _ in 0..3 {
        let t = match rng.below(4) {
            0 => f64::NAN,
            1 => -rng.unit(),
            2 => 20.0 * rng.unit(),
            _ => loaded.def.timeline.duration.min(20.0) * rng.unit(),
        };
        let (outputs, _) = run.outputs_at(t);
        assert!(
            outputs.iter().all(|o| o.is_finite()),
            "a driver's output at {t} is not finite: {outputs:?}"
        );
    }
}
