//! Both packet readers fed 10⁵ mutants each of well-formed packets (bit
//! flips, bytes overwritten with NaN, infinities and huge lengths, cuts,
//! splices and growth): no panic, and every event they give finite and
//! within the per-packet limit.

use super::events::{MAX_EVENTS_PER_PACKET, PacketCounts, TrackEvent};
use super::openseeface::{FaceRecord, read_openseeface};
use super::vmc::{encode_blends, encode_head, read_vmc};
use crate::math::rng::Rng;

/// Mutants per reader.
const MUTANTS: usize = 100_000;

/// One mutant of `seed`: one to four edits.
fn mutate(seed: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut b = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = if b.is_empty() { 0 } else { rng.below(b.len()) };
        match rng.below(7) {
            0 if !b.is_empty() => b[at] ^= 1 << rng.below(8),
            1 if at + 4 <= b.len() => {
                let words: [[u8; 4]; 5] = [
                    f32::NAN.to_le_bytes(),
                    f32::INFINITY.to_be_bytes(),
                    f32::NEG_INFINITY.to_le_bytes(),
                    u32::MAX.to_be_bytes(),
                    0x7fff_fff0u32.to_be_bytes(),
                ];
                let word: &[u8; 4] = rng.pick(&words);
                b[at..at + 4].copy_from_slice(word);
            }
            2 => b.truncate(at),
            3 => {
                let n = 1 + rng.below(64);
                b.splice(at..at, (0..n).map(|_| rng.next_u64() as u8));
            }
            4 if !b.is_empty() => {
                let from = rng.below(b.len());
                let len = rng.below(b.len() - from + 1).min(256);
                let piece = b[from..from + len].to_vec();
                b.splice(at..at, piece);
            }
            5 => b.extend(std::iter::repeat_n(b"#bundle\0", 1 + rng.below(30)).flatten()),
            _ => b.resize(b.len() + rng.below(4000), rng.next_u64() as u8),
        }
    }
    b
}

fn check(events: &[TrackEvent]) {
    assert!(events.len() <= MAX_EVENTS_PER_PACKET);
    for e in events {
        match e {
            TrackEvent::Head(a) => assert!(a.is_finite(), "{a:?}"),
            TrackEvent::Blend(name, v) => assert!(v.is_finite() && name.len() <= 64),
            TrackEvent::ApplyBlends => {}
        }
    }
}

fn campaign(
    seeds: &[Vec<u8>],
    read: fn(&[u8], &mut Vec<TrackEvent>, &mut PacketCounts),
) -> PacketCounts {
    let mut rng = Rng::new(41);
    let mut counts = PacketCounts::default();
    let mut events = Vec::new();
    for _ in 0..MUTANTS {
        let seed: &Vec<u8> = rng.pick(seeds);
        let mutant = mutate(seed, &mut rng);
        events.clear();
        read(&mutant, &mut events, &mut counts);
        check(&events);
    }
    counts
}

#[test]
fn a_hundred_thousand_mutated_vmc_packets_crash_nothing() {
    let seeds = vec![
        encode_head([0.1, 0.5, 0.0, 0.86]),
        encode_blends(&[("Blink", 1.0), ("A", 0.3), ("Joy", 0.0)]),
    ];
    let c = campaign(&seeds, read_vmc);
    println!("VMC fuzz: {MUTANTS} mutants: {}", c.summary());
    assert_eq!(c.packets, MUTANTS as u64);
    assert!(c.used > 0 && c.malformed > 0 && c.oversized > 0);
}

#[test]
fn a_hundred_thousand_mutated_openseeface_packets_crash_nothing() {
    let mut two = FaceRecord::default().encode();
    two.extend(FaceRecord::default().encode());
    let seeds = vec![
        FaceRecord {
            eyes: [1.0, 0.9],
            euler: FaceRecord::euler_for(30.0, 5.0, 0.0),
            ..Default::default()
        }
        .encode(),
        two,
    ];
    let c = campaign(&seeds, read_openseeface);
    println!("OpenSeeFace fuzz: {MUTANTS} mutants: {}", c.summary());
    assert_eq!(c.packets, MUTANTS as u64);
    assert!(c.used > 0 && c.malformed > 0 && c.non_finite > 0);
}
