//! Composition of the pure stages: parsed contours → sampled and corresponded
//! contours → orientation space. Used by the ECS systems (one shape or one
//! space at a time) and by the command line (a whole scene at once).

use crate::math::DMat2;
use crate::math::contour_path::{ContourPath, ContourPathError};
use crate::math::contour_sampling::{SampledContour, sample_contour};
use crate::math::correspondence::{best_index_map, remap};
use crate::math::orientation::Orientation;
use crate::math::orientation_space::{KeyDrawing, OrientationSpace, ShapeViews};
use crate::math::pose::{ModelPose, pose_model};
use crate::scene::diagnostic::{Diagnostic, SceneErrors};
use crate::scene::file::LoadedScene;
use crate::scene::source_map::PathKey::{Field, Index, Key};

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

/// The orientation-space input of one shape from its corresponded contours.
pub fn shape_views(
    sampled: &[Option<SampledContour>],
    hidden: &[bool],
    symmetric: bool,
    closed: bool,
) -> ShapeViews {
    ShapeViews {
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
    }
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
}

impl Model {
    /// Builds the model of a validated scene; sampling problems (a contour too
    /// degenerate to sample) come back located in the file.
    pub fn build(loaded: &LoadedScene) -> Result<Self, SceneErrors> {
        let def = &loaded.def;
        let mut inputs = Vec::with_capacity(def.shapes.len());
        let mut problems = Vec::new();
        let mut size: f64 = 0.0;
        for (s, (shape, parsed)) in def.shapes.iter().zip(&loaded.parsed.shapes).enumerate() {
            let paths: Vec<Option<&ContourPath>> = parsed
                .contours
                .iter()
                .map(|c| c.as_ref().map(|c| &c.path))
                .collect();
            size = paths
                .iter()
                .flatten()
                .map(|p| p.extent())
                .fold(size, f64::max);
            match sample_shape(&paths, parsed.samples) {
                Ok(sampled) => {
                    let hidden: Vec<bool> = parsed
                        .contours
                        .iter()
                        .map(|c| c.as_ref().is_some_and(|c| c.hidden))
                        .collect();
                    inputs.push(shape_views(
                        &sampled,
                        &hidden,
                        shape.symmetric,
                        shape.closed,
                    ));
                }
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
        if !problems.is_empty() {
            return Err(SceneErrors::locate(&loaded.file, &loaded.source, problems));
        }
        let views: Vec<Orientation> = def
            .views
            .iter()
            .map(|v| Orientation::from_degrees(v.pitch, v.yaw))
            .collect();
        let space = OrientationSpace::build(&views, &inputs).map_err(|e| {
            SceneErrors::single(
                &loaded.file,
                format!("cannot build the orientation space: {e}"),
            )
        })?;
        Ok(Self {
            space,
            names: def.shapes.iter().map(|s| s.name.clone()).collect(),
            size,
        })
    }

    /// The model at `orientation`.
    pub fn pose(&self, orientation: Orientation) -> ModelPose {
        pose_model(&self.space, orientation)
    }
}
