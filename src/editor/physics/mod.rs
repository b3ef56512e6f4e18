//! Physics drivers in the editor: the scene edits ([`commands`]: add a
//! pendulum to a part, tune it, take it out, each one undo step) and the
//! Physics panel ([`panel`]). The drivers preview while the timeline plays,
//! as the timeline computes them (deterministic, from t = 0).

pub mod commands;
pub mod panel;
