//! A plot file split into the commands that [`super`] streams, validated before anything is sent.
//!
//! - **HP-GL**: one command is a two-letter mnemonic with its parameters and its `;` terminator
//!   (a command ended by the next mnemonic instead of `;` is kept as written). `LB` labels run to
//!   the label terminator (ETX, `0x03`, or the one a `DT` command set) and keep a `;` that follows
//!   it. The whitespace and newlines between commands are not sent. Parameters of the numeric
//!   commands must be finite numbers, and `PU PD PA PR` take coordinate pairs; other commands
//!   take printable text. Control bytes outside labels, and escape sequences (`ESC .`, device
//!   control: the sender does its own handshake), are refused.
//! - **G-code**: one command per line, comments (`;` and `( … )`) and surrounding blanks
//!   removed; blank lines, comment-only lines and `%` tape delimiters are not sent. A command
//!   is G-code words (a letter and a finite number each) or a GRBL `$` system command; the
//!   real-time characters `? ! ~` and control bytes are refused (GRBL would act on them at
//!   once, out of turn), and so is a line that cannot fit GRBL's 128-byte receive buffer.
//!
//! Each command keeps the line of the file where it starts, and the byte offset where it ends
//! (used to look up the motion model's time, see [`crate::stats`]).

use crate::error::{Error, Location, Result};
use std::path::Path;

/// The two kinds of plot file that can be sent.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Protocol {
    /// HP-GL to a pen plotter (buffer handshake).
    Hpgl,
    /// G-code to a GRBL controller (character counting, `ok` per line).
    Grbl,
}

/// One command as it goes on the wire.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Command {
    /// The bytes sent (for G-code without the `\n` that the sender adds).
    pub text: String,
    /// Line of the file where the command starts (1-based).
    pub line: usize,
    /// Byte offset in the file just after the command.
    pub end: usize,
}

/// Largest G-code line GRBL's 128-byte receive buffer can hold, with its `\n`.
pub const GRBL_LINE_LIMIT: usize = 127;

/// The protocol of `path`: `.hpgl`/`.plt`/`.hpg` are HP-GL, `.gcode`/`.nc`/`.ngc`/`.gc` are
/// G-code; otherwise the content decides (a first command that is a two-letter mnemonic
/// followed by `;` or digits is HP-GL; G-code words are G-code).
///
/// # Errors
/// [`Error::Invalid`] naming the file when neither fits.
pub fn detect_protocol(path: &Path, text: &str) -> Result<Protocol> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("hpgl" | "plt" | "hpg") => return Ok(Protocol::Hpgl),
        Some("gcode" | "nc" | "ngc" | "gc") => return Ok(Protocol::Grbl),
        _ => {}
    }
    let first = text
        .lines()
        .map(|l| crate::readback::gcode::strip_comments(l).trim().to_string())
        .find(|l| !l.is_empty())
        .unwrap_or_default();
    let b = first.as_bytes();
    if b.len() >= 2 && b[0].is_ascii_alphabetic() && b[1].is_ascii_alphabetic() {
        return Ok(Protocol::Hpgl);
    }
    if b.first()
        .is_some_and(|c| c.is_ascii_alphabetic() || *c == b'$')
    {
        return Ok(Protocol::Grbl);
    }
    Err(Error::invalid(
        "plot file",
        format!(
            "{}: neither HP-GL nor G-code (expected a .hpgl/.plt or .gcode/.nc file); use --protocol",
            path.display()
        ),
    ))
}

/// The commands of `text` for `protocol`; `source` names the file in errors.
///
/// # Errors
/// [`Error::Parse`] with the file and line of the first command that cannot be sent.
pub fn split(text: &str, source: &Path, protocol: Protocol) -> Result<Vec<Command>> {
    match protocol {
        Protocol::Hpgl => split_hpgl(text, source),
        Protocol::Grbl => split_gcode(text, source),
    }
}

/// Mnemonics whose parameters are numbers (all others take printable text up to `;`).
const NUMERIC: &[&[u8; 2]] = &[
    b"IN", b"DF", b"PU", b"PD", b"PA", b"PR", b"SP", b"VS", b"LT", b"IP", b"SC", b"IW", b"RO",
    b"PS", b"CI", b"AA", b"AR", b"EA", b"ER", b"RA", b"RR", b"EW", b"WG", b"FT", b"PT", b"SI",
    b"SR", b"DI", b"DR", b"CP", b"TL", b"XT", b"YT", b"FS", b"VA", b"VN", b"PW", b"CT",
];

/// The other HP-GL, HP-GL/2 and RTL mnemonics (their parameters are passed on as written).
const OTHER: &[&[u8; 2]] = &[
    b"LB", b"DT", b"WD", b"SM", b"BL", b"PB", b"CS", b"CA", b"SS", b"SA", b"DL", b"UC", b"ES",
    b"LO", b"DV", b"DS", b"OI", b"OS", b"OE", b"OP", b"OC", b"OA", b"OF", b"OH", b"OW", b"OD",
    b"OG", b"OK", b"OL", b"DC", b"DP", b"IM", b"SG", b"PG", b"NR", b"AF", b"AH", b"EP", b"FP",
    b"PM", b"CV", b"BP", b"PE", b"MC", b"MG", b"CR", b"NP", b"PC", b"LA", b"SV", b"TR", b"QL",
    b"RF", b"UL", b"WU", b"CO", b"BR", b"BZ", b"BJ", b"CF", b"CM", b"CC", b"GC", b"KY", b"AP",
    b"AS", b"RP", b"AC", b"AT", b"RT", b"PL", b"EC", b"FR", b"MT", b"RS", b"ST", b"VR",
];

/// Mnemonics that take coordinate pairs.
const PAIRS: &[&[u8; 2]] = &[b"PU", b"PD", b"PA", b"PR"];

fn split_hpgl(text: &str, source: &Path) -> Result<Vec<Command>> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let mut line = 1;
    let mut label_end = 0x03u8;
    let at = |line| Location::new(source, line);
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'\n' {
            line += 1;
        }
        if c.is_ascii_whitespace() || c == b';' {
            i += 1;
            continue;
        }
        if c == 0x1b {
            return Err(Error::parse(
                at(line),
                "escape sequence (ESC, 0x1b) in the file: device control is the sender's job \
                 (--flow); remove it",
            ));
        }
        if !c.is_ascii_alphabetic() || i + 1 >= bytes.len() || !bytes[i + 1].is_ascii_alphabetic() {
            let found = if c.is_ascii_graphic() {
                format!("'{}'", char::from(c))
            } else {
                format!("byte 0x{c:02x}")
            };
            return Err(Error::parse(
                at(line),
                format!(
                    "unexpected {found} at offset {i}; expected an HP-GL command (two letters)"
                ),
            ));
        }
        let start = i;
        let start_line = line;
        let mnemonic = [c.to_ascii_uppercase(), bytes[i + 1].to_ascii_uppercase()];
        i += 2;
        let name = String::from_utf8_lossy(&mnemonic).into_owned();
        if &mnemonic == b"LB" {
            let Some(len) = bytes[i..].iter().position(|&b| b == label_end) else {
                return Err(Error::parse(
                    at(start_line),
                    format!("LB label without its terminator 0x{label_end:02x}"),
                ));
            };
            line += bytes[i..i + len].iter().filter(|&&b| b == b'\n').count();
            i += len + 1;
            if bytes.get(i) == Some(&b';') {
                i += 1;
            }
        } else if &mnemonic == b"DT" {
            // DT t[,mode]; sets the label terminator t; DT; restores ETX.
            match bytes.get(i) {
                None | Some(b';') => label_end = 0x03,
                Some(&t) if t == b'\n' || t == b'\r' => label_end = 0x03,
                Some(&t) => {
                    label_end = t;
                    i += 1;
                }
            }
            while i < bytes.len() && bytes[i] != b';' {
                if !bytes[i].is_ascii_digit() && bytes[i] != b',' {
                    return Err(Error::parse(at(line), "DT: expected a terminator and ';'"));
                }
                i += 1;
            }
            i = (i + 1).min(bytes.len());
        } else if NUMERIC.contains(&&mnemonic) {
            let p = i;
            while i < bytes.len()
                && (bytes[i].is_ascii_digit() || b" ,+-.\t\r\n".contains(&bytes[i]))
            {
                i += 1;
            }
            let params = &text[p..i];
            line += params.matches('\n').count();
            let next_is_command = bytes.get(i..i + 2).is_some_and(|m| {
                let m = [m[0].to_ascii_uppercase(), m[1].to_ascii_uppercase()];
                NUMERIC.contains(&&m) || OTHER.contains(&&m)
            });
            if i < bytes.len() && bytes[i] != b';' && !next_is_command {
                return Err(Error::parse(
                    at(line),
                    format!(
                        "{name}: unexpected {:?} at offset {i}; expected a number, ',' or ';'",
                        char::from(bytes[i])
                    ),
                ));
            }
            let values = crate::readback::hpgl::parse_params(params)
                .map_err(|m| Error::parse(at(start_line), format!("{name}: {m}")))?;
            if PAIRS.contains(&&mnemonic) && values.len() % 2 != 0 {
                return Err(Error::parse(
                    at(start_line),
                    format!("{name}: odd number of coordinates"),
                ));
            }
            if bytes.get(i) == Some(&b';') {
                i += 1;
            }
        } else if !OTHER.contains(&&mnemonic) {
            return Err(Error::parse(
                at(start_line),
                format!("unknown HP-GL command '{name}' at offset {start}"),
            ));
        } else {
            while i < bytes.len() && bytes[i] != b';' {
                let b = bytes[i];
                if b == b'\n' {
                    line += 1;
                } else if b.is_ascii_control() && b != b'\r' && b != b'\t' {
                    return Err(Error::parse(
                        at(line),
                        format!("{name}: control byte 0x{b:02x} in its parameters"),
                    ));
                }
                i += 1;
            }
            i = (i + 1).min(bytes.len());
        }
        let end = trim_end(bytes, start, i);
        out.push(Command {
            text: text[start..end].to_string(),
            line: start_line,
            end,
        });
    }
    Ok(out)
}

/// `end` moved back over trailing whitespace (a command ended by the next mnemonic).
fn trim_end(bytes: &[u8], start: usize, mut end: usize) -> usize {
    while end > start && bytes[end - 1].is_ascii_whitespace() {
        end -= 1;
    }
    end
}

fn split_gcode(text: &str, source: &Path) -> Result<Vec<Command>> {
    let mut out = Vec::new();
    let mut offset = 0;
    for (n, raw) in text.split_inclusive('\n').enumerate() {
        offset += raw.len();
        let at = || Location::new(source, n + 1);
        let code = crate::readback::gcode::strip_comments(raw);
        let code = code.trim();
        if code.is_empty() || code == "%" {
            continue;
        }
        if let Some(b) = code
            .bytes()
            .find(|&b| b.is_ascii_control() && b != b'\t' || b"?!~".contains(&b))
        {
            return Err(Error::parse(
                at(),
                format!(
                    "GRBL real-time or control character 0x{b:02x} in '{}'; expected G-code",
                    crate::input_text::quote(code)
                ),
            ));
        }
        if code.len() + 1 > GRBL_LINE_LIMIT {
            return Err(Error::parse(
                at(),
                format!(
                    "{} characters: a line must fit GRBL's 128-byte receive buffer (at most {})",
                    code.len(),
                    GRBL_LINE_LIMIT - 1
                ),
            ));
        }
        if !code.starts_with('$') {
            crate::readback::gcode::words(code).map_err(|m| Error::parse(at(), m))?;
        }
        out.push(Command {
            text: code.to_string(),
            line: n + 1,
            end: offset,
        });
    }
    Ok(out)
}

/// The pen-up command a G-code file states: trazo's header `; trazo pen-up: …`, or else a
/// `G0 Z` to the highest Z the file moves to; `None` when the file does not tell.
pub fn gcode_pen_up(text: &str) -> Option<String> {
    if let Some(cmd) = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("; trazo pen-up:"))
    {
        return Some(cmd.trim().to_string());
    }
    text.lines()
        .filter_map(|l| {
            crate::readback::gcode::words(crate::readback::gcode::strip_comments(l).trim()).ok()
        })
        .flatten()
        .filter(|(letter, _)| letter.eq_ignore_ascii_case(&'Z'))
        .map(|(_, z)| z)
        .reduce(f64::max)
        .map(|z| format!("G0 Z{}", crate::number::fixed(z, 3)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hp(text: &str) -> Result<Vec<Command>> {
        split(text, Path::new("t.hpgl"), Protocol::Hpgl)
    }

    fn gc(text: &str) -> Result<Vec<Command>> {
        split(text, Path::new("t.gcode"), Protocol::Grbl)
    }

    fn texts(c: &[Command]) -> Vec<&str> {
        c.iter().map(|c| c.text.as_str()).collect()
    }

    #[test]
    fn hpgl_commands_labels_and_lines() {
        let c = hp("IN;SP1;\nPU0,0;PD10,10\n,20,0;LBhi;there\x03;DT#;LBa\nb#PU5,5PD6,6\nVS10;")
            .unwrap();
        assert_eq!(
            texts(&c),
            [
                "IN;",
                "SP1;",
                "PU0,0;",
                "PD10,10\n,20,0;",
                "LBhi;there\x03;",
                "DT#;",
                "LBa\nb#",
                "PU5,5",
                "PD6,6",
                "VS10;"
            ]
        );
        let lines: Vec<_> = c.iter().map(|c| c.line).collect();
        assert_eq!(lines, [1, 1, 2, 2, 3, 3, 3, 4, 4, 5]);
        assert_eq!(c[1].end, 7);
    }

    #[test]
    fn hpgl_bad_input_names_the_line() {
        for (bad, line, what) in [
            ("IN;\nPDnan,0;", 2, "expected a number"),
            ("IN;\nPD1,2,3;", 2, "odd"),
            ("IN;\n\n\u{1}", 3, "0x01"),
            ("IN;\x1b.B", 1, "escape"),
            ("IN;LBnever ends;", 1, "terminator"),
            ("IN;PD1,2x;", 1, "'x'"),
            ("IN;\nPD1e999,0;", 2, "expected a number"),
            ("IN;\nPD1,2,3.4.5;", 2, "finite"),
            ("I", 1, "two letters"),
            ("IN;WD\u{7}x;", 1, "control"),
            ("IN;\nQQ1;", 2, "unknown HP-GL command 'QQ'"),
        ] {
            let e = hp(bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("t.hpgl:{line}:")), "{bad:?}: {e}");
            assert!(e.contains(what), "{bad:?}: {e}");
        }
    }

    #[test]
    fn gcode_lines_without_comments() {
        let c = gc("; header\nG21 G90\n\n(full comment)\nM3 S0 ; up\n%\n$H\nG1 X1.5 (mid) Y2\n")
            .unwrap();
        assert_eq!(texts(&c), ["G21 G90", "M3 S0", "$H", "G1 X1.5  Y2"]);
        assert_eq!(c.iter().map(|c| c.line).collect::<Vec<_>>(), [2, 5, 7, 8]);
        for (bad, line) in [
            ("G1 X1\nG1 Xnan\n", 2),
            ("G1 X1\n\nG1 X!\n", 3),
            ("G1 ?\n", 1),
            ("G1 X=2\n", 1),
        ] {
            let e = gc(bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("t.gcode:{line}:")), "{bad:?}: {e}");
        }
        let long = format!("G1 X{}\n", "1".repeat(130));
        assert!(gc(&long).unwrap_err().to_string().contains("128-byte"));
    }

    #[test]
    fn protocol_from_extension_or_content() {
        let p = |name: &str, text: &str| detect_protocol(Path::new(name), text).ok();
        assert_eq!(p("a.PLT", ""), Some(Protocol::Hpgl));
        assert_eq!(p("a.nc", ""), Some(Protocol::Grbl));
        assert_eq!(p("a.txt", "IN;SP1;"), Some(Protocol::Hpgl));
        assert_eq!(p("a.txt", "; c\nG21\n"), Some(Protocol::Grbl));
        assert_eq!(p("a.txt", "1234"), None);
    }

    #[test]
    fn pen_up_from_the_file() {
        let header = "; trazo pen-up: M3 S5\nG0 Z9\n";
        assert_eq!(gcode_pen_up(header).as_deref(), Some("M3 S5"));
        let z = "G0 Z2 (up)\nG1 Z-0.5\nG0 Z3.25\nG1 X1\n";
        assert_eq!(gcode_pen_up(z).as_deref(), Some("G0 Z3.25"));
        assert_eq!(gcode_pen_up("M3 S90\nG1 X1\n"), None);
    }
}
