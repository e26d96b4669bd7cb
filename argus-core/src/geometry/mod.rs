//! Plane geometry used by the coverage model: angles, exact orientation signs, segments, and
//! the arcs and segments that bound placement fields.
//!
//! Everything is `f64`. Signs that decide a predicate come from [`orient()`], which is exact for
//! any finite input; nothing in here compares a computed coordinate with another one.

pub mod angle;
pub mod curve;
pub mod orient;
pub mod polygon;
pub mod segment;

pub use angle::{angle_between, atan2, normalize_pos, normalize_signed, polar};
pub use curve::{Crossing, Curve};
pub use orient::{orient, Side};
pub use polygon::winding_number;
pub use segment::{point_segment_distance, segments_intersect, Segment};
