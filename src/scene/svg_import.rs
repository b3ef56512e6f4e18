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
//! shape when closed, an open stroke otherwise.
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
use super::ordered_map::OrderedMap;
use super::parts::group_paths;
use crate::math::DVec2;
use crate::math::contour_path::ContourPath;
use std::collections::HashMap;
use std::fmt;
use std::fmt::Write;

/// The Inkscape namespace, for `inkscape:label`.
const INKSCAPE: &str = "http://www.inkscape.org/namespaces/inkscape";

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
}

impl Default for ImportOptions {
    fn default() -> Self {
        Self {
            samples: DEFAULT_SAMPLES,
            origin: Origin::default(),
            scale: Scale::Unit,
            groups: GroupMode::default(),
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

/// One subpath, in page pixels (y down).
#[derive(Clone, Debug)]
struct Subpath {
    start: DVec2,
    /// Each segment's control points after the start: 1 (line), 2 (quadratic) or 3 (cubic).
    segments: Vec<Vec<DVec2>>,
    closed: bool,
}

/// What a subpath becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SubpathKind {
    /// A closed region (closed with `Z`, or filled with no stroke).
    Region,
    /// An open path with a fill and a stroke: filled as if closed, its
    /// stroke left open (as SVG paints it).
    OpenFilled,
    /// An open stroke.
    Stroke,
}

impl Subpath {
    /// How the subpath is drawn: closed with `Z` → a region; open and
    /// filled, enclosing an area → a region when it has no stroke (nothing
    /// shows the open end), filled-open when it has one; otherwise a stroke
    /// (a `<line>`, which SVG fills black by default but paints only by its
    /// stroke, encloses no area).
    fn kind(&self, style: &Style) -> SubpathKind {
        if self.closed {
            return SubpathKind::Region;
        }
        if style.fill.is_none() {
            return SubpathKind::Stroke;
        }
        let mut points = vec![self.start];
        points.extend(self.segments.iter().flatten().copied());
        let area = crate::math::polygon::signed_area(&points).abs();
        let length = crate::math::polygon::polyline_length(&points, true);
        match (style.stroke.is_some(), area > 1e-6 * length * length) {
            (false, _) => SubpathKind::Region,
            (true, true) => SubpathKind::OpenFilled,
            (true, false) => SubpathKind::Stroke,
        }
    }
}

/// The style of an element as the scene needs it.
#[derive(Clone, Debug)]
struct Style {
    fill: Option<Color>,
    fill_rule: FillRule,
    stroke: Option<(Color, f64)>,
}

/// One drawable element of one view.
#[derive(Clone, Debug)]
struct Element {
    id: String,
    label: Option<String>,
    /// Names of the groups around it, outermost first, without those that
    /// hold the whole drawing and those without a name of their own.
    groups: Vec<String>,
    /// Every `<g>` around it in the XML, outermost first.
    group_nodes: Vec<(roxmltree::NodeId, Option<String>)>,
    style: Style,
    subpaths: Vec<Subpath>,
}

impl Element {
    /// The name an editor shows: the label, else the id (without the
    /// `_1_` Illustrator adds to repeated names).
    fn display_name(&self) -> Option<&str> {
        self.label
            .as_deref()
            .filter(|l| !l.trim().is_empty())
            .or((!self.id.is_empty()).then(|| illustrator_name(&self.id)))
    }

    /// The name with its groups' names in front, `RightEye/iris`.
    fn qualified_name(&self) -> Option<String> {
        let name = self.display_name()?;
        Some(if self.groups.is_empty() {
            name.to_string()
        } else {
            format!("{}/{name}", self.groups.join("/"))
        })
    }
}

/// Groups the elements of all views into shapes: two elements of different
/// views are one shape when they have the same id, the same qualified name
/// (groups and label, `RightEye/iris`), or the same name shown by an editor
/// (label, else id) when that name is used once in each of their views. A
/// group never takes two elements of one view. Returns a shape key per
/// element, per view.
fn match_elements(views: &[&[Element]]) -> Vec<Vec<usize>> {
    // How often each plain name occurs in each view, counted once.
    let name_counts: Vec<HashMap<&str, usize>> = views
        .iter()
        .map(|els| {
            let mut counts = HashMap::new();
            for name in els.iter().filter_map(Element::display_name) {
                *counts.entry(name).or_insert(0) += 1;
            }
            counts
        })
        .collect();
    let unique_in_view = |v: usize, name: &str| name_counts[v].get(name) == Some(&1);
    let all: Vec<(usize, &Element)> = views
        .iter()
        .enumerate()
        .flat_map(|(v, els)| els.iter().map(move |e| (v, e)))
        .collect();
    // Qualified names built once, not once per compared pair.
    let qualified: Vec<Option<String>> = all.iter().map(|(_, e)| e.qualified_name()).collect();
    let mut parent: Vec<usize> = (0..all.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for a in 0..all.len() {
        for b in a + 1..all.len() {
            let ((va, ea), (vb, eb)) = (all[a], all[b]);
            let same_id = !ea.id.is_empty() && ea.id == eb.id;
            let same_qualified = qualified[a].is_some() && qualified[a] == qualified[b];
            let same_name = match (ea.display_name(), eb.display_name()) {
                (Some(a), Some(b)) => a == b && unique_in_view(va, a) && unique_in_view(vb, b),
                _ => false,
            };
            if va == vb || !(same_id || same_qualified || same_name) {
                continue;
            }
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            if ra == rb {
                continue;
            }
            let views_of = |r: usize, parent: &mut [usize]| -> Vec<usize> {
                (0..all.len())
                    .filter(|&i| root(parent, i) == r)
                    .map(|i| all[i].0)
                    .collect()
            };
            let (in_a, in_b) = (views_of(ra, &mut parent), views_of(rb, &mut parent));
            if in_a.iter().any(|v| in_b.contains(v)) {
                continue;
            }
            parent[rb] = ra;
        }
    }
    let mut keys = Vec::with_capacity(views.len());
    let mut i = 0;
    for els in views {
        keys.push(
            (0..els.len())
                .map(|_| {
                    let k = root(&mut parent, i);
                    i += 1;
                    k
                })
                .collect(),
        );
    }
    keys
}

/// What the XML says about an element that usvg does not keep.
#[derive(Clone, Debug, Default)]
struct XmlInfo {
    label: Option<String>,
    /// The `<g>` elements around it, outermost first: (node, name if it has one).
    groups: Vec<(roxmltree::NodeId, Option<String>)>,
    /// A `<use>` element: the paths usvg copies into it take its name.
    is_use: bool,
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
    if views.is_empty() {
        return Err(ImportError {
            file: None,
            message: "no view to import: give at least one --view".into(),
        });
    }
    let mut warnings = Vec::new();
    let mut parsed: Vec<(Vec<Element>, DVec2)> = Vec::with_capacity(views.len());
    for view in views {
        parsed.push(read_view(view, &mut warnings)?);
    }

    let keys = match_elements(
        &parsed
            .iter()
            .map(|(els, _)| els.as_slice())
            .collect::<Vec<_>>(),
    );
    if views.len() > 1 {
        let mut views_of_key: HashMap<usize, Vec<usize>> = HashMap::new();
        for (v, view_keys) in keys.iter().enumerate() {
            for &k in view_keys {
                views_of_key.entry(k).or_default().push(v);
            }
        }
        let shared = views_of_key
            .values()
            .any(|vs| vs.iter().any(|&v| v != vs[0]));
        if !shared {
            let files = views
                .iter()
                .map(|v| v.file.as_str())
                .collect::<Vec<_>>()
                .join(", ");
            return Err(ImportError {
                file: None,
                message: format!(
                    "no element is shared between the views ({files}): give the drawings of one shape the same id \
                     (or inkscape:label) in every view, e.g. id=\"head\" in each file"
                ),
            });
        }
    }

    // Page → model mapping, one scale for all views.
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
        .zip(&keys)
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
    let origins: Vec<DVec2> = parsed
        .iter()
        .zip(&centres)
        .map(|((_, page), centre)| match options.origin {
            Origin::BoundingBox => *centre,
            Origin::PageCenter => 0.5 * *page,
            Origin::Page => DVec2::ZERO,
        })
        .collect();
    let to_model = |v: usize, p: DVec2| DVec2::new(p.x - origins[v].x, origins[v].y - p.y) * scale;

    // Shapes in order of first appearance: first view's document order, then
    // the others'. Each view's document order is its paint order.
    let mut shapes: Vec<ShapeDef> = Vec::new();
    let mut shape_index: HashMap<(usize, usize), usize> = HashMap::new();
    let mut materials: Vec<MaterialDef> = Vec::new();
    let mut used_names: Vec<String> = Vec::new();
    let mut orders: Vec<Vec<usize>> = vec![Vec::new(); views.len()];
    for (v, (elements, _)) in parsed.iter().enumerate() {
        for (e, element) in elements.iter().enumerate() {
            let base_name = element
                .qualified_name()
                .unwrap_or_else(|| format!("shape_{}", shapes.len() + 1));
            for (k, subpath) in element.subpaths.iter().enumerate() {
                let key = (keys[v][e], k);
                let kind = subpath.kind(&element.style);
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
                        let shape = new_shape(name, element, kind, scale, &mut materials);
                        shapes.push(shape);
                        shape_index.insert(key, shapes.len() - 1);
                        shapes.len() - 1
                    }
                };
                let shape = &mut shapes[index];
                let data = path_data(subpath, shape.closed, |p| to_model(v, p));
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
                    orders[v].push(index);
                }
            }
        }
    }
    let view_defs = views
        .iter()
        .zip(&orders)
        .map(|(v, order)| ViewDef {
            name: v.name.clone(),
            pitch: v.pitch,
            yaw: v.yaw,
            order: order.iter().map(|&s| shapes[s].name.clone()).collect(),
        })
        .collect();
    shapes.retain(|s| !s.contours.is_empty());
    let used: Vec<&str> = shapes.iter().map(|s| s.material.as_str()).collect();
    materials.retain(|m| used.contains(&m.name.as_str()));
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
        light: LightDef::default(),
        timeline: TimelineDef::default(),
        shading: Default::default(),
    };
    Ok(Imported { scene, warnings })
}

/// Parses one view into its drawable elements and its page size.
fn read_view(
    view: &SvgView,
    warnings: &mut Vec<String>,
) -> Result<(Vec<Element>, DVec2), ImportError> {
    let error = |message: String| ImportError {
        file: Some(view.file.clone()),
        message,
    };
    let document = roxmltree::Document::parse_with_options(
        &view.text,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .map_err(|e| error(format!("not an SVG file: {e}")))?;
    if document.root_element().tag_name().name() != "svg" {
        return Err(error(format!(
            "not an SVG file: the document's root element is <{}>, not <svg>",
            document.root_element().tag_name().name()
        )));
    }
    let info = xml_info(&document, view, warnings);
    let tree = usvg::Tree::from_str(&view.text, &usvg::Options::default())
        .map_err(|e| error(format!("not a usable SVG file: {e}")))?;
    let page = DVec2::new(tree.size().width() as f64, tree.size().height() as f64);
    let mut elements = Vec::new();
    let context = PaintContext {
        opacity: 1.0,
        used_as: None,
    };
    collect_paths(tree.root(), &info, view, context, &mut elements, warnings);
    if elements.is_empty() {
        return Err(error(
            "no drawable elements: the file has no path or basic shape (rect, circle, ellipse, polygon, \
             polyline, line) with a fill or a stroke"
                .into(),
        ));
    }
    // A group around every element is the drawing itself (Illustrator's
    // `Layer_1`, Inkscape's "Layer 1"), not a part of it.
    let whole: Vec<roxmltree::NodeId> = elements[0]
        .group_nodes
        .iter()
        .map(|(node, _)| *node)
        .filter(|node| {
            elements
                .iter()
                .all(|e| e.group_nodes.iter().any(|(n, _)| n == node))
        })
        .collect();
    for element in &mut elements {
        element.groups = element
            .group_nodes
            .iter()
            .filter(|(node, _)| !whole.contains(node))
            .filter_map(|(_, name)| name.clone())
            .collect();
    }
    Ok((elements, page))
}

/// Whether an id looks made up by an editor (`g123`, `layer1`, `path42`)
/// rather than given by the artist: such a group is not named by it.
fn generated_id(id: &str) -> bool {
    const PREFIXES: &[&str] = &[
        "g", "layer", "path", "rect", "circle", "ellipse", "use", "polygon", "polyline", "line",
        "group", "svg", "Layer", "Group", "Calque",
    ];
    let stem = id.trim_end_matches(|c: char| c.is_ascii_digit() || c == '-' || c == '_');
    stem.len() < id.len() && PREFIXES.contains(&stem)
}

/// An id as the name it stands for: Illustrator makes repeated layer and
/// object names unique by appending `_1_`, `_2_`, … (`pupil_1_` is the
/// second "pupil").
fn illustrator_name(id: &str) -> &str {
    let Some(inner) = id.strip_suffix('_') else {
        return id;
    };
    let stem = inner.trim_end_matches(|c: char| c.is_ascii_digit());
    match stem.strip_suffix('_') {
        Some(name) if stem.len() < inner.len() && !name.is_empty() => name,
        _ => id,
    }
}

/// The name of a group as an editor's layers panel shows it: its
/// `inkscape:label`, else its id unless the id was made up by the editor.
fn group_name(g: roxmltree::Node) -> Option<String> {
    g.attribute((INKSCAPE, "label"))
        .filter(|l| !l.trim().is_empty())
        .map(str::to_string)
        .or_else(|| {
            g.attribute("id")
                .filter(|id| !generated_id(id))
                .map(|id| illustrator_name(id).to_string())
        })
}

/// Whether an element is not rendered: `display:none` or `visibility:hidden`,
/// as an attribute or in its `style`.
fn hidden_by_style(node: roxmltree::Node) -> Option<&'static str> {
    let style = node.attribute("style").unwrap_or("").replace(' ', "");
    if node.attribute("display") == Some("none") || style.contains("display:none") {
        Some("display:none")
    } else if node.attribute("visibility") == Some("hidden") || style.contains("visibility:hidden")
    {
        Some("visibility:hidden")
    } else {
        None
    }
}

/// Labels, group chains and `<use>`s of every element with an id; warns of
/// every element that is not rendered (outside `<defs>`).
fn xml_info(
    document: &roxmltree::Document,
    view: &SvgView,
    warnings: &mut Vec<String>,
) -> HashMap<String, XmlInfo> {
    let mut info = HashMap::new();
    for node in document.descendants().filter(|n| n.is_element()) {
        let in_defs = node
            .ancestors()
            .any(|a| matches!(a.tag_name().name(), "defs" | "symbol" | "clipPath" | "mask"));
        if let Some(why) = hidden_by_style(node)
            && !in_defs
            && !node
                .ancestors()
                .skip(1)
                .any(|a| a.is_element() && hidden_by_style(a).is_some())
        {
            let name = node
                .attribute((INKSCAPE, "label"))
                .or(node.attribute("id"))
                .map_or_else(
                    || format!("a <{}>", node.tag_name().name()),
                    |n| format!("{n:?}"),
                );
            warnings.push(format!(
                "{}: skipped {name}, which is not shown ({why})",
                view.file
            ));
        }
        let Some(id) = node.attribute("id") else {
            continue;
        };
        let label = node.attribute((INKSCAPE, "label")).map(str::to_string);
        let mut groups: Vec<(roxmltree::NodeId, Option<String>)> = node
            .ancestors()
            .skip(1)
            .filter(|a| a.is_element() && a.tag_name().name() == "g")
            .map(|g| (g.id(), group_name(g)))
            .collect();
        groups.reverse();
        info.insert(
            id.to_string(),
            XmlInfo {
                label,
                groups,
                is_use: node.tag_name().name() == "use",
            },
        );
    }
    info
}

/// What the groups above a path pass down to it.
#[derive(Clone, Copy)]
struct PaintContext<'a> {
    /// The product of the groups' opacities.
    opacity: f32,
    /// The `<use>` element whose copy this is, and how many paths it holds.
    used_as: Option<(&'a str, usize)>,
}

fn count_paths(group: &usvg::Group) -> usize {
    group
        .children()
        .iter()
        .map(|node| match node {
            usvg::Node::Group(g) => count_paths(g),
            usvg::Node::Path(_) => 1,
            _ => 0,
        })
        .sum()
}

fn collect_paths<'a>(
    group: &'a usvg::Group,
    info: &HashMap<String, XmlInfo>,
    view: &SvgView,
    context: PaintContext<'a>,
    out: &mut Vec<Element>,
    warnings: &mut Vec<String>,
) {
    for node in group.children() {
        match node {
            usvg::Node::Group(g) => {
                let used_as = match info.get(g.id()) {
                    Some(i) if i.is_use && context.used_as.is_none() => {
                        Some((g.id(), count_paths(g)))
                    }
                    _ => context.used_as,
                };
                let inner = PaintContext {
                    opacity: context.opacity * g.opacity().get(),
                    used_as,
                };
                collect_paths(g, info, view, inner, out, warnings)
            }
            usvg::Node::Path(path) => {
                if !path.is_visible() || (path.fill().is_none() && path.stroke().is_none()) {
                    continue;
                }
                let Some(data) = path.data().clone().transform(path.abs_transform()) else {
                    continue;
                };
                let ts = path.abs_transform();
                let pixel_scale = ((ts.sx * ts.sy - ts.kx * ts.ky).abs() as f64).sqrt();
                let opacity = context.opacity;
                let style = Style {
                    fill: path
                        .fill()
                        .map(|f| {
                            paint_color(f.paint(), f.opacity().get() * opacity, view, warnings)
                        })
                        .filter(|c| c.a > 0),
                    fill_rule: match path.fill().map(|f| f.rule()) {
                        Some(usvg::FillRule::EvenOdd) => FillRule::EvenOdd,
                        _ => FillRule::NonZero,
                    },
                    stroke: path
                        .stroke()
                        .map(|s| {
                            (
                                paint_color(s.paint(), s.opacity().get() * opacity, view, warnings),
                                s.width().get() as f64 * pixel_scale,
                            )
                        })
                        .filter(|(c, _)| c.a > 0),
                };
                if style.fill.is_none() && style.stroke.is_none() {
                    continue;
                }
                // A copy made by a <use> takes the use's name (and, when it
                // copies several paths, the copied path's name after it).
                let (id, key) = match context.used_as {
                    Some((use_id, 1)) => (use_id.to_string(), use_id),
                    Some((use_id, _)) => (format!("{use_id}/{}", path.id()), use_id),
                    None => (path.id().to_string(), path.id()),
                };
                let extra = info.get(key).cloned().unwrap_or_default();
                let label = match (context.used_as, extra.label) {
                    (Some((_, n)), Some(label)) if n > 1 => Some(format!("{label}/{}", path.id())),
                    (_, label) => label,
                };
                out.push(Element {
                    id,
                    label,
                    groups: Vec::new(),
                    group_nodes: extra.groups,
                    style,
                    subpaths: split_subpaths(&data),
                });
            }
            usvg::Node::Image(_) => warnings.push(format!(
                "{}: skipped an image (only vector shapes are imported)",
                view.file
            )),
            usvg::Node::Text(_) => warnings.push(format!(
                "{}: skipped a text (convert text to paths to import it)",
                view.file
            )),
        }
    }
}

fn paint_color(
    paint: &usvg::Paint,
    opacity: f32,
    view: &SvgView,
    warnings: &mut Vec<String>,
) -> Color {
    let (color, stop_opacity) = match paint {
        usvg::Paint::Color(c) => (*c, 1.0),
        usvg::Paint::LinearGradient(g) => gradient_color(g.stops()),
        usvg::Paint::RadialGradient(g) => gradient_color(g.stops()),
        usvg::Paint::Pattern(_) => {
            warnings.push(format!(
                "{}: a pattern fill was imported as grey",
                view.file
            ));
            (usvg::Color::new_rgb(128, 128, 128), 1.0)
        }
    };
    let alpha = (opacity * stop_opacity * 255.0).round().clamp(0.0, 255.0) as u8;
    Color {
        r: color.red,
        g: color.green,
        b: color.blue,
        a: alpha,
    }
}

fn gradient_color(stops: &[usvg::Stop]) -> (usvg::Color, f32) {
    stops
        .first()
        .map_or((usvg::Color::new_rgb(128, 128, 128), 1.0), |s| {
            (s.color(), s.opacity().get())
        })
}

fn split_subpaths(path: &usvg::tiny_skia_path::Path) -> Vec<Subpath> {
    use usvg::tiny_skia_path::PathSegment;
    let point = |p: usvg::tiny_skia_path::Point| DVec2::new(p.x as f64, p.y as f64);
    let mut out: Vec<Subpath> = Vec::new();
    for segment in path.segments() {
        match segment {
            PathSegment::MoveTo(p) => out.push(Subpath {
                start: point(p),
                segments: Vec::new(),
                closed: false,
            }),
            PathSegment::LineTo(p) => push_segment(&mut out, vec![point(p)]),
            PathSegment::QuadTo(a, b) => push_segment(&mut out, vec![point(a), point(b)]),
            PathSegment::CubicTo(a, b, c) => {
                push_segment(&mut out, vec![point(a), point(b), point(c)])
            }
            PathSegment::Close => {
                if let Some(last) = out.last_mut() {
                    last.closed = true;
                }
            }
        }
    }
    out.retain(|s| !s.segments.is_empty());
    out
}

fn push_segment(out: &mut Vec<Subpath>, points: Vec<DVec2>) {
    if out.is_empty() {
        out.push(Subpath {
            start: DVec2::ZERO,
            segments: Vec::new(),
            closed: false,
        });
    }
    if let Some(last) = out.last_mut() {
        last.segments.push(points);
    }
}

/// The bounding box of elements' control points, in page pixels.
fn drawing_bounds<'a>(elements: impl Iterator<Item = &'a Element>) -> (DVec2, DVec2) {
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    for s in elements.flat_map(|e| &e.subpaths) {
        for p in std::iter::once(&s.start).chain(s.segments.iter().flatten()) {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
    }
    if lo.x > hi.x {
        (DVec2::ZERO, DVec2::ZERO)
    } else {
        (lo, hi)
    }
}

/// SVG path data of a subpath in model units (4 decimals), closed with `Z` when the shape is closed.
fn path_data(subpath: &Subpath, closed: bool, to_model: impl Fn(DVec2) -> DVec2) -> String {
    let mut data = String::new();
    let put = |p: DVec2, data: &mut String| {
        let p = to_model(p);
        let _ = write!(data, " {} {}", number(p.x), number(p.y));
    };
    data.push('M');
    put(subpath.start, &mut data);
    for segment in &subpath.segments {
        data.push_str(match segment.len() {
            1 => " L",
            2 => " Q",
            _ => " C",
        });
        for p in segment {
            put(*p, &mut data);
        }
    }
    if closed {
        data.push_str(" Z");
    }
    data
}

fn number(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// A new shape for `element`: a region, a filled open path or a stroke;
/// its outline in model units (`scale` model units per page pixel), so that
/// it scales with the drawing as in SVG.
fn new_shape(
    name: String,
    element: &Element,
    kind: SubpathKind,
    scale: f64,
    materials: &mut Vec<MaterialDef>,
) -> ShapeDef {
    let style = &element.style;
    // Outline-only and open shapes take their stroke colour as material.
    let stroke = style.stroke.map(|(c, _)| c);
    let base = match kind {
        SubpathKind::Region | SubpathKind::OpenFilled if style.fill.is_some() => style.fill,
        _ => stroke.or(style.fill),
    };
    let base = base.unwrap_or(Color::BLACK);
    let material = material_for(base, materials);
    let closed = kind == SubpathKind::Region;
    ShapeDef {
        name,
        material,
        closed,
        filled: style.fill.is_some() || !closed,
        open_fill: kind == SubpathKind::OpenFilled,
        fill_rule: style.fill_rule,
        symmetric: false,
        samples: None,
        outline: style.stroke.map(|(color, width)| OutlineDef {
            width: if width > 0.0 { width * scale } else { scale },
            color,
            units: StrokeUnits::Model,
        }),
        contours: OrderedMap::default(),
        hidden: Vec::new(),
        constraints: Vec::new(),
        fur: None,
        groups: element.groups.clone(),
    }
}

/// The material of `color`, added with a readable name if new.
fn material_for(color: Color, materials: &mut Vec<MaterialDef>) -> String {
    if let Some(m) = materials.iter().find(|m| m.base_color == color) {
        return m.name.clone();
    }
    let base = nearest_color_name(color);
    let mut names: Vec<String> = materials.iter().map(|m| m.name.clone()).collect();
    let name = unique_name(base.to_string(), &mut names);
    materials.push(MaterialDef {
        name: name.clone(),
        base_color: color,
        effect: Default::default(),
    });
    name
}

/// `base`, or `base_2`, `base_3`, … so that it is not in `used`; records it.
fn unique_name(base: String, used: &mut Vec<String>) -> String {
    let mut name = base.clone();
    let mut n = 1;
    while used.contains(&name) {
        n += 1;
        name = if base.contains('#') {
            format!("{base}.{n}")
        } else {
            format!("{base}_{n}")
        };
    }
    used.push(name.clone());
    name
}

/// The nearest of a few basic colour names (RGB distance).
fn nearest_color_name(color: Color) -> &'static str {
    const NAMES: &[(&str, [u8; 3])] = &[
        ("black", [0, 0, 0]),
        ("dark_gray", [64, 64, 64]),
        ("gray", [128, 128, 128]),
        ("light_gray", [192, 192, 192]),
        ("white", [255, 255, 255]),
        ("dark_red", [128, 0, 0]),
        ("red", [220, 30, 30]),
        ("pink", [255, 170, 190]),
        ("brown", [130, 75, 35]),
        ("orange", [250, 140, 20]),
        ("tan", [210, 180, 140]),
        ("beige", [240, 225, 190]),
        ("yellow", [250, 220, 40]),
        ("olive", [128, 128, 0]),
        ("dark_green", [30, 90, 30]),
        ("green", [60, 160, 60]),
        ("light_green", [150, 220, 120]),
        ("teal", [0, 128, 128]),
        ("cyan", [40, 200, 220]),
        ("light_blue", [150, 200, 240]),
        ("blue", [40, 80, 220]),
        ("navy", [20, 30, 110]),
        ("purple", [120, 50, 160]),
        ("magenta", [220, 50, 200]),
    ];
    let d = |c: [u8; 3]| {
        let (r, g, b) = (
            c[0] as i32 - color.r as i32,
            c[1] as i32 - color.g as i32,
            c[2] as i32 - color.b as i32,
        );
        r * r + g * g + b * b
    };
    NAMES
        .iter()
        .min_by_key(|(_, c)| d(*c))
        .map_or("colour", |(n, _)| n)
}

fn describe(element: &Element) -> String {
    match (&element.label, element.id.is_empty()) {
        (Some(label), _) => format!("element {label:?}"),
        (None, false) => format!("element id {:?}", element.id),
        (None, true) => "an element without id".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn view(name: &str, pitch: f64, yaw: f64, text: &str) -> SvgView {
        SvgView {
            name: name.into(),
            pitch,
            yaw,
            file: format!("{name}.svg"),
            text: text.into(),
        }
    }

    const FRONT: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
        <circle id="body" cx="50" cy="60" r="30" fill="#2080f0"/>
        <rect id="hat" x="35" y="10" width="30" height="20" fill="#000000" stroke="#ff0000" stroke-width="2"/>
    </svg>"##;
    const SIDE: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
        <ellipse id="body" cx="50" cy="60" rx="20" ry="30" fill="#2080f0"/>
    </svg>"##;

    #[test]
    fn views_are_matched_by_id_and_placed_in_model_space() {
        let imported = import_svg_views(
            &[
                view("front", 0.0, 0.0, FRONT),
                view("side", 0.0, 90.0, SIDE),
            ],
            &ImportOptions::default(),
        )
        .unwrap();
        let scene = &imported.scene;
        assert_eq!(scene.shapes.len(), 2);
        let body = &scene.shapes[0];
        assert_eq!(body.name, "body");
        assert_eq!(body.contours.len(), 2);
        assert_eq!(
            scene.shapes[1].contours.len(),
            1,
            "the hat is only in the front view"
        );
        // The front drawing spans x 20..80, y 10..90: 80 px tall, the largest
        // extent → 2 units. It is centred on the shapes shared with the side
        // view (the body, box y 30..90), not on the hat drawn only here.
        let path = ContourPath::parse_svg(body.contours.get("front").unwrap(), true).unwrap();
        let (lo, hi) = path.segments.iter().flat_map(|c| [c.p0, c.p3]).fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(DVec2::new(p.x, p.y)), hi.max(DVec2::new(p.x, p.y))),
        );
        // Centre (50, 60) maps to 0; y up; 30 px = 0.75 units.
        assert!((lo - DVec2::new(-0.75, -0.75)).length() < 1e-3, "{lo}");
        assert!((hi - DVec2::new(0.75, 0.75)).length() < 1e-3, "{hi}");
        assert_eq!(scene.materials.len(), 2);
        assert_eq!(
            scene.shapes[1].outline,
            Some(OutlineDef {
                width: 2.0 * 2.0 / 80.0,
                color: Color::rgb(255, 0, 0),
                units: StrokeUnits::Model,
            })
        );
    }

    #[test]
    fn editor_styles_and_matrix_transforms_are_resolved() {
        // Illustrator writes CSS classes, Inkscape style="…" attributes and matrix() transforms.
        let illustrator = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
            <defs><style>.st0{fill:#00ff00;stroke:#0000ff;stroke-width:4}</style></defs>
            <rect id="box" class="st0" x="0" y="0" width="10" height="10" transform="matrix(2 0 0 2 40 40)"/>
        </svg>"##;
        let inkscape = r##"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
            <path id="box" style="fill:#ff0000;stroke:none" d="m 45,40 h 10 v 20 h -10 z"/>
            <circle id="dot" style="fill:#00ff00;fill-opacity:0.5" cx="10" cy="10" r="5"/>
        </svg>"##;
        let options = ImportOptions {
            origin: Origin::Page,
            scale: Scale::Factor(1.0),
            ..Default::default()
        };
        let imported = import_svg_views(
            &[
                view("front", 0.0, 0.0, illustrator),
                view("side", 0.0, 90.0, inkscape),
            ],
            &options,
        )
        .unwrap();
        let shape = &imported.scene.shapes[0];
        assert_eq!(
            shape.outline,
            Some(OutlineDef {
                width: 8.0,
                color: Color::rgb(0, 0, 255),
                units: StrokeUnits::Model,
            }),
            "width 4 scaled by 2, at 1 model unit per pixel"
        );
        let front = ContourPath::parse_svg(shape.contours.get("front").unwrap(), true).unwrap();
        let corners: Vec<_> = front.segments.iter().map(|c| (c.p0.x, c.p0.y)).collect();
        assert!(
            corners.contains(&(40.0, -40.0)) && corners.contains(&(60.0, -60.0)),
            "{corners:?}"
        );
        let colours: Vec<String> = imported
            .scene
            .materials
            .iter()
            .map(|m| m.base_color.to_string())
            .collect();
        assert_eq!(
            colours,
            ["#00ff00", "#00ff0080"],
            "the box keeps the style of the first view it is in; the dot its opacity"
        );
    }

    #[test]
    fn styles_are_read_as_an_svg_renderer_paints_them() {
        let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
                xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="100" height="100">
            <defs><circle id="dot" r="3"/></defs>
            <g id="layer1" inkscape:label="Everything">
              <path id="cup" d="M 10 10 C 10 40 40 40 40 10" fill="#ff0000" stroke="#000000" stroke-width="2"/>
              <path id="line" d="M 50 10 Q 60 30 70 10" style="fill:#ff0000;fill-opacity:0;stroke:#000000"/>
              <g id="g42" opacity="0.5"><rect id="faded" x="10" y="50" width="20" height="20" fill="#0000ff"/></g>
              <g id="Eyes_1_"><use id="pupil_1_" xlink:href="#dot" x="80" y="80" fill="#101010"/></g>
              <rect id="sketch" x="0" y="0" width="5" height="5" style="display:none"/>
              <rect id="guide" x="0" y="0" width="5" height="5" visibility="hidden"/>
            </g>
        </svg>"##;
        let imported =
            import_svg_views(&[view("front", 0.0, 0.0, svg)], &ImportOptions::default()).unwrap();
        let scene = &imported.scene;
        let names: Vec<&str> = scene.shapes.iter().map(|s| s.name.as_str()).collect();
        // The layer around everything and the made-up id g42 name nothing;
        // Illustrator's `_1_` is dropped; the <use> copy is named by the use.
        assert_eq!(names, ["cup", "line", "faded", "Eyes/pupil"]);
        assert_eq!(scene.parts, ["Eyes"]);
        assert_eq!(scene.views[0].order, names);
        let shape = |name: &str| scene.shapes.iter().find(|s| s.name == name).unwrap();
        // Open, filled and stroked: filled to its chord, its stroke open.
        let cup = shape("cup");
        assert!(!cup.closed && cup.open_fill && cup.outline.is_some());
        // An invisible fill is no fill: an open stroke.
        let line = shape("line");
        assert!(!line.closed && !line.open_fill);
        let material = |name: &str| {
            scene
                .materials
                .iter()
                .find(|m| m.name == shape(name).material)
                .unwrap()
                .base_color
        };
        assert_eq!(
            material("line"),
            Color::rgb(0, 0, 0),
            "a stroke takes the stroke colour"
        );
        // The group's opacity multiplies the fill's.
        assert_eq!(material("faded").a, 128);
        let warned = |what: &str| imported.warnings.iter().any(|w| w.contains(what));
        assert!(
            warned("\"sketch\", which is not shown (display:none)"),
            "{:?}",
            imported.warnings
        );
        assert!(
            warned("\"guide\", which is not shown (visibility:hidden)"),
            "{:?}",
            imported.warnings
        );
    }

    #[test]
    fn colours_get_readable_distinct_names() {
        let mut materials = Vec::new();
        assert_eq!(
            material_for(Color::rgb(30, 100, 30), &mut materials),
            "dark_green"
        );
        assert_eq!(
            material_for(Color::rgb(35, 95, 35), &mut materials),
            "dark_green_2"
        );
        assert_eq!(
            material_for(Color::rgb(30, 100, 30), &mut materials),
            "dark_green"
        );
        assert_eq!(
            material_for(Color::rgb(250, 250, 250), &mut materials),
            "white"
        );
    }
}
