//! What is sent before command N when a plot resumes there (`--from N`): the machine state the
//! earlier commands would have set, without re-initialising the device.
//!
//! - **HP-GL**: `PU;` (pen up), then the last occurrence before N of each modal set-up command
//!   (`RO IP SC IW SP VS LT PT FT SI SL DI DR`, verbatim, in the file's order), then `PA;PUx,y;`
//!   to the pen position before N, and `PR;` when the file was in relative mode there. No `IN;`:
//!   it would reset the scaling and the plotter's other settings. The position follows
//!   `PU PD PA PR` (absolute and relative) and `AA AR` arc ends; after `IN`, `DF` or a label `LB`
//!   it is unknown until the next absolute move, and then no move is sent (a note says so).
//! - **G-code**: `G21 G90`, the pen-up command, `G0 X.. Y..` to the position before N (in mm,
//!   only the axes the file has set), then `G20` / `G91` when the file was in inches or relative
//!   mode there, and `G1 F..` (or `F..`) to restore the motion mode and feed. Work offsets
//!   (`G92`, `G54`…) are not replayed. The pen stays up: resume at a command that lowers the pen
//!   (a path start) to draw everything that follows.

use super::commands::{Command, Protocol};
use crate::error::{Error, Result};

/// Commands to send before resuming, and what could not be restored.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Resume {
    /// Command texts (for G-code without `\n`).
    pub commands: Vec<String>,
    /// Notes for the user (state that could not be restored).
    pub notes: Vec<String>,
}

/// The preamble for resuming `commands` at `from` (1-based); `pen_up` is the G-code pen-up
/// command. `from == 1` needs no preamble.
///
/// # Errors
/// [`Error::Invalid`] when `from` is 0 or beyond the last command.
pub fn preamble(
    protocol: Protocol,
    commands: &[Command],
    from: usize,
    pen_up: &str,
) -> Result<Resume> {
    if from == 0 || from > commands.len() {
        return Err(Error::invalid(
            "--from",
            format!(
                "{from}: expected a command number from 1 to {}",
                commands.len()
            ),
        ));
    }
    if from == 1 {
        return Ok(Resume::default());
    }
    let before = &commands[..from - 1];
    Ok(match protocol {
        Protocol::Hpgl => hpgl(before),
        Protocol::Grbl => gcode(before, pen_up),
    })
}

const HPGL_MODAL: &[&str] = &[
    "RO", "IP", "SC", "IW", "SP", "VS", "LT", "PT", "FT", "SI", "SL", "DI", "DR",
];

fn numbers(params: &str) -> Vec<f64> {
    crate::readback::hpgl::parse_params(params).unwrap_or_default()
}

fn hpgl(before: &[Command]) -> Resume {
    let mut last: Vec<(usize, &str)> = Vec::new();
    let mut at: Option<(f64, f64)> = None;
    let mut relative = false;
    let mut lost_by = None;
    for (k, c) in before.iter().enumerate() {
        let mnemonic = c.text[..2].to_ascii_uppercase();
        let params = c.text[2..].trim_end_matches(';');
        if let Some(m) = HPGL_MODAL.iter().find(|m| **m == mnemonic) {
            last.retain(|(_, t)| !t[..2].eq_ignore_ascii_case(m));
            last.push((k, c.text.as_str()));
        }
        match mnemonic.as_str() {
            "PA" | "PR" | "PU" | "PD" => {
                match mnemonic.as_str() {
                    "PA" => relative = false,
                    "PR" => relative = true,
                    _ => {}
                }
                for xy in numbers(params).chunks(2) {
                    at = match (relative, at) {
                        (false, _) => Some((xy[0], xy[1])),
                        (true, Some((x, y))) => Some((x + xy[0], y + xy[1])),
                        (true, None) => None,
                    };
                    if at.is_some() {
                        lost_by = None;
                    }
                }
            }
            "AA" | "AR" => {
                let v = numbers(params);
                if let (Some((x, y)), [cx, cy, sweep, ..]) = (at, v.as_slice()) {
                    let (cx, cy) = if mnemonic == "AR" {
                        (x + cx, y + cy)
                    } else {
                        (*cx, *cy)
                    };
                    let (s, co) = sweep.to_radians().sin_cos();
                    let (dx, dy) = (x - cx, y - cy);
                    at = Some((cx + dx * co - dy * s, cy + dx * s + dy * co));
                }
            }
            "IN" | "DF" | "LB" => {
                at = None;
                if mnemonic == "IN" {
                    relative = false;
                }
                lost_by = Some(c.line);
            }
            _ => {}
        }
    }
    let mut out = Resume {
        commands: vec!["PU;".into()],
        notes: Vec::new(),
    };
    out.commands.extend(
        last.iter()
            .map(|(_, t)| (*t).to_string())
            .map(|t| terminated(&t)),
    );
    match at {
        Some((x, y)) => {
            out.commands.push("PA;".into());
            out.commands
                .push(format!("PU{},{};", hpgl_number(x), hpgl_number(y)));
        }
        None => out.notes.push(match lost_by {
            Some(line) => {
                format!("the pen position after line {line} is not known: no move before resuming")
            }
            None => "no pen position before this command: no move before resuming".into(),
        }),
    }
    if relative {
        out.commands.push("PR;".into());
    }
    out
}

/// `text` ending with `;` (a command that was ended by the next mnemonic).
fn terminated(text: &str) -> String {
    if text.ends_with(';') {
        text.to_string()
    } else {
        format!("{text};")
    }
}

/// A coordinate as HP-GL takes it: an integer when whole, else up to 4 decimals, never `-0`.
fn hpgl_number(v: f64) -> String {
    crate::number::fixed(v, 4)
}

fn gcode(before: &[Command], pen_up: &str) -> Resume {
    let (mut x, mut y) = (None::<f64>, None::<f64>);
    let (mut inches, mut relative) = (false, false);
    let mut mode = 0u32;
    let mut feed = None::<f64>;
    for c in before.iter().filter(|c| !c.text.starts_with('$')) {
        let Ok(words) = crate::readback::gcode::words(&c.text) else {
            continue;
        };
        let scale = |inches| if inches { 25.4 } else { 1.0 };
        for &(letter, value) in &words {
            match (letter.to_ascii_uppercase(), value) {
                ('G', 20.0) => inches = true,
                ('G', 21.0) => inches = false,
                ('G', 90.0) => relative = false,
                ('G', 91.0) => relative = true,
                ('G', v) if [0.0, 1.0, 2.0, 3.0].contains(&v) => mode = v as u32,
                ('F', v) => feed = Some(v),
                _ => {}
            }
        }
        for &(letter, value) in &words {
            let axis = match letter.to_ascii_uppercase() {
                'X' => &mut x,
                'Y' => &mut y,
                _ => continue,
            };
            let v = value * scale(inches);
            *axis = match (relative, *axis) {
                (false, _) => Some(v),
                (true, Some(a)) => Some(a + v),
                (true, None) => None,
            };
        }
    }
    let mut out = Resume {
        commands: vec!["G21 G90".into(), pen_up.to_string()],
        notes: Vec::new(),
    };
    let num = |v: f64| crate::number::fixed(v, 3);
    let travel: Vec<String> = [('X', x), ('Y', y)]
        .iter()
        .filter_map(|(l, v)| v.map(|v| format!("{l}{}", num(v))))
        .collect();
    if travel.is_empty() {
        out.notes
            .push("no position before this command: no travel before resuming".into());
    } else {
        out.commands.push(format!("G0 {}", travel.join(" ")));
    }
    if inches {
        out.commands.push("G20".into());
    }
    if relative {
        out.commands.push("G91".into());
    }
    let feed = feed.map(|f| format!("F{}", num(f)));
    match (mode, feed) {
        (1, Some(f)) => out.commands.push(format!("G1 {f}")),
        (1, None) => out.commands.push("G1".into()),
        (_, Some(f)) => out.commands.push(f),
        _ => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::commands::split;
    use super::*;
    use std::path::Path;

    fn resume(text: &str, protocol: Protocol, from: usize) -> Resume {
        let c = split(text, Path::new("t"), protocol).unwrap();
        preamble(protocol, &c, from, "M3 S0").unwrap()
    }

    #[test]
    fn hpgl_state_replayed_without_in() {
        let text = "IN;SP1;VS10;PU0,0;PD100,0;SP2;PR;PU10,10;PD5,0;PU3,4;PD1,1;";
        let r = resume(text, Protocol::Hpgl, 11);
        assert_eq!(
            r.commands,
            ["PU;", "VS10;", "SP2;", "PA;", "PU118,14;", "PR;"]
        );
        assert!(r.notes.is_empty());
        // An arc of 90° about (0,0) from (10,0) ends at (0,10).
        let r = resume("IN;PU10,0;PD;AA0,0,90;PU;PD;", Protocol::Hpgl, 5);
        assert_eq!(r.commands[..], ["PU;", "PA;", "PU0,10;"]);
        let r = resume("IN;PU10,0;LBab\x03PD;", Protocol::Hpgl, 4);
        assert_eq!(r.commands, ["PU;"]);
        assert!(r.notes[0].contains("line 1"), "{:?}", r.notes);
    }

    #[test]
    fn gcode_state_replayed() {
        let text = "G20 G90\nG0 X1 Y2\nG1 X2 F10\nG91\nG1 X0.5\nG1 Y1\n";
        let r = resume(text, Protocol::Grbl, 6);
        assert_eq!(
            r.commands,
            ["G21 G90", "M3 S0", "G0 X63.5 Y50.8", "G20", "G91", "G1 F10"]
        );
        let r = resume("M3 S0\nG1 Y5 F100\nG1 Y6\n", Protocol::Grbl, 3);
        assert_eq!(r.commands, ["G21 G90", "M3 S0", "G0 Y5", "G1 F100"]);
        assert!(resume("G0 X1\n", Protocol::Grbl, 1).commands.is_empty());
        let c = split("G0 X1\n", Path::new("t"), Protocol::Grbl).unwrap();
        assert!(preamble(Protocol::Grbl, &c, 2, "M3 S0").is_err());
        assert!(preamble(Protocol::Grbl, &c, 0, "M3 S0").is_err());
    }
}
