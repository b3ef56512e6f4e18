//! The editor's logic, without a window: the open [`document::Document`]
//! with its undo history, the scene edits of [`commands`], and the tools
//! (pen, select, move) as state machines fed [`tool_input`] events in the
//! edited view's model coordinates. The viewport and panels feed them from
//! the mouse; tests feed them directly. [`app`] is the window: egui panels
//! ([`panels`], [`widgets`]) around the shaded model, autosave and recent
//! files ([`files`]).

pub mod app;
pub mod commands;
pub mod document;
pub mod files;
pub mod history;
pub mod live_update;
pub mod move_tool;
pub mod order_commands;
pub mod panels;
pub mod path_edit;
pub mod pen;
pub mod select;
pub mod state;
pub mod timeline_panel;
pub mod tool_input;
pub mod widgets;
