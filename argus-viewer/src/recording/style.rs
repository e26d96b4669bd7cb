//! Colours, sizes and the blueprint: how a recording looks.

use super::paths;
use rerun::blueprint::{
    Blueprint, Horizontal, Spatial3DView, TextDocumentView, TextLogView, TimePanel, TimeSeriesView,
    Vertical,
};

/// A fully covered target.
pub const COVERED: [u8; 4] = [60, 200, 90, 255];
/// A target no camera can cover.
pub const UNCOVERABLE: [u8; 4] = [230, 60, 60, 255];
/// A target the plan does not cover (planned scenario only: none, unless the plan is broken).
pub const NOT_COVERED: [u8; 4] = [240, 170, 40, 255];
/// A target with no plan yet.
pub const TARGET: [u8; 4] = [200, 200, 200, 255];
/// Obstacles.
pub const OBSTACLE: [u8; 4] = [120, 120, 130, 255];
/// Cameras and their views.
pub const CAMERA: [u8; 4] = [70, 140, 255, 255];
/// Moving targets' predicted paths, translucent orange.
pub const PREDICTED: [u8; 4] = [255, 150, 40, 160];
/// Fields of view, translucent.
pub const FOV: [u8; 4] = [70, 140, 255, 110];
/// BCPF outlines.
pub const BCPF: [u8; 4] = [180, 120, 255, 150];
/// Exact CPF boundaries.
pub const CPF: [u8; 4] = [90, 200, 255, 200];
/// AOV circles.
pub const AOV: [u8; 4] = [255, 120, 200, 120];
/// Candidate locations.
pub const CANDIDATE: [u8; 4] = [160, 160, 160, 160];
/// The greedy pick.
pub const PICK: [u8; 4] = [255, 220, 0, 255];

/// Walls and roofs of obstacles with a height: translucent grey.
pub const SOLID: [u8; 4] = [150, 150, 160, 90];

/// Route colours, one per drone, cycling.
pub const ROUTES: [[u8; 4]; 6] = [
    [255, 140, 0, 255],
    [0, 190, 190, 255],
    [220, 80, 220, 255],
    [140, 200, 40, 255],
    [255, 90, 120, 255],
    [120, 120, 255, 255],
];

/// The layout: the scene on the left; statistics and the uncovered count on the right; the
/// time panel on `greedy_step`. For a simulation: the scene, the drones' time series and the
/// event log, the time panel on `sim_time`.
pub fn blueprint(simulation: bool) -> Blueprint {
    if simulation {
        return Blueprint::new(
            Horizontal::new([
                Spatial3DView::new("Scene").with_origin("/").into(),
                Vertical::new([
                    TimeSeriesView::new("Drones").with_origin("drones").into(),
                    TimeSeriesView::new("Targets covered now (fraction)")
                        .with_origin(paths::COVERAGE)
                        .into(),
                    TextLogView::new("Events").with_origin(paths::EVENTS).into(),
                    TextDocumentView::new("Statistics")
                        .with_origin(paths::STATS)
                        .into(),
                ])
                .into(),
            ])
            .with_column_shares([2.0, 1.0]),
        )
        .with_time_panel(TimePanel::new().with_timeline(super::SIM_TIME));
    }
    Blueprint::new(
        Horizontal::new([
            Spatial3DView::new("Scene").with_origin("/").into(),
            Vertical::new([
                TextDocumentView::new("Statistics")
                    .with_origin(paths::STATS)
                    .into(),
                TimeSeriesView::new("Targets still uncovered")
                    .with_origin(paths::UNCOVERED)
                    .into(),
            ])
            .into(),
        ])
        .with_column_shares([3.0, 1.0]),
    )
    .with_time_panel(TimePanel::new().with_timeline(paths::GREEDY_STEP))
}
