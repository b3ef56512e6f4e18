//! Lights an exported sprite sheet with its normal map, as a game engine's
//! 2D lights do: each pixel of `sheet.png` (the albedo: export with
//! `--effect solid`) shaded by Relief's Phong,
//! `base·(ambient + diffuse·max(n·l, 0)) + specular·max(r·v, 0)^shininess`
//! with the default parameters, `n` read from `sheet_normals.png` (green
//! up or down as `sheet.json` says), `v = (0, 0, 1)`, in linear RGB, over a
//! grey background. A check that the maps light correctly before they go
//! into Godot or Unity, and the picture of a lit sheet in docs/cli.md.
//!
//! `cargo run --example light_sheet -- DIR [X,Y,Z] OUT.png`

use image::{Rgb, RgbImage};
use relief::scene::color::{linear_to_srgb, srgb_to_linear};
use relief::scene::effect::Effect;
use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (dir, light, out) = match &args[..] {
        [dir, out] => (dir, "-0.5,0.6,0.8", out),
        [dir, light, out] => (dir, light.as_str(), out),
        _ => {
            eprintln!("usage: light_sheet DIR [X,Y,Z] OUT.png (DIR holds relief export's sheet)");
            return ExitCode::from(2);
        }
    };
    match light_sheet(&PathBuf::from(dir), light, &PathBuf::from(out)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("light_sheet: {message}");
            ExitCode::from(2)
        }
    }
}

fn light_sheet(dir: &std::path::Path, light: &str, out: &std::path::Path) -> Result<(), String> {
    let open = |name: &str| {
        image::open(dir.join(name))
            .map(|i| i.to_rgba8())
            .map_err(|e| format!("{}: {e}", dir.join(name).display()))
    };
    let (albedo, normals) = (open("sheet.png")?, open("sheet_normals.png")?);
    let json = std::fs::read_to_string(dir.join("sheet.json"))
        .map_err(|e| format!("{}: {e}", dir.join("sheet.json").display()))?;
    let json: serde_json::Value =
        serde_json::from_str(&json).map_err(|e| format!("sheet.json: {e}"))?;
    let green_down = json["meta"]["relief"]["normal_y"] == "down";
    let l: Vec<f64> = light
        .split(',')
        .filter_map(|v| v.trim().parse().ok())
        .collect();
    let [x, y, z] = l[..] else {
        return Err(format!("`{light}` is not a light direction X,Y,Z"));
    };
    let length = (x * x + y * y + z * z).sqrt();
    if !(length > 0.0 && length.is_finite()) {
        return Err(format!("`{light}` is not a non-zero direction"));
    }
    let l = [x / length, y / length, z / length];
    let Effect::Phong {
        ambient,
        diffuse,
        specular,
        shininess,
    } = relief::scene::presets::preset_effect("phong")?
    else {
        return Err("the phong preset is not Phong".into());
    };
    let background = [0.25_f64; 3];
    let mut lit = RgbImage::new(albedo.width(), albedo.height());
    for (px, py, a) in albedo.enumerate_pixels() {
        let nm = normals.get_pixel(px, py).0;
        let decode = |c: u8| f64::from(c) / 255.0 * 2.0 - 1.0;
        let mut n = [decode(nm[0]), decode(nm[1]), decode(nm[2])];
        if green_down {
            n[1] = -n[1];
        }
        let norm = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-9);
        let n = n.map(|c| c / norm);
        let nl = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
        // r·v with v = (0, 0, 1): the z of r = 2(n·l)n − l.
        let rv = (2.0 * nl * n[2] - l[2]).max(0.0);
        let highlight = if nl > 0.0 {
            specular * rv.powf(shininess)
        } else {
            0.0
        };
        let coverage = f64::from(a.0[3]) / 255.0;
        let pixel: [u8; 3] = std::array::from_fn(|c| {
            let base = srgb_to_linear(a.0[c]);
            let shaded = base * (ambient + diffuse * nl.max(0.0)) + highlight;
            let over = shaded * coverage + background[c] * (1.0 - coverage);
            linear_to_srgb(over)
        });
        lit.put_pixel(px, py, Rgb(pixel));
    }
    lit.save(out).map_err(|e| format!("{}: {e}", out.display()))
}
