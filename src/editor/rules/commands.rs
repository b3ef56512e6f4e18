//! Edits of the artist's controls: overlap and visibility rules and their
//! regions on the pitch–yaw map, complementary sets, boolean expressions,
//! anchors on and off; and keeping them true when shapes are renamed or
//! deleted.

use crate::editor::edit_error::EditError;
use crate::math::orientation::Orientation;
use crate::scene::SceneDef;
use crate::scene::format::{BooleanDef, OverlapDef, RegionDef, VisibilityDef};

/// A rule of the scene, by its list and index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RuleRef {
    /// `overlaps[i]`.
    Overlap(usize),
    /// `visibility[i]`.
    Visibility(usize),
}

/// Degrees from the current orientation to each side of a new rule's square region.
pub const NEW_REGION_HALF_SIDE: f64 = 20.0;

/// A square region of half-side [`NEW_REGION_HALF_SIDE`] degrees around `o`
/// (kept within the poles), counter-clockwise on the map.
pub fn region_around(o: Orientation) -> RegionDef {
    let o = o.normalized();
    let (yaw, pitch) = (o.yaw.to_degrees(), o.pitch.to_degrees());
    let h = NEW_REGION_HALF_SIDE;
    // Against a pole the square keeps its full height, up to the pole.
    let lo = (pitch - h).clamp(-90.0, 90.0 - 2.0 * h);
    let hi = lo + 2.0 * h;
    RegionDef::Polygon(vec![
        (yaw - h, lo),
        (yaw + h, lo),
        (yaw + h, hi),
        (yaw - h, hi),
    ])
}

fn target_exists(scene: &SceneDef, name: &str) -> bool {
    scene.shapes.iter().any(|s| s.name == name)
        || scene
            .shapes
            .iter()
            .any(|s| (1..=s.groups.len()).any(|d| s.groups[..d].join("/") == name))
}

fn require_target(scene: &SceneDef, name: &str) -> Result<(), EditError> {
    if target_exists(scene, name) {
        Ok(())
    } else {
        Err(EditError::no_such("shape or group", name))
    }
}

/// Adds "`above` over `below`" in a square around `around`; returns the rule.
pub fn add_overlap(
    scene: &mut SceneDef,
    above: &str,
    below: &str,
    around: Orientation,
) -> Result<RuleRef, EditError> {
    require_target(scene, above)?;
    require_target(scene, below)?;
    if above == below {
        return Err(EditError::Refused(format!(
            "{above:?} cannot be above itself: select two shapes"
        )));
    }
    scene.overlaps.push(OverlapDef {
        above: above.to_string(),
        below: below.to_string(),
        region: region_around(around),
    });
    Ok(RuleRef::Overlap(scene.overlaps.len() - 1))
}

/// Adds "`target` shown (or hidden) in a square around `around`".
pub fn add_visibility(
    scene: &mut SceneDef,
    target: &str,
    shown: bool,
    around: Orientation,
) -> Result<RuleRef, EditError> {
    require_target(scene, target)?;
    let (target, region) = (target.to_string(), region_around(around));
    scene.visibility.push(if shown {
        VisibilityDef::Shown { target, region }
    } else {
        VisibilityDef::Hidden { target, region }
    });
    Ok(RuleRef::Visibility(scene.visibility.len() - 1))
}

/// Makes `members` (shapes or groups) a complementary set.
pub fn add_complementary(scene: &mut SceneDef, members: &[String]) -> Result<(), EditError> {
    if members.len() < 2 {
        return Err(EditError::Refused(
            "a complementary set needs two members or more: select them".into(),
        ));
    }
    for m in members {
        require_target(scene, m)?;
    }
    scene.complementary.push(members.to_vec());
    Ok(())
}

/// Deletes complementary set `index`.
pub fn delete_complementary(scene: &mut SceneDef, index: usize) -> Result<(), EditError> {
    if index >= scene.complementary.len() {
        return Err(EditError::no_such("complementary set", index.to_string()));
    }
    scene.complementary.remove(index);
    Ok(())
}

/// The region of `rule`.
pub fn region_of(scene: &SceneDef, rule: RuleRef) -> Option<&RegionDef> {
    match rule {
        RuleRef::Overlap(i) => scene.overlaps.get(i).map(|r| &r.region),
        RuleRef::Visibility(i) => scene.visibility.get(i).map(|r| match r {
            VisibilityDef::Shown { region, .. } | VisibilityDef::Hidden { region, .. } => region,
        }),
    }
}

fn region_mut(scene: &mut SceneDef, rule: RuleRef) -> Result<&mut RegionDef, EditError> {
    let found = match rule {
        RuleRef::Overlap(i) => scene.overlaps.get_mut(i).map(|r| &mut r.region),
        RuleRef::Visibility(i) => scene.visibility.get_mut(i).map(|r| match r {
            VisibilityDef::Shown { region, .. } | VisibilityDef::Hidden { region, .. } => region,
        }),
    };
    found.ok_or_else(|| EditError::no_such("rule", format!("{rule:?}")))
}

fn vertices_mut(scene: &mut SceneDef, rule: RuleRef) -> Result<&mut Vec<(f64, f64)>, EditError> {
    match region_mut(scene, rule)? {
        RegionDef::Polygon(v) => Ok(v),
        RegionDef::Everywhere => Err(EditError::Refused(
            "the rule holds everywhere: give it a region first".into(),
        )),
    }
}

fn check_vertex((yaw, pitch): (f64, f64)) -> Result<(f64, f64), EditError> {
    if !yaw.is_finite() || !pitch.is_finite() {
        return Err(EditError::BadValue(format!(
            "a region vertex ({yaw}, {pitch}) must be finite"
        )));
    }
    Ok((yaw, pitch.clamp(-90.0, 90.0)))
}

/// Moves vertex `k` of `rule`'s region to (yaw, pitch) degrees (pitch held within ±90°).
pub fn move_region_vertex(
    scene: &mut SceneDef,
    rule: RuleRef,
    k: usize,
    to: (f64, f64),
) -> Result<(), EditError> {
    let to = check_vertex(to)?;
    let vertices = vertices_mut(scene, rule)?;
    let slot = vertices
        .get_mut(k)
        .ok_or_else(|| EditError::no_such("region vertex", k.to_string()))?;
    *slot = to;
    Ok(())
}

/// Inserts a vertex at (yaw, pitch) after vertex `k` of `rule`'s region.
pub fn insert_region_vertex(
    scene: &mut SceneDef,
    rule: RuleRef,
    k: usize,
    at: (f64, f64),
) -> Result<(), EditError> {
    let at = check_vertex(at)?;
    let vertices = vertices_mut(scene, rule)?;
    if k >= vertices.len() {
        return Err(EditError::no_such("region vertex", k.to_string()));
    }
    vertices.insert(k + 1, at);
    Ok(())
}

/// Deletes vertex `k` of `rule`'s region (a polygon keeps three).
pub fn delete_region_vertex(
    scene: &mut SceneDef,
    rule: RuleRef,
    k: usize,
) -> Result<(), EditError> {
    let vertices = vertices_mut(scene, rule)?;
    if vertices.len() <= 3 {
        return Err(EditError::Refused(
            "a region keeps at least three vertices (delete the rule instead)".into(),
        ));
    }
    if k >= vertices.len() {
        return Err(EditError::no_such("region vertex", k.to_string()));
    }
    vertices.remove(k);
    Ok(())
}

/// Makes `rule` hold everywhere, or in a square around `around` again.
pub fn set_region_everywhere(
    scene: &mut SceneDef,
    rule: RuleRef,
    everywhere: bool,
    around: Orientation,
) -> Result<(), EditError> {
    *region_mut(scene, rule)? = if everywhere {
        RegionDef::Everywhere
    } else {
        region_around(around)
    };
    Ok(())
}

/// Deletes `rule`.
pub fn delete_rule(scene: &mut SceneDef, rule: RuleRef) -> Result<(), EditError> {
    region_mut(scene, rule)?;
    match rule {
        RuleRef::Overlap(i) => drop(scene.overlaps.remove(i)),
        RuleRef::Visibility(i) => drop(scene.visibility.remove(i)),
    }
    Ok(())
}

/// Turns the 3D anchor of `names` on or off.
pub fn set_anchored(
    scene: &mut SceneDef,
    names: &[String],
    anchored: bool,
) -> Result<(), EditError> {
    if names.is_empty() {
        return Err(EditError::Refused("select the shapes first".into()));
    }
    for n in names {
        if !scene.shapes.iter().any(|s| &s.name == n) {
            return Err(EditError::no_such("shape", n.clone()));
        }
    }
    for s in scene.shapes.iter_mut().filter(|s| names.contains(&s.name)) {
        s.anchored = anchored;
    }
    Ok(())
}

/// Sets `shape`'s boolean expression from its RON text (`Intersection([Shape("a"),
/// Shape("b")])`; empty: none). The scene's checks then refuse unknown or open operands.
pub fn set_boolean(scene: &mut SceneDef, shape: &str, text: &str) -> Result<(), EditError> {
    let boolean = if text.trim().is_empty() {
        None
    } else {
        Some(ron::from_str::<BooleanDef>(text.trim()).map_err(|e| {
            EditError::BadValue(format!(
                "{e} (write e.g. Intersection([Shape(\"{shape}\"), Shape(\"mouth\")]))"
            ))
        })?)
    };
    let s = scene
        .shapes
        .iter_mut()
        .find(|s| s.name == shape)
        .ok_or_else(|| EditError::no_such("shape", shape))?;
    s.boolean = boolean;
    Ok(())
}

/// A shape's boolean expression as the panel shows it (one line of RON).
pub fn boolean_text(boolean: &Option<BooleanDef>) -> String {
    boolean
        .as_ref()
        .and_then(|b| ron::to_string(b).ok())
        .unwrap_or_default()
}

/// Renames shape (or group path) `old` to `new` in every rule and expression.
pub fn rename_in_rules(scene: &mut SceneDef, old: &str, new: &str) {
    let fix = |name: &mut String| {
        if name == old {
            *name = new.to_string();
        }
    };
    for o in &mut scene.overlaps {
        fix(&mut o.above);
        fix(&mut o.below);
    }
    for v in &mut scene.visibility {
        match v {
            VisibilityDef::Shown { target, .. } | VisibilityDef::Hidden { target, .. } => {
                fix(target)
            }
        }
    }
    for set in &mut scene.complementary {
        set.iter_mut().for_each(fix);
    }
    fn rename(b: &mut BooleanDef, old: &str, new: &str) {
        match b {
            BooleanDef::Shape(n) => {
                if n == old {
                    *n = new.to_string();
                }
            }
            BooleanDef::Intersection(all) | BooleanDef::Union(all) => {
                all.iter_mut().for_each(|e| rename(e, old, new))
            }
            BooleanDef::Difference(a, b) => {
                rename(a, old, new);
                rename(b, old, new);
            }
        }
    }
    for s in &mut scene.shapes {
        if let Some(b) = &mut s.boolean {
            rename(b, old, new);
        }
    }
}

/// Drops what names a target that no longer exists: rules about it, its
/// place in complementary sets (a set left with one member goes), and
/// boolean expressions reading it.
pub fn prune_rules(scene: &mut SceneDef) {
    let exists = |scene: &SceneDef, n: &str| target_exists(scene, n);
    let snapshot = scene.clone();
    scene
        .overlaps
        .retain(|o| exists(&snapshot, &o.above) && exists(&snapshot, &o.below));
    scene.visibility.retain(|v| match v {
        VisibilityDef::Shown { target, .. } | VisibilityDef::Hidden { target, .. } => {
            exists(&snapshot, target)
        }
    });
    for set in &mut scene.complementary {
        set.retain(|m| exists(&snapshot, m));
    }
    scene.complementary.retain(|set| set.len() >= 2);
    fn reads_missing(b: &BooleanDef, scene: &SceneDef) -> bool {
        match b {
            BooleanDef::Shape(n) => !scene.shapes.iter().any(|s| &s.name == n),
            BooleanDef::Intersection(all) | BooleanDef::Union(all) => {
                all.iter().any(|e| reads_missing(e, scene))
            }
            BooleanDef::Difference(a, b) => reads_missing(a, scene) || reads_missing(b, scene),
        }
    }
    for s in &mut scene.shapes {
        if s.boolean
            .as_ref()
            .is_some_and(|b| reads_missing(b, &snapshot))
        {
            s.boolean = None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::parse_scene;

    fn scene() -> SceneDef {
        let text = r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0)],
            materials: [(name: "m", base_color: "#ffffff")],
            shapes: [
                (name: "a", material: "m", contours: {"front": "M0 0 L1 0 L0 1 Z"}),
                (name: "b", material: "m", contours: {"front": "M0 0 L2 0 L0 2 Z"}, groups: ["G"]),
            ])"##;
        parse_scene(text, "rules.scene.ron").unwrap().def
    }

    fn valid(s: &SceneDef) {
        let text = crate::scene::scene_to_ron(s).unwrap();
        if let Err(e) = parse_scene(&text, "edited.scene.ron") {
            panic!("{e}\n{text}");
        }
    }

    #[test]
    fn a_new_rule_gets_a_square_around_the_orientation_and_its_vertices_edit() {
        let mut s = scene();
        let rule = add_overlap(&mut s, "a", "G", Orientation::from_degrees(80.0, 170.0)).unwrap();
        let Some(RegionDef::Polygon(v)) = region_of(&s, rule) else {
            panic!("a polygon")
        };
        // Against the pole the square keeps its height; across the seam its yaws pass 180.
        assert_eq!(v[0], (150.0, 50.0));
        assert_eq!(v[2], (190.0, 90.0));
        valid(&s);
        move_region_vertex(&mut s, rule, 1, (200.0, 40.0)).unwrap();
        insert_region_vertex(&mut s, rule, 1, (210.0, 70.0)).unwrap();
        assert_eq!(
            s.overlaps[0].region,
            RegionDef::Polygon(vec![
                (150.0, 50.0),
                (200.0, 40.0),
                (210.0, 70.0),
                (190.0, 90.0),
                (150.0, 90.0),
            ])
        );
        delete_region_vertex(&mut s, rule, 2).unwrap();
        delete_region_vertex(&mut s, rule, 0).unwrap();
        assert!(
            delete_region_vertex(&mut s, rule, 0).is_err(),
            "three vertices stay"
        );
        assert!(move_region_vertex(&mut s, rule, 0, (f64::NAN, 0.0)).is_err());
        valid(&s);
        set_region_everywhere(&mut s, rule, true, Orientation::FRONT).unwrap();
        assert_eq!(s.overlaps[0].region, RegionDef::Everywhere);
        assert!(move_region_vertex(&mut s, rule, 0, (0.0, 0.0)).is_err());
        delete_rule(&mut s, rule).unwrap();
        assert!(s.overlaps.is_empty());
    }

    #[test]
    fn visibility_complementary_anchors_and_booleans_edit_and_refuse_nonsense() {
        let mut s = scene();
        assert!(add_overlap(&mut s, "a", "a", Orientation::FRONT).is_err());
        assert!(add_visibility(&mut s, "nose", true, Orientation::FRONT).is_err());
        add_visibility(&mut s, "a", true, Orientation::FRONT).unwrap();
        assert!(matches!(s.visibility[0], VisibilityDef::Shown { .. }));
        assert!(add_complementary(&mut s, &["a".into()]).is_err());
        add_complementary(&mut s, &["a".into(), "G".into()]).unwrap();
        set_anchored(&mut s, &["b".into()], false).unwrap();
        assert!(!s.shapes[1].anchored);
        set_boolean(&mut s, "a", r#"Intersection([Shape("a"), Shape("b")])"#).unwrap();
        assert_eq!(
            boolean_text(&s.shapes[0].boolean),
            r#"Intersection([Shape("a"),Shape("b")])"#
        );
        assert!(set_boolean(&mut s, "a", "Intersection([").is_err());
        // Renaming follows into every rule; deleting prunes them.
        crate::editor::shapes::commands::rename_shape(&mut s, "b", "c").unwrap();
        assert_eq!(
            boolean_text(&s.shapes[0].boolean),
            r#"Intersection([Shape("a"),Shape("c")])"#
        );
        crate::editor::shapes::commands::delete_shapes(&mut s, &["a".into()]).unwrap();
        assert!(s.visibility.is_empty() && s.complementary.is_empty());
        valid(&s);
        set_boolean(&mut s, "c", "").unwrap();
        assert_eq!(s.shapes[0].boolean, None);
    }
}
