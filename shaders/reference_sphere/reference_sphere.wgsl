// Reference spheres (paper §4.4): each material's effect rendered on a unit
// sphere turned to its model's orientation, one texture layer per material.
// Texel (u, v) holds the colour of the surface whose view-space normal is
// (2u − 1, 1 − 2v, √(1 − x² − y²)); outside the disc, the rim's.

#import relief::hatching::hatch

// Effect kinds (GpuMaterial.kind) are shader defs, EFFECT_PHONG and so on,
// one per entry of the effect table in src/scene/effect_table.rs; each has
// its case in `shade` (a test checks that every entry has one).

struct Material {
    base: vec4<f32>,
    // Effect parameters; which means what depends on `kind` (see
    // GpuMaterial in src/render/gpu.rs).
    a: vec4<f32>,
    b: vec4<f32>,
    c: vec4<f32>,
    // The effect: a kind of the effect table (EFFECT_* shader defs).
    kind: u32,
    bands: u32,
    pattern: u32,
    _padding: u32,
    // Cel: tone colours (linear; w = −1: a level of the base colour) and the
    // thresholds (packed 4 per vec4).
    colors: array<vec4<f32>, 16>,
    thresholds: array<vec4<f32>, 4>,
}

struct SphereJob {
    // Model → view rotation rows: screen right, screen up, towards the viewer.
    right: vec4<f32>,
    up: vec4<f32>,
    back: vec4<f32>,
    // Towards the light, model space (xyz, unit), intensity (w).
    light: vec4<f32>,
    // Scene time in seconds, material index.
    time: f32,
    material: u32,
    // 1: the effect's derivative by the base colour, shade(1) − shade(0)
    // (every effect is affine in it), for shapes painted in a view's own colour.
    derivative: u32,
    _padding: u32,
}

@group(0) @binding(0) var<storage, read> jobs: array<SphereJob>;
@group(0) @binding(1) var<storage, read> materials: array<Material>;
// The environment map: a procedural sky and ground baked into a cube
// (src/math/environment.rs), looked up with model-space directions.
@group(0) @binding(2) var environment_map: texture_cube<f32>;
@group(0) @binding(3) var environment_sampler: sampler;

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) @interpolate(flat) job: u32,
}

@vertex
fn sphere_vertex(@builtin(vertex_index) v: u32, @builtin(instance_index) job: u32) -> Varyings {
    // One triangle covering the layer.
    let uv = vec2<f32>(f32((v << 1u) & 2u), f32(v & 2u));
    return Varyings(vec4<f32>(uv * vec2<f32>(2.0, -2.0) + vec2<f32>(-1.0, 1.0), 0.0, 1.0), uv, job);
}

const PI: f32 = 3.14159265;

fn hash3(p: vec3<f32>) -> f32 {
    let q = fract(p * vec3<f32>(0.1031, 0.1030, 0.0973));
    let r = q + dot(q, q.yxz + 33.33);
    return fract((r.x + r.y) * r.z);
}

// Value noise in [0, 1].
fn noise3(p: vec3<f32>) -> f32 {
    let i = floor(p);
    let f = fract(p);
    let u = f * f * (3.0 - 2.0 * f);
    let n000 = hash3(i);
    let n100 = hash3(i + vec3<f32>(1.0, 0.0, 0.0));
    let n010 = hash3(i + vec3<f32>(0.0, 1.0, 0.0));
    let n110 = hash3(i + vec3<f32>(1.0, 1.0, 0.0));
    let n001 = hash3(i + vec3<f32>(0.0, 0.0, 1.0));
    let n101 = hash3(i + vec3<f32>(1.0, 0.0, 1.0));
    let n011 = hash3(i + vec3<f32>(0.0, 1.0, 1.0));
    let n111 = hash3(i + vec3<f32>(1.0, 1.0, 1.0));
    let x00 = mix(n000, n100, u.x);
    let x10 = mix(n010, n110, u.x);
    let x01 = mix(n001, n101, u.x);
    let x11 = mix(n011, n111, u.x);
    return mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z);
}

fn threshold(material: u32, k: u32) -> f32 {
    return materials[material].thresholds[k / 4u][k % 4u];
}

@fragment
fn sphere_fragment(in: Varyings) -> @location(0) vec4<f32> {
    var xy = vec2<f32>(in.uv.x * 2.0 - 1.0, 1.0 - in.uv.y * 2.0);
    if dot(xy, xy) > 1.0 { xy = normalize(xy); }
    let job = &jobs[in.job];
    if job.derivative == 1u {
        let d = shade(in.job, xy, vec3<f32>(1.0)) - shade(in.job, xy, vec3<f32>(0.0));
        return vec4<f32>(d.rgb, 1.0);
    }
    return shade(in.job, xy, materials[job.material].base.rgb);
}

// The effect of job `index` at the sphere's point `xy`, for base colour `base`.
fn shade(index: u32, xy: vec2<f32>, base: vec3<f32>) -> vec4<f32> {
    // Pointers, not copies: a software rasteriser copies a whole record
    // (the material's is 23 vec4s) per fragment for a `let` of it.
    let job = &jobs[index];
    let m = &materials[job.material];
    let n = vec3<f32>(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));
    // View space ↔ model space.
    // Columns: the view axes in model space, so view_to_model · n is n in model space.
    let view_to_model = mat3x3<f32>(job.right.xyz, job.up.xyz, job.back.xyz);
    let light_model = job.light.xyz;
    let l = normalize(vec3<f32>(dot(job.right.xyz, light_model), dot(job.up.xyz, light_model), dot(job.back.xyz, light_model)));
    let n_model = view_to_model * n;
    let intensity = job.light.w;
    let v = vec3<f32>(0.0, 0.0, 1.0);
    let diffuse = max(dot(n, l), 0.0);
    let r = reflect(-l, n);
    var color = base;
    switch m.kind {
        // The base colour as it is (no shape reads a solid sphere).
        case #{EFFECT_SOLID}: {}
        case #{EFFECT_PHONG}: {
            let spec = pow(max(dot(r, v), 0.0), m.a.w) * m.a.z;
            color = base * (m.a.x + m.a.y * diffuse) * intensity + vec3<f32>(spec * intensity);
        }
        case #{EFFECT_GOOCH}: {
            let t = (1.0 + dot(n, l)) * 0.5;
            let cool = m.b.rgb + m.a.x * base;
            let warm = m.c.rgb + m.a.y * base;
            let spec = pow(max(dot(r, v), 0.0), 32.0) * 0.4;
            color = mix(cool, warm, t) + vec3<f32>(spec);
        }
        case #{EFFECT_CEL}: {
            let d = diffuse * intensity;
            var k = 0u;
            for (var i = 0u; i + 1u < m.bands; i++) {
                if d >= threshold(job.material, i) { k = i + 1u; }
            }
            // w = −1: a level of the base colour, else the band's own colour.
            let band = m.colors[k];
            color = select(band.rgb, base * band.rgb, band.w < 0.0);
        }
        case #{EFFECT_ENVIRONMENT}: {
            let reflected = view_to_model * reflect(-v, n);
            let lit = base * (0.25 + 0.75 * diffuse) * intensity;
            let seen = textureSampleLevel(environment_map, environment_sampler, reflected, 0.0).rgb;
            color = mix(lit, seen, m.a.x);
        }
        case #{EFFECT_TEXTURE}: {
            let lon = atan2(n_model.x, n_model.z) / (2.0 * PI) + 0.5;
            let lat = asin(clamp(n_model.y, -1.0, 1.0)) / PI + 0.5;
            let s = m.a.x;
            var second = false;
            if m.pattern == 0u {
                second = ((i32(floor(lon * s)) + i32(floor(lat * s * 0.5))) & 1) == 1;
            } else if m.pattern == 1u {
                second = (i32(floor(lat * s)) & 1) == 1;
            } else {
                let cell = fract(vec2<f32>(lon * s, lat * s * 0.5)) - 0.5;
                second = length(cell) < 0.3;
            }
            let albedo = select(base, m.b.rgb, second);
            let spec = pow(max(dot(r, v), 0.0), 48.0) * 0.25;
            color = albedo * (0.2 + 0.8 * diffuse) * intensity + vec3<f32>(spec);
        }
        case #{EFFECT_LAVA}: {
            // Two noise layers scrolled with time; the far one at half speed (parallax).
            let shift = job.time * m.a.x;
            let p = n_model * m.a.y;
            let near = noise3(p + vec3<f32>(shift, shift * 0.7, 0.0));
            let far = noise3(p * 2.0 + vec3<f32>(-shift * 0.5, 0.0, shift * 0.35));
            let heat = clamp(near * 0.65 + far * 0.35, 0.0, 1.0);
            let glow = mix(vec3<f32>(0.9, 0.15, 0.0), vec3<f32>(1.0, 0.85, 0.2), smoothstep(0.55, 0.85, heat));
            let crust = base * (0.3 + 0.5 * diffuse);
            color = mix(crust, glow, smoothstep(0.4, 0.6, heat));
        }
        case #{EFFECT_HATCH_OBJECT}, #{EFFECT_HATCH_SCREEN}: {
            let spec = pow(max(dot(r, v), 0.0), 24.0);
            let tone = clamp(1.0 - diffuse * intensity, 0.0, 1.0) * (1.0 - spec);
            if m.kind == #{EFFECT_HATCH_SCREEN} {
                // Screen space: the shape pass draws the strokes from this tone.
                return vec4<f32>(vec3<f32>(tone), 1.0);
            }
            let lon = atan2(n_model.x, n_model.z) / (2.0 * PI);
            let lat = asin(clamp(n_model.y, -1.0, 1.0)) / PI;
            let ink = hatch(vec2<f32>(lon, lat), tone, m.a.x);
            color = mix(base, m.b.rgb, ink);
        }
        default: {}
    }
    return vec4<f32>(color, 1.0);
}
