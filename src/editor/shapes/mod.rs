//! Drawing shapes: the shapes' own edits ([`commands`]), their paint order
//! and groups ([`order`]), the paint order at a variant target
//! ([`variant_order`]) and mirror twins ([`mirror`]); the Shapes panel
//! ([`panel`], with its [`mirror_panel`] rows, and its edits at the edit
//! target: [`at_target`]); and the viewport tools that
//! draw and edit the contours in the edited key view — the [`pen`], the
//! [`select`] tool and the [`move_tool`], over the anchors and handles of
//! [`path_edit`].

pub mod at_target;
pub mod commands;
pub mod mirror;
pub mod mirror_panel;
pub mod move_tool;
pub mod order;
pub mod panel;
pub mod path_edit;
pub mod pen;
pub mod select;
pub mod variant_order;
