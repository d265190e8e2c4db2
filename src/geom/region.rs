//! Polygon regions: an outline with optional holes.

use super::point::Point;
use super::scalar::Scalar;
use crate::exact::Rational;

/// A polygonal region: simple outline minus simple holes. Validation
/// (`super::validate`) establishes that the outline is simple, that holes lie
/// inside it and do not overlap; after normalization the outline is
/// counter-clockwise and holes are clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Region<T> {
    /// Outer boundary.
    pub outline: Vec<Point<T>>,
    /// Holes.
    pub holes: Vec<Vec<Point<T>>>,
}

/// Exact region.
pub type QRegion = Region<Rational>;

impl<T: Scalar> Region<T> {
    /// Region without holes.
    pub fn simple(outline: Vec<Point<T>>) -> Self {
        Region {
            outline,
            holes: vec![],
        }
    }

    /// f64 copy.
    pub fn approx(&self) -> Region<f64> {
        Region {
            outline: self.outline.iter().map(|p| p.approx()).collect(),
            holes: self
                .holes
                .iter()
                .map(|h| h.iter().map(|p| p.approx()).collect())
                .collect(),
        }
    }

    /// Total vertex count.
    pub fn vertex_count(&self) -> usize {
        self.outline.len() + self.holes.iter().map(|h| h.len()).sum::<usize>()
    }
}
