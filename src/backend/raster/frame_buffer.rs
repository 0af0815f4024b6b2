//! [`FrameBuffer`]: the seed's matrix of pixel intensities, here 8-bit sRGB.

use crate::drawing::Color;
use crate::error::{Error, Result};

/// An RGB image, rows stored bottom-up (row 0 is the bottom row, as in the seed).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FrameBuffer {
    width: u32,
    height: u32,
    /// `3 · width · height` bytes, row 0 (bottom) first.
    data: Vec<u8>,
}

impl FrameBuffer {
    /// A `width × height` buffer painted with `background`.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a zero dimension or a size whose bytes do not fit in memory's
    /// address range. (Callers bound the size first; see `PngOptions::max_pixels`.)
    pub fn new(width: u32, height: u32, background: Color) -> Result<Self> {
        let bytes = (width as usize)
            .checked_mul(height as usize)
            .and_then(|n| n.checked_mul(3))
            .filter(|_| width > 0 && height > 0)
            .ok_or_else(|| Error::invalid("image size", format!("{width} × {height} pixels")))?;
        let mut data = Vec::new();
        data.try_reserve_exact(bytes).map_err(|_| {
            Error::invalid(
                "image size",
                format!("{width} × {height} pixels: not enough memory"),
            )
        })?;
        for _ in 0..(bytes / 3) {
            data.extend_from_slice(&[background.r, background.g, background.b]);
        }
        Ok(Self {
            width,
            height,
            data,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    fn index(&self, i: i64, j: i64) -> Option<usize> {
        if i < 0 || j < 0 || i >= i64::from(self.width) || j >= i64::from(self.height) {
            return None;
        }
        Some(3 * (j as usize * self.width as usize + i as usize))
    }

    /// The colour of pixel `(i, j)` (column, row from the bottom), `None` outside.
    pub fn pixel(&self, i: i64, j: i64) -> Option<Color> {
        self.index(i, j)
            .map(|k| Color::rgb(self.data[k], self.data[k + 1], self.data[k + 2]))
    }

    /// Sets pixel `(i, j)` — the seed's `PSET`. Pixels outside the buffer are ignored.
    pub fn set(&mut self, i: i64, j: i64, color: Color) {
        if let Some(k) = self.index(i, j) {
            self.data[k..k + 3].copy_from_slice(&[color.r, color.g, color.b]);
        }
    }

    /// Paints pixels `i0..i1` of row `j` with `color` at `opacity` (0–1) over what is there.
    /// The range is clipped to the buffer.
    pub fn blend_span(&mut self, j: i64, i0: i64, i1: i64, color: Color, opacity: f64) {
        if j < 0 || j >= i64::from(self.height) {
            return;
        }
        let i0 = i0.max(0);
        let i1 = i1.min(i64::from(self.width));
        if i0 >= i1 {
            return;
        }
        let a = if opacity.is_nan() {
            0.0
        } else {
            opacity.clamp(0.0, 1.0)
        };
        let row = j as usize * self.width as usize;
        let span = &mut self.data[3 * (row + i0 as usize)..3 * (row + i1 as usize)];
        if a >= 1.0 {
            for px in span.chunks_exact_mut(3) {
                px.copy_from_slice(&[color.r, color.g, color.b]);
            }
        } else if a > 0.0 {
            let src = [color.r, color.g, color.b];
            for px in span.chunks_exact_mut(3) {
                for (d, s) in px.iter_mut().zip(src) {
                    let v = f64::from(s) * a + f64::from(*d) * (1.0 - a);
                    *d = v.round().clamp(0.0, 255.0) as u8;
                }
            }
        }
    }

    /// The pixels as RGB bytes, rows top to bottom (the order of PNG and most image formats).
    pub fn rgb_top_down(&self) -> Vec<u8> {
        let stride = 3 * self.width as usize;
        let mut out = Vec::with_capacity(self.data.len());
        for row in self.data.chunks_exact(stride).rev() {
            out.extend_from_slice(row);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_get_blend_and_flip() {
        let mut fb = FrameBuffer::new(3, 2, Color::WHITE).unwrap();
        fb.set(0, 0, Color::BLACK);
        fb.set(5, 5, Color::BLACK); // ignored
        assert_eq!(fb.pixel(0, 0), Some(Color::BLACK));
        assert_eq!(fb.pixel(3, 0), None);
        fb.blend_span(1, -4, 10, Color::rgb(0, 0, 255), 0.5);
        assert_eq!(fb.pixel(2, 1), Some(Color::rgb(128, 128, 255)));
        let rows = fb.rgb_top_down();
        // Top row (j = 1) first, then the bottom row starting with the black pixel.
        assert_eq!(&rows[..3], &[128, 128, 255]);
        assert_eq!(&rows[9..12], &[0, 0, 0]);
        assert!(FrameBuffer::new(0, 5, Color::WHITE).is_err());
    }
}
