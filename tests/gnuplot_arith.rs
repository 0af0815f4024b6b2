//! gnuplot's arithmetic in `trazo gnuplot` and the expression engine, against gnuplot 5.4:
//! integers, overflow, complex values, recursion and `print`'s formats. The expected strings
//! are what gnuplot 5.4 printed for each expression (15 digits; trazo prints reals with the
//! seed's 6, so values are compared to 6 significant digits and integers digit for digit);
//! `the_table_is_what_gnuplot_prints` re-runs gnuplot on the same table when it is installed.

mod common;

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Definitions every expression of [`GNUPLOT`] is evaluated after.
const DEFINITIONS: &str = "comb(n,k) = n!/(k!*(n-k)!); fact(n) = n<=1 ? 1 : n*fact(n-1); \
                           fib(n) = n<2 ? n : fib(n-1)+fib(n-2)";

/// Expression and what gnuplot 5.4 printed for `print expression` (or `error: message`).
const GNUPLOT: &[(&str, &str)] = &[
    ("1/2", "0"),
    ("7/2*2", "6"),
    ("-7/2", "-3"),
    ("7/-2", "-3"),
    ("-7%3", "-1"),
    ("7%-3", "1"),
    ("5%2.", "error: non-integer operand for %"),
    ("{1,1}%2", "error: non-integer operand for %"),
    ("2**10", "1024"),
    ("2**-2", "0.25"),
    ("(-2)**-1", "-0.5"),
    ("2**62", "4611686018427387904"),
    ("2**63", "9.22337203685478e+18"),
    ("(-3)**39", "-4052555153018976267"),
    ("3**40", "1.21576654590569e+19"),
    ("9223372036854775807+1", "9.22337203685478e+18"),
    ("-9223372036854775807-2", "-9.22337203685478e+18"),
    ("9223372036854775807*2", "1.84467440737096e+19"),
    ("-(-9223372036854775807-1)", "-9223372036854775808"),
    ("floor(3.5)/2", "1"),
    ("ceil(2.1)/2", "1"),
    ("int(-2.7)/2", "-1"),
    ("floor(-2.5)", "-3"),
    ("ceil({2.2,1})", "3"),
    ("int(1e30)", "NaN"),
    ("int(-1e30)+1", "NaN"),
    ("floor(1e30)*2", "NaN"),
    ("int(1e30) > 0 ? 1 : 2", "2"),
    ("NaN != NaN", "1"),
    (
        "0.5 ? 1 : 2",
        "error: non-integer passed to boolean operator",
    ),
    (
        "1.0 ? 2 : 3",
        "error: non-integer passed to boolean operator",
    ),
    ("!0.5", "error: non-integer passed to boolean operator"),
    ("!1.0", "error: non-integer passed to boolean operator"),
    ("0.5 && 1", "error: non-integer passed to boolean operator"),
    ("1 && 0.5", "error: non-integer passed to boolean operator"),
    ("0 || 0.5", "error: non-integer passed to boolean operator"),
    (
        "{1,0} ? 1 : 2",
        "error: non-integer passed to boolean operator",
    ),
    ("1 || 0.5", "1"),
    ("0 && 0.5", "0"),
    ("1 ? 0.5 : 2", "0.5"),
    ("5!", "120"),
    ("20!", "2432902008176640000"),
    ("21!", "5.10909421717094e+19"),
    ("(-1)!", "1"),
    ("0!", "1"),
    ("0.5!", "error: factorial (!) argument must be an integer"),
    ("comb(5,7)", "0"),
    ("comb(5,2)", "10"),
    ("fact(10)", "3628800"),
    ("fact(20)", "2432902008176640000"),
    ("fact(25.)", "1.5511210043331e+25"),
    ("fib(20)", "6765"),
    ("igamma(100,80)", "0.0171083130351314"),
    ("igamma(100,120)", "0.972136260109481"),
    ("1e-9", "1e-09"),
    ("1.5e-9", "1.5e-09"),
    ("1e-5", "1e-05"),
    ("0.0001", "0.0001"),
    ("1/0", "error: undefined value"),
    ("1/0.", "error: undefined value"),
    ("0**-1", "error: undefined value"),
    ("sqrt(-4)", "{0.0, 2.0}"),
    ("sqrt({-4,0})", "{0.0, 2.0}"),
    ("log(-1)", "{0.0, 3.14159265358979}"),
    ("log10(-10)", "{1.0, 1.36437635384184}"),
    ("(-8)**(1/3.)", "{1.0, 1.73205080756888}"),
    ("(-1)**0.5", "{6.12323399573677e-17, 1.0}"),
    ("(-2)**2.", "{4.0, -9.79717439317883e-16}"),
    ("(-2.)**2", "4.0"),
    ("{1,2}", "{1.0, 2.0}"),
    ("{1,2}*{3,-1}", "{5.0, 5.0}"),
    ("{1,2}/{3,4}", "{0.44, 0.08}"),
    ("{1,2}+1", "{2.0, 2.0}"),
    ("-{1,2}", "{-1.0, -2.0}"),
    ("{1,2}-{1,2}", "0.0"),
    ("{1,0}", "1.0"),
    ("{1,2}**2", "{-3.0, 4.0}"),
    ("{1,2}**0.5", "{1.27201964951407, 0.786151377757423}"),
    ("{1,1}**-2", "{3.06161699786838e-17, -0.5}"),
    ("{1,1}**{1,1}", "{0.273957253830121, 0.583700758758615}"),
    ("2**{0,1}", "{0.769238901363972, 0.638961276313635}"),
    ("0.**{1,1}", "error: undefined value"),
    ("real({1,2})", "1.0"),
    ("imag({1,2})", "2.0"),
    ("real(3)", "3.0"),
    ("imag(3)", "0.0"),
    ("arg({1,2})", "1.10714871779409"),
    ("arg(-1)", "3.14159265358979"),
    ("arg({0,-1})", "-1.5707963267949"),
    ("abs({3,4})", "5.0"),
    ("abs(-3)", "3"),
    ("abs({-3,0})", "3.0"),
    ("exp({0,1})", "{0.54030230586814, 0.841470984807897}"),
    ("exp({1,1})", "{1.46869393991589, 2.28735528717884}"),
    ("log({1,1})", "{0.346573590279973, 0.785398163397448}"),
    ("log10({1,1})", "{0.150514997831991, 0.34109408846046}"),
    ("sqrt({1,1})", "{1.09868411346781, 0.455089860562227}"),
    ("sqrt({-1,-0.5})", "{0.242934135878323, -1.02908551363575}"),
    ("sin({1,1})", "{1.29845758141598, 0.634963914784736}"),
    ("cos({1,1})", "{0.833730025131149, -0.988897705762865}"),
    ("tan({1,1})", "{0.271752585319512, 1.08392332733869}"),
    ("sinh({1,1})", "{0.634963914784736, 1.29845758141598}"),
    ("cosh({1,1})", "{0.833730025131149, 0.988897705762865}"),
    ("tanh({1,1})", "{1.08392332733869, 0.271752585319512}"),
    ("asin({1,1})", "{0.666239432492515, 1.06127506190504}"),
    ("acos({1,1})", "{0.904556894302381, -1.06127506190504}"),
    ("atan({1,1})", "{1.01722196789785, 0.402359478108525}"),
    ("asinh({1,1})", "{1.06127506190504, 0.666239432492515}"),
    ("acosh({1,1})", "{1.06127506190504, 0.904556894302381}"),
    ("atanh({1,1})", "{0.402359478108525, 1.01722196789785}"),
    ("asin(2)", "{1.5707963267949, 1.31695789692482}"),
    ("asin(-2)", "{-1.5707963267949, 1.31695789692482}"),
    ("acos(2)", "{0.0, -1.31695789692482}"),
    ("acos(-2)", "{3.14159265358979, -1.31695789692482}"),
    ("acosh(0.5)", "{0.0, 1.0471975511966}"),
    ("acosh(-2)", "{1.31695789692482, 3.14159265358979}"),
    ("asinh(-2)", "-1.44363547517881"),
    ("atanh(0.5)", "0.549306144334055"),
    ("atanh(2)", "error: undefined value"),
    ("atan({0,2})", "error: undefined value"),
    ("log(0)", "error: undefined value"),
    ("sgn({-1,1})", "-1"),
    ("erf({1,1})", "0.842700792949715"),
    ("gamma({1,1})", "1.0"),
    ("norm({1,1})", "0.841344746068543"),
    (
        "besj0({1,1})",
        "error: can only do bessel functions of reals",
    ),
    ("{1,2}>1", "0"),
    ("{1,1}==1", "0"),
    ("{1,0}==1", "1"),
    ("!{0,1}", "error: non-integer passed to boolean operator"),
    ("{0,1}?1:2", "error: non-integer passed to boolean operator"),
    ("sqrt(-1) < 1 ? 1 : 2", "1"),
    ("real(sin(-2)**besj0(-2))", "0.746600318572126"),
    ("abs(log(-2))", "3.21715051171181"),
    ("sqrt(-4)*sqrt(-4)", "-4.0"),
];

/// Where trazo answers differently on purpose: (expression, trazo's answer, why).
const DIFFERENT: &[(&str, &str)] = &[];

fn trazo(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).trim().to_string()
}

/// `{re, im}` or a real, as numbers.
fn parse_value(s: &str) -> Option<(f64, f64, bool)> {
    if let Some(inner) = s.strip_prefix('{').and_then(|s| s.strip_suffix('}')) {
        let (a, b) = inner.split_once(',')?;
        return Some((a.trim().parse().ok()?, b.trim().parse().ok()?, true));
    }
    Some((s.parse().ok()?, 0.0, false))
}

/// Whether trazo's printed answer `ours` is gnuplot's `theirs` to 6 significant digits.
fn agrees(theirs: &str, ours: &str) -> bool {
    if theirs == "NaN" {
        return ours == "NaN";
    }
    if let Some(message) = theirs.strip_prefix("error: ") {
        return ours.starts_with("error: ") && ours.contains(message);
    }
    let integer = !theirs.contains(['.', 'e', '{', 'N']);
    if integer {
        return theirs == ours;
    }
    let (Some(t), Some(o)) = (parse_value(theirs), parse_value(ours)) else {
        return false;
    };
    let size = t.0.hypot(t.1);
    let close = |a: f64, b: f64| (a - b).abs() <= 5e-6 * a.abs() + 1e-14 * size;
    // A real that gnuplot 5.4 prints as `4.0` is `4` in the seed's `%g` (docs/gnuplot.md).
    t.2 == o.2 && close(t.0, o.0) && close(t.1, o.1)
}

/// What `trazo gnuplot -e 'DEFINITIONS; print e'` prints, or `error: message`.
fn ours(dir: &Path, e: &str) -> String {
    let out = trazo(
        dir,
        &["gnuplot", "-e", &format!("{DEFINITIONS}; print {e}")],
    );
    if out.status.success() {
        text(&out.stderr)
    } else {
        let err = text(&out.stderr);
        // `trazo: -e:1: message` then the command and a caret.
        let first = err.lines().next().unwrap_or("");
        let message = first.splitn(3, ": ").nth(2).unwrap_or(first);
        assert_eq!(err.lines().count(), 3, "{e}: {err}");
        assert_eq!(err.matches('^').count(), 1, "{e}: {err}");
        format!("error: {message}")
    }
}

#[test]
fn print_answers_as_gnuplot() {
    let dir = common::scratch("arith-print");
    let mut wrong = Vec::new();
    for (e, theirs) in GNUPLOT {
        let o = ours(&dir, e);
        match DIFFERENT.iter().find(|(d, _)| d == e) {
            Some((_, want)) => assert_eq!(&o, want, "{e}"),
            None if !agrees(theirs, &o) => wrong.push(format!("{e}: gnuplot {theirs}, trazo {o}")),
            None => {}
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    // The print formats themselves: integers in full, reals in the seed's %g, complex values
    // in braces with gnuplot 5.4's `.0`.
    for (e, want) in [
        ("sqrt(-4)", "{0.0, 2.0}"),
        ("log(-1)", "{0.0, 3.14159}"),
        ("(-8)**(1/3.)", "{1.0, 1.73205}"),
        ("1e-9", "1e-09"),
        ("2**62", "4611686018427387904"),
        ("2**63", "9.22337e+18"),
        ("fact(10)", "3628800"),
        ("comb(5,7)", "0"),
        ("(-1)!", "1"),
        ("igamma(100,80)", "0.0171083"),
        // gnuplot 5.4 says "undefined value"; the regularised incomplete beta is 1/2 there.
        ("ibeta(4000,4000,0.5)", "0.5"),
    ] {
        assert_eq!(ours(&dir, e), want, "{e}");
    }
}

#[test]
fn the_table_is_what_gnuplot_prints() {
    if !common::tool("gnuplot") {
        return;
    }
    // One gnuplot reading a pipe: it reports an error and goes on with the next line.
    let script: String = format!("{DEFINITIONS}\n")
        + &GNUPLOT
            .iter()
            .map(|(e, _)| format!("print {e}\n"))
            .collect::<String>();
    let mut child = Command::new("gnuplot")
        .stdin(Stdio::piped())
        .stderr(Stdio::piped())
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(script.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    let mut answers = Vec::new();
    let mut lines = err.lines().map(str::trim).filter(|l| !l.is_empty());
    while let Some(l) = lines.next() {
        if l.starts_with("gnuplot> ") {
            let message = lines
                .find_map(|l| l.strip_prefix("line 0: "))
                .unwrap_or("?");
            answers.push(format!("error: {message}"));
        } else if let Some(message) = l.strip_prefix("line 0: ") {
            // Errors found while evaluating come without the command and caret.
            answers.push(format!("error: {message}"));
        } else {
            answers.push(l.to_string());
        }
    }
    assert_eq!(answers.len(), GNUPLOT.len(), "{err}");
    let mut changed = Vec::new();
    for ((e, stored), now) in GNUPLOT.iter().zip(&answers) {
        if now != stored {
            changed.push(format!("{e}: stored {stored}, gnuplot now {now}"));
        }
    }
    assert!(changed.is_empty(), "{}", changed.join("\n"));
}

/// Points of a gnuplot 5.4 table (`x y type`) or of trazo's seed-format table
/// (`i x=… y=…`): x, y and whether the point is defined.
fn table_points(t: &str) -> Vec<(f64, f64, bool)> {
    t.lines()
        .filter_map(|l| {
            let l = l.trim();
            if let Some(rest) = l.strip_prefix("i x=").or_else(|| l.strip_prefix("u x=")) {
                let (x, y) = rest.split_once(" y=")?;
                return Some((
                    x.parse().ok()?,
                    y.parse().unwrap_or(f64::NAN),
                    l.starts_with('i'),
                ));
            }
            let f: Vec<&str> = l.split_whitespace().collect();
            if f.len() == 3 && !l.starts_with('#') {
                return Some((f[0].parse().ok()?, f[1].parse().ok()?, f[2] == "i"));
            }
            None
        })
        .collect()
}

fn gnuplot_table(plot: &str) -> String {
    let out = Command::new("gnuplot")
        .arg("-e")
        .arg(format!("set samples 200; set table; {plot}"))
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    String::from_utf8_lossy(&out.stdout).to_string()
}

#[test]
fn complex_intermediates_plot_as_gnuplot() {
    let dir = common::scratch("arith-plot");
    let ours_table = |plot: &str| {
        let out = trazo(
            &dir,
            &[
                "gnuplot",
                "-e",
                &format!("set samples 200; set table; {plot}"),
            ],
        );
        assert!(out.status.success(), "{}", text(&out.stderr));
        table_points(&String::from_utf8_lossy(&out.stdout))
    };
    // sin(x) < 0 makes the power complex; its real part is defined everywhere.
    let whole = ours_table("plot [-10:10] real(sin(x)**besj0(x))");
    assert_eq!(whole.len(), 200);
    assert!(whole.iter().all(|p| p.2 && p.1.is_finite()), "{whole:?}");
    // Unwrapped, a point is drawn only where the imaginary part is ~0, as gnuplot does.
    let bare = ours_table("plot [-10:10] sin(x)**besj0(x)");
    let defined = bare.iter().filter(|p| p.2).count();
    assert!(defined > 50 && defined < 150, "{defined}");
    if !common::tool("gnuplot") {
        return;
    }
    for (plot, ours) in [
        ("plot [-10:10] real(sin(x)**besj0(x))", &whole),
        ("plot [-10:10] sin(x)**besj0(x)", &bare),
        (
            "plot [-3:3] abs(log(x)) + imag(sqrt(x))",
            &ours_table("plot [-3:3] abs(log(x)) + imag(sqrt(x))"),
        ),
        (
            "plot [-2:2] (x-0.5)**1.5",
            &ours_table("plot [-2:2] (x-0.5)**1.5"),
        ),
    ] {
        let theirs = table_points(&gnuplot_table(plot));
        assert_eq!(theirs.len(), ours.len(), "{plot}");
        for (t, o) in theirs.iter().zip(ours.iter()) {
            assert_eq!(
                t.2, o.2,
                "{plot}: defined at x = {}? gnuplot {t:?}, trazo {o:?}",
                o.0
            );
            // gnuplot prints whatever was in memory for an undefined point: compare the
            // defined ones.
            if t.2 {
                assert!(
                    (t.0 - o.0).abs() <= 5e-6 * t.0.abs().max(1e-3),
                    "{plot}: {t:?} {o:?}"
                );
                assert!(
                    (t.1 - o.1).abs() <= 5e-6 * t.1.abs().max(1e-5),
                    "{plot}: {t:?} {o:?}"
                );
            }
        }
    }
}

#[test]
fn rand_draws_a_new_value_at_every_sample() {
    let dir = common::scratch("arith-rand");
    let out = trazo(
        &dir,
        &[
            "gnuplot",
            "-e",
            "set samples 50; set table; plot [0:1] rand(0)",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let points = table_points(&String::from_utf8_lossy(&out.stdout));
    assert_eq!(points.len(), 50);
    let mut ys: Vec<f64> = points.iter().map(|p| p.1).collect();
    assert!(ys.iter().all(|y| *y > 0.0 && *y < 1.0), "{ys:?}");
    ys.sort_by(f64::total_cmp);
    ys.dedup();
    assert!(ys.len() > 45, "{ys:?}");
}

#[test]
fn recursion_runs_and_stops_with_gnuplots_message() {
    let dir = common::scratch("arith-recursion");
    let out = trazo(
        &dir,
        &[
            "gnuplot",
            "-e",
            "fact(n) = n<=1 ? 1 : n*fact(n-1); print fact(10)",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(text(&out.stderr), "3628800");
    // 251 nested calls run (as in gnuplot 5.4), one more is gnuplot's error.
    let h = "h(n) = n<=0 ? 0 : 1 + h(n-1)";
    let out = trazo(&dir, &["gnuplot", "-e", &format!("{h}; print h(250)")]);
    assert_eq!(text(&out.stderr), "250");
    for call in ["h(251)", "h(1e9)"] {
        let out = trazo(&dir, &["gnuplot", "-e", &format!("{h}; print {call}")]);
        assert!(!out.status.success());
        let err = text(&out.stderr);
        assert!(
            err.contains("-e:1: recursion depth limit exceeded"),
            "{err}"
        );
        assert!(!err.contains("overflow"), "{err}");
    }
    // An exponential recursion stops at the step limit instead of hanging.
    let started = Instant::now();
    let out = trazo(
        &dir,
        &[
            "gnuplot",
            "-e",
            "fib(n) = n<2 ? n : fib(n-1)+fib(n-2); print fib(60)",
        ],
    );
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("evaluation stopped after"),
        "{}",
        text(&out.stderr)
    );
    eprintln!("fib(60) stopped after {:?}", started.elapsed());
}

#[test]
fn deep_recursion_fits_a_default_thread_stack() {
    // A spawned thread has 2 MiB: the calls live on the heap.
    let worker = std::thread::spawn(|| {
        let mut ctx = trazo::expr::Context::new();
        ctx.define("h(n) = n<=0 ? 0 : 1 + h(n-1)").unwrap();
        ctx.define("g(n) = n<=0 ? 0 : g(n-1) + 0*sin(((((((((((n)))))))))))")
            .unwrap();
        let h = ctx.eval_value("h(250)").unwrap();
        let g = ctx.eval_value("g(250)").unwrap();
        let e = ctx.eval_value("h(100000)").unwrap_err().to_string();
        (h, g, e)
    });
    let (h, g, e) = worker.join().unwrap();
    assert_eq!(h, trazo::expr::Value::Int(250));
    assert_eq!(g, trazo::expr::Value::Real(0.0));
    assert!(e.contains("recursion depth limit exceeded"), "{e}");
}

/// Runs `trazo args`, killing it after `limit`; the output and how long it took.
fn run_with_timeout(args: &[String], limit: Duration) -> (Output, Duration) {
    let started = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > limit {
            child.kill().unwrap();
            panic!("trazo {:?} ran past {limit:?}", &args[..2]);
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    (child.wait_with_output().unwrap(), started.elapsed())
}

fn chain(n: usize) -> String {
    let mut d = vec!["f_0(x)=x".to_string()];
    d.extend((1..=n).map(|i| format!("f_{i}(x)=f_{}(x)+1", i - 1)));
    d.join(";")
}

#[test]
fn thousands_of_chained_definitions_are_quick() {
    let dir = common::scratch("arith-chain");
    let out = dir.join("chain.svg");
    // 5,000 chained definitions (100 KB of -d): gnuplot's recursion limit, said at once.
    let args: Vec<String> = ["plot", "f_5000(x)", "-d", &chain(5000), "-o"]
        .iter()
        .map(|s| s.to_string())
        .chain([out.display().to_string()])
        .collect();
    let (o, took) = run_with_timeout(&args, Duration::from_secs(30));
    eprintln!("5,000 chained definitions: {took:?}");
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(err.contains("recursion depth limit exceeded"), "{err}");
    assert!(
        err.len() < 400,
        "the error quotes the expression, not the definitions: {err}"
    );
    assert!(!out.exists());
    // 240 chained definitions are within the limit: drawn, each level adding 1.
    let args: Vec<String> = [
        "table",
        "f_240(x)",
        "-d",
        &chain(240),
        "--samples",
        "3",
        "--xrange",
        "[0:2]",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let (o, took) = run_with_timeout(&args, Duration::from_secs(30));
    eprintln!("240 chained definitions: {took:?}");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let points = table_points(&String::from_utf8_lossy(&o.stdout));
    assert_eq!(
        points,
        vec![(0.0, 240.0, true), (1.0, 241.0, true), (2.0, 242.0, true)]
    );
}

#[test]
fn nesting_is_limited_not_chain_length() {
    let dir = common::scratch("arith-depth");
    let flat = "x".to_string() + &"+1".repeat(64);
    let out = trazo(
        &dir,
        &["table", &flat, "--samples", "2", "--xrange", "[0:1]"],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let nested = "(".repeat(65) + "x" + &")".repeat(65);
    let out = trazo(
        &dir,
        &["table", &nested, "--samples", "2", "--xrange", "[0:1]"],
    );
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(err.contains("nested deeper than 64"), "{err}");
    // One message line, the expression once, one caret.
    assert_eq!(err.lines().count(), 3, "{err}");
    let quoted = err.lines().nth(1).unwrap();
    assert_eq!(quoted.matches('x').count(), 1, "{err}");
    assert!(quoted.chars().count() < 90, "cut around the column: {err}");
    assert_eq!(err.matches('^').count(), 1, "{err}");
}

/// An evaluation error inside a plot stops the command where gnuplot 5.4's stops (a type
/// error: a real in `?:`, `&&`, `||`, `!`, a complex Bessel argument), while an undefined value
/// (`int(x*1e30)`, a short-circuited real) only leaves undefined points; checked against
/// gnuplot itself when it is installed.
#[test]
fn evaluation_errors_stop_a_plot_where_gnuplots_does() {
    let dir = common::scratch("arith-plot-errors");
    for (plot, error) in [
        (
            "plot [0:1] x ? 1 : 2",
            Some("non-integer passed to boolean operator"),
        ),
        (
            "plot [0:1] (x > 0.2) && x",
            Some("non-integer passed to boolean operator"),
        ),
        (
            "plot [0:1] !x",
            Some("non-integer passed to boolean operator"),
        ),
        (
            "plot [0:1] besj0({1,1}*x)",
            Some("can only do bessel functions of reals"),
        ),
        (
            "splot [0:1] [0:1] x ? y : 1",
            Some("non-integer passed to boolean operator"),
        ),
        ("plot [0:1] x < 2 || x", None),
        ("plot [0:1] int(x*1e30)", None),
        ("plot [0:1] int(x*1e30) > 0 ? 1 : 2", None),
    ] {
        let script = format!("set samples 3; set table; {plot}");
        let out = trazo(&dir, &["gnuplot", "-e", &script]);
        let err = text(&out.stderr);
        match error {
            Some(e) => {
                assert!(!out.status.success(), "{plot}: succeeded");
                assert!(err.contains(e), "{plot}: {err}");
            }
            None => assert!(out.status.success(), "{plot}: {err}"),
        }
        if common::tool("gnuplot") {
            let theirs = Command::new("gnuplot")
                .arg("-e")
                .arg(&script)
                .output()
                .unwrap();
            let their_err = text(&theirs.stderr);
            match error {
                Some(e) => assert!(their_err.contains(e), "gnuplot {plot}: {their_err}"),
                None => assert!(
                    !their_err.contains("line 0:"),
                    "gnuplot {plot}: {their_err}"
                ),
            }
        }
    }
}
