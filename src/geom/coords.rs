//! [`CurvePoint`]: what the curves and the clipper need of a point, for 2D and 3D alike.

use std::fmt::Debug;
use std::ops::{Add, Mul, Sub};

/// A point the curves can be built from: 2D or 3D, f64.
pub trait CurvePoint:
    Copy + PartialEq + Debug + Add<Output = Self> + Sub<Output = Self> + Mul<f64, Output = Self>
{
    /// Number of coordinates.
    const DIM: usize;
    /// The origin.
    const ZERO: Self;
    /// Dot product.
    fn dot(self, other: Self) -> f64;
    /// Euclidean length.
    fn length(self) -> f64 {
        self.dot(self).sqrt()
    }
    /// Whether every coordinate is finite.
    fn is_finite(self) -> bool;
    /// Coordinate `axis` (0 = x, 1 = y, 2 = z); 0 for an axis the point does not have.
    fn coord(self, axis: usize) -> f64;
    /// Sets coordinate `axis`; ignored for an axis the point does not have.
    fn set_coord(&mut self, axis: usize, value: f64);
}

impl CurvePoint for glam::DVec2 {
    const DIM: usize = 2;
    const ZERO: Self = glam::DVec2::ZERO;
    fn dot(self, other: Self) -> f64 {
        glam::DVec2::dot(self, other)
    }
    fn is_finite(self) -> bool {
        glam::DVec2::is_finite(self)
    }
    fn coord(self, axis: usize) -> f64 {
        self.to_array().get(axis).copied().unwrap_or(0.0)
    }
    fn set_coord(&mut self, axis: usize, value: f64) {
        match axis {
            0 => self.x = value,
            1 => self.y = value,
            _ => {}
        }
    }
}

impl CurvePoint for glam::DVec3 {
    const DIM: usize = 3;
    const ZERO: Self = glam::DVec3::ZERO;
    fn dot(self, other: Self) -> f64 {
        glam::DVec3::dot(self, other)
    }
    fn is_finite(self) -> bool {
        glam::DVec3::is_finite(self)
    }
    fn coord(self, axis: usize) -> f64 {
        self.to_array().get(axis).copied().unwrap_or(0.0)
    }
    fn set_coord(&mut self, axis: usize, value: f64) {
        match axis {
            0 => self.x = value,
            1 => self.y = value,
            2 => self.z = value,
            _ => {}
        }
    }
}
