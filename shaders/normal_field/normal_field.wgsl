// The normal-field pass: for each shape listed in `jobs`, eq. 1-3 at every
// vertex of its grid, written to `fields`. Runs only for shapes whose
// contour or grid changed.

#import relief::shading_common::{shapes, propagate}

@group(0) @binding(0) var<storage, read_write> fields: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read> jobs: array<u32>;

@compute @workgroup_size(64)
fn evaluate_grid(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.y >= arrayLength(&jobs) { return; }
    let shape = jobs[id.y];
    let n = shapes[shape].field_cells;
    if id.x >= (n + 1u) * (n + 1u) { return; }
    let ij = vec2<f32>(f32(id.x % (n + 1u)), f32(id.x / (n + 1u)));
    let bounds = shapes[shape].bounds;
    let p = bounds.xy + (bounds.zw - bounds.xy) * ij / f32(n);
    fields[shapes[shape].field_offset + id.x] = vec4<f32>(propagate(shape, p), 0.0);
}
