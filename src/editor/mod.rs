//! The editor, by feature, around a small core.
//!
//! The core: the open [`document::Document`] with its undo [`history`]
//! and its refusals ([`edit_error`]), the names an edit looks up
//! ([`scene_lookup`]); the editor's [`state`] outside the document; the
//! tools' shared input ([`tool_input`]) and their dispatch ([`tools`]);
//! what the menus and shortcuts can ask ([`actions`]); the window
//! ([`app`]), showing the document without a respawn where it can
//! ([`live_update`]), with autosave and recent [`files`]; and the egui
//! shell ([`ui`]: menu, tool and status bars, viewport, dialogs, shared
//! widgets, the shortcut table).
//!
//! The features, each a folder with its scene edits (commands), its panel
//! and its viewport tool where it has one: [`shapes`] (drawing: pen,
//! select, move, order, mirror), [`key_views`], [`part_turns`],
//! [`parameters`], [`rules`], [`timeline`] and [`styles`] (materials,
//! per-view style, light). The tools run without a window: tests feed
//! them directly, through [`tools`] as the viewport does.

pub mod actions;
pub mod app;
pub mod document;
pub mod edit_error;
pub mod files;
pub mod history;
pub mod key_views;
pub mod live_update;
pub mod parameters;
pub mod part_turns;
pub mod physics;
pub mod rules;
pub mod scene_lookup;
pub mod shapes;
pub mod state;
pub mod styles;
pub mod timeline;
pub mod tool_input;
pub mod tools;
pub mod ui;
