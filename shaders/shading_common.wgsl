// The shapes' shading data and the normal field, shared by the normal-field
// compute pass and the shape pass: the Rust side prepends this file to each
// of them (group 1 is the same in both pipelines).

// One shape, as every shading pass sees it (mirrors GpuShapeRecord).
struct ShapeRecord {
    // Linear RGBA fill and stroke colours.
    fill: vec4<f32>,
    stroke: vec4<f32>,
    // The normal-field grid's box in model units: min.xy, max.xy.
    bounds: vec4<f32>,
    // Screen-space hatching: offset in pixels (from pitch and yaw), density, 0.
    hatch: vec4<f32>,
    // Screen-space hatching: ink colour (linear).
    ink: vec4<f32>,
    // Contour samples (point.xy, outward normal.xy) in `contours`.
    contour_offset: u32,
    contour_count: u32,
    // Constraint samples (point.xy, normal.xy) and their (kind, strength,
    // closed-curve start, closed-curve count) in `constraints`.
    constraint_offset: u32,
    constraint_count: u32,
    // Grid vertices in `fields`, (cells + 1)² of them, row by row.
    field_offset: u32,
    field_cells: u32,
    // Reference-sphere layer of the material; -1: flat colour.
    layer: i32,
    // Bit 0: per-pixel normal field. Bit 1: cel (nearest sampling).
    // Bit 2: screen-space hatching.
    flags: u32,
}

@group(1) @binding(0) var<storage, read> shapes: array<ShapeRecord>;
// Contour samples: point.xy, unit outward normal.xy.
@group(1) @binding(1) var<storage, read> contours: array<vec4<f32>>;
// Constraint samples: point.xy, unit normal.xy …
@group(1) @binding(2) var<storage, read> constraint_points: array<vec4<f32>>;
// … and kind (0 ridge, 1 valley, 2 bump, 3 dent), strength, the first
// sample and the sample count of its curve.
@group(1) @binding(3) var<storage, read> constraint_info: array<vec4<f32>>;

const FLAG_PER_PIXEL: u32 = 1u;
const FLAG_NEAREST: u32 = 2u;
const FLAG_SCREEN_HATCH: u32 = 4u;

// Winding number of the closed polyline constraints[start .. start+count] about p.
fn constraint_winding(p: vec2<f32>, start: u32, count: u32) -> i32 {
    var w = 0;
    for (var k = 0u; k < count; k++) {
        let a = constraint_points[start + k].xy;
        let b = constraint_points[start + (k + 1u) % count].xy;
        let side = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        if a.y <= p.y {
            if b.y > p.y && side > 0.0 { w += 1; }
        } else if b.y <= p.y && side < 0.0 {
            w -= 1;
        }
    }
    return w;
}

// (x, y, sqrt(1 - x² - y²)), xy clamped to the unit disc.
fn lift(xy: vec2<f32>) -> vec3<f32> {
    var v = xy;
    let l2 = dot(v, v);
    if l2 > 1.0 { v = v / sqrt(l2); }
    return vec3<f32>(v, sqrt(max(0.0, 1.0 - dot(v, v))));
}

// Paper eq. 1-3 at p, with the shape's shading constraints (see
// src/math/normal_field.rs for the rules; this is the same sum in f32).
fn propagate(shape: ShapeRecord, p: vec2<f32>) -> vec3<f32> {
    var sum = vec2<f32>(0.0);
    var weight = 0.0;
    for (var k = 0u; k < shape.contour_count; k++) {
        let s = contours[shape.contour_offset + k];
        let d = p - s.xy;
        let d2 = dot(d, d);
        if d2 < 1e-20 { return vec3<f32>(s.zw, 0.0); }
        sum += s.zw / d2;
        weight += 1.0 / d2;
    }
    var inside_closed = false;
    var closed_start = 0xffffffffu;
    for (var k = 0u; k < shape.constraint_count; k++) {
        let s = constraint_points[shape.constraint_offset + k];
        let info = constraint_info[shape.constraint_offset + k];
        let kind = u32(info.x);
        let strength = info.y;
        if kind >= 2u {
            let start = u32(info.z);
            if start != closed_start {
                closed_start = start;
                inside_closed = constraint_winding(p, start, u32(info.w)) != 0;
            }
            if !inside_closed { continue; }
        }
        let d = p - s.xy;
        let d2 = max(dot(d, d), 1e-20);
        var side = 1.0;
        if dot(s.zw, d) < 0.0 { side = -1.0; }
        var mu = s.zw;
        if kind == 0u { mu = s.zw * side; }
        else if kind == 1u { mu = -s.zw * side; }
        else if kind == 3u { mu = -s.zw; }
        sum += mu * (strength / d2);
        weight += strength / d2;
    }
    if weight <= 0.0 { return vec3<f32>(0.0, 0.0, 1.0); }
    return lift(sum / weight);
}
