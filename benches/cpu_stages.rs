//! The CPU stages of the pipeline on the bundled turtle (15 shapes, 3 views,
//! 500 samples per contour), and the allocations of one steady-state frame.
//!
//! `cargo bench --bench cpu_stages` (see BENCHMARKS.md for the figures).

use criterion::{Criterion, criterion_group, criterion_main};
use relief::math::DVec2;
use relief::math::anchor::solve_anchor;
use relief::math::contour_sampling::sample_contour;
use relief::math::correspondence::best_index_map;
use relief::math::orientation::Orientation;
use relief::math::orientation_space::OrientationSpace;
use relief::math::polygon::fan_triangles_into;
use relief::math::pose::{ModelPose, polyline_normals_into, pose_model, pose_model_into};
use relief::math::stroke::{StrokeScratch, StrokeVertex, stroke_triangles_into};
use relief::model::Model;
use relief::model::build::{sample_shape, shape_views};
use relief::scene::{LoadedScene, load_scene_file};
use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Counts allocations, to report those of a steady-state frame.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call to the system allocator unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's contract is passed on as is.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn turtle() -> LoadedScene {
    load_scene_file(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenes/turtle.scene.ron"
    )))
    .unwrap()
}

/// What the per-frame stages keep between frames, as the ECS and the
/// render world do.
#[derive(Default)]
struct Kept {
    pose: ModelPose,
    normals: Vec<Vec<DVec2>>,
    fan: Vec<DVec2>,
    stroke: Vec<StrokeVertex>,
    stroke_memory: StrokeScratch,
    vertices: Vec<[f32; 4]>,
}

/// One frame of the pose stage as the ECS runs it: blend, place, sort, normals.
fn pose_frame(space: &OrientationSpace, orientation: Orientation, kept: &mut Kept) -> usize {
    pose_model_into(space, orientation, &mut kept.pose);
    kept.normals.resize_with(kept.pose.shapes.len(), Vec::new);
    let mut n = 0;
    for (shape, normals) in kept.pose.shapes.iter().zip(&mut kept.normals) {
        polyline_normals_into(&shape.points, true, normals);
        n += normals.len();
    }
    n + kept.pose.draw_order.len()
}

/// The CPU half of a frame's upload preparation: fan and stroke of every
/// shape into one vertex list (the render world writes each shape's list
/// into its buffer).
fn upload_preparation(shapes: &[Vec<DVec2>], kept: &mut Kept) -> usize {
    let mut total = 0;
    for points in shapes {
        kept.vertices.clear();
        kept.fan.clear();
        fan_triangles_into(points, &mut kept.fan);
        let fan = kept.fan.iter().map(|p| [p.x as f32, p.y as f32, 0.0, 0.0]);
        kept.vertices.extend(fan);
        kept.stroke.clear();
        stroke_triangles_into(
            points,
            true,
            0.75,
            &mut kept.stroke_memory,
            &mut kept.stroke,
        );
        kept.vertices.extend(kept.stroke.iter().map(|v| {
            [
                v.position.x as f32,
                v.position.y as f32,
                v.offset.x as f32,
                v.offset.y as f32,
            ]
        }));
        total += kept.vertices.len();
    }
    total
}

fn stages(c: &mut Criterion) {
    let loaded = turtle();
    let model = Model::build(&loaded).unwrap();
    let views: Vec<Orientation> = loaded
        .def
        .views
        .iter()
        .map(|v| Orientation::from_degrees(v.pitch, v.yaw))
        .collect();
    let paths: Vec<Vec<Option<&relief::math::contour_path::ContourPath>>> = loaded
        .parsed
        .shapes
        .iter()
        .map(|s| {
            s.contours
                .iter()
                .map(|c| c.as_ref().map(|c| &c.path))
                .collect()
        })
        .collect();
    let samples = loaded.def.samples;

    c.bench_function("sampling: every contour, 500 points", |b| {
        b.iter(|| {
            let mut n = 0;
            for shape in &paths {
                for path in shape.iter().flatten() {
                    n += sample_contour(path, samples).unwrap().points.len();
                }
            }
            black_box(n)
        })
    });

    let sampled: Vec<_> = paths
        .iter()
        .map(|p| sample_shape(p, samples).unwrap())
        .collect();
    let pairs: Vec<(Vec<DVec2>, Vec<DVec2>)> = sampled
        .iter()
        .filter_map(|views| {
            let mut drawn = views.iter().flatten();
            let a = drawn.next()?.points.clone();
            let b = drawn.next()?.points.clone();
            Some((a, b))
        })
        .collect();
    c.bench_function("correspondence: best start, every second drawing", |b| {
        b.iter(|| {
            for (reference, candidate) in &pairs {
                black_box(best_index_map(
                    candidate,
                    relief::math::DMat2::IDENTITY,
                    false,
                    reference,
                    true,
                ));
            }
        })
    });

    let inputs: Vec<_> = sampled
        .iter()
        .zip(&loaded.def.shapes)
        .map(|(s, def)| {
            shape_views(
                s,
                &vec![false; views.len()],
                def.symmetric,
                def.closed,
                def.anchored,
            )
        })
        .collect();
    c.bench_function("orientation space: build (anchors included)", |b| {
        b.iter(|| black_box(OrientationSpace::build(&views, &inputs).unwrap()))
    });

    let observations: Vec<_> = views
        .iter()
        .map(|o| (o.basis(), DVec2::new(0.1, 0.2)))
        .collect();
    c.bench_function("anchor: one least-squares solve, 3 views", |b| {
        b.iter(|| black_box(solve_anchor(black_box(&observations))))
    });

    let orientation = Orientation::from_degrees(25.0, 35.0);
    let mut kept = Kept::default();
    c.bench_function("frame: interpolation + depth sort + normals", |b| {
        b.iter(|| black_box(pose_frame(&model.space, black_box(orientation), &mut kept)))
    });

    let posed: Vec<Vec<DVec2>> = pose_model(&model.space, orientation)
        .shapes
        .into_iter()
        .map(|s| s.points)
        .collect();
    c.bench_function("frame: upload preparation (fans and strokes)", |b| {
        b.iter(|| black_box(upload_preparation(&posed, &mut kept)))
    });

    // Allocations of one steady-state frame of each per-frame stage (the
    // kept vectors have seen a frame at this orientation already).
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    black_box(pose_frame(&model.space, orientation, &mut kept));
    let pose_allocations = ALLOCATIONS.load(Ordering::Relaxed) - before;
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let vertices = black_box(upload_preparation(&posed, &mut kept));
    let upload_allocations = ALLOCATIONS.load(Ordering::Relaxed) - before;
    println!(
        "allocations per frame: pose {pose_allocations}, upload preparation {upload_allocations} ({vertices} vertices)"
    );
}

criterion_group!(benches, stages);
criterion_main!(benches);
