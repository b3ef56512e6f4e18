//! SVG import: key views drawn in a vector editor become a scene.
//!
//! Each view is one SVG file. `usvg` parses it and normalises it: transforms
//! are resolved, units converted to pixels, and `rect`, `circle`, `ellipse`,
//! `polygon`, `polyline` and `line` become paths. What usvg drops is read from
//! the XML itself (`roxmltree`): Inkscape's `inkscape:label` and the `<g>`
//! hierarchy.
//!
//! **Matching.** Elements of different views are the same shape when they
//! share an `id`; where the ids differ (editors number them), a shared
//! `inkscape:label` matches them. The shape is named by its label, else its
//! id. A shape missing from a view is simply not drawn there (hidden).
//!
//! **Subpaths.** A path with several subpaths becomes several shapes, one per
//! subpath, named `name`, `name#2`, … and matched across views by position.
//! Holes are not cut: an inner subpath is a shape of its own (version 1 of
//! the format has one contour per shape and view).
//!
//! **Style.** A fill becomes the shape's material, one material per distinct
//! colour (gradients: their first stop), named after the nearest basic colour
//! (`green`, `dark_red`, … with `_2`, `_3` for further shades). `fill-rule`
//! is kept. A stroke becomes the shape's outline, its width in pixels of the
//! SVG page. An element with a stroke and no fill becomes an outline-only
//! shape when closed, an open stroke otherwise. A view that paints a shape
//! otherwise than its first view gives it per-view `styles` (`styles.rs`).
//!
//! **Clips.** A clip path (or a mask, taken as its shape) around an element
//! becomes a hidden shape of its own, named by its id and matched across
//! views like any element; the clipped shapes show its intersection with
//! their own region (`boolean`).
//!
//! **Placement.** A view's page is mapped into model space, y up: the origin
//! is the centre of the bounding box of the view's drawing
//! ([`Origin::BoundingBox`]; only the shapes it shares with other views
//! count, so a detail drawn in one view does not shift it), the page's
//! centre, or the page's own origin (its top-left corner); one scale for all
//! views, by default the one that makes the largest drawing 2 units across.

use super::color::Color;
use super::format::{
    DEFAULT_SAMPLES, FillRule, LightDef, MaterialDef, OutlineDef, SCENE_FORMAT_VERSION, SceneDef,
    ShapeDef, StrokeUnits, TimelineDef, ViewDef,
};
use super::parts::group_paths;
use crate::math::DVec2;
use crate::math::contour_path::ContourPath;
use std::collections::HashMap;
use std::fmt;
use std::fmt::Write;

mod elements;
mod matching;
mod read;
mod reveal;
mod shapes;
mod styles;
#[cfg(test)]
mod tests;
mod variants;

use elements::*;
use matching::*;
use read::*;
use shapes::*;
use styles::*;
pub use variants::SvgVariant;

/// Where the model-space origin sits on each view's page.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Origin {
    /// The centre of the bounding box of the view's drawing.
    #[default]
    BoundingBox,
    /// The centre of the page.
    PageCenter,
    /// The page's own origin (its top-left corner).
    Page,
}

/// How page units become model units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale {
    /// The largest drawing of all views is 2 model units across.
    Unit,
    /// Model units per SVG pixel.
    Factor(f64),
}

/// One view to import: its name, orientation (degrees) and SVG text.
#[derive(Clone, Debug)]
pub struct SvgView {
    /// View name in the scene.
    pub name: String,
    /// Degrees in [−90, 90].
    pub pitch: f64,
    /// Degrees.
    pub yaw: f64,
    /// The file, as named in messages.
    pub file: String,
    /// The SVG document.
    pub text: String,
}

/// Import settings.
#[derive(Clone, Copy, Debug)]
pub struct ImportOptions {
    /// Samples per contour.
    pub samples: usize,
    /// Placement of each page's origin.
    pub origin: Origin,
    /// Page to model scale.
    pub scale: Scale,
    /// Whether groups become parts.
    pub groups: GroupMode,
    /// The model is left/right symmetric (the scene's `mirror`).
    pub mirror: bool,
}

impl Default for ImportOptions {
    fn default() -> Self {
        Self {
            samples: DEFAULT_SAMPLES,
            origin: Origin::default(),
            scale: Scale::Unit,
            groups: GroupMode::default(),
            mirror: false,
        }
    }
}

/// Why an import failed: the file (when one is at fault) and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ImportError {
    /// The file at fault, if any.
    pub file: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(file) => write!(f, "{file}: {}", self.message),
            None => write!(f, "{}", self.message),
        }
    }
}

impl std::error::Error for ImportError {}

/// A scene built from SVG views, with what was skipped on the way.
#[derive(Clone, Debug)]
pub struct Imported {
    /// The scene.
    pub scene: SceneDef,
    /// Elements left out, each naming its file and why.
    pub warnings: Vec<String>,
}

/// How import treats the SVG's groups.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum GroupMode {
    /// Every named group is a part (one anchor, sorted as a unit, its drawn
    /// order kept inside), except a group that holds a whole drawing.
    #[default]
    Parts,
    /// Groups are recorded for organising only.
    Folders,
}

/// Imports the views into one scene (see the module docs).
pub fn import_svg_views(
    views: &[SvgView],
    options: &ImportOptions,
) -> Result<Imported, ImportError> {
    import_svg_with_variants(views, &[], options)
}

/// [`import_svg_views`] with variant files: each file's shapes become
/// variants of its key view's shapes at its parameter values
/// ([`variants`]), matched to them like any view's elements and placed
/// on the page as that view is; the parameters met are declared.
pub fn import_svg_with_variants(
    views: &[SvgView],
    variant_files: &[SvgVariant],
    options: &ImportOptions,
) -> Result<Imported, ImportError> {
    if views.is_empty() {
        return Err(ImportError {
            file: None,
            message: "no view to import: give at least one --view".into(),
        });
    }
    let mut warnings = Vec::new();
    let rest = views.len();
    // Each variant file as one more page of its view's.
    let mut all: Vec<SvgView> = views.to_vec();
    let mut sources = Vec::with_capacity(variant_files.len());
    for variant in variant_files {
        let source = variants::source_view(views, variant)?;
        sources.push(source);
        all.push(SvgView {
            name: variant.label(),
            pitch: views[source].pitch,
            yaw: views[source].yaw,
            file: variant.file.clone(),
            text: variant.text.clone(),
        });
    }
    let mut parsed: Vec<(Vec<Element>, DVec2)> = Vec::with_capacity(all.len());
    let mut wrappers: Vec<Vec<String>> = Vec::with_capacity(rest);
    for (v, view) in all.iter().enumerate() {
        let wrapper = v.checked_sub(rest).map(|i| wrappers[sources[i]].as_slice());
        let (elements, page, wrapping) = read_view(view, wrapper, &mut warnings)?;
        if v < rest {
            wrappers.push(wrapping);
        }
        parsed.push((elements, page));
    }
    let elements: Vec<&[Element]> = parsed.iter().map(|(els, _)| els.as_slice()).collect();
    let keys = match_elements(&elements);
    require_a_shared_shape(views, &keys[..rest])?;
    let mut placement = Placement::new(&parsed[..rest], &keys[..rest], options);
    for &source in &sources {
        placement.origins.push(placement.origins[source]);
    }
    let (mut shapes, materials, mut orders) =
        build_shapes(&all, rest, &elements, &keys, &placement, &mut warnings);
    let (parameters, values) =
        variants::move_variants(&mut shapes, views, variant_files, &all[rest..])?;
    let swapped = reveal::swapped_orders(&mut orders, &sources);
    let view_defs = views
        .iter()
        .zip(&orders)
        .enumerate()
        .map(|(k, (v, order))| ViewDef {
            name: v.name.clone(),
            pitch: v.pitch,
            yaw: v.yaw,
            order: order.iter().map(|&s| shapes[s].name.clone()).collect(),
            variant_orders: swapped
                .iter()
                .filter(|(page, _)| sources[*page] == k)
                .map(|(page, order)| reveal::variant_order(&shapes, order, &values[*page]))
                .collect(),
        })
        .collect();
    shapes.retain(|s| !s.contours.is_empty());
    let used: Vec<&str> = shapes.iter().map(|s| s.material.as_str()).collect();
    let materials = materials
        .into_iter()
        .filter(|m| used.contains(&m.name.as_str()))
        .collect();
    let parts = match options.groups {
        GroupMode::Parts => group_paths(&shapes),
        GroupMode::Folders => Vec::new(),
    };
    let scene = SceneDef {
        version: SCENE_FORMAT_VERSION,
        name: String::new(),
        samples: options.samples,
        views: view_defs,
        materials,
        shapes,
        parts,
        mirror: options.mirror,
        pairs: Vec::new(),
        range: Default::default(),
        parameters,
        turns: Vec::new(),
        bindings: Vec::new(),
        physics: Vec::new(),
        overlaps: Vec::new(),
        visibility: Vec::new(),
        complementary: Vec::new(),
        swap_placement: Default::default(),
        light: LightDef::default(),
        timeline: TimelineDef::default(),
        shading: Default::default(),
        tracking: None,
    };
    Ok(Imported { scene, warnings })
}

/// With several views, at least one shape must be drawn in two of them, or
/// nothing ties the drawings together.
fn require_a_shared_shape(views: &[SvgView], keys: &[Vec<usize>]) -> Result<(), ImportError> {
    if views.len() < 2 {
        return Ok(());
    }
    let mut views_of_key: HashMap<usize, Vec<usize>> = HashMap::new();
    for (v, view_keys) in keys.iter().enumerate() {
        for &k in view_keys {
            views_of_key.entry(k).or_default().push(v);
        }
    }
    let shared = views_of_key
        .values()
        .any(|vs| vs.iter().any(|&v| v != vs[0]));
    if shared {
        return Ok(());
    }
    let files = views
        .iter()
        .map(|v| v.file.as_str())
        .collect::<Vec<_>>()
        .join(", ");
    Err(ImportError {
        file: None,
        message: format!(
            "no element is shared between the views ({files}): give the drawings of one shape the same id \
             (or inkscape:label) in every view, e.g. id=\"head\" in each file"
        ),
    })
}

/// Page → model mapping: each view's origin on its page, one scale for all.
struct Placement {
    origins: Vec<DVec2>,
    scale: f64,
}

impl Placement {
    fn new(parsed: &[(Vec<Element>, DVec2)], keys: &[Vec<usize>], options: &ImportOptions) -> Self {
        let extents: Vec<(DVec2, DVec2)> = parsed
            .iter()
            .map(|(els, _)| drawing_bounds(els.iter()))
            .collect();
        // Centring uses the shapes a view shares with other views, so that a
        // detail drawn in one view only (an arm, a shadow) does not shift it.
        let shared_key = |k: usize| {
            keys.iter()
                .filter(|view_keys| view_keys.contains(&k))
                .count()
                > 1
        };
        let centres: Vec<DVec2> = parsed
            .iter()
            .zip(keys)
            .zip(&extents)
            .map(|(((els, _), view_keys), (lo, hi))| {
                let shared: Vec<&Element> = els
                    .iter()
                    .zip(view_keys)
                    .filter(|(_, k)| shared_key(**k))
                    .map(|(e, _)| e)
                    .collect();
                let (lo, hi) = if shared.is_empty() {
                    (*lo, *hi)
                } else {
                    drawing_bounds(shared.into_iter())
                };
                0.5 * (lo + hi)
            })
            .collect();
        let scale = match options.scale {
            Scale::Factor(f) => f,
            Scale::Unit => {
                let largest = extents
                    .iter()
                    .map(|(lo, hi)| (*hi - *lo).max_element())
                    .fold(0.0, f64::max);
                if largest > 0.0 { 2.0 / largest } else { 1.0 }
            }
        };
        let origins = parsed
            .iter()
            .zip(&centres)
            .map(|((_, page), centre)| match options.origin {
                Origin::BoundingBox => *centre,
                Origin::PageCenter => 0.5 * *page,
                Origin::Page => DVec2::ZERO,
            })
            .collect();
        Self { origins, scale }
    }

    /// The model point (y up) of page point `p` (y down) of view `v`.
    fn to_model(&self, v: usize, p: DVec2) -> DVec2 {
        let o = self.origins[v];
        DVec2::new(p.x - o.x, o.y - p.y) * self.scale
    }
}

/// The shapes, in order of first appearance (the first view's document
/// order, then the others'), with their materials, and each view's paint
/// order (its document order) as shape indices. A subpath whose path data
/// does not parse is skipped with a warning.
fn build_shapes(
    views: &[SvgView],
    rest_views: usize,
    elements: &[&[Element]],
    keys: &[Vec<usize>],
    placement: &Placement,
    warnings: &mut Vec<String>,
) -> (Vec<ShapeDef>, Vec<MaterialDef>, Vec<Vec<usize>>) {
    let mut shapes: Vec<ShapeDef> = Vec::new();
    let mut shape_index: HashMap<(usize, usize), usize> = HashMap::new();
    let mut materials: Vec<MaterialDef> = Vec::new();
    let mut used_names = std::collections::HashSet::new();
    let mut orders: Vec<Vec<usize>> = vec![Vec::new(); views.len()];
    // (view, element) → its shapes, for clip paths to be found by.
    let mut element_shapes: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    // Shape → its paint in each view it is drawn in (clip paths aside).
    let mut paints: Vec<Vec<(usize, ViewPaint)>> = Vec::new();
    let kinds = shape_kinds(elements, keys);
    for (v, view_elements) in elements.iter().enumerate() {
        for (e, element) in view_elements.iter().enumerate() {
            let base_name = element
                .qualified_name()
                .unwrap_or_else(|| format!("shape_{}", shapes.len() + 1));
            for (k, subpath) in element.subpaths.iter().enumerate() {
                let key = (keys[v][e], k);
                let kind = kinds
                    .get(&key)
                    .copied()
                    .unwrap_or_else(|| subpath.kind(&element.style));
                let index = match shape_index.get(&key) {
                    Some(&i) => i,
                    None => {
                        let name = unique_name(
                            if k == 0 {
                                base_name.clone()
                            } else {
                                format!("{base_name}#{}", k + 1)
                            },
                            &mut used_names,
                        );
                        let shape = new_shape(name, element, kind, placement.scale, &mut materials);
                        shapes.push(shape);
                        shape_index.insert(key, shapes.len() - 1);
                        shapes.len() - 1
                    }
                };
                let shape = &mut shapes[index];
                let data = path_data(subpath, shape.closed, |p| placement.to_model(v, p));
                if let Err(e) = ContourPath::parse_svg(&data, shape.closed) {
                    warnings.push(format!(
                        "{}: skipped {} (shape {:?}): {e}",
                        views[v].file,
                        describe(element),
                        shape.name
                    ));
                    continue;
                }
                if shape.contours.get(&views[v].name).is_none() {
                    shape.contours.0.push((views[v].name.clone(), data));
                    if element.is_clip {
                        shape.hidden.push(views[v].name.clone());
                    } else if v < rest_views {
                        paints.resize(paints.len().max(index + 1), Vec::new());
                        paints[index].push((v, ViewPaint::of(&element.style, placement.scale)));
                    }
                    orders[v].push(index);
                }
                element_shapes.entry((v, e)).or_default().push(index);
            }
        }
    }
    clip_shapes(elements, &element_shapes, &mut shapes);
    let differing = per_view_styles(&views[..rest_views], &mut shapes, &materials, &paints);
    if !differing.is_empty() {
        warnings.push(format!("style differs per view: {}", differing.join("; ")));
    }
    (shapes, materials, orders)
}

/// What each shape (element key, subpath) becomes, from every view that
/// draws it: a region where every view closes it; where some view leaves
/// it open, an open shape, filled to its chord (`open_fill`) when some
/// view fills it — a nose drawn as a line at the front and as a filled
/// shape at the side — and a stroke otherwise.
fn shape_kinds(
    elements: &[&[Element]],
    keys: &[Vec<usize>],
) -> HashMap<(usize, usize), SubpathKind> {
    let mut seen: HashMap<(usize, usize), (bool, bool)> = HashMap::new();
    for (v, view_elements) in elements.iter().enumerate() {
        for (e, element) in view_elements.iter().enumerate() {
            for (k, subpath) in element.subpaths.iter().enumerate() {
                let kind = subpath.kind(&element.style);
                let fills = match kind {
                    SubpathKind::Region => element.style.fill.is_some(),
                    SubpathKind::OpenFilled => true,
                    SubpathKind::Stroke => false,
                };
                let entry = seen.entry((keys[v][e], k)).or_insert((false, false));
                entry.0 |= kind != SubpathKind::Region;
                entry.1 |= fills;
            }
        }
    }
    seen.into_iter()
        .map(|(key, (open, fills))| {
            let kind = match (open, fills) {
                (false, _) => SubpathKind::Region,
                (true, true) => SubpathKind::OpenFilled,
                (true, false) => SubpathKind::Stroke,
            };
            (key, kind)
        })
        .collect()
}

/// Gives every clipped shape its region: itself intersected with each clip
/// path around it (a clip of several subpaths is their union). The first
/// view that clips a shape decides. A clip's shapes join the groups of the
/// first shape they clip and take its material, so that they move on its
/// part's anchor and add no colour of their own.
fn clip_shapes(
    elements: &[&[Element]],
    element_shapes: &HashMap<(usize, usize), Vec<usize>>,
    shapes: &mut [ShapeDef],
) {
    use super::format::BooleanDef;
    for (v, view_elements) in elements.iter().enumerate() {
        for (e, element) in view_elements.iter().enumerate() {
            if element.clips.is_empty() {
                continue;
            }
            let mut operands = Vec::new();
            for clip in &element.clips {
                let region = view_elements
                    .iter()
                    .position(|c| c.is_clip && c.id == *clip);
                let names: Vec<BooleanDef> = region
                    .and_then(|c| element_shapes.get(&(v, c)))
                    .into_iter()
                    .flatten()
                    .map(|&s| BooleanDef::Shape(shapes[s].name.clone()))
                    .collect();
                match names.len() {
                    0 => {}
                    1 => operands.extend(names),
                    _ => operands.push(BooleanDef::Union(names)),
                }
            }
            if operands.is_empty() {
                continue;
            }
            let clip_shapes: Vec<usize> = element
                .clips
                .iter()
                .filter_map(|clip| {
                    view_elements
                        .iter()
                        .position(|c| c.is_clip && c.id == *clip)
                })
                .filter_map(|c| element_shapes.get(&(v, c)))
                .flatten()
                .copied()
                .collect();
            let clipped = element_shapes.get(&(v, e)).into_iter().flatten();
            if let Some(&first) = element_shapes.get(&(v, e)).and_then(|s| s.first()) {
                let (groups, material) =
                    (shapes[first].groups.clone(), shapes[first].material.clone());
                for &c in &clip_shapes {
                    if shapes[c].groups.is_empty() && !groups.is_empty() {
                        shapes[c].groups = groups.clone();
                    }
                    if !shapes[c].contours.is_empty() && shapes[c].material != material {
                        shapes[c].material = material.clone();
                    }
                }
            }
            for &s in clipped {
                let shape = &mut shapes[s];
                if shape.boolean.is_none() && shape.closed {
                    let mut all = vec![BooleanDef::Shape(shape.name.clone())];
                    all.extend(operands.iter().cloned());
                    shape.boolean = Some(BooleanDef::Intersection(all));
                }
            }
        }
    }
}
