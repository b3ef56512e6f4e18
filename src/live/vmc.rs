//! Reading the VMC protocol (OSC over UDP, decoded by `rosc`): the `Head`
//! bone of `/VMC/Ext/Bone/Pos` (name, position x y z, quaternion x y z w)
//! and blend shapes, `/VMC/Ext/Blend/Val` (name, value) then
//! `/VMC/Ext/Blend/Apply`. Everything else is counted, not read.

use super::events::{MAX_NAME_BYTES, PacketCounts, TrackEvent, push_event};
use crate::math::tracking_map::head_angles;
use rosc::{OscMessage, OscPacket, OscType};

/// The port a VMC receiver commonly listens on.
pub const VMC_PORT: u16 = 39539;

/// Datagrams larger than this are refused (a sender's whole frame of bones
/// and blend shapes is a few KiB).
pub const MAX_VMC_BYTES: usize = 32 * 1024;

/// OSC bundles nested deeper than this are refused before decoding (each
/// level of nesting is a level of recursion in the decoder).
pub const MAX_BUNDLE_TAGS: usize = 16;

/// Reads one VMC datagram into `out`, counting into `counts` (its
/// `packets` and `used` included).
pub fn read_vmc(bytes: &[u8], out: &mut Vec<TrackEvent>, counts: &mut PacketCounts) {
    counts.packets += 1;
    if bytes.len() > MAX_VMC_BYTES || bundle_tags(bytes) > MAX_BUNDLE_TAGS {
        counts.oversized += 1;
        return;
    }
    let Ok((_, packet)) = rosc::decoder::decode_udp(bytes) else {
        counts.malformed += 1;
        return;
    };
    let before = out.len();
    // Bundles are walked with a stack of their contents, not by recursion.
    let mut stack = vec![packet];
    while let Some(packet) = stack.pop() {
        match packet {
            OscPacket::Message(m) => read_message(m, out, counts),
            OscPacket::Bundle(b) => stack.extend(b.content.into_iter().rev()),
        }
    }
    if out.len() > before {
        counts.used += 1;
    }
}

/// How many times `#bundle\0` occurs in `bytes`.
fn bundle_tags(bytes: &[u8]) -> usize {
    bytes.windows(8).filter(|w| w == b"#bundle\0").count()
}

/// A number argument as f64 (OSC floats, doubles and integers).
fn number(arg: &OscType) -> Option<f64> {
    match *arg {
        OscType::Float(f) => Some(f as f64),
        OscType::Double(d) => Some(d),
        OscType::Int(i) => Some(i as f64),
        _ => None,
    }
}

fn read_message(m: OscMessage, out: &mut Vec<TrackEvent>, counts: &mut PacketCounts) {
    match m.addr.as_str() {
        "/VMC/Ext/Bone/Pos" => {
            let Some(OscType::String(bone)) = m.args.first() else {
                counts.wrong_types += 1;
                return;
            };
            if bone != "Head" {
                // Other bones are valid VMC that Relief does not read.
                counts.unknown_addresses += 1;
                return;
            }
            let numbers: Option<Vec<f64>> = m.args[1..].iter().map(number).collect();
            let Some(v) = numbers.filter(|v| v.len() == 7) else {
                counts.wrong_types += 1;
                return;
            };
            if v.iter().any(|x| !x.is_finite()) {
                counts.non_finite += 1;
                return;
            }
            match head_angles(v[3], v[4], v[5], v[6]) {
                Some(angles) => push_event(out, TrackEvent::Head(angles), counts),
                None => counts.wrong_types += 1,
            }
        }
        "/VMC/Ext/Blend/Val" => {
            let (Some(OscType::String(name)), Some(value), 2) =
                (m.args.first(), m.args.get(1).and_then(number), m.args.len())
            else {
                counts.wrong_types += 1;
                return;
            };
            if name.is_empty() || name.len() > MAX_NAME_BYTES {
                counts.wrong_types += 1;
            } else if !value.is_finite() {
                counts.non_finite += 1;
            } else {
                push_event(out, TrackEvent::Blend(name.clone(), value), counts);
            }
        }
        "/VMC/Ext/Blend/Apply" => push_event(out, TrackEvent::ApplyBlends, counts),
        _ => counts.unknown_addresses += 1,
    }
}

/// The OSC bytes of a `/VMC/Ext/Bone/Pos` message for bone `Head` at the
/// origin with rotation `q` (x, y, z, w): for tests and recordings.
pub fn encode_head(q: [f32; 4]) -> Vec<u8> {
    let mut args = vec![OscType::String("Head".into())];
    args.extend([0.0, 0.0, 0.0].into_iter().map(OscType::Float));
    args.extend(q.into_iter().map(OscType::Float));
    encode(OscPacket::Message(OscMessage {
        addr: "/VMC/Ext/Bone/Pos".into(),
        args,
    }))
}

/// The OSC bytes of a bundle setting blend values then applying them.
pub fn encode_blends(values: &[(&str, f32)]) -> Vec<u8> {
    let mut content: Vec<OscPacket> = values
        .iter()
        .map(|(name, v)| {
            OscPacket::Message(OscMessage {
                addr: "/VMC/Ext/Blend/Val".into(),
                args: vec![OscType::String((*name).into()), OscType::Float(*v)],
            })
        })
        .collect();
    content.push(OscPacket::Message(OscMessage {
        addr: "/VMC/Ext/Blend/Apply".into(),
        args: vec![],
    }));
    encode(OscPacket::Bundle(rosc::OscBundle {
        timetag: rosc::OscTime {
            seconds: 0,
            fractional: 1,
        },
        content,
    }))
}

fn encode(packet: OscPacket) -> Vec<u8> {
    rosc::encoder::encode(&packet).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use bevy::math::{EulerRot, Quat};

    fn read(bytes: &[u8]) -> (Vec<TrackEvent>, PacketCounts) {
        let (mut out, mut counts) = (Vec::new(), PacketCounts::default());
        read_vmc(bytes, &mut out, &mut counts);
        (out, counts)
    }

    fn message(addr: &str, args: Vec<OscType>) -> Vec<u8> {
        encode(OscPacket::Message(OscMessage {
            addr: addr.into(),
            args,
        }))
    }

    #[test]
    fn a_head_bone_gives_its_angles() {
        let q = Quat::from_euler(EulerRot::YXZ, 70f32.to_radians(), 10f32.to_radians(), 0.0);
        let (events, counts) = read(&encode_head([q.x, q.y, q.z, q.w]));
        let [TrackEvent::Head(a)] = events.as_slice() else {
            panic!("{events:?}");
        };
        assert!((a.yaw - 70.0).abs() < 1e-3 && (a.pitch - 10.0).abs() < 1e-3);
        assert_eq!((counts.packets, counts.used, counts.refused()), (1, 1, 0));
    }

    #[test]
    fn a_bundle_of_blends_gives_values_then_apply() {
        let (events, counts) = read(&encode_blends(&[("Blink", 1.0), ("A", 0.5)]));
        assert_eq!(
            events,
            vec![
                TrackEvent::Blend("Blink".into(), 1.0),
                TrackEvent::Blend("A".into(), 0.5),
                TrackEvent::ApplyBlends
            ]
        );
        assert_eq!(counts.refused(), 0);
    }

    #[test]
    fn hostile_packets_are_counted_by_kind_and_give_nothing() {
        let s = |t: &str| OscType::String(t.into());
        let f = OscType::Float;
        let cases: Vec<(Vec<u8>, fn(&PacketCounts) -> u64)> = vec![
            (b"not osc at all".to_vec(), |c| c.malformed),
            (encode_head([0.0, 0.0, 0.0, 1.0])[..20].to_vec(), |c| {
                c.malformed
            }),
            (vec![0u8; MAX_VMC_BYTES + 1], |c| c.oversized),
            (b"#bundle\0".repeat(40), |c| c.oversized),
            (message("/VMC/Ext/Bone/Pos", vec![s("Head"), f(1.0)]), |c| {
                c.wrong_types
            }),
            (message("/VMC/Ext/Bone/Pos", vec![f(1.0)]), |c| {
                c.wrong_types
            }),
            (message("/VMC/Ext/Blend/Val", vec![f(1.0), s("A")]), |c| {
                c.wrong_types
            }),
            (
                message("/VMC/Ext/Blend/Val", vec![s(&"x".repeat(65)), f(1.0)]),
                |c| c.wrong_types,
            ),
            (
                message("/VMC/Ext/Blend/Val", vec![s("A"), f(f32::NAN)]),
                |c| c.non_finite,
            ),
            (
                message("/VMC/Ext/Blend/Val", vec![s("A"), f(f32::INFINITY)]),
                |c| c.non_finite,
            ),
            (message("/VMC/Ext/Root/Pos", vec![]), |c| {
                c.unknown_addresses
            }),
            (message("/VMC/Ext/Bone/Pos", vec![s("Neck"), f(0.0)]), |c| {
                c.unknown_addresses
            }),
            (
                message(
                    "/VMC/Ext/Bone/Pos",
                    [s("Head")]
                        .into_iter()
                        .chain((0..7).map(|_| f(0.0)))
                        .collect(),
                ),
                |c| c.wrong_types,
            ),
        ];
        for (k, (bytes, kind)) in cases.iter().enumerate() {
            let (events, counts) = read(bytes);
            assert!(events.is_empty(), "case {k}: {events:?}");
            assert_eq!(kind(&counts), 1, "case {k}: {counts:?}");
            assert_eq!(counts.used, 0, "case {k}");
        }
    }

    #[test]
    fn a_packet_of_many_messages_gives_at_most_the_event_limit() {
        let names: Vec<String> = (0..400).map(|k| format!("b{k}")).collect();
        let values: Vec<(&str, f32)> = names.iter().map(|n| (n.as_str(), 0.5)).collect();
        let (events, counts) = read(&encode_blends(&values));
        assert_eq!(events.len(), super::super::events::MAX_EVENTS_PER_PACKET);
        assert_eq!(counts.excess_events, 401 - events.len() as u64);
    }
}
