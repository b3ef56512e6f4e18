//! The key views: the drawn views of the object, each at a pitch and a
//! yaw. Their edits ([`commands`]: add one pre-filled from the model,
//! delete one), the Key views list ([`panel`]) and the pitch–yaw map where
//! they are placed and picked ([`map_panel`]).

pub mod commands;
pub mod map_panel;
pub mod panel;
