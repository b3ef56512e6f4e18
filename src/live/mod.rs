//! Face tracking drives a model live (`relief live`, [`LivePlugin`]): the
//! VMC protocol ([`vmc`], OSC through `rosc`) and OpenSeeFace's records
//! ([`openseeface`]) read on a socket's own thread ([`receiver`]), merged
//! into the newest [`face::TrackedFace`], and turned by the scene's
//! `tracking` bindings into a pose each frame ([`rig`]). Nothing here reads
//! a file or runs anything because of a packet. See docs/live.md.

pub mod events;
pub mod face;
pub mod openseeface;
pub mod plugin;
pub mod receiver;
pub mod rig;
pub mod vmc;

pub use events::{PacketCounts, TrackEvent};
pub use plugin::{LivePlugin, LiveSystems, TrackingSource};
pub use receiver::{Protocol, TrackingReceiver};
pub use rig::{LivePose, TrackingRig, TrackingStatus};

#[cfg(test)]
mod reader_fuzz;
