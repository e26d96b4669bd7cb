//! What a camera position can possibly see: the occluders within reach of it.
//!
//! A [`View`] is built once per camera position and shared by the checks of every target from
//! there, so the spatial query runs once per position, not once per target.

use super::sectors::{Sectors, SECTORS};
use glam::DVec2;

/// Occluders near one camera position.
#[derive(Debug, Clone, Default)]
pub struct View {
    pub(super) position: DVec2,
    /// Occluder indices within reach, ascending (targets first).
    pub(super) near: Vec<u32>,
    /// Their bounding boxes, `[min x, min y, max x, max y]`, in the same order: copied here so
    /// the occlusion filter of every target checked from this position reads one contiguous
    /// array.
    pub(super) boxes: Vec<[f64; 4]>,
    /// Which of them are seen in each sector of directions ([`super::sectors`]): bit `j % 64`
    /// of `by_sector[(j / 64) * SECTORS + s]` is set when `near[j]` is seen in sector `s`. The
    /// occluders a target's triangle may meet are the union of its sectors' rows.
    pub(super) by_sector: Vec<u64>,
    /// With a position tolerance δ: the nearest occluder within δ of the position and its
    /// distance (every target then fails the clearance test); `None` without a tolerance.
    pub(super) crowded: Option<(super::Occluder, f64)>,
}

impl View {
    /// The camera position.
    pub fn position(&self) -> DVec2 {
        self.position
    }

    /// Target indices with an occluder entry here (targets are the first occluders), ascending.
    pub fn targets(&self, target_count: usize) -> impl Iterator<Item = usize> + '_ {
        let n = target_count as u32;
        self.near
            .iter()
            .take_while(move |&&i| i < n)
            .map(|&i| i as usize)
    }

    /// Index the near occluders by sector, `sectors(i)` those occluder `i` is seen in.
    ///
    /// Each row is built as a running XOR over the sectors of toggles at every arc's first
    /// sector and after its last: no loop over an arc's sectors, no branch on where it lies.
    pub(super) fn index_sectors(&mut self, sectors: impl Fn(u32) -> Sectors) {
        let View {
            near, by_sector, ..
        } = self;
        by_sector.clear();
        for group in near.chunks(64) {
            // Sector SECTORS does not exist: toggles after the last sector land there unread.
            let mut toggles = [0u64; SECTORS + 1];
            // The arcs that wrap past the last sector are on from sector 0.
            let mut on = 0;
            for (k, &i) in group.iter().enumerate() {
                let Sectors { first, last } = sectors(i);
                let bit = 1u64 << k;
                toggles[first] ^= bit;
                toggles[last + 1] ^= bit;
                on |= bit & u64::from(first > last).wrapping_neg();
            }
            by_sector.extend(toggles[..SECTORS].iter().map(|&t| {
                on ^= t;
                on
            }));
        }
    }

    /// Whether `f(j)` holds for some near occluder `j` (an index into `near`) seen in one of the
    /// sectors of `mask`; asked in ascending order, up to the first that holds.
    pub(super) fn any_seen_in(&self, mask: u64, mut f: impl FnMut(usize) -> bool) -> bool {
        for (w, row) in self.by_sector.chunks_exact(SECTORS).enumerate() {
            let mut sectors = mask;
            let mut seen = 0;
            while sectors != 0 {
                seen |= row[sectors.trailing_zeros() as usize];
                sectors &= sectors - 1;
            }
            while seen != 0 {
                if f(w * 64 + seen.trailing_zeros() as usize) {
                    return true;
                }
                seen &= seen - 1;
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn sector_rows_hold_exactly_the_occluders_seen_there() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        for n in [0, 1, 63, 64, 65, 150] {
            // Runs of every kind: single sectors, wrapping ones, the whole circle.
            let arcs: Vec<Sectors> = (0..n)
                .map(|k| match k % 5 {
                    0 => Sectors::ALL,
                    1 => {
                        let s = rng.random_range(0..SECTORS);
                        Sectors { first: s, last: s }
                    }
                    _ => Sectors {
                        first: rng.random_range(0..SECTORS),
                        last: rng.random_range(0..SECTORS),
                    },
                })
                .collect();
            let mut view = View {
                near: (0..n as u32).collect(),
                ..View::default()
            };
            view.index_sectors(|i| arcs[i as usize]);
            for (j, arc) in arcs.iter().enumerate() {
                for s in 0..SECTORS {
                    let indexed = view.by_sector[j / 64 * SECTORS + s] >> (j % 64) & 1 == 1;
                    assert_eq!(indexed, arc.mask() >> s & 1 == 1, "{arc:?}, sector {s}");
                }
                // And the query finds it from the sectors it is seen in, and only from those:
                // each sector alone, and runs of up to a half-turn, wrapping or not.
                for s in 0..SECTORS {
                    let found = view.any_seen_in(1 << s, |k| k == j);
                    assert_eq!(found, arc.mask() >> s & 1 == 1, "{arc:?} from sector {s}");
                }
                for _ in 0..20 {
                    let first = rng.random_range(0..SECTORS);
                    let query = Sectors {
                        first,
                        last: (first + rng.random_range(0..=SECTORS / 2)) % SECTORS,
                    };
                    let found = view.any_seen_in(query.mask(), |k| k == j);
                    assert_eq!(
                        found,
                        arc.mask() & query.mask() != 0,
                        "{arc:?} from {query:?}"
                    );
                }
            }
        }
    }
}
