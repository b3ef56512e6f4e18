//! A symmetric model's left/right twins, found by the names artists give
//! (`LeftEye` ↔ `RightEye`, `ear_l` ↔ `ear_r`, `arm.L` ↔ `arm.R`) or
//! listed in the scene's `pairs`.
//!
//! **Names**: see [`super::mirror_names`].
//!
//! **Matching.** Explicit `pairs` come first (two shapes, or two groups;
//! a name paired with itself is its own mirror, whatever it is called).
//! Groups pair outer first: a group `P/c` pairs with `τ(P)/c′`, where τ(P)
//! is the twin of its parent and c′ its name mirrored (or c itself when the
//! parent has a twin other than itself); the child groups of two paired
//! groups left unmatched pair by their order. A shape pairs with the shape
//! of its mirrored name; else the members of two paired groups pair by
//! their local names (mirrored, or equal), else by their order in the
//! group. Twins must be both closed or both open and have the same number of
//! samples. Every shape not paired is its own twin.

use super::diagnostic::Diagnostic;
use super::format::SceneDef;
use super::group_paths::group_paths;
pub use super::mirror_names::{mirrored_name, mirrored_segment};
use super::source_map::PathKey::{Field, Index};
use crate::math::mirror_twins::MirrorTwins;
use std::collections::{HashMap, HashSet};

/// The twins of a symmetric scene and what matching them noticed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pairing {
    /// Per shape and per part (in the order of the scene's `parts`).
    pub twins: MirrorTwins,
    /// Paired groups (paths), each pair once.
    pub group_pairs: Vec<(String, String)>,
    /// Things the artist may want to fix: a shape named as one side
    /// without a twin, twins that cannot be paired.
    pub warnings: Vec<String>,
    /// Per shape: neither a name nor `pairs` decided its twin, so its
    /// geometry may ([`super::mirror_geometry`]).
    pub undecided: Vec<bool>,
    /// The twins found by geometry, each pair once (a < b).
    pub by_geometry: Vec<(usize, usize)>,
    /// The shapes alone: no twin and not their own mirror image.
    pub alone: Vec<usize>,
    /// Set when a self-mirror view's drawing lies off the plane of
    /// symmetry x = 0, so that geometry judges against the wrong mirror.
    pub off_centre: Option<String>,
}

impl Pairing {
    /// The paired shapes' names, each pair once.
    pub fn shape_pairs<'a>(&self, scene: &'a SceneDef) -> Vec<(&'a str, &'a str)> {
        self.twins
            .shape_pairs()
            .into_iter()
            .map(|(a, b)| (scene.shapes[a].name.as_str(), scene.shapes[b].name.as_str()))
            .collect()
    }
}

/// The twins of `scene`'s shapes and of its `parts` (resolved in this
/// order), with a problem for each bad `pairs` entry.
pub fn find_pairs(scene: &SceneDef, parts: &[&str]) -> (Pairing, Vec<Diagnostic>) {
    let mut finder = PairFinder::new(scene);
    // 1. Explicit pairs.
    for (i, (a, b)) in scene.pairs.iter().enumerate() {
        finder.explicit_pair(i, a, b);
    }
    // 2. Groups, outer first.
    finder.pair_groups_by_name();
    finder.pair_child_groups();
    // 3. Shapes: by mirrored name, then inside paired groups.
    finder.pair_shapes_by_name();
    let paired_groups = finder.paired_groups();
    for (g, t) in &paired_groups {
        finder.pair_members(g, t);
    }
    finder.warn_named_without_twin();
    finder.finish(parts, paired_groups)
}

/// The twins found so far while matching a scene's shapes and groups.
struct PairFinder<'a> {
    /// The scene.
    scene: &'a SceneDef,
    /// Shape name → index.
    shape_index: HashMap<&'a str, usize>,
    /// The group paths, outer first.
    groups: Vec<String>,
    /// The same, to look up.
    group_set: HashSet<String>,
    /// Per shape, its twin once decided.
    shape_twin: Vec<Option<usize>>,
    /// Group path → its twin's, both ways.
    group_twin: HashMap<String, String>,
    /// Bad `pairs` entries.
    problems: Vec<Diagnostic>,
    /// What the artist may want to fix (see [`Pairing::warnings`]).
    warnings: Vec<String>,
}

/// `g`'s parent path and its own name, `None` at the top.
fn parent_of(g: &str) -> Option<(String, String)> {
    g.rsplit_once('/')
        .map(|(p, c)| (p.to_string(), c.to_string()))
}

impl<'a> PairFinder<'a> {
    /// Nothing paired yet.
    fn new(scene: &'a SceneDef) -> Self {
        let groups = group_paths(&scene.shapes);
        Self {
            scene,
            shape_index: scene
                .shapes
                .iter()
                .enumerate()
                .map(|(s, shape)| (shape.name.as_str(), s))
                .collect(),
            group_set: groups.iter().cloned().collect(),
            groups,
            shape_twin: vec![None; scene.shapes.len()],
            group_twin: HashMap::new(),
            problems: Vec::new(),
            warnings: Vec::new(),
        }
    }

    /// Shape `s`'s sample count.
    fn samples(&self, s: usize) -> usize {
        self.scene.shapes[s].samples.unwrap_or(self.scene.samples)
    }

    /// Whether shapes `a` and `b` can be twins (both closed or both open,
    /// as many samples), else why not.
    fn compatible(&self, a: usize, b: usize) -> Result<(), String> {
        let (x, y) = (&self.scene.shapes[a], &self.scene.shapes[b]);
        if x.closed != y.closed {
            Err(format!(
                "{:?} is {} and {:?} is {}",
                x.name,
                if x.closed { "closed" } else { "open" },
                y.name,
                if y.closed { "closed" } else { "open" }
            ))
        } else if self.samples(a) != self.samples(b) {
            Err(format!(
                "{:?} has {} samples and {:?} has {}",
                x.name,
                self.samples(a),
                y.name,
                self.samples(b)
            ))
        } else {
            Ok(())
        }
    }

    /// Pairs `pairs[i]` = (a, b): two shapes or two groups.
    fn explicit_pair(&mut self, i: usize, a: &String, b: &String) {
        let at = vec![Field("pairs"), Index(i)];
        match (
            self.shape_index.get(a.as_str()),
            self.shape_index.get(b.as_str()),
        ) {
            (Some(&x), Some(&y)) => self.explicit_shape_pair(at, (a, x), (b, y)),
            _ if self.group_set.contains(a.as_str()) && self.group_set.contains(b.as_str()) => {
                if self.group_twin.contains_key(a) || self.group_twin.contains_key(b) {
                    let twice = if self.group_twin.contains_key(a) {
                        a
                    } else {
                        b
                    };
                    self.problems
                        .push(Diagnostic::new(at, format!("{twice:?} is paired twice")));
                } else {
                    self.group_twin.insert(a.clone(), b.clone());
                    self.group_twin.insert(b.clone(), a.clone());
                }
            }
            _ => {
                let unknown = [a, b].into_iter().find(|n| {
                    !self.shape_index.contains_key(n.as_str())
                        && !self.group_set.contains(n.as_str())
                });
                let message = match unknown {
                    Some(n) => format!("pairs: {n:?} is neither a shape nor a group"),
                    None => format!("pairs: {a:?} and {b:?} must be two shapes or two groups"),
                };
                self.problems.push(Diagnostic::new(at, message));
            }
        }
    }

    /// Pairs shapes `a` (index x) and `b` (index y) as `pairs` asks, at `at`.
    fn explicit_shape_pair(
        &mut self,
        at: Vec<super::source_map::PathKey>,
        (a, x): (&String, usize),
        (b, y): (&String, usize),
    ) {
        if self.shape_twin[x].is_some() || self.shape_twin[y].is_some() {
            let twice = if self.shape_twin[x].is_some() { a } else { b };
            self.problems
                .push(Diagnostic::new(at, format!("{twice:?} is paired twice")));
        } else if x == y {
            // Its own mirror, whatever its name says.
            self.shape_twin[x] = Some(x);
        } else if let Err(why) = self.compatible(x, y) {
            self.problems.push(Diagnostic::new(
                at,
                format!("{a:?} and {b:?} cannot be mirror twins: {why}"),
            ));
        } else {
            self.shape_twin[x] = Some(y);
            self.shape_twin[y] = Some(x);
        }
    }

    /// Pairs each group not paired yet with the group of its mirrored
    /// name under its parent's twin, outer first.
    fn pair_groups_by_name(&mut self) {
        for g in &self.groups {
            if self.group_twin.contains_key(g) {
                continue;
            }
            let candidate = match parent_of(g) {
                None => mirrored_segment(g),
                Some((parent, child)) => {
                    let twin_parent = self
                        .group_twin
                        .get(&parent)
                        .cloned()
                        .unwrap_or(parent.clone());
                    match mirrored_segment(&child) {
                        Some(m) => Some(format!("{twin_parent}/{m}")),
                        None if twin_parent != parent => Some(format!("{twin_parent}/{child}")),
                        None => None,
                    }
                }
            };
            if let Some(c) = candidate
                && self.group_set.contains(c.as_str())
                && !self.group_twin.contains_key(&c)
                && c != *g
            {
                self.group_twin.insert(g.clone(), c.clone());
                self.group_twin.insert(c, g.clone());
            }
        }
    }

    /// Pairs the unpaired child groups of paired groups by their order.
    fn pair_child_groups(&mut self) {
        for g in &self.groups {
            let Some(t) = self.group_twin.get(g).cloned() else {
                continue;
            };
            if *g > t {
                continue;
            }
            let children = |p: &str| -> Vec<String> {
                self.groups
                    .iter()
                    .filter(|c| {
                        parent_of(c).is_some_and(|(q, _)| q == p)
                            && !self.group_twin.contains_key(*c)
                    })
                    .cloned()
                    .collect()
            };
            for (a, b) in children(g).into_iter().zip(children(&t)) {
                self.group_twin.insert(a.clone(), b.clone());
                self.group_twin.insert(b, a);
            }
        }
    }

    /// Pairs shapes `a` and `b` found by name or order, or warns why not.
    fn automatic(&mut self, a: usize, b: usize) {
        match self.compatible(a, b) {
            Ok(()) => {
                self.shape_twin[a] = Some(b);
                self.shape_twin[b] = Some(a);
            }
            Err(why) => self.warnings.push(format!(
                "{:?} and {:?} are named as twins but are not paired: {why}",
                self.scene.shapes[a].name, self.scene.shapes[b].name
            )),
        }
    }

    /// Pairs each unpaired shape with the shape of its mirrored name.
    fn pair_shapes_by_name(&mut self) {
        for s in 0..self.scene.shapes.len() {
            if self.shape_twin[s].is_some() {
                continue;
            }
            if let Some(m) = mirrored_name(&self.scene.shapes[s].name)
                && let Some(&t) = self.shape_index.get(m.as_str())
                && t != s
                && self.shape_twin[t].is_none()
            {
                self.automatic(s, t);
            }
        }
    }

    /// Shape `s`'s group path.
    fn group_of(&self, s: usize) -> String {
        self.scene.shapes[s].groups.join("/")
    }

    /// Shape `s`'s name inside its group.
    fn local(&self, s: usize) -> String {
        let (name, group) = (&self.scene.shapes[s].name, self.group_of(s));
        name.strip_prefix(&format!("{group}/"))
            .unwrap_or(name)
            .to_string()
    }

    /// The paired groups, each pair once, in the order of the groups.
    fn paired_groups(&self) -> Vec<(String, String)> {
        let mut paired: Vec<(String, String)> = self
            .group_twin
            .iter()
            .filter(|(a, b)| a < b)
            .map(|(a, b)| (a.clone(), b.clone()))
            .collect();
        paired.sort_by_key(|(a, _)| self.groups.iter().position(|g| g == a));
        paired
    }

    /// The unpaired shapes of group `p`.
    fn members(&self, p: &str) -> Vec<usize> {
        (0..self.scene.shapes.len())
            .filter(|&s| self.group_of(s) == p && self.shape_twin[s].is_none())
            .collect()
    }

    /// Pairs the members of paired groups `g` and `t`: by local name
    /// (mirrored, or equal), then by order; warns of the rest.
    fn pair_members(&mut self, g: &str, t: &str) {
        for a in self.members(g) {
            let name = self.local(a);
            let wanted = mirrored_segment(&name);
            let b = self
                .members(t)
                .into_iter()
                .find(|&b| Some(self.local(b)) == wanted)
                .or_else(|| self.members(t).into_iter().find(|&b| self.local(b) == name));
            if let Some(b) = b {
                self.automatic(a, b);
            }
        }
        for (a, b) in self.members(g).into_iter().zip(self.members(t)) {
            self.automatic(a, b);
        }
        for s in self.members(g).into_iter().chain(self.members(t)) {
            let other = if self.group_of(s) == g { t } else { g };
            self.warnings.push(format!(
                "{:?} has no twin in the paired group {other:?}",
                self.scene.shapes[s].name
            ));
        }
    }

    /// Warns of each shape named as one side left without a twin (outside
    /// paired groups, which warned already).
    fn warn_named_without_twin(&mut self) {
        for (s, twin) in self.shape_twin.iter().enumerate() {
            let name = &self.scene.shapes[s].name;
            let paired_group = self.group_twin.contains_key(&self.group_of(s));
            if twin.is_none()
                && !paired_group
                && let Some(m) = mirrored_name(name)
            {
                let why = if self.shape_index.contains_key(m.as_str()) {
                    format!("{m:?} is paired otherwise")
                } else {
                    format!("no shape {m:?}")
                };
                self.warnings.push(format!(
                    "{name:?} is named as one side but has no twin ({why})"
                ));
            }
        }
    }

    /// The pairing found, the `parts`' twins by their group's, and the
    /// problems.
    fn finish(
        self,
        parts: &[&str],
        paired_groups: Vec<(String, String)>,
    ) -> (Pairing, Vec<Diagnostic>) {
        let part_twins = parts
            .iter()
            .enumerate()
            .map(|(p, path)| {
                self.group_twin
                    .get(*path)
                    .and_then(|t| parts.iter().position(|q| q == t))
                    .unwrap_or(p)
            })
            .collect();
        let twins = MirrorTwins {
            shapes: self
                .shape_twin
                .iter()
                .enumerate()
                .map(|(s, t)| t.unwrap_or(s))
                .collect(),
            parts: part_twins,
            lone: Vec::new(),
        };
        let pairing = Pairing {
            twins,
            group_pairs: paired_groups,
            warnings: self.warnings,
            undecided: self.shape_twin.iter().map(Option::is_none).collect(),
            by_geometry: Vec::new(),
            alone: Vec::new(),
            off_centre: None,
        };
        (pairing, self.problems)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::format::{SCENE_FORMAT_VERSION, ShapeDef, ViewDef};
    use crate::scene::ordered_map::OrderedMap;

    fn scene(shapes: &[(&str, &[&str])], pairs: &[(&str, &str)]) -> SceneDef {
        let shapes = shapes
            .iter()
            .map(|(name, groups)| ShapeDef {
                groups: groups.iter().map(|g| g.to_string()).collect(),
                contours: OrderedMap(vec![("front".into(), "M 0 0 L 1 0 L 0 1 Z".into())]),
                ..ShapeDef::new(*name, "m")
            })
            .collect();
        let text = format!(
            "(version: {SCENE_FORMAT_VERSION}, views: [(name: \"front\", pitch: 0.0, yaw: 0.0)])"
        );
        let mut def: SceneDef = ron::from_str(&text).unwrap();
        def.views = vec![ViewDef {
            name: "front".into(),
            pitch: 0.0,
            yaw: 0.0,
            order: Vec::new(),
            variant_orders: Vec::new(),
        }];
        def.shapes = shapes;
        def.mirror = true;
        def.pairs = pairs
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        def
    }

    #[test]
    fn members_of_paired_groups_pair_by_name_then_by_order_and_pairs_given_win() {
        let def = scene(
            &[
                ("EyeA/ball", &["EyeA"]),
                ("EyeA/dot", &["EyeA"]),
                ("EyeB/ball", &["EyeB"]),
                ("EyeB/spot", &["EyeB"]),
                ("hand_L", &[]),
                ("hand_R", &[]),
                ("Left", &[]),
                ("Right", &[]),
                ("LeftHorn", &[]),
            ],
            &[("EyeA", "EyeB"), ("Left", "Left")],
        );
        let (pairing, problems) = find_pairs(&def, &[]);
        assert!(problems.is_empty(), "{problems:?}");
        // Groups given by hand; ball ↔ ball by name, dot ↔ spot by order.
        assert_eq!(pairing.twins.shapes[..4], [2, 3, 0, 1]);
        assert_eq!(pairing.twins.shape(4), 5, "hand_L ↔ hand_R by name");
        // "Left" was made its own mirror, so "Right" has no twin either.
        assert_eq!(pairing.twins.shape(6), 6);
        assert_eq!(pairing.twins.shape(7), 7);
        assert!(pairing.twins.is_involution());
        let warned = pairing.warnings.join("\n");
        assert!(
            warned.contains("\"LeftHorn\" is named as one side but has no twin"),
            "{warned}"
        );
        assert!(
            warned.contains("\"Right\" is named as one side"),
            "{warned}"
        );
        assert!(!warned.contains("\"Left\" is named"), "{warned}");
        // A name that is neither a shape nor a group is refused, located.
        let bad = scene(&[("a", &[])], &[("a", "nobody")]);
        let (_, problems) = find_pairs(&bad, &[]);
        assert_eq!(problems.len(), 1);
        assert!(
            problems[0]
                .message
                .contains("\"nobody\" is neither a shape nor a group")
        );
    }

    #[test]
    fn side_tokens_are_swapped_as_artists_write_them() {
        for (name, mirrored) in [
            ("LeftEye", "RightEye"),
            ("RightEar", "LeftEar"),
            ("leftEye", "rightEye"),
            ("left_eye", "right_eye"),
            ("eye_left", "eye_right"),
            ("eyeLeft", "eyeRight"),
            ("EYE_LEFT", "EYE_RIGHT"),
            ("arm.L", "arm.R"),
            ("ear_l", "ear_r"),
            ("L_hand", "R_hand"),
            ("eye-r", "eye-l"),
            ("R", "L"),
            ("Left", "Right"),
            ("LeftEye/Iris/pupil", "RightEye/Iris/pupil"),
            ("Head/eye_L/lid", "Head/eye_R/lid"),
        ] {
            assert_eq!(mirrored_name(name).as_deref(), Some(mirrored), "{name}");
        }
        for name in [
            "Cleft",
            "Leftover",
            "Lid",
            "hair",
            "Rim",
            "ArmL",
            "Face/face",
            "bright",
        ] {
            assert_eq!(mirrored_name(name), None, "{name}");
        }
    }
}
