//! [`Session`]: gnuplot's state and the commands that steer a script (`print`, definitions,
//! `load`, `call`, `if`, `do for`, `while`, `pause`, `reset`, `exit`).

use super::output::PageSink;
use super::script::{Script, Statement};
use super::settings::Settings;
use super::words::{Cursor, Kind};
use crate::error::{Error, Result};
use crate::expr::{format_g, Context};
use crate::output::OutputOptions;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::PathBuf;
use std::rc::Rc;

/// How deep `load` and `call` may nest (a script that loads itself stops here with an error).
pub const MAX_CALL_DEPTH: usize = 32;

/// Most iterations of one `do for` or `while` loop.
const MAX_ITERATIONS: u64 = 1_000_000;

/// How a session is run.
#[derive(Debug, Clone, Default)]
#[non_exhaustive]
pub struct SessionOptions {
    /// The command line's `-o`: every page goes here (`%d`, `%03d` are the page number), and the
    /// script's `set terminal` / `set output` are ignored, except for tables. Default: `None`.
    pub output: Option<PathBuf>,
    /// Keep what would go to standard output (tables) and standard error (`print`, notes) in
    /// memory instead: [`Session::take_stdout`], [`Session::take_stderr`]. Default: false.
    pub capture: bool,
    /// How every page is written (precision, plotter stage, device …), as for any other
    /// drawing ([`crate::output`]). Default: [`OutputOptions::default`].
    pub writing: OutputOptions,
}

impl SessionOptions {
    /// With every page going to `output` (see [`SessionOptions::output`]).
    #[must_use]
    pub fn with_output(mut self, output: Option<PathBuf>) -> Self {
        self.output = output;
        self
    }

    /// With standard output and standard error kept in memory.
    #[must_use]
    pub fn with_capture(mut self, capture: bool) -> Self {
        self.capture = capture;
        self
    }

    /// With the options every page is written with.
    #[must_use]
    pub fn with_writing(mut self, writing: OutputOptions) -> Self {
        self.writing = writing;
        self
    }
}

/// Whether a script goes on after a statement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Flow {
    Next,
    Exit,
}

/// The last `plot` or `splot`, for `replot`.
#[derive(Debug, Clone)]
pub(super) struct LastPlot {
    pub script: Rc<Script>,
    pub start: usize,
    pub end: usize,
}

/// gnuplot's state: settings, user variables, functions, strings and datablocks, the last plot
/// for `replot`, and where pages go.
pub struct Session {
    pub(super) ctx: Context,
    pub(super) settings: Settings,
    pub(super) strings: BTreeMap<String, String>,
    pub(super) datablocks: BTreeMap<String, Vec<String>>,
    pub(super) last_plot: Option<LastPlot>,
    pub(super) sink: PageSink,
    pub(super) print_to: Option<PathBuf>,
    pub(super) labels: BTreeMap<usize, super::annotations::Label>,
    pub(super) arrows: BTreeMap<usize, super::annotations::Arrow>,
    /// The subcommands' page options (gnuplot's own pages by default).
    pub(super) layout: super::front_end::Layout,
    capture: bool,
    /// The generator `rand` draws from in 2D plots: one sequence for the session, as gnuplot.
    pub(super) rng: Rc<std::cell::RefCell<crate::expr::Rng>>,
    /// The data file a plot item read last: what `''` names.
    pub(super) last_data_file: Option<String>,
    /// The expressions the running plot command compiled, whose evaluation errors stop it.
    pub(super) plot_expressions: std::cell::RefCell<Vec<crate::expr::Compiled>>,
    /// The file and line of the command running (for notes).
    here: Option<(String, usize)>,
    stdout: String,
    stderr: String,
    depth: usize,
}

impl std::fmt::Debug for Session {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Session")
            .field("settings", &self.settings)
            .field("strings", &self.strings)
            .finish_non_exhaustive()
    }
}

impl Session {
    /// A fresh session with gnuplot's defaults.
    pub fn new(options: SessionOptions) -> Self {
        Self {
            ctx: Context::new(),
            settings: Settings::default(),
            strings: BTreeMap::new(),
            datablocks: BTreeMap::new(),
            last_plot: None,
            sink: PageSink::new(options.output, options.writing),
            print_to: None,
            labels: BTreeMap::new(),
            arrows: BTreeMap::new(),
            layout: super::front_end::Layout::default(),
            capture: options.capture,
            here: None,
            rng: Rc::default(),
            plot_expressions: Default::default(),
            last_data_file: None,
            stdout: String::new(),
            stderr: String::new(),
            depth: 0,
        }
    }

    /// The settings as they stand.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The pages written so far.
    pub fn pages(&self) -> usize {
        self.sink.pages()
    }

    /// Runs `text` as a script named `name`. Returns `false` after `exit`/`quit`.
    ///
    /// # Errors
    /// The first failing command, as a [`Error::Parse`] with its file, line, command and caret.
    pub fn run_text(&mut self, name: &str, text: &str) -> Result<bool> {
        let script = Rc::new(Script::new(name, text));
        let flow = self.run_script(&script)?;
        Ok(flow == Flow::Next)
    }

    /// Runs `text` as lines `first_line`, … of the input `name` (a prompt's commands).
    ///
    /// # Errors
    /// As [`run_text`](Self::run_text).
    pub fn run_text_at(&mut self, name: &str, text: &str, first_line: usize) -> Result<bool> {
        let script = Rc::new(Script::new(name, text).starting_at(first_line));
        let flow = self.run_script(&script)?;
        Ok(flow == Flow::Next)
    }

    /// Runs the script file at `path` (gnuplot's `load`).
    ///
    /// # Errors
    /// As [`run_text`](Self::run_text); [`Error::Io`] when the file cannot be read.
    pub fn run_file(&mut self, path: &std::path::Path) -> Result<bool> {
        let text = read_script(path)?;
        self.run_text(&path.to_string_lossy(), &text)
    }

    /// Writes what is still pending (a multi-page PDF, the pages of a `pdf` terminal).
    ///
    /// # Errors
    /// When writing fails.
    pub fn finish(&mut self) -> Result<()> {
        let notes = self.sink.finish()?;
        for n in notes {
            self.note(&n);
        }
        Ok(())
    }

    /// The captured standard output (tables), emptied.
    pub fn take_stdout(&mut self) -> String {
        std::mem::take(&mut self.stdout)
    }

    /// The captured standard error (`print`, notes), emptied.
    pub fn take_stderr(&mut self) -> String {
        std::mem::take(&mut self.stderr)
    }

    /// Writes text to standard output (or the capture).
    pub(super) fn out(&mut self, text: &str) -> Result<()> {
        if self.capture {
            self.stdout.push_str(text);
            return Ok(());
        }
        let stdout = std::io::stdout();
        let mut lock = stdout.lock();
        lock.write_all(text.as_bytes())?;
        lock.flush()?;
        Ok(())
    }

    /// Writes a line to standard error (or the capture).
    pub(super) fn err_line(&mut self, text: &str) {
        if self.capture {
            self.stderr.push_str(text);
            self.stderr.push('\n');
        } else {
            eprintln!("{text}");
        }
    }

    /// A note on standard error: `trazo gnuplot: …`.
    pub(super) fn note(&mut self, text: &str) {
        let line = match &self.here {
            Some((file, line)) => format!("trazo gnuplot: {file}:{line}: {text}"),
            None => format!("trazo gnuplot: {text}"),
        };
        self.err_line(&line);
    }

    pub(super) fn run_script(&mut self, script: &Rc<Script>) -> Result<Flow> {
        self.run_range(script, 0, script.text.len())
    }

    /// Runs the statements in `start..end` of `script`.
    pub(super) fn run_range(
        &mut self,
        script: &Rc<Script>,
        start: usize,
        end: usize,
    ) -> Result<Flow> {
        for st in script.statements_in(start, end)? {
            let flow = match st {
                Statement::Datablock { name, lines, .. } => {
                    self.datablocks.insert(name, lines);
                    Flow::Next
                }
                Statement::Command { start, end } => self.command(script, start, end)?,
            };
            if flow == Flow::Exit {
                return Ok(Flow::Exit);
            }
        }
        Ok(Flow::Next)
    }

    /// Runs one command; an error that does not say where (a file that cannot be written) is
    /// placed at the command.
    fn command(&mut self, script: &Rc<Script>, start: usize, end: usize) -> Result<Flow> {
        self.command_here(script, start, end).map_err(|e| match e {
            Error::Parse { .. } | Error::Expression { .. } => e,
            other => script.error_at(start, start, end, other.to_string()).into(),
        })
    }

    fn command_here(&mut self, script: &Rc<Script>, start: usize, end: usize) -> Result<Flow> {
        self.here = Some((script.name.clone(), script.line(start)));
        let mut c = Cursor::new(script, start, end)?;
        if self.is_definition(&c) {
            self.define(&mut c)?;
            return Ok(Flow::Next);
        }
        let Some(word) = c.ident().map(str::to_string) else {
            return Err(c.error("expected a command").into());
        };
        let is = |spec: &str| super::words::abbreviates(&word, spec);
        if is("pr$int") {
            c.pos += 1;
            self.print(&mut c)?;
        } else if is("p$lot") || is("sp$lot") {
            let splot = is("sp$lot");
            c.pos += 1;
            self.last_plot = Some(LastPlot {
                script: Rc::clone(script),
                start,
                end,
            });
            self.plot_command(&mut c, splot)?;
        } else if is("rep$lot") {
            c.pos += 1;
            self.replot(&mut c)?;
        } else if is("se$t") {
            c.pos += 1;
            self.set(&mut c)?;
        } else if is("uns$et") {
            c.pos += 1;
            self.unset(&mut c)?;
        } else if is("sh$ow") {
            c.pos += 1;
            self.show(&mut c)?;
        } else if is("l$oad") {
            c.pos += 1;
            let path = self.string_arg(&mut c, "a file name in quotes")?;
            c.expect_end()?;
            return self.load(&c, &path, Vec::new());
        } else if is("ca$ll") {
            c.pos += 1;
            let path = self.string_arg(&mut c, "a file name in quotes")?;
            let mut args = Vec::new();
            while !c.at_end() {
                args.push(self.call_arg(&mut c)?);
            }
            return self.load(&c, &path, args);
        } else if is("res$et") {
            c.pos += 1;
            c.eat("e$rrors");
            c.eat("s$ession");
            c.expect_end()?;
            self.settings.reset();
            self.ctx.set_angles_degrees(false);
            self.labels.clear();
            self.arrows.clear();
        } else if is("pa$use") {
            c.pos += 1;
            c.rest();
            self.note("pause ignored (not interactive)");
        } else if is("if") {
            return self.if_command(script, &mut c);
        } else if is("do") {
            return self.do_for(script, &mut c);
        } else if is("wh$ile") {
            return self.while_loop(script, &mut c);
        } else if is("q$uit") || is("ex$it") {
            c.pos += 1;
            c.rest();
            return Ok(Flow::Exit);
        } else if is("undef$ine") {
            c.pos += 1;
            self.undefine(&mut c)?;
        } else if is("cl$ear") {
            c.pos += 1;
            c.expect_end()?;
        } else {
            return Err(c.error(format!("unknown command `{word}`")).into());
        }
        Ok(Flow::Next)
    }

    /// `undefine name $block prefix* $*`.
    fn undefine(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        while let Some(w) = c.peek().cloned() {
            let name = match &w.kind {
                Kind::Ident(n) | Kind::Dollar(n) => n.clone(),
                _ => return Err(c.error("expected a variable or datablock name").into()),
            };
            c.pos += 1;
            let wildcard = c.is_op("*") && c.peek().is_some_and(|s| s.start == w.end);
            if wildcard {
                c.pos += 1;
                self.datablocks.retain(|k, _| !k.starts_with(&name));
                self.strings.retain(|k, _| !k.starts_with(&name));
            } else {
                self.datablocks.remove(&name);
                self.strings.remove(&name);
                self.ctx.undefine(&name);
            }
        }
        Ok(())
    }

    /// `name = …` or `name(a, b) = …`.
    fn is_definition(&self, c: &Cursor<'_>) -> bool {
        if c.ident().is_none() {
            return false;
        }
        if c.peek_at(1).is_some_and(|w| w.kind == Kind::Op("=".into())) {
            return true;
        }
        if !c.peek_at(1).is_some_and(|w| w.kind == Kind::Op("(".into())) {
            return false;
        }
        let mut k = 2;
        while let Some(w) = c.peek_at(k) {
            match &w.kind {
                Kind::Ident(_) => {}
                Kind::Op(o) if o == "," => {}
                Kind::Op(o) if o == ")" => {
                    return c
                        .peek_at(k + 1)
                        .is_some_and(|w| w.kind == Kind::Op("=".into()));
                }
                _ => return false,
            }
            k += 1;
        }
        false
    }

    fn define(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let name = c.ident().unwrap_or_default().to_string();
        if c.peek_at(1).is_some_and(|w| w.kind == Kind::Op("=".into()))
            && c.words.len() == 3
            && matches!(c.words[2].kind, Kind::Str(_))
        {
            if let Kind::Str(s) = &c.words[2].kind {
                self.strings.insert(name, s.clone());
            }
            return Ok(());
        }
        let (at, text) = c.rest();
        let text = text.to_string();
        self.ctx
            .define(&text)
            .map_err(|e| self.locate(c, at, &text, e))?;
        self.strings.remove(&name);
        Ok(())
    }

    /// An expression error at its place in the command; other errors at `at`.
    pub(super) fn locate(&self, c: &Cursor<'_>, at: usize, text: &str, e: Error) -> Error {
        if c.script.is_flags() {
            // A subcommand's flag: the error quotes the flag's own text.
            return e;
        }
        match e {
            Error::Expression {
                column, message, ..
            } => {
                let byte = text
                    .char_indices()
                    .nth(column.saturating_sub(1))
                    .map_or(text.len(), |(b, _)| b);
                c.error_at(at + byte, message).into()
            }
            Error::Invalid { what, message } => {
                c.error_at(at, format!("invalid {what}: {message}")).into()
            }
            other => c.error_at(at, other.to_string()).into(),
        }
    }

    /// Evaluates the expression next in `c`.
    pub(super) fn number(&mut self, c: &mut Cursor<'_>, stop_at_colon: bool) -> Result<f64> {
        let (a, b) = c.expression(stop_at_colon)?;
        let text = c.script.text[a..b].to_string();
        self.ctx
            .eval(&text)
            .map_err(|e| self.locate(c, a, &text, e))
    }

    /// Evaluates the expression next in `c` to gnuplot's value (integer, real or complex).
    fn value(&mut self, c: &mut Cursor<'_>) -> Result<crate::expr::Value> {
        let (a, b) = c.expression(false)?;
        let text = c.script.text[a..b].to_string();
        self.ctx
            .eval_value(&text)
            .map_err(|e| self.locate(c, a, &text, e))
    }

    /// A string: a literal or a string variable.
    pub(super) fn string_value(&mut self, c: &mut Cursor<'_>) -> Option<String> {
        if let Some(s) = c.string() {
            return Some(s);
        }
        let name = c.ident()?;
        let value = self.strings.get(name)?.clone();
        let next_ends = c
            .peek_at(1)
            .is_none_or(|w| !matches!(&w.kind, Kind::Op(o) if o != "," ));
        if next_ends {
            c.pos += 1;
            Some(value)
        } else {
            None
        }
    }

    /// A string argument, required.
    pub(super) fn string_arg(&mut self, c: &mut Cursor<'_>, what: &str) -> Result<String> {
        self.string_value(c)
            .ok_or_else(|| c.error(format!("expected {what}")).into())
    }

    /// One argument of `call`: a string, or an expression's value as text.
    fn call_arg(&mut self, c: &mut Cursor<'_>) -> Result<String> {
        if let Some(s) = self.string_value(c) {
            return Ok(s);
        }
        if let Some(Kind::Ident(w)) = c.peek().map(|w| w.kind.clone()) {
            if self.ctx.variable(&w).is_none() {
                c.pos += 1;
                return Ok(w);
            }
        }
        let start = c.pos;
        let v = self.number(c, false)?;
        let _ = start;
        Ok(format_g(v, 15))
    }

    fn print(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let mut parts = Vec::new();
        loop {
            if c.at_end() {
                break;
            }
            match self.string_value(c) {
                Some(s) => parts.push(s),
                None => {
                    // Integers in full (gnuplot's `%d`), reals with the seed's 6 digits,
                    // complex values as `{re, im}` (see `expr::format_value`).
                    let at = c.offset();
                    match self.value(c)? {
                        v if v.is_nan_value() => parts.push("NaN".to_string()),
                        v if v.is_undefined() => {
                            return Err(c.error_at(at, "undefined value".to_string()).into())
                        }
                        v => parts.push(crate::expr::format_value(v)),
                    }
                }
            }
            if !c.eat_op(",") {
                break;
            }
        }
        c.expect_end()?;
        let line = parts.join(" ");
        match self.print_to.clone() {
            Some(path) if path.as_os_str() == "-" => self.out(&format!("{line}\n")),
            Some(path) => {
                let mut f = std::fs::OpenOptions::new()
                    .append(true)
                    .create(true)
                    .open(&path)
                    .map_err(|e| Error::io(&path, e))?;
                writeln!(f, "{line}").map_err(|e| Error::io(&path, e))
            }
            None => {
                self.err_line(&line);
                Ok(())
            }
        }
    }

    fn load(&mut self, c: &Cursor<'_>, path: &str, args: Vec<String>) -> Result<Flow> {
        if self.depth >= MAX_CALL_DEPTH {
            return Err(c
                .error(format!(
                    "load/call nested more than {MAX_CALL_DEPTH} deep (does a script load itself?)"
                ))
                .into());
        }
        let text = read_script(std::path::Path::new(path))
            .map_err(|e| Error::from(c.error_at(c.start, e.to_string())))?;
        let is_call = !args.is_empty() || c.is("ca$ll");
        let saved: Vec<(String, Option<String>)> = if is_call || !args.is_empty() {
            (0..=9)
                .map(|i| format!("ARG{i}"))
                .map(|k| {
                    let old = self.strings.get(&k).cloned();
                    (k, old)
                })
                .collect()
        } else {
            Vec::new()
        };
        let saved_argc = self.ctx.variable("ARGC");
        if !saved.is_empty() {
            self.strings.insert("ARG0".into(), path.to_string());
            for i in 1..=9 {
                let key = format!("ARG{i}");
                match args.get(i - 1) {
                    Some(a) => {
                        self.strings.insert(key.clone(), a.clone());
                    }
                    None => {
                        self.strings.insert(key.clone(), String::new());
                    }
                }
            }
            self.ctx.set_variable("ARGC", args.len() as f64)?;
        }
        self.depth += 1;
        let script = Rc::new(Script::new(path, &text));
        let result = self.run_script(&script);
        self.depth -= 1;
        for (k, old) in saved {
            match old {
                Some(v) => self.strings.insert(k, v),
                None => self.strings.remove(&k),
            };
        }
        if let Some(v) = saved_argc {
            self.ctx.set_variable("ARGC", v)?;
        }
        result
    }

    /// The byte range inside the `{ … }` that starts at the next word, and moves past it.
    fn block(&self, c: &mut Cursor<'_>) -> Result<(usize, usize)> {
        if !c.is_op("{") {
            return Err(c.error("expected `{`").into());
        }
        let open = c.pos;
        let mut depth = 0;
        while let Some(w) = c.peek() {
            match &w.kind {
                Kind::Op(o) if o == "{" => depth += 1,
                Kind::Op(o) if o == "}" => {
                    depth -= 1;
                    if depth == 0 {
                        let (a, b) = (c.words[open].end, w.start);
                        c.pos += 1;
                        return Ok((a, b));
                    }
                }
                _ => {}
            }
            c.pos += 1;
        }
        Err(c
            .error_at(c.words[open].start, "`{` is never closed")
            .into())
    }

    /// `( expression )` as a truth value.
    fn condition(&mut self, c: &mut Cursor<'_>) -> Result<bool> {
        c.expect_op("(")?;
        let v = self.number(c, false)?;
        c.expect_op(")")?;
        Ok(v != 0.0 && !v.is_nan())
    }

    fn if_command(&mut self, script: &Rc<Script>, c: &mut Cursor<'_>) -> Result<Flow> {
        loop {
            c.pos += 1; // `if`
            let yes = self.condition(c)?;
            if !c.is_op("{") {
                return Err(c
                    .error("expected `{`: only the block form `if (…) { … }` is supported")
                    .into());
            }
            let (a, b) = self.block(c)?;
            if yes {
                return self.run_range(script, a, b);
            }
            if !c.eat("el$se") {
                c.expect_end()?;
                return Ok(Flow::Next);
            }
            if c.is("if") {
                continue;
            }
            let (a, b) = self.block(c)?;
            c.expect_end()?;
            return self.run_range(script, a, b);
        }
    }

    fn do_for(&mut self, script: &Rc<Script>, c: &mut Cursor<'_>) -> Result<Flow> {
        c.pos += 1; // `do`
        if !c.eat("for") {
            return Err(c.error("expected `for`").into());
        }
        c.expect_op("[")?;
        let Some(var) = c.ident().map(str::to_string) else {
            return Err(c.error("expected a loop variable").into());
        };
        c.pos += 1;
        enum Values {
            Numbers(f64, f64, f64),
            Words(Vec<String>),
        }
        let values = if c.eat("in") {
            let s = self.string_arg(c, "a string of words")?;
            Values::Words(s.split_whitespace().map(str::to_string).collect())
        } else {
            c.expect_op("=")?;
            let from = self.number(c, true)?;
            c.expect_op(":")?;
            let to = self.number(c, true)?;
            let step = if c.eat_op(":") {
                self.number(c, true)?
            } else {
                1.0
            };
            if step == 0.0 || !step.is_finite() {
                return Err(c
                    .error("the loop step must be a finite number other than 0")
                    .into());
            }
            Values::Numbers(from, to, step)
        };
        c.expect_op("]")?;
        let (a, b) = self.block(c)?;
        c.expect_end()?;
        match values {
            Values::Words(words) => {
                for w in words {
                    self.strings.insert(var.clone(), w);
                    if self.run_range(script, a, b)? == Flow::Exit {
                        return Ok(Flow::Exit);
                    }
                }
            }
            Values::Numbers(from, to, step) => {
                let count = ((to - from) / step).floor();
                if count >= MAX_ITERATIONS as f64 {
                    return Err(c
                        .error(format!("more than {MAX_ITERATIONS} iterations"))
                        .into());
                }
                if count >= 0.0 {
                    for k in 0..=(count as u64) {
                        let v = from + k as f64 * step;
                        if from.fract() == 0.0 && step.fract() == 0.0 && v.abs() < 9e15 {
                            self.ctx.set_integer(&var, v as i64)?;
                        } else {
                            self.ctx.set_variable(&var, v)?;
                        }
                        if self.run_range(script, a, b)? == Flow::Exit {
                            return Ok(Flow::Exit);
                        }
                    }
                }
            }
        }
        Ok(Flow::Next)
    }

    fn while_loop(&mut self, script: &Rc<Script>, c: &mut Cursor<'_>) -> Result<Flow> {
        c.pos += 1;
        let cond_pos = c.pos;
        let _ = self.condition(c)?;
        let (a, b) = self.block(c)?;
        c.expect_end()?;
        let mut n = 0u64;
        loop {
            c.pos = cond_pos;
            if !self.condition(c)? {
                return Ok(Flow::Next);
            }
            n += 1;
            if n > MAX_ITERATIONS {
                return Err(c
                    .error_at(c.start, format!("more than {MAX_ITERATIONS} iterations"))
                    .into());
            }
            if self.run_range(script, a, b)? == Flow::Exit {
                return Ok(Flow::Exit);
            }
        }
    }
}

/// A script file's text, UTF-8 (Latin-1 bytes are taken as such, as old scripts have them).
fn read_script(path: &std::path::Path) -> Result<String> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    Ok(match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => e.into_bytes().iter().map(|&b| b as char).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(text: &str) -> (Result<bool>, String, String) {
        let mut s = Session::new(SessionOptions::default().with_capture(true));
        let r = s.run_text("t.gp", text);
        (r, s.take_stdout(), s.take_stderr())
    }

    #[test]
    fn seed_prints() {
        let (r, _, err) = run("print cos(pi/4)\nprint exp(-0.5*(1.96)**2)/sqrt(2*pi)\n");
        r.unwrap();
        assert_eq!(err, "0.707107\n0.0584409\n");
    }

    #[test]
    fn definitions_strings_and_blocks() {
        let (r, _, err) = run(concat!(
            "w = 2; f(x) = sin(w*x)\n",
            "s = 'hello'\n",
            "print s, f(pi/4)\n",
            "if (w > 1) {\n  print 'big'\n} else {\n  print 'small'\n}\n",
            "do for [i=1:3] { print i*10 }\n",
            "do for [k in \"a b\"] { print k }\n",
            "n = 0; while (n < 2) { n = n + 1; print n }\n",
            "exit\nprint 'never'\n",
        ));
        assert!(!r.unwrap());
        assert_eq!(err, "hello 1\nbig\n10\n20\n30\na\nb\n1\n2\n");
    }

    #[test]
    fn errors_name_file_line_and_column() {
        let (r, _, err) = run("print 1\nprint foo(2)\nprint 3\n");
        let e = r.unwrap_err().to_string();
        assert_eq!(err, "1\n");
        assert!(e.starts_with("t.gp:2: "), "{e}");
        assert!(e.contains("print foo(2)\n        ^"), "{e}");
        let (r, ..) = run("plto sin(x)");
        assert!(r
            .unwrap_err()
            .to_string()
            .contains("unknown command `plto`"));
    }

    #[test]
    fn a_script_that_loads_itself_stops() {
        let dir = std::env::temp_dir().join(format!("trazo-gp-self-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("self.gp");
        std::fs::write(&path, format!("load '{}'\n", path.display())).unwrap();
        let (r, ..) = run(&format!("load '{}'", path.display()));
        let e = r.unwrap_err().to_string();
        assert!(e.contains("nested more than"), "{e}");
        let (r, ..) = run("load 'no/such/file.gp'");
        assert!(r.unwrap_err().to_string().contains("no/such/file.gp"));
    }

    #[test]
    fn call_sets_args() {
        let dir = std::env::temp_dir().join(format!("trazo-gp-call-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("args.gp");
        std::fs::write(&path, "print ARGC, ARG1, ARG2\n").unwrap();
        let (r, _, err) = run(&format!("call '{}' 'one' 2+3", path.display()));
        r.unwrap();
        assert_eq!(err, "2 one 5\n");
    }
}
