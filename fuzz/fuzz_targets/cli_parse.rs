//! Fuzz target: the `trazo` command-line parser, in process. The input is split at NUL bytes into
//! arguments and parsed by the binary's own `Cli` (its source is compiled into this target with
//! `#[path]`): clap must return a parsed command or an error, never panic — which also runs
//! clap's debug assertions on the command definitions (cargo fuzz builds with them on). Nothing
//! is run: the `cli_args` target runs whole commands through the real binary.
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../../cli/src/main.rs"]
#[allow(dead_code, unused_imports)]
mod trazo_cli;

// The binary's modules name each other `crate::output`, `crate::warnings`, …: here they are
// under `trazo_cli`, so the crate root re-exports them.
#[allow(unused_imports)]
use trazo_cli::{
    choices, gnuplot_cmd, gnuplot_prompt, output, plot_cmd, plotter_cmd, progress, render_cmd, sheet_cmd, signals,
    splot_cmd, stats_cmd, stdout, table_cmd, warnings,
};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let args = std::iter::once("trazo").chain(text.split('\0').take(64));
    match trazo_cli::parse_args(args) {
        Ok(_) => {}
        Err(e) => {
            // Every refusal renders to a message (clap's formatting must not panic either).
            let _ = e.render().to_string();
        }
    }
});
