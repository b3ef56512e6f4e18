//! A posed model as an SVG picture: each visible shape a filled path (open
//! strokes as lines; a boolean shape its region, one subpath per contour)
//! in its material's base colour, back to front, with its outline. Model units, y up, mapped to a `width`-pixel-wide image.

use super::format::{FillRule, SceneDef};
use crate::math::DVec2;
use crate::math::polygon::bounding_box;
use crate::math::pose::ModelPose;
use std::fmt::Write;

/// Empty border around the model, as a fraction of its larger side.
pub const MARGIN: f64 = 0.05;

/// Writes `pose` of `scene` as an SVG document `width` pixels wide (the
/// height follows the model's aspect), on `background` (`None`: transparent).
pub fn pose_to_svg(
    scene: &SceneDef,
    pose: &ModelPose,
    width: u32,
    background: Option<&str>,
) -> String {
    let visible: Vec<&[DVec2]> = pose
        .draw_order
        .iter()
        .map(|&s| pose.shapes[s].points.as_slice())
        .collect();
    let all: Vec<DVec2> = visible.iter().flat_map(|p| p.iter().copied()).collect();
    let (lo, hi) = bounding_box(&all).unwrap_or((DVec2::splat(-1.0), DVec2::splat(1.0)));
    let margin = MARGIN * (hi - lo).max_element().max(1e-9);
    let (lo, hi) = (lo - DVec2::splat(margin), hi + DVec2::splat(margin));
    let size = hi - lo;
    let height = (width as f64 * size.y / size.x).round().max(1.0) as u32;
    // Stroke widths are given in pixels; the drawing is in model units.
    let units_per_pixel = size.x / width as f64;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="{} {} {} {}">"#,
        fmt(lo.x),
        fmt(-hi.y),
        fmt(size.x),
        fmt(size.y)
    );
    if let Some(color) = background {
        let _ = writeln!(
            svg,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{color}"/>"#,
            fmt(lo.x),
            fmt(-hi.y),
            fmt(size.x),
            fmt(size.y)
        );
    }
    for &s in &pose.draw_order {
        let shape = &scene.shapes[s];
        let color = scene
            .materials
            .iter()
            .find(|m| m.name == shape.material)
            .map_or("#808080".to_string(), |m| m.base_color.to_string());
        let mut d = String::new();
        let region = pose.regions.get(s).and_then(Option::as_ref);
        let own = [pose.shapes[s].points.clone()];
        let contours: &[Vec<DVec2>] = region.map_or(&own, |r| r.as_slice());
        for (k, contour) in contours.iter().enumerate() {
            for (i, p) in contour.iter().enumerate() {
                let _ = write!(
                    d,
                    "{}{} {} ",
                    if i == 0 { "M" } else { "L" },
                    fmt(p.x),
                    fmt(-p.y)
                );
            }
            if region.is_some() && k + 1 < contours.len() {
                d.push_str("Z ");
            }
        }
        let (fill, mut stroke) = if shape.closed {
            d.push('Z');
            let fill = if shape.filled {
                color.clone()
            } else {
                "none".to_string()
            };
            (fill, String::new())
        } else {
            (
                "none".to_string(),
                format!(
                    r#" stroke="{color}" stroke-width="{}""#,
                    fmt(2.0 * units_per_pixel)
                ),
            )
        };
        if let Some(outline) = &shape.outline {
            stroke = format!(
                r#" stroke="{}" stroke-width="{}""#,
                outline.color,
                fmt(outline.width * units_per_pixel)
            );
        }
        if shape.fill_rule == FillRule::EvenOdd && region.is_none() {
            stroke.push_str(r#" fill-rule="evenodd""#);
        }
        // A shape an expression reveals fades in.
        let opacity = pose.shapes[s].opacity;
        if opacity < 1.0 {
            let _ = write!(stroke, r#" opacity="{}""#, fmt(opacity));
        }
        let _ = writeln!(
            svg,
            r#"<path id="{}" d="{}" fill="{fill}"{stroke} stroke-linejoin="round"/>"#,
            xml_escape(&shape.name),
            d.trim_end()
        );
    }
    svg.push_str("</svg>\n");
    svg
}

fn fmt(x: f64) -> String {
    let s = format!("{x:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

fn xml_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;
    use crate::scene::parse_scene;

    const SCENE: &str = r##"(
        version: 1,
        samples: 8,
        views: [(name: "front", pitch: 0.0, yaw: 0.0)],
        materials: [(name: "red", base_color: "#ff0000")],
        shapes: [
            (name: "square", material: "red", outline: (width: 2.0, color: "#000000"),
             contours: { "front": "M 0 0 L 2 0 L 2 2 L 0 2 Z" }),
            (name: "stroke", material: "red", closed: false, contours: { "front": "M 0 3 L 2 3" }),
        ],
    )"##;

    #[test]
    fn each_visible_shape_becomes_one_path_in_draw_order() {
        let loaded = parse_scene(SCENE, "test").unwrap();
        let model = Model::build(&loaded).unwrap();
        let pose = model.pose(crate::math::orientation::Orientation::FRONT);
        let svg = pose_to_svg(&loaded.def, &pose, 100, Some("#ffffff"));
        assert_eq!(svg.matches("<path").count(), 2);
        assert!(svg.find(r#"id="square""#) < svg.find(r#"id="stroke""#));
        assert!(svg.contains(r##"fill="#ff0000" stroke="#000000""##));
        assert!(
            svg.contains(r#"fill="none""#),
            "open strokes are not filled"
        );
        // Model (0..2) × (0..3) plus 5 % of 3 on each side; y is flipped.
        assert!(svg.contains(r#"viewBox="-0.15 -3.15 2.3 3.3""#), "{svg}");
        assert!(svg.contains(r#"width="100" height="143""#));
    }
}
