//! Semantic checks of a parsed scene, and the parsed contours the model is built from.
//!
//! Everything a user can get wrong in a well-formed file is reported here as a
//! [`Diagnostic`] naming the culprit: unknown names, duplicates, NaN or
//! infinite numbers, angles out of range, bad or degenerate path data.

use super::boolean_shapes::resolve_booleans;
use super::diagnostic::Diagnostic;
use super::format::{ConstraintKind, RangeDef, SCENE_FORMAT_VERSION, SceneDef, ShapeDef};
use super::mirror_pairs::Pairing;
use super::parts::resolve_paint_order;
use super::source_map::PathKey::{self, Field, Index, Key};
use super::view_rules::resolve_view_rules;
use crate::math::contour_path::{ContourPath, ContourPathError};
use crate::math::orientation::Orientation;
use crate::math::paint_order::PaintOrder;
use crate::math::view_rules::ViewRules;
use std::collections::HashMap;

mod edit;
mod parameters;
mod physics;
mod shapes;
mod timeline;
mod tracking;
mod variant_orders;

pub use edit::revalidate;

pub use parameters::ParsedVariant;
use parameters::*;
use shapes::*;
use timeline::validate_timeline;
use tracking::validate_tracking;

/// Fewest and most samples per contour a scene may ask for.
pub const SAMPLE_RANGE: std::ops::RangeInclusive<usize> = 3..=100_000;

/// The most correspondence work a scene may ask for: Σ over shapes of
/// samples² × the views it is drawn in (the cyclic-start search compares
/// every sample with every other, once per drawing). 10¹⁰ is 10 000 shapes
/// of 500 samples in two views twice over; a scene above it would take
/// minutes to hours to build, so it is refused before any work starts.
pub const MAX_CORRESPONDENCE_WORK: f64 = 1e10;

/// One shape's contour in one view, parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewContour {
    /// The contour as cubic Béziers.
    pub path: ContourPath,
    /// Drawn, but not shown in this view.
    pub hidden: bool,
}

/// A shading-constraint curve, parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct ParsedConstraint {
    /// Index of the view it is drawn in.
    pub view: usize,
    /// What it does.
    pub kind: ConstraintKind,
    /// The curve.
    pub path: ContourPath,
    /// How strongly.
    pub strength: f64,
}

/// One shape, with names resolved to indices and paths parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct ParsedShape {
    /// Index of its material in the scene's list.
    pub material: usize,
    /// One entry per view of the scene.
    pub contours: Vec<Option<ViewContour>>,
    /// Its constraint curves.
    pub constraints: Vec<ParsedConstraint>,
    /// Samples per contour.
    pub samples: usize,
    /// The region shown, when it is a boolean expression.
    pub boolean: Option<crate::math::boolean_region::BooleanExpr>,
    /// Its variant drawings.
    pub variants: Vec<ParsedVariant>,
}

/// A scene that passed every check, with its contours parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct ParsedScene {
    /// One per shape of the scene, same order.
    pub shapes: Vec<ParsedShape>,
    /// The parts and every view's drawn order, by index.
    pub paint: PaintOrder,
    /// A symmetric scene's twins and what finding them noticed.
    pub pairing: Option<Pairing>,
    /// The overlap and visibility rules, by index.
    pub rules: ViewRules,
    /// The parameters and the channels the variants use.
    pub expressions: crate::math::expression::Expressions,
}

impl crate::scene::mirror_geometry::ShapeDrawings for [ParsedShape] {
    fn drawing(&self, shape: usize, view: usize) -> Option<(&ContourPath, bool)> {
        let contour = self.get(shape)?.contours.get(view)?.as_ref()?;
        Some((&contour.path, contour.hidden))
    }

    fn samples(&self, shape: usize) -> usize {
        self.get(shape).map_or(0, |s| s.samples)
    }

    fn shape_count(&self) -> usize {
        self.len()
    }
}

/// The problems found so far, each at its place in the file.
struct Problems(Vec<Diagnostic>);

impl Problems {
    fn report(&mut self, path: Vec<PathKey>, message: String) {
        self.0.push(Diagnostic::new(path, message));
    }
}

/// Checks `scene`; returns its parsed contours, or every problem found.
pub fn validate(scene: &SceneDef) -> Result<ParsedScene, Vec<Diagnostic>> {
    let mut problems = Problems(Vec::new());
    validate_header(scene, &mut problems);
    validate_views(scene, &mut problems);
    validate_range(scene, &mut problems);
    validate_shading(scene, &mut problems);
    validate_materials(scene, &mut problems);
    validate_contour_keys(scene, &mut problems);
    let mut expressions = validate_parameters(scene, &mut problems);
    let mut shapes = validate_shapes(scene, &mut expressions, &mut problems);
    let variant_orders =
        variant_orders::resolve_variant_orders(scene, &mut expressions, &mut problems);
    mirror_channels(scene, &mut expressions);
    validate_parameter_keys(scene, &mut problems);
    if let Err(bad) = crate::scene::part_turns::resolve_turns(scene) {
        for (i, message) in bad {
            problems.report(vec![Field("turns"), Index(i)], message);
        }
    }
    if let Err(bad) = crate::scene::part_turns::resolve_bindings(scene) {
        for (i, message) in bad {
            problems.report(vec![Field("bindings"), Index(i)], message);
        }
    }
    for (part, keys) in scene.timeline.turns.iter() {
        let at = vec![Field("timeline"), Field("turns"), Key(part.into())];
        if let Err(m) = crate::scene::part_turns::find_part(scene, part) {
            problems.report(at, format!("timeline: turn keys of {m}"));
            continue;
        }
        let longest = crate::scene::format::MAX_TURN_LAG;
        if !(keys.lag.is_finite() && (0.0..=longest).contains(&keys.lag)) {
            problems.report(
                at.clone(),
                format!(
                    "timeline: {part} lag {}: the seconds a part trails its parent must be a number from 0 to {longest}",
                    keys.lag
                ),
            );
        }
        for (track, list) in [
            ("pitch", &keys.pitch),
            ("yaw", &keys.yaw),
            ("roll", &keys.roll),
        ] {
            for (k, key) in list.iter().enumerate() {
                let bad_time = k > 0 && key.time <= list[k - 1].time;
                if !key.time.is_finite() || !key.value.is_finite() || bad_time {
                    problems.report(
                        at.clone(),
                        format!(
                            "timeline: {part} {track} key {k}: time {} and value {} must be finite, times increasing",
                            key.time, key.value
                        ),
                    );
                }
            }
        }
    }
    let (booleans, boolean_problems) = resolve_booleans(scene);
    problems.0.extend(boolean_problems);
    for (shape, boolean) in shapes.iter_mut().zip(booleans) {
        shape.boolean = boolean;
    }
    validate_light(scene, &mut problems);
    validate_timeline(scene, &mut problems);
    validate_tracking(scene, &mut problems);
    let (mut paint, mut pairing, order_problems) = resolve_paint_order(scene);
    problems.0.extend(order_problems);
    physics::validate_physics(scene, &paint, &mut problems);
    if let Some(pairing) = pairing.as_mut()
        && problems.0.is_empty()
    {
        crate::scene::mirror_geometry::pair_by_geometry(scene, shapes.as_slice(), &paint, pairing);
        paint.mirror = Some(pairing.twins.clone());
    }
    let (mut rules, rule_problems) = resolve_view_rules(scene, &paint);
    problems.0.extend(rule_problems);
    rules.variant_orders =
        variant_orders::with_mirrors(variant_orders, scene, paint.mirror.as_ref(), &expressions);
    if problems.0.is_empty() {
        Ok(ParsedScene {
            shapes,
            paint,
            pairing,
            rules,
            expressions,
        })
    } else {
        Err(problems.0)
    }
}

/// One drawing per view and shape. A file cannot say otherwise (its reader
/// refuses a repeated key); a scene made in memory, e.g. by an edit, could.
fn validate_contour_keys(scene: &SceneDef, problems: &mut Problems) {
    for (i, shape) in scene.shapes.iter().enumerate() {
        let first = first_indices(shape.contours.0.iter().map(|(v, _)| v.as_str()));
        for (k, (view, _)) in shape.contours.0.iter().enumerate() {
            if first.get(view.as_str()).is_some_and(|&f| f < k) {
                problems.report(
                    vec![
                        Field("shapes"),
                        Index(i),
                        Field("contours"),
                        Key(view.clone()),
                    ],
                    format!(
                        "shape {:?} is drawn twice in view {view:?}: one drawing per view",
                        shape.name
                    ),
                );
            }
        }
    }
}

/// The format version and the scene's sample count.
fn validate_header(scene: &SceneDef, problems: &mut Problems) {
    let mut report = |path: Vec<PathKey>, message: String| problems.report(path, message);

    if scene.version != SCENE_FORMAT_VERSION {
        report(
            vec![Field("version")],
            format!(
                "unsupported scene format version {}; this Relief reads version {SCENE_FORMAT_VERSION}",
                scene.version
            ),
        );
    }
    if !SAMPLE_RANGE.contains(&scene.samples) {
        report(
            vec![Field("samples")],
            format!(
                "samples must be between 3 and 100000, got {}",
                scene.samples
            ),
        );
    }
}

/// The views: some, named once, finite angles, pitch within ±90°, no two
/// at one orientation.
fn validate_views(scene: &SceneDef, problems: &mut Problems) {
    let mut report = |path: Vec<PathKey>, message: String| problems.report(path, message);
    if scene.views.is_empty() {
        report(
            vec![Field("views")],
            "the scene has no views; add one, e.g. (name: \"front\", pitch: 0.0, yaw: 0.0)".into(),
        );
    }
    let first_views = first_indices(scene.views.iter().map(|v| v.name.as_str()));
    for (i, view) in scene.views.iter().enumerate() {
        let at = |field| vec![Field("views"), Index(i), Field(field)];
        if let Some(problem) = name_problem("view", i, &view.name, &first_views) {
            report(at("name"), problem);
        }
        if let Some(problem) = not_finite(view.pitch) {
            report(
                at("pitch"),
                format!("view {:?}: pitch is {problem}", view.name),
            );
        } else if !(-90.0..=90.0).contains(&view.pitch) {
            report(
                at("pitch"),
                format!(
                    "view {:?}: pitch {} is outside [-90, 90]",
                    view.name, view.pitch
                ),
            );
        }
        if let Some(problem) = not_finite(view.yaw) {
            report(at("yaw"), format!("view {:?}: yaw is {problem}", view.name));
        }
    }
    let orientations: Vec<Orientation> = scene
        .views
        .iter()
        .map(|v| Orientation::from_degrees(v.pitch, v.yaw).normalized())
        .collect();
    for i in 0..orientations.len() {
        for j in 0..i {
            let (a, b) = (orientations[i], orientations[j]);
            if (a.pitch - b.pitch).abs() < 1e-9 && (a.yaw - b.yaw).abs() < 1e-9 {
                report(
                    vec![Field("views"), Index(i)],
                    format!(
                        "views {:?} and {:?} have the same orientation",
                        scene.views[j].name, scene.views[i].name
                    ),
                );
            }
        }
    }
}

/// The shading settings: grid cell and reference-sphere size in range.
fn validate_shading(scene: &SceneDef, problems: &mut Problems) {
    let mut report = |path: Vec<PathKey>, message: String| problems.report(path, message);
    let cell = scene.shading.grid_cell_pixels;
    if !cell.is_finite() || !(1.0..=512.0).contains(&cell) {
        report(
            vec![Field("shading"), Field("grid_cell_pixels")],
            format!("grid_cell_pixels {cell} is outside [1, 512]"),
        );
    }
    if !(16..=2048).contains(&scene.shading.sphere_size) {
        report(
            vec![Field("shading"), Field("sphere_size")],
            format!(
                "sphere_size {} is outside [16, 2048]",
                scene.shading.sphere_size
            ),
        );
    }
}

/// The materials: named once, effects with sound parameters.
fn validate_materials(scene: &SceneDef, problems: &mut Problems) {
    let mut report = |path: Vec<PathKey>, message: String| problems.report(path, message);
    let first_materials = first_indices(scene.materials.iter().map(|m| m.name.as_str()));
    for (i, material) in scene.materials.iter().enumerate() {
        if let Some(problem) = name_problem("material", i, &material.name, &first_materials) {
            report(vec![Field("materials"), Index(i), Field("name")], problem);
        }
        for (field, problem) in material.effect.problems() {
            report(
                vec![Field("materials"), Index(i), Field("effect"), Field(field)],
                format!(
                    "material {:?}: {} effect: {problem}",
                    material.name,
                    material.effect.name()
                ),
            );
        }
    }
}

/// The light: a finite, non-zero direction and an intensity ≥ 0.
fn validate_light(scene: &SceneDef, problems: &mut Problems) {
    let mut report = |path: Vec<PathKey>, message: String| problems.report(path, message);
    let (x, y, z) = scene.light.direction;
    if [x, y, z].iter().any(|c| not_finite(*c).is_some()) {
        report(
            vec![Field("light"), Field("direction")],
            format!("light direction ({x}, {y}, {z}) has a NaN or infinite component"),
        );
    } else if x == 0.0 && y == 0.0 && z == 0.0 {
        report(
            vec![Field("light"), Field("direction")],
            "light direction must not be (0, 0, 0)".into(),
        );
    }
    if not_finite(scene.light.intensity).is_some() || scene.light.intensity < 0.0 {
        report(
            vec![Field("light"), Field("intensity")],
            format!(
                "light intensity must be a number ≥ 0, got {}",
                scene.light.intensity
            ),
        );
    }
}

/// Where each name first occurs in a list (one pass, so that checking
/// 10⁵ names for repeats is not 10¹⁰ comparisons).
fn first_indices<'a>(names: impl Iterator<Item = &'a str>) -> HashMap<&'a str, usize> {
    let mut first = HashMap::new();
    for (i, name) in names.enumerate() {
        first.entry(name).or_insert(i);
    }
    first
}

/// What is wrong with the name of the `index`-th `kind` (empty, or used by
/// an earlier one of its list: `first` holds where each name first occurs),
/// if anything.
fn name_problem(
    kind: &str,
    index: usize,
    name: &str,
    first: &HashMap<&str, usize>,
) -> Option<String> {
    if name.trim().is_empty() {
        Some(format!("{kind} {index} has an empty name"))
    } else if first.get(name).is_some_and(|&f| f < index) {
        Some(format!("{kind} name {name:?} is used twice"))
    } else {
        None
    }
}

/// "NaN" or "infinite" for a non-finite number.
/// The `range`: a finite, non-negative margin, or limits in order.
fn validate_range(scene: &SceneDef, problems: &mut Problems) {
    let at = vec![Field("range")];
    match &scene.range {
        RangeDef::Everywhere => {}
        RangeDef::Drawn { margin } => {
            if let Some(problem) = not_finite(*margin) {
                problems.report(at, format!("range: margin is {problem}"));
            } else if *margin < 0.0 {
                problems.report(at, format!("range: margin {margin} must be at least 0"));
            }
        }
        RangeDef::Limits { pitch, yaw } => {
            let values = [pitch.0, pitch.1, yaw.0, yaw.1];
            if let Some(problem) = values.iter().find_map(|v| not_finite(*v)) {
                problems.report(at, format!("range: a limit is {problem}"));
            } else if !(-90.0..=90.0).contains(&pitch.0) || !(-90.0..=90.0).contains(&pitch.1) {
                problems.report(
                    at,
                    format!(
                        "range: pitch ({}, {}) must lie in [-90, 90]",
                        pitch.0, pitch.1
                    ),
                );
            } else if pitch.0 > pitch.1 {
                problems.report(
                    at,
                    format!("range: pitch ({}, {}) must be (min, max)", pitch.0, pitch.1),
                );
            } else if yaw.0 > yaw.1 {
                problems.report(
                    at,
                    format!(
                        "range: yaw ({}, {}) goes from the first to the second, up; write ({}, {}) to cross ±180",
                        yaw.0,
                        yaw.1,
                        yaw.0,
                        yaw.1 + 360.0
                    ),
                );
            }
        }
    }
}

fn not_finite(x: f64) -> Option<&'static str> {
    if x.is_nan() {
        Some("NaN")
    } else if x.is_infinite() {
        Some("infinite")
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = r##"(
        version: 1,
        views: [(name: "front", pitch: 0.0, yaw: 0.0), (name: "side", pitch: 0.0, yaw: 90.0)],
        materials: [(name: "m", base_color: "#808080")],
        shapes: [
            (name: "a", material: "m", contours: {"front": "M0 0 L1 0 L0 1 Z", "side": "M0 0 L2 0 L0 1 Z"}),
            (name: "b", material: "m", contours: {"side": "M0 0 L1 0 L1 1 Z"}, hidden: ["side"]),
        ],
    )"##;

    fn scene() -> (SceneDef, ParsedScene) {
        let loaded = crate::scene::parse_scene(SCENE, "t").unwrap();
        (loaded.def, loaded.parsed)
    }

    fn redraw(scene: &mut SceneDef, shape: usize, view: &str, data: &str) {
        let drawn = &mut scene.shapes[shape].contours.0;
        drawn.iter_mut().find(|(v, _)| v == view).unwrap().1 = data.to_string();
    }

    #[test]
    fn moved_drawings_are_checked_again_as_the_whole_scene_would_be() {
        let (before, parsed) = scene();
        let mut after = before.clone();
        redraw(&mut after, 0, "side", "M0 0 L3 0 L0 2 Z");
        redraw(&mut after, 1, "side", "M0 0 L1 0 L2 2 Z");
        let mut again = parsed.clone();
        revalidate(&before, &mut again, &after).unwrap();
        assert_ne!(again, parsed);
        assert_eq!(again, validate(&after).unwrap());
        // Nothing changed: the same parse.
        let mut same = parsed.clone();
        revalidate(&before, &mut same, &before).unwrap();
        assert_eq!(same, parsed);
    }

    #[test]
    fn a_moved_drawing_that_is_refused_gets_the_whole_checks_messages() {
        let (before, parsed) = scene();
        let mut after = before.clone();
        redraw(&mut after, 0, "front", "M0 0 L1 0 L2 0 Z");
        let mut kept = parsed.clone();
        let problems = revalidate(&before, &mut kept, &after).unwrap_err();
        assert_eq!(problems, validate(&after).unwrap_err());
        assert!(problems[0].message.contains("shape \"a\""), "{problems:?}");
        assert_eq!(kept, parsed, "a refused edit leaves the parse as it was");
    }

    #[test]
    fn any_other_change_is_checked_whole() {
        let (before, parsed) = scene();
        let mut renamed = before.clone();
        renamed.shapes[1].name = "a".into();
        redraw(&mut renamed, 0, "front", "M0 0 L3 0 L0 3 Z");
        let mut kept = parsed.clone();
        let problems = revalidate(&before, &mut kept, &renamed).unwrap_err();
        assert_eq!(problems, validate(&renamed).unwrap_err());
        assert!(problems[0].message.contains("used twice"), "{problems:?}");
        assert_eq!(kept, parsed);
        let mut shown = before.clone();
        shown.shapes[1].hidden.clear();
        let mut again = parsed.clone();
        revalidate(&before, &mut again, &shown).unwrap();
        assert_eq!(again, validate(&shown).unwrap());
        assert_ne!(again, parsed, "b shows in the side view now");
    }

    #[test]
    fn a_shape_drawn_twice_in_one_view_is_refused() {
        // A file cannot say it (its reader refuses the repeated key); an
        // edit in memory could.
        let (before, _) = scene();
        let mut twice = before.clone();
        let drawn = twice.shapes[0].contours.0[0].clone();
        twice.shapes[0].contours.0.push(drawn);
        let problems = validate(&twice).unwrap_err();
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert_eq!(
            problems[0].path,
            vec![
                Field("shapes"),
                Index(0),
                Field("contours"),
                Key("front".into())
            ]
        );
        assert!(
            problems[0]
                .message
                .contains("drawn twice in view \"front\"")
        );
    }
}
