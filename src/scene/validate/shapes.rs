//! The shapes' checks: each shape's own settings, its contours (one per
//! view it is drawn in, parsed, `hidden` applied) and its constraint curves,
//! and the correspondence work the scene asks for.

use super::*;

/// The shapes, each with its contours and constraints parsed.
pub(super) fn validate_shapes(
    scene: &SceneDef,
    expressions: &mut crate::math::expression::Expressions,
    problems: &mut Problems,
) -> Vec<ParsedShape> {
    let first_names = first_indices(scene.shapes.iter().map(|s| s.name.as_str()));
    let mut shapes = Vec::with_capacity(scene.shapes.len());
    for (index, shape) in scene.shapes.iter().enumerate() {
        let cx = ShapeCheck {
            scene,
            index,
            shape,
            label: format!("shape {:?}", shape.name),
            first_names: &first_names,
        };
        let material = validate_shape_properties(&cx, problems);
        let contours = parse_shape_contours(&cx, problems);
        let constraints = parse_shape_constraints(&cx, problems);
        let variants = parse_shape_variants(&cx, &contours, expressions, problems);
        shapes.push(ParsedShape {
            material: material.unwrap_or(0),
            contours,
            constraints,
            samples: shape.sample_count(scene),
            boolean: None,
            variants,
        });
    }
    let work: f64 = shapes
        .iter()
        .map(|s| {
            let drawings = s.contours.iter().flatten().count() + s.variants.len();
            (s.samples as f64).powi(2) * drawings as f64
        })
        .sum();
    if work > MAX_CORRESPONDENCE_WORK {
        // The first shape with the most samples: where to lower them.
        let heaviest = (0..shapes.len()).fold(0, |best, i| {
            if shapes[i].samples > shapes[best].samples {
                i
            } else {
                best
            }
        });
        let at = match scene.shapes[heaviest].samples {
            Some(_) => vec![Field("shapes"), Index(heaviest), Field("samples")],
            None => vec![Field("samples")],
        };
        problems.report(
            at,
            format!(
                "the scene asks for {work:.1e} sample comparisons to match its drawings \
                 (samples² per drawing, summed), more than the {MAX_CORRESPONDENCE_WORK:.0e} \
                 Relief builds (minutes of work at that size): use fewer samples; the \
                 largest is shape {:?} with {}",
                scene.shapes[heaviest].name, shapes[heaviest].samples
            ),
        );
    }
    shapes
}

/// One shape being checked, and what its messages need.
pub(super) struct ShapeCheck<'a> {
    pub(super) scene: &'a SceneDef,
    pub(super) index: usize,
    pub(super) shape: &'a ShapeDef,
    /// `shape "NAME"`, the start of its messages.
    pub(super) label: String,
    /// Where each shape name first occurs.
    pub(super) first_names: &'a HashMap<&'a str, usize>,
}

impl ShapeCheck<'_> {
    /// The path of `rest` inside this shape.
    pub(super) fn at(&self, rest: &[PathKey]) -> Vec<PathKey> {
        let mut path = vec![Field("shapes"), Index(self.index)];
        path.extend_from_slice(rest);
        path
    }

    pub(super) fn view_index(&self, name: &str) -> Option<usize> {
        self.scene.views.iter().position(|v| v.name == name)
    }

    /// `unknown view "NAME" (the scene's views: …)`.
    pub(super) fn unknown_view(&self, name: &str) -> String {
        let known = self.scene.views.iter().map(|v| v.name.as_str());
        crate::scene::unknown_name::unknown_name("view", "views", name, known)
    }
}

/// A shape's own settings: fur, name, material (its index, if known),
/// samples, outline, and fill that can show; the material's index.
pub(super) fn validate_shape_properties(cx: &ShapeCheck, problems: &mut Problems) -> Option<usize> {
    let ShapeCheck {
        scene,
        shape,
        label,
        ..
    } = cx;
    let at = |rest: &[PathKey]| cx.at(rest);
    let mut report = |path: Vec<PathKey>, message: String| problems.report(path, message);
    if let Some(fur) = &shape.fur {
        for (field, problem) in fur.problems() {
            report(
                at(&[Field("fur"), Field(field)]),
                format!("{label}: {problem}"),
            );
        }
    }
    if let Some(problem) = name_problem("shape", cx.index, &shape.name, cx.first_names) {
        report(at(&[Field("name")]), problem);
    }
    let material = scene
        .materials
        .iter()
        .position(|m| m.name == shape.material);
    if material.is_none() {
        let known = scene.materials.iter().map(|m| m.name.as_str());
        report(
            at(&[Field("material")]),
            format!(
                "{label}: {}",
                crate::scene::unknown_name::unknown_name(
                    "material",
                    "materials",
                    &shape.material,
                    known
                )
            ),
        );
    }
    if let Some(n) = shape.samples.filter(|n| !SAMPLE_RANGE.contains(n)) {
        report(
            at(&[Field("samples")]),
            format!("{label}: samples must be between 3 and 100000, got {n}"),
        );
    }
    if let Some(outline) = &shape.outline
        && (not_finite(outline.width).is_some() || outline.width <= 0.0)
    {
        report(
            at(&[Field("outline"), Field("width")]),
            format!(
                "{label}: outline width must be a positive number, got {}",
                outline.width
            ),
        );
    }
    if shape.closed && shape.open_fill {
        report(
            at(&[Field("open_fill")]),
            format!(
                "{label} is closed: open_fill is for open shapes (closed: false), which it fills to their chord"
            ),
        );
    }
    validate_view_styles(cx, &mut report);
    let painted_in_a_view = shape.styles.iter().any(|(_, s)| {
        s.fill_opacity.is_some_and(|o| o > 0.0)
            || (s.stroke_opacity.is_some_and(|o| o > 0.0)
                && s.stroke_width.is_some_and(|w| w > 0.0))
    });
    if shape.closed && !shape.filled && shape.outline.is_none() && !painted_in_a_view {
        report(
            at(&[Field("filled")]),
            format!("{label} is not filled and has no outline: it would be invisible"),
        );
    }
    if shape.contours.is_empty() {
        report(
            at(&[Field("contours")]),
            format!("{label} has no contour in any view"),
        );
    }
    material
}

/// A shape's per-view styles: known views, opacities in [0, 1], widths ≥ 0.
fn validate_view_styles(cx: &ShapeCheck, report: &mut impl FnMut(Vec<PathKey>, String)) {
    let ShapeCheck { shape, label, .. } = cx;
    for (view_name, style) in shape.styles.iter() {
        let here = |field: &'static str| {
            let mut path = cx.at(&[Field("styles"), Key(view_name.to_string())]);
            if !field.is_empty() {
                path.push(Field(field));
            }
            path
        };
        if cx.view_index(view_name).is_none() {
            report(
                here(""),
                format!("{label}: style for {}", cx.unknown_view(view_name)),
            );
        }
        let opacities = [
            ("fill_opacity", style.fill_opacity),
            ("stroke_opacity", style.stroke_opacity),
        ];
        for (field, value) in opacities {
            if let Some(x) = value
                && (not_finite(x).is_some() || !(0.0..=1.0).contains(&x))
            {
                report(
                    here(field),
                    format!(
                        "{label}, view {view_name:?}: {field} must be between 0 and 1, got {x}"
                    ),
                );
            }
        }
        if let Some(w) = style.stroke_width
            && (not_finite(w).is_some() || w < 0.0)
        {
            report(
                here("stroke_width"),
                format!("{label}, view {view_name:?}: stroke_width must be a number ≥ 0, got {w}"),
            );
        }
    }
}

/// A shape's contours, one per view it is drawn in, parsed, with `hidden`
/// applied.
pub(super) fn parse_shape_contours(
    cx: &ShapeCheck,
    problems: &mut Problems,
) -> Vec<Option<ViewContour>> {
    let ShapeCheck {
        scene,
        shape,
        label,
        ..
    } = cx;
    let at = |rest: &[PathKey]| cx.at(rest);
    let view_index = |name: &str| cx.view_index(name);
    let mut report = |path: Vec<PathKey>, message: String| problems.report(path, message);
    let mut contours: Vec<Option<ViewContour>> = vec![None; scene.views.len()];
    for (view_name, data) in shape.contours.iter() {
        let here = at(&[Field("contours"), Key(view_name.to_string())]);
        let Some(v) = view_index(view_name) else {
            report(here, format!("{label}: {}", cx.unknown_view(view_name)));
            continue;
        };
        match ContourPath::parse_svg(data, shape.closed) {
            Ok(path) => {
                contours[v] = Some(ViewContour {
                    path,
                    hidden: false,
                })
            }
            Err(e) => report(here, format!("{label}, view {view_name:?}: {e}")),
        }
    }
    for (h, view_name) in shape.hidden.iter().enumerate() {
        match view_index(view_name) {
            Some(v) => {
                if let Some(c) = contours[v].as_mut() {
                    c.hidden = true;
                }
            }
            None => report(
                at(&[Field("hidden"), Index(h)]),
                format!("{label}: hidden in {}", cx.unknown_view(view_name)),
            ),
        }
    }
    contours
}

/// A shape's shading-constraint curves, parsed.
pub(super) fn parse_shape_constraints(
    cx: &ShapeCheck,
    problems: &mut Problems,
) -> Vec<ParsedConstraint> {
    let ShapeCheck { shape, label, .. } = cx;
    let at = |rest: &[PathKey]| cx.at(rest);
    let view_index = |name: &str| cx.view_index(name);
    let mut report = |path: Vec<PathKey>, message: String| problems.report(path, message);
    let mut constraints = Vec::new();
    for (c, constraint) in shape.constraints.iter().enumerate() {
        let here = |field| at(&[Field("constraints"), Index(c), Field(field)]);
        let view = view_index(&constraint.view);
        if view.is_none() {
            report(
                here("view"),
                format!(
                    "{label}: constraint {c} is drawn in {}",
                    cx.unknown_view(&constraint.view)
                ),
            );
        }
        if let Some(problem) = not_finite(constraint.strength) {
            report(
                here("strength"),
                format!("{label}: constraint {c} strength is {problem}"),
            );
        }
        let closed = matches!(constraint.kind, ConstraintKind::Bump | ConstraintKind::Dent);
        match ContourPath::parse_svg(&constraint.path, closed) {
            Ok(path) => {
                if let Some(view) = view {
                    constraints.push(ParsedConstraint {
                        view,
                        kind: constraint.kind,
                        path,
                        strength: constraint.strength,
                    });
                }
            }
            Err(ContourPathError::ClosedButShapeIsOpen) => report(
                here("path"),
                format!(
                    "{label}: constraint {c} is a {:?}, an open curve, but its path closes with Z",
                    constraint.kind
                ),
            ),
            Err(e) => report(here("path"), format!("{label}: constraint {c}: {e}")),
        }
    }
    constraints
}
