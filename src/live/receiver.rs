//! The receiving side of `relief live`: a UDP socket read on its own
//! thread, each datagram decoded there and handed to the frame loop through
//! a bounded queue (a datagram that finds it full is dropped and counted),
//! so a flood costs the frame loop at most [`QUEUE_CAPACITY`] packets a frame.

use super::events::{PacketCounts, TrackEvent};
use super::openseeface::read_openseeface;
use super::vmc::read_vmc;
use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError, sync_channel};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// Packets waiting for the frame loop, at most.
pub const QUEUE_CAPACITY: usize = 512;

/// The receiving thread's stack: room to spare for the OSC decoder.
const STACK_BYTES: usize = 8 * 1024 * 1024;

/// Which protocol a socket speaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Protocol {
    /// OSC messages of the VMC protocol.
    Vmc,
    /// OpenSeeFace's binary records.
    OpenSeeFace,
}

impl Protocol {
    /// Its name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Protocol::Vmc => "VMC",
            Protocol::OpenSeeFace => "OpenSeeFace",
        }
    }

    /// Reads one datagram of this protocol.
    pub fn read(self, bytes: &[u8], out: &mut Vec<TrackEvent>, counts: &mut PacketCounts) {
        match self {
            Protocol::Vmc => read_vmc(bytes, out, counts),
            Protocol::OpenSeeFace => read_openseeface(bytes, out, counts),
        }
    }
}

/// One datagram's events, with when it arrived.
#[derive(Clone, Debug)]
pub struct Arrival {
    /// What it said.
    pub events: Vec<TrackEvent>,
    /// When `recv` returned it.
    pub at: Instant,
}

/// A listening socket and its thread; dropping it stops the thread.
pub struct TrackingReceiver {
    /// The address bound (the port chosen, when 0 was asked).
    pub address: SocketAddr,
    /// The protocol read.
    pub protocol: Protocol,
    queue: Receiver<Arrival>,
    counts: Arc<Mutex<PacketCounts>>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl TrackingReceiver {
    /// Binds `address` and starts reading it as `protocol`.
    pub fn bind(address: SocketAddr, protocol: Protocol) -> std::io::Result<Self> {
        let socket = UdpSocket::bind(address)?;
        socket.set_read_timeout(Some(Duration::from_millis(20)))?;
        let address = socket.local_addr()?;
        let (send, queue) = sync_channel(QUEUE_CAPACITY);
        let counts = Arc::new(Mutex::new(PacketCounts::default()));
        let stop = Arc::new(AtomicBool::new(false));
        let thread = {
            let (counts, stop) = (counts.clone(), stop.clone());
            std::thread::Builder::new()
                .name(format!("relief {} receiver", protocol.name()))
                .stack_size(STACK_BYTES)
                .spawn(move || receive(socket, protocol, send, counts, stop))?
        };
        Ok(Self {
            address,
            protocol,
            queue,
            counts,
            stop,
            thread: Some(thread),
        })
    }

    /// The packets waiting, oldest first (at most [`QUEUE_CAPACITY`]).
    pub fn drain(&self) -> impl Iterator<Item = Arrival> + '_ {
        self.queue.try_iter().take(QUEUE_CAPACITY)
    }

    /// The counts so far (published by the thread every millisecond).
    pub fn counts(&self) -> PacketCounts {
        self.counts.lock().map(|c| *c).unwrap_or_default()
    }

    /// Stops the thread and gives the final counts.
    pub fn finish(mut self) -> PacketCounts {
        self.stop_thread();
        self.counts()
    }

    fn stop_thread(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

impl Drop for TrackingReceiver {
    fn drop(&mut self) {
        self.stop_thread();
    }
}

/// The thread: reads until told to stop (or the queue's reader is gone).
fn receive(
    socket: UdpSocket,
    protocol: Protocol,
    send: SyncSender<Arrival>,
    counts: Arc<Mutex<PacketCounts>>,
    stop: Arc<AtomicBool>,
) {
    // One byte more than a UDP payload can be, so nothing is cut short.
    let mut buffer = vec![0u8; 65536];
    let mut local = PacketCounts::default();
    let mut last_publish = Instant::now();
    while !stop.load(Ordering::Relaxed) {
        let received = socket.recv_from(&mut buffer);
        if let Ok((n, _)) = received {
            let at = Instant::now();
            let mut events = Vec::new();
            protocol.read(&buffer[..n], &mut events, &mut local);
            if !events.is_empty() {
                match send.try_send(Arrival { events, at }) {
                    Ok(()) => {}
                    Err(TrySendError::Full(_)) => local.dropped += 1,
                    Err(TrySendError::Disconnected(_)) => return,
                }
            }
        }
        // Counts are published every millisecond at most, and on a quiet socket.
        if received.is_err() || last_publish.elapsed() >= Duration::from_millis(1) {
            if let Ok(mut c) = counts.lock() {
                c.add(&local);
            }
            local = PacketCounts::default();
            last_publish = Instant::now();
        }
    }
    if let Ok(mut c) = counts.lock() {
        c.add(&local);
    }
}
