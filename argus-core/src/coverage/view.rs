//! What a camera position can possibly see: the occluders within reach of it.
//!
//! A [`View`] is built once per camera position and shared by the checks of every target from
//! there, so the spatial query runs once per position, not once per target.

use super::sectors::SECTORS;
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

    /// Index the near occluders by sector, `mask(i)` the sectors occluder `i` is seen in.
    pub(super) fn index_sectors(&mut self, mask: impl Fn(u32) -> u64) {
        let View {
            near, by_sector, ..
        } = self;
        by_sector.clear();
        by_sector.resize(near.len().div_ceil(64) * SECTORS, 0);
        for (j, &i) in near.iter().enumerate() {
            let row = &mut by_sector[j / 64 * SECTORS..][..SECTORS];
            let bit = 1u64 << (j % 64);
            let mut sectors = mask(i);
            while sectors != 0 {
                row[sectors.trailing_zeros() as usize] |= bit;
                sectors &= sectors - 1;
            }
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
