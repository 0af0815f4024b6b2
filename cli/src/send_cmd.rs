//! `trazo send FILE --port PATH`: streams HP-GL or G-code to a plotter on a serial port.
//!
//! The file is read, split and validated before the port is opened (see [`trazo::send`]).
//! SIGINT and SIGTERM set a flag instead of ending the program, so that the stream stops
//! cleanly with the pen up (a second signal ends it at once). Progress goes to standard error
//! when it is a terminal, or with `--progress`: commands done, percent, and the time left from
//! the motion model of `trazo stats`. Exit status: 0 when everything was sent, 130 after Ctrl-C,
//! 1 for any error.

use clap::{Args, ValueEnum};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};
use trazo::send::{self, Flow, Protocol, SendError, SendOptions};
use trazo::stats::StatsOptions;
use trazo::{Error, Result};

/// Arguments of `trazo send`.
#[derive(Args, Debug)]
pub struct SendArgs {
    /// The HP-GL (.hpgl, .plt) or G-code (.gcode, .nc) file to plot.
    pub file: PathBuf,
    /// The plotter's serial port (/dev/ttyUSB0, /dev/ttyACM0, a pseudo-terminal…).
    #[arg(long)]
    pub port: PathBuf,
    /// Line speed, bits per second.
    #[arg(long, default_value_t = 9600)]
    pub baud: u32,
    /// HP-GL handshake: the ESC.B buffer query (default), Xon/Xoff, RTS/CTS or none.
    #[arg(long, value_enum)]
    pub flow: Option<FlowArg>,
    /// HP-GL or GRBL G-code; auto decides by the extension, then the content.
    #[arg(long, value_enum, default_value_t = ProtocolArg::Auto)]
    pub protocol: ProtocolArg,
    /// Resume at command N (1-based, as `stopped at command N` says).
    #[arg(long, default_value_t = 1)]
    pub from: usize,
    /// Longest wait for an answer from the device, seconds.
    #[arg(long, default_value_t = 5.0)]
    pub timeout: f64,
    /// Show progress even when standard error is not a terminal.
    #[arg(long)]
    pub progress: bool,
    /// The device profile: for HP-GL its unit (for the time estimate), for G-code the pen-up
    /// command used after Ctrl-C when the file does not say it (default grbl-servo).
    #[arg(long)]
    pub device: Option<String>,
}

/// `--flow` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FlowArg {
    /// No handshake.
    None,
    /// XOFF/XON bytes from the plotter.
    Xonxoff,
    /// Hardware RTS/CTS lines.
    Rtscts,
    /// HP buffer-space query ESC.B.
    Enq,
}

/// `--protocol` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ProtocolArg {
    /// By extension, then content.
    Auto,
    /// HP-GL.
    Hpgl,
    /// G-code for GRBL.
    Grbl,
}

/// Longest `--timeout`, s.
const MAX_TIMEOUT_S: f64 = 3600.0;
/// How long to wait for GRBL's banner at most.
const BANNER_WAIT: Duration = Duration::from_secs(2);
/// The port's own read timeout: how often the sender looks at the cancel flag and its clock.
const POLL: Duration = Duration::from_millis(20);

static CANCEL: AtomicBool = AtomicBool::new(false);

extern "C" fn on_cancel(signal: libc::c_int) {
    if CANCEL.swap(true, Ordering::SeqCst) {
        // A second signal: end now.
        // SAFETY: `_exit` is async-signal-safe.
        unsafe { libc::_exit(128 + signal) }
    }
}

fn install_cancel_handler() {
    let handler = on_cancel as extern "C" fn(libc::c_int) as libc::sighandler_t;
    // SAFETY: the handler only swaps an atomic and may call `_exit`, both async-signal-safe.
    unsafe {
        libc::signal(libc::SIGINT, handler);
        libc::signal(libc::SIGTERM, handler);
    }
}

/// Runs the command.
pub fn run(args: SendArgs) -> Result<()> {
    if !(args.timeout.is_finite() && args.timeout > 0.0 && args.timeout <= MAX_TIMEOUT_S) {
        return Err(Error::invalid(
            "timeout",
            format!(
                "--timeout {}: expected 0 to {MAX_TIMEOUT_S} s",
                args.timeout
            ),
        ));
    }
    if args.baud == 0 {
        return Err(Error::invalid("baud", "--baud 0: expected a line speed"));
    }
    let text = trazo::input_text::read_text(&args.file, trazo::input_text::SIDE_FILE_LIMIT)?;
    let protocol = match args.protocol {
        ProtocolArg::Auto => send::detect_protocol(&args.file, &text)?,
        ProtocolArg::Hpgl => Protocol::Hpgl,
        ProtocolArg::Grbl => Protocol::Grbl,
    };
    let flow = match (protocol, args.flow) {
        (Protocol::Hpgl, f) => f.unwrap_or(FlowArg::Enq),
        (Protocol::Grbl, None) => FlowArg::None,
        (Protocol::Grbl, Some(_)) => {
            return Err(Error::invalid(
                "flow",
                "--flow is for HP-GL: GRBL is streamed by character counting",
            ))
        }
    };
    let commands = send::split(&text, &args.file, protocol)?;
    if commands.is_empty() {
        return Err(Error::invalid(
            "plot file",
            format!("{}: no commands to send", args.file.display()),
        ));
    }
    let pen_up = match protocol {
        Protocol::Hpgl => send::HPGL_PEN_UP.to_string(),
        Protocol::Grbl => gcode_pen_up(&text, args.device.as_deref())?,
    };
    let resume = send::preamble(protocol, &commands, args.from, &pen_up)?;
    for note in &resume.notes {
        eprintln!("trazo: note: --from {}: {note}", args.from);
    }
    let hpgl_unit_mm = match (protocol, args.device.as_deref()) {
        (Protocol::Hpgl, Some(d)) => Some(trazo::device::resolve(d)?.unit_mm),
        _ => None,
    };
    let timeline = timeline(&text, &args.file, protocol, hpgl_unit_mm);
    let port_name = args.port.display().to_string();
    let mut port = open_port(&args.port, args.baud, flow)?;
    install_cancel_handler();
    let options = SendOptions::new(protocol, port_name.clone())
        .with_flow(match flow {
            FlowArg::None => Flow::None,
            FlowArg::Xonxoff => Flow::XonXoff,
            FlowArg::Rtscts => Flow::RtsCts,
            FlowArg::Enq => Flow::Enq,
        })
        .with_baud(args.baud)
        .with_timeout(Duration::from_secs_f64(args.timeout))
        .with_resume(args.from, resume.commands)
        .with_pen_up(pen_up)
        .with_banner_wait(BANNER_WAIT.min(Duration::from_secs_f64(args.timeout)));
    let show = args.progress || std::io::stderr().is_terminal();
    let mut bar = ProgressBar::new(show, &commands, timeline);
    let clock = send::SystemClock::new();
    let result = send::send(
        &mut port,
        &clock,
        &commands,
        &options,
        &CANCEL,
        &mut |done, total| bar.update(done, total),
    );
    bar.finish();
    drop(port);
    match result {
        Ok(()) => {
            eprintln!(
                "trazo: sent {} commands to {port_name}",
                commands.len() + 1 - args.from
            );
            Ok(())
        }
        Err(e @ SendError::Interrupted { .. }) => {
            eprintln!("trazo: {e}");
            std::process::exit(130)
        }
        Err(e) => {
            eprintln!("trazo: send: {e}");
            std::process::exit(1)
        }
    }
}

/// The G-code pen-up command: the file's own (trazo's header `; trazo pen-up:`, or a `G0 Z` at
/// the highest Z the file uses), else the device profile's.
fn gcode_pen_up(text: &str, device: Option<&str>) -> Result<String> {
    if let Some(cmd) = send::gcode_pen_up(text) {
        return Ok(cmd);
    }
    let profile = trazo::device::gcode::resolve(device.unwrap_or("grbl-servo"))?;
    Ok(profile.pen_up_command())
}

/// The motion model's time line for the ETA, or `None` when the file cannot be estimated (the
/// stats reader refuses HP-GL labels, for one).
fn timeline(
    text: &str,
    file: &Path,
    protocol: Protocol,
    hpgl_unit_mm: Option<f64>,
) -> Option<Vec<(usize, f64)>> {
    let mut options = StatsOptions::default();
    if let Some(unit) = hpgl_unit_mm {
        options.hpgl_unit_mm = unit;
    }
    trazo::stats::plot_timeline(text, file, protocol == Protocol::Hpgl, &options).ok()
}

/// Opens `path` as a serial port, with a clear error for a missing or non-serial path.
fn open_port(path: &Path, baud: u32, flow: FlowArg) -> Result<SerialLink> {
    let name = path.display();
    let meta = std::fs::metadata(path).map_err(|e| {
        Error::invalid(
            "port",
            if e.kind() == std::io::ErrorKind::NotFound {
                format!("{name}: no such serial port")
            } else {
                format!("{name}: {e}")
            },
        )
    })?;
    use std::os::unix::fs::FileTypeExt;
    if !meta.file_type().is_char_device() {
        return Err(Error::invalid(
            "port",
            format!("{name}: not a serial port (not a character device)"),
        ));
    }
    let flow_control = match flow {
        FlowArg::Rtscts => serialport::FlowControl::Hardware,
        _ => serialport::FlowControl::None,
    };
    serialport::new(path.to_string_lossy(), baud)
        .timeout(POLL)
        .flow_control(flow_control)
        .open()
        .map(SerialLink)
        .map_err(|e| {
            let why = match e.kind() {
                serialport::ErrorKind::Io(std::io::ErrorKind::Other)
                | serialport::ErrorKind::Unknown => format!("not a serial port ({e})"),
                _ => e.to_string(),
            };
            Error::invalid("port", format!("{name}: {why}"))
        })
}

/// A serial port for [`send::send`]: reads, writes, and `FIONREAD` for a check that does not wait.
struct SerialLink(Box<dyn serialport::SerialPort>);

impl std::io::Read for SerialLink {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        self.0.read(buf)
    }
}

impl std::io::Write for SerialLink {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.0.flush()
    }
}

impl send::Port for SerialLink {
    fn input_waiting(&mut self) -> std::io::Result<bool> {
        Ok(self.0.bytes_to_read()? > 0)
    }
}

/// `send [#####.....] 120/480 25% 0:03:10 left` on standard error.
struct ProgressBar {
    show: bool,
    ends: Vec<usize>,
    timeline: Option<Vec<(usize, f64)>>,
    last: Option<Instant>,
    drawn: bool,
}

impl ProgressBar {
    fn new(show: bool, commands: &[send::Command], timeline: Option<Vec<(usize, f64)>>) -> Self {
        Self {
            show,
            ends: commands.iter().map(|c| c.end).collect(),
            timeline,
            last: None,
            drawn: false,
        }
    }

    /// Model time of everything up to byte `offset`.
    fn time_at(timeline: &[(usize, f64)], offset: usize) -> f64 {
        let k = timeline.partition_point(|(o, _)| *o < offset);
        timeline.get(k).or(timeline.last()).map_or(0.0, |(_, t)| *t)
    }

    fn update(&mut self, done: usize, total: usize) {
        if !self.show {
            return;
        }
        let now = Instant::now();
        if done < total
            && self
                .last
                .is_some_and(|t| now - t < Duration::from_millis(100))
        {
            return;
        }
        self.last = Some(now);
        let percent = done * 100 / total.max(1);
        let filled = percent / 4;
        let left = self.timeline.as_deref().map(|tl| {
            let total_time = tl.last().map_or(0.0, |(_, t)| *t);
            let at = if done == 0 {
                0.0
            } else {
                Self::time_at(tl, self.ends[done - 1])
            };
            let s = (total_time - at).max(0.0).round() as u64;
            format!(" {}:{:02}:{:02} left", s / 3600, s / 60 % 60, s % 60)
        });
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\rsend [{}{}] {done}/{total} {percent:3}%{}",
            "#".repeat(filled),
            ".".repeat(25 - filled),
            left.unwrap_or_default()
        );
        let _ = err.flush();
        self.drawn = true;
    }

    fn finish(&mut self) {
        if self.drawn {
            eprintln!();
        }
    }
}
