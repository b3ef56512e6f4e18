//! Reading one view: the XML for names, groups and visibility (roxmltree),
//! usvg for the normalised paths and their paint.

use super::*;

/// The Inkscape namespace, for `inkscape:label`.
pub(super) const INKSCAPE: &str = "http://www.inkscape.org/namespaces/inkscape";

/// Parses one view into its drawable elements and its page size.
pub(super) fn read_view(
    view: &SvgView,
    wrapper: Option<&[String]>,
    warnings: &mut Vec<String>,
) -> Result<(Vec<Element>, DVec2, Vec<String>), ImportError> {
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
        clips: Vec::new(),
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
    // `Layer_1`, Inkscape's "Layer 1"), not a part of it. On a variant page
    // (`wrapper` given) those of its view's file are: a page holding only
    // the Mouth layer is not a drawing wrapped in "Mouth".
    // Clip regions have no groups of their own and do not count.
    let drawn: Vec<&Element> = elements.iter().filter(|e| !e.is_clip).collect();
    let whole: Vec<roxmltree::NodeId> = drawn
        .first()
        .map(|first| {
            first
                .group_nodes
                .iter()
                .map(|(node, _)| *node)
                .filter(|node| {
                    drawn
                        .iter()
                        .all(|e| e.group_nodes.iter().any(|(n, _)| n == node))
                })
                .collect()
        })
        .unwrap_or_default();
    let mut wrapping = Vec::new();
    for element in &mut elements {
        let mut groups = Vec::with_capacity(element.group_nodes.len());
        for (node, name) in &element.group_nodes {
            let wraps = match wrapper {
                Some(names) => name.as_ref().is_some_and(|n| names.contains(n)),
                None => whole.contains(node),
            };
            match name {
                Some(name) if wraps && !wrapping.contains(name) => wrapping.push(name.clone()),
                Some(name) if !wraps => groups.push(name.clone()),
                _ => {}
            }
        }
        element.groups = groups;
    }
    Ok((elements, page, wrapping))
}

/// Whether an id looks made up by an editor (`g123`, `layer1`, `path42`)
/// rather than given by the artist: such a group is not named by it.
pub(super) fn generated_id(id: &str) -> bool {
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
pub(super) fn illustrator_name(id: &str) -> &str {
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
pub(super) fn group_name(g: roxmltree::Node) -> Option<String> {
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
pub(super) fn hidden_by_style(node: roxmltree::Node) -> Option<&'static str> {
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
pub(super) fn xml_info(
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
#[derive(Clone)]
pub(super) struct PaintContext<'a> {
    /// The product of the groups' opacities.
    pub(super) opacity: f32,
    /// The `<use>` element whose copy this is, and how many paths it holds.
    pub(super) used_as: Option<(&'a str, usize)>,
    /// The clip paths and masks around it (their ids), outermost first.
    pub(super) clips: Vec<String>,
}

pub(super) fn count_paths(group: &usvg::Group) -> usize {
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

pub(super) fn collect_paths<'a>(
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
                let mut clips = context.clips.clone();
                // A clip path, or a mask taken as its shape, in the group's
                // user space (after the group's own transform).
                let regions = [
                    g.clip_path().map(|c| (c.id(), c.transform(), c.root())),
                    g.mask()
                        .map(|m| (m.id(), usvg::Transform::default(), m.root())),
                ];
                for (id, transform, root) in regions.into_iter().flatten() {
                    let key = format!("clip:{id}");
                    if !out.iter().any(|e| e.is_clip && e.id == key) {
                        let to_page = g.abs_transform().pre_concat(transform);
                        let label = info.get(id).and_then(|i| i.label.clone());
                        out.push(clip_region(key.clone(), id, label, root, to_page));
                    }
                    clips.push(key);
                }
                let inner = PaintContext {
                    opacity: context.opacity * g.opacity().get(),
                    used_as,
                    clips,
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
                    clips: context.clips.clone(),
                    is_clip: false,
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

/// A clip path's (or mask's) region as an element of its own: every
/// subpath of the paths under `root`, mapped to the page by `to_page`,
/// named by the clip's label or id.
pub(super) fn clip_region(
    key: String,
    id: &str,
    label: Option<String>,
    root: &usvg::Group,
    to_page: usvg::Transform,
) -> Element {
    fn paths(group: &usvg::Group, to_page: usvg::Transform, out: &mut Vec<Subpath>) {
        for node in group.children() {
            match node {
                usvg::Node::Group(g) => paths(g, to_page, out),
                usvg::Node::Path(path) => {
                    let ts = to_page.pre_concat(path.abs_transform());
                    if let Some(data) = path.data().clone().transform(ts) {
                        out.extend(split_subpaths(&data).into_iter().map(|mut s| {
                            s.closed = true;
                            s
                        }));
                    }
                }
                _ => {}
            }
        }
    }
    let mut subpaths = Vec::new();
    paths(root, to_page, &mut subpaths);
    Element {
        id: key,
        label: Some(label.unwrap_or_else(|| id.to_string())),
        groups: Vec::new(),
        group_nodes: Vec::new(),
        style: Style {
            fill: Some(Color::BLACK),
            fill_rule: FillRule::NonZero,
            stroke: None,
        },
        subpaths,
        clips: Vec::new(),
        is_clip: true,
    }
}

pub(super) fn paint_color(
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

pub(super) fn gradient_color(stops: &[usvg::Stop]) -> (usvg::Color, f32) {
    stops
        .first()
        .map_or((usvg::Color::new_rgb(128, 128, 128), 1.0), |s| {
            (s.color(), s.opacity().get())
        })
}

pub(super) fn split_subpaths(path: &usvg::tiny_skia_path::Path) -> Vec<Subpath> {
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

pub(super) fn push_segment(out: &mut Vec<Subpath>, points: Vec<DVec2>) {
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
