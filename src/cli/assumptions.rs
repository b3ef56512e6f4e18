//! What a scene leaves to Relief, said in a few lines: its mirror twins,
//! its expression parameters and where it can be turned (printed by
//! `relief check` and `relief import-svg`).

use crate::scene::LoadedScene;
use crate::scene::format::{RangeDef, SceneDef};
use crate::scene::mirror_pairs::Pairing;
use crate::scene::range::{describe_range, orientation_range};

/// The summary lines, and the warnings (without their `warning:`).
pub fn assumptions(loaded: &LoadedScene) -> (Vec<String>, Vec<String>) {
    let def = &loaded.def;
    let mut lines = Vec::new();
    let mut warnings = Vec::new();
    if let Some(pairing) = &loaded.parsed.pairing {
        lines.extend(mirror_lines(def, pairing));
        warnings.extend(pairing.warnings.iter().cloned());
        warnings.extend(pairing.off_centre.iter().cloned());
    } else {
        lines.extend(mirror_off_line(def));
    }
    lines.extend(parameter_lines(def));
    lines.push(range_line(def));
    (lines, warnings)
}

/// `mirror: left/right symmetric, N twin pairs …` and the twins: groups,
/// shapes paired by name, by geometry, and those alone.
fn mirror_lines(def: &SceneDef, pairing: &Pairing) -> Vec<String> {
    let mut lines = Vec::new();
    let pairs = pairing.shape_pairs(def);
    let alone = pairing.alone.len();
    let unpaired = def.shapes.len() - 2 * pairs.len() - alone;
    let by_geometry = if pairing.by_geometry.is_empty() {
        String::new()
    } else {
        format!(" ({} by geometry)", pairing.by_geometry.len())
    };
    let alone_count = if alone == 0 {
        String::new()
    } else {
        format!(", {alone} alone")
    };
    lines.push(format!(
        "mirror: left/right symmetric, {} twin pairs{by_geometry}, {unpaired} shapes their own mirror{alone_count}",
        pairs.len()
    ));
    if !pairing.group_pairs.is_empty() {
        let groups: Vec<String> = pairing
            .group_pairs
            .iter()
            .map(|(a, b)| format!("{a} ↔ {b}"))
            .collect();
        lines.push(format!("  groups: {}", groups.join(", ")));
    }
    let geometric = |a: &str, b: &str| {
        pairing.by_geometry.iter().any(|&(x, y)| {
            let (x, y) = (def.shapes[x].name.as_str(), def.shapes[y].name.as_str());
            (x, y) == (a, b) || (y, x) == (a, b)
        })
    };
    let named: Vec<String> = pairs
        .iter()
        .filter(|(a, b)| !geometric(a, b))
        .map(|(a, b)| format!("{a} ↔ {b}"))
        .collect();
    if !named.is_empty() {
        lines.push(format!("  shapes: {}", named.join(", ")));
    }
    lines.extend(geometry_and_alone_lines(def, pairing));
    lines
}

/// The twins found by geometry and the shapes left alone, a line each when any.
fn geometry_and_alone_lines(def: &SceneDef, pairing: &Pairing) -> Vec<String> {
    let mut lines = Vec::new();
    let found: Vec<String> = pairing
        .by_geometry
        .iter()
        .map(|&(a, b)| format!("{} ↔ {}", def.shapes[a].name, def.shapes[b].name))
        .collect();
    if !found.is_empty() {
        lines.push(format!(
            "  paired by geometry (their mirrored drawings match): {}",
            found.join(", ")
        ));
    }
    let lone: Vec<&str> = pairing
        .alone
        .iter()
        .map(|&s| def.shapes[s].name.as_str())
        .collect();
    if !lone.is_empty() {
        lines.push(format!(
            "  alone (no mirror image; kept on their side, turned as their own drawings say): {}",
            lone.join(", ")
        ));
    }
    lines
}

/// Without a mirror: a hint when some shapes are named as left or right.
fn mirror_off_line(def: &SceneDef) -> Option<String> {
    let sided: Vec<&str> = def
        .shapes
        .iter()
        .map(|s| s.name.as_str())
        .filter(|n| crate::scene::mirror_pairs::mirrored_name(n).is_some())
        .collect();
    (!sided.is_empty()).then(|| {
        format!(
            "mirror: off, though {} shapes are named as left or right (e.g. {:?}); `mirror: true` (import-svg --mirror) lets one drawn side serve both",
            sided.len(),
            sided[0]
        )
    })
}

/// `range: …`: where the scene can be turned, and what sets it.
fn range_line(def: &SceneDef) -> String {
    format!(
        "range: {} ({})",
        describe_range(&orientation_range(def)),
        match &def.range {
            RangeDef::Drawn { margin } => {
                format!(
                    "the drawn views{} and {margin}°",
                    if def.mirror { ", their mirrors" } else { "" }
                )
            }
            RangeDef::Everywhere => "everywhere".to_string(),
            RangeDef::Limits { .. } => "the scene's limits".to_string(),
        }
    )
}

/// `parameters: mouth_open 0…1 (keys 1), mouth 0…6 (A=1, B=2, …)`, and
/// where the variants are drawn and where they are carried.
fn parameter_lines(def: &SceneDef) -> Vec<String> {
    if def.parameters.is_empty() {
        return Vec::new();
    }
    let described: Vec<String> = def
        .parameters
        .iter()
        .map(|p| {
            let keys = if p.names.is_empty() {
                let keys: Vec<String> = p.keys.iter().map(|k| k.to_string()).collect();
                format!("keys {}", keys.join(", "))
            } else {
                let names: Vec<String> = p.names.iter().map(|(n, v)| format!("{n}={v}")).collect();
                names.join(", ")
            };
            format!("{} {}…{} ({keys})", p.name, p.min, p.max)
        })
        .collect();
    let mut lines = vec![format!("parameters: {}", described.join("; "))];
    for p in &def.parameters {
        let mut drawn: Vec<&str> = def
            .shapes
            .iter()
            .flat_map(|s| &s.variants)
            .filter(|v| v.at.get(&p.name).is_some())
            .map(|v| v.view.as_str())
            .collect();
        drawn.sort_unstable();
        drawn.dedup();
        let carried: Vec<&str> = def
            .views
            .iter()
            .map(|v| v.name.as_str())
            .filter(|v| !drawn.contains(v))
            .collect();
        let count = def
            .shapes
            .iter()
            .flat_map(|s| &s.variants)
            .filter(|v| v.at.get(&p.name).is_some())
            .count();
        lines.push(format!(
            "  {}: {count} variant drawings in {}{}",
            p.name,
            if drawn.is_empty() {
                "no view".to_string()
            } else {
                drawn.join(", ")
            },
            if carried.is_empty() || drawn.is_empty() {
                String::new()
            } else {
                format!(
                    "; carried to {} from the nearest drawn view",
                    carried.join(", ")
                )
            }
        ));
    }
    lines
}
