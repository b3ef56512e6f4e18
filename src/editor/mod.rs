//! The editor's logic, without a window: the open [`document::Document`]
//! with its undo history, the scene edits of [`commands`], and the tools
//! (pen, select, move) as state machines fed [`tool_input`] events in the
//! edited view's model coordinates; the [`part_turns`] with their
//! [`turn_tool`], fed in the current orientation's image plane. The viewport and panels feed them from
//! the mouse; tests feed them directly, through [`tools`] as the window
//! does. [`actions`] are what the menus and keys can ask. [`app`] is the
//! window: the egui interface ([`ui`], one file per part of the window)
//! around the shaded model, autosave and recent files ([`files`]).

pub mod actions;
pub mod app;
pub mod commands;
pub mod document;
pub mod edit_error;
pub mod files;
pub mod history;
pub mod live_update;
pub mod move_tool;
pub mod parameters;
pub mod part_turns;
pub mod parts_state;
pub mod path_edit;
pub mod pen;
pub mod pivot_plane;
pub mod select;
pub mod state;
pub mod tool_input;
pub mod tools;
pub mod turn_feed;
pub mod turn_tool;
pub mod ui;
