//! The interactive `gnuplot> ` prompt of `trazo gnuplot` on a pseudo-terminal, typed at as a
//! user types: a line, a continued line, an error that does not end the session, Ctrl-C that
//! drops a half-typed command, the history (Up arrow, `~/.trazo_history` across sessions) and
//! Ctrl-D that ends it. (A pipe gives the whole stream: tests/gnuplot.rs.)

use std::fs::File;
use std::io::{Read, Write};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

mod common;

/// `trazo gnuplot` on the slave side of a new pseudo-terminal (a terminal as a user has one:
/// cooked mode, echo), its home `home`; what it writes is gathered from the master.
struct Prompt {
    child: Child,
    master: File,
    output: Arc<Mutex<Vec<u8>>>,
    /// How much of the output the steps have read.
    seen: usize,
}

impl Prompt {
    fn start(home: &Path) -> Prompt {
        let (master, slave) = common::pty::openpty();
        let io = |f: &File| Stdio::from(f.try_clone().expect("dup the pty"));
        let child = Command::new(env!("CARGO_BIN_EXE_trazo"))
            .arg("gnuplot")
            .env("HOME", home)
            .env("TERM", "xterm")
            .current_dir(home)
            .stdin(io(&slave))
            .stdout(io(&slave))
            .stderr(io(&slave))
            .spawn()
            .expect("run trazo gnuplot");
        drop(slave);
        let output = Arc::new(Mutex::new(Vec::new()));
        let (mut reader, sink) = (master.try_clone().unwrap(), Arc::clone(&output));
        std::thread::spawn(move || {
            let mut buf = [0u8; 4096];
            // Ends with an error (EIO) once the child has closed the terminal.
            while let Ok(n) = reader.read(&mut buf) {
                if n == 0 {
                    break;
                }
                sink.lock().unwrap().extend_from_slice(&buf[..n]);
            }
        });
        Prompt {
            child,
            master,
            output,
            seen: 0,
        }
    }

    /// The output after what was seen, without terminal control sequences and `\r`.
    fn text(&self) -> String {
        plain(&self.output.lock().unwrap()[self.seen..])
    }

    /// Waits until `want` follows what was seen, then counts it as seen.
    fn expect(&mut self, want: &str) {
        let start = Instant::now();
        loop {
            let raw = self.output.lock().unwrap()[self.seen..].to_vec();
            if let Some(end) = find_plain(&raw, want) {
                self.seen += end;
                return;
            }
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "waited for {want:?}; the prompt wrote {:?}",
                plain(&raw)
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Types `keys` at the terminal.
    fn type_keys(&mut self, keys: &str) {
        self.master.write_all(keys.as_bytes()).unwrap();
        self.master.flush().unwrap();
    }

    /// Waits for the process to end; its exit code.
    fn finish(mut self) -> Option<i32> {
        let start = Instant::now();
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                return status.code();
            }
            if start.elapsed() > Duration::from_secs(20) {
                self.child.kill().ok();
                panic!("the session did not end; it wrote {:?}", self.text());
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

/// `bytes` as text without ANSI control sequences (`ESC [ … letter`) and carriage returns.
fn plain(bytes: &[u8]) -> String {
    let text = String::from_utf8_lossy(bytes);
    let mut out = String::new();
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\x1b' => {
                if chars.peek() == Some(&'[') {
                    chars.next();
                    for c in chars.by_ref() {
                        if c.is_ascii_alphabetic() || c == '~' {
                            break;
                        }
                    }
                }
            }
            '\r' => {}
            c => out.push(c),
        }
    }
    out
}

/// The byte length of the shortest prefix of `raw` whose plain text contains `want`.
fn find_plain(raw: &[u8], want: &str) -> Option<usize> {
    if !plain(raw).contains(want) {
        return None;
    }
    (1..=raw.len()).find(|&n| plain(&raw[..n]).contains(want))
}

#[test]
fn a_session_at_the_prompt() {
    let home = common::scratch("gnuplot-prompt");
    let mut p = Prompt::start(&home);
    p.expect("gnuplot> ");
    p.type_keys("a = 2\r");
    p.expect("gnuplot> ");
    // A continued line: a `> ` prompt, then the whole command runs.
    p.type_keys("print a*\\\r");
    p.expect("> ");
    p.type_keys("3\r");
    p.expect("3\n6\n");
    p.expect("gnuplot> ");
    // An error is shown with its caret, and the session goes on.
    p.type_keys("print nosuch(1)\r");
    p.expect("unknown function `nosuch`\n  print nosuch(1)\n        ^\n");
    p.expect("gnuplot> ");
    // A block spans lines.
    p.type_keys("if (a == 2) {\r");
    p.expect("> ");
    p.type_keys("print 'big'\r");
    p.expect("> ");
    p.type_keys("}\r");
    p.expect("}\nbig\n");
    p.expect("gnuplot> ");
    // Line editing: Ctrl-A and Ctrl-E move in the line, Backspace deletes.
    p.type_keys("rint 40\x01p\x05\x7f1\r");
    p.expect("\n41\n");
    p.expect("gnuplot> ");
    // Ctrl-C drops what is typed; nothing runs.
    p.type_keys("print 5\x03");
    p.expect("gnuplot> ");
    p.type_keys("print 7\r");
    p.expect("print 7\n7\n");
    p.expect("gnuplot> ");
    // Up arrow: the last line again.
    p.type_keys("\x1b[A\r");
    p.expect("print 7\n7\n");
    p.expect("gnuplot> ");
    // Lines typed ahead (or pasted without bracketed paste) each run in turn.
    p.type_keys("print 11\rprint 12\r");
    p.expect("\n11\n");
    p.expect("\n12\n");
    p.expect("gnuplot> ");
    // Ctrl-D on an empty line ends the session.
    p.type_keys("\x04");
    let all = plain(&p.output.lock().unwrap());
    assert_eq!(p.finish(), Some(0), "{all}");
    assert!(
        !all.lines().any(|l| l == "5"),
        "Ctrl-C ran nothing: {all:?}"
    );

    let history = std::fs::read_to_string(home.join(".trazo_history")).expect("history file");
    for line in ["a = 2", "print nosuch(1)", "print 7", "print 41"] {
        assert!(
            history.lines().any(|l| l == line),
            "{line:?} in {history:?}"
        );
    }
    assert!(!history.contains("print 5"), "a dropped line is not kept");

    // The next session starts with that history: Up arrow gives the last command.
    let mut p = Prompt::start(&home);
    p.expect("gnuplot> ");
    p.type_keys("\x1b[A\r");
    p.expect("print 12\n12\n");
    p.expect("gnuplot> ");
    p.type_keys("exit\r");
    assert_eq!(p.finish(), Some(0));
}
