//! Progress of a long render on stderr: a bar redrawn in place on a
//! terminal, one plain line per frame otherwise (logs, pipes, CI).

use std::io::{IsTerminal, Write};
use std::time::Instant;

/// Counts frames written and tells how far along the render is.
pub struct Progress {
    total: usize,
    started: Instant,
    terminal: bool,
}

/// Width of the bar in characters.
const BAR: usize = 30;

impl Progress {
    /// A progress report for `total` frames, starting now.
    pub fn new(total: usize) -> Self {
        Self {
            total,
            started: Instant::now(),
            terminal: std::io::stderr().is_terminal(),
        }
    }

    /// The line shown after `done` frames: frames, frames/s and the time left.
    pub fn line(&self, done: usize, elapsed_seconds: f64) -> String {
        let rate = if elapsed_seconds > 0.0 {
            done as f64 / elapsed_seconds
        } else {
            0.0
        };
        let left = self.total.saturating_sub(done);
        let eta = if rate > 0.0 {
            format_duration(left as f64 / rate)
        } else {
            "?".to_string()
        };
        format!(
            "{done}/{} frames, {rate:.1} frames/s, ETA {eta}",
            self.total
        )
    }

    /// Reports that `done` frames are written.
    pub fn frame_written(&mut self, done: usize) {
        let line = self.line(done, self.started.elapsed().as_secs_f64());
        let mut err = std::io::stderr().lock();
        if self.terminal {
            let filled = (BAR * done).checked_div(self.total).unwrap_or(BAR);
            let bar: String = "#".repeat(filled) + &"-".repeat(BAR - filled);
            let _ = write!(err, "\r[{bar}] {line}\x1b[K");
            if done >= self.total {
                let _ = writeln!(err);
            }
        } else {
            let _ = writeln!(err, "{line}");
        }
        let _ = err.flush();
    }
}

/// `seconds` as m:ss (or h:mm:ss).
pub fn format_duration(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    if s >= 3600 {
        format!("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
    } else {
        format!("{}:{:02}", s / 60, s % 60)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_gives_rate_and_time_left() {
        let p = Progress::new(100);
        assert_eq!(p.line(25, 10.0), "25/100 frames, 2.5 frames/s, ETA 0:30");
        assert_eq!(p.line(0, 0.0), "0/100 frames, 0.0 frames/s, ETA ?");
        assert_eq!(format_duration(3725.0), "1:02:05");
    }
}
