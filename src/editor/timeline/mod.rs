//! The timeline: keyframes of the orientation, the light, the expression
//! parameters and the part turns at times. Their edits ([`keyframes`]),
//! one keyframe put into one track ([`put_keyframe`]), and the timeline
//! panel with its transport and track area ([`panel`]).

pub mod keyframes;
pub mod panel;
pub mod put_keyframe;
