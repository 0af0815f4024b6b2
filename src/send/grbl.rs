//! Streaming G-code to GRBL with the character-counting protocol.
//!
//! GRBL's serial receive buffer holds 128 bytes. The sender keeps the lengths of the lines sent
//! and not yet answered (each with its `\n`); it sends the next line only while their sum stays
//! at most 127, and every `ok` frees the oldest one. `error:N` or `ALARM:N` stops the stream at
//! once: nothing more is sent, and the error names the command, its line in the file and what
//! the code means ([`error_meaning`], [`alarm_meaning`]). Lines GRBL already holds after a
//! failing one may still run (GRBL keeps going after an `error`); the message says how many.
//!
//! Before the first line the sender waits up to the banner time for GRBL's start-up banner
//! (`Grbl 1.1h ['$' for help]`, printed when opening the port resets the board), and goes on
//! without it. A banner in the middle of the stream means the controller was reset: the
//! stream stops. Waiting for an `ok` beyond the timeout (a long move can hold GRBL's planner),
//! the sender asks for a status report with the real-time `?`: an answer proves the controller
//! alive and the wait goes on; no answer within another timeout is an error. On Ctrl-C the
//! lines GRBL holds are let finish (their `ok`s awaited), then the pen-up command is sent.

use super::link::{Clock, Link, LinkFailure, Port};
use super::{Progress, SendError, SendOptions, Stream};
use std::collections::VecDeque;

/// GRBL's receive buffer, bytes.
pub const RX_BUFFER: usize = 128;

/// What GRBL 1.1's common `error:N` codes mean.
pub fn error_meaning(code: u32) -> Option<&'static str> {
    Some(match code {
        1 => "a G-code word has no letter",
        2 => "bad number format (a value is missing or malformed)",
        3 => "unknown '$' system command",
        4 => "negative value where a positive one is expected",
        5 => "homing is not enabled in the settings",
        8 => "'$' command only valid when GRBL is idle",
        9 => "G-code locked out during alarm or jog (unlock with $X or home with $H)",
        11 => "line too long (GRBL's line buffer)",
        15 => "jog target beyond the machine's travel",
        20 => "unsupported or invalid G-code command",
        21 => "two G-code commands of the same modal group in one line",
        22 => "feed rate not set",
        23 => "command needs an integer value",
        24 => "two commands in one line both need the axis words",
        25 => "a word is repeated in the line",
        26 => "command needs axis words and there are none",
        27 => "line number N out of range",
        28 => "command is missing a required P or L word",
        33 => "invalid motion target (impossible arc or probe target)",
        36 => "unused words left in the line",
        _ => return None,
    })
}

/// What GRBL 1.1's `ALARM:N` codes mean.
pub fn alarm_meaning(code: u32) -> Option<&'static str> {
    Some(match code {
        1 => "hard limit triggered; the position is likely lost, re-home",
        2 => "soft limit: the motion target exceeds the machine's travel",
        3 => "reset while in motion; the position is likely lost, re-home",
        4 | 5 => "probe failure",
        6..=9 => "homing failure",
        _ => return None,
    })
}

/// `error:N` / `ALARM:N` with its meaning when known.
fn describe(kind: &str, code: &str) -> String {
    let meaning = code.trim().parse::<u32>().ok().and_then(|n| {
        if kind == "error" {
            error_meaning(n)
        } else {
            alarm_meaning(n)
        }
    });
    match meaning {
        Some(m) => format!("{kind}:{} ({m})", code.trim()),
        None => format!("{kind}:{}", code.trim()),
    }
}

/// A line sent and not yet answered: its item and its length with `\n`.
struct InFlight {
    item: usize,
    len: usize,
}

struct Grbl<'s, 'a, 'l, 'p, P, C> {
    link: &'s mut Link<'l, P, C>,
    stream: &'s mut Stream<'a>,
    progress: &'s mut Progress<'p>,
    in_flight: VecDeque<InFlight>,
    /// Bytes in GRBL's receive buffer (sum of the in-flight lengths).
    held: usize,
}

/// Streams the items of `stream` to GRBL.
pub(crate) fn send<P: Port, C: Clock>(
    link: &mut Link<'_, P, C>,
    stream: &mut Stream<'_>,
    options: &SendOptions,
    progress: &mut Progress<'_>,
) -> Result<(), SendError> {
    let mut g = Grbl {
        link,
        stream,
        progress,
        in_flight: VecDeque::new(),
        held: 0,
    };
    g.wait_for_banner(options)?;
    let mut next = 0;
    let mut cancelled = false;
    while next < g.stream.items.len() {
        if g.link.cancelled() {
            cancelled = true;
            break;
        }
        let len = g.stream.items[next].text.len() + 1;
        if g.held + len > RX_BUFFER - 1 {
            g.await_answer()?;
            continue;
        }
        let mut line = g.stream.items[next].text.clone().into_bytes();
        line.push(b'\n');
        g.link.write_all(&line).map_err(|f| g.failure(&f, next))?;
        g.in_flight.push_back(InFlight { item: next, len });
        g.held += len;
        next += 1;
        // Take the answers already there without waiting.
        while g.link.poll_now().map_err(|f| g.failure(&f, next))? {}
        while let Some(answer) = g.link.take_line() {
            g.handle(&answer)?;
        }
    }
    while !g.in_flight.is_empty() {
        g.await_answer()?;
    }
    if !cancelled {
        return Ok(());
    }
    let resume = g.stream.items[next..]
        .iter()
        .find_map(|i| i.command)
        .map(|k| k + 1);
    g.stream.items.push(super::Item {
        text: options.pen_up.clone(),
        command: None,
    });
    let pen_up = g.stream.items.len() - 1;
    let mut line = options.pen_up.clone().into_bytes();
    line.push(b'\n');
    g.link.write_all(&line).map_err(|f| g.failure(&f, pen_up))?;
    g.in_flight.push_back(InFlight {
        item: pen_up,
        len: line.len(),
    });
    g.held += line.len();
    while !g.in_flight.is_empty() {
        g.await_answer()?;
    }
    match resume {
        Some(resume) => Err(SendError::Interrupted { resume }),
        None => Ok(()),
    }
}

impl<P: Port, C: Clock> Grbl<'_, '_, '_, '_, P, C> {
    fn wait_for_banner(&mut self, options: &SendOptions) -> Result<(), SendError> {
        let start = self.link.clock.now();
        while self.link.clock.now() - start < options.banner_wait && !self.link.cancelled() {
            self.link.poll().map_err(|f| self.failure(&f, 0))?;
            while let Some(line) = self.link.take_line() {
                if line.starts_with("Grbl ") {
                    return Ok(());
                }
            }
        }
        Ok(())
    }

    /// The 1-based file command of item `item`, or of the next file command after it.
    fn command_at(&self, item: usize) -> Option<usize> {
        self.stream.items[item..]
            .iter()
            .find_map(|i| i.command)
            .map(|k| k + 1)
    }

    /// Where to resume when the link fails: the oldest unanswered line, else `next`.
    fn failure(&self, f: &LinkFailure, next: usize) -> SendError {
        let item = self.in_flight.front().map_or(next, |l| l.item);
        let resume = self.command_at(item.min(self.stream.items.len()));
        let done = resume.map_or(self.stream.commands.len(), |r| r - 1);
        let what = match f {
            LinkFailure::Disconnected(why) => format!("disconnected ({why})"),
            LinkFailure::WriteStalled => format!(
                "could not write for {:.1} s",
                self.link.timeout.as_secs_f64()
            ),
        };
        SendError::Failed {
            message: format!(
                "{}: {what} after {done} of {} commands were acknowledged",
                self.stream.port,
                self.stream.commands.len()
            ),
            resume,
        }
    }

    /// Describes item `item` as `command K (line L) 'text'`.
    fn describe_item(&self, item: usize) -> String {
        let it = &self.stream.items[item];
        match it.command {
            Some(k) => format!(
                "command {} (line {}) '{}'",
                k + 1,
                self.stream.commands[k].line,
                crate::input_text::quote(&it.text)
            ),
            None => format!(
                "the sender's own command '{}'",
                crate::input_text::quote(&it.text)
            ),
        }
    }

    /// Waits for one answer line and handles it; asks `?` after a silent timeout.
    fn await_answer(&mut self) -> Result<(), SendError> {
        let mut since = self.link.clock.now();
        let mut probed = false;
        loop {
            if let Some(answer) = self.link.take_line() {
                if answer.starts_with('<') {
                    // A status report: GRBL is alive and busy.
                    since = self.link.clock.now();
                    probed = false;
                    continue;
                }
                return self.handle(&answer);
            }
            if self.link.clock.now() - since > self.link.timeout {
                if probed {
                    let awaited = match self.in_flight.front() {
                        Some(l) => format!("'ok' to {}", self.describe_item(l.item)),
                        None => "an answer".into(),
                    };
                    return Err(SendError::Failed {
                        message: format!(
                            "{}: no answer within {:.1} s: waited for {awaited}, and for a status report to '?' (is it a GRBL controller, at this baud rate?)",
                            self.stream.port,
                            self.link.timeout.as_secs_f64()
                        ),
                        resume: self.in_flight.front().and_then(|l| self.command_at(l.item)),
                    });
                }
                let next = self.stream.items.len();
                self.link
                    .write_all(b"?")
                    .map_err(|f| self.failure(&f, next))?;
                probed = true;
                since = self.link.clock.now();
            }
            let next = self.stream.items.len();
            self.link.poll().map_err(|f| self.failure(&f, next))?;
        }
    }

    /// One line from GRBL.
    fn handle(&mut self, answer: &str) -> Result<(), SendError> {
        let lower = answer.to_ascii_lowercase();
        if lower == "ok" {
            if let Some(l) = self.in_flight.pop_front() {
                self.held -= l.len;
                if let Some(k) = self.stream.items[l.item].command {
                    self.progress.done(k + 1);
                }
            }
            return Ok(());
        }
        if let Some(code) = lower.strip_prefix("error:") {
            let Some(l) = self.in_flight.front() else {
                return Err(SendError::Failed {
                    message: format!(
                        "{}: GRBL {} with no line pending",
                        self.stream.port,
                        describe("error", code)
                    ),
                    resume: None,
                });
            };
            let after = self.in_flight.len() - 1;
            let also = if after > 0 {
                format!("; {after} line(s) after it were already in GRBL's buffer and may run")
            } else {
                String::new()
            };
            return Err(SendError::Failed {
                message: format!(
                    "{}: GRBL {} on {}{also}; nothing more was sent",
                    self.stream.port,
                    describe("error", code),
                    self.describe_item(l.item)
                ),
                resume: self.command_at(l.item),
            });
        }
        if let Some(code) = lower.strip_prefix("alarm:") {
            let (item, running) = match self.in_flight.front() {
                Some(l) => (
                    l.item,
                    format!(" while {} was pending", self.describe_item(l.item)),
                ),
                None => (self.stream.items.len(), String::new()),
            };
            return Err(SendError::Failed {
                message: format!(
                    "{}: GRBL ALARM:{}{running}; nothing more was sent (clear the alarm with $X or home with $H before resuming)",
                    self.stream.port,
                    describe("ALARM", code).trim_start_matches("ALARM:")
                ),
                resume: (item < self.stream.items.len())
                    .then(|| self.command_at(item))
                    .flatten(),
            });
        }
        if answer.starts_with("Grbl ") {
            let item = self
                .in_flight
                .front()
                .map_or(self.stream.items.len(), |l| l.item);
            return Err(SendError::Failed {
                message: format!(
                    "{}: GRBL restarted during the stream ('{}'); nothing more was sent",
                    self.stream.port,
                    crate::input_text::quote(answer)
                ),
                resume: (item < self.stream.items.len())
                    .then(|| self.command_at(item))
                    .flatten(),
            });
        }
        // Messages ([MSG:…], [GC:…], status reports) do not answer a line.
        Ok(())
    }
}
