//! The serial link as the protocols see it: any `Read + Write` port ([`Port`]), a [`Clock`] for
//! timeouts, and the cancel flag.
//!
//! The port's own read timeout should be short (the CLI uses 20 ms): a read that times out
//! (`TimedOut` or `WouldBlock`) only means "nothing yet", and the protocol code decides from the
//! clock how long it has waited. End of file, `EIO`, `EPIPE` and other errors mean the device is
//! gone ([`LinkFailure::Disconnected`]).

use std::io::{ErrorKind, Read, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Time for timeouts and pacing: the system clock, or a simulated one in tests.
pub trait Clock {
    /// Time since an arbitrary fixed start.
    fn now(&self) -> Duration;
    /// Waits `d`.
    fn sleep(&self, d: Duration);
}

/// The monotonic system clock.
#[derive(Debug, Clone, Copy)]
pub struct SystemClock(Instant);

impl SystemClock {
    /// A clock starting now.
    pub fn new() -> Self {
        Self(Instant::now())
    }
}

impl Default for SystemClock {
    fn default() -> Self {
        Self::new()
    }
}

impl Clock for SystemClock {
    fn now(&self) -> Duration {
        self.0.elapsed()
    }
    fn sleep(&self, d: Duration) {
        std::thread::sleep(d);
    }
}

/// A serial port as the sender needs it: `Read + Write`, and a check for received bytes that
/// does not wait.
pub trait Port: Read + Write {
    /// Whether received bytes are waiting to be read, without waiting. The default answers
    /// yes, so that a read is tried (which waits at most the port's own timeout).
    ///
    /// # Errors
    /// An I/O error of the port.
    fn input_waiting(&mut self) -> std::io::Result<bool> {
        Ok(true)
    }
}

/// Why the link cannot be used any more.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum LinkFailure {
    /// End of file or an I/O error: the device was unplugged or switched off.
    Disconnected(String),
    /// A write made no progress for the whole timeout (hardware flow control held).
    WriteStalled,
}

/// A port with its clock, timeout, cancel flag and the bytes read but not consumed yet.
pub(crate) struct Link<'a, P, C> {
    port: &'a mut P,
    pub clock: &'a C,
    pub timeout: Duration,
    cancel: &'a AtomicBool,
    /// Bytes received and not consumed yet.
    pub pending: Vec<u8>,
}

impl<'a, P: Port, C: Clock> Link<'a, P, C> {
    pub fn new(port: &'a mut P, clock: &'a C, timeout: Duration, cancel: &'a AtomicBool) -> Self {
        Self {
            port,
            clock,
            timeout,
            cancel,
            pending: Vec::new(),
        }
    }

    /// Whether the user asked to stop.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    /// One read (waiting at most the port's own short timeout); true when bytes arrived.
    pub fn poll(&mut self) -> Result<bool, LinkFailure> {
        let mut buf = [0u8; 256];
        match self.port.read(&mut buf) {
            Ok(0) => Err(LinkFailure::Disconnected("end of file".into())),
            Ok(n) => {
                self.pending.extend_from_slice(&buf[..n]);
                Ok(true)
            }
            Err(e) if matches!(e.kind(), ErrorKind::TimedOut | ErrorKind::WouldBlock) => Ok(false),
            Err(e) if e.kind() == ErrorKind::Interrupted => Ok(false),
            Err(e) => Err(LinkFailure::Disconnected(e.to_string())),
        }
    }

    /// Takes the bytes already received, without waiting; true when there were some.
    pub fn poll_now(&mut self) -> Result<bool, LinkFailure> {
        match self.port.input_waiting() {
            Ok(true) => self.poll(),
            Ok(false) => Ok(false),
            Err(e) => Err(LinkFailure::Disconnected(e.to_string())),
        }
    }

    /// Writes all of `bytes`, retrying while the port is not ready, for at most the timeout
    /// without progress.
    pub fn write_all(&mut self, mut bytes: &[u8]) -> Result<(), LinkFailure> {
        let mut last_progress = self.clock.now();
        while !bytes.is_empty() {
            match self.port.write(bytes) {
                Ok(0) => return Err(LinkFailure::Disconnected("wrote nothing".into())),
                Ok(n) => {
                    bytes = &bytes[n..];
                    last_progress = self.clock.now();
                }
                Err(e)
                    if matches!(
                        e.kind(),
                        ErrorKind::TimedOut | ErrorKind::WouldBlock | ErrorKind::Interrupted
                    ) =>
                {
                    if self.clock.now() - last_progress > self.timeout {
                        return Err(LinkFailure::WriteStalled);
                    }
                    self.clock.sleep(Duration::from_millis(5));
                }
                Err(e) => return Err(LinkFailure::Disconnected(e.to_string())),
            }
        }
        Ok(())
    }

    /// Waits until the bytes written have left (`flush`; `tcdrain` on a serial port).
    pub fn drain(&mut self) -> Result<(), LinkFailure> {
        match self.port.flush() {
            Ok(()) => Ok(()),
            Err(e) if matches!(e.kind(), ErrorKind::TimedOut | ErrorKind::Interrupted) => Ok(()),
            Err(e) => Err(LinkFailure::Disconnected(e.to_string())),
        }
    }

    /// The next complete line received (ended by CR or LF, without it; empty lines skipped),
    /// if any.
    pub fn take_line(&mut self) -> Option<String> {
        loop {
            let end = self
                .pending
                .iter()
                .position(|&b| b == b'\n' || b == b'\r')?;
            let line: Vec<u8> = self.pending.drain(..=end).collect();
            let text = String::from_utf8_lossy(&line[..end]).trim().to_string();
            if !text.is_empty() {
                return Some(text);
            }
        }
    }
}
