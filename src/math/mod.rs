//! Pure geometry of the 2.5D model: no ECS, no rendering, tested without a GPU.
//!
//! Data flows through these modules in this order:
//! [`contour_path`] (SVG path data → cubic Béziers) → [`contour_sampling`]
//! (uniform arc-length samples with outward normals) → [`correspondence`]
//! (same N, same winding, best start offset) → [`anchor`] (least-squares 3D
//! anchor per shape) → [`orientation_space`] (key and derived views on the
//! pitch/yaw plane, triangulated by [`triangulation`], with the depths of
//! [`paint_order`] at every node) → [`pose`] (barycentric blend + depth
//! order at one orientation). For drawing,
//! [`framing`] places the pose in an image, [`polygon::halving_triangles`] fills
//! it through a stencil and [`stroke`] outlines it.

pub mod anchor;
pub mod boolean_region;
pub mod contour_path;
pub mod contour_sampling;
pub mod correspondence;
pub mod environment;
pub mod expression;
pub mod framing;
pub mod index_map;
pub mod key_reduction;
pub mod mirror_match;
pub mod mirror_twins;
pub mod nearest_grid;
pub mod normal_field;
pub mod one_euro;
pub mod orientation;
pub mod orientation_range;
pub mod orientation_region;
pub mod orientation_space;
pub mod paint_order;
pub mod parallel;
pub mod part_turn;
pub mod physics;
pub mod polygon;
pub mod pose;
pub mod rng;
pub mod shelf_packing;
pub mod spring;
pub mod stroke;
pub mod swap_placement;
pub mod timeline;
pub mod tracking_map;
pub mod triangulation;
pub mod variant_order;
pub mod view_rules;
pub mod view_style;
pub mod winding_index;

pub use bevy::math::{DMat2, DMat3, DVec2, DVec3};
