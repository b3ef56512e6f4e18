//! Fur on a shape (paper §4.6, Fig. 10): strands drawn over the shape's own
//! effect, rooted on a lattice inside the shape, growing along the
//! propagated normals and bent by gravity.

use super::effect::outside;
use serde::{Deserialize, Serialize};

/// A shape's fur. Every field is optional; the defaults make a short, soft coat.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FurDef {
    /// Strands per lattice cell, 0.1 to 64. Default 3.
    #[serde(default = "defaults::density")]
    pub density: f64,
    /// Side of a lattice cell in model units, > 0. Default 0.04. Strands per
    /// unit area are `density / cell²`, whatever the zoom.
    #[serde(default = "defaults::cell")]
    pub cell: f64,
    /// Strand length in model units, > 0. Default 0.08.
    #[serde(default = "defaults::length")]
    pub length: f64,
    /// Strand width in pixels, 0.25 to 16. Default 1.5.
    #[serde(default = "defaults::width")]
    pub width: f64,
    /// How far the tip sags, as a share of the length, 0 to 2. Default 0.3.
    #[serde(default = "defaults::gravity")]
    pub gravity: f64,
    /// Jitter of direction and length, 0 to 1. Default 0.35.
    #[serde(default = "defaults::randomness")]
    pub randomness: f64,
    /// How transparent the tip is, 0 (opaque) to 1 (invisible). Default 0.8.
    #[serde(default = "defaults::tip_fade")]
    pub tip_fade: f64,
    /// Seed of the strands' placement and jitter. Default 1.
    #[serde(default = "defaults::seed")]
    pub seed: u32,
}

/// Most strands one shape may have; denser fur is thinned to this.
pub const MAX_STRANDS_PER_SHAPE: u32 = 20_000;

impl Default for FurDef {
    fn default() -> Self {
        Self {
            density: defaults::density(),
            cell: defaults::cell(),
            length: defaults::length(),
            width: defaults::width(),
            gravity: defaults::gravity(),
            randomness: defaults::randomness(),
            tip_fade: defaults::tip_fade(),
            seed: defaults::seed(),
        }
    }
}

impl FurDef {
    /// Every problem with the parameters, as (field, message).
    pub fn problems(&self) -> Vec<(&'static str, String)> {
        let mut out = Vec::new();
        let mut range = |field: &'static str, value: f64, lo: f64, hi: f64| {
            if let Some(problem) = outside(field, value, lo, hi) {
                out.push((field, format!("fur {problem}")));
            }
        };
        range("density", self.density, 0.1, 64.0);
        range("cell", self.cell, 1e-4, 1e4);
        range("length", self.length, 1e-4, 1e4);
        range("width", self.width, 0.25, 16.0);
        range("gravity", self.gravity, 0.0, 2.0);
        range("randomness", self.randomness, 0.0, 1.0);
        range("tip_fade", self.tip_fade, 0.0, 1.0);
        out
    }
}

mod defaults {
    pub fn density() -> f64 {
        3.0
    }
    pub fn cell() -> f64 {
        0.04
    }
    pub fn length() -> f64 {
        0.08
    }
    pub fn width() -> f64 {
        1.5
    }
    pub fn gravity() -> f64 {
        0.3
    }
    pub fn randomness() -> f64 {
        0.35
    }
    pub fn tip_fade() -> f64 {
        0.8
    }
    pub fn seed() -> u32 {
        1
    }
}
