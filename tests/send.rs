//! `trazo send` against simulated plotters on pseudo-terminals.
//!
//! Each test opens a pseudo-terminal (`openpty`), runs a simulated device in a thread on the
//! master side and the real `trazo` binary on the slave side (its path is the `--port`):
//!
//! - an HP-GL plotter with a small buffer (256 bytes) that drains at a fixed rate, answers the
//!   `ESC.B` buffer-space query or sends XOFF/XON, records every byte and flags any overrun;
//! - a GRBL controller with a 128-byte receive buffer that executes one line at a time, answers
//!   `ok` (or `error:2` at a chosen line) and status reports to `?`, and flags any overrun;
//! - either can hang up after a number of bytes (a disconnect) or stay silent.
//!
//! RTS/CTS cannot be exercised on a pseudo-terminal (it has no modem lines): its test only
//! shows that the port is configured and the file delivered.

use std::fs::File;
use std::io::{Read, Write};
use std::os::fd::AsRawFd;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

mod common;

/// A pseudo-terminal: the master for the simulator, the slave kept open so that the line
/// stays up before and after `trazo` uses it.
struct Pty {
    master: File,
    _slave: File,
    path: PathBuf,
}

fn open_pty() -> Pty {
    // Close-on-exec: not inherited by the trazo processes (of this test or others running at
    // the same time): a hang-up must reach trazo when the simulator closes the master.
    let (master, slave) = common::pty::openpty();
    // Raw mode, so that nothing is echoed or translated before trazo configures the port.
    // SAFETY: plain termios calls on the descriptor just opened.
    unsafe {
        let mut t: libc::termios = std::mem::zeroed();
        assert_eq!(libc::tcgetattr(slave.as_raw_fd(), &mut t), 0);
        libc::cfmakeraw(&mut t);
        assert_eq!(libc::tcsetattr(slave.as_raw_fd(), libc::TCSANOW, &t), 0);
    }
    let path =
        std::fs::read_link(format!("/proc/self/fd/{}", slave.as_raw_fd())).expect("pty name");
    Pty {
        master,
        _slave: slave,
        path,
    }
}

/// Waits up to `ms` for bytes on `fd`.
fn readable(fd: &File, ms: i32) -> bool {
    let mut p = libc::pollfd {
        fd: fd.as_raw_fd(),
        events: libc::POLLIN,
        revents: 0,
    };
    // SAFETY: one valid pollfd.
    unsafe { libc::poll(&mut p, 1, ms) > 0 && p.revents & libc::POLLIN != 0 }
}

#[derive(Clone, Copy, PartialEq)]
enum Handshake {
    Enq,
    XonXoff,
    /// Takes everything (a large buffer), for RTS/CTS and none.
    Plain,
}

#[derive(Clone, Copy)]
enum Device {
    Hpgl(Handshake),
    Grbl {
        /// Line (1-based, as received) answered with `error:2`.
        error_at: Option<usize>,
    },
    /// Reads and never answers.
    Silent,
}

/// What the simulator saw.
#[derive(Default, Debug)]
struct Record {
    /// Every byte that would reach the device's buffer (queries and `?` excluded).
    bytes: Vec<u8>,
    overrun: bool,
    max_fill: usize,
    queries: usize,
    xoffs: usize,
    /// Lines GRBL answered `ok`.
    acked: usize,
    /// Bytes recorded when GRBL sent its `error:2`.
    bytes_at_error: Option<usize>,
}

struct Sim {
    record: Arc<Mutex<Record>>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
    /// Received bytes that make the simulator hang up.
    pub path: PathBuf,
    _slave: File,
}

const HPGL_BUFFER: usize = 256;
/// Bytes per millisecond that the HP-GL plotter draws from its buffer; with Xon/Xoff, less than
/// the 1.92 bytes per millisecond of the 19200 baud used, so that the buffer fills.
///
/// On a pseudo-terminal there is no wire: bytes written while the simulator's thread is not
/// scheduled arrive all at once when it is. The Xon/Xoff plotter therefore sends XOFF with a
/// quarter of its buffer full, keeping 192 bytes of headroom: at 0.72 bytes/ms more arriving
/// than drawn, the simulator would have to stall for over 250 ms to see an overrun.
fn drain_per_ms(handshake: Handshake) -> f64 {
    if handshake == Handshake::XonXoff {
        1.2
    } else {
        8.0
    }
}
const GRBL_RX: usize = 128;

impl Sim {
    fn start(device: Device, hang_up_after: Option<usize>) -> Sim {
        let pty = open_pty();
        let record = Arc::new(Mutex::new(Record::default()));
        let stop = Arc::new(AtomicBool::new(false));
        let (r, s) = (record.clone(), stop.clone());
        let master = pty.master;
        let thread = std::thread::spawn(move || run_device(master, device, hang_up_after, &r, &s));
        Sim {
            record,
            stop,
            thread: Some(thread),
            path: pty.path,
            _slave: pty._slave,
        }
    }

    fn finish(mut self) -> Record {
        self.stop.store(true, Ordering::SeqCst);
        if let Some(t) = self.thread.take() {
            t.join().expect("simulator thread");
        }
        std::mem::take(&mut *self.record.lock().unwrap())
    }
}

fn run_device(
    mut master: File,
    device: Device,
    hang_up_after: Option<usize>,
    record: &Mutex<Record>,
    stop: &AtomicBool,
) {
    if let Device::Grbl { .. } = device {
        let _ = master.write_all(b"\r\nGrbl 1.1h ['$' for help]\r\n");
    }
    let mut fill = 0.0f64; // HP-GL buffer
    let mut last = Instant::now();
    let mut escape = Vec::new();
    let mut paused = false;
    let mut rx: Vec<u8> = Vec::new(); // GRBL receive buffer
    let mut lines = 0usize;
    let mut last_byte = Instant::now();
    let mut next_exec = Instant::now();
    let mut total = 0usize;
    let mut buf = [0u8; 512];
    let mut quiet_since = Instant::now();
    loop {
        let mut got = 0;
        if readable(&master, 1) {
            match master.read(&mut buf) {
                Ok(n) => got = n,
                Err(_) => std::thread::sleep(Duration::from_millis(1)),
            }
        }
        if got > 0 {
            quiet_since = Instant::now();
        } else if stop.load(Ordering::SeqCst) && quiet_since.elapsed() > Duration::from_millis(50) {
            // Asked to stop, and everything written has been read.
            return;
        }
        let mut rec = record.lock().unwrap();
        let now = Instant::now();
        if got > 0 {
            last_byte = now;
        }
        match device {
            Device::Silent => rec.bytes.extend_from_slice(&buf[..got]),
            Device::Hpgl(handshake) => {
                fill =
                    (fill - (now - last).as_secs_f64() * 1000.0 * drain_per_ms(handshake)).max(0.0);
                last = now;
                for &b in &buf[..got] {
                    if b == 0x1b || !escape.is_empty() {
                        escape.push(b);
                        if escape == b"\x1b.B" {
                            rec.queries += 1;
                            let space = HPGL_BUFFER - fill.ceil() as usize;
                            let _ = master.write_all(format!("{space}\r").as_bytes());
                            escape.clear();
                        } else if !b"\x1b.B".starts_with(&escape) {
                            panic!("unexpected escape sequence {escape:?}");
                        }
                        continue;
                    }
                    rec.bytes.push(b);
                    fill += 1.0;
                    rec.max_fill = rec.max_fill.max(fill.ceil() as usize);
                    let capacity = if handshake == Handshake::Plain {
                        1 << 20
                    } else {
                        HPGL_BUFFER
                    };
                    if fill.ceil() as usize > capacity {
                        rec.overrun = true;
                    }
                }
                if handshake == Handshake::XonXoff {
                    if !paused && fill >= (HPGL_BUFFER / 4) as f64 {
                        paused = true;
                        rec.xoffs += 1;
                        let _ = master.write_all(&[0x13]);
                    } else if paused && fill <= (HPGL_BUFFER / 8) as f64 {
                        paused = false;
                        let _ = master.write_all(&[0x11]);
                    }
                }
            }
            Device::Grbl { error_at } => {
                for &b in &buf[..got] {
                    if b == b'?' {
                        let _ = master.write_all(b"<Idle|MPos:0.000,0.000,0.000>\r\n");
                        continue;
                    }
                    rec.bytes.push(b);
                    rx.push(b);
                }
                if rx.len() > GRBL_RX {
                    rec.overrun = true;
                }
                rec.max_fill = rec.max_fill.max(rx.len());
                // Execute one line every 2 ms; hold a failing line until the sender has
                // had time to fill the buffer, so that anything it sends later is a fault.
                let stopping = hang_up_after.is_some_and(|m| total + got >= m);
                if let Some(end) = rx.iter().position(|&b| b == b'\n') {
                    let failing = error_at == Some(lines + 1);
                    let ready = now >= next_exec
                        && (!failing || now - last_byte > Duration::from_millis(300));
                    if ready && !stopping {
                        rx.drain(..=end);
                        lines += 1;
                        next_exec = now + Duration::from_millis(2);
                        if failing {
                            rec.bytes_at_error = Some(rec.bytes.len());
                            let _ = master.write_all(b"error:2\r\n");
                        } else {
                            rec.acked += 1;
                            let _ = master.write_all(b"ok\r\n");
                        }
                    }
                }
            }
        }
        total += got;
        drop(rec);
        if hang_up_after.is_some_and(|m| total >= m) {
            // Let the sender read the answers already sent, then hang up.
            std::thread::sleep(Duration::from_millis(500));
            return;
        }
    }
}

fn trazo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("run trazo")
}

fn dir() -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("send");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// An HP-GL file of `n` strokes, one command per line, and its commands.
fn hpgl_file(name: &str, n: usize) -> (PathBuf, Vec<String>) {
    let mut commands = vec!["IN;".to_string(), "SP1;".to_string()];
    for k in 0..n {
        let (x, y) = (k * 37 % 4000, k * 91 % 3000);
        commands.push(format!("PU{x},{y};"));
        commands.push(format!("PD{},{},{},{};", x + 200, y, x + 200, y + 150));
        if k == n / 2 {
            commands.push("SP2;".into());
        }
    }
    commands.push("PU0,0;".into());
    commands.push("SP0;".into());
    let path = dir().join(name);
    std::fs::write(&path, commands.join("\n") + "\n").unwrap();
    (path, commands)
}

/// A G-code file with comments and blank lines; returns the lines sent and their file lines.
fn gcode_file(name: &str, n: usize) -> (PathBuf, Vec<(String, usize)>) {
    let mut text = String::from("; trazo G-code for grbl-servo\n; trazo pen-up: M3 S0\n");
    text += "; trazo pen-down: M3 S90\nG21 G90\nM3 S0\n\n";
    for k in 0..n {
        text += &format!("(stroke {k})\nG0 X{}.5 Y{}\nM3 S90\n", k % 90, k % 70);
        text += &format!("G1 X{} Y{} F2000 ; draw\nM3 S0\n", k % 90 + 10, k % 70 + 5);
    }
    text += "G0 X0 Y0\nM2\n";
    let path = dir().join(name);
    std::fs::write(&path, &text).unwrap();
    let sent = text
        .lines()
        .enumerate()
        .filter_map(|(i, l)| {
            let code = l.split(';').next().unwrap();
            let code = match code.find('(') {
                Some(a) => format!("{}{}", &code[..a], &code[code.find(')').unwrap() + 1..]),
                None => code.to_string(),
            };
            let code = code.trim().to_string();
            (!code.is_empty()).then_some((code, i + 1))
        })
        .collect();
    (path, sent)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The number N in `--from N` of a message.
fn resume_point(err: &str) -> usize {
    let at = err
        .rfind("--from ")
        .unwrap_or_else(|| panic!("no resume point: {err}"));
    err[at + 7..]
        .split(|c: char| !c.is_ascii_digit())
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

fn port(sim: &Sim) -> &str {
    sim.path.to_str().unwrap()
}

#[test]
fn hpgl_with_buffer_query_is_delivered_byte_for_byte_without_overrun() {
    let (file, commands) = hpgl_file("enq.hpgl", 150);
    let sim = Sim::start(Device::Hpgl(Handshake::Enq), None);
    let out = trazo(&[
        "send",
        file.to_str().unwrap(),
        "--port",
        port(&sim),
        "--progress",
    ]);
    let rec = sim.finish();
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(String::from_utf8_lossy(&rec.bytes), commands.concat());
    assert!(!rec.overrun, "overrun, max fill {}", rec.max_fill);
    assert!(rec.bytes.len() > 4 * HPGL_BUFFER && rec.max_fill > HPGL_BUFFER / 2);
    assert!(rec.queries > 4, "{} queries", rec.queries);
    let err = stderr(&out);
    assert!(
        err.contains(&format!("{0}/{0} 100%", commands.len())),
        "{err}"
    );
    assert!(err.contains("left"), "ETA from the motion model: {err}");
}

#[test]
fn hpgl_with_xon_xoff_is_delivered_without_overrun() {
    let (file, commands) = hpgl_file("xon.hpgl", 40);
    let sim = Sim::start(Device::Hpgl(Handshake::XonXoff), None);
    let args = ["send", file.to_str().unwrap(), "--port", port(&sim)];
    let out = trazo(&[&args[..], &["--flow", "xonxoff", "--baud", "19200"]].concat());
    let rec = sim.finish();
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(String::from_utf8_lossy(&rec.bytes), commands.concat());
    assert!(!rec.overrun, "overrun, max fill {}", rec.max_fill);
    assert!(rec.xoffs > 0, "the plotter never had to send XOFF");
}

#[test]
fn hpgl_with_rts_cts_is_configured_and_delivered() {
    // A pseudo-terminal has no RTS/CTS lines: this shows the port accepts the setting and the
    // file goes through, not that the hardware handshake holds the data.
    let (file, commands) = hpgl_file("rts.plt", 20);
    let sim = Sim::start(Device::Hpgl(Handshake::Plain), None);
    let args = ["send", file.to_str().unwrap(), "--port", port(&sim)];
    let out = trazo(&[&args[..], &["--flow", "rtscts"]].concat());
    let rec = sim.finish();
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(String::from_utf8_lossy(&rec.bytes), commands.concat());
}

#[test]
fn grbl_character_counting_delivers_every_line_without_overrun() {
    let (file, sent) = gcode_file("ok.gcode", 40);
    let sim = Sim::start(Device::Grbl { error_at: None }, None);
    let out = trazo(&["send", file.to_str().unwrap(), "--port", port(&sim)]);
    let rec = sim.finish();
    assert!(out.status.success(), "{}", stderr(&out));
    let expected: String = sent.iter().map(|(l, _)| format!("{l}\n")).collect();
    assert_eq!(String::from_utf8_lossy(&rec.bytes), expected);
    assert!(!rec.overrun, "GRBL buffer overrun: {}", rec.max_fill);
    assert!(
        rec.max_fill > GRBL_RX / 2,
        "the buffer was used: {}",
        rec.max_fill
    );
    assert_eq!(rec.acked, sent.len());
}

#[test]
fn grbl_error_is_reported_with_its_line_and_nothing_is_sent_after_it() {
    let (file, sent) = gcode_file("err.gcode", 40);
    let k = 30;
    let sim = Sim::start(Device::Grbl { error_at: Some(k) }, None);
    let out = trazo(&["send", file.to_str().unwrap(), "--port", port(&sim)]);
    let rec = sim.finish();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let (text, line) = &sent[k - 1];
    assert!(err.contains("error:2 (bad number format"), "{err}");
    assert!(
        err.contains(&format!("command {k} (line {line}) '{text}'")),
        "{err}"
    );
    assert_eq!(resume_point(&err), k, "{err}");
    assert_eq!(
        rec.bytes_at_error,
        Some(rec.bytes.len()),
        "bytes sent after error:2"
    );
    let expected: String = sent.iter().map(|(l, _)| format!("{l}\n")).collect();
    assert!(expected.starts_with(&*String::from_utf8_lossy(&rec.bytes)));
}

#[test]
fn grbl_disconnect_is_reported_and_from_sends_exactly_the_rest() {
    let (file, sent) = gcode_file("cut.gcode", 40);
    let sim = Sim::start(Device::Grbl { error_at: None }, Some(1500));
    let out = trazo(&["send", file.to_str().unwrap(), "--port", port(&sim)]);
    let rec = sim.finish();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("disconnected"), "{err}");
    let n = resume_point(&err);
    assert_eq!(
        n,
        rec.acked + 1,
        "resume at the first line not acknowledged: {err}"
    );

    let sim = Sim::start(Device::Grbl { error_at: None }, None);
    let out = trazo(&[
        "send",
        file.to_str().unwrap(),
        "--port",
        port(&sim),
        "--from",
        &n.to_string(),
    ]);
    let rec = sim.finish();
    assert!(out.status.success(), "{}", stderr(&out));
    // The documented preamble: units and absolute mode, pen up, travel to where command N-1
    // left the pen, the motion mode and feed; then exactly the rest.
    let mut expected = String::from("G21 G90\nM3 S0\n");
    let before = &sent[..n - 1];
    let last_move = before.iter().rev().find(|(l, _)| l.contains('X')).unwrap();
    let target = last_move
        .0
        .split_whitespace()
        .filter(|w| w.starts_with(['X', 'Y']));
    expected += &format!("G0 {}\n", target.collect::<Vec<_>>().join(" "));
    let mode = before
        .iter()
        .rev()
        .find(|(l, _)| l.starts_with('G'))
        .unwrap();
    expected += if mode.0.starts_with("G1") {
        "G1 F2000\n"
    } else {
        "F2000\n"
    };
    for (l, _) in &sent[n - 1..] {
        expected += &format!("{l}\n");
    }
    assert_eq!(String::from_utf8_lossy(&rec.bytes), expected);
}

#[test]
fn hpgl_disconnect_then_resume_sends_the_rest_after_the_state() {
    let (file, commands) = hpgl_file("cut.hpgl", 150);
    let sim = Sim::start(Device::Hpgl(Handshake::Enq), Some(2000));
    let out = trazo(&["send", file.to_str().unwrap(), "--port", port(&sim)]);
    let rec = sim.finish();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("disconnected"), "{err}");
    let n = resume_point(&err);
    let before = commands[..n - 1].concat();
    assert!(n > 2 && rec.bytes.starts_with(before.as_bytes()), "{err}");

    let sim = Sim::start(Device::Hpgl(Handshake::Enq), None);
    let out = trazo(&[
        "send",
        file.to_str().unwrap(),
        "--port",
        port(&sim),
        "--from",
        &n.to_string(),
    ]);
    let rec = sim.finish();
    assert!(out.status.success(), "{}", stderr(&out));
    // Pen up, the last pen selected, an absolute pen-up move to where the pen was; then the rest.
    let pen = if commands[..n - 1].iter().any(|c| c == "SP2;") {
        2
    } else {
        1
    };
    let at = commands[..n - 1]
        .iter()
        .rev()
        .find(|c| c.starts_with("PU") || c.starts_with("PD"))
        .unwrap();
    let xy: Vec<&str> = at[2..at.len() - 1].split(',').collect();
    let (x, y) = (xy[xy.len() - 2], xy[xy.len() - 1]);
    let expected = format!("PU;SP{pen};PA;PU{x},{y};{}", commands[n - 1..].concat());
    assert_eq!(String::from_utf8_lossy(&rec.bytes), expected);
}

#[test]
fn sigint_lifts_the_pen_and_says_where_to_resume() {
    let (file, commands) = hpgl_file("int.hpgl", 400);
    let sim = Sim::start(Device::Hpgl(Handshake::Enq), None);
    let child = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(["send", file.to_str().unwrap(), "--port", port(&sim)])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while sim.record.lock().unwrap().bytes.len() < 1500 && start.elapsed() < Duration::from_secs(10)
    {
        std::thread::sleep(Duration::from_millis(5));
    }
    // SAFETY: signalling our own child.
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) };
    let out = child.wait_with_output().unwrap();
    let rec = sim.finish();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(130), "{err}");
    let n = resume_point(&err);
    assert!(err.contains(&format!("stopped at command {n}")), "{err}");
    assert!(n < commands.len(), "stopped mid-stream: {err}");
    let expected = commands[..n - 1].concat() + "PU;";
    assert_eq!(String::from_utf8_lossy(&rec.bytes), expected);
}

#[test]
fn sigint_on_grbl_waits_for_the_buffer_and_lifts_the_pen() {
    let (file, sent) = gcode_file("int.gcode", 400);
    let sim = Sim::start(Device::Grbl { error_at: None }, None);
    let child = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(["send", file.to_str().unwrap(), "--port", port(&sim)])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while sim.record.lock().unwrap().bytes.len() < 1000 && start.elapsed() < Duration::from_secs(10)
    {
        std::thread::sleep(Duration::from_millis(5));
    }
    // SAFETY: signalling our own child.
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) };
    let out = child.wait_with_output().unwrap();
    let rec = sim.finish();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(130), "{err}");
    let n = resume_point(&err);
    let mut expected: String = sent[..n - 1]
        .iter()
        .map(|(l, _)| format!("{l}\n"))
        .collect();
    expected += "M3 S0\n";
    assert_eq!(String::from_utf8_lossy(&rec.bytes), expected);
    assert_eq!(rec.acked, n, "every line and the pen-up acknowledged");
}

#[test]
fn bad_ports_and_silent_devices_give_clear_errors() {
    let (file, _) = hpgl_file("small.hpgl", 3);
    let f = file.to_str().unwrap();
    let out = trazo(&["send", f, "--port", "/dev/does-not-exist"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("/dev/does-not-exist: no such serial port"),
        "{}",
        stderr(&out)
    );
    let out = trazo(&["send", f, "--port", f]);
    assert!(
        stderr(&out).contains("not a serial port"),
        "{}",
        stderr(&out)
    );
    let out = trazo(&["send", f, "--port", "/dev/null"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("/dev/null: not a serial port"),
        "{}",
        stderr(&out)
    );

    let sim = Sim::start(Device::Silent, None);
    let p = port(&sim).to_string();
    let t0 = Instant::now();
    let out = trazo(&["send", f, "--port", &p, "--timeout", "0.3"]);
    sim.finish();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let awaited = "no answer within 0.3 s: waited for an answer to the buffer-space query ESC.B";
    assert!(err.contains(&format!("{p}: {awaited}")), "{err}");
    assert!(t0.elapsed() < Duration::from_secs(3));

    let (g, sent) = gcode_file("silent.gcode", 2);
    let sim = Sim::start(Device::Silent, None);
    let out = trazo(&[
        "send",
        g.to_str().unwrap(),
        "--port",
        port(&sim),
        "--timeout",
        "0.3",
    ]);
    sim.finish();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains(&format!(
            "waited for 'ok' to command 1 (line {}) '{}'",
            sent[0].1, sent[0].0
        )),
        "{err}"
    );
}

#[test]
fn a_bad_file_is_refused_before_anything_is_sent() {
    let sim = Sim::start(Device::Hpgl(Handshake::Enq), None);
    let bad = dir().join("bad.hpgl");
    std::fs::write(&bad, "IN;SP1;\nPU0,0;\nPD10,nan;\n").unwrap();
    let out = trazo(&["send", bad.to_str().unwrap(), "--port", port(&sim)]);
    let g = dir().join("bad.gcode");
    std::fs::write(&g, "G21\nG1 X1 ?\n").unwrap();
    let out2 = trazo(&["send", g.to_str().unwrap(), "--port", port(&sim)]);
    let rec = sim.finish();
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("bad.hpgl:3: PD:"), "{}", stderr(&out));
    assert!(stderr(&out2).contains("bad.gcode:2:"), "{}", stderr(&out2));
    assert!(rec.bytes.is_empty() && rec.queries == 0, "nothing sent");
}

#[test]
fn sigint_without_a_pen_up_in_the_file_uses_the_device_profile() {
    // No trazo header and no Z moves: the pen-up comes from --device (grbl-z: G0 Z5).
    let text: String = (0..400)
        .map(|k| format!("G0 X{} Y1\nG1 X{} Y2 F900\n", k % 50, k % 50 + 3))
        .collect();
    let file = dir().join("plain.nc");
    std::fs::write(&file, &text).unwrap();
    let sim = Sim::start(Device::Grbl { error_at: None }, None);
    let child = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(["send", file.to_str().unwrap(), "--port", port(&sim)])
        .args(["--device", "grbl-z"])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while sim.record.lock().unwrap().bytes.len() < 600 && start.elapsed() < Duration::from_secs(10)
    {
        std::thread::sleep(Duration::from_millis(5));
    }
    // SAFETY: signalling our own child.
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) };
    let out = child.wait_with_output().unwrap();
    let rec = sim.finish();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(130), "{err}");
    let n = resume_point(&err);
    let lines: Vec<&str> = text.lines().collect();
    let expected = lines[..n - 1].join("\n") + "\nG0 Z5\n";
    assert_eq!(String::from_utf8_lossy(&rec.bytes), expected);
}
