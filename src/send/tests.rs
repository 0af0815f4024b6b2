//! The protocols against in-process simulated devices on a simulated clock (the pseudo-terminal
//! tests in `tests/send.rs` drive the real binary).

use super::*;
use std::cell::Cell;
use std::collections::VecDeque;
use std::io::{self, ErrorKind, Read, Write};
use std::path::Path;
use std::rc::Rc;

/// A clock that only moves when someone sleeps or a read finds nothing.
#[derive(Clone, Default)]
struct FakeClock(Rc<Cell<Duration>>);

impl Clock for FakeClock {
    fn now(&self) -> Duration {
        self.0.get()
    }
    fn sleep(&self, d: Duration) {
        self.0.set(self.0.get() + d);
    }
}

/// What the fake device does with the bytes it gets.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    /// GRBL, `error:2` at this line (1-based) if any.
    Grbl(Option<usize>),
    /// HP-GL with a buffer of this size, one byte drawn per read call.
    Hpgl(usize),
    Silent,
}

struct FakeDevice {
    kind: Kind,
    clock: FakeClock,
    received: Vec<u8>,
    rx: Vec<u8>,
    max_rx: usize,
    lines: usize,
    out: VecDeque<u8>,
    escape: Vec<u8>,
    queries_seen: usize,
    status_queries: usize,
    reads: usize,
    /// What GRBL answers at the failing line.
    failure: &'static [u8],
    /// GRBL executes a line only this often (a long move), when set.
    slow: Option<Duration>,
    next_exec: Duration,
    /// Sets the cancel flag once this many bytes were received.
    cancel_at: Option<(usize, &'static AtomicBool)>,
}

impl FakeDevice {
    fn new(kind: Kind, clock: &FakeClock) -> Self {
        Self {
            kind,
            clock: clock.clone(),
            received: Vec::new(),
            rx: Vec::new(),
            max_rx: 0,
            lines: 0,
            out: VecDeque::new(),
            escape: Vec::new(),
            queries_seen: 0,
            status_queries: 0,
            reads: 0,
            failure: b"error:2\r\n",
            slow: None,
            next_exec: Duration::ZERO,
            cancel_at: None,
        }
    }
}

impl Port for FakeDevice {
    fn input_waiting(&mut self) -> io::Result<bool> {
        self.step();
        Ok(!self.out.is_empty())
    }
}

impl FakeDevice {
    /// The device's work between two looks at the line.
    fn step(&mut self) {
        match self.kind {
            Kind::Grbl(error_at) => {
                // Execute one line every fourth read (slower than the sender).
                self.reads += 1;
                let due = match self.slow {
                    Some(every) if self.clock.now() >= self.next_exec => {
                        self.next_exec = self.clock.now() + every;
                        true
                    }
                    Some(_) => false,
                    None => self.reads % 4 == 0,
                };
                if !due {
                } else if let Some(end) = self.rx.iter().position(|&b| b == b'\n') {
                    self.rx.drain(..=end);
                    self.lines += 1;
                    let answer: &[u8] = if error_at == Some(self.lines) {
                        self.failure
                    } else {
                        b"ok\r\n"
                    };
                    self.out.extend(answer);
                }
            }
            Kind::Hpgl(_) => {
                if !self.rx.is_empty() {
                    self.rx.remove(0);
                }
            }
            Kind::Silent => {}
        }
    }
}

impl Read for FakeDevice {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        self.step();
        if self.out.is_empty() {
            self.clock.sleep(Duration::from_millis(1));
            return Err(ErrorKind::TimedOut.into());
        }
        let n = buf.len().min(self.out.len());
        for b in buf.iter_mut().take(n) {
            *b = self.out.pop_front().unwrap_or(0);
        }
        Ok(n)
    }
}

impl Write for FakeDevice {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        for &b in buf {
            if let Kind::Hpgl(capacity) = self.kind {
                if b == 0x1b || !self.escape.is_empty() {
                    self.escape.push(b);
                    if self.escape == b"\x1b.B" {
                        self.queries_seen += 1;
                        let space = capacity - self.rx.len();
                        self.out.extend(format!("{space}\r").bytes());
                        self.escape.clear();
                    }
                    continue;
                }
            }
            if b == b'?' && matches!(self.kind, Kind::Grbl(_) | Kind::Silent) {
                self.status_queries += 1;
                if self.kind != Kind::Silent {
                    self.out.extend(b"<Idle>\r\n");
                }
                continue;
            }
            self.received.push(b);
            self.rx.push(b);
            self.max_rx = self.max_rx.max(self.rx.len());
            if let Some((at, flag)) = self.cancel_at {
                if self.received.len() >= at {
                    flag.store(true, std::sync::atomic::Ordering::SeqCst);
                }
            }
        }
        Ok(buf.len())
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

fn options(protocol: Protocol) -> SendOptions {
    SendOptions::new(protocol, "sim")
        .with_timeout(Duration::from_secs(1))
        .with_banner_wait(Duration::from_millis(10))
}

fn gcode(n: usize) -> Vec<Command> {
    let text: String = (0..n)
        .map(|k| format!("G1 X{k} Y{}\n", k * 7 % 13))
        .collect();
    split(&text, Path::new("t.gcode"), Protocol::Grbl).unwrap()
}

fn hpgl(n: usize) -> Vec<Command> {
    let text: String = (0..n)
        .map(|k| format!("PU{k},0;PD{},{};\n", k + 5, k * 3))
        .collect();
    split(&text, Path::new("t.hpgl"), Protocol::Hpgl).unwrap()
}

fn run(
    device: &mut FakeDevice,
    clock: &FakeClock,
    commands: &[Command],
    options: &SendOptions,
    cancel: &AtomicBool,
) -> (Result<(), SendError>, Vec<usize>) {
    let mut seen = Vec::new();
    let r = send(device, clock, commands, options, cancel, &mut |done, _| {
        seen.push(done)
    });
    (r, seen)
}

#[test]
fn grbl_never_overfills_the_receive_buffer() {
    let clock = FakeClock::default();
    let mut dev = FakeDevice::new(Kind::Grbl(None), &clock);
    let commands = gcode(200);
    let (r, seen) = run(
        &mut dev,
        &clock,
        &commands,
        &options(Protocol::Grbl),
        &AtomicBool::new(false),
    );
    assert_eq!(r, Ok(()));
    let expected: String = commands.iter().map(|c| format!("{}\n", c.text)).collect();
    assert_eq!(String::from_utf8_lossy(&dev.received), expected);
    assert!(dev.max_rx <= 127 && dev.max_rx > 100, "{}", dev.max_rx);
    assert_eq!(seen.last(), Some(&200));
    assert!(seen.windows(2).all(|w| w[0] <= w[1]));
}

#[test]
fn grbl_error_stops_with_the_command_and_its_line() {
    let clock = FakeClock::default();
    let mut dev = FakeDevice::new(Kind::Grbl(Some(5)), &clock);
    let commands = gcode(50);
    let (r, _) = run(
        &mut dev,
        &clock,
        &commands,
        &options(Protocol::Grbl),
        &AtomicBool::new(false),
    );
    let Err(SendError::Failed { message, resume }) = r else {
        panic!("{r:?}")
    };
    assert_eq!(resume, Some(5));
    assert!(
        message.contains("error:2 (bad number format")
            && message.contains("command 5 (line 5) 'G1 X4 Y2'"),
        "{message}"
    );
    // Only what fitted in the buffer with line 5 was sent.
    let sent = dev.received.iter().filter(|&&b| b == b'\n').count();
    assert!(sent < 5 + 127 / 9, "{sent} lines sent");
}

#[test]
fn silent_grbl_times_out_after_a_status_query() {
    let clock = FakeClock::default();
    let mut dev = FakeDevice::new(Kind::Silent, &clock);
    let (r, _) = run(
        &mut dev,
        &clock,
        &gcode(3),
        &options(Protocol::Grbl),
        &AtomicBool::new(false),
    );
    let Err(SendError::Failed { message, .. }) = r else {
        panic!("{r:?}")
    };
    assert!(
        message.contains("sim: no answer within 1.0 s: waited for 'ok' to command 1"),
        "{message}"
    );
    assert_eq!(dev.status_queries, 1);
    assert!(clock.now() >= Duration::from_secs(2) && clock.now() < Duration::from_secs(3));
}

#[test]
fn hpgl_buffer_query_sends_only_what_fits() {
    let clock = FakeClock::default();
    let mut dev = FakeDevice::new(Kind::Hpgl(40), &clock);
    let commands = hpgl(60);
    let (r, seen) = run(
        &mut dev,
        &clock,
        &commands,
        &options(Protocol::Hpgl),
        &AtomicBool::new(false),
    );
    assert_eq!(r, Ok(()));
    let expected: String = commands.iter().map(|c| c.text.as_str()).collect();
    assert_eq!(String::from_utf8_lossy(&dev.received), expected);
    assert!(dev.max_rx <= 40, "{}", dev.max_rx);
    assert!(dev.queries_seen > 10);
    assert_eq!(seen.last(), Some(&120));
}

#[test]
fn cancel_completes_the_command_then_lifts_the_pen() {
    static CANCEL: AtomicBool = AtomicBool::new(false);
    let clock = FakeClock::default();
    let mut dev = FakeDevice::new(Kind::Hpgl(40), &clock);
    dev.cancel_at = Some((100, &CANCEL));
    let commands = hpgl(60);
    let (r, _) = run(
        &mut dev,
        &clock,
        &commands,
        &options(Protocol::Hpgl),
        &CANCEL,
    );
    let Err(SendError::Interrupted { resume }) = r else {
        panic!("{r:?}")
    };
    let expected: String = commands[..resume - 1]
        .iter()
        .map(|c| c.text.as_str())
        .collect::<String>()
        + "PU;";
    assert_eq!(String::from_utf8_lossy(&dev.received), expected);
    assert!(expected.len() >= 100 && expected.len() < 130);
}

#[test]
fn resume_sends_the_preamble_then_the_rest() {
    let clock = FakeClock::default();
    let mut dev = FakeDevice::new(Kind::Grbl(None), &clock);
    let commands = gcode(10);
    let mut o = options(Protocol::Grbl);
    o.from = 8;
    o.preamble = vec!["G21 G90".into(), "M3 S0".into()];
    let (r, seen) = run(&mut dev, &clock, &commands, &o, &AtomicBool::new(false));
    assert_eq!(r, Ok(()));
    assert_eq!(
        String::from_utf8_lossy(&dev.received),
        "G21 G90\nM3 S0\nG1 X7 Y10\nG1 X8 Y4\nG1 X9 Y11\n"
    );
    assert_eq!(seen.first(), Some(&7));
    assert_eq!(seen.last(), Some(&10));
}

#[test]
fn grbl_alarm_stops_the_stream() {
    let clock = FakeClock::default();
    let mut dev = FakeDevice::new(Kind::Grbl(Some(3)), &clock);
    dev.failure = b"ALARM:1\r\n";
    let (r, _) = run(
        &mut dev,
        &clock,
        &gcode(40),
        &options(Protocol::Grbl),
        &AtomicBool::new(false),
    );
    let Err(SendError::Failed { message, resume }) = r else {
        panic!("{r:?}")
    };
    assert!(
        message.contains("ALARM:1 (hard limit triggered")
            && message.contains("while command 3 (line 3) 'G1 X2 Y1' was pending"),
        "{message}"
    );
    assert_eq!(resume, Some(3));
    assert!(dev.received.iter().filter(|&&b| b == b'\n').count() < 3 + 127 / 9);
}

#[test]
fn a_busy_grbl_that_answers_status_queries_is_not_a_timeout() {
    let clock = FakeClock::default();
    let mut dev = FakeDevice::new(Kind::Grbl(None), &clock);
    // Each line takes 2.5 timeouts to be acknowledged (a long move holding the planner).
    dev.slow = Some(Duration::from_millis(2500));
    let commands = gcode(30);
    let (r, _) = run(
        &mut dev,
        &clock,
        &commands,
        &options(Protocol::Grbl),
        &AtomicBool::new(false),
    );
    assert_eq!(r, Ok(()));
    assert_eq!(dev.lines, 30);
    assert!(dev.status_queries >= 30, "{}", dev.status_queries);
}
