//! The maximal cliques of circular arcs, in sweep order: the angular sweep's core (paper
//! §5.2), over the heading arcs from which each visible target is seen whole.

use crate::geometry::normalize_pos;
use std::f64::consts::TAU;

/// The maximal cliques of closed circular arcs, each given as `(start, length)` with the start
/// in `[0, 2π)`: `visit(active, centre, half)` is called once per clique, in sweep order, with
/// the arcs that belong to it and the common arc `centre ± half`. (Over 180°, a clique can be
/// contained in another one found elsewhere on the circle; callers that need it drop those.)
///
/// ```
/// use argus_core::sweep::arc_cliques;
/// // Two overlapping arcs and a separate one.
/// let arcs = [(0.0, 1.0), (0.5, 1.0), (3.0, 0.2)];
/// let mut cliques = Vec::new();
/// arc_cliques(&arcs, |active, centre, half| cliques.push((active.to_vec(), centre, half)));
/// assert_eq!(cliques.len(), 2);
/// assert_eq!(cliques[0].0, vec![true, true, false]);
/// assert!((cliques[0].1 - 0.75).abs() < 1e-12 && (cliques[0].2 - 0.25).abs() < 1e-12);
/// assert_eq!(cliques[1].0, vec![false, false, true]);
/// ```
pub fn arc_cliques(arcs: &[(f64, f64)], visit: impl FnMut(&[bool], f64, f64)) {
    CliqueScratch::default().visit(arcs, visit);
}

/// The buffers of [`arc_cliques`].
#[derive(Debug, Clone, Default)]
pub(super) struct CliqueScratch {
    /// Events packed as [`event`] makes them, so that sorting compares integers.
    events: Vec<u128>,
    /// The arcs' starts, sorted, before they are merged into `events`.
    starts: Vec<u128>,
    /// The arcs' ends, in sweep order, before they are merged into `events`.
    ends: Vec<u128>,
    active: Vec<bool>,
}

/// An arc's start (`kind` 0) or end (`kind` 1) at `angle` (in `[0, 2π)`, or −0), packed so that
/// integer order is the sweep's order: by angle, starts before ends, then by arc.
fn event(angle: f64, kind: u8, arc: usize) -> u128 {
    u128::from(crate::order::key(angle)) << 64 | u128::from(kind) << 32 | arc as u128
}

/// The angle, kind and arc of a packed [`event`].
fn unpack(e: u128) -> (f64, u8, usize) {
    let angle = crate::order::from_key((e >> 64) as u64);
    (angle, (e >> 32) as u8 & 1, e as u32 as usize)
}

impl CliqueScratch {
    /// The arcs' starts and ends as [`event`]s into `events`, in sweep order; whether the ends,
    /// taken in the starts' order, had to be sorted anew.
    fn sort_events(&mut self, arcs: &[(f64, f64)]) -> bool {
        let CliqueScratch {
            events,
            starts,
            ends,
            ..
        } = self;
        // The keys are distinct, so the sorted order is the only one.
        starts.clear();
        starts.extend(arcs.iter().enumerate().map(|(i, &(lo, _))| event(lo, 0, i)));
        starts.sort_unstable();
        // The sweep's arcs belong to targets whose directions do not overlap, so their ends
        // come in the order of their starts, from some point on: taken in that order and
        // rotated to the least, they are sorted; otherwise (other callers' arcs) sorted anew.
        ends.clear();
        ends.extend(starts.iter().map(|&e| {
            let i = unpack(e).2;
            event(normalize_pos(arcs[i].0 + arcs[i].1), 1, i)
        }));
        let least = (0..ends.len()).min_by_key(|&k| ends[k]).unwrap_or(0);
        ends.rotate_left(least);
        let resorted = !ends.is_sorted();
        if resorted {
            ends.sort_unstable();
        }
        // Merged without a branch on which list is ahead, past a sentinel at the end of each.
        starts.push(u128::MAX);
        ends.push(u128::MAX);
        events.clear();
        let (mut a, mut b) = (0, 0);
        for _ in 0..2 * arcs.len() {
            let (x, y) = (starts[a], ends[b]);
            let take_start = x < y;
            events.push(if take_start { x } else { y });
            a += usize::from(take_start);
            b += usize::from(!take_start);
        }
        resorted
    }

    pub(super) fn visit(&mut self, arcs: &[(f64, f64)], mut visit: impl FnMut(&[bool], f64, f64)) {
        if arcs.is_empty() {
            return;
        }
        self.sort_events(arcs);
        let CliqueScratch { events, active, .. } = self;
        active.clear();
        active.extend(arcs.iter().map(|&(lo, len)| lo + len >= TAU));
        // A clique is complete at an end that directly follows a start (cyclically: the first
        // event follows the last, a turn earlier). Its common arc runs from that start, the
        // latest of its arcs', to this end, the earliest.
        let last = unpack(events[events.len() - 1]);
        let (mut after_start, mut previous) = (last.1 == 0, last.0 - TAU);
        for (angle, kind, i) in events.iter().map(|&e| unpack(e)) {
            let start = kind == 0;
            if !start & after_start {
                let half = (angle - previous) * 0.5;
                visit(active, angle - half, half);
            }
            active[i] = start;
            after_start = start;
            previous = angle;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn events_come_in_sweep_order_whether_or_not_the_arcs_overlap() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut scratch = CliqueScratch::default();
        let (mut rotated, mut resorted) = (0, 0);
        for case in 0..20_000 {
            let n = rng.random_range(1..16);
            // Half the cases as the sweep makes them: arcs of one length θ − w after disjoint
            // spans of widths w, so that the ends follow the starts' order; the rest anything,
            // on a coarse grid half the time so that angles coincide.
            let arcs: Vec<(f64, f64)> = if case % 2 == 0 {
                let aov = rng.random_range(0.5..3.0);
                let mut at = rng.random_range(0.0..TAU);
                (0..n)
                    .map(|_| {
                        let w = rng.random_range(0.0..(TAU / n as f64).min(aov));
                        let arc = (normalize_pos(at + w - aov * 0.5), aov - w);
                        at += w + rng.random_range(0.0..TAU / n as f64 - w);
                        arc
                    })
                    .collect()
            } else {
                let grid = case % 4 == 1;
                (0..n)
                    .map(|_| {
                        let lo = rng.random_range(0.0..TAU);
                        let len = rng.random_range(0.0..TAU);
                        if grid {
                            ((lo * 4.0).floor() / 4.0, (len * 4.0).floor() / 4.0)
                        } else {
                            (lo, len)
                        }
                    })
                    .collect()
            };
            let mut all: Vec<u128> = arcs
                .iter()
                .enumerate()
                .flat_map(|(i, &(lo, len))| [event(lo, 0, i), event(normalize_pos(lo + len), 1, i)])
                .collect();
            all.sort_unstable();
            // Both ways of putting the ends in order are taken: rotated, or sorted anew.
            if scratch.sort_events(&arcs) {
                resorted += 1;
            } else {
                rotated += 1;
            }
            assert_eq!(scratch.events, all, "{arcs:?}");
        }
        assert!(rotated > 5_000 && resorted > 5_000, "{rotated} {resorted}");
    }

    #[test]
    fn packed_events_sort_as_angle_kind_arc_and_unpack_exactly() {
        let angles = [-0.0, 0.0, 1e-300, 0.5, 0.5000000000000001, 3.0, TAU - 1e-15];
        let mut plain = Vec::new();
        for (k, &a) in angles.iter().enumerate() {
            for kind in [1u8, 0] {
                for arc in [7usize, 2] {
                    plain.push((a, kind, arc + k));
                }
            }
        }
        let mut packed: Vec<u128> = plain.iter().map(|&(a, k, i)| event(a, k, i)).collect();
        packed.sort_unstable();
        plain.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
        let unpacked: Vec<(f64, u8, usize)> = packed.into_iter().map(unpack).collect();
        assert_eq!(unpacked.len(), plain.len());
        for (u, p) in unpacked.iter().zip(&plain) {
            assert_eq!((u.0.to_bits(), u.1, u.2), (p.0.to_bits(), p.1, p.2));
        }
    }
}
