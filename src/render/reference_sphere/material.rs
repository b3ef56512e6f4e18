//! A material as the sphere shader reads it: its effect's kind and
//! parameters packed into a [`GpuMaterial`], the shader defs that number the
//! kinds (from the effect table, [`crate::scene::effect_table`]), and the
//! sphere detail each effect needs.

use crate::render::extract::{ExtractedMaterial, linear};
use crate::render::gpu::{GpuMaterial, effect_kind};
use crate::scene::color::Color as SceneColor;
use crate::scene::effect_table::EFFECTS;
use crate::scene::format::{Effect, HatchSpace, Pattern};
use bevy::math::Vec4;
use bevy::prelude::*;
use bevy::shader::ShaderDefVal;

/// The sphere shader's defs: `EFFECT_<ID>` = its kind for every entry of
/// the effect table (the WGSL writes `case #{EFFECT_PHONG}:`). The renderer
/// and the shader validation test compose the shader with these.
pub fn effect_shader_defs() -> Vec<ShaderDefVal> {
    EFFECTS
        .iter()
        .map(|e| ShaderDefVal::UInt(e.shader_def.into(), e.kind))
        .collect()
}

/// The sphere shader's record of a material.
pub fn gpu_material(m: &ExtractedMaterial) -> GpuMaterial {
    let base = linear(m.base);
    let rgb = |c| linear(c);
    let mut g = GpuMaterial { base, ..default() };
    match &m.effect {
        Effect::Solid => g.kind = effect_kind::SOLID,
        Effect::Phong {
            ambient,
            diffuse,
            specular,
            shininess,
        } => {
            g.kind = effect_kind::PHONG;
            g.a = Vec4::new(
                *ambient as f32,
                *diffuse as f32,
                *specular as f32,
                *shininess as f32,
            );
        }
        Effect::Gooch {
            warm,
            cool,
            alpha,
            beta,
        } => {
            g.kind = effect_kind::GOOCH;
            g.a = Vec4::new(*alpha as f32, *beta as f32, 0.0, 0.0);
            g.b = rgb(*cool);
            g.c = rgb(*warm);
        }
        Effect::Cel {
            bands,
            thresholds,
            colors,
        } => {
            g.kind = effect_kind::CEL;
            cel_bands(&mut g, *bands, thresholds, colors);
        }
        Effect::Environment { reflectivity } => {
            g.kind = effect_kind::ENVIRONMENT;
            g.a.x = *reflectivity as f32;
        }
        Effect::Texture {
            pattern,
            scale,
            color,
        } => {
            g.kind = effect_kind::TEXTURE;
            g.a.x = *scale as f32;
            g.b = rgb(*color);
            g.pattern = match pattern {
                Pattern::Checker => 0,
                Pattern::Stripes => 1,
                Pattern::Dots => 2,
            };
        }
        Effect::Lava { speed, scale } => {
            g.kind = effect_kind::LAVA;
            g.a = Vec4::new(*speed as f32, *scale as f32, 0.0, 0.0);
        }
        Effect::Hatching {
            space,
            density,
            ink,
        } => {
            g.kind = match space {
                HatchSpace::Object => effect_kind::HATCH_OBJECT,
                HatchSpace::Screen => effect_kind::HATCH_SCREEN,
            };
            g.a.x = *density as f32;
            g.b = rgb(*ink);
        }
    }
    g
}

/// A cel material's bands (2 to 16): each band's colour, the artist's own
/// or the base colour at a level, and the thresholds between them (evenly
/// spaced where not given).
fn cel_bands(g: &mut GpuMaterial, bands: u32, thresholds: &[f64], colors: &[SceneColor]) {
    let n = bands.clamp(2, 16);
    g.bands = n;
    for k in 0..n as usize {
        // A band of the artist's own colour, or the base colour at a
        // level (w = −1: the shader multiplies, so that a view's own
        // fill colour shades the bands too).
        g.colors[k] = match colors.get(k) {
            Some(c) => linear(*c),
            None => {
                let level = 0.35 + 0.65 * k as f32 / (n - 1) as f32;
                Vec4::new(level, level, level, -1.0)
            }
        };
    }
    for k in 0..(n - 1) as usize {
        let t = thresholds
            .get(k)
            .map_or((k + 1) as f32 / n as f32, |t| *t as f32);
        g.thresholds[k / 4][k % 4] = t;
    }
}

/// Sphere texels per on-screen pixel an effect needs. A sphere's `uv` is
/// linear in screen position across a round shape (`n_x = x/r`), so one
/// texel per pixel reads smooth shading (Phong, Gooch) as a full-size
/// sphere does; effects with sharp detail of their own (cel bands' edges,
/// the environment map, patterns, lava, object-space hatching) get two, so
/// that the read neither softens nor moves it by a pixel. No shape reads a
/// solid material's sphere: 0 keeps it the smallest, never resized.
pub fn texels_per_pixel(effect: &Effect) -> f64 {
    match effect {
        Effect::Solid => 0.0,
        Effect::Phong { .. } | Effect::Gooch { .. } => 1.0,
        Effect::Cel { .. }
        | Effect::Environment { .. }
        | Effect::Texture { .. }
        | Effect::Lava { .. }
        | Effect::Hatching { .. } => 2.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::format::MaterialDef;

    #[test]
    fn every_preset_is_drawn_with_the_kind_of_its_table_entry() {
        for entry in EFFECTS {
            let preset: MaterialDef = ron::from_str(entry.preset).unwrap();
            let material = ExtractedMaterial {
                base: preset.base_color,
                effect: preset.effect,
                root: Entity::PLACEHOLDER,
            };
            assert_eq!(gpu_material(&material).kind, entry.kind, "{}", entry.name);
        }
    }

    #[test]
    fn the_shader_defs_are_the_table_s_kinds() {
        let defs = effect_shader_defs();
        assert_eq!(defs.len(), EFFECTS.len());
        for (def, entry) in defs.iter().zip(EFFECTS) {
            assert_eq!(
                def,
                &ShaderDefVal::UInt(entry.shader_def.to_string(), entry.kind)
            );
        }
    }
}
