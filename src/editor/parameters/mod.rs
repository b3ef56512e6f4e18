//! Expression parameters: named values (a mouth's opening) whose key
//! values each shape may be drawn at (its variants). Their scene edits and
//! the variants' ([`commands`]), the values the model stands at and the
//! panel's edits on the editor ([`editing`]), and the Parameters panel
//! ([`panel`]).

pub mod commands;
pub mod editing;
pub mod panel;
