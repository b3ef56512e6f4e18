//! Expression parameters: named values (a mouth's opening) whose key
//! values each shape may be drawn at (its variants). Their scene edits
//! ([`commands`]); what the tools edit — the rest, or the variants at one
//! channel: a key value or a combination ([`target`]); what a shape shows
//! at a combination before it is drawn there ([`combination`]); the
//! variants' edits: drawing, hidden or shown, a shape revealed
//! ([`variants`]); the values the model stands at and the panel's edits on
//! the editor ([`editing`]); what a target holds per key view
//! ([`summary`]); and the Parameters panel ([`panel`], with the variant
//! target's chooser and summary in [`target_panel`]).

pub mod combination;
pub mod commands;
pub mod editing;
pub mod panel;
pub mod summary;
pub mod target;
pub mod target_panel;
pub mod variants;
