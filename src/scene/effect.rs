//! Shading effects of a material (paper §4.6), with their parameters.
//!
//! Every effect but `Solid` is evaluated on the material's reference sphere
//! (a unit sphere turned to the model's orientation and lit by the scene's
//! light); a shape then reads the sphere where its normal points. Parameters
//! not written take the defaults below.

use super::color::Color;
use serde::{Deserialize, Serialize};

/// The shading effect of a material.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum Effect {
    /// Flat fill with the base colour (no normal field).
    #[default]
    Solid,
    /// Phong: `base·(ambient + diffuse·max(n·l, 0)) + specular·max(r·v, 0)^shininess`.
    Phong {
        /// Ambient share of the base colour, ≥ 0. Default 0.15.
        #[serde(default = "defaults::ambient")]
        ambient: f64,
        /// Diffuse share, ≥ 0. Default 0.85.
        #[serde(default = "defaults::diffuse")]
        diffuse: f64,
        /// Specular intensity, ≥ 0. Default 0.5.
        #[serde(default = "defaults::specular")]
        specular: f64,
        /// Specular exponent, ≥ 1. Default 32.
        #[serde(default = "defaults::shininess")]
        shininess: f64,
    },
    /// Gooch (Gooch et al. 1998): `mix(cool + α·base, warm + β·base, (1 + n·l)/2)`,
    /// plus a highlight.
    Gooch {
        /// The warm tone, facing the light. Default #aaaa00 (the paper's
        /// yellow, 0.4 linear).
        #[serde(default = "defaults::warm")]
        warm: Color,
        /// The cool tone, facing away. Default #0000aa (the paper's blue).
        #[serde(default = "defaults::cool")]
        cool: Color,
        /// Share of the base colour in the cool tone, in [0, 1]. Default 0.2.
        #[serde(default = "defaults::alpha")]
        alpha: f64,
        /// Share of the base colour in the warm tone, in [0, 1]. Default 0.6.
        #[serde(default = "defaults::beta")]
        beta: f64,
    },
    /// Cel (toon) shading: the diffuse term cut into `bands` flat tones.
    Cel {
        /// Number of tones, 2 to 16. Default 3.
        #[serde(default = "defaults::bands")]
        bands: u32,
        /// Optional: the `bands − 1` increasing thresholds of n·l in (0, 1)
        /// where the tone changes. Default: evenly spaced.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        thresholds: Vec<f64>,
        /// Optional: the `bands` tones, darkest first. Default: the base
        /// colour at 35 % … 100 % brightness.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        colors: Vec<Color>,
    },
    /// Environment mapping: the base colour mixed with a procedural sky and
    /// ground cube map seen in the reflection of the view direction.
    Environment {
        /// Share of the reflection, in [0, 1]. Default 0.7.
        #[serde(default = "defaults::reflectivity")]
        reflectivity: f64,
    },
    /// A static texture in the sphere's own coordinates (longitude, latitude).
    Texture {
        /// The pattern. Default Checker.
        #[serde(default)]
        pattern: Pattern,
        /// Repeats around the sphere, > 0. Default 8.
        #[serde(default = "defaults::texture_scale")]
        scale: f64,
        /// Second colour of the pattern. Default #ffffff.
        #[serde(default = "defaults::white")]
        color: Color,
    },
    /// Animated lava: two layers of noise scrolled at different speeds
    /// (parallax), glowing through a crust of the base colour. Driven by the
    /// scene time, never the wall clock, so renders are reproducible.
    Lava {
        /// Scroll speed in sphere units per second. Default 0.05.
        #[serde(default = "defaults::lava_speed")]
        speed: f64,
        /// Noise features around the sphere, > 0. Default 6.
        #[serde(default = "defaults::lava_scale")]
        scale: f64,
    },
    /// Pen hatching from a tonal art map (strokes added tone by tone, so a
    /// darker tone keeps every stroke of a lighter one).
    Hatching {
        /// Object: strokes on the reference sphere, turning with the model.
        /// Screen: strokes in image space, shifted by pitch and yaw, the
        /// sphere giving only tone and highlights. Default Object.
        #[serde(default)]
        space: HatchSpace,
        /// Stroke density: lines around the sphere (object) or across 250
        /// pixels (screen), > 0. Default 24.
        #[serde(default = "defaults::hatch_density")]
        density: f64,
        /// Stroke colour. Default #202020.
        #[serde(default = "defaults::ink")]
        ink: Color,
    },
}

/// A static texture's pattern.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Pattern {
    /// Squares of the two colours.
    #[default]
    Checker,
    /// Bands along the latitude.
    Stripes,
    /// Round dots of the second colour.
    Dots,
}

/// Where hatching strokes live.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum HatchSpace {
    /// On the reference sphere.
    #[default]
    Object,
    /// In the image.
    Screen,
}

impl Effect {
    /// Whether this is the flat colour (no normal field needed).
    pub fn is_solid(&self) -> bool {
        *self == Effect::Solid
    }

    /// The effect's name as written in scene files.
    pub fn name(&self) -> &'static str {
        match self {
            Effect::Solid => "Solid",
            Effect::Phong { .. } => "Phong",
            Effect::Gooch { .. } => "Gooch",
            Effect::Cel { .. } => "Cel",
            Effect::Environment { .. } => "Environment",
            Effect::Texture { .. } => "Texture",
            Effect::Lava { .. } => "Lava",
            Effect::Hatching { .. } => "Hatching",
        }
    }

    /// Every problem with the parameters, as (field, message).
    pub fn problems(&self) -> Vec<(&'static str, String)> {
        let mut out = Vec::new();
        let mut range = |field: &'static str, value: f64, lo: f64, hi: f64| {
            if !value.is_finite() || value < lo || value > hi {
                let hi = if hi.is_finite() {
                    format!("{hi}]")
                } else {
                    "∞)".to_string()
                };
                out.push((field, format!("{field} {value} is outside [{lo}, {hi}")));
            }
        };
        match self {
            Effect::Solid => {}
            Effect::Phong {
                ambient,
                diffuse,
                specular,
                shininess,
            } => {
                range("ambient", *ambient, 0.0, f64::INFINITY);
                range("diffuse", *diffuse, 0.0, f64::INFINITY);
                range("specular", *specular, 0.0, f64::INFINITY);
                range("shininess", *shininess, 1.0, 10_000.0);
            }
            Effect::Gooch { alpha, beta, .. } => {
                range("alpha", *alpha, 0.0, 1.0);
                range("beta", *beta, 0.0, 1.0);
            }
            Effect::Cel {
                bands,
                thresholds,
                colors,
            } => {
                range("bands", f64::from(*bands), 2.0, 16.0);
                if !thresholds.is_empty() {
                    let n = *bands as usize;
                    let increasing = thresholds.windows(2).all(|w| w[0] < w[1]);
                    let inside = thresholds.iter().all(|t| *t > 0.0 && *t < 1.0);
                    if thresholds.len() + 1 != n || !increasing || !inside {
                        out.push((
                            "thresholds",
                            format!(
                                "thresholds must be {} increasing numbers in (0, 1) for {bands} bands",
                                n.saturating_sub(1)
                            ),
                        ));
                    }
                }
                if !colors.is_empty() && colors.len() != *bands as usize {
                    out.push((
                        "colors",
                        format!("{} colors given for {bands} bands", colors.len()),
                    ));
                }
            }
            Effect::Environment { reflectivity } => {
                range("reflectivity", *reflectivity, 0.0, 1.0);
            }
            Effect::Texture { scale, .. } => range("scale", *scale, 1e-3, 1e4),
            Effect::Lava { speed, scale } => {
                range("speed", *speed, -1e3, 1e3);
                range("scale", *scale, 1e-3, 1e4);
            }
            Effect::Hatching { density, .. } => range("density", *density, 1e-3, 1e4),
        }
        out
    }
}

mod defaults {
    use super::Color;
    pub fn ambient() -> f64 {
        0.15
    }
    pub fn diffuse() -> f64 {
        0.85
    }
    pub fn specular() -> f64 {
        0.5
    }
    pub fn shininess() -> f64 {
        32.0
    }
    pub fn warm() -> Color {
        Color::rgb(0xaa, 0xaa, 0x00)
    }
    pub fn cool() -> Color {
        Color::rgb(0x00, 0x00, 0xaa)
    }
    pub fn alpha() -> f64 {
        0.2
    }
    pub fn beta() -> f64 {
        0.6
    }
    pub fn bands() -> u32 {
        3
    }
    pub fn reflectivity() -> f64 {
        0.7
    }
    pub fn texture_scale() -> f64 {
        8.0
    }
    pub fn white() -> Color {
        Color::rgb(0xff, 0xff, 0xff)
    }
    pub fn lava_speed() -> f64 {
        0.05
    }
    pub fn lava_scale() -> f64 {
        6.0
    }
    pub fn hatch_density() -> f64 {
        24.0
    }
    pub fn ink() -> Color {
        Color::rgb(0x20, 0x20, 0x20)
    }
}
