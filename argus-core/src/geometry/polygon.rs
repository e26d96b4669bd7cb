//! Point in polygon.

use super::{orient, Side};
use glam::DVec2;

/// Winding number of the closed polygon `pts` around `p` (Sunday's algorithm with exact
/// orientation signs). Zero means outside; a point on the boundary may go either way, which
/// does not matter to the coverage model: an edge through the camera blocks every sightline
/// anyway.
///
/// ```
/// use argus_core::geometry::winding_number;
/// use glam::DVec2;
/// let square = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
/// assert_eq!(winding_number(&square, DVec2::splat(0.5)), 1);
/// assert_eq!(winding_number(&square, DVec2::splat(1.5)), 0);
/// ```
pub fn winding_number(pts: &[DVec2], p: DVec2) -> i32 {
    let n = pts.len();
    let mut wn = 0;
    for i in 0..n {
        let (u, v) = (pts[i], pts[(i + 1) % n]);
        if u.y <= p.y {
            if v.y > p.y && orient(u, v, p) == Side::Left {
                wn += 1;
            }
        } else if v.y <= p.y && orient(u, v, p) == Side::Right {
            wn -= 1;
        }
    }
    wn
}
