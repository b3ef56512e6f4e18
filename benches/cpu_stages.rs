//! The CPU stages of the pipeline on the bundled turtle (15 shapes, 3 views,
//! 500 samples per contour), and the allocations of one steady-state frame.
//!
//! `cargo bench --bench cpu_stages` (see BENCHMARKS.md for the figures).

#[path = "support/frame_stages.rs"]
mod frame_stages;

use criterion::{Criterion, criterion_group, criterion_main};
use frame_stages::{Kept, pose_frame, upload_preparation};
use relief::math::DVec2;
use relief::math::anchor::solve_anchor;
use relief::math::contour_sampling::sample_contour;
use relief::math::correspondence::best_index_map;
use relief::math::orientation::Orientation;
use relief::math::orientation_space::OrientationSpace;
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
                def.paints_fill(),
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

    pose_frame(&model.space, orientation, &mut kept);
    c.bench_function("frame: upload preparation (contour samples)", |b| {
        b.iter(|| black_box(upload_preparation(&mut kept)))
    });

    // Allocations of one steady-state frame of each per-frame stage (the
    // kept vectors have seen a frame at this orientation already).
    // One frame of each first, so that a filtered run (which skipped the
    // timed frames) counts a steady state too.
    pose_frame(&model.space, orientation, &mut kept);
    upload_preparation(&mut kept);
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    black_box(pose_frame(&model.space, orientation, &mut kept));
    let pose_allocations = ALLOCATIONS.load(Ordering::Relaxed) - before;
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let samples = black_box(upload_preparation(&mut kept));
    let upload_allocations = ALLOCATIONS.load(Ordering::Relaxed) - before;
    println!(
        "allocations per frame: pose {pose_allocations}, upload preparation {upload_allocations} ({samples} contour samples)"
    );
}

criterion_group!(benches, stages);
criterion_main!(benches);
