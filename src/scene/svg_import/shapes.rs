//! From elements to the scene: bounds, path data in model units, shapes,
//! their materials and names.

use super::*;
use std::collections::HashSet;

/// The bounding box of elements' control points, in page pixels.
pub(super) fn drawing_bounds<'a>(elements: impl Iterator<Item = &'a Element>) -> (DVec2, DVec2) {
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    for s in elements.flat_map(|e| &e.subpaths) {
        for p in std::iter::once(&s.start).chain(s.segments.iter().flatten()) {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
    }
    if lo.x > hi.x {
        (DVec2::ZERO, DVec2::ZERO)
    } else {
        (lo, hi)
    }
}

/// SVG path data of a subpath in model units (4 decimals), closed with `Z`
/// when the shape is closed (with its closing line when only the subpath is).
pub(super) fn path_data(
    subpath: &Subpath,
    closed: bool,
    to_model: impl Fn(DVec2) -> DVec2,
) -> String {
    let mut data = String::new();
    let put = |p: DVec2, data: &mut String| {
        let p = to_model(p);
        let _ = write!(data, " {} {}", number(p.x), number(p.y));
    };
    data.push('M');
    put(subpath.start, &mut data);
    for segment in &subpath.segments {
        data.push_str(match segment.len() {
            1 => " L",
            2 => " Q",
            _ => " C",
        });
        for p in segment {
            put(*p, &mut data);
        }
    }
    if closed {
        data.push_str(" Z");
    } else if subpath.closed
        && let Some(last) = subpath.segments.last().and_then(|s| s.last())
        && *last != subpath.start
    {
        // A closed outline of a shape that is open elsewhere: its closing
        // line drawn, so its stroke goes all round as in the file.
        data.push_str(" L");
        put(subpath.start, &mut data);
    }
    data
}

pub(super) fn number(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// A new shape for `element`: a region, a filled open path or a stroke;
/// its outline in model units (`scale` model units per page pixel), so that
/// it scales with the drawing as in SVG.
pub(super) fn new_shape(
    name: String,
    element: &Element,
    kind: SubpathKind,
    scale: f64,
    materials: &mut Vec<MaterialDef>,
) -> ShapeDef {
    let style = &element.style;
    // Outline-only and open shapes take their stroke colour as material.
    let stroke = style.stroke.map(|(c, _)| c);
    let base = match kind {
        SubpathKind::Region | SubpathKind::OpenFilled if style.fill.is_some() => style.fill,
        _ => stroke.or(style.fill),
    };
    let base = base.unwrap_or(Color::BLACK);
    let material = material_for(base, materials);
    let closed = kind == SubpathKind::Region;
    ShapeDef {
        closed,
        filled: style.fill.is_some() || !closed,
        open_fill: kind == SubpathKind::OpenFilled,
        fill_rule: style.fill_rule,
        outline: style.stroke.map(|(color, width)| OutlineDef {
            width: if width > 0.0 { width * scale } else { scale },
            color,
            units: StrokeUnits::Model,
        }),
        groups: element.groups.clone(),
        ..ShapeDef::new(name, material)
    }
}

/// The material of `color`, added with a readable name if new.
pub(super) fn material_for(color: Color, materials: &mut Vec<MaterialDef>) -> String {
    if let Some(m) = materials.iter().find(|m| m.base_color == color) {
        return m.name.clone();
    }
    let base = nearest_color_name(color);
    let mut names: HashSet<String> = materials.iter().map(|m| m.name.clone()).collect();
    let name = unique_name(base.to_string(), &mut names);
    materials.push(MaterialDef {
        name: name.clone(),
        base_color: color,
        effect: Default::default(),
    });
    name
}

/// `base`, or `base_2`, `base_3`, … so that it is not in `used`; records it.
pub(super) fn unique_name(base: String, used: &mut HashSet<String>) -> String {
    let mut name = base.clone();
    let mut n = 1;
    while used.contains(&name) {
        n += 1;
        name = if base.contains('#') {
            format!("{base}.{n}")
        } else {
            format!("{base}_{n}")
        };
    }
    used.insert(name.clone());
    name
}

/// The nearest of a few basic colour names (RGB distance).
pub(super) fn nearest_color_name(color: Color) -> &'static str {
    const NAMES: &[(&str, [u8; 3])] = &[
        ("black", [0, 0, 0]),
        ("dark_gray", [64, 64, 64]),
        ("gray", [128, 128, 128]),
        ("light_gray", [192, 192, 192]),
        ("white", [255, 255, 255]),
        ("dark_red", [128, 0, 0]),
        ("red", [220, 30, 30]),
        ("pink", [255, 170, 190]),
        ("brown", [130, 75, 35]),
        ("orange", [250, 140, 20]),
        ("tan", [210, 180, 140]),
        ("beige", [240, 225, 190]),
        ("yellow", [250, 220, 40]),
        ("olive", [128, 128, 0]),
        ("dark_green", [30, 90, 30]),
        ("green", [60, 160, 60]),
        ("light_green", [150, 220, 120]),
        ("teal", [0, 128, 128]),
        ("cyan", [40, 200, 220]),
        ("light_blue", [150, 200, 240]),
        ("blue", [40, 80, 220]),
        ("navy", [20, 30, 110]),
        ("purple", [120, 50, 160]),
        ("magenta", [220, 50, 200]),
    ];
    let d = |c: [u8; 3]| {
        let (r, g, b) = (
            c[0] as i32 - color.r as i32,
            c[1] as i32 - color.g as i32,
            c[2] as i32 - color.b as i32,
        );
        r * r + g * g + b * b
    };
    NAMES
        .iter()
        .min_by_key(|(_, c)| d(*c))
        .map_or("colour", |(n, _)| n)
}

pub(super) fn describe(element: &Element) -> String {
    match (&element.label, element.id.is_empty()) {
        (Some(label), _) => format!("element {label:?}"),
        (None, false) => format!("element id {:?}", element.id),
        (None, true) => "an element without id".to_string(),
    }
}
