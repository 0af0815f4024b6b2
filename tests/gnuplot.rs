//! `trazo gnuplot`: the seed's sessions, gnuplot's own demo scripts run unmodified, page
//! output (`-o` patterns, multi-page PDF, `set terminal`/`set output`), and bad input.

mod common;
use common::gnuplot_words::is_plot_word;

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

fn trazo(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(dir)
        .arg("gnuplot")
        .args(args)
        .output()
        .unwrap()
}

/// The page count pdfinfo reports.
fn pdf_pages(info: &[u8]) -> Option<usize> {
    text(info)
        .lines()
        .find_map(|l| l.strip_prefix("Pages:"))
        .and_then(|n| n.trim().parse().ok())
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

/// The seed's table for `set samples 10; set term table; plot [0:pi] sin(x)`.
const SEED_TABLE: &str = "Curve 0, 10 points
i x=0 y=0
i x=0.349066 y=0.34202
i x=0.698132 y=0.642788
i x=1.0472 y=0.866025
i x=1.39626 y=0.984808
i x=1.74533 y=0.984808
i x=2.0944 y=0.866025
i x=2.44346 y=0.642788
i x=2.79253 y=0.34202
i x=3.14159 y=0
";

#[test]
fn the_seeds_sessions_give_the_seeds_output() {
    let dir = common::scratch("gp-seed");
    let out = trazo(
        &dir,
        &[
            "-e",
            "print cos(pi/4)\nprint exp(-0.5*(1.96)**2)/sqrt(2*pi)",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(text(&out.stderr), "0.707107\n0.0584409\n");
    let out = trazo(
        &dir,
        &["-e", "set samples 10\nset term table\nplot [0:pi] sin(x)"],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout), SEED_TABLE);
    assert_eq!(text(&out.stderr), "Terminal type set to 'table'\n");
    // The same through `set table "file"` and from a pipe, with gnuplot's abbreviations.
    let mut child = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(&dir)
        .arg("gnuplot")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"set samp 10 # ten points\nset tab 'sin.tab'\np [0:pi] \\\n  sin(x) w l\nunset table\n")
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(
        std::fs::read_to_string(dir.join("sin.tab")).unwrap(),
        SEED_TABLE
    );
}

#[test]
fn pages_are_numbered_and_collected_in_one_pdf() {
    let dir = common::scratch("gp-pages");
    let script = "plot sin(x) w lp, cos(x) w p\nset term pdf\nset output 'ignored.pdf'\nsplot x*y\nreplot\nset hidden3d; set contour base\nsplot sin(x)*cos(y)\n";
    std::fs::write(dir.join("s.gp"), script).unwrap();
    let out = trazo(&dir, &["s.gp", "-o", "page-%02d.svg"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(err.contains("ignored"), "{err}");
    assert!(!dir.join("ignored.pdf").exists());
    for n in 1..=4 {
        let page = dir.join(format!("page-{n:02}.svg"));
        assert!(page.exists(), "{}", page.display());
        common::check_svg(&page);
    }
    assert!(!dir.join("page-05.svg").exists());
    let out = trazo(&dir, &["s.gp", "-o", "all.pdf"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let pdf = dir.join("all.pdf");
    common::check_pdf(&pdf);
    if common::tool("pdfinfo") {
        let info = Command::new("pdfinfo").arg(&pdf).output().unwrap();
        assert_eq!(pdf_pages(&info.stdout), Some(4), "{}", text(&info.stdout));
    }
}

#[test]
fn the_scripts_terminal_and_output_decide_without_dash_o() {
    let dir = common::scratch("gp-terminal");
    let out = trazo(
        &dir,
        &[
            "-e",
            "set terminal svg size 800,400; set output 'a.svg'; plot x**2\nset term pdfcairo\nset output 'b.pdf'\nplot x; plot -x\nset output\nset terminal png\nset output 'c.png'\nplot sin(x)",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let svg = std::fs::read_to_string(dir.join("a.svg")).unwrap();
    assert!(
        svg.contains("width=\"211.667mm\""),
        "{}",
        &svg[..300.min(svg.len())]
    );
    common::check_svg(&dir.join("a.svg"));
    common::check_pdf(&dir.join("b.pdf"));
    if common::tool("pdfinfo") {
        let info = Command::new("pdfinfo")
            .arg(dir.join("b.pdf"))
            .output()
            .unwrap();
        assert_eq!(pdf_pages(&info.stdout), Some(2));
    }
    assert!(std::fs::read(dir.join("c.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    // No output at all: numbered files with a note.
    let out = trazo(&dir, &["-e", "plot x"]);
    assert!(out.status.success());
    assert!(text(&out.stderr).contains("gnuplot-001.svg"));
    common::check_svg(&dir.join("gnuplot-001.svg"));
}

#[test]
fn data_files_datablocks_and_using_expressions() {
    let dir = common::scratch("gp-data");
    std::fs::write(
        dir.join("d.dat"),
        "# x y\n1 1\n2 4\n3 9\n\n4 ?\n5 25\n\n\n10 100\n",
    )
    .unwrap();
    let out = trazo(
        &dir,
        &[
            "-e",
            "set table\nplot 'd.dat' using 1:($2*2) index 0, 'd.dat' index 1 with lines\n$b << EOD\n1 2\n3 4\nEOD\nplot $b using 0:(sqrt($2)) every 2",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(
        text(&out.stdout),
        "Curve 0, 4 points\ni x=1 y=2\ni x=2 y=8\ni x=3 y=18\ni x=5 y=50\n\
         \nCurve 1, 1 points\ni x=10 y=100\n\
         Curve 0, 1 points\ni x=0 y=1.41421\n"
    );
}

#[test]
fn errors_name_file_line_and_command_and_keep_earlier_pages() {
    let dir = common::scratch("gp-errors");
    std::fs::write(
        dir.join("bad.gp"),
        "plot sin(x)\nset samples 20\nplot cos(x), nosuch(x)\nplot tan(x)\n",
    )
    .unwrap();
    let out = trazo(&dir, &["bad.gp", "-o", "p%d.svg"]);
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(err.contains("bad.gp:3:"), "{err}");
    assert!(
        err.contains("plot cos(x), nosuch(x)\n               ^"),
        "{err}"
    );
    assert!(dir.join("p1.svg").exists());
    assert!(!dir.join("p2.svg").exists());
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    assert!(names.iter().all(|n| !n.contains(".tmp")), "{names:?}");

    std::fs::write(dir.join("two.dat"), "1 2\n3 x\n").unwrap();
    let cases: &[(&str, &str)] = &[
        ("plto sin(x)", "unknown command `plto`"),
        ("set nosuchoption 3", "unknown option `nosuchoption`"),
        ("plot sin(x) with nosuchstyle", "expected a plot style"),
        ("print \"abc", "unterminated string"),
        ("print (1+2", "expected"),
        ("plot 'missing.dat'", "cannot read data file 'missing.dat'"),
        (
            "plot 'two.dat' using 9",
            "two.dat:1: using column 9, but this line has 2 columns",
        ),
        (
            "plot 'two.dat' using 1:2",
            "two.dat:2: column 2 is `x`, not a number",
        ),
        ("set samples 0", "sampling rate must be from 2"),
        ("set samples 1e12", "sampling rate must be from 2"),
        // Grids are checked before they are sampled: an error, not gigabytes.
        (
            "set isosamples 100000; splot x*y",
            "invalid samples and isosamples: a 100 × 100000 grid: the limit is 1000000 points",
        ),
        (
            "set hidden3d; set isosamples 10000; splot x*y",
            "a 10000 × 10000 grid",
        ),
        (
            "set parametric; set hidden3d; set isosamples 2000; splot u,v,u*v",
            "a 2000 × 2000 grid",
        ),
        (
            "f(n) = f(n+1); print f(1)",
            "recursion depth limit exceeded",
        ),
        ("if (1) { print 1", "never closed"),
        ("set terminal nosuchterm", "unknown terminal"),
        ("replot", "no previous plot"),
    ];
    for (cmd, want) in cases {
        let out = trazo(&dir, &["-e", cmd]);
        let err = text(&out.stderr);
        assert!(!out.status.success(), "{cmd}: succeeded");
        assert!(err.contains(want), "{cmd}: {err}");
        assert!(err.starts_with("trazo: -e:1: "), "{cmd}: {err}");
        assert_eq!(err.matches('^').count(), 1, "{cmd}: {err}");
    }
    std::fs::write(dir.join("self.gp"), "load 'self.gp'\n").unwrap();
    let out = trazo(&dir, &["self.gp"]);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("self.gp:1: load/call nested more than"));
}

/// The pages a demo should make: one a plot command (gnuplot's abbreviations included:
/// surface1's `rep`), a `set multiplot` … `unset multiplot` once.
fn expected_pages(script: &str) -> usize {
    let (mut pages, mut in_multiplot, mut continued) = (0, false, false);
    for line in script.lines() {
        let t = line.trim_start();
        if !continued {
            let word = t.split(|c: char| c.is_whitespace() || c == ';').next();
            if t.starts_with("set multiplot") {
                in_multiplot = true;
                pages += 1;
            } else if t.starts_with("unset multiplot") {
                in_multiplot = false;
            } else if !in_multiplot && word.is_some_and(is_plot_word) {
                pages += 1;
            }
        }
        continued = line.ends_with('\\');
    }
    pages
}

/// The pages gnuplot 5.4 itself makes of `demo` (its SVG documents written to one file), when
/// gnuplot is installed.
fn gnuplots_own_pages(dir: &std::path::Path, demo: &str) -> Option<usize> {
    if !common::tool("gnuplot") {
        return None;
    }
    let script = std::fs::read_to_string(dir.join(format!("{demo}.dem"))).unwrap();
    let wrapped = format!("set terminal svg\nset output \"gp-{demo}.svg\"\n{script}");
    std::fs::write(dir.join(format!("gp-{demo}.gp")), wrapped).unwrap();
    let out = Command::new("gnuplot")
        .current_dir(dir)
        .arg(format!("gp-{demo}.gp"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "gnuplot {demo}: {}",
        text(&out.stderr)
    );
    let svg = std::fs::read_to_string(dir.join(format!("gp-{demo}.svg"))).unwrap();
    Some(svg.matches("<svg").count())
}

/// gnuplot's own demos (Debian's gnuplot-doc), run unmodified with `-o`: no error, one page a
/// plot command (as many as gnuplot's own run makes, where gnuplot is installed), each page a
/// valid SVG.
#[test]
fn gnuplot_demos_run_unmodified() {
    let Some(dir) = common::gnuplot_examples("gp-demos") else {
        return;
    };
    for (demo, pages) in [
        ("simple", 8),
        ("param", 8),
        ("surface1", 26),
        ("hidden", 7),
        ("contours", 23),
        ("polar", 9),
        ("using", 2),
    ] {
        let out = trazo(
            &dir,
            &[&format!("{demo}.dem"), "-o", &format!("{demo}-%02d.svg")],
        );
        assert!(out.status.success(), "{demo}: {}", text(&out.stderr));
        let script = std::fs::read_to_string(dir.join(format!("{demo}.dem"))).unwrap();
        assert_eq!(expected_pages(&script), pages, "{demo}: plot commands");
        if let Some(own) = gnuplots_own_pages(&dir, demo) {
            assert_eq!(own, pages, "{demo}: gnuplot's own pages");
        }
        for n in 1..=pages {
            let page = dir.join(format!("{demo}-{n:02}.svg"));
            assert!(page.exists(), "{}", page.display());
            common::check_svg(&page);
        }
        assert!(!dir.join(format!("{demo}-{:02}.svg", pages + 1)).exists());
    }
}

/// Definitions the corpus runs after (the seed's `comb`, an integer and a real constant).
const CORPUS_DEFINITIONS: &str = "comb(n,k) = n!/(k!*(n-k)!)\nn = 7\nr = 7.0\nh = n/2\n";

/// Expressions (real and integer arithmetic, the special functions) printed by gnuplot 5.4 and
/// by trazo, compared to 6 significant digits; where gnuplot prints an integer, trazo must
/// print the same digits. Complex values, recursion and errors: tests/gnuplot_arith.rs.
const CORPUS: &[&str] = &[
    "1/2",
    "7/2*2",
    "floor(3.5)/2",
    "ceil(2.1)/2",
    "int(-2.7)/2",
    "-7/2",
    "-7%3",
    "7%-3",
    "2**10",
    "2**-2",
    "(-2)**3",
    "(-3)**-1",
    "0**0",
    "5!",
    "5!/2",
    "(-1)!",
    "20!",
    "21!",
    "comb(5,7)",
    "comb(5,2)",
    "2**62",
    "2**63",
    "3000000000*3000000000",
    "9223372036854775807+1",
    "n/2",
    "r/2",
    "h",
    "1/2.",
    "abs(-7)/2",
    "1e-9",
    "igamma(100,80)",
    "igamma(100,120)",
    "igamma(500,450)",
    "igamma(0.5,0.1)",
    "igamma(3,30)",
    "ibeta(0.5,0.5,0.2)",
    "ibeta(5,2,0.9)",
    "ibeta(30,10,0.7)",
    "besj0(2.5)",
    "besj1(2.5)",
    "besy0(2.5)",
    "besy1(2.5)",
    "gamma(4.5)",
    "lgamma(10.5)",
    "erf(0.3)",
    "erfc(0.3)",
    "inverf(0.5)",
    "invnorm(0.9)",
    "norm(1.5)",
    "igamma(2,1.5)",
    "ibeta(2,3,0.4)",
    "sinh(1.2)",
    "tanh(0.7)",
    "atan2(1,-2)",
    "log10(50)",
    "exp(-0.5*(1.96)**2)/sqrt(2*pi)",
    "cos(pi/4)",
    "sgn(-3.5)",
    "abs(-2.25)",
    "2**0.5",
    "10.0/4",
    "7.0/2*2",
    "-2**2",
    "2**3**2",
    "1.5e-9",
    "(1 > 2) ? 3.5 : 4.5",
    "1 < 2 && 3 > 4",
    "exp(1)",
    "log(0.001)",
    "sqrt(2.0)*sqrt(8.0)",
    "floor(-2.5)",
    "ceil(-2.5)",
    "asin(0.5)+acos(0.5)",
    "atan(1e3)",
    "gamma(0.5)**2",
    "besj0(30.0)",
];

#[test]
fn expressions_agree_with_gnuplot() {
    if !common::tool("gnuplot") {
        return;
    }
    let dir = common::scratch("gp-corpus");
    let script: String = CORPUS_DEFINITIONS.to_string()
        + &CORPUS
            .iter()
            .map(|e| format!("print {e}\n"))
            .collect::<String>();
    std::fs::write(dir.join("corpus.gp"), &script).unwrap();
    let theirs = Command::new("gnuplot")
        .current_dir(&dir)
        .arg("corpus.gp")
        .output()
        .unwrap();
    assert!(theirs.status.success(), "{}", text(&theirs.stderr));
    let ours = trazo(&dir, &["corpus.gp"]);
    assert!(ours.status.success(), "{}", text(&ours.stderr));
    let (theirs, ours) = (text(&theirs.stderr), text(&ours.stderr));
    let (theirs, ours): (Vec<&str>, Vec<&str>) = (theirs.lines().collect(), ours.lines().collect());
    assert_eq!(theirs.len(), CORPUS.len());
    assert_eq!(ours.len(), CORPUS.len());
    for ((e, t), o) in CORPUS.iter().zip(&theirs).zip(&ours) {
        if !t.contains(['.', 'e']) {
            assert_eq!(t.trim(), o.trim(), "{e}: gnuplot prints an integer");
        }
        let (t, o): (f64, f64) = (t.trim().parse().unwrap(), o.trim().parse().unwrap());
        let scale = t.abs().max(1e-300);
        assert!((t - o).abs() <= 5e-6 * scale, "{e}: gnuplot {t}, trazo {o}");
    }
}

/// `smooth csplines|unique|frequency|cumulative|acsplines|bezier|sbezier` tables against
/// gnuplot's (bezier one curve a block, the others over the sorted points).
#[test]
fn smoothing_agrees_with_gnuplot() {
    if !common::tool("gnuplot") {
        return;
    }
    let dir = common::scratch("gp-smooth");
    std::fs::write(dir.join("sp.dat"), "0 0\n1 2\n2.5 -1\n4 3\n1 4\n").unwrap();
    // A third column (acsplines' weights, read without `using` too) and a second block:
    // gnuplot smooths each block as a curve of its own.
    std::fs::write(
        dir.join("w.dat"),
        "0 0 1\n1 2 2\n2.5 -1 1\n4 3 0.5\n1 4 1\n5 1 3\n\n6 2 1\n7 0 1\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("w4.dat"),
        "0 0 1\n1 2 2\n2.5 -1 1\n4 3 0.5\n1 4 1\n5 1 3\n\n6 2 1\n7 0 1\n8 1 2\n9 3 1\n",
    )
    .unwrap();
    for (file, smooth) in [
        ("sp.dat", "csplines"),
        ("sp.dat", "unique"),
        ("sp.dat", "frequency"),
        ("sp.dat", "cumulative"),
        ("sp.dat", "acsplines"),
        ("w.dat", "unique"),
        ("w.dat", "frequency"),
        ("w.dat", "cumulative"),
        ("w.dat", "bezier"),
        ("w.dat", "sbezier"),
        ("w4.dat", "acsplines"),
        ("w4.dat", "csplines"),
    ] {
        let cmd = format!("set samples 9; set table; plot '{file}' smooth {smooth}");
        let theirs = Command::new("gnuplot")
            .current_dir(&dir)
            .args(["-e", &cmd])
            .output()
            .unwrap();
        let ours = trazo(&dir, &["-e", &cmd]);
        assert!(ours.status.success(), "{}", text(&ours.stderr));
        let g: Vec<(f64, f64)> = text(&theirs.stdout)
            .lines()
            .filter(|l| l.trim_end().ends_with(" i"))
            .map(|l| {
                let v: Vec<f64> = l
                    .split_whitespace()
                    .take(2)
                    .map(|x| x.parse().unwrap())
                    .collect();
                (v[0], v[1])
            })
            .collect();
        let t: Vec<(f64, f64)> = text(&ours.stdout)
            .lines()
            .filter_map(|l| l.strip_prefix("i x="))
            .map(|l| {
                let (x, y) = l.split_once(" y=").unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        assert_eq!(g.len(), t.len(), "{smooth}: {g:?} {t:?}");
        for (a, b) in g.iter().zip(&t) {
            assert!(
                (a.0 - b.0).abs() < 1e-5 && (a.1 - b.1).abs() < 1e-5 * a.1.abs().max(1.0),
                "{smooth}: {a:?} {b:?}"
            );
        }
    }
    // A block too short to smooth stops the command with gnuplot's message.
    for (smooth, message) in [
        ("acsplines", "need at least 4 points"),
        ("csplines", "need at least 3 points"),
    ] {
        let cmd = format!("set samples 9; set table; plot 'w.dat' smooth {smooth}");
        let theirs = Command::new("gnuplot")
            .current_dir(&dir)
            .args(["-e", &cmd])
            .output()
            .unwrap();
        assert!(text(&theirs.stderr).contains(message), "gnuplot {smooth}");
        let ours = trazo(&dir, &["-e", &cmd]);
        assert!(
            !ours.status.success() && text(&ours.stderr).contains(message),
            "{smooth}"
        );
    }
}

/// Loop variables are integers in gnuplot (`i/2` divides as integers); `%` on a real and
/// `0.5!` stop the script with gnuplot's message.
#[test]
fn loop_variables_are_integers_and_reals_are_rejected_like_gnuplot() {
    if !common::tool("gnuplot") {
        return;
    }
    let dir = common::scratch("gp-int-loops");
    let script = "do for [i=1:5] { print i/2, i%3, 2**i, i!/2 }\nn = 3\nprint n/2, n*1.0/2\n";
    std::fs::write(dir.join("loops.gp"), script).unwrap();
    let theirs = Command::new("gnuplot")
        .current_dir(&dir)
        .arg("loops.gp")
        .output()
        .unwrap();
    let ours = trazo(&dir, &["loops.gp"]);
    assert!(ours.status.success(), "{}", text(&ours.stderr));
    assert_eq!(text(&ours.stderr), text(&theirs.stderr));
    for (bad, message) in [
        ("print 7.5 % 2", "non-integer operand for %"),
        ("print 0.5!", "factorial (!) argument must be an integer"),
    ] {
        let theirs = Command::new("gnuplot").args(["-e", bad]).output().unwrap();
        assert!(
            text(&theirs.stderr).contains(message),
            "{}",
            text(&theirs.stderr)
        );
        let ours = trazo(&dir, &["-e", bad]);
        assert!(!ours.status.success());
        assert!(
            text(&ours.stderr).contains(message),
            "{}",
            text(&ours.stderr)
        );
    }
}
