//! The interactive `gnuplot> ` prompt of `trazo gnuplot` on a terminal: line editing and
//! history with `rustyline` (history kept in `~/.trazo_history`, as gnuplot keeps
//! `~/.gnuplot_history`, at most 500 lines). A line ending in `\` or inside an open `{`
//! continues at a `> ` prompt; an error is shown and the session goes on; Ctrl-C drops the
//! command being typed; Ctrl-D (or `exit`) ends the session.

use rustyline::config::Config;
use rustyline::error::ReadlineError;
use rustyline::DefaultEditor;
use std::path::PathBuf;
use trazo::gnuplot::Session;
use trazo::{Error, Result};

/// Lines of history kept (gnuplot's `set history size` default).
const HISTORY_SIZE: usize = 500;

/// `~/.trazo_history`, when there is a home directory.
fn history_file() -> Option<PathBuf> {
    std::env::var_os("HOME")
        .filter(|h| !h.is_empty())
        .map(|h| PathBuf::from(h).join(".trazo_history"))
}

fn editor_error(e: ReadlineError) -> Error {
    match e {
        ReadlineError::Io(e) => Error::io("<stdin>", e),
        other => Error::io("<stdin>", std::io::Error::other(other.to_string())),
    }
}

/// Runs the prompt until Ctrl-D or `exit`; the history is saved at the end.
pub fn interactive(session: &mut Session) -> Result<()> {
    let config = Config::builder()
        .max_history_size(HISTORY_SIZE)
        .map_err(editor_error)?
        .auto_add_history(false)
        .build();
    let mut editor = DefaultEditor::with_config(config).map_err(editor_error)?;
    let history = history_file();
    if let Some(path) = &history {
        // No file yet is an empty history; one that cannot be read is said once.
        if path.exists() {
            if let Err(e) = editor.load_history(path) {
                eprintln!(
                    "trazo gnuplot: history not read from {}: {e}",
                    path.display()
                );
            }
        }
    }
    let result = commands(session, &mut editor);
    if let Some(path) = &history {
        if let Err(e) = editor.save_history(path) {
            eprintln!(
                "trazo gnuplot: history not saved to {}: {e}",
                path.display()
            );
        }
    }
    result
}

/// Reads and runs one command (of one or more lines) after another.
fn commands(session: &mut Session, editor: &mut DefaultEditor) -> Result<()> {
    let mut line_no = 0;
    loop {
        let first = line_no + 1;
        let mut text = String::new();
        let mut prompt = "gnuplot> ";
        loop {
            match editor.readline(prompt) {
                Ok(line) => {
                    line_no += 1;
                    if !line.trim().is_empty() {
                        editor
                            .add_history_entry(line.as_str())
                            .map_err(editor_error)?;
                    }
                    text.push_str(&line);
                    text.push('\n');
                    if line.ends_with('\\') || open_braces(&text) > 0 {
                        prompt = "> ";
                        continue;
                    }
                    break;
                }
                // Ctrl-C: the command typed so far is dropped, as in gnuplot.
                Err(ReadlineError::Interrupted) => {
                    text.clear();
                    break;
                }
                Err(ReadlineError::Eof) => {
                    println!();
                    return Ok(());
                }
                Err(e) => return Err(editor_error(e)),
            }
        }
        if text.is_empty() {
            continue;
        }
        match session.run_text_at("<stdin>", &text, first) {
            Ok(true) => {}
            Ok(false) => return Ok(()),
            Err(e) => eprintln!("{e}"),
        }
    }
}

/// `{` minus `}` outside strings and comments.
fn open_braces(text: &str) -> i64 {
    let mut depth = 0;
    let mut quote = None;
    let mut comment = false;
    let mut escaped = false;
    for c in text.chars() {
        if comment {
            comment = c != '\n';
            continue;
        }
        match quote {
            Some(q) => {
                if escaped {
                    escaped = false;
                } else if c == '\\' && q == '"' {
                    escaped = true;
                } else if c == q || c == '\n' {
                    quote = None;
                }
            }
            None => match c {
                '"' | '\'' => quote = Some(c),
                '#' => comment = true,
                '{' => depth += 1,
                '}' => depth -= 1,
                _ => {}
            },
        }
    }
    depth
}

#[cfg(test)]
mod tests {
    use super::open_braces;

    #[test]
    fn braces_outside_strings_and_comments_are_counted() {
        assert_eq!(open_braces("if (1) {\n"), 1);
        assert_eq!(open_braces("if (1) { print 1 }\n"), 0);
        assert_eq!(open_braces("print \"{\" # {\n"), 0);
        assert_eq!(open_braces("print 'it''s' {\n"), 1);
    }
}
