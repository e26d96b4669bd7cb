//! QGroundControl's `.plan` file: plan version 1, mission version 2, geoFence and rallyPoints
//! version 2, the versions that QGroundControl and MAVSDK's importer both read.

use super::{Firmware, Mission};
use serde_json::{json, Value};

/// MAV_TYPE_QUADROTOR.
const QUADROTOR: u8 = 2;

/// `mission` as a QGroundControl `.plan` file for `firmware`: its items as SimpleItems (NaN
/// parameters as `null`), the home as `plannedHomePosition` (altitude above mean sea level),
/// the cruise speed, and the geofence as one inclusion polygon.
///
/// ```
/// # use argus_sim::export::{qgc_plan, Firmware, Mission, MissionItem};
/// # use argus_core::geo::Geodetic;
/// let home = Geodetic { lat_deg: 47.4, lon_deg: 8.5, alt_m: 488.0 };
/// let m = Mission { drone: "d1".into(), name: "d1".into(), home, cameras: vec![], cruise_mps: 3.0,
///     items: vec![MissionItem { command: 20, frame: 2, params: [0.0; 7] }], fence: vec![home; 3], ceiling_m: 30.0 };
/// let plan: serde_json::Value = serde_json::from_str(&qgc_plan(&m, Firmware::Px4)).unwrap();
/// assert_eq!(plan["mission"]["firmwareType"], 12);
/// assert_eq!(plan["mission"]["items"][0]["command"], 20);
/// ```
pub fn qgc_plan(mission: &Mission, firmware: Firmware) -> String {
    let param = |v: f64| if v.is_finite() { json!(v) } else { Value::Null };
    let items: Vec<Value> = mission
        .items
        .iter()
        .enumerate()
        .map(|(k, item)| {
            json!({
                "type": "SimpleItem",
                "autoContinue": true,
                "command": item.command,
                "doJumpId": k + 1,
                "frame": item.frame,
                "params": item.params.iter().map(|&v| param(v)).collect::<Vec<_>>(),
            })
        })
        .collect();
    let h = mission.home;
    let fence: Vec<Value> = mission
        .fence
        .iter()
        .map(|g| json!([g.lat_deg, g.lon_deg]))
        .collect();
    let plan = json!({
        "fileType": "Plan",
        "version": 1,
        "groundStation": "QGroundControl",
        "mission": {
            "version": 2,
            "firmwareType": firmware.autopilot(),
            "vehicleType": QUADROTOR,
            "cruiseSpeed": mission.cruise_mps,
            "hoverSpeed": mission.cruise_mps,
            "plannedHomePosition": [h.lat_deg, h.lon_deg, h.alt_m],
            "items": items,
        },
        "geoFence": {
            "version": 2,
            "circles": [],
            "polygons": [{"inclusion": true, "polygon": fence, "version": 1}],
        },
        "rallyPoints": {"version": 2, "points": []},
    });
    let mut text = serde_json::to_string_pretty(&plan).expect("JSON values serialise");
    text.push('\n');
    text
}
