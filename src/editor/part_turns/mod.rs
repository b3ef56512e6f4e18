//! Part turns: a part (a group of shapes) turned about its pivot, by pitch,
//! yaw and roll, in the scene or keyed on the timeline. The scene edits
//! ([`commands`]), the editor's part state ([`state`]) and its edits on
//! the editor ([`editing`]), the Parts panel ([`panel`]), and the turn
//! tool: its drag rules ([`turn_tool`]), its pointer events on the editor
//! ([`turn_feed`]), the pivot's screen plane ([`pivot_plane`]) and its
//! handle and overlay in the viewport ([`turn_handle`]).

pub mod commands;
pub mod editing;
pub mod panel;
pub mod pivot_plane;
pub mod state;
pub mod turn_feed;
pub mod turn_handle;
pub mod turn_tool;
