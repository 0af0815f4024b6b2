//! `trazo render MODEL --dump-scene` prints a scene file that renders the same SVG bytes as the
//! command line it came from; STL and OBJ triangle meshes draw their feature edges.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;
use trazo::model::LoadOptions;
use trazo::render::{render, HiddenMode, RenderOptions};
use trazo::scene::load;
use trazo::scene::{EdgeSelection, Scene};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .join("fixtures")
        .join(name)
}

fn trazo(args: &[OsString]) -> Vec<u8> {
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn os(items: &[&str]) -> Vec<OsString> {
    items.iter().map(OsString::from).collect()
}

#[test]
fn dumped_scene_renders_byte_identical_svg() {
    let dir = std::env::temp_dir().join(format!("trazo-dump-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (model, extra) in [
        (
            "bracket.stl",
            &["--view", "dimetric", "--hidden", "dashed"][..],
        ),
        (
            "teapot.obj",
            &["--rotate-z", "33.3", "--weld", "0.0001"][..],
        ),
        (
            "cube.geo",
            &["--edges", "features", "--crease", "20", "--cull"][..],
        ),
    ] {
        let mut args = os(&["render"]);
        args.push(fixture(model).into_os_string());
        args.extend(os(extra));
        args.extend(os(&["--page", "A5", "--landscape", "-o", "-"]));
        let direct = trazo(&args);
        args.extend(os(&["--dump-scene"]));
        let json = trazo(&args);
        let scene = dir.join(format!("{model}.json"));
        std::fs::write(&scene, &json).unwrap();
        let mut again = os(&["render"]);
        again.push(scene.into_os_string());
        again.extend(os(&["-o", "-"]));
        let via_json = trazo(&again);
        assert!(direct.starts_with(b"<?xml"), "{model}");
        assert_eq!(
            String::from_utf8(direct).unwrap(),
            String::from_utf8(via_json).unwrap(),
            "{model}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn stl_cubes_show_twelve_edges_not_their_diagonals() {
    for name in ["cube-ascii.stl", "cube-binary.stl"] {
        let models = load(&fixture(name), &LoadOptions::default()).unwrap();
        assert_eq!(models.len(), 1);
        assert_eq!(models[0].edges, EdgeSelection::FEATURES);
        assert!(models[0].closed());
        assert_eq!(models[0].mesh.vertices().len(), 8, "welded");
        let scene = Scene {
            models,
            lines: Vec::new(),
        };
        // Turned a little off the exact isometric view, where hidden edges project exactly onto
        // visible ones (a degenerate coincidence for the splitter).
        let options = RenderOptions::default().with_rotation([0.0, 0.0, 20.0]);
        let wire = render(&scene, &options.clone().with_hidden(HiddenMode::None)).unwrap();
        assert_eq!(wire.stats.edges, 12, "{name}: no diagonals");
        assert_eq!(wire.drawing.segment_count(), 12);
        let hidden = render(&scene, &options).unwrap();
        assert_eq!(hidden.stats.visible_pieces, 9, "{name}: 3 edges hidden");
        assert_eq!(hidden.drawing.segment_count(), 9);
        let ratio = hidden.drawing.total_length() / wire.drawing.total_length();
        assert!(ratio > 0.6 && ratio < 0.9, "{ratio}");
    }
}

#[test]
fn obj_groups_become_models_and_polygon_meshes_keep_all_edges() {
    let models = load(&fixture("teapot.obj"), &LoadOptions::default()).unwrap();
    let names: Vec<&str> = models.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["body", "spout", "handle"]);
    assert!(models
        .iter()
        .all(|m| m.closed() && m.edges == EdgeSelection::FEATURES));
    let stl = load(&fixture("teapot.stl"), &LoadOptions::default()).unwrap();
    let faces: usize = models.iter().map(|m| m.mesh.faces().len()).sum();
    assert_eq!(stl[0].mesh.faces().len(), faces);
    assert!(faces > 2000);
    let bracket = load(&fixture("bracket.obj"), &LoadOptions::default()).unwrap();
    assert!(bracket[0].closed());
}
