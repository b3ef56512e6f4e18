//! How the model looks: the materials ([`materials`], edited in the
//! [`material_panel`]), a shape's fill and stroke per key view
//! ([`view_style`], in the [`style_panel`]), and the light ([`light`], in
//! the [`light_panel`]).

pub mod light;
pub mod light_panel;
pub mod material_panel;
pub mod materials;
pub mod style_panel;
pub mod view_style;
