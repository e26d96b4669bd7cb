//! Plane geometry used by the coverage model: angles, exact orientation signs, segments.
//!
//! Everything is `f64`. Signs that decide a predicate come from [`orient()`], which is exact for
//! any finite input; nothing in here compares a computed coordinate with another one.

pub mod angle;
pub mod orient;
pub mod polygon;
pub mod segment;

pub use angle::{angle_between, normalize_pos, normalize_signed, polar};
pub use orient::{orient, Side};
pub use polygon::winding_number;
pub use segment::{point_segment_distance, segments_intersect, Segment};
