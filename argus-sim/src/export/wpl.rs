//! QGC WPL 110: the plain-text mission format of QGroundControl and MAVProxy, read by
//! pymavlink's `mavwp` loader.

use super::{Mission, FRAME_GLOBAL};
use std::fmt::Write as _;

/// `mission` as QGC WPL 110: the header, row 0 the home (MAV_FRAME_GLOBAL, altitude above mean
/// sea level, as ArduPilot and QGroundControl write it), then one tab-separated row per item:
/// `index current frame command p1 p2 p3 p4 lat lon alt autocontinue` (NaN as `nan`).
///
/// ```
/// # use argus_sim::export::{wpl, Mission, MissionItem};
/// # use argus_core::geo::Geodetic;
/// let home = Geodetic { lat_deg: 47.4, lon_deg: 8.5, alt_m: 488.0 };
/// let m = Mission { drone: "d1".into(), name: "d1".into(), home, cameras: vec![], cruise_mps: 3.0,
///     items: vec![MissionItem { command: 20, frame: 2, params: [0.0; 7] }], fence: vec![], ceiling_m: 30.0 };
/// let text = wpl(&m);
/// let rows: Vec<&str> = text.lines().collect();
/// assert_eq!(rows[0], "QGC WPL 110");
/// assert!(rows[1].starts_with("0\t1\t0\t16\t"));
/// assert!(rows[2].starts_with("1\t0\t2\t20\t"));
/// ```
pub fn wpl(mission: &Mission) -> String {
    let mut text = String::from("QGC WPL 110\n");
    let h = mission.home;
    let row = |text: &mut String, k: usize, current: u8, frame: u8, command: u16, p: [f64; 7]| {
        let num = |v: f64| {
            if v.is_finite() {
                format!("{v}")
            } else {
                "nan".to_string()
            }
        };
        let _ = writeln!(
            text,
            "{k}\t{current}\t{frame}\t{command}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t1",
            num(p[0]),
            num(p[1]),
            num(p[2]),
            num(p[3]),
            num(p[4]),
            num(p[5]),
            num(p[6])
        );
    };
    row(
        &mut text,
        0,
        1,
        FRAME_GLOBAL,
        super::command::NAV_WAYPOINT,
        [0.0, 0.0, 0.0, 0.0, h.lat_deg, h.lon_deg, h.alt_m],
    );
    for (k, item) in mission.items.iter().enumerate() {
        row(&mut text, k + 1, 0, item.frame, item.command, item.params);
    }
    text
}
