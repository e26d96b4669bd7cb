//! What a camera position can possibly see: the occluders within reach of it.
//!
//! A [`View`] is built once per camera position and shared by the checks of every target from
//! there, so the spatial query runs once per position, not once per target.

use glam::DVec2;

/// Occluders near one camera position.
#[derive(Debug, Clone, Default)]
pub struct View {
    pub(super) position: DVec2,
    /// Occluder indices within reach, ascending (targets first).
    pub(super) near: Vec<u32>,
    /// Their bounding boxes, `[min x, min y, max x, max y]`, in the same order: copied here so
    /// the occlusion filter of every target checked from this position scans one contiguous
    /// array.
    pub(super) boxes: Vec<[f64; 4]>,
    /// Their directions seen from `position`, as sector bits ([`super::sectors`]), in the same
    /// order.
    pub(super) masks: Vec<u64>,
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
}
