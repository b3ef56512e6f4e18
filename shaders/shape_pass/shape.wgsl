// Relief's shape pass: fills drawn through
// a stencil (stencil-then-cover), shaded from the normal field and the
// material's reference sphere; strokes as triangles whose corners are
// offset in pixels. Fill triangles, strokes and boxes are read from the
// contour buffer and the records; only a boolean region's fill triangles
// and stroke come in a vertex buffer (`fill_vertex`, `stroke_vertex`).
//
// Every vertex is a model-space point (y up) plus an offset in pixels; the
// view maps both to pixels, turns them by the camera's roll ρ and maps
// pixels to clip space: clip = (R(ρ)·(p·ppu + offset) − centre·ppu) · 2 /
// viewport size (the centre is already rolled). The instance index selects
// the shape.

#import relief::shading_common::{
    shapes, contours, lift, propagate, sphere_uv
}
#import relief::hatching::hatch

struct ViewTransform {
    // Model point at the centre of the viewport.
    center: vec2<f32>,
    // Clip units per model unit, x and y.
    scale: vec2<f32>,
    // Clip units per pixel, x and y.
    pixel: vec2<f32>,
    // The normal map's green: 1 up the image, −1 down it.
    green: f32,
    // The roll as (cos ρ, sin ρ).
    roll: vec2<f32>,
    // The viewport's centre in framebuffer pixels (y down).
    viewport_center: vec2<f32>,
    // Depth map: the model's centre depth and 1 / 2R.
    depth_range: vec2<f32>,
}

@group(0) @binding(0) var<uniform> view: ViewTransform;
// Grid normals of every shape (xyz), see ShapeRecord.field_offset.
@group(0) @binding(1) var<storage, read> fields: array<vec4<f32>>;
// One reference sphere per material.
@group(0) @binding(2) var spheres: texture_2d_array<f32>;
@group(0) @binding(3) var smooth_sampler: sampler;
@group(0) @binding(4) var nearest_sampler: sampler;

struct Vertex {
    @location(0) position: vec2<f32>,
    @location(1) offset: vec2<f32>,
    @builtin(instance_index) shape: u32,
}

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) color: vec4<f32>,
    @location(1) model: vec2<f32>,
    @location(2) @interpolate(flat) shape: u32,
}

// The counter-clockwise rotation by the roll.
fn rolled(q: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(view.roll.x * q.x - view.roll.y * q.y, view.roll.y * q.x + view.roll.x * q.y);
}

// Clip position of a model point plus a pixel offset.
fn clip_of(position: vec2<f32>, offset: vec2<f32>) -> vec2<f32> {
    let ppu = view.scale / view.pixel;
    return (rolled(position * ppu + offset) - view.center * ppu) * view.pixel;
}

fn place(v: Vertex) -> vec4<f32> {
    return vec4<f32>(clip_of(v.position, v.offset), 0.0, 1.0);
}

@vertex
fn fill_vertex(v: Vertex) -> Varyings {
    return Varyings(place(v), shapes[v.shape].fill, v.position, v.shape);
}

// Corner indices of triangle t of the halving decomposition of an n-gon
// (`math::polygon::halving_triangle`): level L keeps every s = 2^L-th
// sample, m of them, and cuts off every odd one j with (Q[j−1], Q[j],
// Q[(j+1) mod m]); its signed triangles sum to the winding number like a
// fan's, but most are small and along the outline instead of n − 2
// slivers across the shape.
fn halving_triangle(triangle: u32, n: u32) -> vec3<u32> {
    var t = triangle;
    var m = n;
    var s = 1u;
    for (var level = 0u; level < 32u && m >= 3u && t >= m / 2u; level++) {
        t -= m / 2u;
        m -= m / 2u;
        s *= 2u;
    }
    let j = 2u * t + 1u;
    return vec3<u32>((j - 1u) * s, j * s, (j + 1u) % m * s);
}

// Corner v % 3 of triangle v / 3 of the shape's fill, read from its
// samples in the contour buffer: a shape's fill needs no vertices of its
// own.
@vertex
fn fill_vertex_pulled(@builtin(vertex_index) v: u32, @builtin(instance_index) shape: u32) -> Varyings {
    let corners = halving_triangle(v / 3u, shapes[shape].contour_count);
    let k = corners[v % 3u];
    let p = contours[shapes[shape].contour_offset + k].xy;
    return Varyings(vec4<f32>(clip_of(p, vec2<f32>(0.0)), 0.0, 1.0), shapes[shape].fill, p, shape);
}

@vertex
fn stroke_vertex(v: Vertex) -> Varyings {
    return Varyings(place(v), shapes[v.shape].stroke, v.position, v.shape);
}

// Strokes read from the contour buffer, as src/math/stroke.rs builds them
// on the CPU (which still strokes boolean regions): a quad per segment
// whose ends are offset along the miter m̂·h/(m̂·n) where that stays within
// MITER_LIMIT half-widths, else end square; and a round join where they
// end square and at open ends: there the CPU fans a 16-gon, here one
// triangle around the disc of radius h cut to it per MSAA sample
// (`join_fragment`), degenerate where a miter joins. Two draws: 6 vertices
// per segment, 3 per sample. Repeated samples end their neighbours square
// with a join, where the CPU merges them first.
// As math::stroke::MITER_LIMIT (a test checks that both agree).
const MITER_LIMIT: f32 = 2.0;

fn contour_point(shape: u32, k: u32) -> vec2<f32> {
    return contours[shapes[shape].contour_offset + k].xy;
}

// The unit normal (−d.y, d.x) of the segment from sample s to s + 1 (mod
// n); zero where the two samples coincide.
fn segment_normal(shape: u32, s: u32, n: u32) -> vec2<f32> {
    let d = contour_point(shape, (s + 1u) % n) - contour_point(shape, s);
    let length_d = length(d);
    if length_d == 0.0 {
        return vec2<f32>(0.0);
    }
    return vec2<f32>(-d.y, d.x) / length_d;
}

// The miter offset at sample k for half-width h (z = 1), or z = 0 where
// the sample needs a disc: an open end, a corner sharper than the limit,
// a repeated sample.
fn miter(shape: u32, k: u32, n: u32, segments: u32, closed: bool, h: f32) -> vec3<f32> {
    if segments == 0u || (!closed && (k == 0u || k == n - 1u)) {
        return vec3<f32>(0.0);
    }
    let before = segment_normal(shape, (k + segments - 1u) % segments, n);
    let after = segment_normal(shape, k % segments, n);
    let sum = before + after;
    let length_sum = length(sum);
    if dot(before, before) == 0.0 || dot(after, after) == 0.0 || length_sum < 1e-6 {
        return vec3<f32>(0.0);
    }
    let bisector = sum / length_sum;
    let cosine = dot(bisector, after);
    if cosine * MITER_LIMIT < 1.0 {
        return vec3<f32>(0.0);
    }
    return vec3<f32>(bisector * (h / cosine), 1.0);
}

// The stroke's half-width, its sample and segment counts, and whether it is closed.
struct StrokeShape {
    h: f32,
    n: u32,
    segments: u32,
    closed: bool,
}

fn stroke_shape(shape: u32) -> StrokeShape {
    let n = shapes[shape].contour_count;
    let outline = shapes[shape].outline;
    let closed = outline.z > 0.5;
    var segments = n - 1u;
    if closed {
        segments = select(0u, n, n >= 2u);
    }
    return StrokeShape(outline.x, n, segments, closed);
}

// A stroke vertex: sample p moved by `offset` pixels, or model units when
// the stroke scales with the drawing (the record's outline.y).
fn stroke_clip(shape: u32, p: vec2<f32>, offset: vec2<f32>) -> vec4<f32> {
    if shapes[shape].outline.y > 0.5 {
        return vec4<f32>(clip_of(p + offset, vec2<f32>(0.0)), 0.0, 1.0);
    }
    return vec4<f32>(clip_of(p, offset), 0.0, 1.0);
}

// Corner v % 6 of segment s = v / 6 from sample a to b: (a, +), (a, −),
// (b, +), (a, −), (b, −), (b, +), each end at its miter or square.
@vertex
fn stroke_segment_vertex(@builtin(vertex_index) v: u32, @builtin(instance_index) shape: u32) -> Varyings {
    let stroke = stroke_shape(shape);
    let s = v / 6u;
    let corner = v % 6u;
    let at_b = corner == 2u || corner == 4u || corner == 5u;
    let side = select(1.0, -1.0, corner == 1u || corner == 3u || corner == 4u);
    let k = select(s, (s + 1u) % stroke.n, at_b);
    let p = contour_point(shape, k);
    let m = miter(shape, k, stroke.n, stroke.segments, stroke.closed, stroke.h);
    let square = segment_normal(shape, s, stroke.n) * stroke.h;
    let offset = side * select(square, m.xy, m.z > 0.5);
    return Varyings(stroke_clip(shape, p, offset), shapes[shape].stroke, p, shape);
}

struct JoinVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) color: vec4<f32>,
    // Where in the disc, in half-widths: outside beyond 1. Per sample, so
    // that MSAA smooths the circle's edge.
    @location(1) @interpolate(linear, sample) disc: vec2<f32>,
    @location(2) @interpolate(flat) shape: u32,
}

// Corner v % 3 of the triangle around the disc at sample k = v / 3: the
// equilateral triangle of inradius 1.1 h (its corners 2.2 h away), or
// all three at the sample where a miter joins there.
@vertex
fn stroke_join_vertex(@builtin(vertex_index) v: u32, @builtin(instance_index) shape: u32) -> JoinVaryings {
    let stroke = stroke_shape(shape);
    let k = v / 3u;
    let p = contour_point(shape, k);
    var disc = vec2<f32>(0.0);
    if miter(shape, k, stroke.n, stroke.segments, stroke.closed, stroke.h).z < 0.5 {
        let angle = 1.5707963 + 2.0943951 * f32(v % 3u);
        disc = 2.2 * vec2<f32>(cos(angle), sin(angle));
    }
    let clip = stroke_clip(shape, p, disc * stroke.h);
    return JoinVaryings(clip, shapes[shape].stroke, disc, shape);
}

@fragment
fn join_fragment(in: JoinVaryings) -> @location(0) vec4<f32> {
    if dot(in.disc, in.disc) > 1.0 {
        discard;
    }
    return stroke_colour(in.shape, in.color);
}

// The corner (±1, ±1) of a box drawn as the two triangles (lo, (hi.x,
// lo.y), hi) and (lo, hi, (lo.x, hi.y)) that vertex v is.
fn box_sign(v: u32) -> vec2<f32> {
    let c = v % 6u;
    let right = c == 1u || c == 2u || c == 4u;
    let top = c == 2u || c == 4u || c == 5u;
    return vec2<f32>(select(-1.0, 1.0, right), select(-1.0, 1.0, top));
}

// That corner of the shape's record box (the grid's, which holds the fill).
fn box_point(shape: u32, v: u32) -> vec2<f32> {
    let b = shapes[shape].bounds;
    return select(b.xy, b.zw, box_sign(v) > vec2<f32>(0.0));
}

// The cover: the record's box, painted where the stencil is set.
@vertex
fn cover_vertex(@builtin(vertex_index) v: u32, @builtin(instance_index) shape: u32) -> Varyings {
    let p = box_point(shape, v);
    return Varyings(vec4<f32>(clip_of(p, vec2<f32>(0.0)), 0.0, 1.0), shapes[shape].fill, p, shape);
}

// The box that holds the stroke: the record's box grown by the stroke's
// reach, MITER_LIMIT half-widths (and a pixel more when in pixels).
@vertex
fn stroke_clear_vertex(@builtin(vertex_index) v: u32, @builtin(instance_index) shape: u32) -> Varyings {
    let outline = shapes[shape].outline;
    let sign = box_sign(v);
    var p = box_point(shape, v);
    var offset = sign * (MITER_LIMIT * outline.x + 1.0);
    if outline.y > 0.5 {
        p = p + sign * (1.01 * MITER_LIMIT * outline.x);
        offset = vec2<f32>(0.0);
    }
    return Varyings(vec4<f32>(clip_of(p, offset), 0.0, 1.0), shapes[shape].stroke, p, shape);
}

// The sRGB transfer function, linear → encoded.
fn encode_srgb(c: vec3<f32>) -> vec3<f32> {
    let low = c * 12.92;
    let high = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, c <= vec3<f32>(0.0031308));
}

// A colour for the target: ENCODE_SRGB where the target stores
// sRGB-encoded values (gamma-space compositing); else the target encodes.
fn output(c: vec4<f32>) -> vec4<f32> {
#ifdef ENCODE_SRGB
    return vec4<f32>(encode_srgb(clamp(c.rgb, vec3<f32>(0.0), vec3<f32>(1.0))), c.a);
#else
    return c;
#endif
}

// The sRGB transfer function's inverse, encoded → linear.
fn decode_srgb(c: vec3<f32>) -> vec3<f32> {
    let low = c / 12.92;
    let high = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(high, low, c <= vec3<f32>(0.04045));
}

// A value stored as it is (a normal map's bytes): an sRGB target encodes
// what it is given, so it is given the decoded value.
fn raw(c: vec4<f32>) -> vec4<f32> {
#ifdef ENCODE_SRGB
    return c;
#else
    return vec4<f32>(decode_srgb(clamp(c.rgb, vec3<f32>(0.0), vec3<f32>(1.0))), c.a);
#endif
}

// A normal as a normal map's colour, n·½ + ½: in screen space (turned
// with the roll), green up or down as the view asks.
fn normal_colour(n: vec3<f32>, alpha: f32) -> vec4<f32> {
    let xy = rolled(n.xy);
    return raw(vec4<f32>(vec3<f32>(xy.x, xy.y * view.green, n.z) * 0.5 + 0.5, alpha));
}

// A depth z (model units, larger nearer) as the depth map's grey,
// ½ + (z − z_c)/2R.
fn depth_colour(z: f32, alpha: f32) -> vec4<f32> {
    let grey = clamp(0.5 + (z - view.depth_range.x) * view.depth_range.y, 0.0, 1.0);
    return raw(vec4<f32>(vec3<f32>(grey), alpha));
}

// A stroke's colour in what the view draws: the picture, the normal map
// (OUTPUT_NORMALS) or the depth map (OUTPUT_DEPTH). Shader defs, not a
// branch on the view's uniform: a software rasteriser runs every side of
// a branch.
fn stroke_colour(shape: u32, color: vec4<f32>) -> vec4<f32> {
#ifdef OUTPUT_DEPTH
    // Strokes lie on the rim, at the shape's own depth.
    return depth_colour(shapes[shape].depth.x, color.a);
#else ifdef OUTPUT_NORMALS
    // Strokes face the viewer in the normal map.
    return normal_colour(vec3<f32>(0.0, 0.0, 1.0), color.a);
#else
    return output(color);
#endif
}

@fragment
fn color_fragment(in: Varyings) -> @location(0) vec4<f32> {
    return stroke_colour(in.shape, in.color);
}

// The shape's normal at model point p: eq. 1-3 here for a flat fill (its
// normal and depth maps) and a per-pixel field, else bilinear in its grid.
fn normal_at(shape: u32, p: vec2<f32>) -> vec3<f32> {
#ifdef COVER_PER_PIXEL
    return propagate(shape, p);
#else
    let n = shapes[shape].field_cells;
    let bounds = shapes[shape].bounds;
    let extent = max(bounds.zw - bounds.xy, vec2<f32>(1e-20));
    let t = clamp((p - bounds.xy) / extent * f32(n), vec2<f32>(0.0), vec2<f32>(f32(n)));
    let ij = min(vec2<u32>(floor(t)), vec2<u32>(n - 1u));
    let f = t - vec2<f32>(ij);
    let row = n + 1u;
    let base = shapes[shape].field_offset + ij.y * row + ij.x;
    let bottom = mix(fields[base].xy, fields[base + 1u].xy, f.x);
    let top = mix(fields[base + row].xy, fields[base + row + 1u].xy, f.x);
    return lift(mix(bottom, top, f.y));
#endif
}

#ifndef COVER_FLAT
// Screen-space hatching: strokes fixed in the image, shifted by the
// orientation and turned with the roll (so a rolled frame is the unrolled
// one turned), over a tone read from the sphere.
fn screen_hatch(shape: u32, frag: vec2<f32>, tone: f32) -> vec3<f32> {
    // Framebuffer pixels are y down: turn by −ρ there as +ρ in y-up terms.
    let d = frag - view.viewport_center;
    let up = vec2<f32>(d.x, -d.y);
    let back = vec2<f32>(view.roll.x * up.x + view.roll.y * up.y, -view.roll.y * up.x + view.roll.x * up.y);
    let unrolled = view.viewport_center + vec2<f32>(back.x, -back.y);
    let hatching = shapes[shape].hatch;
    let coord = (unrolled + hatching.xy) / 250.0;
    let ink = hatch(coord, tone, hatching.z);
    return mix(shapes[shape].fill.rgb, shapes[shape].ink.rgb, ink);
}
#endif

// The cover's fragment, one variant per kind of shape (shader defs, see
// `pipelines::CoverKind`): COVER_FLAT (no sphere), COVER_PER_PIXEL (eq.
// 1-3 per fragment), COVER_NEAREST (cel), COVER_SCREEN_HATCH. A software
// rasteriser runs both sides of a branch on per-shape data, so each
// variant holds only its own path.
@fragment
fn shade_fragment(in: Varyings) -> @location(0) vec4<f32> {
    // The record is read field by field: a copy of the whole of it per
    // fragment is what a software rasteriser would do.
    let shape = in.shape;
    // The fill colour, read once per vertex by `cover_vertex`.
    let alpha = in.color.a;
#ifdef OUTPUT_DEPTH
    let depth = shapes[shape].depth;
    return depth_colour(depth.x + depth.y * normal_at(shape, in.model).z, alpha);
#else ifdef OUTPUT_NORMALS
    // The normal field as shaded: the grid where there is one, else eq. 1-3 here.
    return normal_colour(normal_at(shape, in.model), alpha);
#else ifdef COVER_FLAT
    return output(in.color);
#else
    let layer = shapes[shape].layer;
    let uv = sphere_uv(shape, normal_at(shape, in.model).xy);
#ifdef COVER_NEAREST
    var c = textureSampleLevel(spheres, nearest_sampler, uv, layer, 0.0);
#ifdef COVER_TINTED
    let derivative = textureSampleLevel(spheres, nearest_sampler, uv, i32(shapes[shape].sphere.w), 0.0);
#endif
#else
    var c = textureSampleLevel(spheres, smooth_sampler, uv, layer, 0.0);
#ifdef COVER_TINTED
    let derivative = textureSampleLevel(spheres, smooth_sampler, uv, i32(shapes[shape].sphere.w), 0.0);
#endif
#endif
#ifdef COVER_TINTED
    // A view's own fill colour c': the sphere of colour c' is
    // S(base) + (c' − base)·dS/dbase (every effect is affine in it).
    c = vec4<f32>(c.rgb + shapes[shape].tint.rgb * derivative.rgb, c.a);
#endif
#ifdef COVER_SCREEN_HATCH
    return output(vec4<f32>(screen_hatch(shape, in.clip.xy, c.r), alpha));
#else
    return output(vec4<f32>(c.rgb, alpha));
#endif
#endif
}

// Fur strands (vertices from fur/fur.wgsl): coloured by the shape's
// effect at the root (the sphere where the root's normal points), darker
// at the root and lighter at the tip, covering
// the strand's width with a one-pixel soft edge, fading towards the tip.

struct FurIn {
    @location(0) position: vec2<f32>,
    @location(1) offset: vec2<f32>,
    @location(2) normal: vec2<f32>,
    @location(3) along_across: vec2<f32>,
    @builtin(instance_index) shape: u32,
}

struct FurOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) along_across: vec2<f32>,
    @location(2) @interpolate(flat) shape: u32,
}

@vertex
fn fur_vertex(v: FurIn) -> FurOut {
    let xy = clip_of(v.position, v.offset);
    var color = shapes[v.shape].fill;
    let layer = shapes[v.shape].layer;
    if layer >= 0 {
        let uv = sphere_uv(v.shape, v.normal);
        color = vec4<f32>(textureSampleLevel(spheres, smooth_sampler, uv, layer, 0.0).rgb, color.a);
        // A view's own fill colour (see shade_fragment).
        let derivative = i32(shapes[v.shape].sphere.w);
        if derivative >= 0 {
            let d = textureSampleLevel(spheres, smooth_sampler, uv, derivative, 0.0).rgb;
            color = vec4<f32>(color.rgb + shapes[v.shape].tint.rgb * d, color.a);
        }
    }
    return FurOut(vec4<f32>(xy, 0.0, 1.0), color, v.along_across, v.shape);
}

@fragment
fn fur_fragment(in: FurOut) -> @location(0) vec4<f32> {
    let fur = shapes[in.shape].fur;
    let coverage = clamp(fur.x * 0.5 + 0.5 - abs(in.along_across.y), 0.0, 1.0);
    let alpha = coverage * mix(1.0, 1.0 - fur.y, clamp(in.along_across.x, 0.0, 1.0));
    // Darker at the root, lighter at the tip (self-shadowing), so strands
    // read against the surface they grow from.
    let shade = 0.75 + 0.45 * clamp(in.along_across.x, 0.0, 1.0);
    return output(vec4<f32>(in.color.rgb * shade, in.color.a * alpha));
}
