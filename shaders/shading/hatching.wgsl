// The tonal art map shared by object-space hatching (on the reference
// sphere) and screen-space hatching (in the shape pass); imported by both.

#define_import_path relief::hatching

// Hatching from a tonal art map of 6 tones: tone t ∈ [0, 1] (1 darkest)
// switches on stroke layers one by one, each at its own angle, so a darker
// tone keeps every stroke of a lighter one. Returns ink coverage in [0, 1].
fn hatch(coord: vec2<f32>, tone: f32, density: f32) -> f32 {
    var ink = 0.0;
    let angles = array<f32, 6>(0.785, -0.785, 0.0, 1.571, 0.393, -0.393);
    for (var k = 0; k < 6; k++) {
        let on = clamp(tone * 6.5 - f32(k), 0.0, 1.0);
        if on <= 0.0 { break; }
        let a = angles[k];
        let t = dot(coord, vec2<f32>(cos(a), sin(a))) * density;
        // A line of width 0.25 of the spacing, softened by one sixth.
        let d = abs(fract(t) - 0.5);
        let line = 1.0 - smoothstep(0.10, 0.16, d);
        ink = max(ink, line * on);
    }
    return ink;
}
