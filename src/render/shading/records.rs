//! What the shading buffers hold, packed from the extracted shapes: one
//! record per shape (its bounds, paint, effect flags, sphere layer, and
//! where its contour, constraints and grid are), the contour samples with
//! their normals, and the constraint samples.

use crate::math::DVec2;
use crate::math::normal_field::{ConstraintEffect, constrained_grid_cells, grid_cells};
use crate::math::orientation::Orientation;
use crate::render::extract::{
    ExtractedMaterials, ExtractedRoots, ExtractedShape, ExtractedShapes, linear,
};
use crate::render::gpu::{
    FLAG_NEAREST, FLAG_PER_PIXEL, FLAG_SCREEN_HATCH, FLAG_TINTED, GpuShapeRecord, constraint_kind,
};
use crate::render::reference_sphere::ReferenceSpheres;
use crate::scene::format::{Effect, HatchSpace, NormalFieldMode, StrokeUnits};
use bevy::math::Vec4;
use bevy::prelude::Entity;

/// What a shape's record is made from besides the shape.
pub struct RecordInputs<'a> {
    /// Every extracted shape.
    pub shapes: &'a ExtractedShapes,
    /// Their materials.
    pub materials: &'a ExtractedMaterials,
    /// Their models' roots (orientation and shading settings).
    pub roots: &'a ExtractedRoots,
    /// The reference spheres' layers, by material.
    pub spheres: &'a ReferenceSpheres,
    /// The largest zoom of any camera, pixels per model unit.
    pub pixels_per_unit: f64,
}

/// The records of all slots, and the normal-field grids they need.
pub struct ShapeRecords {
    /// One per slot with a shape, in slot order.
    pub records: Vec<GpuShapeRecord>,
    /// (first grid vertex, cells) per slot.
    pub layout: Vec<(u32, u32)>,
    /// Whether each slot's fill reads the grid (shaded, not per pixel).
    pub needs_field: Vec<bool>,
    /// Grid vertices of all slots.
    pub field_count: u32,
}

/// The record of every slot, each pointing at its samples in the contour
/// and constraint buffers and at its grid, in slot order.
pub fn shape_records(slots: &[Entity], inputs: &RecordInputs) -> ShapeRecords {
    let mut out = ShapeRecords {
        records: Vec::with_capacity(slots.len()),
        layout: Vec::with_capacity(slots.len()),
        needs_field: Vec::with_capacity(slots.len()),
        field_count: 0,
    };
    let (mut contour_offset, mut constraint_offset) = (0u32, 0u32);
    for entity in slots {
        let Some(shape) = inputs.shapes.shapes.get(entity) else {
            continue;
        };
        let (mut record, cells, needs_field) = shape_record(shape, inputs);
        record.contour_offset = contour_offset;
        record.constraint_offset = constraint_offset;
        record.field_offset = out.field_count;
        contour_offset += record.contour_count;
        constraint_offset += record.constraint_count;
        out.layout.push((out.field_count, cells));
        out.field_count += (cells + 1) * (cells + 1);
        out.needs_field.push(needs_field);
        out.records.push(record);
    }
    out
}

/// A shape's grid: its bounding box with half a pixel of margin (at
/// `ppu` pixels per unit) and its cells, finer with constraints.
fn grid_box(shape: &ExtractedShape, cell_pixels: f64, ppu: f64) -> (DVec2, DVec2, u32) {
    let (lo, hi) = shape.bounds;
    // Half a pixel of margin: antialiased edge samples stay on the grid.
    let margin = DVec2::splat(0.5 / ppu);
    let (lo, hi) = (lo - margin, hi + margin);
    let longest = (hi - lo).max_element() * ppu;
    let cells = if shape.constraints.is_empty() {
        grid_cells(longest, cell_pixels)
    } else {
        constrained_grid_cells(longest, cell_pixels)
    };
    (lo, hi, cells)
}

/// Screen-space hatching's strokes, moving with the orientation, and its
/// ink: `None` for any other effect.
fn screen_hatch(
    effect: &Effect,
    orientation: Orientation,
    (lo, hi): (DVec2, DVec2),
    ppu: f64,
) -> Option<(Vec4, Vec4)> {
    let Effect::Hatching {
        space: HatchSpace::Screen,
        density,
        ink,
    } = effect
    else {
        return None;
    };
    // Strokes move with the orientation: a surface point at the
    // box's half-diagonal moves that far per radian of turn.
    let reach = 0.5 * (hi - lo).length() * ppu;
    let hatch = Vec4::new(
        (orientation.yaw * reach) as f32,
        (orientation.pitch * reach) as f32,
        *density as f32,
        0.0,
    );
    Some((hatch, linear(*ink)))
}

/// How a shape reads the reference spheres.
struct SphereRead {
    /// Its material's layer; −1: not shaded.
    layer: i32,
    /// (`s/S`, lowest and highest `uv`, derivative layer or −1).
    sphere: Vec4,
    /// The view's fill less the base colour, by which the sphere is tinted.
    tint: Vec4,
    /// Whether it is tinted ([`FLAG_TINTED`]).
    tinted: bool,
}

/// How `shape` reads the spheres (`shaded`: its fill is shaded; `flags`:
/// its effect flags so far).
fn sphere_read(
    shape: &ExtractedShape,
    spheres: &ReferenceSpheres,
    shaded: bool,
    flags: u32,
) -> SphereRead {
    let layer = match (shaded, spheres.layer_of.get(&shape.material)) {
        (true, Some(&layer)) => layer as i32,
        _ => -1,
    };
    let (scale, lo_uv, hi_uv) = spheres.uv_window(layer.max(0) as u32);
    // A view's own fill colour: the sphere tinted by its derivative
    // (screen-space hatching strokes over the fill colour itself).
    let derivative = spheres.derivative_of.get(&shape.material);
    let (tint, derivative_layer, tinted) = match (shape.tint, derivative) {
        (Some(tint), Some(&d)) if layer >= 0 && flags & FLAG_SCREEN_HATCH == 0 => {
            (tint, d as f32, true)
        }
        _ => (Vec4::ZERO, -1.0, false),
    };
    SphereRead {
        layer,
        sphere: Vec4::new(scale, lo_uv, hi_uv, derivative_layer),
        tint,
        tinted,
    }
}

/// A shape's outline as the shaders read it: (half width, 1 in model
/// units, 1 when closed, 0); zero without a stroke.
fn outline(shape: &ExtractedShape) -> Vec4 {
    shape
        .style
        .stroke
        .map_or(Vec4::ZERO, |(half_width, units, _)| {
            let model_units = f32::from(u8::from(units == StrokeUnits::Model));
            Vec4::new(
                half_width,
                model_units,
                f32::from(u8::from(shape.closed)),
                0.0,
            )
        })
}

/// One shape's record (offsets left at 0), its grid's cells, and whether its
/// fill reads the grid. The grid covers the bounding box with half a pixel
/// of margin; screen-space hatching moves its strokes with the orientation.
fn shape_record(shape: &ExtractedShape, inputs: &RecordInputs) -> (GpuShapeRecord, u32, bool) {
    let ppu = inputs.pixels_per_unit;
    let root = inputs.roots.roots.get(&shape.root);
    let shading = root.map(|r| r.shading.clone()).unwrap_or_default();
    let material = inputs.materials.materials.get(&shape.material);
    let effect = material.map_or(&Effect::Solid, |m| &m.effect);
    let height = 0.5 * (shape.bounds.1 - shape.bounds.0).min_element();
    let (lo, hi, cells) = grid_box(shape, shading.grid_cell_pixels, ppu);
    let shaded = !effect.is_solid() && shape.closed && shape.style.fill.is_some();
    let mut flags = 0;
    if shading.normal_field == NormalFieldMode::PerPixel {
        flags |= FLAG_PER_PIXEL;
    }
    if matches!(effect, Effect::Cel { .. }) {
        flags |= FLAG_NEAREST;
    }
    let orientation = root.map_or(Orientation::FRONT, |r| r.orientation);
    let (hatch, ink) = match screen_hatch(effect, orientation, (lo, hi), ppu) {
        Some(hatching) => {
            flags |= FLAG_SCREEN_HATCH;
            hatching
        }
        None => (Vec4::ZERO, Vec4::ZERO),
    };
    let needs_field = shaded && flags & FLAG_PER_PIXEL == 0;
    let read = sphere_read(shape, inputs.spheres, shaded, flags);
    if read.tinted {
        flags |= FLAG_TINTED;
    }
    let record = GpuShapeRecord {
        fill: shape.style.fill.map_or(Vec4::ZERO, |f| f.0),
        stroke: shape.style.stroke.map_or(Vec4::ZERO, |s| s.2),
        bounds: Vec4::new(lo.x as f32, lo.y as f32, hi.x as f32, hi.y as f32),
        hatch,
        ink,
        fur: shape.fur.as_ref().map_or(Vec4::ZERO, |f| {
            Vec4::new(f.width as f32, f.tip_fade as f32, 0.0, 0.0)
        }),
        depth: Vec4::new(shape.depth as f32, height as f32, 0.0, 0.0),
        sphere: read.sphere,
        outline: outline(shape),
        tint: read.tint,
        contour_offset: 0,
        contour_count: shape.points.len() as u32,
        constraint_offset: 0,
        constraint_count: shape
            .constraints
            .iter()
            .map(|c| c.points.len() as u32)
            .sum(),
        field_offset: 0,
        field_cells: cells,
        layer: read.layer,
        flags,
    };
    (record, cells, needs_field)
}

/// Every slot's contour samples as (point, normal), in slot order, into
/// `out` (one zero sample when there are none: a buffer is never empty).
/// The shaders read each shape's fill triangles and stroke from them, so this is all
/// the vertex data a frame that moved the contours writes.
pub fn contour_samples_into<'a>(
    contours: impl IntoIterator<Item = (&'a [DVec2], &'a [DVec2])>,
    out: &mut Vec<Vec4>,
) {
    out.clear();
    for (points, normals) in contours {
        out.extend(
            points
                .iter()
                .zip(normals)
                .map(|(&p, &n)| packed_sample(p, n)),
        );
    }
    if out.is_empty() {
        out.push(Vec4::ZERO);
    }
}

/// A sample as the contour and constraint buffers hold it: (point.xy, normal.xy).
pub fn packed_sample(point: DVec2, normal: DVec2) -> Vec4 {
    Vec4::new(
        point.x as f32,
        point.y as f32,
        normal.x as f32,
        normal.y as f32,
    )
}

/// Every constraint sample, in slot order: (point, normal), and (reach²,
/// strength, first sample of its curve, KINDS × its sample count + kind),
/// the curve for the closed curves' inside test.
pub fn constraint_samples(slots: &[Entity], shapes: &ExtractedShapes) -> (Vec<Vec4>, Vec<Vec4>) {
    let (mut points, mut info) = (Vec::new(), Vec::new());
    for shape in slots.iter().filter_map(|e| shapes.shapes.get(e)) {
        for c in &shape.constraints {
            let start = points.len() as f32;
            let kind = match c.effect {
                ConstraintEffect::Ridge => constraint_kind::RIDGE,
                ConstraintEffect::Valley => constraint_kind::VALLEY,
                ConstraintEffect::Bump => constraint_kind::BUMP,
                ConstraintEffect::Dent => constraint_kind::DENT,
            } as f32;
            let count_and_kind = constraint_kind::KINDS as f32 * c.points.len() as f32 + kind;
            for (p, n) in c.points.iter().zip(&c.normals) {
                points.push(packed_sample(*p, *n));
                info.push(Vec4::new(
                    (c.reach * c.reach) as f32,
                    c.strength as f32,
                    start,
                    count_and_kind,
                ));
            }
        }
    }
    if points.is_empty() {
        points.push(Vec4::ZERO);
        info.push(Vec4::ZERO);
    }
    (points, info)
}
