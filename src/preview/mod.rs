//! The HTML preview: one self-contained page showing how a plotter will draw a plot. It reads
//! plots ([`crate::readback`]) and measures them ([`crate::stats`]), so it sits above them, not
//! among the backends that write drawings.
//!
//! The page holds an inline SVG of the plot (one group per layer, the pen-up travel in a group
//! drawn on top), the statistics of [`crate::stats`] as a table, and a little inline script:
//! a checkbox per layer, one for the travel, and a slider (`<input type="range">`) that draws
//! the plot in order up to stroke `k` (with the travel that leads to it). Nothing is loaded from
//! anywhere: no external script, style sheet, font or image, so the page works offline and in
//! a sandbox; the bytes depend only on the plot (fixed precision, no dates).
//!
//! The state can be set from the URL fragment — `#layers=1,0&travel=0&upto=120` (layer
//! visibility in plot order, travel on or off, strokes drawn) — and the page keeps the fragment
//! up to date as the controls change, so a link or a headless screenshot shows one state.
//!
//! Layout (for screenshots): the drawing fills a box of [`HtmlOptions::view_px`] CSS pixels on
//! its longer side at the page's top-left corner, with no margin; the controls are to its
//! right. One millimetre of the plot is `view_px / max(width, height)` pixels, where the size is
//! the plot's page (or, without one, the bounding box of everything the pen reaches).

use crate::drawing::Drawing;
use crate::error::Result;
use crate::geom::Point2;
use crate::number::push_fixed;
use crate::readback::Plot;
use crate::stats::{measure, Stats, StatsOptions};
use std::fmt::Write as _;
use std::io::Write;

/// Options of the HTML preview.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct HtmlOptions {
    /// Decimals of the coordinates (mm). Default 3.
    pub precision: u32,
    /// Longer side of the drawing on the page, CSS pixels. Default 800.
    pub view_px: u32,
    /// Speeds for the statistics table. Default: `StatsOptions::default()`.
    pub stats: StatsOptions,
    /// Title of the page. Default `trazo preview`.
    pub title: String,
}

impl Default for HtmlOptions {
    fn default() -> Self {
        Self {
            precision: 3,
            view_px: 800,
            stats: StatsOptions::default(),
            title: "trazo preview".to_string(),
        }
    }
}

impl HtmlOptions {
    /// With the coordinates' decimals.
    #[must_use]
    pub fn with_precision(mut self, precision: u32) -> Self {
        self.precision = precision;
        self
    }

    /// With the longer side of the drawing on the page, CSS pixels.
    #[must_use]
    pub fn with_view_px(mut self, px: u32) -> Self {
        self.view_px = px;
        self
    }

    /// With the speeds of the statistics table.
    #[must_use]
    pub fn with_stats(mut self, stats: StatsOptions) -> Self {
        self.stats = stats;
        self
    }

    /// With the page's title.
    #[must_use]
    pub fn with_title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }
}

/// Writes the preview page of `drawing` (its plot as the backends draw it, see
/// [`Plot::from_drawing`]).
///
/// # Errors
/// [`crate::Error::Invalid`] for a drawing with non-finite numbers (nothing is written);
/// [`crate::Error::Write`] if the writer fails.
pub fn write_html(drawing: &Drawing, options: &HtmlOptions, mut out: impl Write) -> Result<()> {
    drawing.validate()?;
    let plot = Plot::from_drawing(drawing);
    let stats = measure(&plot, &options.stats);
    out.write_all(html_string(&plot, &stats, options).as_bytes())?;
    Ok(())
}

/// The preview page of `plot` with its `stats` (see the module docs).
pub fn html_string(plot: &Plot, stats: &Stats, options: &HtmlOptions) -> String {
    let (lo, hi) = frame(plot);
    let size = hi - lo;
    let px = f64::from(options.view_px.max(1)) / size.x.max(size.y);
    let prec = options.precision;
    let num = |out: &mut String, v: f64| push_fixed(out, v, prec);
    let mut s = String::with_capacity(4096 + plot.runs.len() * 64);
    s.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>");
    s.push_str(&escape(&options.title));
    s.push_str("</title>\n<style>\n");
    s.push_str(STYLE);
    let _ = writeln!(
        s,
        "#panel{{left:{}px}}\n</style>\n</head>\n<body>",
        (size.x * px).ceil() as u64 + 16
    );
    // The drawing: y up, flipped into SVG's y down about the frame.
    s.push_str("<svg id=\"view\" xmlns=\"http://www.w3.org/2000/svg\" width=\"");
    num(&mut s, size.x * px);
    s.push_str("\" height=\"");
    num(&mut s, size.y * px);
    s.push_str("\" viewBox=\"");
    for (i, v) in [lo.x, lo.y, size.x, size.y].into_iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        num(&mut s, v);
    }
    s.push_str("\">\n<rect x=\"");
    num(&mut s, lo.x);
    s.push_str("\" y=\"");
    num(&mut s, lo.y);
    s.push_str("\" width=\"");
    num(&mut s, size.x);
    s.push_str("\" height=\"");
    num(&mut s, size.y);
    s.push_str("\" fill=\"#fff\" stroke=\"#bbb\" vector-effect=\"non-scaling-stroke\"/>\n");
    s.push_str("<g transform=\"matrix(1 0 0 -1 0 ");
    num(&mut s, lo.y + hi.y);
    s.push_str(")\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n");
    // Stroke number k of each pen-down run, and for travel the strokes drawn before it.
    let mut strokes_before = 0usize;
    let mut by_layer: Vec<String> = vec![String::new(); plot.layers.len()];
    let mut travel = String::new();
    for run in &plot.runs {
        let target = if run.down {
            match by_layer.get_mut(run.layer) {
                Some(t) => t,
                None => continue,
            }
        } else {
            &mut travel
        };
        let _ = write!(target, "<path data-k=\"{strokes_before}\" d=\"");
        path_data(target, &run.points, prec);
        target.push_str("\"/>\n");
        if run.down {
            strokes_before += 1;
        }
    }
    for (i, (layer, paths)) in plot.layers.iter().zip(&by_layer).enumerate() {
        let _ = writeln!(
            s,
            "<g id=\"layer-{i}\" class=\"ink\" stroke=\"{}\">",
            layer.color.hex()
        );
        s.push_str(paths);
        s.push_str("</g>\n");
    }
    s.push_str("<g id=\"travel\" class=\"travel\" stroke=\"#e0218a\">\n");
    s.push_str(&travel);
    s.push_str("</g>\n</g>\n</svg>\n");
    // Controls and statistics.
    s.push_str("<div id=\"panel\">\n<h1>");
    s.push_str(&escape(&options.title));
    s.push_str("</h1>\n<fieldset><legend>Layers</legend>\n");
    for (i, layer) in plot.layers.iter().enumerate() {
        let _ = writeln!(
            s,
            "<label><input type=\"checkbox\" class=\"layer\" data-layer=\"{i}\" checked> \
             <span class=\"swatch\" style=\"background:{}\"></span> {} (pen {})</label>",
            layer.color.hex(),
            escape(&layer.name),
            layer.pen
        );
    }
    s.push_str(
        "<label><input type=\"checkbox\" id=\"travel-on\" checked> pen-up travel</label>\n\
         </fieldset>\n<fieldset><legend>Plot order</legend>\n",
    );
    let n = plot.strokes();
    let _ = writeln!(
        s,
        "<input type=\"range\" id=\"upto\" min=\"0\" max=\"{n}\" value=\"{n}\" step=\"1\">\n\
         <div><output id=\"upto-text\">{n} of {n} strokes</output></div>\n</fieldset>"
    );
    s.push_str("<table id=\"stats\">\n");
    for (label, value) in stats.rows() {
        let _ = writeln!(
            s,
            "<tr><th>{}</th><td>{}</td></tr>",
            escape(&label),
            escape(&value)
        );
    }
    s.push_str("</table>\n</div>\n<script>\n");
    let _ = writeln!(s, "var STROKES = {n};");
    s.push_str(SCRIPT);
    s.push_str("</script>\n</body>\n</html>\n");
    s
}

/// The frame shown: the page when known (grown to hold anything outside it), else the bounds
/// of everything the pen reaches, with a 2 % margin; never empty.
fn frame(plot: &Plot) -> (Point2, Point2) {
    let reach = plot.bounds(false);
    let (mut lo, mut hi) = match (plot.page, reach) {
        (Some((w, h)), r) => {
            let page = (Point2::ZERO, Point2::new(w, h));
            match r {
                Some((a, b)) => (page.0.min(a), page.1.max(b)),
                None => page,
            }
        }
        (None, Some((a, b))) => {
            let m = (b - a).max_element().max(1.0) * 0.02;
            (a - Point2::splat(m), b + Point2::splat(m))
        }
        (None, None) => (Point2::ZERO, Point2::ONE),
    };
    if !(lo.is_finite() && hi.is_finite()) {
        (lo, hi) = (Point2::ZERO, Point2::ONE);
    }
    if hi.x <= lo.x {
        hi.x = lo.x + 1.0;
    }
    if hi.y <= lo.y {
        hi.y = lo.y + 1.0;
    }
    (lo, hi)
}

/// `M x y L x y …`; a single point becomes a zero-length segment (a dot with round caps).
fn path_data(out: &mut String, points: &[Point2], precision: u32) {
    for (i, p) in points.iter().enumerate() {
        out.push_str(if i == 0 { "M" } else { " L" });
        push_fixed(out, p.x, precision);
        out.push(' ');
        push_fixed(out, p.y, precision);
    }
    if points.len() == 1 {
        out.push_str(" l0 0");
    }
}

/// Text escaped for HTML content and attribute values.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

const STYLE: &str = "body{margin:0;font:13px/1.4 sans-serif;color:#222;background:#f4f4f4}\n\
#view{position:absolute;left:0;top:0;display:block;background:#fff}\n\
#view path{stroke-width:1.2px;vector-effect:non-scaling-stroke}\n\
#view .travel path{stroke-width:0.8px;stroke-dasharray:3 2}\n\
#panel{position:absolute;top:0;width:340px;padding:8px}\n\
h1{font-size:15px;margin:0 0 8px}\n\
fieldset{margin:0 0 8px;border:1px solid #ccc}\n\
label{display:block}\n\
.swatch{display:inline-block;width:10px;height:10px;border:1px solid #888}\n\
#upto{width:100%}\n\
table{border-collapse:collapse}\n\
th{text-align:left;font-weight:normal;color:#555;padding-right:8px;vertical-align:top;white-space:nowrap}\n";

/// The page's script: controls ↔ fragment ↔ visibility. Strokes and travel are indexed by
/// their `data-k` so that moving the slider touches only the paths that change.
const SCRIPT: &str = r##"(function () {
  "use strict";
  var layerBoxes = Array.prototype.slice.call(document.querySelectorAll("input.layer"));
  var travelBox = document.getElementById("travel-on");
  var slider = document.getElementById("upto");
  var text = document.getElementById("upto-text");
  var ink = [], travel = [];
  Array.prototype.forEach.call(document.querySelectorAll("#view path[data-k]"), function (p) {
    var k = +p.getAttribute("data-k");
    var list = p.parentNode.id === "travel" ? travel : ink;
    (list[k] = list[k] || []).push(p);
  });
  var shown = STROKES;
  function show(list, k, on) {
    (list[k] || []).forEach(function (p) { p.style.display = on ? "" : "none"; });
  }
  function drawUpTo(upto) {
    // Only the strokes between the old and the new position change.
    var k, hi = Math.max(upto, shown);
    for (k = Math.min(upto, shown); k <= hi; k++) {
      show(ink, k, k < upto);
      show(travel, k, k < upto || upto === STROKES);
    }
    shown = upto;
  }
  function apply() {
    layerBoxes.forEach(function (b) {
      document.getElementById("layer-" + b.getAttribute("data-layer")).style.display =
        b.checked ? "" : "none";
    });
    document.getElementById("travel").style.display = travelBox.checked ? "" : "none";
    drawUpTo(+slider.value);
    text.textContent = slider.value + " of " + STROKES + " strokes";
  }
  function fromFragment() {
    var hash = location.hash.replace(/^#/, "");
    hash.split("&").forEach(function (pair) {
      var kv = pair.split("="), v = kv[1] || "";
      if (kv[0] === "layers") {
        v.split(",").forEach(function (on, i) {
          if (layerBoxes[i]) { layerBoxes[i].checked = on !== "0"; }
        });
      } else if (kv[0] === "travel") {
        travelBox.checked = v !== "0";
      } else if (kv[0] === "upto" && /^[0-9]+$/.test(v)) {
        slider.value = String(Math.min(+v, STROKES));
      }
    });
    apply();
  }
  function toFragment() {
    var state = "layers=" + layerBoxes.map(function (b) { return b.checked ? "1" : "0"; }).join(",") +
      "&travel=" + (travelBox.checked ? "1" : "0") + "&upto=" + slider.value;
    try { history.replaceState(null, "", "#" + state); } catch (e) { /* file: URLs may refuse */ }
  }
  layerBoxes.concat([travelBox]).forEach(function (b) {
    b.addEventListener("change", function () { apply(); toFragment(); });
  });
  slider.addEventListener("input", function () { apply(); toFragment(); });
  window.addEventListener("hashchange", fromFragment);
  fromFragment();
})();
"##;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::{Pen, Polyline};

    fn drawing() -> Drawing {
        let mut d = Drawing::new(100.0, 50.0);
        d.layer_mut("a <&>", Pen::default())
            .polylines
            .push(Polyline::open(vec![
                Point2::new(10.0, 10.0),
                Point2::new(20.0, 10.0),
            ]));
        d.layer_mut("b", Pen::default())
            .polylines
            .push(Polyline::closed(vec![
                Point2::new(50.0, 10.0),
                Point2::new(60.0, 10.0),
                Point2::new(60.0, 20.0),
            ]));
        d
    }

    #[test]
    fn page_is_deterministic_self_contained_and_numbered_in_plot_order() {
        let mut a = Vec::new();
        write_html(&drawing(), &HtmlOptions::default(), &mut a).unwrap();
        let mut b = Vec::new();
        write_html(&drawing(), &HtmlOptions::default(), &mut b).unwrap();
        assert_eq!(a, b);
        let page = String::from_utf8(a).unwrap();
        // The only URL is the SVG namespace; nothing is fetched.
        let urls: Vec<&str> = page
            .match_indices("http")
            .map(|(i, _)| &page[i..i + 30])
            .collect();
        assert_eq!(urls, ["http://www.w3.org/2000/svg\" wi"]);
        for tag in ["src=", "href=", "@import", "url("] {
            assert!(!page.contains(tag), "{tag}");
        }
        assert!(page.contains("a &lt;&amp;&gt; (pen 1)"), "names escaped");
        // Strokes 0 and 1; travel before each (k = strokes drawn before it).
        assert!(
            page.contains("<path data-k=\"0\" d=\"M10 10 L20 10\"/>"),
            "{page}"
        );
        assert!(page.contains("<path data-k=\"1\" d=\"M50 10 L60 10 L60 20 L50 10\"/>"));
        assert!(page.contains("<path data-k=\"0\" d=\"M0 0 L10 10\"/>"));
        assert!(page.contains("<path data-k=\"1\" d=\"M20 10 L50 10\"/>"));
        assert!(page.contains("max=\"2\" value=\"2\""));
        assert!(
            page.contains("<tr><th>pen-down</th><td>44.142 mm</td></tr>"),
            "{page}"
        );
        assert!(page.contains("width=\"800\" height=\"400\" viewBox=\"0 0 100 50\""));
    }

    #[test]
    fn an_empty_plot_still_makes_a_page() {
        let page = html_string(&Plot::default(), &Stats::default(), &HtmlOptions::default());
        assert!(page.contains("max=\"0\"") && page.contains("viewBox=\"0 0 1 1\""));
    }
}
