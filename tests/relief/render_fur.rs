//! Fur through `relief render` on a circle (small images).

use super::render_shading::{SIZE, circle_in, luminance, mean_difference, phong, render, scratch};
use image::RgbImage;
use relief::math::DVec2;
use relief::math::framing::Framing;
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::format::FurDef;
use relief::scene::{load_scene_file, save_scene_file};
use std::path::{Path, PathBuf};

/// The Phong circle with fur (`seed`), written next to `plain`.
fn furry(plain: &Path, seed: u32) -> PathBuf {
    let mut loaded = load_scene_file(plain).unwrap();
    loaded.def.shapes[0].fur = Some(FurDef {
        seed,
        length: 0.15,
        ..FurDef::default()
    });
    let path = plain.with_file_name(format!("furry{seed}.scene.ron"));
    save_scene_file(&path, &loaded.def).unwrap();
    path
}

/// Centre and radius of the circle in pixels.
fn circle_in_pixels(scene: &Path) -> (DVec2, f64) {
    let model = Model::build(&load_scene_file(scene).unwrap()).unwrap();
    let f = Framing::fit(
        model.space.bounding_sphere(),
        Orientation::FRONT,
        DVec2::splat(f64::from(SIZE)),
    );
    (f.to_pixel(DVec2::ZERO), f.pixels_per_unit)
}

fn at(x: u32, y: u32) -> DVec2 {
    DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5)
}

#[test]
fn fur_is_repeatable_by_seed_and_changes_only_the_shape_and_its_rim() {
    require_gpu!();
    let dir = scratch("fur-seed");
    let plain = circle_in(&dir, phong(), None);
    let (a, b, c) = (furry(&plain, 1), furry(&plain, 1), furry(&plain, 2));
    let bare = render(&plain, "bare", &[]);
    let one = render(&a, "one", &[]);
    assert!(
        one == render(&b, "again", &[]),
        "the same seed gave another picture"
    );
    assert!(
        mean_difference(&one, &render(&c, "two", &[])) > 0.5,
        "another seed, the same fur"
    );
    assert!(
        mean_difference(&one, &bare) > 1.0,
        "the fur changed nothing"
    );
    // Strands reach at most length · (1 + randomness/2) + sag beyond the
    // contour: 0.15 · 1.18 + 0.05 model units, plus their width.
    let (centre, radius) = circle_in_pixels(&plain);
    let reach = (0.15 * 1.18 + 0.05) * radius + 3.0;
    for (x, y, p) in one.enumerate_pixels() {
        if p != bare.get_pixel(x, y) {
            let d = at(x, y).distance(centre) - radius;
            assert!(
                d < reach,
                "pixel ({x}, {y}) changed {d:.1} px outside the circle"
            );
        }
    }
}

/// Mean luminance of the pixels just outside the rim (only fur there),
/// in the quarter facing `towards`.
fn rim_luminance(image: &RgbImage, scene: &Path, towards: DVec2) -> f64 {
    let (centre, radius) = circle_in_pixels(scene);
    let mut values = Vec::new();
    for (x, y, p) in image.enumerate_pixels() {
        let d = at(x, y) - centre;
        let up = DVec2::new(d.x, -d.y);
        let out = d.length() - radius;
        if (1.0..4.0).contains(&out) && up.normalize().dot(towards) > 0.7 && luminance(p.0) < 250.0
        {
            values.push(luminance(p.0));
        }
    }
    assert!(values.len() > 10, "{} fur pixels at the rim", values.len());
    values.iter().sum::<f64>() / values.len() as f64
}

#[test]
fn fur_takes_its_colour_from_the_effect_under_it() {
    require_gpu!();
    let dir = scratch("fur-colour");
    let plain = circle_in(&dir, phong(), Some("#c06020"));
    let scene = furry(&plain, 3);
    let image = render(&scene, "lit", &["--light", "-1,1,0.5"]);
    let lit = rim_luminance(&image, &scene, DVec2::new(-1.0, 1.0).normalize());
    let dark = rim_luminance(&image, &scene, DVec2::new(1.0, -1.0).normalize());
    assert!(
        lit > dark + 20.0,
        "fur by the lit rim {lit:.0}, by the dark rim {dark:.0}"
    );
}
