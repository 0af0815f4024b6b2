//! Bad input never crashes: one test per file in `tests/bad_input/`, each checking that the
//! error names the file, the line (or byte offset) and what was expected. Plus a CLI test: a
//! failing `trazo render` exits non-zero with a one-line message and leaves no output file.

use std::path::{Path, PathBuf};
use trazo::model::LoadOptions;
use trazo::scene::load;

fn case(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .join("tests/bad_input")
        .join(name)
}

/// The message for a bad model file, with the corpus folder stripped.
fn model_err(name: &str) -> String {
    let e = load(&case(name), &LoadOptions::default())
        .expect_err("bad input must be refused")
        .to_string();
    strip(&e)
}

fn scene_err(name: &str) -> String {
    let e = trazo::render::scene_file::load_scene(&case(name))
        .expect_err("bad scene must be refused")
        .to_string();
    strip(&e)
}

fn strip(e: &str) -> String {
    let dir = format!("{}/", case("x").parent().unwrap().display());
    let e = e.replace(&dir, "");
    assert!(!e.contains('\n'), "one line: {e}");
    e
}

macro_rules! cases {
    ($($test:ident: $kind:ident($file:literal) == $expected:expr;)*) => {$(
        #[test]
        fn $test() {
            assert_eq!($kind($file), $expected);
        }
    )*};
}

cases! {
    empty_stl: model_err("empty.stl") == "empty.stl: the file is empty: expected an ASCII STL ('solid name') or a binary STL (80-byte header and a triangle count)";
    empty_obj: model_err("empty.obj") == "empty.obj: no faces: expected at least one 'f i j k' line";
    empty_geo: model_err("empty.geo") == "empty.geo: the file is empty: expected a header 'points faces count'";
    obj_without_faces: model_err("no-faces.obj") == "no-faces.obj: no faces: expected at least one 'f i j k' line";
    truncated_ascii_stl: model_err("truncated-ascii.stl") == "truncated-ascii.stl:5: unexpected end of file: expected 'vertex x y z' or 'endloop'";
    binary_stl_count_mismatch: model_err("count-mismatch.stl") == "count-mismatch.stl: binary STL: the header says 2 triangles, which take 184 bytes, but the file has 134 bytes";
    binary_stl_gigabyte_count: model_err("huge-count.stl") == "huge-count.stl: binary STL: the header says 4294967295 triangles, which take 214748364834 bytes, but the file has 134 bytes";
    binary_stl_short_header: model_err("short-header.stl") == "short-header.stl: binary STL: expected at least 84 bytes (80-byte header and triangle count), found 40";
    binary_stl_nan: model_err("nan-binary.stl") == "nan-binary.stl: binary STL: triangle 1 (byte offset 108): vertex 2 is not finite; expected three finite numbers";
    binary_stl_collinear: model_err("collinear-binary.stl") == "collinear-binary.stl: binary STL: triangle 2 (byte offset 134): degenerate, its vertices are collinear";
    ascii_stl_inf: model_err("inf-ascii.stl") == "inf-ascii.stl:5: 'inf' is not a finite number";
    ascii_stl_two_vertices: model_err("two-vertices.stl") == "two-vertices.stl:6: expected 3 vertices in the loop, found 2";
    ascii_stl_repeated_vertex: model_err("repeated-vertex.stl") == "repeated-vertex.stl:2: facet: fewer than 3 distinct vertices";
    ascii_stl_non_utf8: model_err("non-utf8.stl") == "non-utf8.stl:4: the file is not UTF-8 text";
    obj_non_utf8: model_err("non-utf8.obj") == "non-utf8.obj:4: the file is not UTF-8 text";
    geo_non_utf8: model_err("non-utf8.geo") == "non-utf8.geo:3: the file is not UTF-8 text";
    obj_index_out_of_range: model_err("index-out-of-range.obj") == "index-out-of-range.obj:4: vertex index 4 is out of range; expected 1 to 3 or -1 to -3";
    obj_negative_index_out_of_range: model_err("negative-out-of-range.obj") == "negative-out-of-range.obj:4: vertex index -4 is out of range; expected 1 to 3 or -1 to -3";
    obj_index_zero: model_err("index-zero.obj") == "index-zero.obj:4: vertex index 0 is out of range; expected 1 to 3 or -1 to -3";
    obj_nan: model_err("nan.obj") == "nan.obj:2: 'nan' is not a finite number";
    obj_overflowing_number: model_err("overflow.obj") == "overflow.obj:3: '1e999' is not a finite number";
    obj_collinear_face: model_err("collinear.obj") == "collinear.obj:4: face 1: degenerate, its vertices are collinear";
    obj_repeated_vertex: model_err("repeated-vertex.obj") == "repeated-vertex.obj:4: face 1: fewer than 3 distinct vertices";
    obj_two_vertex_face: model_err("two-vertex-face.obj") == "two-vertex-face.obj:3: a face needs at least 3 vertices, found 2";
    obj_short_vertex: model_err("short-vertex.obj") == "short-vertex.obj:2: expected 'v x y z' (3 coordinates, optionally w or r g b), found 2 numbers";
    obj_bad_index: model_err("bad-index.obj") == "bad-index.obj:4: 'x' is not a face vertex; expected an integer index i, i/t, i//n or i/t/n";
    geo_truncated: model_err("truncated.geo") == "truncated.geo:5: unexpected end of file: expected face 2 of 2 ('n i1 … in')";
    geo_wrong_count: model_err("wrong-count.geo") == "wrong-count.geo:6: face 1: the count says 4 vertices but 3 indices follow";
    geo_index_out_of_range: model_err("index-out-of-range.geo") == "index-out-of-range.geo:5: face 1: index 9 is out of range; expected 1 to 3";
    geo_nan: model_err("nan.geo") == "nan.geo:4: 'nan' is not a finite number";
    geo_collinear: model_err("collinear.geo") == "collinear.geo:5: face 1: degenerate, its vertices are collinear";
    geo_gigabyte_count: model_err("huge-count.geo") == "huge-count.geo:1: header asks for 99999999999 points; the limit is 10000000";
    scene_unknown_field: scene_err("unknown-field.json") == "unknown-field.json:2: column 10: unknown field `colour`, expected one of `models`, `camera`, `rotate`, `page`, `hidden`, `cull`";
    scene_wrong_type: scene_err("wrong-type.json") == "wrong-type.json:2: column 14: invalid type: string \"yes\", expected a boolean";
    scene_truncated: scene_err("truncated.json") == "truncated.json:2: column 0: EOF while parsing a list";
    scene_inline_index_out_of_range: scene_err("inline-out-of-range.json") == "inline-out-of-range.json: models[0]: invalid mesh: faces[0] uses vertex index 7, but there are 3 vertices (indices start at 0)";
    scene_missing_model_file: scene_err("missing-file.json") == "missing-file.json: models[0]: missing.stl: No such file or directory (os error 2)";
    scene_bad_model_file: scene_err("bad-model-file.json") == "nan.obj:2: 'nan' is not a finite number";
    scene_bad_preset: scene_err("bad-preset.json") == "bad-preset.json: camera: invalid view: 'sideways': expected one of front, top, side, isometric, dimetric, trimetric, cavalier, cabinet, perspective, perspective1, perspective2, perspective3";
    // Nesting stops at the first level the schema does not allow (no recursion at all).
    scene_deeply_nested: scene_err("deep.json") == "deep.json:1: column 3: invalid type: sequence, expected path string";
}

#[test]
fn deeply_nested_expression() {
    let text = std::fs::read_to_string(case("deep.expr")).unwrap();
    let e = trazo::expr::Context::new()
        .compile(text.trim(), &["x"])
        .expect_err("too deep");
    let trazo::Error::Expression {
        column, message, ..
    } = &e
    else {
        panic!("{e}");
    };
    assert!(message.contains("deep"), "{message}");
    assert!(*column > 1 && *column < 400, "{column}");
}

#[test]
fn skip_degenerate_loads_what_is_left() {
    let options = LoadOptions::default().with_skip_degenerate(true);
    let models = load(&case("collinear-binary.stl"), &options).unwrap();
    assert_eq!(models[0].mesh.faces().len(), 1);
}

#[test]
fn limits_are_options() {
    let small = LoadOptions::default().with_max_counts(2, 10);
    let e = load(&case("nan.obj"), &small).unwrap_err().to_string();
    assert!(strip(&e).starts_with("nan.obj:2: 'nan'"), "{e}");
    let e = load(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap()
            .join("fixtures/teapot.obj"),
        &small,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.ends_with("teapot.obj:5: more than 2 vertices (the limit)"),
        "{e}"
    );
    let tiny = LoadOptions::default().with_max_bytes(10);
    let e = load(&case("nan.obj"), &tiny).unwrap_err().to_string();
    assert!(
        e.ends_with("nan.obj: the file is larger than the limit of 10 bytes"),
        "{e}"
    );
}

/// The CLI on bad input: non-zero exit, one line on stderr, no backtrace, no output file.
#[test]
fn cli_errors_are_one_line_and_leave_no_file() {
    let dir = std::env::temp_dir().join(format!("trazo-bad-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for input in [
        "count-mismatch.stl",
        "nan.obj",
        "truncated.geo",
        "unknown-field.json",
        "empty.stl",
    ] {
        let out = dir.join("out.svg");
        let run = std::process::Command::new(env!("CARGO_BIN_EXE_trazo"))
            .arg("render")
            .arg(case(input))
            .arg("-o")
            .arg(&out)
            .env("RUST_BACKTRACE", "1")
            .output()
            .unwrap();
        assert!(!run.status.success(), "{input}");
        let stderr = String::from_utf8(run.stderr).unwrap();
        assert_eq!(stderr.lines().count(), 1, "{input}: {stderr}");
        assert!(
            stderr.starts_with("trazo: ") && stderr.contains(input),
            "{stderr}"
        );
        assert!(
            !stderr.contains("backtrace") && !stderr.contains("panicked"),
            "{stderr}"
        );
        assert!(run.stdout.is_empty());
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            0,
            "{input}: nothing written"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Options with a fixed set of values list them in `--help`, and a wrong one is a one-line
/// usage error (exit 2) that names the option and every value it takes.
#[test]
fn enumerated_options_list_their_values() {
    let trazo = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_trazo"))
            .args(args)
            .output()
            .unwrap()
    };
    let help = String::from_utf8(trazo(&["render", "--help"]).stdout).unwrap();
    for value in [
        "- remove:",
        "- dashed:",
        "- none:",
        "- features:",
        "perspective2",
    ] {
        assert!(help.contains(value), "render --help lists {value}:\n{help}");
    }
    let cases: [(&[&str], &str); 6] = [
        (
            &["render", "m.geo", "--hidden", "maybe"],
            "invalid value 'maybe' for '--hidden <HIDDEN>'; possible values: remove, dashed, none",
        ),
        (
            &["render", "m.geo", "--view", "sideways"],
            "possible values: front, top, side, isometric, dimetric, trimetric, cavalier, cabinet, perspective, perspective1, perspective2",
        ),
        (
            &["plot", "x", "--aspect", "square"],
            "'--aspect <ASPECT>'; possible values: fill, equal",
        ),
        (
            &["splot", "x*y", "--units", "ft"],
            "'--units <UNITS>'; possible values: mm, cm, m, in",
        ),
        (
            &["splot", "x*y", "--contour", "sideways"],
            "'--contour [<CONTOUR>]'; possible values: base, surface, both",
        ),
        (&["render"], "required arguments were not provided: <MODEL>"),
    ];
    for (args, expected) in cases {
        let run = trazo(args);
        let stderr = String::from_utf8(run.stderr).unwrap();
        assert_eq!(run.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: one line: {stderr}");
        assert!(stderr.starts_with("trazo: "), "{stderr}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
    // Views stay case-insensitive, and the old alias still reads.
    let out = std::env::temp_dir().join(format!("trazo-view-case-{}.svg", std::process::id()));
    let cube = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/cube.geo");
    for view in ["ISOMETRIC", "perspective3"] {
        let run = trazo(&["render", cube, "--view", view, "-o", out.to_str().unwrap()]);
        assert!(
            run.status.success(),
            "{view}: {}",
            String::from_utf8_lossy(&run.stderr)
        );
    }
    std::fs::remove_file(&out).unwrap();
}
