//! The scene's physics drivers (`physics`) resolved: names to indices,
//! degrees to radians, every number checked; the one place a
//! [`PhysicsDef`] becomes a [`SceneDriver`].

use super::format::{PhysicsDef, PhysicsInputDef, PhysicsKind, PhysicsMap, PhysicsOutputDef};
use super::format::{SceneDef, TurnAngle};
use super::part_turns::find_part;
use super::unknown_name::unknown_name;
use crate::math::DVec2;
use crate::math::paint_order::PaintOrder;
use crate::math::part_turn::TurnChannel;
use crate::math::physics::{DriverKind, DriverParams, OutputMap};
use crate::math::timeline::{Key, sample_track};

/// The point a driver hangs from, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriverInput {
    /// A part's pivot (part index).
    Pivot(usize),
    /// A shape's anchor (shape index).
    Anchor(usize),
}

/// What a driver writes, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriverOutput {
    /// An expression parameter (parameter index).
    Parameter(usize),
    /// An angle of a part's turn (part index).
    Turn(usize, TurnChannel),
}

/// One driver of the scene, resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneDriver {
    /// Its name.
    pub name: String,
    /// Its constants, radians.
    pub params: DriverParams,
    /// The point it hangs from.
    pub input: DriverInput,
    /// What it writes.
    pub output: DriverOutput,
    /// How its swing is read.
    pub map: OutputMap,
    /// Output per unit read.
    pub scale: f64,
    /// The constant wind.
    pub wind: DVec2,
    /// Keys of the wind's x and y.
    pub wind_keys: [Vec<Key>; 2],
}

impl SceneDriver {
    /// The wind at time `t`: keyed where keyed, else the constant.
    pub fn wind_at(&self, t: f64) -> DVec2 {
        DVec2::new(
            sample_track(&self.wind_keys[0], t).unwrap_or(self.wind.x),
            sample_track(&self.wind_keys[1], t).unwrap_or(self.wind.y),
        )
    }
}

/// A problem with a driver: its index, the field at fault (none: the
/// driver as a whole) and the message.
pub type DriverProblem = (usize, Option<&'static str>, String);

/// Every driver of `scene` resolved against its parts tree `paint`, or
/// every problem found.
pub fn resolve_physics(
    scene: &SceneDef,
    paint: &PaintOrder,
) -> Result<Vec<SceneDriver>, Vec<DriverProblem>> {
    let mut drivers = Vec::with_capacity(scene.physics.len());
    let mut problems = Vec::new();
    for (i, def) in scene.physics.iter().enumerate() {
        let before = problems.len();
        let mut report = |field, message: String| {
            problems.push((i, field, format!("physics {:?}: {message}", def.name)));
        };
        if def.name.trim().is_empty() {
            report(Some("name"), "a driver needs a name".into());
        } else if scene.physics[..i].iter().any(|d| d.name == def.name) {
            report(Some("name"), "the name is used twice".into());
        }
        check_numbers(def, &mut report);
        let input = resolve_input(scene, &def.input).map_err(|m| report(Some("input"), m));
        let output = resolve_output(scene, &def.output).map_err(|m| report(Some("output"), m));
        if let (Ok(input), Ok(output)) = (input, output) {
            if let Some(m) = feedback(scene, paint, input, output) {
                report(Some("input"), m);
            }
            let taken = drivers.iter().find(|d: &&SceneDriver| d.output == output);
            if let (Some(other), DriverOutput::Turn(..)) = (taken, output) {
                report(
                    Some("output"),
                    format!("driver {:?} writes that angle already", other.name),
                );
            }
            if problems.len() == before {
                drivers.push(driver(def, input, output));
            }
        }
    }
    if problems.is_empty() {
        Ok(drivers)
    } else {
        Err(problems)
    }
}

/// `def` as a resolved driver.
fn driver(def: &PhysicsDef, input: DriverInput, output: DriverOutput) -> SceneDriver {
    SceneDriver {
        name: def.name.clone(),
        params: DriverParams {
            kind: match def.kind {
                PhysicsKind::Pendulum => DriverKind::Pendulum,
                PhysicsKind::SpringPendulum => DriverKind::SpringPendulum,
            },
            length: def.length,
            gravity: def.gravity,
            frequency: def.frequency,
            angle_damping: def.angle_damping,
            length_damping: def.length_damping,
            rest_angle: def.rest_angle.to_radians(),
            limits: def
                .limits
                .map(|(lo, hi)| (lo.to_radians(), hi.to_radians())),
        },
        input,
        output,
        map: match def.map {
            PhysicsMap::Angle => OutputMap::Angle,
            PhysicsMap::X => OutputMap::X,
            PhysicsMap::Y => OutputMap::Y,
        },
        scale: def.scale,
        wind: DVec2::new(def.wind.0, def.wind.1),
        wind_keys: [def.wind_x.clone(), def.wind_y.clone()],
    }
}

/// Reports every number of `def` that is not finite or out of its range.
fn check_numbers(def: &PhysicsDef, report: &mut impl FnMut(Option<&'static str>, String)) {
    if !(def.length.is_finite() && def.length > 0.0) {
        report(
            Some("length"),
            format!("length {} must be a number > 0 (model units)", def.length),
        );
    }
    let spring = def.kind == PhysicsKind::SpringPendulum;
    if spring && !(def.frequency.is_finite() && def.frequency > 0.0) {
        report(
            Some("frequency"),
            format!("frequency {} must be a number > 0 (Hz)", def.frequency),
        );
    }
    for (field, value) in [
        ("gravity", def.gravity),
        ("angle_damping", def.angle_damping),
        ("length_damping", def.length_damping),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            report(Some(field), format!("{field} {value} must be a number ≥ 0"));
        }
    }
    for (field, value) in [
        ("rest_angle", def.rest_angle),
        ("scale", def.scale),
        ("wind", def.wind.0),
        ("wind", def.wind.1),
    ] {
        if !value.is_finite() {
            report(
                Some(field),
                format!("{field} {value} is not a finite number"),
            );
        }
    }
    if let Some((lo, hi)) = def.limits
        && !(lo.is_finite() && hi.is_finite() && lo <= 0.0 && 0.0 <= hi)
    {
        report(
            Some("limits"),
            format!("limits ({lo}, {hi}) must be finite degrees with least ≤ 0 ≤ most"),
        );
    }
    for (field, keys) in [("wind_x", &def.wind_x), ("wind_y", &def.wind_y)] {
        for (k, key) in keys.iter().enumerate() {
            let late = k > 0 && key.time <= keys[k - 1].time;
            if !key.time.is_finite() || !key.value.is_finite() || late {
                report(
                    Some(field),
                    format!(
                        "{field} key {k}: time {} and value {} must be finite, times increasing",
                        key.time, key.value
                    ),
                );
            }
        }
    }
}

/// The point `input` names, or a message naming what the scene has.
fn resolve_input(scene: &SceneDef, input: &PhysicsInputDef) -> Result<DriverInput, String> {
    match input {
        PhysicsInputDef::Pivot(part) => find_part(scene, part).map(DriverInput::Pivot),
        PhysicsInputDef::Anchor(shape) => scene
            .shapes
            .iter()
            .position(|s| s.name == *shape)
            .map(DriverInput::Anchor)
            .ok_or_else(|| {
                let known = scene.shapes.iter().map(|s| s.name.as_str());
                unknown_name("shape", "shapes", shape, known)
            }),
    }
}

/// What `output` names, or a message naming what the scene has.
fn resolve_output(scene: &SceneDef, output: &PhysicsOutputDef) -> Result<DriverOutput, String> {
    match output {
        PhysicsOutputDef::Parameter(name) => scene
            .parameters
            .iter()
            .position(|p| p.name == *name)
            .map(DriverOutput::Parameter)
            .ok_or_else(|| {
                let known = scene.parameters.iter().map(|p| p.name.as_str());
                unknown_name("parameter", "parameters", name, known)
            }),
        PhysicsOutputDef::Turn { part, angle } => {
            let channel = match angle {
                TurnAngle::Pitch => TurnChannel::Pitch,
                TurnAngle::Yaw => TurnChannel::Yaw,
                TurnAngle::Roll => TurnChannel::Roll,
            };
            find_part(scene, part).map(|p| DriverOutput::Turn(p, channel))
        }
    }
}

/// The part whose frame places `input`: a pivot's parent part, an
/// anchor's own part (`None`: the model's frame).
pub fn input_frame_part(paint: &PaintOrder, input: DriverInput) -> Option<usize> {
    match input {
        DriverInput::Pivot(part) => paint.part_parents.get(part).copied().flatten(),
        DriverInput::Anchor(shape) => paint.shape_parts.get(shape).copied().flatten(),
    }
}

/// A message when the turn `output` writes would move the point `input`
/// hangs from (the driver would push itself).
fn feedback(
    scene: &SceneDef,
    paint: &PaintOrder,
    input: DriverInput,
    output: DriverOutput,
) -> Option<String> {
    let DriverOutput::Turn(turned, _) = output else {
        return None;
    };
    let mut at = input_frame_part(paint, input);
    for _ in 0..=paint.part_parents.len() {
        match at {
            Some(p) if p == turned => {
                return Some(format!(
                    "the point it hangs from moves with part {:?}, which it turns: hang it from that part's pivot or from a point outside it",
                    scene.parts[turned]
                ));
            }
            Some(p) => at = paint.part_parents.get(p).copied().flatten(),
            None => return None,
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use crate::scene::parse_scene;

    /// A body and a head with a ponytail part; `{physics}` is spliced in.
    const SCENE: &str = r##"(
    version: 1,
    views: [(name: "front", pitch: 0.0, yaw: 0.0)],
    materials: [(name: "m", base_color: "#808080")],
    parameters: [(name: "sway", min: -1.0, max: 1.0)],
    shapes: [
        (name: "body", material: "m", contours: {"front": "M-1 -1 L1 -1 L0 0 Z"}),
        (name: "face", material: "m", groups: ["Head"], contours: {"front": "M-0.5 0 L0.5 0 L0 1 Z"}),
        (name: "tail", material: "m", groups: ["Head", "Tail"], contours: {"front": "M0.4 0.8 L0.6 0.8 L0.5 0.2 Z"}),
    ],
    parts: ["Head", "Head/Tail"],
    physics: [PHYSICS],
)"##;

    fn check(physics: &str) -> Result<Vec<super::SceneDriver>, String> {
        let text = SCENE.replace("PHYSICS", physics);
        match parse_scene(&text, "t.scene.ron") {
            Ok(loaded) => Ok(super::resolve_physics(&loaded.def, &loaded.parsed.paint).unwrap()),
            Err(e) => Err(e.to_string()),
        }
    }

    #[test]
    fn a_good_driver_resolves_to_indices_and_radians() {
        let drivers = check(
            r#"(name: "tail", input: Pivot("Head/Tail"), output: Turn(part: "Head/Tail", angle: Roll), length: 0.5, rest_angle: 90.0, limits: (-30.0, 45.0))"#,
        )
        .unwrap();
        assert_eq!(drivers[0].input, super::DriverInput::Pivot(1));
        let expected = super::DriverOutput::Turn(1, crate::math::part_turn::TurnChannel::Roll);
        assert_eq!(drivers[0].output, expected);
        assert!((drivers[0].params.rest_angle - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert_eq!(drivers[0].params.gravity, 9.81);
        let sway = check(
            r#"(name: "s", kind: SpringPendulum, input: Anchor("face"), output: Parameter("sway"), length: 0.3, map: X, wind_x: [(time: 0.0, value: 1.0)])"#,
        )
        .unwrap();
        assert_eq!(sway[0].output, super::DriverOutput::Parameter(0));
        assert_eq!(sway[0].wind_at(3.0), crate::math::DVec2::new(1.0, 0.0));
    }

    #[test]
    fn unknown_names_and_bad_numbers_are_reported_at_their_line_naming_the_culprit() {
        let cases = [
            (
                r#"(name: "a", input: Pivot("Head/Ears"), output: Parameter("sway"), length: 1.0)"#,
                "t.scene.ron:12:",
                "unknown part \"Head/Ears\" (the scene's parts: Head, Head/Tail)",
            ),
            (
                r#"(name: "a", input: Anchor("nose"), output: Parameter("sway"), length: 1.0)"#,
                "t.scene.ron:12:",
                "unknown shape \"nose\" (the scene's shapes: body, face, tail)",
            ),
            (
                r#"(name: "a", input: Anchor("face"), output: Parameter("blink"), length: 1.0)"#,
                "t.scene.ron:12:",
                "unknown parameter \"blink\" (the scene's parameters: sway)",
            ),
            (
                r#"(name: "a", input: Anchor("face"), output: Parameter("sway"), length: 0.0)"#,
                "t.scene.ron:12:",
                "length 0 must be a number > 0",
            ),
            (
                r#"(name: "a", kind: SpringPendulum, input: Anchor("face"), output: Parameter("sway"), length: 1.0, frequency: -2.0)"#,
                "t.scene.ron:12:",
                "frequency -2 must be a number > 0",
            ),
            (
                r#"(name: "a", input: Anchor("face"), output: Parameter("sway"), length: 1.0, limits: (10.0, 20.0))"#,
                "t.scene.ron:12:",
                "least ≤ 0 ≤ most",
            ),
            (
                r#"(name: "a", input: Anchor("tail"), output: Turn(part: "Head", angle: Roll), length: 1.0)"#,
                "t.scene.ron:12:",
                "moves with part \"Head\", which it turns",
            ),
        ];
        for (physics, at, message) in cases {
            let error = check(physics).unwrap_err();
            assert!(error.starts_with(at), "{error}");
            assert!(error.contains("physics \"a\""), "{error}");
            assert!(error.contains(message), "{error}");
        }
        let twice = check(
            r#"(name: "a", input: Pivot("Head/Tail"), output: Turn(part: "Head/Tail", angle: Roll), length: 1.0), (name: "a", input: Pivot("Head/Tail"), output: Turn(part: "Head/Tail", angle: Roll), length: 1.0)"#,
        )
        .unwrap_err();
        assert!(twice.contains("the name is used twice"), "{twice}");
        assert!(twice.contains("writes that angle already"), "{twice}");
    }
}
