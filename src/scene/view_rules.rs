//! The scene's overlap and visibility rules, checked and resolved to shape
//! indices: the model's [`ViewRules`].
//!
//! A rule's target is a shape name or a group path (`"Head/Mouth"`: every
//! shape in that group). Overlap rules between groups hold for every pair of
//! their shapes. The checks run on the grid of
//! [`crate::math::view_rules::check_orientations`]: no cycle of active
//! overlap rules anywhere, and exactly one member of each complementary set
//! shown everywhere.

use super::diagnostic::Diagnostic;
use super::format::{RegionDef, SceneDef, VisibilityDef};
use super::parts::{group_path, group_paths};
use super::source_map::PathKey::{self, Field, Index};
use crate::math::DVec2;
use crate::math::orientation_region::OrientationRegion;
use crate::math::paint_order::PaintOrder;
use crate::math::view_rules::{
    CHECK_STEP_DEGREES, OverlapRule, ViewRules, VisibilityKind, VisibilityRule,
};
use std::collections::HashMap;

/// Most vertices a region polygon may have (the checks test every rule's
/// region at 65 160 orientations).
pub const MAX_REGION_VERTICES: usize = 1024;

/// Most shape pairs the overlap rules may expand to (a rule between two
/// groups holds for every pair of their shapes), and most visibility rules.
pub const MAX_RULES: usize = 4096;

/// The resolved rules of `scene`, with a problem for each unknown target,
/// bad region, overlap cycle or failing complementary set. `paint` is the
/// scene's resolved parts (where overlap rules act).
pub fn resolve_view_rules(scene: &SceneDef, paint: &PaintOrder) -> (ViewRules, Vec<Diagnostic>) {
    let mut problems = Vec::new();
    let targets = Targets::new(scene);
    let mut rules = ViewRules::default();
    resolve_overlaps(scene, &targets, &mut rules, &mut problems);
    resolve_visibility(scene, &targets, &mut rules, &mut problems);
    resolve_complementary(scene, &targets, &mut rules, &mut problems);
    check_rule_counts(scene, &rules, &mut problems);
    if !problems.is_empty() {
        return (rules, problems);
    }
    problems.extend(overlap_conflict(scene, &rules, paint));
    problems.extend(complement_failure(scene, &rules));
    (rules, problems)
}

/// Resolves the scene's `overlaps` into `rules` (every pair of their
/// shapes), a problem for each bad one.
fn resolve_overlaps(
    scene: &SceneDef,
    targets: &Targets,
    rules: &mut ViewRules,
    problems: &mut Vec<Diagnostic>,
) {
    let mut report =
        |path: Vec<PathKey>, message: String| problems.push(Diagnostic::new(path, message));
    for (i, overlap) in scene.overlaps.iter().enumerate() {
        let at = |field| vec![Field("overlaps"), Index(i), Field(field)];
        let above = targets.resolve(&overlap.above);
        let below = targets.resolve(&overlap.below);
        let region = region(&overlap.region);
        match (&above, &below, &region) {
            (None, _, _) => report(at("above"), targets.unknown(&overlap.above)),
            (_, None, _) => report(at("below"), targets.unknown(&overlap.below)),
            (_, _, Err(e)) => report(at("region"), e.clone()),
            (Some(a), Some(b), Ok(region)) => {
                if a.iter().any(|s| b.contains(s)) {
                    report(
                        at("below"),
                        format!(
                            "overlap {i}: {:?} and {:?} share shapes; a shape cannot be above itself",
                            overlap.above, overlap.below
                        ),
                    );
                    continue;
                }
                for &front in a {
                    for &behind in b {
                        rules.overlaps.push(OverlapRule {
                            front,
                            behind,
                            region: region.clone(),
                        });
                    }
                }
            }
        }
    }
}

/// Resolves the scene's `visibility` rules into `rules`, a problem for
/// each bad one.
fn resolve_visibility(
    scene: &SceneDef,
    targets: &Targets,
    rules: &mut ViewRules,
    problems: &mut Vec<Diagnostic>,
) {
    let mut report =
        |path: Vec<PathKey>, message: String| problems.push(Diagnostic::new(path, message));
    for (i, rule) in scene.visibility.iter().enumerate() {
        let (target, region_def, kind) = match rule {
            VisibilityDef::Shown { target, region } => (target, region, VisibilityKind::Shown),
            VisibilityDef::Hidden { target, region } => (target, region, VisibilityKind::Hidden),
        };
        let at = |field| vec![Field("visibility"), Index(i), Field(field)];
        match (targets.resolve(target), region(region_def)) {
            (None, _) => report(at("target"), targets.unknown(target)),
            (_, Err(e)) => report(at("region"), e),
            (Some(shapes), Ok(region)) => rules.visibility.push(VisibilityRule {
                shapes,
                kind,
                region,
            }),
        }
    }
}

/// Resolves the scene's `complementary` sets into `rules`, a problem for
/// each unknown member or set of fewer than two.
fn resolve_complementary(
    scene: &SceneDef,
    targets: &Targets,
    rules: &mut ViewRules,
    problems: &mut Vec<Diagnostic>,
) {
    let mut report =
        |path: Vec<PathKey>, message: String| problems.push(Diagnostic::new(path, message));
    for (i, set) in scene.complementary.iter().enumerate() {
        let mut members = Vec::new();
        if set.len() < 2 {
            report(
                vec![Field("complementary"), Index(i)],
                format!(
                    "complementary set {i} needs at least two members, has {}",
                    set.len()
                ),
            );
        }
        for (j, name) in set.iter().enumerate() {
            match targets.resolve(name) {
                Some(shapes) => members.push(shapes),
                None => report(
                    vec![Field("complementary"), Index(i), Index(j)],
                    targets.unknown(name),
                ),
            }
        }
        rules.complementary.push(members);
    }
}

/// A problem for too many overlap pairs or visibility rules ([`MAX_RULES`]).
fn check_rule_counts(scene: &SceneDef, rules: &ViewRules, problems: &mut Vec<Diagnostic>) {
    if rules.overlaps.len() > MAX_RULES {
        problems.push(Diagnostic::new(
            vec![Field("overlaps")],
            format!(
                "the overlap rules hold for {} pairs of shapes, more than {MAX_RULES}: name smaller groups",
                rules.overlaps.len()
            ),
        ));
    }
    if scene.visibility.len() > MAX_RULES {
        problems.push(Diagnostic::new(
            vec![Field("visibility")],
            format!(
                "{} visibility rules, more than {MAX_RULES}",
                scene.visibility.len()
            ),
        ));
    }
}

/// The problem of the first orientation where the overlap rules form a
/// cycle, if any.
fn overlap_conflict(scene: &SceneDef, rules: &ViewRules, paint: &PaintOrder) -> Option<Diagnostic> {
    let name = |s: usize| scene.shapes[s].name.as_str();
    let conflict = rules.first_conflict(paint, CHECK_STEP_DEGREES)?;
    let o = conflict.orientation;
    let chain: Vec<String> = conflict
        .rules
        .iter()
        .map(|&r| {
            let rule = &rules.overlaps[r];
            format!("{:?} above {:?}", name(rule.front), name(rule.behind))
        })
        .collect();
    Some(Diagnostic::new(
        vec![Field("overlaps")],
        format!(
            "overlap rules contradict each other at pitch {:.0}°, yaw {:.0}°: {}",
            o.pitch.to_degrees(),
            o.yaw.to_degrees(),
            chain.join(", ")
        ),
    ))
}

/// The problem of the first orientation where a complementary set does
/// not show exactly one member, if any.
fn complement_failure(scene: &SceneDef, rules: &ViewRules) -> Option<Diagnostic> {
    let failure = rules.first_complement_failure(scene.shapes.len(), CHECK_STEP_DEGREES)?;
    let set = &scene.complementary[failure.set];
    let o = failure.orientation;
    let names = |members: &[usize]| {
        members
            .iter()
            .map(|&m| format!("{:?}", set[m]))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let what = if !failure.undecided.is_empty() {
        format!(
            "no visibility rule decides {} there (give each member a Shown region)",
            names(&failure.undecided)
        )
    } else if failure.shown.is_empty() {
        "no member is shown there".to_string()
    } else {
        format!("{} are all shown there", names(&failure.shown))
    };
    Some(Diagnostic::new(
        vec![Field("complementary"), Index(failure.set)],
        format!(
            "complementary set {} must show exactly one member at every orientation; at pitch {:.0}°, yaw {:.0}° {what}",
            failure.set,
            o.pitch.to_degrees(),
            o.yaw.to_degrees(),
        ),
    ))
}

/// A region from its file form: a polygon needs three finite vertices with
/// pitches within ±90°.
pub fn region(def: &RegionDef) -> Result<OrientationRegion, String> {
    match def {
        RegionDef::Everywhere => Ok(OrientationRegion::Everywhere),
        RegionDef::Polygon(vertices) => {
            if vertices.len() < 3 {
                return Err(format!(
                    "a region polygon needs at least three (yaw, pitch) vertices, has {}",
                    vertices.len()
                ));
            }
            if vertices.len() > MAX_REGION_VERTICES {
                return Err(format!(
                    "a region polygon has {} vertices, more than {MAX_REGION_VERTICES}",
                    vertices.len()
                ));
            }
            if let Some((k, (yaw, pitch))) = vertices
                .iter()
                .enumerate()
                .find(|(_, (y, p))| !y.is_finite() || !p.is_finite() || p.abs() > 90.0)
            {
                return Err(format!(
                    "region vertex {k} ({yaw}, {pitch}) must be finite with pitch within ±90°"
                ));
            }
            let points: Vec<DVec2> = vertices.iter().map(|&(y, p)| DVec2::new(y, p)).collect();
            Ok(OrientationRegion::polygon(&points))
        }
    }
}

/// What a rule's target may name: shapes by name, groups by path.
struct Targets<'a> {
    shapes: HashMap<&'a str, usize>,
    groups: HashMap<String, Vec<usize>>,
}

impl<'a> Targets<'a> {
    fn new(scene: &'a SceneDef) -> Self {
        let mut shapes = HashMap::new();
        for (s, shape) in scene.shapes.iter().enumerate() {
            shapes.entry(shape.name.as_str()).or_insert(s);
        }
        let mut groups: HashMap<String, Vec<usize>> = HashMap::new();
        for path in group_paths(&scene.shapes) {
            groups.insert(path, Vec::new());
        }
        for (s, shape) in scene.shapes.iter().enumerate() {
            for depth in 1..=shape.groups.len() {
                if let Some(members) = groups.get_mut(&group_path(&shape.groups, depth)) {
                    members.push(s);
                }
            }
        }
        Self { shapes, groups }
    }

    /// The shapes `name` stands for: a shape first, else a group.
    fn resolve(&self, name: &str) -> Option<Vec<usize>> {
        self.shapes
            .get(name)
            .map(|&s| vec![s])
            .or_else(|| self.groups.get(name).cloned())
    }

    fn unknown(&self, name: &str) -> String {
        format!("{name:?} is neither a shape nor a group path of this scene")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::file::parse_scene;

    /// The rules of a three-shape scene with `extra` fields, or the
    /// messages of its errors (as the user sees them).
    fn rules_of(extra: &str) -> Result<ViewRules, Vec<String>> {
        let text = format!(
            r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0)],
            materials: [(name: "m", base_color: "#ffffff")],
            shapes: [
                (name: "a", material: "m", contours: {{"front": "M0 0 L1 0 L0 1 Z"}}),
                (name: "b", material: "m", contours: {{"front": "M0 0 L1 0 L0 1 Z"}}, groups: ["Mouth"]),
                (name: "c", material: "m", contours: {{"front": "M0 0 L1 0 L0 1 Z"}}, groups: ["Mouth"]),
            ],
            {extra})"##
        );
        parse_scene(&text, "test.scene.ron")
            .map(|l| l.parsed.rules)
            .map_err(|e| e.0.iter().map(|e| e.to_string()).collect())
    }

    #[test]
    fn groups_expand_to_their_shapes() {
        let rules = rules_of(
            r#"overlaps: [(above: "a", below: "Mouth", region: Polygon([(-10, -10), (10, -10), (0, 10)]))],
               visibility: [Hidden(target: "Mouth", region: Everywhere)]"#,
        )
        .unwrap();
        let pairs: Vec<(usize, usize)> =
            rules.overlaps.iter().map(|r| (r.front, r.behind)).collect();
        assert_eq!(pairs, vec![(0, 1), (0, 2)]);
        assert_eq!(rules.visibility[0].shapes, vec![1, 2]);
    }

    #[test]
    fn unknown_names_bad_regions_and_cycles_are_reported() {
        let problems = rules_of(
            r#"overlaps: [(above: "nose", below: "a"), (above: "a", below: "b", region: Polygon([(0, 0)]))]"#,
        )
        .unwrap_err();
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(
            problems[0].starts_with("test.scene.ron:9:")
                && problems[0].contains("\"nose\" is neither a shape nor a group"),
            "{}",
            problems[0]
        );
        assert!(problems[1].contains("at least three"));
        let problems = rules_of(
            r#"overlaps: [(above: "a", below: "b"), (above: "b", below: "c"),
                          (above: "c", below: "a", region: Polygon([(80, -20), (100, -20), (90, 20)]))]"#,
        )
        .unwrap_err();
        assert_eq!(problems.len(), 1, "{problems:?}");
        let message = &problems[0];
        assert!(
            message.contains("contradict each other at pitch"),
            "{message}"
        );
        assert!(message.contains(r#""c" above "a""#), "{message}");
    }

    #[test]
    fn a_complementary_set_with_a_gap_is_reported_with_the_place() {
        let problems = rules_of(
            r#"visibility: [
                   Shown(target: "a", region: Polygon([(-45, -90), (45, -90), (45, 90), (-45, 90)])),
                   Shown(target: "Mouth", region: Polygon([(50, -90), (180, -90), (310, -90), (310, 90), (180, 90), (50, 90)])),
               ],
               complementary: [["a", "Mouth"]]"#,
        )
        .unwrap_err();
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert!(
            problems[0].contains("no member is shown there") && problems[0].contains("yaw 45°"),
            "{}",
            problems[0]
        );
    }
}
