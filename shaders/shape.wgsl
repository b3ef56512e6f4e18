// Relief's shape pass: fills drawn through a stencil (stencil-then-cover),
// strokes as triangles whose corners are offset in pixels.
//
// Every vertex is a model-space point (y up) plus an offset in pixels; the
// view maps the point to clip space, clip = (p − centre) · scale, and the
// offset by 2 / viewport size. The instance index selects the shape's style.

struct ViewTransform {
    // Model point at the centre of the viewport.
    center: vec2<f32>,
    // Clip units per model unit, x and y.
    scale: vec2<f32>,
    // Clip units per pixel, x and y.
    pixel: vec2<f32>,
    // 1: the target stores sRGB-encoded values (gamma-space compositing),
    // so the fragment encodes; 0: the target encodes by itself.
    encode_srgb: f32,
    _padding: f32,
}

struct ShapeStyle {
    // Linear RGBA, straight (not premultiplied) alpha.
    fill: vec4<f32>,
    stroke: vec4<f32>,
}

@group(0) @binding(0) var<uniform> view: ViewTransform;
@group(0) @binding(1) var<storage, read> styles: array<ShapeStyle>;

struct Vertex {
    @location(0) position: vec2<f32>,
    @location(1) offset: vec2<f32>,
    @builtin(instance_index) shape: u32,
}

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) color: vec4<f32>,
}

fn place(v: Vertex) -> vec4<f32> {
    let xy = (v.position - view.center) * view.scale + v.offset * view.pixel;
    return vec4<f32>(xy, 0.0, 1.0);
}

@vertex
fn fill_vertex(v: Vertex) -> Varyings {
    return Varyings(place(v), styles[v.shape].fill);
}

@vertex
fn stroke_vertex(v: Vertex) -> Varyings {
    return Varyings(place(v), styles[v.shape].stroke);
}

// The sRGB transfer function, linear → encoded.
fn encode_srgb(c: vec3<f32>) -> vec3<f32> {
    let low = c * 12.92;
    let high = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, c <= vec3<f32>(0.0031308));
}

@fragment
fn color_fragment(in: Varyings) -> @location(0) vec4<f32> {
    if view.encode_srgb > 0.5 {
        return vec4<f32>(encode_srgb(in.color.rgb), in.color.a);
    }
    return in.color;
}
