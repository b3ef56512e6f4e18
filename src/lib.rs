//! Relief: interactive shading of 2.5D models.
pub mod math;
