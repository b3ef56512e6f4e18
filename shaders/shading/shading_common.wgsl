// The shapes' shading data and the normal field, shared by the normal-field
// compute pass, the fur pass and the shape pass, which import what they use
// from it (group 1 is the same in their pipelines).

#define_import_path relief::shading_common

// Constraint kinds, packed with a curve's sample count as
// CONSTRAINT_KINDS × count + kind, as src/render/gpu.rs numbers them
// (`constraint_kind`; a test checks that both agree).
const CONSTRAINT_RIDGE: u32 = 0u;
const CONSTRAINT_VALLEY: u32 = 1u;
const CONSTRAINT_BUMP: u32 = 2u;
const CONSTRAINT_DENT: u32 = 3u;
const CONSTRAINT_KINDS: u32 = 4u;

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
    // Fur: strand width in pixels, tip fade, unused, unused.
    fur: vec4<f32>,
    // Depth map: the shape's depth z (larger nearer), its height ρ (a
    // sphere's front is z + ρ·n_z), unused, unused.
    depth: vec4<f32>,
    // The sphere's square in its layer: s/S (drawn side over the array's),
    // the lowest and highest uv half a texel inside it, and the layer of
    // its derivative by the base colour (−1: none).
    sphere: vec4<f32>,
    // The stroke: half-width (pixels or model units), 1 when in model
    // units, 1 when the contour is closed, unused.
    outline: vec4<f32>,
    // The fill less the material's base colour (linear rgb): a view's own
    // fill colour is the sphere plus tint times its derivative.
    tint: vec4<f32>,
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
    // Bit 2: screen-space hatching. Bit 3: tinted (a view's own fill).
    flags: u32,
}

@group(1) @binding(0) var<storage, read> shapes: array<ShapeRecord>;
// Contour samples: point.xy, unit outward normal.xy.
@group(1) @binding(1) var<storage, read> contours: array<vec4<f32>>;
// Constraint samples: point.xy, unit normal.xy …
@group(1) @binding(2) var<storage, read> constraint_points: array<vec4<f32>>;
// … and reach², strength, the first sample of its curve, and 4 × the
// curve's sample count + its kind (0 ridge, 1 valley, 2 bump, 3 dent).
@group(1) @binding(3) var<storage, read> constraint_info: array<vec4<f32>>;

// Where a shape reads its material's sphere for the view-space normal n:
// texel (u, v) of a sphere holds the normal (2u − 1, 1 − 2v, ·); the sphere
// fills the top-left s×s texels of its layer, read half a texel inside.
fn sphere_uv(shape: u32, n: vec2<f32>) -> vec2<f32> {
    let window = shapes[shape].sphere;
    let uv = vec2<f32>(n.x * 0.5 + 0.5, 0.5 - n.y * 0.5);
    return clamp(uv, vec2<f32>(window.y), vec2<f32>(window.z)) * window.x;
}

// The edge a→b's share of the winding number about p: +1 crossing the ray
// towards +x upwards with p on its left, −1 downwards with p on its right.
fn winding_step(a: vec2<f32>, b: vec2<f32>, p: vec2<f32>) -> i32 {
    let side = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if a.y <= p.y {
        if b.y > p.y && side > 0.0 { return 1; }
    } else if b.y <= p.y && side < 0.0 {
        return -1;
    }
    return 0;
}

// Winding number of shape's contour about p.
fn contour_winding(shape: u32, p: vec2<f32>) -> i32 {
    var w = 0;
    let n = shapes[shape].contour_count;
    let first = shapes[shape].contour_offset;
    for (var k = 0u; k < n; k++) {
        let a = contours[first + k].xy;
        let b = contours[first + (k + 1u) % n].xy;
        w += winding_step(a, b, p);
    }
    return w;
}

// Winding number of the closed polyline constraints[start .. start+count] about p.
fn constraint_winding(p: vec2<f32>, start: u32, count: u32) -> i32 {
    var w = 0;
    for (var k = 0u; k < count; k++) {
        let a = constraint_points[start + k].xy;
        let b = constraint_points[start + (k + 1u) % count].xy;
        w += winding_step(a, b, p);
    }
    return w;
}

// Side of the open curve constraints[start .. start+count] that p is on:
// the sign of ν·(p − q) at the sample q nearest to p.
fn curve_side(p: vec2<f32>, start: u32, count: u32) -> f32 {
    var best = 3.4e38;
    var side = 1.0;
    for (var k = 0u; k < count; k++) {
        let s = constraint_points[start + k];
        let d = p - s.xy;
        let d2 = dot(d, d);
        if d2 < best {
            best = d2;
            side = select(1.0, -1.0, dot(s.zw, d) < 0.0);
        }
    }
    return side;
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
fn propagate(shape: u32, p: vec2<f32>) -> vec3<f32> {
    var sum = vec2<f32>(0.0);
    var weight = 0.0;
    let contour_offset = shapes[shape].contour_offset;
    let contour_count = shapes[shape].contour_count;
    let constraint_offset = shapes[shape].constraint_offset;
    let constraint_count = shapes[shape].constraint_count;
    for (var k = 0u; k < contour_count; k++) {
        let s = contours[contour_offset + k];
        let d = p - s.xy;
        let d2 = dot(d, d);
        if d2 < 1e-20 { return vec3<f32>(s.zw, 0.0); }
        sum += s.zw / d2;
        weight += 1.0 / d2;
    }
    // Per curve (its samples are consecutive): the sign its normals take at p.
    var sign = 0.0;
    var curve = 0xffffffffu;
    for (var k = 0u; k < constraint_count; k++) {
        let s = constraint_points[constraint_offset + k];
        let info = constraint_info[constraint_offset + k];
        let packed = u32(info.w);
        let kind = packed % CONSTRAINT_KINDS;
        let strength = info.y;
        let start = u32(info.z);
        if start != curve {
            curve = start;
            let count = packed / CONSTRAINT_KINDS;
            if kind == CONSTRAINT_RIDGE {
                sign = curve_side(p, start, count);
            } else if kind == CONSTRAINT_VALLEY {
                sign = -curve_side(p, start, count);
            } else if constraint_winding(p, start, count) == 0 {
                sign = 0.0;
            } else {
                sign = select(1.0, -1.0, kind == CONSTRAINT_DENT);
            }
        }
        if sign == 0.0 { continue; }
        let d = p - s.xy;
        let d2 = max(dot(d, d), 1e-20);
        let w = strength * info.x / (d2 * (d2 + info.x));
        let mu = s.zw * sign;
        sum += mu * w;
        weight += w;
    }
    if weight <= 0.0 { return vec3<f32>(0.0, 0.0, 1.0); }
    return lift(sum / weight);
}
