//! gnuplot's seven demos (`simple`, `param`, `surface1`, `hidden`, `contours`, `polar`,
//! `using`, from Debian's gnuplot-doc) end to end: `trazo gnuplot -o` (in process) against
//! gnuplot 5.4 itself writing SVG pages. A plain `main` (`harness = false`); prints seconds per
//! demo and the totals. Needs `/usr/share/doc/gnuplot/examples` and `gnuplot` on the PATH.

use std::path::Path;
use std::process::Command;
use std::time::Instant;
use trazo::gnuplot::{Session, SessionOptions};

const DEMOS: [&str; 7] = [
    "simple", "param", "surface1", "hidden", "contours", "polar", "using",
];

/// `demo` with `set output "g-NN.svg"` before each plot command, for gnuplot's svg terminal.
fn numbered_for_gnuplot(demo: &str) -> String {
    let mut out = String::from("set terminal svg size 600,480\n");
    let (mut n, mut continued) = (0, false);
    for line in demo.lines() {
        let t = line.trim_start();
        if !continued
            && (t.starts_with("plot ") || t.starts_with("splot ") || t.starts_with("replot"))
        {
            n += 1;
            out.push_str(&format!("set output \"g-{n:02}.svg\"\n"));
        }
        continued = line.ends_with('\\');
        out.push_str(line);
        out.push('\n');
    }
    out
}

fn main() {
    let src = Path::new("/usr/share/doc/gnuplot/examples");
    if !src.join("simple.dem").exists() {
        println!("gnuplot-doc not installed: nothing to measure");
        return;
    }
    let dir = std::env::temp_dir().join(format!("trazo-bench-demos-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for entry in std::fs::read_dir(src).unwrap() {
        let p = entry.unwrap().path();
        if p.is_file() {
            std::fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
        }
    }
    std::env::set_current_dir(&dir).unwrap();
    let has_gnuplot = Command::new("gnuplot").arg("--version").output().is_ok();
    let (mut ours, mut theirs) = (0.0, 0.0);
    println!(
        "{:<10} {:>10} {:>6} {:>10}",
        "demo", "trazo s", "pages", "gnuplot s"
    );
    for demo in DEMOS {
        let start = Instant::now();
        let mut session = Session::new(
            SessionOptions::default()
                .with_output(Some(format!("t-{demo}-%02d.svg").into()))
                .with_capture(true),
        );
        let result = session.run_file(Path::new(&format!("{demo}.dem")));
        let finished = session.finish();
        let t = start.elapsed().as_secs_f64();
        ours += t;
        let status = match (result, finished) {
            (Ok(_), Ok(())) => String::new(),
            (Err(e), _) | (_, Err(e)) => {
                format!(
                    "  (stopped: {})",
                    e.to_string().lines().next().unwrap_or("")
                )
            }
        };
        let g = if has_gnuplot {
            let text = std::fs::read_to_string(format!("{demo}.dem")).unwrap();
            std::fs::write("g.gp", numbered_for_gnuplot(&text)).unwrap();
            let start = Instant::now();
            let _ = Command::new("gnuplot").arg("g.gp").output();
            let g = start.elapsed().as_secs_f64();
            theirs += g;
            format!("{g:>10.3}")
        } else {
            format!("{:>10}", "-")
        };
        println!("{demo:<10} {t:>10.3} {:>6} {g}{status}", session.pages());
    }
    println!("{:<10} {ours:>10.3} {:>6} {theirs:>10.3}", "total", "");
    let _ = std::fs::remove_dir_all(&dir);
}
