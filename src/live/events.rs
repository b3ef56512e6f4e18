//! What a tracker's packet says, once read: a head's rotation, blend values
//! by name, and the counters of what was refused.

use crate::math::tracking_map::HeadAngles;

/// Blend names longer than this many bytes are refused (counted as bad).
pub const MAX_NAME_BYTES: usize = 64;

/// Events read from one packet, at most (the rest are dropped and counted).
pub const MAX_EVENTS_PER_PACKET: usize = 256;

/// One thing a packet says.
#[derive(Clone, Debug, PartialEq)]
pub enum TrackEvent {
    /// The head's rotation, degrees (see [`crate::math::tracking_map`]).
    Head(HeadAngles),
    /// A blend shape's or feature's value (VMC's `/VMC/Ext/Blend/Val`,
    /// OpenSeeFace's eyes and features).
    Blend(String, f64),
    /// The blend values sent so far take effect together (`/VMC/Ext/Blend/Apply`).
    ApplyBlends,
}

/// Counters of the packets a source received, good and bad.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PacketCounts {
    /// Datagrams received.
    pub packets: u64,
    /// Datagrams that gave at least one event.
    pub used: u64,
    /// Not a packet of the protocol at all (OSC that does not decode, an
    /// OpenSeeFace datagram not a whole number of records).
    pub malformed: u64,
    /// Over the size limit, or OSC bundles nested too deep.
    pub oversized: u64,
    /// A known address with arguments of the wrong number or types, or a
    /// name too long.
    pub wrong_types: u64,
    /// OSC addresses Relief does not read (other bones, `/VMC/Ext/Root/Pos`, …).
    pub unknown_addresses: u64,
    /// NaN or infinite numbers (the value is ignored).
    pub non_finite: u64,
    /// Events past [`MAX_EVENTS_PER_PACKET`] in one packet.
    pub excess_events: u64,
    /// Packets read but dropped because the frame loop had not taken the
    /// ones before (the queue was full).
    pub dropped: u64,
}

impl PacketCounts {
    /// Adds `other`'s counts to these.
    pub fn add(&mut self, other: &PacketCounts) {
        self.packets += other.packets;
        self.used += other.used;
        self.malformed += other.malformed;
        self.oversized += other.oversized;
        self.wrong_types += other.wrong_types;
        self.unknown_addresses += other.unknown_addresses;
        self.non_finite += other.non_finite;
        self.excess_events += other.excess_events;
        self.dropped += other.dropped;
    }

    /// Everything refused or dropped.
    pub fn refused(&self) -> u64 {
        self.malformed
            + self.oversized
            + self.wrong_types
            + self.unknown_addresses
            + self.non_finite
            + self.excess_events
            + self.dropped
    }

    /// One line: `packets 120 (used 118), malformed 1, …` (zero counts left out).
    pub fn summary(&self) -> String {
        let mut s = format!("packets {} (used {})", self.packets, self.used);
        for (name, n) in [
            ("malformed", self.malformed),
            ("oversized", self.oversized),
            ("wrong types", self.wrong_types),
            ("unknown addresses", self.unknown_addresses),
            ("NaN/inf", self.non_finite),
            ("excess events", self.excess_events),
            ("dropped (queue full)", self.dropped),
        ] {
            if n > 0 {
                s.push_str(&format!(", {name} {n}"));
            }
        }
        s
    }
}

/// Pushes `event` unless `out` is full, counting the excess.
pub(crate) fn push_event(out: &mut Vec<TrackEvent>, event: TrackEvent, counts: &mut PacketCounts) {
    if out.len() < MAX_EVENTS_PER_PACKET {
        out.push(event);
    } else {
        counts.excess_events += 1;
    }
}
