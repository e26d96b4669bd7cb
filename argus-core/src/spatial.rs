//! A uniform grid over segments, answering "which segments come within `r` of `p`?".
//!
//! Queries return a superset of the segments within `r` (bounding-box test), sorted by index,
//! so callers that stop at the first hit are deterministic.

use crate::geometry::Segment;
use glam::DVec2;

/// Segments bucketed by the grid cells their bounding boxes overlap.
#[derive(Debug, Clone)]
pub struct SegmentGrid {
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    /// The segments of cell `c` (row-major) are `members[starts[c]..starts[c + 1]]`: a row of
    /// cells is one contiguous run, scanned by a query without a loop per cell.
    starts: Vec<u32>,
    members: Vec<u32>,
    boxes: Vec<(DVec2, DVec2)>,
}

impl SegmentGrid {
    /// Bucket `segments` into square cells of side about `cell` (clamped so the grid stays
    /// small for huge scenes).
    pub fn new(segments: &[Segment], cell: f64) -> Self {
        let boxes: Vec<_> = segments.iter().map(Segment::bbox).collect();
        let (lo, hi) = boxes.iter().fold(
            (DVec2::splat(f64::MAX), DVec2::splat(f64::MIN)),
            |(lo, hi), b| (lo.min(b.0), hi.max(b.1)),
        );
        if boxes.is_empty() {
            return SegmentGrid {
                origin: DVec2::ZERO,
                cell: 1.0,
                nx: 1,
                ny: 1,
                starts: vec![0, 0],
                members: Vec::new(),
                boxes,
            };
        }
        let extent = (hi - lo).max(DVec2::splat(1e-9));
        const MAX_CELLS_PER_AXIS: f64 = 512.0;
        let cell = cell
            .max(extent.x / MAX_CELLS_PER_AXIS)
            .max(extent.y / MAX_CELLS_PER_AXIS)
            .max(1e-9);
        let nx = (extent.x / cell).floor() as usize + 1;
        let ny = (extent.y / cell).floor() as usize + 1;
        let mut cells = vec![Vec::new(); nx * ny];
        let mut grid = SegmentGrid {
            origin: lo,
            cell,
            nx,
            ny,
            starts: Vec::new(),
            members: Vec::new(),
            boxes,
        };
        for (i, b) in grid.boxes.iter().enumerate() {
            let (x0, y0) = grid.cell_of(b.0);
            let (x1, y1) = grid.cell_of(b.1);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    cells[y * nx + x].push(i as u32);
                }
            }
        }
        grid.starts.push(0);
        for c in &cells {
            grid.members.extend(c);
            grid.starts.push(grid.members.len() as u32);
        }
        grid
    }

    fn cell_of(&self, p: DVec2) -> (usize, usize) {
        let q = ((p - self.origin) / self.cell).floor();
        let x = q.x.clamp(0.0, (self.nx - 1) as f64) as usize;
        let y = q.y.clamp(0.0, (self.ny - 1) as f64) as usize;
        (x, y)
    }

    /// Indices of segments whose bounding box comes within `r` of `p`, ascending, into `out`.
    pub fn near(&self, p: DVec2, r: f64, out: &mut Vec<u32>) {
        out.clear();
        // A segment can sit in several cells: a bit per segment removes the repeats and
        // gives the ascending order without sorting.
        let mut found = vec![0u64; self.boxes.len().div_ceil(64)];
        let (x0, y0) = self.cell_of(p - DVec2::splat(r));
        let (x1, y1) = self.cell_of(p + DVec2::splat(r));
        for y in y0..=y1 {
            let (first, last) = (y * self.nx + x0, y * self.nx + x1);
            let row = self.starts[first] as usize..self.starts[last + 1] as usize;
            for &i in &self.members[row] {
                let (lo, hi) = self.boxes[i as usize];
                let d = (lo - p).max(p - hi).max(DVec2::ZERO);
                // Set without a branch: which boxes are in range is unpredictable.
                found[i as usize / 64] |= u64::from(d.length_squared() <= r * r) << (i % 64);
            }
        }
        for (w, &bits) in found.iter().enumerate() {
            let mut bits = bits;
            while bits != 0 {
                out.push(w as u32 * 64 + bits.trailing_zeros());
                bits &= bits - 1;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_returns_every_segment_within_range_once() {
        let segs: Vec<_> = (0..50)
            .map(|i| {
                let x = i as f64;
                Segment::new(DVec2::new(x, 0.0), DVec2::new(x + 3.0, 1.0))
            })
            .collect();
        let grid = SegmentGrid::new(&segs, 2.0);
        let mut out = Vec::new();
        let p = DVec2::new(20.0, 5.0);
        grid.near(p, 6.0, &mut out);
        let expected: Vec<u32> = (0..50u32)
            .filter(|&i| crate::geometry::point_segment_distance(p, &segs[i as usize]) <= 6.0)
            .collect();
        for e in &expected {
            assert!(out.contains(e), "missing {e}");
        }
        let mut sorted = out.clone();
        sorted.dedup();
        assert_eq!(sorted, out);
    }
}
