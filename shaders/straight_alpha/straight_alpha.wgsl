// Straight alpha: the shapes are blended "over" a transparent target, which
// leaves every pixel premultiplied (colour = c·a). Sprites, PNG readers and
// game engines expect straight colour c, so views that ask for it get this
// full-screen pass after the shapes: c = (c·a) / a, exact to the target's
// precision, in linear space (the sRGB target decodes on load and encodes
// on store). Fully transparent pixels stay (0, 0, 0, 0).

@group(0) @binding(0) var premultiplied: texture_2d<f32>;

@fragment
fn straighten(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let c = textureLoad(premultiplied, vec2<i32>(floor(position.xy)), 0);
    if c.a <= 0.0 {
        return vec4<f32>(0.0);
    }
    return vec4<f32>(min(c.rgb / c.a, vec3<f32>(1.0)), c.a);
}
