//! The artist's rules (Rivers et al. §4.2–4.3): overlap and visibility
//! rules holding in regions of the pitch–yaw map, complementary sets,
//! boolean expressions and 3D anchors. Their scene edits ([`commands`])
//! and the Rules panel ([`panel`]); their regions are edited on the map
//! ([`crate::editor::key_views::map_panel`]).

pub mod commands;
pub mod panel;
