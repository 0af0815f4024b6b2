//! Streaming a plot file to a serial plotter: HP-GL with a buffer handshake, G-code to GRBL.
//!
//! The file is first split into commands and validated as a whole ([`split`]):
//! nothing is sent from a file with an error. [`send`] then streams the commands over any
//! `Read + Write` port (the CLI opens a serial port; tests use a simulated device), with a
//! [`Clock`] for timeouts:
//!
//! - HP-GL: the handshakes of [`Flow`] (`src/send/hpgl.rs`: `ESC.B` buffer-space query, Xon/Xoff,
//!   RTS/CTS, none).
//! - GRBL (`src/send/grbl.rs`: character counting against the 128-byte receive buffer, `ok` per line,
//!   `error:N` and `ALARM:N` stop the stream).
//!
//! Commands are numbered from 1 in file order (for G-code, the lines that are sent). Resuming
//! at command N (`--from N`) first sends the state the earlier commands set ([`preamble`]).
//! Setting the cancel flag (Ctrl-C) stops the stream cleanly: the command in progress and those
//! the device already holds are completed, the pen is lifted, and the result is
//! [`SendError::Interrupted`] with the command to resume at. Every failure (timeout, device
//! error, disconnect) is a [`SendError::Failed`] naming the port and, where it makes sense, the
//! command to resume at; nothing here panics on what the device sends.

mod commands;
mod grbl;
mod hpgl;
mod link;
mod resume;

pub use commands::{detect_protocol, gcode_pen_up, split, Command, Protocol};
pub use hpgl::PEN_UP as HPGL_PEN_UP;
pub use link::{Clock, Port, SystemClock};
pub use resume::preamble;

use link::Link;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

/// HP-GL handshake (`src/send/hpgl.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    /// No handshake.
    None,
    /// Software flow control: XOFF `0x13` / XON `0x11` from the device.
    XonXoff,
    /// Hardware flow control (RTS/CTS lines, done by the serial driver).
    RtsCts,
    /// The HP buffer-space query `ESC.B`.
    Enq,
}

/// How to send: [`SendOptions::new`] with the protocol and the port's name, then the `with_*`
/// builders.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SendOptions {
    /// The protocol of the commands.
    pub protocol: Protocol,
    /// HP-GL handshake (ignored for GRBL). Default: [`Flow::Enq`].
    pub flow: Flow,
    /// Line speed, bits per second (paces Xon/Xoff). Default: 9600.
    pub baud: u32,
    /// Longest wait for an answer from the device. Default: 5 s.
    pub timeout: Duration,
    /// First command to send (1-based). Default: 1.
    pub from: usize,
    /// Commands sent before command `from` ([`resume::preamble`]). Default: none.
    pub preamble: Vec<String>,
    /// G-code pen-up command sent after Ctrl-C (HP-GL sends `PU;`). Default: `M3 S0`.
    pub pen_up: String,
    /// How long to wait for GRBL's `Grbl x.y` banner before sending anyway. Default: 2 s.
    pub banner_wait: Duration,
    /// The port's name for messages.
    pub port_name: String,
}

impl SendOptions {
    /// Sending `protocol` to the port called `port_name` (for messages), with the defaults of
    /// each field.
    pub fn new(protocol: Protocol, port_name: impl Into<String>) -> Self {
        Self {
            protocol,
            flow: Flow::Enq,
            baud: 9600,
            timeout: Duration::from_secs(5),
            from: 1,
            preamble: Vec::new(),
            pen_up: "M3 S0".into(),
            banner_wait: Duration::from_secs(2),
            port_name: port_name.into(),
        }
    }

    /// With the HP-GL handshake.
    #[must_use]
    pub fn with_flow(mut self, flow: Flow) -> Self {
        self.flow = flow;
        self
    }

    /// With the line speed.
    #[must_use]
    pub fn with_baud(mut self, baud: u32) -> Self {
        self.baud = baud;
        self
    }

    /// With the longest wait for an answer.
    #[must_use]
    pub fn with_timeout(mut self, timeout: Duration) -> Self {
        self.timeout = timeout;
        self
    }

    /// Resuming at command `from` (1-based) after the `preamble` that restores the state.
    #[must_use]
    pub fn with_resume(mut self, from: usize, preamble: Vec<String>) -> Self {
        self.from = from;
        self.preamble = preamble;
        self
    }

    /// With the G-code pen-up command sent after Ctrl-C.
    #[must_use]
    pub fn with_pen_up(mut self, pen_up: impl Into<String>) -> Self {
        self.pen_up = pen_up.into();
        self
    }

    /// With the wait for GRBL's banner.
    #[must_use]
    pub fn with_banner_wait(mut self, wait: Duration) -> Self {
        self.banner_wait = wait;
        self
    }
}

/// Why a stream stopped before the end.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SendError {
    /// Cancelled (Ctrl-C): the pen was lifted; `resume` is the first command not sent.
    Interrupted {
        /// Command to resume at.
        resume: usize,
    },
    /// A timeout, a device error or a disconnect.
    Failed {
        /// What happened, naming the port.
        message: String,
        /// Command to resume at, when known.
        resume: Option<usize>,
    },
}

impl std::fmt::Display for SendError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Interrupted { resume } => {
                write!(
                    f,
                    "stopped at command {resume}; resume with --from {resume}"
                )
            }
            Self::Failed {
                message,
                resume: Some(r),
            } => write!(f, "{message}; resume with --from {r}"),
            Self::Failed { message, .. } => f.write_str(message),
        }
    }
}

impl std::error::Error for SendError {}

/// Streams `commands[options.from - 1..]` (after the preamble) to `port` (any `Read + Write`,
/// see [`Port`]); `progress` is called
/// with (commands done, total) as they are sent (HP-GL) or acknowledged (GRBL).
///
/// # Errors
/// [`SendError::Interrupted`] when `cancel` was set, [`SendError::Failed`] otherwise.
pub fn send<P: Port, C: Clock>(
    port: &mut P,
    clock: &C,
    commands: &[Command],
    options: &SendOptions,
    cancel: &AtomicBool,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(), SendError> {
    let first = options.from.max(1) - 1;
    let mut items: Vec<Item> = options
        .preamble
        .iter()
        .map(|t| Item {
            text: t.clone(),
            command: None,
        })
        .collect();
    items.extend(commands.iter().enumerate().skip(first).map(|(k, c)| Item {
        text: c.text.clone(),
        command: Some(k),
    }));
    let mut stream = Stream {
        port: &options.port_name,
        timeout: options.timeout,
        commands,
        first,
        items,
        pos: 0,
        interrupted_at: None,
        confirmed: None,
    };
    let mut progress = Progress {
        callback: progress,
        total: commands.len(),
    };
    let mut link = Link::new(port, clock, options.timeout, cancel);
    progress.report(&stream);
    match options.protocol {
        Protocol::Hpgl => hpgl::send(
            &mut link,
            &mut stream,
            options.flow,
            options.baud,
            &mut progress,
        ),
        Protocol::Grbl => grbl::send(&mut link, &mut stream, options, &mut progress),
    }
}

/// One thing to send: a command of the file, or a preamble or pen-up command.
#[derive(Debug, Clone)]
pub(crate) struct Item {
    /// The bytes (for GRBL without `\n`).
    pub text: String,
    /// Index of the file command (0-based), `None` for the sender's own commands.
    pub command: Option<usize>,
}

/// The items to send and how far the sending has got, in bytes of the items' texts.
pub(crate) struct Stream<'a> {
    pub port: &'a str,
    pub timeout: Duration,
    pub commands: &'a [Command],
    /// Index of the first file command sent.
    pub first: usize,
    pub items: Vec<Item>,
    /// Bytes of the items sent so far.
    pub pos: usize,
    /// First file command dropped by [`Stream::stop_after_current`].
    pub interrupted_at: Option<usize>,
    /// Bytes the device is known to have received (for HP-GL `ESC.B`: those written before
    /// its last answer); `None` when the protocol cannot tell.
    pub confirmed: Option<usize>,
}

impl Stream<'_> {
    fn len(&self) -> usize {
        self.items.iter().map(|i| i.text.len()).sum()
    }

    /// Whether everything was sent.
    pub fn done(&self) -> bool {
        self.pos >= self.len()
    }

    /// The item containing byte `pos` and the offset where it starts.
    fn current(&self) -> Option<(usize, usize)> {
        let mut start = 0;
        for (k, item) in self.items.iter().enumerate() {
            if self.pos < start + item.text.len() {
                return Some((k, start));
            }
            start += item.text.len();
        }
        None
    }

    /// Bytes left in the item being sent.
    pub fn remaining_in_current(&self) -> usize {
        self.current()
            .map_or(0, |(k, start)| start + self.items[k].text.len() - self.pos)
    }

    /// Up to `max` next bytes.
    pub fn next_bytes(&self, max: usize) -> Vec<u8> {
        let mut out = Vec::with_capacity(max.min(4096));
        let mut start = 0;
        for item in &self.items {
            let t = item.text.as_bytes();
            let end = start + t.len();
            if end > self.pos && out.len() < max {
                let from = self.pos.max(start) - start;
                let take = (t.len() - from).min(max - out.len());
                out.extend_from_slice(&t[from..from + take]);
            }
            start = end;
        }
        out
    }

    /// Marks `n` more bytes sent.
    pub fn advance(&mut self, n: usize) {
        self.pos += n;
    }

    /// Drops the items after the one in progress and appends `pen_up`.
    pub fn stop_after_current(&mut self, pen_up: &[u8]) {
        let keep = match self.current() {
            Some((k, start)) if start < self.pos => k + 1,
            Some((k, _)) => k,
            None => self.items.len(),
        };
        self.interrupted_at = Some(
            self.items[keep..]
                .iter()
                .find_map(|i| i.command)
                .unwrap_or(self.commands.len()),
        );
        self.items.truncate(keep);
        self.items.push(Item {
            text: String::from_utf8_lossy(pen_up).into_owned(),
            command: None,
        });
    }

    /// File commands completely sent (counted from the start of the file).
    pub fn completed(&self) -> usize {
        self.completed_at(self.pos)
    }

    /// File commands completely within the first `pos` bytes.
    fn completed_at(&self, pos: usize) -> usize {
        let mut start = 0;
        let mut done = self.first;
        for item in &self.items {
            start += item.text.len();
            if start > pos {
                break;
            }
            if let Some(k) = item.command {
                done = k + 1;
            }
        }
        done
    }

    /// The command to resume at (1-based): after an interruption the first one dropped,
    /// otherwise the first one not completely sent.
    pub fn resume_point(&self) -> usize {
        self.interrupted_at.unwrap_or_else(|| self.completed()) + 1
    }

    /// A failure of the link, with the resume point: the first command not confirmed, or
    /// without confirmations the first not completely sent.
    pub fn link_error(&self, what: String) -> SendError {
        let resume = match self.confirmed {
            Some(pos) => self.completed_at(pos) + 1,
            None => self.resume_point(),
        };
        SendError::Failed {
            message: format!(
                "{}: {what} after {} of {} commands",
                self.port,
                resume - 1,
                self.commands.len()
            ),
            resume: (resume <= self.commands.len()).then_some(resume),
        }
    }

    /// The device did not answer within the timeout.
    pub fn timeout_error(&self, awaited: &str) -> SendError {
        let resume = self.resume_point();
        SendError::Failed {
            message: format!(
                "{}: no answer within {:.1} s: waited for {awaited}",
                self.port,
                self.timeout.as_secs_f64()
            ),
            resume: (resume > 1 && resume <= self.commands.len()).then_some(resume),
        }
    }
}

/// The progress callback with the total.
pub(crate) struct Progress<'a> {
    callback: &'a mut dyn FnMut(usize, usize),
    total: usize,
}

impl Progress<'_> {
    fn report(&mut self, stream: &Stream<'_>) {
        (self.callback)(stream.completed(), self.total);
    }

    /// Reports `done` file commands.
    pub fn done(&mut self, done: usize) {
        (self.callback)(done, self.total);
    }
}

#[cfg(test)]
mod tests;
