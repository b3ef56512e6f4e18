//! Style per key view, on the test gnome of `tests/svg/gnome/` (layers,
//! nested groups, a part drawn in two views only): its nose is an unfilled
//! line in the front and top views and filled in the side view, to hide
//! the face's outline behind it. Import keeps each view's own style, the
//! key views show it exactly, and between them the fill fades in.

use super::cli::relief;
use super::fidelity::check_key_views;
use super::render::{framing, render, scratch};
use image::RgbImage;
use relief::math::DVec2;
use relief::math::orientation::Orientation;
use relief::math::view_style::blend_view_styles;
use relief::model::Model;
use relief::model::view_styles::resolve_view_styles;
use relief::scene::color::{Color, srgb_to_linear};
use relief::scene::file::save_scene_file;
use relief::scene::format::{SceneDef, ViewStyleDef};
use relief::scene::load_scene_file;
use std::path::{Path, PathBuf};

const VIEWS: [(&str, f64, f64, &str); 3] = [
    ("front", 0.0, 0.0, "tests/svg/gnome/front.svg"),
    ("side", 0.0, 90.0, "tests/svg/gnome/side.svg"),
    ("top", 90.0, 0.0, "tests/svg/gnome/top.svg"),
];

const NOSE: &str = "Nose/nose";
/// The side view's nose fill.
const NOSE_FILL: Color = Color::rgb(0xf2, 0xa8, 0x80);

/// Imports the gnome into `dir`; returns the scene file and what was printed on stderr.
fn import_gnome(dir: &Path) -> (PathBuf, String) {
    let out = dir.join("gnome.scene.ron");
    let mut args = vec!["import-svg".to_string()];
    for (name, pitch, yaw, file) in VIEWS {
        args.push("--view".into());
        args.push(format!("{name}={pitch},{yaw}:{file}"));
    }
    args.extend(["-o".to_string(), out.display().to_string()]);
    let arg_refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let result = relief(&arg_refs);
    let stderr = String::from_utf8_lossy(&result.stderr).to_string();
    assert_eq!(result.status.code(), Some(0), "{stderr}");
    (out, stderr)
}

fn nose_index(def: &SceneDef) -> usize {
    def.shapes.iter().position(|s| s.name == NOSE).unwrap()
}

#[test]
fn import_keeps_the_side_views_nose_fill_and_says_the_style_differs_per_view() {
    let (out, stderr) = import_gnome(&scratch("per_view_style_import"));
    assert!(
        stderr.contains("warning: style differs per view: Nose/nose (side fills it)"),
        "{stderr}"
    );
    let def = load_scene_file(&out).unwrap().def;
    let nose = &def.shapes[nose_index(&def)];
    // Its own style is the first view's: an unfilled line.
    assert!(!nose.filled);
    assert!(nose.outline.is_some());
    assert_eq!(nose.styles.len(), 1, "{:?}", nose.styles);
    assert_eq!(
        nose.styles.get("side"),
        Some(&ViewStyleDef {
            fill: Some(NOSE_FILL),
            fill_opacity: Some(1.0),
            ..ViewStyleDef::default()
        })
    );
    // The shapes painted alike in every view have no per-view style.
    let others: Vec<&str> = def
        .shapes
        .iter()
        .filter(|s| s.name != NOSE && !s.styles.is_empty())
        .map(|s| s.name.as_str())
        .collect();
    assert!(others.is_empty(), "{others:?}");
}

#[test]
fn the_posed_style_is_each_key_views_own_and_half_filled_halfway_from_front_to_side() {
    let (out, _) = import_gnome(&scratch("per_view_style_pose"));
    let loaded = load_scene_file(&out).unwrap();
    let def = &loaded.def;
    let model = Model::build(&loaded).unwrap();
    let nose = nose_index(def);
    let shape = &def.shapes[nose];
    let base = def
        .materials
        .iter()
        .find(|m| m.name == shape.material)
        .unwrap()
        .base_color;
    let styles = resolve_view_styles(def, shape, base).unwrap();
    let posed = |pitch: f64, yaw: f64| {
        let blend = model.space.blend_at(Orientation::from_degrees(pitch, yaw));
        let weights = model.space.style_weights(nose, &blend);
        blend_view_styles(&styles.0, &weights)
    };
    let skin = [NOSE_FILL.r, NOSE_FILL.g, NOSE_FILL.b].map(srgb_to_linear);
    const TOLERANCE: f64 = 1e-9;
    // The key views: exactly their own style.
    assert_eq!(posed(0.0, 0.0), styles.0[0]);
    assert_eq!(posed(0.0, 0.0).fill_opacity, 0.0);
    let side = posed(0.0, 90.0);
    assert_eq!(side, styles.0[1]);
    assert_eq!(side.fill_opacity, 1.0);
    // Halfway: half the fill, in the side's colour (the front lends none).
    let half = posed(0.0, 45.0);
    println!(
        "nose at yaw 45: fill opacity {}, colour {:?}",
        half.fill_opacity, half.fill
    );
    assert!((half.fill_opacity - 0.5).abs() < TOLERANCE, "{half:?}");
    for (got, want) in half.fill.to_array().into_iter().zip(skin) {
        assert!((got - want).abs() < TOLERANCE, "{half:?}");
    }
    // The stroke is the same in every view, so it stays as it is.
    assert_eq!(half.stroke_opacity, side.stroke_opacity);
    assert!((half.stroke_width - side.stroke_width).abs() < TOLERANCE);
}

/// Side of the halfway renders.
const HALF_SIZE: u32 = 128;

/// Mean colour (RGB, 0–255) of the pixels of `image` inside `polygon`
/// (pixels) and at least `margin` pixels from its edges (off the stroke).
fn mean_inside(image: &RgbImage, polygon: &[DVec2], margin: f64) -> ([f64; 3], usize) {
    let inside = |p: DVec2| {
        let mut odd = false;
        for (i, a) in polygon.iter().enumerate() {
            let b = polygon[(i + 1) % polygon.len()];
            if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
                odd = !odd;
            }
        }
        odd
    };
    let near_edge = |p: DVec2| {
        polygon.iter().enumerate().any(|(i, a)| {
            let b = polygon[(i + 1) % polygon.len()];
            let ab = b - *a;
            let t = ((p - *a).dot(ab) / ab.length_squared().max(1e-12)).clamp(0.0, 1.0);
            (p - (*a + t * ab)).length() < margin
        })
    };
    let (mut sum, mut count) = ([0.0; 3], 0);
    for (x, y, pixel) in image.enumerate_pixels() {
        let p = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
        if inside(p) && !near_edge(p) {
            for (s, c) in sum.iter_mut().zip(pixel.0) {
                *s += f64::from(c);
            }
            count += 1;
        }
    }
    (sum.map(|s| s / count.max(1) as f64), count)
}

#[test]
fn per_view_style_is_reproduced_at_both_key_views_and_blended_halfway_between() {
    require_gpu!();
    // The key views, each against its own drawing (fidelity ≥ 98 %, every
    // colour region, the side's nose fill among them, reproduced).
    check_key_views("gnome", &VIEWS);

    // Halfway from the front to the side, the nose's inside is the even mix
    // of the gnome with the nose unfilled everywhere and filled everywhere:
    // the three scenes differ in the nose's styles alone.
    let dir = scratch("per_view_style_halfway");
    let (imported, _) = import_gnome(&dir);
    let def = load_scene_file(&imported).unwrap().def;
    let nose = nose_index(&def);
    let mut unfilled = def.clone();
    unfilled.shapes[nose].styles.0.clear();
    let mut filled = def.clone();
    filled.shapes[nose].styles.0 = VIEWS
        .iter()
        .map(|(view, ..)| {
            let style = ViewStyleDef {
                fill: Some(NOSE_FILL),
                fill_opacity: Some(1.0),
                ..ViewStyleDef::default()
            };
            (view.to_string(), style)
        })
        .collect();
    let size = format!("{HALF_SIZE}x{HALF_SIZE}");
    let render_at_45 = |name: &str, scene: &SceneDef| {
        let file = dir.join(format!("{name}.scene.ron"));
        save_scene_file(&file, scene).unwrap();
        let out = dir.join(format!("{name}.png"));
        render(&file, &out, &["--size", &size, "--yaw", "45"]);
        image::open(&out).unwrap().to_rgb8()
    };
    let half = render_at_45("half", &def);
    let none = render_at_45("unfilled", &unfilled);
    let full = render_at_45("filled", &filled);
    // The nose's posed contour, in the renders' pixels.
    let loaded = load_scene_file(&imported).unwrap();
    let model = Model::build(&loaded).unwrap();
    let orientation = Orientation::from_degrees(0.0, 45.0);
    let frame = framing(&model, orientation, &half);
    let polygon: Vec<DVec2> = model.pose(orientation).shapes[nose]
        .points
        .iter()
        .map(|&p| frame.to_pixel(p))
        .collect();
    let (h, count) = mean_inside(&half, &polygon, 2.0);
    let (n, _) = mean_inside(&none, &polygon, 2.0);
    let (f, _) = mean_inside(&full, &polygon, 2.0);
    // The even mix, in sRGB values and in linear light (whichever the
    // target blends in).
    let to_linear = |c: f64| srgb_to_linear(c.round().clamp(0.0, 255.0) as u8);
    let to_srgb = |l: f64| f64::from(relief::scene::color::linear_to_srgb(l));
    let mix_srgb: Vec<f64> = (0..3).map(|i| 0.5 * (n[i] + f[i])).collect();
    let mix_linear: Vec<f64> = (0..3)
        .map(|i| to_srgb(0.5 * (to_linear(n[i]) + to_linear(f[i]))))
        .collect();
    let off = |mix: &[f64]| (0..3).map(|i| (h[i] - mix[i]).abs()).fold(0.0, f64::max);
    println!(
        "nose inside at yaw 45 ({count} px): unfilled {n:.1?}, filled {f:.1?}, halfway {h:.1?}; \
         even mix in sRGB {mix_srgb:.1?} (off by {:.1}), in linear light {mix_linear:.1?} (off by {:.1})",
        off(&mix_srgb),
        off(&mix_linear)
    );
    assert!(count >= 20, "the nose covers only {count} px");
    let apart = (0..3).map(|i| (n[i] - f[i]).abs()).fold(0.0, f64::max);
    assert!(apart > 30.0, "filled and unfilled look alike: {n:?} {f:?}");
    assert!(
        off(&mix_srgb).min(off(&mix_linear)) < 4.0,
        "halfway {h:?} is not the even mix of {n:?} and {f:?}"
    );
}
