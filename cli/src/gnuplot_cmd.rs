//! `trazo gnuplot [FILE...] [-e CMDS] [-o OUT]`: gnuplot's command language (see
//! `trazo::gnuplot`). Files run in order, then the `-e` commands; with neither, commands come
//! from standard input: a `gnuplot> ` prompt with line editing and history on a terminal
//! (`gnuplot_prompt`), the whole stream from a pipe.

use clap::Args;
use std::io::{BufRead, IsTerminal};
use std::path::PathBuf;
use trazo::gnuplot::{Session, SessionOptions};
use trazo::Result;

/// Arguments of `trazo gnuplot`.
#[derive(Args, Debug)]
pub struct GnuplotArgs {
    /// Script files, run in order (gnuplot's `load`).
    pub files: Vec<PathBuf>,
    /// Commands run after the files (repeatable; `;` separates commands).
    #[arg(short = 'e', long = "execute", allow_hyphen_values = true)]
    pub commands: Vec<String>,
    /// Every page to this file: `%d` or `%03d` is the page number (`page-%02d.svg`); a `.pdf`
    /// without `%` gets every page. The script's `set terminal` and `set output` are then
    /// ignored, except for tables.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// How every page is written (as every other command writes a drawing).
    #[command(flatten)]
    pub writer: crate::output::WriterArgs,
}

/// Runs the command.
pub fn run(args: GnuplotArgs) -> Result<()> {
    let mut session = Session::new(
        SessionOptions::default()
            .with_output(args.output.clone())
            .with_writing(args.writer.options()),
    );
    let result = run_all(&mut session, &args);
    // Pages made before an error stay written, a pending multi-page PDF included.
    let finished = session.finish();
    result.and(finished)
}

fn run_all(session: &mut Session, args: &GnuplotArgs) -> Result<()> {
    for file in &args.files {
        if !session.run_file(file)? {
            return Ok(());
        }
    }
    for (i, cmds) in args.commands.iter().enumerate() {
        let name = if args.commands.len() == 1 {
            "-e".to_string()
        } else {
            format!("-e #{}", i + 1)
        };
        if !session.run_text(&name, cmds)? {
            return Ok(());
        }
    }
    if !args.files.is_empty() || !args.commands.is_empty() {
        return Ok(());
    }
    let stdin = std::io::stdin();
    if stdin.is_terminal() {
        crate::gnuplot_prompt::interactive(session)
    } else {
        let mut text = String::new();
        for line in stdin.lock().lines() {
            text.push_str(&line?);
            text.push('\n');
        }
        session.run_text("<stdin>", &text).map(|_| ())
    }
}
