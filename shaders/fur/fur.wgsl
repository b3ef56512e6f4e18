// The fur pass: for each shape listed in
// `jobs`, one invocation per strand slot of its root lattice. A strand is
// rooted at a jittered point of its cell, dropped unless the root is inside
// the contour (the paper's mask test), grows along the propagated normal
// (eq. 1-3 at the root), jittered in direction and length, and sags with
// gravity; it is written as FUR_SEGMENTS quads whose corners are offset in
// pixels, so the width stays the same at any zoom. Deterministic: the
// placement and jitter hash (seed, cell, slot).

#import relief::shading_common::{shapes, contour_winding, propagate}

struct FurRecord {
    origin: vec2<f32>,
    cell: f32,
    length: f32,
    gravity: f32,
    randomness: f32,
    extra: f32,
    _padding: f32,
    columns: u32,
    rows: u32,
    per_cell: u32,
    strand_offset: u32,
    strand_capacity: u32,
    seed: u32,
    shape: u32,
    _padding2: u32,
}

struct FurVertex {
    position: vec2<f32>,
    offset: vec2<f32>,
    normal: vec2<f32>,
    // Along the strand (0 root, 1 tip), across it in pixels.
    along_across: vec2<f32>,
}

@group(0) @binding(0) var<storage, read_write> strands: array<FurVertex>;
// Per strand slot: root.xy, 1 when it grows (inside), 0.
@group(0) @binding(1) var<storage, read_write> roots: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> fur: array<FurRecord>;
@group(0) @binding(3) var<storage, read> fur_jobs: array<u32>;

const SEGMENTS: u32 = 4u;

fn pcg(v: u32) -> u32 {
    let state = v * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// A number in [0, 1) from the seed, the cell, the slot and which draw.
fn random(seed: u32, cell: u32, slot: u32, which: u32) -> f32 {
    let h = pcg(seed ^ pcg(cell ^ pcg(slot * 16u + which)));
    return f32(h) / 4294967296.0;
}

fn put(index: u32, position: vec2<f32>, offset: vec2<f32>, normal: vec2<f32>, along: f32, across: f32) {
    strands[index] = FurVertex(position, offset, normal, vec2<f32>(along, across));
}

@compute @workgroup_size(64)
fn grow(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.y >= arrayLength(&fur_jobs) { return; }
    let f = fur[fur_jobs[id.y]];
    if id.x >= f.strand_capacity { return; }
    let per = f.per_cell + 1u;
    let cell = id.x / per;
    let slot = id.x % per;
    let i = cell % f.columns;
    let j = cell / f.columns;
    let strand = f.strand_offset + id.x;
    let first = strand * SEGMENTS * 6u;
    var grows = j < f.rows;
    if slot == f.per_cell {
        grows = grows && random(f.seed, cell, slot, 0u) < f.extra;
    }
    let jitter = vec2<f32>(random(f.seed, cell, slot, 1u), random(f.seed, cell, slot, 2u));
    let root = f.origin + (vec2<f32>(f32(i), f32(j)) + jitter) * f.cell;
    grows = grows && contour_winding(f.shape, root) != 0;
    roots[strand] = vec4<f32>(root, select(0.0, 1.0, grows), 0.0);
    if !grows {
        for (var k = 0u; k < SEGMENTS * 6u; k++) {
            put(first + k, root, vec2<f32>(0.0), vec2<f32>(0.0), 0.0, 0.0);
        }
        return;
    }
    let n = propagate(f.shape, root);
    // Along the normal's image, foreshortened where the surface faces the
    // viewer, but never below a third of the length, so that the middle
    // of a shape is furry too (the paper's strands follow the 2D normals).
    let turn = (random(f.seed, cell, slot, 3u) - 0.5) * f.randomness * 1.2;
    let c = cos(turn);
    let s = sin(turn);
    let flat_len = length(n.xy);
    var along = vec2<f32>(0.0, 1.0);
    if flat_len > 1e-6 { along = n.xy / flat_len; }
    let rotated = vec2<f32>(c * along.x - s * along.y, s * along.x + c * along.y);
    let direction = rotated * (0.35 + 0.65 * flat_len);
    let length = f.length * (1.0 + (random(f.seed, cell, slot, 4u) - 0.5) * f.randomness);
    let sag = vec2<f32>(0.0, -f.gravity * length);
    let half = shapes[f.shape].fur.x * 0.5 + 1.0; // one pixel more, for antialiasing
    for (var k = 0u; k < SEGMENTS; k++) {
        let t0 = f32(k) / f32(SEGMENTS);
        let t1 = f32(k + 1u) / f32(SEGMENTS);
        let a = root + direction * length * t0 + sag * t0 * t0;
        let b = root + direction * length * t1 + sag * t1 * t1;
        var d = b - a;
        if dot(d, d) < 1e-20 { d = vec2<f32>(0.0, 1.0); }
        let across = normalize(vec2<f32>(-d.y, d.x)) * half;
        let v = first + k * 6u;
        put(v, a, across, n.xy, t0, half);
        put(v + 1u, a, -across, n.xy, t0, -half);
        put(v + 2u, b, across, n.xy, t1, half);
        put(v + 3u, a, -across, n.xy, t0, -half);
        put(v + 4u, b, -across, n.xy, t1, -half);
        put(v + 5u, b, across, n.xy, t1, half);
    }
}
