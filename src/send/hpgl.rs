//! Streaming HP-GL with one of the plotter handshakes ([`Flow`]).
//!
//! - [`Flow::Enq`] (default): before each block the sender asks for the free buffer space with
//!   the HP device-control query `ESC.B`; the plotter answers a decimal byte count ended by CR,
//!   and the sender writes at most that many bytes, so the plotter's buffer can never overflow.
//!   While fewer than 16 bytes are free (or fewer than what is left) it waits 20 ms and asks
//!   again. A query unanswered within the timeout is an error naming the port.
//! - [`Flow::XonXoff`]: the plotter sends XOFF (`0x13`) when its buffer is nearly full and XON
//!   (`0x11`) when it has room again. The sender writes 16-byte chunks paced at the line rate
//!   (10 bits per byte at `--baud`), reading the line between chunks, so that at most one chunk
//!   is in flight when an XOFF arrives; devices stop far earlier than their last 16 bytes. An
//!   XOFF not lifted within the timeout is an error.
//! - [`Flow::RtsCts`]: hardware handshake, done by the serial driver (the CLI configures the
//!   port for it); the sender writes, and a write held for the whole timeout is an error. On a
//!   pseudo-terminal there are no modem lines: this can only be configured, not exercised.
//! - [`Flow::None`]: written as fast as the port takes it.
//!
//! After a disconnect the resume point is, with `ESC.B`, the first command not confirmed by a
//! later answer (the plotter had the bytes written before it); with the other handshakes the
//! first command not completely written (bytes still in the serial driver may be lost).
//!
//! A command may be split across blocks (the plotter's buffer holds bytes, not commands). On
//! Ctrl-C the command in progress is completed, then `PU;` is sent with the same handshake.

use super::link::{Clock, Link, LinkFailure, Port};
use super::{Flow, Progress, SendError, Stream};
use std::time::Duration;

const ENQ_QUERY: &[u8] = b"\x1b.B";
const XOFF: u8 = 0x13;
const XON: u8 = 0x11;
/// Bytes per write when pacing for Xon/Xoff, and the smallest block worth a query.
const CHUNK: usize = 16;
const RETRY: Duration = Duration::from_millis(20);

/// Streams `stream` (preamble and file commands) with `flow` at `baud` (for pacing).
pub(crate) fn send<P: Port, C: Clock>(
    link: &mut Link<'_, P, C>,
    stream: &mut Stream<'_>,
    flow: Flow,
    baud: u32,
    progress: &mut Progress<'_>,
) -> Result<(), SendError> {
    let mut xoff = false;
    let mut pen_up_queued = false;
    loop {
        if link.cancelled() && !pen_up_queued {
            stream.stop_after_current(PEN_UP.as_bytes());
            pen_up_queued = true;
        }
        if stream.done() {
            break;
        }
        let room = match flow {
            Flow::Enq => {
                let written = stream.pos;
                let space = query_space(link, stream)?;
                // The answer came after every byte written before the query.
                stream.confirmed = Some(written);
                let wanted = stream.remaining_in_current().min(CHUNK);
                if space < wanted {
                    link.clock.sleep(RETRY);
                    continue;
                }
                space
            }
            Flow::XonXoff => {
                read_flow_bytes(link, stream, &mut xoff)?;
                if xoff {
                    wait_for_xon(link, stream, &mut xoff)?;
                }
                CHUNK
            }
            Flow::RtsCts | Flow::None => 1024,
        };
        let chunk = stream.next_bytes(room);
        link.write_all(&chunk)
            .map_err(|f| stream.link_error(link_failure_message(&f, link.timeout)))?;
        if flow == Flow::XonXoff {
            // Pace at the line rate: 10 bits per byte.
            let secs = chunk.len() as f64 * 10.0 / f64::from(baud.max(1));
            link.clock.sleep(Duration::from_secs_f64(secs));
        }
        stream.advance(chunk.len());
        progress.report(stream);
    }
    link.drain()
        .map_err(|f| stream.link_error(link_failure_message(&f, link.timeout)))?;
    let resume = stream.resume_point();
    if pen_up_queued && resume <= stream.commands.len() {
        return Err(SendError::Interrupted { resume });
    }
    Ok(())
}

fn link_failure_message(f: &LinkFailure, timeout: Duration) -> String {
    match f {
        LinkFailure::Disconnected(why) => format!("disconnected ({why})"),
        LinkFailure::WriteStalled => format!(
            "could not write for {:.1} s (hardware flow control held by the device?)",
            timeout.as_secs_f64()
        ),
    }
}

/// Asks `ESC.B` and reads the decimal answer ended by CR.
fn query_space<P: Port, C: Clock>(
    link: &mut Link<'_, P, C>,
    stream: &Stream<'_>,
) -> Result<usize, SendError> {
    link.pending.clear();
    link.write_all(ENQ_QUERY)
        .map_err(|f| stream.link_error(link_failure_message(&f, link.timeout)))?;
    let start = link.clock.now();
    loop {
        if let Some(line) = link.take_line() {
            let digits = line.trim();
            return digits.parse::<usize>().map_err(|_| SendError::Failed {
                message: format!(
                    "{}: expected a number of free bytes in answer to ESC.B, got '{}'",
                    stream.port,
                    crate::input_text::quote(digits)
                ),
                resume: Some(stream.resume_point()),
            });
        }
        if link.clock.now() - start > link.timeout {
            return Err(stream.timeout_error(
                "an answer to the buffer-space query ESC.B (is it an HP-GL plotter, at this baud rate?)",
            ));
        }
        link.poll()
            .map_err(|f| stream.link_error(link_failure_message(&f, link.timeout)))?;
    }
}

/// Consumes XON/XOFF bytes received so far (other bytes are ignored).
fn read_flow_bytes<P: Port, C: Clock>(
    link: &mut Link<'_, P, C>,
    stream: &Stream<'_>,
    xoff: &mut bool,
) -> Result<(), SendError> {
    while link
        .poll_now()
        .map_err(|f| stream.link_error(link_failure_message(&f, link.timeout)))?
    {}
    for b in link.pending.drain(..) {
        match b {
            XOFF => *xoff = true,
            XON => *xoff = false,
            _ => {}
        }
    }
    Ok(())
}

fn wait_for_xon<P: Port, C: Clock>(
    link: &mut Link<'_, P, C>,
    stream: &Stream<'_>,
    xoff: &mut bool,
) -> Result<(), SendError> {
    let start = link.clock.now();
    while *xoff {
        if link.clock.now() - start > link.timeout {
            return Err(stream.timeout_error("XON after the device's XOFF"));
        }
        link.poll()
            .map_err(|f| stream.link_error(link_failure_message(&f, link.timeout)))?;
        for b in link.pending.drain(..) {
            match b {
                XOFF => *xoff = true,
                XON => *xoff = false,
                _ => {}
            }
        }
    }
    Ok(())
}

/// The HP-GL pen-up command sent after Ctrl-C.
pub const PEN_UP: &str = "PU;";
