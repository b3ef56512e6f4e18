//! The editor's logic, without a window: the open [`document::Document`]
//! with its undo history, the scene edits of [`commands`], and the tools
//! (pen, select, move) as state machines fed [`tool_input`] events in the
//! edited view's model coordinates. The viewport and panels feed them from
//! the mouse; tests feed them directly.

pub mod commands;
pub mod document;
pub mod history;
pub mod move_tool;
pub mod path_edit;
pub mod pen;
pub mod select;
pub mod tool_input;
