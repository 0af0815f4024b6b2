//! Tests of the whole module: the seed's examples, errors, limits, threads, properties.

use super::Rng;
use super::*;
use crate::error::Error;
use proptest::prelude::*;
use std::f64::consts::PI;

fn seed_context() -> Context {
    let mut ctx = Context::new();
    // The seed's examples of user-defined constants and functions, verbatim.
    for line in [
        "w = 2",
        "q = floor(tan(pi/2 - 0.1))",
        "f(x) = sin(w*x)",
        "sinc(x) = sin(pi*x)/(pi*x)",
        "delta(t) = (t == 0)",
        "ramp(t) = (t > 0) ? t : 0",
        "min(a,b) = (a < b) ? a : b",
        "comb(n,k) = n!/(k!*(n-k)!)",
        "len3d(x,y,z) = sqrt(x*x+y*y+z*z)",
    ] {
        ctx.define(line).unwrap();
    }
    ctx
}

fn value(ctx: &Context, text: &str) -> f64 {
    ctx.compile(text, &[]).unwrap().eval(&[])
}

fn expression_error(r: crate::Result<impl std::fmt::Debug>) -> (usize, String) {
    match r {
        Err(Error::Expression {
            column, message, ..
        }) => (column, message),
        other => panic!("expected an expression error, got {other:?}"),
    }
}

#[test]
fn seed_examples_evaluate() {
    let ctx = seed_context();
    assert_eq!(ctx.variable("w"), Some(2.0));
    assert_eq!(ctx.variable("q"), Some(9.0)); // tan(1.4708) = 9.9666
    assert_eq!(value(&ctx, "f(1.5)"), 3.0f64.sin());
    assert!((value(&ctx, "sinc(0.5)") - 2.0 / PI).abs() < 1e-15);
    assert_eq!(value(&ctx, "delta(0)"), 1.0);
    assert_eq!(value(&ctx, "delta(0.5)"), 0.0);
    assert_eq!(value(&ctx, "ramp(-1)"), 0.0);
    assert_eq!(value(&ctx, "ramp(2.5)"), 2.5);
    assert_eq!(value(&ctx, "min(3, 2)"), 2.0);
    assert_eq!(value(&ctx, "min(-3, 2)"), -3.0);
    assert_eq!(value(&ctx, "comb(5,2)"), 10.0);
    assert_eq!(value(&ctx, "comb(10,3)"), 120.0);
    assert_eq!(value(&ctx, "len3d(1,2,2)"), 3.0);
    let t = ctx.compile("t**2", &["t"]).unwrap();
    assert_eq!(t.eval(&[3.0]), 9.0);
    let s = ctx.compile("x * y", &["x", "y"]).unwrap();
    assert_eq!(s.eval(&[3.0, 4.0]), 12.0);
    // The seed's `print` examples.
    let mut ctx = ctx;
    assert_eq!(format_g(ctx.eval("cos(pi/4)").unwrap(), 6), "0.707107");
    let v = ctx.eval("exp(-0.5*(1.96)**2)/sqrt(2*pi)").unwrap();
    assert_eq!(format_g(v, 6), "0.0584409");
}

#[test]
fn seed_table_is_reproduced() {
    // gnuplot> set samples 10; set term table; plot [0:pi] sin(x)
    let expected = "Curve 0, 10 points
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
    let ctx = Context::new();
    let f = ctx.compile("sin(x)", &["x"]).unwrap();
    let pi = ctx.variable("pi").unwrap();
    let points = sample(|x| f.eval(&[x]), 0.0, pi, 10).unwrap();
    assert_eq!(table(0, &points, DEFAULT_ZERO), expected);
    // The last y really is 1.22465e-16: only the zero threshold makes it print as 0.
    assert_eq!(format_g(points[9].1, 6), "1.22465e-16");
}

#[test]
fn operators_and_precedence_evaluate_like_gnuplot() {
    let ctx = seed_context();
    let cases: &[(&str, f64)] = &[
        ("-2**2", -4.0),
        ("2**3**2", 512.0),
        ("2**-1", 0.5),
        ("(-2)**2", 4.0),
        ("-3!", -6.0),
        ("2**3!", 64.0),
        ("3!!", 720.0),
        ("1+2*3", 7.0),
        ("10-4-3", 3.0),
        ("2*3%4", 2.0),
        ("-7 % 3", -1.0),
        ("1/2", 0.0), // integer division, as gnuplot
        ("1/2.", 0.5),
        ("7/2*2", 6.0),
        ("-7/2", -3.0),
        ("floor(3.5)/2", 1.0),
        ("ceil(2.1)/2", 1.0),
        ("int(-2.7)/2", -1.0),
        ("2**-2", 0.25),
        ("5!/2", 60.0),
        ("(-1)!", 1.0),
        ("comb(5,7)", 0.0),
        ("comb(5,2)", 10.0),
        ("2**62", 4_611_686_018_427_387_904.0),
        ("2**63", 9_223_372_036_854_775_808.0),
        ("3000000000*3000000000", 9e18),
        ("1 < 2 == 1", 1.0),
        ("2 > 1 && 3 > 4", 0.0),
        ("0 || 2", 1.0),
        ("!0", 1.0),
        ("!5", 0.0),
        ("!!5", 1.0),
        ("1 ? 2 : 3", 2.0),
        ("0 ? 2 : 0 ? 3 : 4", 4.0),
        ("1 != 1", 0.0),
        ("2 <= 2", 1.0),
        ("2 >= 3", 0.0),
        ("pi", PI),
        (".5e1", 5.0),
    ];
    for (text, want) in cases {
        let got = value(&ctx, text);
        assert!((got - want).abs() < 1e-14, "{text} = {got}, want {want}");
    }
}

#[test]
fn short_circuit_does_not_evaluate_the_other_side() {
    let ctx = Context::new();
    let f = ctx
        .compile("(x > 0 && rand(0) > 2) + (x > 0 || rand(0) > 2)", &["x"])
        .unwrap();
    // With x <= 0 the first rand is skipped; the second is evaluated: one draw.
    let mut rng = Rng::default();
    assert_eq!(f.eval_with(&[-1.0], &mut rng), 0.0);
    let mut one = Rng::default();
    one.rand(0.0);
    assert_eq!(rng, one);
    // Ternaries pick one branch only.
    let g = ctx.compile("x != 0 ? rand(0) : 5", &["x"]).unwrap();
    let mut rng = Rng::default();
    assert_eq!(g.eval_with(&[0.0], &mut rng), 5.0);
    assert_eq!(rng, Rng::default());
}

#[test]
fn reals_are_rejected_where_gnuplot_wants_integers() {
    let ctx = Context::new();
    for (text, message) in [
        ("7.5 % 2", "non-integer operand for %"),
        ("0.5!", "factorial (!) argument must be an integer"),
    ] {
        let (_, m) = expression_error(ctx.compile(text, &[]));
        assert_eq!(m, message, "{text}");
    }
    let (_, m) = expression_error(ctx.compile("x % 2", &["x"]));
    assert_eq!(m, "non-integer operand for %");
}

#[test]
fn integer_constants_stay_integers() {
    let mut ctx = Context::new();
    ctx.define_all("n = 7; r = 7.0; h = n/2").unwrap();
    assert_eq!(value(&ctx, "n/2"), 3.0);
    assert_eq!(value(&ctx, "r/2"), 3.5);
    assert_eq!(value(&ctx, "h"), 3.0);
    assert!(ctx.compile("n/2", &[]).unwrap().is_integer());
    assert!(!ctx.compile("r/2", &[]).unwrap().is_integer());
    // Plot variables are real.
    let f = ctx.compile("1/2*x", &["x"]).unwrap();
    assert_eq!(f.eval(&[3.0]), 0.0);
    let g = ctx.compile("x/2", &["x"]).unwrap();
    assert_eq!(g.eval(&[3.0]), 1.5);
}

#[test]
fn non_finite_results_are_values_not_errors() {
    let ctx = Context::new();
    assert!(value(&ctx, "sqrt(-1)").is_nan());
    assert!(value(&ctx, "log(0)").is_nan(), "gnuplot: undefined value");
    // Division by zero is gnuplot's undefined value, real or integer.
    assert!(value(&ctx, "1./0").is_nan());
    assert!(value(&ctx, "1/0").is_nan());
    let f = ctx.compile("1/x", &["x"]).unwrap();
    assert!(f.eval(&[0.0]).is_nan());
    assert!(value(&ctx, "int(1e30)").is_nan());
    assert!(f.eval(&[]).is_nan()); // wrong argument count: NaN, no panic
                                   // gnuplot compares the real part of sqrt(-1) = {0, 1}: the condition is true.
    let g = ctx.compile("sqrt(x) < 1 ? 1 : 2", &["x"]).unwrap();
    assert_eq!(g.eval(&[-1.0]), 1.0);
}

#[test]
fn constants_fold_and_functions_inline() {
    let mut ctx = seed_context();
    // Everything constant folds to one instruction.
    assert_eq!(ctx.compile("comb(5,2) * sin(pi/6)", &[]).unwrap().len(), 1);
    // f(x) = sin(w*x): w folds in, x is substituted: load, const, mul, sin.
    assert_eq!(ctx.compile("f(x)", &["x"]).unwrap().len(), 4);
    // A non-trivial argument is evaluated once, into a slot.
    ctx.define("sq(a) = a*a").unwrap();
    let c = ctx.compile("sq(rand(0))", &[]).unwrap();
    let mut rng = Rng::default();
    let v = c.eval_with(&[], &mut rng);
    let mut r2 = Rng::default();
    let r = r2.rand(0.0);
    assert_eq!(v, r * r);
    assert_eq!(rng, r2);
    // Compiled programs capture constants.
    let before = ctx.compile("w", &[]).unwrap();
    ctx.define("w = 3").unwrap();
    assert_eq!(before.eval(&[]), 2.0);
    assert_eq!(value(&ctx, "f(1)"), 3.0f64.sin());
}

#[test]
fn errors_point_at_the_column() {
    let mut ctx = seed_context();
    let (c, m) = expression_error(ctx.compile("sin(x", &["x"]));
    assert_eq!(c, 6, "{m}");
    let (c, m) = expression_error(ctx.compile("2 + foo(1)", &[]));
    assert_eq!((c, m.as_str()), (5, "unknown function `foo`"));
    let (c, m) = expression_error(ctx.compile("sin(1,2)", &[]));
    assert_eq!(c, 1);
    assert_eq!(m, "wrong number of arguments to `sin`: expected 1, got 2");
    let (c, m) = expression_error(ctx.compile("comb(1)", &[]));
    assert_eq!((c, m.contains("expected 2, got 1")), (1, true));
    let (c, m) = expression_error(ctx.compile("x + zz", &["x"]));
    assert_eq!((c, m.as_str()), (5, "unknown variable `zz`"));
    let (c, m) = expression_error(ctx.compile("1 2", &[]));
    assert_eq!((c, m.contains("unexpected")), (3, true));
    let (c, m) = expression_error(ctx.compile("", &[]));
    assert_eq!((c, m.as_str()), (1, "empty expression"));
    let (_, m) = expression_error(ctx.compile("sin + 1", &[]));
    assert!(m.contains("is a function"), "{m}");
    // An unknown name inside a function body is reported in its definition.
    ctx.define("g(x) = x + nope").unwrap();
    match ctx.compile("g(1)", &[]) {
        Err(Error::Expression {
            expression, column, ..
        }) => assert_eq!((expression.as_str(), column), ("g(x) = x + nope", 12)),
        other => panic!("{other:?}"),
    }
    // define_all columns count from the start of the whole text.
    let (c, _) = expression_error(ctx.define_all("a = 1; b = (2"));
    assert_eq!(c, 14);
    assert_eq!(ctx.variable("a"), Some(1.0));
    // Definition errors.
    let (c, _) = expression_error(ctx.define("h(x,x) = 1"));
    assert_eq!(c, 5);
    let (c, m) = expression_error(ctx.define("h(a,b,c,d,e,f) = 1"));
    assert_eq!((c, m.contains("at most 5")), (13, true));
    assert!(ctx.define("h(a,b,c,d,e) = a+b+c+d+e").is_ok());
    let (c, m) = expression_error(ctx.define("sin(x) = 1"));
    assert_eq!((c, m.contains("built-in")), (1, true));
    let (_, m) = expression_error(ctx.define("z = 1/0"));
    assert!(m.contains("finite"), "{m}");
    let (c, _) = expression_error(ctx.define("3 = x"));
    assert_eq!(c, 1);
    assert!(ctx.compile("x", &["x", "x"]).is_err());
}

#[test]
fn error_display_has_a_caret() {
    let ctx = Context::new();
    let e = ctx.compile("sin(x", &["x"]).unwrap_err().to_string();
    assert!(e.ends_with("at column 6\n  sin(x\n       ^"), "{e}");
}

#[test]
fn recursion_runs_like_gnuplot() {
    let mut ctx = Context::new();
    ctx.define("fact(n) = n <= 0 ? 1 : n * fact(n-1)").unwrap();
    assert_eq!(ctx.eval_value("fact(10)").unwrap(), Value::Int(3_628_800));
    assert_eq!(
        format_value(ctx.eval_value("fact(25.)").unwrap()),
        "1.55112e+25"
    );
    ctx.define("a(x) = b(x) + 1").unwrap(); // b not yet defined: allowed
    ctx.define("b(x) = x * 2").unwrap();
    assert_eq!(value(&ctx, "a(3)"), 7.0);
    // Mutual recursion without end: gnuplot's message, never a stack overflow.
    ctx.define("b(x) = a(x) * 2").unwrap();
    let (c, m) = expression_error(ctx.eval_value("a(1)"));
    assert_eq!((c, m.as_str()), (1, "recursion depth limit exceeded"));
    // In a plot the point is undefined.
    assert!(ctx.compile("a(x)", &["x"]).unwrap().eval(&[1.0]).is_nan());
}

#[test]
fn nesting_and_size_limits() {
    let ctx = Context::new();
    let deep = "(".repeat(10_000) + "x" + &")".repeat(10_000);
    let (_, m) = expression_error(ctx.compile(&deep, &["x"]));
    assert!(m.contains("nested deeper than 64"), "{m}");
    // A flat chain is not nesting: 65 terms are fine, only a very long chain is refused.
    let flat = "x".to_string() + &"+1".repeat(64);
    assert_eq!(ctx.compile(&flat, &["x"]).unwrap().eval(&[0.0]), 64.0);
    let flat = "x".to_string() + &"+1".repeat(10_000);
    let (_, m) = expression_error(ctx.compile(&flat, &["x"]));
    assert!(m.contains("more than 1024 operations deep"), "{m}");
    // 65 nested parentheses are refused.
    let deep = "(".repeat(65) + "x" + &")".repeat(65);
    let (c, m) = expression_error(ctx.compile(&deep, &["x"]));
    assert!(m.contains("nested deeper than 64"), "{m}");
    assert!(c <= 65, "{c}");
    let ctx = Context::with_options(Options::default().with_max_depth(8));
    assert!(ctx.compile("((((((x))))))", &["x"]).is_ok());
    assert!(ctx.compile("((((((((((x))))))))))", &["x"]).is_err());
    // Doubling definitions hit the node limit instead of exhausting memory.
    let mut ctx = Context::with_options(Options::default().with_max_nodes(10_000));
    ctx.define("d0(x) = sin(x)").unwrap();
    for i in 1..30 {
        ctx.define(&format!("d{i}(x) = d{p}(x) + d{p}(x + 1)", p = i - 1))
            .unwrap();
    }
    let (_, m) = expression_error(ctx.compile("d29(x)", &["x"]));
    assert!(m.contains("more than 10000 nodes"), "{m}");
    assert!(ctx.compile("d5(x)", &["x"]).is_ok());
}

#[test]
fn deepest_accepted_inputs_fit_a_small_thread_stack() {
    let worker = std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(|| {
            let mut ctx = Context::new();
            let text = "sin(".repeat(31) + "(((x)))" + &")".repeat(31);
            assert!(ctx.compile(&text, &["x"]).is_ok());
            let text = "(".repeat(63) + "x" + &")".repeat(63);
            assert!(ctx.compile(&text, &["x"]).is_ok());
            // Functions whose expansion nests close to 4 * 64 levels.
            let body = "x".to_string() + &"+x*1".repeat(50);
            ctx.define(&format!("e0(x) = {body}")).unwrap();
            let tail = "+x*1".repeat(50);
            for i in 1..4 {
                ctx.define(&format!("e{i}(x) = e{p}(x){tail}", p = i - 1))
                    .unwrap();
            }
            let c = ctx.compile(&format!("e3(x){tail}"), &["x"]).unwrap();
            assert_eq!(c.eval(&[1.0]), 251.0);
            // One more function level goes past the expanded limit: an error, not an overflow.
            let long = "+x*1".repeat(60);
            ctx.define(&format!("g0(x) = x{long}")).unwrap();
            for i in 1..6 {
                ctx.define(&format!("g{i}(x) = g{p}(x){long}", p = i - 1))
                    .unwrap();
            }
            // Past the inlining limit the value program runs it (no inlining, no deep stack).
            let c = ctx.compile("g5(x)", &["x"]).unwrap();
            assert!(!c.is_fast());
            assert_eq!(c.eval(&[1.0]), 361.0);
            // The longest flat chain the parser takes, compiled and evaluated here too.
            let sum = "x".to_string() + &"+1".repeat(1022);
            let c = ctx.compile(&sum, &["x"]).unwrap();
            assert_eq!(c.eval(&[0.5]), 1022.5);
            // gnuplot's recursion limit, reached on the heap: 251 nested calls run.
            ctx.define("h(n) = n <= 0 ? 0 : 1 + h(n - 1)").unwrap();
            assert_eq!(
                ctx.eval_value("h(250)").unwrap(),
                crate::expr::Value::Int(250)
            );
            let (_, m) = expression_error(ctx.eval_value("h(251)"));
            assert_eq!(m, "recursion depth limit exceeded");
        })
        .unwrap();
    assert!(worker.join().is_ok());
}

#[test]
fn compiled_is_send_sync_and_thread_count_independent() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Compiled>();
    use rayon::prelude::*;
    let ctx = Context::new();
    let f = ctx.compile("x + rand(0)", &["x"]).unwrap();
    assert!(f.uses_rand());
    let run = |threads: usize| -> Vec<f64> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            (0..2000u64)
                .into_par_iter()
                .map(|i| f.eval_with(&[i as f64], &mut Rng::stream(i)))
                .collect()
        })
    };
    let one = run(1);
    assert_eq!(one, run(3));
    assert!(one.windows(2).any(|w| (w[1] - w[0] - 1.0).abs() > 1e-6));
    // eval is pure.
    assert_eq!(f.eval(&[1.0]), f.eval(&[1.0]));
}

/// Random expression text over x, y and a few user functions.
fn arb_expr() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        Just("x".to_string()),
        Just("y".to_string()),
        Just("pi".to_string()),
        (0u32..20).prop_map(|n| n.to_string()),
        (0.0f64..10.0).prop_map(|v| format!("{v:?}")),
    ];
    leaf.prop_recursive(6, 48, 3, |inner| {
        let ops = [
            "+", "-", "*", "/", "%", "**", "<", "<=", ">", ">=", "==", "!=", "&&", "||",
        ];
        prop_oneof![
            // `%` and the boolean operators take integers only (an error otherwise, tested
            // elsewhere).
            (inner.clone(), 0..ops.len(), inner.clone()).prop_map(move |(a, o, b)| match ops[o] {
                op @ ("%" | "&&" | "||") => format!("(floor({a}) {op} floor({b}))"),
                op => format!("{a} {op} {b}"),
            }),
            inner.clone().prop_map(|a| format!("-{a}")),
            inner.clone().prop_map(|a| format!("(!floor({a}))")),
            inner.clone().prop_map(|a| format!("(floor({a}))!")),
            inner.clone().prop_map(|a| format!("({a})")),
            (inner.clone(), inner.clone(), inner.clone())
                // Both branches real: the compiler types `?:` statically (an integer only when
                // both branches are), the tree walker by the branch taken.
                .prop_map(|(c, a, b)| format!("(floor({c}) ? ({a})*1.0 : ({b})*1.0)")),
            (0..6usize, inner.clone()).prop_map(|(k, a)| {
                let f = ["sin", "sqrt", "log", "floor", "sq", "rand"][k];
                format!("{f}({a})")
            }),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("hyp({a}, {b})")),
            (inner.clone(), inner).prop_map(|(a, b)| format!("atan2({a}, {b})")),
        ]
    })
}

fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// The same point of a plot: equal, or both undefined (NaN and ±inf are all undefined points;
/// gnuplot's `x/0.` is undefined where the fast program carries inf).
fn same_point(a: f64, b: f64) -> bool {
    same(a, b) || (!a.is_finite() && !b.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn compiled_equals_tree_walker(text in arb_expr(), x in -5.0f64..5.0, y in -5.0f64..5.0) {
        let mut ctx = Context::new();
        ctx.define_all("sq(a) = a*a; hyp(a, b) = sqrt(sq(a) + sq(b))").unwrap();
        let e = ctx.parse(&text).unwrap();
        // `%` of a real (`x * floor(x) % 2`) is refused when compiled, as gnuplot refuses it.
        let c = match ctx.compile(&text, &["x", "y"]) {
            Ok(c) => c,
            Err(err) => {
                prop_assert!(err.to_string().contains("non-integer operand for %"), "{text}: {err}");
                return Ok(());
            }
        };
        let mut r1 = Rng::default();
        let mut r2 = Rng::default();
        let want = ctx.interpret(&e, &["x", "y"], &[x, y], &mut r1).unwrap();
        let mut r3 = Rng::default();
        let got = c.eval_with(&[x, y], &mut r2);
        // The value program is gnuplot's answer; the fast path must give the same.
        let gnuplot = c.eval_value(&[x, y], &mut r3).map_or(f64::NAN, |v| v.to_plot(DEFAULT_ZERO));
        prop_assert!(same_point(got, gnuplot), "{text}: compiled {got}, value program {gnuplot}");
        prop_assert_eq!(r2, r3);
        // The real-only tree walker agrees where it is defined (it has no complex values:
        // `floor(log(-4))` is NaN there and 1 in gnuplot).
        if !want.is_nan() {
            prop_assert!(same(got, want), "{text}: compiled {got}, tree {want}");
            prop_assert_eq!(r1, r2);
        }
        // Printing the tree and parsing it back gives the same value.
        let reparsed = ctx.compile(&e.to_string(), &["x", "y"]).unwrap();
        prop_assert!(same(reparsed.eval(&[x, y]), c.eval(&[x, y])), "{}", e);
    }
}

#[test]
fn long_texts_are_quoted_around_the_error() {
    let mut ctx = Context::new();
    let text = "a1=1;".repeat(2000) + "b=q+1;" + &"a2=2;".repeat(2000);
    let shown = ctx.define_all(&text).unwrap_err().to_string();
    let lines: Vec<&str> = shown.lines().collect();
    assert_eq!(lines.len(), 3, "{shown}");
    assert!(
        lines[0].starts_with("unknown variable `q` at column 10003"),
        "{shown}"
    );
    assert!(shown.len() < 300, "{shown}");
    let quoted: Vec<char> = lines[1].chars().collect();
    let caret = lines[2].chars().position(|c| c == '^').unwrap();
    assert_eq!(quoted[caret], 'q', "{shown}");
    assert!(
        lines[1].starts_with("  …") && lines[1].ends_with('…'),
        "{shown}"
    );
    // Short texts are quoted whole.
    let shown = ctx.define_all("b = q").unwrap_err().to_string();
    assert!(shown.ends_with("\n  b = q\n      ^"), "{shown}");
}
