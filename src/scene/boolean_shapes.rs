//! Shapes' boolean expressions (`boolean` in the file), checked and resolved
//! to shape indices.
//!
//! An operand names a closed, filled shape; its region is that shape's own
//! posed contour (never its own boolean region, so expressions cannot
//! depend on each other in a loop). Lists take at least one operand.

use super::diagnostic::Diagnostic;
use super::format::{BooleanDef, SceneDef};
use super::source_map::PathKey::{Field, Index};
use crate::math::boolean_region::BooleanExpr;
use std::collections::HashMap;

/// Deepest nesting of an expression (a file cannot overflow the stack).
pub const MAX_BOOLEAN_DEPTH: usize = 32;

/// Each shape's resolved expression (same order as the shapes), with a
/// problem for each unknown or unsuitable operand.
pub fn resolve_booleans(scene: &SceneDef) -> (Vec<Option<BooleanExpr>>, Vec<Diagnostic>) {
    let mut index_of: HashMap<&str, usize> = HashMap::new();
    for (s, shape) in scene.shapes.iter().enumerate() {
        index_of.entry(shape.name.as_str()).or_insert(s);
    }
    let mut problems = Vec::new();
    let resolved = scene
        .shapes
        .iter()
        .enumerate()
        .map(|(s, shape)| {
            let def = shape.boolean.as_ref()?;
            let at = vec![Field("shapes"), Index(s), Field("boolean")];
            let mut report = |message: String| {
                problems.push(Diagnostic::new(
                    at.clone(),
                    format!("shape {:?}, boolean: {message}", shape.name),
                ))
            };
            resolve(def, scene, &index_of, 0, &mut report)
        })
        .collect();
    (resolved, problems)
}

fn resolve(
    def: &BooleanDef,
    scene: &SceneDef,
    index_of: &HashMap<&str, usize>,
    depth: usize,
    report: &mut dyn FnMut(String),
) -> Option<BooleanExpr> {
    if depth > MAX_BOOLEAN_DEPTH {
        report(format!("nested deeper than {MAX_BOOLEAN_DEPTH} levels"));
        return None;
    }
    let list = |all: &[BooleanDef], what: &str, report: &mut dyn FnMut(String)| {
        if all.is_empty() {
            report(format!("{what} needs at least one operand"));
            return None;
        }
        let mut out = Vec::with_capacity(all.len());
        for d in all {
            out.push(resolve(d, scene, index_of, depth + 1, report)?);
        }
        Some(out)
    };
    match def {
        BooleanDef::Shape(name) => {
            let Some(&s) = index_of.get(name.as_str()) else {
                report(format!("{name:?} is not a shape of this scene"));
                return None;
            };
            let operand = &scene.shapes[s];
            if !operand.closed {
                report(format!(
                    "{name:?} is an open stroke; only closed shapes have a region"
                ));
                return None;
            }
            Some(BooleanExpr::Shape(s))
        }
        BooleanDef::Intersection(all) => {
            list(all, "Intersection", report).map(BooleanExpr::Intersection)
        }
        BooleanDef::Union(all) => list(all, "Union", report).map(BooleanExpr::Union),
        BooleanDef::Difference(a, b) => {
            let a = resolve(a, scene, index_of, depth + 1, report)?;
            let b = resolve(b, scene, index_of, depth + 1, report)?;
            Some(BooleanExpr::Difference(Box::new(a), Box::new(b)))
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::scene::file::parse_scene;

    fn parse(boolean: &str) -> Result<Option<crate::math::boolean_region::BooleanExpr>, String> {
        let text = format!(
            r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0)],
            materials: [(name: "m", base_color: "#ffffff")],
            shapes: [
                (name: "tongue", material: "m", contours: {{"front": "M0 0 L1 0 L0 1 Z"}}, boolean: {boolean}),
                (name: "mouth", material: "m", contours: {{"front": "M0 0 L2 0 L0 2 Z"}}),
                (name: "line", material: "m", closed: false, contours: {{"front": "M0 0 L2 0"}}),
            ])"##
        );
        parse_scene(&text, "b.scene.ron")
            .map(|l| l.parsed.shapes[0].boolean.clone())
            .map_err(|e| e.to_string())
    }

    #[test]
    fn names_resolve_and_mistakes_are_named() {
        use crate::math::boolean_region::BooleanExpr::*;
        assert_eq!(
            parse(r#"Some(Intersection([Shape("tongue"), Shape("mouth")]))"#),
            Ok(Some(Intersection(vec![Shape(0), Shape(1)])))
        );
        let e = parse(r#"Some(Difference(Shape("tongue"), Shape("lips")))"#).unwrap_err();
        assert!(
            e.contains("b.scene.ron:5:")
                && e.contains(r#"shape "tongue", boolean: "lips" is not a shape"#),
            "{e}"
        );
        let e = parse(r#"Some(Union([Shape("line")]))"#).unwrap_err();
        assert!(e.contains("open stroke"), "{e}");
        let e = parse(r#"Some(Union([]))"#).unwrap_err();
        assert!(e.contains("Union needs at least one operand"), "{e}");
    }
}
