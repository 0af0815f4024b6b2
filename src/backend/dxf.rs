//! DXF backend: ASCII DXF R2000 (AC1015) that AutoCAD, LibreCAD, BricsCAD and ezdxf read.
//!
//! Why R2000 and not R12: R12 is read by even more programs, but it has no lineweights, no
//! `$INSUNITS` and no LWPOLYLINE; R2000 has all three, and every CAD program of the last twenty
//! years reads it. So a layer here carries its pen's lineweight (group 370, rounded to the
//! nearest standard DXF lineweight) and colour (group 62, the nearest AutoCAD colour index; R2000
//! has no true colour), `$INSUNITS` says millimetres, and a polyline is one LWPOLYLINE.
//!
//! What is written, in this order (handles are hexadecimal and allocated in this fixed order, so
//! the same drawing always gives the same bytes):
//! - HEADER: version, `$HANDSEED`, `$INSUNITS` = 4 (mm), `$MEASUREMENT` = 1 (metric),
//!   `$LWDISPLAY` on, the page as limits and the drawing's bounds as extents.
//! - TABLES: VPORT (`*ACTIVE`, showing the page), LTYPE (`ByBlock`, `ByLayer`, `Continuous`, and
//!   one dashed type per dashed layer, named `ISO02W025` for the ISO 128 dashed line of width
//!   0.25 mm — dash 12 d, gap 3 d — or `DASHED_n` for any other pattern), LAYER (`0` and one per
//!   drawing layer, with colour, line type and lineweight), STYLE, VIEW, UCS, APPID, DIMSTYLE and
//!   BLOCK_RECORD with their standard entries.
//! - BLOCKS: `*Model_Space` and `*Paper_Space`.
//! - ENTITIES: per layer, its fills as solid HATCH entities (opacity is not carried), then its
//!   polylines as LWPOLYLINE (flag 128 so a dash pattern runs on round the vertices). Text is
//!   already stroke geometry in a [`Drawing`].
//! - OBJECTS: the root dictionary and the group dictionary.
//!
//! Coordinates are the drawing's millimetres (origin bottom-left, y up, as in DXF), written
//! with [`DxfOptions::precision`] decimals.

use crate::drawing::{Color, Drawing, Layer};
use crate::error::Result;
use crate::number::push_fixed;
use std::io::Write;

/// Options of the DXF writer.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct DxfOptions {
    /// Decimals of coordinates (mm). Default 4 (0.1 µm).
    pub precision: u32,
}

/// One builder a field, for the fields no other method sets.
impl DxfOptions {
    /// With [`DxfOptions::precision`].
    #[must_use]
    pub fn with_precision(mut self, precision: u32) -> Self {
        self.precision = precision;
        self
    }
}

impl Default for DxfOptions {
    fn default() -> Self {
        Self { precision: 4 }
    }
}

/// The standard DXF lineweights, hundredths of a millimetre.
const LINEWEIGHTS: [i32; 24] = [
    0, 5, 9, 13, 15, 18, 20, 25, 30, 35, 40, 50, 53, 60, 70, 80, 90, 100, 106, 120, 140, 158, 200,
    211,
];

/// The DXF lineweight (hundredths of a mm) nearest to `width_mm`.
pub fn lineweight(width_mm: f64) -> i32 {
    let w = width_mm * 100.0;
    LINEWEIGHTS
        .iter()
        .copied()
        .min_by(|a, b| (*a as f64 - w).abs().total_cmp(&(*b as f64 - w).abs()))
        .unwrap_or(25)
}

/// The AutoCAD colour index nearest to `color` among the nine basic colours (7 for black and
/// white: it draws black on paper and white on a dark screen).
pub fn color_index(color: Color) -> i32 {
    const BASIC: [(i32, (u8, u8, u8)); 9] = [
        (1, (255, 0, 0)),
        (2, (255, 255, 0)),
        (3, (0, 255, 0)),
        (4, (0, 255, 255)),
        (5, (0, 0, 255)),
        (6, (255, 0, 255)),
        (7, (0, 0, 0)),
        (8, (128, 128, 128)),
        (9, (192, 192, 192)),
    ];
    if color == Color::WHITE {
        return 7;
    }
    let dist = |(r, g, b): (u8, u8, u8)| {
        let d = |x: u8, y: u8| (x as i32 - y as i32).pow(2);
        d(r, color.r) + d(g, color.g) + d(b, color.b)
    };
    BASIC
        .iter()
        .min_by_key(|(_, rgb)| dist(*rgb))
        .map_or(7, |(i, _)| *i)
}

/// A layer name DXF accepts: the characters `<>/\":;?*|=,` and controls become `_`, non-ASCII
/// characters are written as `\U+XXXX` (the DXF escape), and an empty name becomes `_`.
fn layer_name(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        match c {
            '<' | '>' | '/' | '\\' | '"' | ':' | ';' | '?' | '*' | '|' | '=' | ',' | '`' => {
                out.push('_')
            }
            c if c.is_control() => out.push('_'),
            c if c.is_ascii() => out.push(c),
            c => out.push_str(&format!("\\U+{:04X}", c as u32)),
        }
    }
    if out.is_empty() {
        out.push('_');
    }
    out
}

/// One dashed line type: its name and pattern (mm, dash, gap, …).
struct LineType {
    name: String,
    pattern: Vec<f64>,
}

/// The line type name of each layer (`Continuous` for solid ones) and the dashed types to define.
fn line_types(layers: &[Layer]) -> (Vec<String>, Vec<LineType>) {
    let mut types: Vec<LineType> = Vec::new();
    let names = layers
        .iter()
        .map(|l| {
            let dashes: Vec<f64> = l.dash.clone();
            if dashes.is_empty() || dashes.iter().all(|d| *d == 0.0) {
                return "Continuous".to_string();
            }
            if let Some(t) = types.iter().find(|t| t.pattern == dashes) {
                return t.name.clone();
            }
            let w = l.pen.width;
            let iso = dashes.len() == 2
                && (dashes[0] - 12.0 * w).abs() < 1e-9
                && (dashes[1] - 3.0 * w).abs() < 1e-9;
            let name = if iso {
                format!("ISO02W{:03}", (w * 100.0).round() as i64)
            } else {
                format!("DASHED_{}", types.len() + 1)
            };
            types.push(LineType {
                name: name.clone(),
                pattern: dashes,
            });
            name
        })
        .collect();
    (names, types)
}

/// The DXF text being built: group-code/value pairs and the next free handle.
struct DxfText {
    out: String,
    next_handle: u32,
    precision: u32,
}

impl DxfText {
    fn pair(&mut self, code: i32, value: &str) {
        self.out.push_str(&format!("{code:>3}\n{value}\n"));
    }

    fn int(&mut self, code: i32, value: i64) {
        self.pair(code, &value.to_string());
    }

    fn num(&mut self, code: i32, value: f64) {
        let mut s = String::new();
        push_fixed(&mut s, value, self.precision);
        self.pair(code, &s);
    }

    fn handle(&mut self) -> u32 {
        let h = self.next_handle;
        self.next_handle += 1;
        h
    }

    /// Writes a fresh handle under group `code` and returns it.
    fn new_handle(&mut self, code: i32) -> u32 {
        let h = self.handle();
        self.pair(code, &format!("{h:X}"));
        h
    }

    fn owner(&mut self, owner: u32) {
        self.pair(330, &format!("{owner:X}"));
    }

    fn table_start(&mut self, name: &str, count: usize) -> u32 {
        self.pair(0, "TABLE");
        self.pair(2, name);
        let h = self.new_handle(5);
        self.pair(330, "0");
        self.pair(100, "AcDbSymbolTable");
        self.int(70, count as i64);
        h
    }

    fn record(&mut self, kind: &str, table: u32, subclass: &str, name: &str) -> u32 {
        self.pair(0, kind);
        let h = self.new_handle(if kind == "DIMSTYLE" { 105 } else { 5 });
        self.owner(table);
        self.pair(100, "AcDbSymbolTableRecord");
        self.pair(100, subclass);
        self.pair(2, name);
        self.int(70, 0);
        h
    }

    /// The common head of a BLOCK or ENDBLK entity owned by the block record `record`, on layer
    /// 0, in paper space (group 67) when `paper`.
    fn block_entity(&mut self, kind: &str, record: u32, paper: bool) {
        self.pair(0, kind);
        self.new_handle(5);
        self.owner(record);
        self.pair(100, "AcDbEntity");
        if paper {
            self.int(67, 1);
        }
        self.pair(8, "0");
    }

    fn point(&mut self, code: i32, x: f64, y: f64) {
        self.num(code, x);
        self.num(code + 10, y);
    }
}

/// Writes `drawing` as DXF R2000.
///
/// # Errors
/// [`crate::Error::Invalid`] for a drawing with non-finite numbers (nothing is written then);
/// [`crate::Error::Write`] when `out` fails.
pub fn write_dxf(drawing: &Drawing, options: &DxfOptions, mut out: impl Write) -> Result<()> {
    drawing.validate()?;
    out.write_all(dxf_string(drawing, options).as_bytes())?;
    Ok(())
}

/// The DXF text of `drawing` (which should be valid: see [`Drawing::validate`]).
pub fn dxf_string(drawing: &Drawing, options: &DxfOptions) -> String {
    let mut body = DxfText {
        out: String::new(),
        next_handle: 1,
        precision: options.precision,
    };
    let names = unique_layer_names(&drawing.layers);
    body.pair(0, "SECTION");
    body.pair(2, "CLASSES");
    body.pair(0, "ENDSEC");
    body.pair(0, "SECTION");
    body.pair(2, "TABLES");
    vport_table(&mut body, drawing.page.width, drawing.page.height);
    let (layer_types, dashed) = line_types(&drawing.layers);
    ltype_table(&mut body, &dashed);
    layer_table(&mut body, drawing, &names, &layer_types);
    fixed_tables(&mut body);
    let spaces = block_record_table(&mut body);
    body.pair(0, "ENDSEC");
    blocks_section(&mut body, spaces);
    entities_section(&mut body, drawing, &names, spaces.0);
    objects_section(&mut body);
    body.pair(0, "EOF");
    // The header comes first but names the next free handle, known only now.
    let mut head = header(drawing, body.next_handle, options.precision);
    head.out.push_str(&body.out);
    head.out
}

/// The DXF layer names: each layer's name made DXF-safe, with `_2`, `_3`, … added to tell
/// apart names that differ only in case, and to keep off layer `0`.
fn unique_layer_names(layers: &[Layer]) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for layer in layers {
        let base = layer_name(&layer.name);
        let mut name = base.clone();
        let mut k = 2;
        while names.iter().any(|n| n.eq_ignore_ascii_case(&name)) || name == "0" {
            name = format!("{base}_{k}");
            k += 1;
        }
        names.push(name);
    }
    names
}

/// The VPORT table: one active viewport showing the `w` × `h` page.
fn vport_table(body: &mut DxfText, w: f64, h: f64) {
    let t = body.table_start("VPORT", 1);
    body.record("VPORT", t, "AcDbViewportTableRecord", "*ACTIVE");
    body.point(10, 0.0, 0.0);
    body.point(11, 1.0, 1.0);
    body.point(12, w / 2.0, h / 2.0);
    body.point(13, 0.0, 0.0);
    body.point(14, 10.0, 10.0);
    body.point(15, 10.0, 10.0);
    body.num(16, 0.0);
    body.num(26, 0.0);
    body.num(36, 1.0);
    body.num(17, 0.0);
    body.num(27, 0.0);
    body.num(37, 0.0);
    body.num(40, h * 1.05);
    body.num(41, w / h);
    body.num(42, 50.0);
    body.num(43, 0.0);
    body.num(44, 0.0);
    body.num(50, 0.0);
    body.num(51, 0.0);
    body.int(71, 0);
    body.int(72, 100);
    body.int(73, 1);
    body.int(74, 3);
    body.int(75, 0);
    body.int(76, 0);
    body.int(77, 0);
    body.int(78, 0);
    body.pair(0, "ENDTAB");
}

/// The LTYPE table: the three standard line types and the layers' dashes.
fn ltype_table(body: &mut DxfText, dashed: &[LineType]) {
    let t = body.table_start("LTYPE", 3 + dashed.len());
    for name in ["ByBlock", "ByLayer", "Continuous"] {
        body.record("LTYPE", t, "AcDbLinetypeTableRecord", name);
        body.pair(
            3,
            if name == "Continuous" {
                "Solid line"
            } else {
                ""
            },
        );
        body.int(72, 65);
        body.int(73, 0);
        body.num(40, 0.0);
    }
    for lt in dashed {
        body.record("LTYPE", t, "AcDbLinetypeTableRecord", &lt.name);
        body.pair(3, "Dashed __ __ __ __");
        body.int(72, 65);
        // An odd pattern repeats once more so that dashes and gaps alternate.
        let pattern: Vec<f64> = if lt.pattern.len() % 2 == 1 {
            lt.pattern.iter().chain(&lt.pattern).copied().collect()
        } else {
            lt.pattern.clone()
        };
        body.int(73, pattern.len() as i64);
        body.num(40, pattern.iter().sum());
        for (i, d) in pattern.iter().enumerate() {
            body.num(49, if i % 2 == 0 { *d } else { -*d });
            body.int(74, 0);
        }
    }
    body.pair(0, "ENDTAB");
}

/// The LAYER table: layer `0`, then each layer (by its DXF name) with its colour, line type
/// and line weight.
fn layer_table(body: &mut DxfText, drawing: &Drawing, names: &[String], layer_types: &[String]) {
    let t = body.table_start("LAYER", 1 + drawing.layers.len());
    body.record("LAYER", t, "AcDbLayerTableRecord", "0");
    body.int(62, 7);
    body.pair(6, "Continuous");
    body.int(370, -3);
    for (i, layer) in drawing.layers.iter().enumerate() {
        body.record("LAYER", t, "AcDbLayerTableRecord", &names[i]);
        body.int(62, color_index(layer.pen.color) as i64);
        body.pair(6, &layer_types[i]);
        body.int(370, lineweight(layer.pen.width) as i64);
    }
    body.pair(0, "ENDTAB");
}

/// The tables whose content does not depend on the drawing: STYLE, VIEW, UCS, APPID and
/// DIMSTYLE.
fn fixed_tables(body: &mut DxfText) {
    {
        let t = body.table_start("STYLE", 1);
        body.record("STYLE", t, "AcDbTextStyleTableRecord", "Standard");
        body.num(40, 0.0);
        body.num(41, 1.0);
        body.num(50, 0.0);
        body.int(71, 0);
        body.num(42, 2.5);
        body.pair(3, "txt");
        body.pair(4, "");
        body.pair(0, "ENDTAB");
    }
    for name in ["VIEW", "UCS"] {
        body.table_start(name, 0);
        body.pair(0, "ENDTAB");
    }
    {
        let t = body.table_start("APPID", 1);
        body.record("APPID", t, "AcDbRegAppTableRecord", "ACAD");
        body.pair(0, "ENDTAB");
    }
    {
        let t = body.table_start("DIMSTYLE", 1);
        body.pair(100, "AcDbDimStyleTable");
        body.record("DIMSTYLE", t, "AcDbDimStyleTableRecord", "Standard");
        body.pair(0, "ENDTAB");
    }
}

/// The BLOCK_RECORD table; returns the handles of the model space and paper space records.
fn block_record_table(body: &mut DxfText) -> (u32, u32) {
    let t = body.table_start("BLOCK_RECORD", 2);
    let model_space_record = body.record("BLOCK_RECORD", t, "AcDbBlockTableRecord", "*Model_Space");
    let paper_space_record = body.record("BLOCK_RECORD", t, "AcDbBlockTableRecord", "*Paper_Space");
    body.pair(0, "ENDTAB");
    (model_space_record, paper_space_record)
}

/// The BLOCKS section: the empty model space and paper space blocks.
fn blocks_section(body: &mut DxfText, (model_space_record, paper_space_record): (u32, u32)) {
    body.pair(0, "SECTION");
    body.pair(2, "BLOCKS");
    for (record, name, paper) in [
        (model_space_record, "*Model_Space", false),
        (paper_space_record, "*Paper_Space", true),
    ] {
        body.block_entity("BLOCK", record, paper);
        body.pair(100, "AcDbBlockBegin");
        body.pair(2, name);
        body.int(70, 0);
        body.point(10, 0.0, 0.0);
        body.num(30, 0.0);
        body.pair(3, name);
        body.pair(1, "");
        body.block_entity("ENDBLK", record, paper);
        body.pair(100, "AcDbBlockEnd");
    }
    body.pair(0, "ENDSEC");
}

/// The ENTITIES section: per layer, its fills as solid hatches (with their outline when
/// stroked), then its paths as lightweight polylines, all in model space.
fn entities_section(
    body: &mut DxfText,
    drawing: &Drawing,
    names: &[String],
    model_space_record: u32,
) {
    body.pair(0, "SECTION");
    body.pair(2, "ENTITIES");
    for (layer, name) in drawing.layers.iter().zip(names) {
        for fill in layer.fills.iter().filter(|f| f.points.len() >= 3) {
            body.pair(0, "HATCH");
            body.new_handle(5);
            body.owner(model_space_record);
            body.pair(100, "AcDbEntity");
            body.pair(8, name);
            body.int(62, color_index(fill.color) as i64);
            body.pair(100, "AcDbHatch");
            body.point(10, 0.0, 0.0);
            body.num(30, 0.0);
            body.num(210, 0.0);
            body.num(220, 0.0);
            body.num(230, 1.0);
            body.pair(2, "SOLID");
            body.int(70, 1);
            body.int(71, 0);
            body.int(91, 1);
            body.int(92, 2);
            body.int(72, 0);
            body.int(73, 1);
            body.int(93, fill.points.len() as i64);
            for p in &fill.points {
                body.point(10, p.x, p.y);
            }
            body.int(97, 0);
            body.int(75, 0);
            body.int(76, 1);
            body.int(98, 0);
            if fill.outline {
                polyline(body, model_space_record, name, &fill.points, true);
            }
        }
        for line in layer.polylines.iter().filter(|l| !l.points.is_empty()) {
            polyline(body, model_space_record, name, &line.points, line.closed);
        }
    }
    body.pair(0, "ENDSEC");
}

/// The OBJECTS section: the root dictionary and its ACAD_GROUP dictionary.
fn objects_section(body: &mut DxfText) {
    body.pair(0, "SECTION");
    body.pair(2, "OBJECTS");
    body.pair(0, "DICTIONARY");
    let root = body.new_handle(5);
    body.pair(330, "0");
    body.pair(100, "AcDbDictionary");
    body.int(281, 1);
    body.pair(3, "ACAD_GROUP");
    let group = body.next_handle;
    body.pair(350, &format!("{group:X}"));
    body.pair(0, "DICTIONARY");
    body.new_handle(5);
    body.owner(root);
    body.pair(100, "AcDbDictionary");
    body.int(281, 1);
    body.pair(0, "ENDSEC");
}

/// The HEADER section (after the `999` comment): version, code page, `$HANDSEED`
/// `next_handle`, millimetre units, line weights shown, the extents of the ink and the limits
/// of the page.
fn header(drawing: &Drawing, next_handle: u32, precision: u32) -> DxfText {
    let (w, h) = (drawing.page.width, drawing.page.height);
    let mut head = DxfText {
        out: String::new(),
        next_handle,
        precision,
    };
    let (lo, hi) = drawing
        .bounds()
        .map_or(((0.0, 0.0), (w, h)), |(a, b)| ((a.x, a.y), (b.x, b.y)));
    head.pair(999, "trazo");
    head.pair(0, "SECTION");
    head.pair(2, "HEADER");
    head.pair(9, "$ACADVER");
    head.pair(1, "AC1015");
    head.pair(9, "$DWGCODEPAGE");
    head.pair(3, "ANSI_1252");
    head.pair(9, "$HANDSEED");
    head.pair(5, &format!("{:X}", next_handle));
    head.pair(9, "$INSUNITS");
    head.int(70, 4);
    head.pair(9, "$MEASUREMENT");
    head.int(70, 1);
    head.pair(9, "$LWDISPLAY");
    head.int(290, 1);
    head.pair(9, "$LTSCALE");
    head.num(40, 1.0);
    head.pair(9, "$EXTMIN");
    head.point(10, lo.0, lo.1);
    head.num(30, 0.0);
    head.pair(9, "$EXTMAX");
    head.point(10, hi.0, hi.1);
    head.num(30, 0.0);
    head.pair(9, "$LIMMIN");
    head.point(10, 0.0, 0.0);
    head.pair(9, "$LIMMAX");
    head.point(10, w, h);
    head.pair(0, "ENDSEC");
    head
}

fn polyline(
    body: &mut DxfText,
    owner: u32,
    layer: &str,
    points: &[crate::geom::Point2],
    closed: bool,
) {
    // A single point becomes a zero-length segment (a plotter dot), as in the other backends.
    let points: Vec<_> = if points.len() == 1 {
        vec![points[0], points[0]]
    } else {
        points.to_vec()
    };
    body.pair(0, "LWPOLYLINE");
    body.new_handle(5);
    body.owner(owner);
    body.pair(100, "AcDbEntity");
    body.pair(8, layer);
    body.pair(100, "AcDbPolyline");
    body.int(90, points.len() as i64);
    body.int(70, if closed { 129 } else { 128 });
    for p in &points {
        body.point(10, p.x, p.y);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::{Pen, Polyline};
    use crate::geom::Point2;

    fn sample() -> Drawing {
        let mut d = Drawing::new(210.0, 297.0);
        let pen = Pen {
            number: 2,
            color: Color::rgb(250, 10, 10),
            width: 0.25,
        };
        let hidden = d.layer_mut("hidden", pen);
        hidden.dash = vec![3.0, 0.75];
        hidden.polylines.push(Polyline::open(vec![
            Point2::new(10.0, 10.0),
            Point2::new(60.0, 10.0),
            Point2::new(60.0, -0.0),
        ]));
        d.layer_mut("visible: outline", Pen::default())
            .polylines
            .push(Polyline::closed(vec![
                Point2::ZERO,
                Point2::new(1.0, 0.0),
                Point2::new(1.0, 1.0),
            ]));
        d
    }

    #[test]
    fn structure_names_and_numbers() {
        let dxf = dxf_string(&sample(), &DxfOptions::default());
        assert!(dxf.contains("  1\nAC1015\n"));
        assert!(dxf.contains("$INSUNITS\n 70\n4\n"));
        assert!(dxf.contains("  2\nISO02W025\n"), "the ISO dashed type");
        assert!(dxf.contains("  2\nhidden\n 70\n0\n 62\n1\n  6\nISO02W025\n370\n25\n"));
        assert!(dxf.contains("  2\nvisible_ outline\n"), "sanitised name");
        assert_eq!(dxf.matches("\nLWPOLYLINE\n").count(), 2);
        assert!(!dxf.contains("-0\n"), "no negative zero");
        assert!(dxf.ends_with("  0\nEOF\n"));
        assert_eq!(dxf, dxf_string(&sample(), &DxfOptions::default()));
    }

    #[test]
    fn handles_are_unique_and_below_the_seed() {
        let dxf = dxf_string(&sample(), &DxfOptions::default());
        let lines: Vec<&str> = dxf.lines().collect();
        let seed_at = lines.iter().position(|l| *l == "$HANDSEED").unwrap();
        let seed = u32::from_str_radix(lines[seed_at + 2], 16).unwrap();
        let mut handles: Vec<u32> = lines
            .chunks(2)
            .filter(|p| p[0].trim() == "5" || p[0].trim() == "105")
            .skip(1) // the $HANDSEED value itself
            .map(|p| u32::from_str_radix(p[1], 16).unwrap())
            .collect();
        let n = handles.len();
        handles.sort_unstable();
        handles.dedup();
        assert_eq!(handles.len(), n, "unique");
        assert!(handles.iter().all(|h| *h < seed && *h > 0));
    }

    #[test]
    fn lineweights_and_colours() {
        assert_eq!(lineweight(0.5), 50);
        assert_eq!(lineweight(0.7), 70);
        assert_eq!(lineweight(0.18), 18);
        assert_eq!(lineweight(0.36), 35);
        assert_eq!(color_index(Color::BLACK), 7);
        assert_eq!(color_index(Color::rgb(30, 70, 200)), 5);
        assert_eq!(color_index(Color::rgb(120, 120, 120)), 8);
        assert_eq!(layer_name("Ingeniería"), "Ingenier\\U+00EDa");
    }
}
