//! The seed's lighting model (FOTOREALISMO) for flat-shaded faces.
//!
//! For a face with unit normal `N` (turned toward the viewer, so the back side of an open surface
//! is lit by its own normal), the tone of each colour channel is
//!
//! ```text
//! TONO = F·R + Σj [ Pj (Lj·N) R + Sj (N·Hj)^a ] / (C + Dj),     Hj = (Lj + E) / |Lj + E|
//! ```
//!
//! with `F` the ambient (background) light, `R` the reflectivity (grey, or one per RGB channel;
//! by default the model's fill colour), and for each point light `j`: `Lj` the unit vector from
//! the face toward the light, `Pj` its power, `Sj` its specular amount, `Dj` its distance to the
//! face; `E` the unit vector toward the viewer, `a` the specular exponent, `C` the constant of
//! the distance term. A light behind the face (`Lj·N ≤ 0`) adds neither diffuse nor specular
//! light; `N·H` below zero counts as zero. The tone is clamped to `[0, 1]` and mapped to 0–255.
//! Specular light is white: it adds the same amount to every channel (the seed: "toda la luz es
//! reflejada, no solamente algunos colores").
//!
//! Positions are world coordinates after the render's whole-scene rotation: lights stay where
//! they are when the object is turned. A [`Lighting`] is read from JSON ([`Lighting::from_json`],
//! [`Lighting::read`]); unknown fields and non-finite or negative numbers are refused.

use crate::drawing::Color;
use crate::error::{Error, Result};
use crate::geom::{Point3, Vector3};
use serde::Deserialize;
use std::path::Path;

/// Reflectivity: one grey value or one per channel, each in `[0, 1]`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Reflectivity {
    /// The same for red, green and blue (the seed's grey monitor).
    Grey(f64),
    /// Red, green, blue.
    Rgb([f64; 3]),
}

impl Reflectivity {
    /// The reflectivity of a colour: each channel / 255.
    pub fn of_color(c: Color) -> Self {
        Reflectivity::Rgb([c.r, c.g, c.b].map(|v| f64::from(v) / 255.0))
    }

    fn channels(&self) -> [f64; 3] {
        match *self {
            Reflectivity::Grey(g) => [g; 3],
            Reflectivity::Rgb(c) => c,
        }
    }
}

/// The surface's optical properties.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Reflectivity `R`; `None` (default) takes it from each model's fill colour.
    #[serde(default)]
    pub reflectivity: Option<Reflectivity>,
    /// Specular exponent `a` (larger: smaller, sharper highlights). Default 20.
    #[serde(default = "default_exponent")]
    pub exponent: f64,
}

fn default_exponent() -> f64 {
    20.0
}

impl Default for Material {
    fn default() -> Self {
        Self {
            reflectivity: None,
            exponent: default_exponent(),
        }
    }
}

/// A point light.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Light {
    /// Position in world coordinates.
    pub position: [f64; 3],
    /// Power `P` of the diffuse term.
    pub power: f64,
    /// Specular amount `S`. Default 0.
    #[serde(default)]
    pub specular: f64,
}

impl Light {
    /// A light at `position` with power `power` and no specular highlight.
    pub fn new(position: Point3, power: f64) -> Self {
        Self {
            position: position.to_array(),
            power,
            specular: 0.0,
        }
    }

    /// With a specular amount.
    #[must_use]
    pub fn with_specular(mut self, specular: f64) -> Self {
        self.specular = specular;
        self
    }
}

/// Ambient light, the distance constant, the lights and the material.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lighting {
    /// Ambient (background) light `F`. Default 0.2.
    #[serde(default = "default_ambient")]
    pub ambient: f64,
    /// The constant `C` in `1 / (C + D)`. Default 1. Must be positive.
    #[serde(default = "default_constant")]
    pub constant: f64,
    /// Point lights.
    #[serde(default)]
    pub lights: Vec<Light>,
    /// Material of every model.
    #[serde(default)]
    pub material: Material,
}

fn default_ambient() -> f64 {
    0.2
}

fn default_constant() -> f64 {
    1.0
}

impl Default for Lighting {
    /// Ambient 0.2, `C` = 1, no lights, default material.
    fn default() -> Self {
        Self {
            ambient: default_ambient(),
            constant: default_constant(),
            lights: Vec::new(),
            material: Material::default(),
        }
    }
}

impl Lighting {
    /// With a light added.
    #[must_use]
    pub fn with_light(mut self, light: Light) -> Self {
        self.lights.push(light);
        self
    }

    /// With an ambient intensity.
    #[must_use]
    pub fn with_ambient(mut self, ambient: f64) -> Self {
        self.ambient = ambient;
        self
    }

    /// With a material.
    #[must_use]
    pub fn with_material(mut self, material: Material) -> Self {
        self.material = material;
        self
    }

    /// Simple lights at `positions` for a scene whose centre is `centre`: ambient 0.25, the rest
    /// of the light shared among them so that a face near `centre` squarely facing every light
    /// reaches a diffuse tone of about 0.75 R, with a mild highlight (S = 0.25 of the same scale,
    /// a = 20).
    pub fn simple(positions: &[Point3], centre: Point3) -> Self {
        let mut lighting = Lighting::default().with_ambient(0.25);
        let n = positions.len().max(1) as f64;
        for &p in positions {
            let scale = (lighting.constant + (p - centre).length()) / n;
            lighting
                .lights
                .push(Light::new(p, 0.75 * scale).with_specular(0.25 * scale));
        }
        lighting
    }

    /// Parses a lighting description from JSON text; `source` names it in errors.
    ///
    /// # Errors
    /// [`Error::Parse`] for bad JSON or unknown fields (with the line), [`Error::Invalid`] for
    /// non-finite or out-of-range numbers.
    pub fn from_json(text: &str, source: &Path) -> Result<Self> {
        let lighting: Lighting = serde_json::from_str(text).map_err(|e| {
            Error::parse(
                crate::error::Location::new(source, e.line()),
                format!("lighting: {e}"),
            )
        })?;
        lighting.validate().map_err(|e| match e {
            Error::Invalid { message, .. } => Error::parse(
                crate::error::Location::new(source, 0),
                format!("lighting: {message}"),
            ),
            other => other,
        })?;
        Ok(lighting)
    }

    /// Reads a lighting description from a JSON file.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be read; otherwise as [`Lighting::from_json`].
    pub fn read(path: &Path) -> Result<Self> {
        let text = crate::input_text::read_text(path, crate::input_text::SIDE_FILE_LIMIT)?;
        Self::from_json(&text, path)
    }

    /// Checks every number: finite; ambient, powers, specular amounts, reflectivities and the
    /// exponent not negative; reflectivities at most 1; `C` positive.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the first bad value.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: String| Err(Error::invalid("lighting", what));
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !ok(self.ambient) {
            return bad(format!(
                "ambient {}: expected a finite number ≥ 0",
                self.ambient
            ));
        }
        if !(self.constant.is_finite() && self.constant > 0.0) {
            return bad(format!(
                "constant {}: expected a finite number > 0",
                self.constant
            ));
        }
        if !ok(self.material.exponent) {
            return bad(format!(
                "exponent {}: expected a finite number ≥ 0",
                self.material.exponent
            ));
        }
        if let Some(r) = self.material.reflectivity {
            if r.channels().iter().any(|&c| !(ok(c) && c <= 1.0)) {
                return bad(format!("reflectivity {r:?}: expected values in [0, 1]"));
            }
        }
        for (k, l) in self.lights.iter().enumerate() {
            if !l.position.iter().all(|c| c.is_finite()) || !ok(l.power) || !ok(l.specular) {
                return bad(format!(
                    "light {}: position must be finite, power and specular finite and ≥ 0",
                    k + 1
                ));
            }
        }
        Ok(())
    }

    /// The tone `[r, g, b]` (each in `[0, 1]`) of a flat face.
    ///
    /// `normal` is the face normal (any length, either orientation: it is turned toward the
    /// viewer), `position` a point of the face (its centroid), `toward_viewer` the unit vector
    /// `E`, and `base` the reflectivity used when the material sets none.
    pub fn tone(
        &self,
        normal: Vector3,
        position: Point3,
        toward_viewer: Vector3,
        base: Reflectivity,
    ) -> [f64; 3] {
        let r = self.material.reflectivity.unwrap_or(base).channels();
        let mut n = normal.normalize_or_zero();
        let e = toward_viewer.normalize_or_zero();
        if n.dot(e) < 0.0 {
            n = -n;
        }
        let (mut diffuse, mut specular) = (0.0, 0.0);
        for light in &self.lights {
            let to_light = Point3::from_array(light.position) - position;
            let d = to_light.length();
            let l = to_light.normalize_or_zero();
            let ln = l.dot(n);
            if ln <= 0.0 {
                continue;
            }
            let falloff = 1.0 / (self.constant + d);
            diffuse += light.power * ln * falloff;
            let h = (l + e).normalize_or_zero();
            let nh = n.dot(h).max(0.0);
            if light.specular > 0.0 && nh > 0.0 {
                specular += light.specular * nh.powf(self.material.exponent) * falloff;
            }
        }
        r.map(|rc| {
            let t = self.ambient * rc + diffuse * rc + specular;
            if t.is_finite() {
                t.clamp(0.0, 1.0)
            } else {
                0.0
            }
        })
    }

    /// The fill colour of a flat face (see [`Lighting::tone`]).
    pub fn shade(
        &self,
        normal: Vector3,
        position: Point3,
        toward_viewer: Vector3,
        base: Color,
    ) -> Color {
        let [r, g, b] = self
            .tone(
                normal,
                position,
                toward_viewer,
                Reflectivity::of_color(base),
            )
            .map(|t| (t * 255.0).round() as u8);
        Color::rgb(r, g, b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GREY: Reflectivity = Reflectivity::Grey(0.5);

    fn one_light(position: Point3) -> Lighting {
        Lighting {
            ambient: 0.0,
            constant: 1.0,
            lights: vec![Light::new(position, 1.0)],
            material: Material::default(),
        }
    }

    #[test]
    fn lambert_and_distance() {
        // Light 4 units above the face at the origin, C = 1: P (L·N) R / (C + D) = 1·1·0.5/5.
        let l = one_light(Point3::new(0.0, 0.0, 4.0));
        let facing = l.tone(Vector3::Z, Point3::ZERO, Vector3::Z, GREY)[0];
        assert!((facing - 0.1).abs() < 1e-12, "{facing}");
        // The same light at the same distance 4 but 60° off the normal: Lambert halves it.
        let a = 60f64.to_radians();
        let l60 = one_light(Point3::new(4.0 * a.sin(), 0.0, 4.0 * a.cos()));
        let t60 = l60.tone(Vector3::Z, Point3::ZERO, Vector3::Z, GREY)[0];
        assert!((t60 - 0.05).abs() < 1e-12, "{t60}");
        // Facing away: no diffuse light at all, only the ambient term.
        let mut away = one_light(Point3::new(0.0, 0.0, -4.0));
        away.ambient = 0.3;
        away.lights[0].specular = 1.0;
        let t = away.tone(Vector3::Z, Point3::ZERO, Vector3::Z, GREY)[0];
        assert!((t - 0.15).abs() < 1e-12, "{t}");
        // Distance 9: 1/(C + D) = 1/10.
        let far = one_light(Point3::new(0.0, 0.0, 9.0));
        let t = far.tone(Vector3::Z, Point3::ZERO, Vector3::Z, GREY)[0];
        assert!((t - 0.05).abs() < 1e-12, "{t}");
    }

    #[test]
    fn specular_peaks_at_the_mirror_direction() {
        let a = 30f64.to_radians();
        let mut l = one_light(Point3::new(-4.0 * a.sin(), 0.0, 4.0 * a.cos()));
        l.lights[0].power = 0.0;
        l.lights[0].specular = 1.0;
        l.material.exponent = 50.0;
        let spec = |angle: f64| {
            let e = Vector3::new(angle.to_radians().sin(), 0.0, angle.to_radians().cos());
            l.tone(Vector3::Z, Point3::ZERO, e, GREY)[0]
        };
        // At the mirror direction N·H = 1: S / (C + D) = 1/5.
        assert!((spec(30.0) - 0.2).abs() < 1e-12, "{}", spec(30.0));
        for off in [20.0, 25.0, 29.0, 31.0, 35.0, 45.0] {
            assert!(spec(off) < spec(30.0), "{off}: {}", spec(off));
        }
        // Away from it, (N·H)^a: at E = N, H is 15° from N.
        let expect = 15f64.to_radians().cos().powf(50.0) / 5.0;
        assert!((spec(0.0) - expect).abs() < 1e-12);
        // Specular light is white: the same amount on every channel, even a black surface.
        let black = l.tone(
            Vector3::Z,
            Point3::ZERO,
            Vector3::Z,
            Reflectivity::Grey(0.0),
        );
        assert!(black.iter().all(|&c| (c - expect).abs() < 1e-12));
    }

    #[test]
    fn back_sides_rgb_clamping_and_several_lights() {
        let mut l = one_light(Point3::new(0.0, 0.0, 4.0));
        l.lights.push(Light::new(Point3::new(0.0, 0.0, 9.0), 2.0));
        // A face whose stored normal points away from the viewer is lit by its own, flipped one.
        let rgb = Reflectivity::Rgb([1.0, 0.5, 0.0]);
        let t = l.tone(-Vector3::Z, Point3::ZERO, Vector3::Z, rgb);
        let sum = 1.0 / 5.0 + 2.0 / 10.0;
        assert!((t[0] - sum).abs() < 1e-12 && (t[1] - sum / 2.0).abs() < 1e-12 && t[2] == 0.0);
        l.lights[0].power = 100.0;
        assert_eq!(l.tone(Vector3::Z, Point3::ZERO, Vector3::Z, rgb)[0], 1.0);
        assert_eq!(
            l.shade(Vector3::Z, Point3::ZERO, Vector3::Z, Color::WHITE),
            Color::WHITE
        );
    }

    #[test]
    fn json_is_checked_and_errors_name_the_file() {
        let path = Path::new("lights.json");
        let text = r#"{"ambient": 0.1, "lights": [{"position": [1, 2, 3], "power": 4,
            "specular": 0.5}], "material": {"reflectivity": [0.9, 0.5, 0.2], "exponent": 8}}"#;
        let l = Lighting::from_json(text, path).unwrap();
        assert_eq!(l.lights[0].position, [1.0, 2.0, 3.0]);
        assert_eq!(
            l.material.reflectivity,
            Some(Reflectivity::Rgb([0.9, 0.5, 0.2]))
        );
        assert_eq!(l.constant, 1.0);
        let grey = Lighting::from_json(r#"{"material": {"reflectivity": 0.5}}"#, path).unwrap();
        assert_eq!(grey.material.reflectivity, Some(Reflectivity::Grey(0.5)));
        let unknown = Lighting::from_json("{\n\"ambient\": 0.1,\n\"colour\": 1}", path);
        let msg = unknown.unwrap_err().to_string();
        assert!(
            msg.starts_with("lights.json:3:") && msg.contains("colour"),
            "{msg}"
        );
        let huge = Lighting::from_json(
            r#"{"lights": [{"position": [1e999, 0, 0], "power": 1}]}"#,
            path,
        );
        assert!(huge.is_err());
        let negative = Lighting::from_json(r#"{"constant": 0}"#, path).unwrap_err();
        assert!(negative.to_string().contains("lights.json"), "{negative}");
        let over = Lighting::from_json(r#"{"material": {"reflectivity": 1.5}}"#, path);
        assert!(over.is_err());
    }
}
