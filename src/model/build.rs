//! Composition of the pure stages: parsed contours → sampled and corresponded
//! contours → orientation space. Used by the ECS systems (one shape or one
//! space at a time) and by the command line (a whole scene at once).

use crate::math::DMat2;
use crate::math::boolean_region::BooleanExpr;
use crate::math::contour_path::{ContourPath, ContourPathError};
use crate::math::contour_sampling::{SampledContour, sample_contour};
use crate::math::correspondence::{best_index_map, remap};
use crate::math::orientation::Orientation;
use crate::math::orientation_space::{KeyDrawing, OrientationSpace, ShapeViews, VariantDrawing};
use crate::math::part_turn::PartTurn;
use crate::math::pose::{ModelPose, pose_model_turned_into};
use crate::math::swap_placement::place_swaps;
use crate::math::view_rules::ViewRules;
use crate::scene::diagnostic::{Diagnostic, SceneErrors};
use crate::scene::file::LoadedScene;
use crate::scene::format::ShapeDef;
use crate::scene::source_map::PathKey::{Field, Index, Key};
use crate::scene::validate::ParsedShape;
use bevy::tasks::{ComputeTaskPool, TaskPool};

/// Samples every contour of one shape (`None` where it is not drawn) at
/// `samples` points and brings them into correspondence with the first drawn
/// view: same N, counter-clockwise, best start offset (open strokes: best
/// direction). On failure, returns the view index and the reason.
pub fn sample_shape(
    contours: &[Option<&ContourPath>],
    samples: usize,
) -> Result<Vec<Option<SampledContour>>, (usize, ContourPathError)> {
    let mut sampled: Vec<Option<SampledContour>> = Vec::with_capacity(contours.len());
    for (view, contour) in contours.iter().enumerate() {
        sampled.push(match contour {
            Some(path) => Some(sample_contour(path, samples).map_err(|e| (view, e))?),
            None => None,
        });
    }
    let Some(reference) = sampled.iter().flatten().next().map(|c| c.points.clone()) else {
        return Ok(sampled);
    };
    for contour in sampled.iter_mut().flatten() {
        let map = best_index_map(
            &contour.points,
            DMat2::IDENTITY,
            false,
            &reference,
            contour.closed,
        );
        // A reversed open stroke keeps its normals on the same side of travel.
        let sign = if map.reversed {
            DMat2::IDENTITY * -1.0
        } else {
            DMat2::IDENTITY
        };
        contour.points = remap(&contour.points, DMat2::IDENTITY, map);
        contour.normals = remap(&contour.normals, sign, map);
    }
    Ok(sampled)
}

/// One variant to sample: its view, channel, contour and hidden flag.
pub type VariantSource<'a> = (usize, usize, &'a ContourPath, bool);

/// Samples every variant at `samples` points and brings each into
/// correspondence with its view's rest drawing in `rest` (already
/// corresponded, see [`sample_shape`]), so that sample i of a variant is
/// sample i of the rest moved. A variant whose view has no rest drawing is
/// left out (validation refuses it). On failure, returns the variant's
/// index and the reason.
pub fn sample_variants(
    rest: &[Option<SampledContour>],
    variants: &[VariantSource],
    samples: usize,
) -> Result<Vec<VariantDrawing>, (usize, ContourPathError)> {
    let mut sampled = Vec::with_capacity(variants.len());
    for (i, &(view, channel, path, hidden)) in variants.iter().enumerate() {
        let Some(Some(base)) = rest.get(view) else {
            continue;
        };
        let contour = sample_contour(path, samples).map_err(|e| (i, e))?;
        let map = best_index_map(
            &contour.points,
            DMat2::IDENTITY,
            false,
            &base.points,
            contour.closed,
        );
        sampled.push(VariantDrawing {
            view,
            channel,
            points: remap(&contour.points, DMat2::IDENTITY, map),
            hidden,
        });
    }
    Ok(sampled)
}

/// The orientation-space input of one shape from its corresponded contours.
pub fn shape_views(
    sampled: &[Option<SampledContour>],
    hidden: &[bool],
    symmetric: bool,
    closed: bool,
    anchored: bool,
    opaque: bool,
) -> ShapeViews {
    ShapeViews {
        variants: Vec::new(),
        drawings: sampled
            .iter()
            .zip(hidden)
            .map(|(c, &hidden)| {
                c.as_ref().map(|c| KeyDrawing {
                    points: c.points.clone(),
                    hidden,
                })
            })
            .collect(),
        symmetric,
        closed,
        anchored,
        opaque,
    }
}

/// The contour paths of `parsed`, one per view (`None` where not drawn).
fn paths_of(parsed: &ParsedShape) -> Vec<Option<&ContourPath>> {
    parsed
        .contours
        .iter()
        .map(|c| c.as_ref().map(|c| &c.path))
        .collect()
}

/// A whole scene turned into its 2.5D model.
#[derive(Clone, Debug)]
pub struct Model {
    /// Key and derived views with every shape's drawings.
    pub space: OrientationSpace,
    /// Shape names, in file order.
    pub names: Vec<String>,
    /// The largest extent of any key drawing from the origin (model units).
    pub size: f64,
    /// The scene's overlap and visibility rules.
    pub rules: ViewRules,
    /// Each shape's boolean expression, if it has one.
    pub booleans: Vec<Option<BooleanExpr>>,
    /// Parameter names, in the scene's order (values are given in it).
    pub parameters: Vec<String>,
    /// The scene's part turns, with their pivots.
    pub turns: Vec<PartTurn>,
    /// The parameters that drive the turns.
    pub bindings: Vec<crate::math::part_turn::TurnBinding>,
    /// Where the model (and each turned part) may be turned.
    pub range: crate::math::orientation_range::OrientationRange,
}

impl Model {
    /// Builds the model of a validated scene; sampling problems (a contour too
    /// degenerate to sample) come back located in the file.
    pub fn build(loaded: &LoadedScene) -> Result<Self, SceneErrors> {
        let def = &loaded.def;
        let (inputs, problems, size) = sample_scene(loaded);
        if !problems.is_empty() {
            return Err(SceneErrors::locate(&loaded.file, &loaded.source, problems));
        }
        let space = scene_space(loaded, &inputs)?;
        let located = |field: &'static str, bad: Vec<(usize, String)>| {
            let problems = bad
                .into_iter()
                .map(|(i, m)| Diagnostic::new(vec![Field(field), Index(i)], m))
                .collect();
            SceneErrors::locate(&loaded.file, &loaded.source, problems)
        };
        let bindings = crate::scene::part_turns::resolve_bindings(def)
            .map_err(|bad| located("bindings", bad))?;
        let resolved =
            crate::scene::part_turns::resolve_turns(def).map_err(|bad| located("turns", bad))?;
        let resolved = crate::scene::part_turns::with_bound_parts(resolved, &bindings);
        let turns =
            super::part_turns::with_pivots(&space, &inputs, &loaded.parsed.paint, &resolved);
        Ok(Self {
            space,
            names: def.shapes.iter().map(|s| s.name.clone()).collect(),
            size,
            rules: loaded.parsed.rules.clone(),
            booleans: loaded
                .parsed
                .shapes
                .iter()
                .map(|s| s.boolean.clone())
                .collect(),
            parameters: def.parameters.iter().map(|p| p.name.clone()).collect(),
            turns,
            bindings,
            range: crate::scene::range::orientation_range(def),
        })
    }

    /// The model at `orientation`, under its view rules, with the regions
    /// of its boolean shapes.
    pub fn pose(&self, orientation: Orientation) -> ModelPose {
        self.pose_with(orientation, &[])
    }

    /// [`Self::pose`] with parameter `values` (one per parameter, in the
    /// scene's order; missing ones at rest).
    pub fn pose_with(&self, orientation: Orientation, values: &[f64]) -> ModelPose {
        let mut weights = Vec::new();
        self.space.expressions().weights_into(values, &mut weights);
        let mut pose = ModelPose::default();
        let clamp = |o| self.range.clamp(o);
        let mut turns = Vec::new();
        crate::math::part_turn::bound_turns(&self.turns, &self.bindings, values, &mut turns);
        pose_model_turned_into(
            &self.space,
            &self.rules,
            orientation,
            &weights,
            &turns,
            &clamp,
            &mut pose,
        );
        if self.booleans.iter().any(Option::is_some) {
            let operand = |s: usize| pose.shapes.get(s).map(|p| (p.points.as_slice(), false));
            let regions = self
                .booleans
                .iter()
                .map(|b| b.as_ref().map(|b| b.evaluate(&operand)))
                .collect();
            pose.regions = regions;
        }
        pose
    }
}

/// Every shape of the scene sampled (across the compute task pool's
/// threads): the orientation-space inputs of the shapes that sampled, the
/// problems (unlocated) of those that did not, and the largest contour
/// extent.
fn sample_scene(loaded: &LoadedScene) -> (Vec<ShapeViews>, Vec<Diagnostic>, f64) {
    let def = &loaded.def;
    let mut inputs = Vec::with_capacity(def.shapes.len());
    let mut problems = Vec::new();
    let mut size: f64 = 0.0;
    // Shapes sample independently: across the compute task pool's threads.
    let pool = ComputeTaskPool::get_or_init(TaskPool::default);
    let sampled_shapes = pool.scope(|scope| {
        for parsed in &loaded.parsed.shapes {
            scope.spawn(async move { sample_shape(&paths_of(parsed), parsed.samples) });
        }
    });
    for (s, ((shape, parsed), sampled)) in def
        .shapes
        .iter()
        .zip(&loaded.parsed.shapes)
        .zip(sampled_shapes)
        .enumerate()
    {
        size = paths_of(parsed)
            .iter()
            .flatten()
            .map(|p| p.extent())
            .fold(size, f64::max);
        match sampled {
            Ok(sampled) => inputs.push(shape_input(s, shape, parsed, &sampled, &mut problems)),
            Err((view, e)) => {
                let view_name = def.views[view].name.clone();
                problems.push(Diagnostic::new(
                    vec![
                        Field("shapes"),
                        Index(s),
                        Field("contours"),
                        Key(view_name.clone()),
                    ],
                    format!("shape {:?}, view {view_name:?}: {e}", shape.name),
                ));
            }
        }
    }
    (inputs, problems, size)
}

/// The orientation-space input of shape `s` from its sampled contours, with
/// its variants sampled (a variant that fails adds to `problems`).
fn shape_input(
    s: usize,
    shape: &ShapeDef,
    parsed: &ParsedShape,
    sampled: &[Option<SampledContour>],
    problems: &mut Vec<Diagnostic>,
) -> ShapeViews {
    let hidden: Vec<bool> = parsed
        .contours
        .iter()
        .map(|c| c.as_ref().is_some_and(|c| c.hidden))
        .collect();
    let mut views = shape_views(
        sampled,
        &hidden,
        shape.symmetric,
        shape.closed,
        shape.anchored,
        shape.paints_fill(),
    );
    let sources: Vec<VariantSource> = parsed
        .variants
        .iter()
        .map(|v| (v.view, v.channel, &v.path, v.hidden))
        .collect();
    match sample_variants(sampled, &sources, parsed.samples) {
        Ok(variants) => views.variants = variants,
        Err((i, e)) => problems.push(Diagnostic::new(
            vec![
                Field("shapes"),
                Index(s),
                Field("variants"),
                Index(i),
                Field("contour"),
            ],
            format!("shape {:?}, variant {i}: {e}", shape.name),
        )),
    }
    views
}

/// The scene's orientation space from the shapes' `inputs`, with its hull
/// setting and (where the paint asks for them) its swap depth bumps.
fn scene_space(
    loaded: &LoadedScene,
    inputs: &[ShapeViews],
) -> Result<OrientationSpace, SceneErrors> {
    let def = &loaded.def;
    let views: Vec<Orientation> = def
        .views
        .iter()
        .map(|v| Orientation::from_degrees(v.pitch, v.yaw))
        .collect();
    let mut space = OrientationSpace::build_expressed(
        &views,
        inputs,
        &loaded.parsed.paint,
        loaded.parsed.expressions.clone(),
    )
    .map_err(|e| {
        SceneErrors::single(
            &loaded.file,
            format!("cannot build the orientation space: {e}"),
        )
    })?;
    // A model that reads well from everywhere holds nothing beyond its drawings.
    space.set_holds_beyond_hull(def.range != crate::scene::format::RangeDef::Everywhere);
    if loaded.parsed.paint.least_overlap_swaps {
        let bumps = place_swaps(&space);
        space.set_depth_bumps(bumps);
    }
    Ok(space)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::polygon::signed_area;

    /// A circle of radius 1 as `n` line segments, starting at angle `start`
    /// (radians), clockwise when `clockwise`.
    fn polygon_circle(n: usize, start: f64, clockwise: bool) -> ContourPath {
        let sign = if clockwise { -1.0 } else { 1.0 };
        let mut data = String::new();
        for i in 0..n {
            let t = start + sign * std::f64::consts::TAU * i as f64 / n as f64;
            data.push_str(&format!(
                "{} {} {} ",
                if i == 0 { "M" } else { "L" },
                t.cos(),
                t.sin()
            ));
        }
        data.push('Z');
        ContourPath::parse_svg(&data, true).unwrap()
    }

    #[test]
    fn drawings_with_different_nodes_starts_and_directions_do_not_twist() {
        // Three drawings of the same circle: 7 nodes CCW from 0°, 12 nodes CW
        // from 100°, 40 nodes CCW from 250°.
        let a = polygon_circle(7, 0.0, false);
        let b = polygon_circle(12, 100f64.to_radians(), true);
        let c = polygon_circle(40, 250f64.to_radians(), false);
        let sampled = sample_shape(&[Some(&a), Some(&b), Some(&c)], 120).unwrap();
        let contours: Vec<_> = sampled.iter().flatten().collect();
        for contour in &contours {
            assert_eq!(contour.points.len(), 120);
            assert!(signed_area(&contour.points) > 0.0, "all counter-clockwise");
        }
        // Corresponding samples sit at the same angle (within the polygons' own
        // deviation from a circle), so every 50/50 blend keeps the area.
        for pair in [(0, 1), (0, 2), (1, 2)] {
            let (p, q) = (&contours[pair.0].points, &contours[pair.1].points);
            let blend: Vec<_> = p
                .iter()
                .zip(q.iter())
                .map(|(a, b)| (*a + *b) * 0.5)
                .collect();
            let ratio = signed_area(&blend) / signed_area(p).min(signed_area(q));
            assert!(ratio > 0.97, "pair {pair:?}: blended area ratio {ratio}");
        }
    }

    #[test]
    fn an_open_stroke_drawn_backwards_is_turned_around_with_its_normals() {
        let forward = ContourPath::parse_svg("M 0 0 C 1 1 2 1 3 0", false).unwrap();
        let backward = ContourPath::parse_svg("M 3 0 C 2 1 1 1 0 0", false).unwrap();
        let sampled = sample_shape(&[Some(&forward), None, Some(&backward)], 50).unwrap();
        let (f, b) = (sampled[0].as_ref().unwrap(), sampled[2].as_ref().unwrap());
        assert!(sampled[1].is_none());
        for i in 0..50 {
            assert!(f.points[i].distance(b.points[i]) < 1e-9, "sample {i}");
            assert!(f.normals[i].distance(b.normals[i]) < 1e-9, "normal {i}");
        }
    }
}
