//! Key-view fidelity: at each key view, Relief must look like the drawing.
//! Each source SVG is rasterised independently of Relief with resvg, in
//! the very framing `relief render` uses for the imported scene (page
//! origin, 0.01 model units per pixel, so an SVG pixel maps to the image by
//! one known scale and shift), and compared pixel by pixel with Relief's
//! render of the same key view.

use super::cli::relief;
use super::crate_root;
use super::render::{framing, render, scratch};
use image::RgbImage;
use relief::math::DVec2;
use relief::math::orientation::Orientation;
use relief::math::polygon::bounding_box;
use relief::model::Model;
use relief::scene::load_scene_file;
use std::collections::HashMap;

/// Side of the rendered images (compared at half this, box-filtered).
const SIZE: u32 = 256;
/// Model units per SVG pixel in the imported scenes.
const SCALE: f64 = 0.01;
/// Two colours agree when their RGB distance is below this.
const AGREE: f64 = 60.0;

/// What one key view's comparison found.
struct Fidelity {
    /// Share of the drawing's (filtered) pixels whose colour Relief reproduces.
    agreement: f64,
    /// Every colour region of the drawing covering ≥ 0.1 % of it: (colour, pixels, share reproduced).
    regions: Vec<([u8; 3], usize, f64)>,
}

/// Where an imported view's page sits in model space (`import-svg --origin`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum PageOrigin {
    /// The page's top-left corner is the model's origin.
    Page,
    /// The page's centre is (a symmetric model drawn on the page's middle).
    Centre,
}

/// The drawing rasterised by resvg onto a transparent image, placed by
/// `relief`'s framing; `mirrored`: flipped left to right about the model's
/// x = 0, as the mirror of its view shows it.
fn rasterise(
    svg: &str,
    framing: &relief::math::framing::Framing,
    mirrored: bool,
    origin: PageOrigin,
) -> resvg::tiny_skia::Pixmap {
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default()).unwrap();
    // SVG pixel (X, Y) is model (±s·(X − X₀), −s·(Y − Y₀)), (X₀, Y₀) the
    // origin on the page, which lands at (w/2 + k(±s(X − X₀) − cₓ),
    // h/2 − k(−s(Y − Y₀) − c_y)).
    let (x0, y0) = match origin {
        PageOrigin::Page => (0.0, 0.0),
        PageOrigin::Centre => (
            0.5 * f64::from(tree.size().width()),
            0.5 * f64::from(tree.size().height()),
        ),
    };
    let k = framing.pixels_per_unit;
    let flip = if mirrored { -1.0 } else { 1.0 };
    let transform = resvg::tiny_skia::Transform::from_row(
        (flip * k * SCALE) as f32,
        0.0,
        0.0,
        (k * SCALE) as f32,
        (0.5 * framing.size.x - k * framing.center.x - flip * k * SCALE * x0) as f32,
        (0.5 * framing.size.y + k * framing.center.y - k * SCALE * y0) as f32,
    );
    let mut pixmap = resvg::tiny_skia::Pixmap::new(SIZE, SIZE).unwrap();
    resvg::render(&tree, transform, &mut pixmap.as_mut());
    pixmap
}

/// A picture as the comparison sees it: colour on white and the drawing's
/// coverage, box-filtered 2 × 2 (so Relief's 4 MSAA samples per pixel
/// become 16 per compared pixel, close to resvg's exact coverage).
struct Filtered {
    side: u32,
    rgb: Vec<[f64; 3]>,
    alpha: Vec<f64>,
}

fn filter(side: u32, at: impl Fn(u32, u32) -> ([f64; 3], f64)) -> Filtered {
    let half = side / 2;
    let mut rgb = Vec::with_capacity((half * half) as usize);
    let mut alpha = Vec::with_capacity((half * half) as usize);
    for y in 0..half {
        for x in 0..half {
            let mut c = [0.0; 3];
            let mut a = 0.0;
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let (p, q) = at(2 * x + dx, 2 * y + dy);
                for i in 0..3 {
                    c[i] += 0.25 * p[i];
                }
                a += 0.25 * q;
            }
            rgb.push(c);
            alpha.push(a);
        }
    }
    Filtered {
        side: half,
        rgb,
        alpha,
    }
}

/// Compares the drawing (its pixels at least half covered) with Relief's
/// render on white; `paints` are the drawing's fill and stroke colours,
/// whose regions are its pixels within a small distance of them.
fn compare(drawing: &resvg::tiny_skia::Pixmap, render: &RgbImage, paints: &[[u8; 3]]) -> Fidelity {
    let svg = filter(SIZE, |x, y| {
        let px = drawing.pixels()[(y * SIZE + x) as usize];
        // Composite the premultiplied pixel on white.
        let on_white = |c: u8| f64::from(c) + 255.0 - f64::from(px.alpha());
        (
            [
                on_white(px.red()),
                on_white(px.green()),
                on_white(px.blue()),
            ],
            f64::from(px.alpha()) / 255.0,
        )
    });
    let ours = filter(SIZE, |x, y| (render.get_pixel(x, y).0.map(f64::from), 1.0));
    let distance = |a: [f64; 3], b: [f64; 3]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let mut drawn = 0usize;
    let mut agree = 0usize;
    let mut regions: HashMap<[u8; 3], (usize, usize)> = HashMap::new();
    for i in 0..(svg.side * svg.side) as usize {
        if svg.alpha[i] < 0.5 {
            continue;
        }
        let ok = distance(svg.rgb[i], ours.rgb[i]) < AGREE;
        drawn += 1;
        agree += usize::from(ok);
        if let Some(paint) = paints
            .iter()
            .find(|p| distance(svg.rgb[i], p.map(f64::from)) < 8.0)
        {
            let entry = regions.entry(*paint).or_default();
            entry.0 += 1;
            entry.1 += usize::from(ok);
        }
    }
    let mut regions: Vec<([u8; 3], usize, f64)> = regions
        .into_iter()
        .filter(|(_, (count, _))| *count * 1000 >= drawn)
        .map(|(colour, (count, ok))| (colour, count, ok as f64 / count as f64))
        .collect();
    regions.sort_by_key(|r| std::cmp::Reverse(r.1));
    Fidelity {
        agreement: agree as f64 / drawn.max(1) as f64,
        regions,
    }
}

/// Imports `views` (name, pitch, yaw, file), renders every key view and compares it with its drawing.
pub(super) fn check_key_views(test: &str, views: &[(&str, f64, f64, &str)]) {
    let checks: Vec<Check> = views
        .iter()
        .map(|&(name, pitch, yaw, file)| (name, pitch, yaw, file, false))
        .collect();
    check_views(test, views, &[], &checks);
}

/// One comparison: its name, the orientation rendered, the drawing it must
/// look like, and whether that drawing is seen mirrored.
type Check<'a> = (&'a str, f64, f64, &'a str, bool);

/// Imports `views` (name, pitch, yaw, file) with the options `extra`,
/// renders each check's orientation and compares it with its drawing.
fn check_views(test: &str, views: &[(&str, f64, f64, &str)], extra: &[&str], checks: &[Check]) {
    let specs: Vec<String> = views
        .iter()
        .map(|(name, pitch, yaw, file)| format!("{name}={pitch},{yaw}:{file}"))
        .collect();
    let checks: Vec<CheckAt> = checks
        .iter()
        .map(|&(name, pitch, yaw, file, mirrored)| CheckAt {
            name: name.to_string(),
            pitch,
            yaw,
            svg: std::fs::read_to_string(crate_root().join(file)).unwrap(),
            mirrored,
            params: Vec::new(),
        })
        .collect();
    check_views_at(test, &specs, extra, &checks);
}

/// One comparison at parameter values: its name, the orientation, the
/// drawing's SVG text, whether it is seen mirrored, and the `--param`s.
pub(super) struct CheckAt {
    pub(super) name: String,
    pub(super) pitch: f64,
    pub(super) yaw: f64,
    pub(super) svg: String,
    pub(super) mirrored: bool,
    pub(super) params: Vec<String>,
}

/// Imports the `--view` `specs` with the options `extra`, renders each
/// check's orientation at its parameters and compares it with its drawing.
pub(super) fn check_views_at(test: &str, specs: &[String], extra: &[&str], checks: &[CheckAt]) {
    check_views_placed(test, specs, extra, checks, PageOrigin::Page);
}

/// [`check_views_at`] with each page placed by `origin`.
pub(super) fn check_views_placed(
    test: &str,
    specs: &[String],
    extra: &[&str],
    checks: &[CheckAt],
    origin: PageOrigin,
) {
    let dir = scratch(test);
    let scene = dir.join("imported.scene.ron");
    let mut args = vec!["import-svg".to_string()];
    for spec in specs {
        args.push("--view".into());
        args.push(spec.clone());
    }
    args.extend(extra.iter().map(|a| a.to_string()));
    let origin_arg = match origin {
        PageOrigin::Page => "page",
        PageOrigin::Centre => "page-center",
    };
    args.extend(["--origin", origin_arg, "--scale", "0.01", "-o"].map(String::from));
    args.push(scene.display().to_string());
    let arg_refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let imported = relief(&arg_refs);
    assert!(
        imported.status.success(),
        "{}",
        String::from_utf8_lossy(&imported.stderr)
    );
    let loaded = load_scene_file(&scene).unwrap();
    let model = Model::build(&loaded).unwrap();
    let mut paints: Vec<[u8; 3]> = loaded
        .def
        .materials
        .iter()
        .map(|m| m.base_color)
        .collect::<Vec<_>>()
        .into_iter()
        .chain(
            loaded
                .def
                .shapes
                .iter()
                .filter_map(|s| s.outline.as_ref().map(|o| o.color)),
        )
        .chain(
            loaded
                .def
                .shapes
                .iter()
                .flat_map(|s| s.styles.iter())
                .flat_map(|(_, style)| [style.fill, style.stroke])
                .flatten(),
        )
        .map(|c| [c.r, c.g, c.b])
        .collect();
    paints.dedup();
    let size = format!("{SIZE}x{SIZE}");
    for check in checks {
        let (name, pitch, yaw, mirrored) = (&check.name, &check.pitch, &check.yaw, &check.mirrored);
        // Framed on the drawing: the key view's pose centred, filling 90 % of the image.
        let orientation = Orientation::from_degrees(*pitch, *yaw);
        let fitted = framing(&model, orientation, &RgbImage::new(SIZE, SIZE));
        let values = parameter_values(&loaded.def, &check.params);
        let pose = model.pose_with(orientation, &values);
        let points: Vec<DVec2> = pose
            .draw_order
            .iter()
            .flat_map(|&s| pose.shapes[s].points.iter().copied())
            .collect();
        let (lo, hi) = bounding_box(&points).unwrap();
        let zoom = 0.9 * f64::from(SIZE) / ((hi - lo).max_element() * fitted.pixels_per_unit);
        let pan = (fitted.center - 0.5 * (lo + hi)) * fitted.pixels_per_unit * zoom;
        let frame = fitted.zoomed_and_panned(zoom, pan);
        let out = dir.join(format!("{name}.png"));
        let (p, y, z) = (pitch.to_string(), yaw.to_string(), zoom.to_string());
        let pan_arg = format!("{},{}", pan.x, pan.y);
        let mut args = vec![
            "--size", &size, "--pitch", &p, "--yaw", &y, "--zoom", &z, "--pan", &pan_arg,
        ];
        for param in &check.params {
            args.extend(["--param", param.as_str()]);
        }
        render(&scene, &out, &args);
        let image = image::open(&out).unwrap().to_rgb8();
        let drawing = rasterise(&check.svg, &frame, *mirrored, origin);
        let result = compare(&drawing, &image, &paints);
        if std::env::var_os("RELIEF_FIDELITY_DUMP").is_some() {
            let svg_image = image::RgbaImage::from_fn(SIZE, SIZE, |x, y| {
                let p = drawing.pixel(x, y).unwrap().demultiply();
                image::Rgba([p.red(), p.green(), p.blue(), p.alpha()])
            });
            svg_image.save(dir.join(format!("{name}_svg.png"))).unwrap();
            image.save(dir.join(format!("{name}_relief.png"))).unwrap();
            println!("dumped to {}", dir.display());
        }
        println!(
            "{test} {name}: {:.2} % of the drawn pixels agree; colour regions reproduced: {}",
            100.0 * result.agreement,
            result
                .regions
                .iter()
                .map(|(c, n, share)| format!(
                    "#{:02x}{:02x}{:02x} ({n} px) {:.0} %",
                    c[0],
                    c[1],
                    c[2],
                    100.0 * share
                ))
                .collect::<Vec<_>>()
                .join(", ")
        );
        assert!(
            result.agreement >= 0.98,
            "{test} {name}: {:.2} % agree",
            100.0 * result.agreement
        );
        for (colour, count, share) in &result.regions {
            assert!(
                *share >= 0.5,
                "{test} {name}: colour {colour:?} ({count} px) only {:.0} % reproduced",
                100.0 * share
            );
        }
    }
}

/// `rest` as `variant` redraws it: a top-level layer of `variant` holding
/// an element the rest lacks (a revealed shape) replaces the rest's layer
/// of the same id whole, in the variant's order; every other element of
/// `variant` with an id gives its `d` to the rest's element of that id.
pub(super) fn merged(rest: &str, variant: &str) -> String {
    let doc = roxmltree::Document::parse(variant).unwrap();
    let mut out = rest.to_string();
    let has_id = |out: &str, id: &str| out.contains(&format!("id=\"{id}\""));
    let mut replaced = Vec::new();
    let layers = doc
        .root_element()
        .children()
        .filter(|n| n.has_tag_name("g"));
    for layer in layers.filter(|n| n.attribute("id").is_some()) {
        let paths = layer.descendants().filter(|n| n.has_tag_name("path"));
        if !paths
            .filter_map(|p| p.attribute("id"))
            .any(|id| !has_id(rest, id))
        {
            continue;
        }
        let id = layer.attribute("id").unwrap();
        let at = out.find(&format!("id=\"{id}\"")).unwrap();
        let start = out[..at].rfind("<g").unwrap();
        let end = start + out[start..].find("</g>").unwrap() + "</g>".len();
        out.replace_range(start..end, &variant[layer.range()]);
        replaced.push(layer.id());
    }
    let kept = |n: &roxmltree::Node| !n.ancestors().any(|a| replaced.contains(&a.id()));
    for path in doc
        .descendants()
        .filter(|n| n.has_tag_name("path") && kept(n))
    {
        let (Some(id), Some(d)) = (path.attribute("id"), path.attribute("d")) else {
            continue;
        };
        let at = out
            .find(&format!("id=\"{id}\""))
            .unwrap_or_else(|| panic!("{id}"));
        let start = out[..at].rfind('<').unwrap();
        let end = at + out[at..].find('>').unwrap();
        let tag = &out[start..end];
        let d_at = tag.find(" d=\"").unwrap() + 4;
        let d_end = d_at + tag[d_at..].find('"').unwrap();
        out.replace_range(start + d_at..start + d_end, d);
    }
    out
}

/// The values `--param NAME=VALUE`s give, the others at rest (numbers only).
fn parameter_values(def: &relief::scene::format::SceneDef, params: &[String]) -> Vec<f64> {
    let mut values: Vec<f64> = def.parameters.iter().map(|p| p.rest).collect();
    for param in params {
        let (name, value) = param.split_once('=').unwrap();
        let i = def.parameters.iter().position(|p| p.name == name).unwrap();
        values[i] = def.parameters[i].value_of(value).unwrap();
    }
    values
}

#[test]
fn the_heads_key_views_look_like_its_drawings() {
    require_gpu!();
    check_key_views(
        "head",
        &[
            ("front", 0.0, 0.0, "tests/svg/head/front.svg"),
            ("side", 0.0, 90.0, "tests/svg/head/side.svg"),
            ("top", 90.0, 0.0, "tests/svg/head/top.svg"),
        ],
    );
}

#[test]
fn the_snowmans_key_views_look_like_its_drawings() {
    require_gpu!();
    check_key_views(
        "snowman",
        &[
            ("front", 0.0, 0.0, "tests/svg/snowman_front.svg"),
            ("side", 0.0, 90.0, "tests/svg/snowman_side.svg"),
            ("top", 90.0, 0.0, "tests/svg/snowman_top.svg"),
        ],
    );
}

#[test]
fn a_symmetric_heads_other_side_looks_like_its_one_drawn_side_mirrored() {
    require_gpu!();
    let views = [
        ("front", 0.0, 0.0, "tests/svg/head/front.svg"),
        ("side", 0.0, 90.0, "tests/svg/head/side.svg"),
        ("top", 90.0, 0.0, "tests/svg/head/top.svg"),
    ];
    // Each page's middle is the model's plane of symmetry (the front's is).
    let specs: Vec<String> = views
        .iter()
        .map(|(name, pitch, yaw, file)| format!("{name}={pitch},{yaw}:{file}"))
        .collect();
    let check = |name: &str, yaw: f64, file: &str, mirrored: bool| CheckAt {
        name: name.into(),
        pitch: 0.0,
        yaw,
        svg: std::fs::read_to_string(crate_root().join(file)).unwrap(),
        mirrored,
        params: Vec::new(),
    };
    check_views_placed(
        "head_mirrored",
        &specs,
        &["--mirror"],
        &[
            check("side", 90.0, "tests/svg/head/side.svg", false),
            check("other_side", -90.0, "tests/svg/head/side.svg", true),
            check("front", 0.0, "tests/svg/head/front.svg", false),
        ],
        PageOrigin::Centre,
    );
}
