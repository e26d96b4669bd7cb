//! Missions for real autopilots (PX4, ArduPilot): each routed drone's flight as MAVLink
//! mission items in WGS84, written as QGroundControl `.plan` files ([`qgc_plan`]) or QGC WPL
//! 110 text ([`wpl`]).
//!
//! A drone's mission is the one the simulation flies ([`crate::mission::missions`], with the
//! pads and clearance of the fleet's environment): take off above its pad to its first cruise
//! layer, the climb-over transit points as waypoints, at each camera a waypoint at the
//! camera's position with the heading and gimbal pitch of its configuration, one shot, and
//! back above the pad before returning to launch. Altitudes are relative to the drone's home
//! (its pad; MAV_FRAME_GLOBAL_RELATIVE_ALT), positions WGS84 through the scenario's `origin`
//! ([`argus_core::geo`]).
//!
//! Headings turn from the plan's counter-clockwise-from-east to MAVLink's clockwise from north:
//! `yaw = (90° − heading) mod 360°`. The firmware decides the items at a camera:
//! - **PX4**: DO_GIMBAL_MANAGER_PITCHYAW (1000) before the camera's waypoint, so the gimbal
//!   turns on the way; NAV_WAYPOINT (16) with the hold in param 1, the acceptance radius in
//!   param 2 and the yaw in param 4; IMAGE_START_CAPTURE (2000).
//! - **ArduPilot** (Copter ignores a waypoint's yaw): DO_MOUNT_CONTROL (205) before the
//!   waypoint; NAV_WAYPOINT; CONDITION_YAW (115), which holds back the IMAGE_START_CAPTURE after
//!   it until the heading is reached; NAV_LOITER_TIME (19) at the camera for the dwell and the
//!   longest turn, so the drone stays while it turns and shoots.

use crate::airspace::Airspace;
use crate::environment::Environment;
use crate::error::MissionError;
use crate::mission::Task;
use crate::options::SimOptions;
use argus_core::file::{by_drone, Plan};
use argus_core::geo::{compass_deg, EnuFrame, Geodetic};
use argus_core::names::UnknownName;
use argus_core::Scenario;
use glam::DVec3;
use std::str::FromStr;

mod qgc;
mod wpl;
pub use qgc::qgc_plan;
pub use wpl::wpl;

/// The acceptance radius of every waypoint when the plan has no positioning tolerance, m.
pub const DEFAULT_ACCEPTANCE_M: f64 = 0.5;

/// MAVLink commands written (common.xml).
pub mod command {
    /// NAV_WAYPOINT: p1 hold s, p2 acceptance radius m, p4 yaw deg.
    pub const NAV_WAYPOINT: u16 = 16;
    /// NAV_LOITER_TIME: p1 seconds.
    pub const NAV_LOITER_TIME: u16 = 19;
    /// NAV_RETURN_TO_LAUNCH.
    pub const NAV_RETURN_TO_LAUNCH: u16 = 20;
    /// NAV_TAKEOFF: p7 altitude.
    pub const NAV_TAKEOFF: u16 = 22;
    /// CONDITION_YAW: p1 angle deg (clockwise from north), p2 rate deg/s, p3 direction, p4
    /// relative.
    pub const CONDITION_YAW: u16 = 115;
    /// DO_MOUNT_CONTROL: p1 pitch deg, p3 yaw deg, p7 mount mode.
    pub const DO_MOUNT_CONTROL: u16 = 205;
    /// DO_GIMBAL_MANAGER_PITCHYAW: p1 pitch deg, p2 yaw deg, p5 flags, p7 gimbal id.
    pub const DO_GIMBAL_MANAGER_PITCHYAW: u16 = 1000;
    /// IMAGE_START_CAPTURE: p1 camera id, p2 interval s, p3 count.
    pub const IMAGE_START_CAPTURE: u16 = 2000;
}

/// MAV_FRAME_GLOBAL (altitude above mean sea level).
pub const FRAME_GLOBAL: u8 = 0;
/// MAV_FRAME_MISSION: items without a position.
pub const FRAME_MISSION: u8 = 2;
/// MAV_FRAME_GLOBAL_RELATIVE_ALT (altitude relative to home).
pub const FRAME_RELATIVE_ALT: u8 = 3;

/// MAV_MOUNT_MODE_MAVLINK_TARGETING.
const MOUNT_MODE_MAVLINK_TARGETING: f64 = 2.0;

/// The autopilot a mission is written for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Firmware {
    /// PX4 (MAV_AUTOPILOT_PX4, 12).
    Px4,
    /// ArduPilot Copter (MAV_AUTOPILOT_ARDUPILOTMEGA, 3).
    ArduPilot,
}

impl Firmware {
    /// MAV_AUTOPILOT, QGroundControl's `firmwareType`.
    pub fn autopilot(self) -> u8 {
        match self {
            Firmware::Px4 => 12,
            Firmware::ArduPilot => 3,
        }
    }
}

impl FromStr for Firmware {
    type Err = UnknownName;

    /// `px4` or `ardupilot`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "px4" => Ok(Firmware::Px4),
            "ardupilot" => Ok(Firmware::ArduPilot),
            other => Err(UnknownName::new("firmware", other, "px4 or ardupilot")),
        }
    }
}

/// One MAVLink mission item: `params[4..7]` are latitude, longitude (degrees) and altitude
/// (m, by `frame`) for items with a position, NaN where a parameter is left to the autopilot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MissionItem {
    /// MAV_CMD.
    pub command: u16,
    /// MAV_FRAME.
    pub frame: u8,
    /// param1 … param7.
    pub params: [f64; 7],
}

impl MissionItem {
    fn at(command: u16, p: Geodetic, relative_alt: f64, first: [f64; 4]) -> Self {
        MissionItem {
            command,
            frame: FRAME_RELATIVE_ALT,
            params: [
                first[0],
                first[1],
                first[2],
                first[3],
                p.lat_deg,
                p.lon_deg,
                relative_alt,
            ],
        }
    }

    fn action(command: u16, params: [f64; 7]) -> Self {
        MissionItem {
            command,
            frame: FRAME_MISSION,
            params,
        }
    }
}

/// One drone's mission.
#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    /// The drone's name in the plan's routes (`d1`, …).
    pub drone: String,
    /// The mission's name: the drone's when it flies one sortie, else the drone's and the
    /// sortie's (`d1-s2`) ([`argus_core::file::route_names`]).
    pub name: String,
    /// Its home: its take-off pad, WGS84 (`alt_m`: the origin's altitude plus the pad's z).
    pub home: Geodetic,
    /// The plan cameras it visits, in order.
    pub cameras: Vec<String>,
    /// The items, in order.
    pub items: Vec<MissionItem>,
    /// Cruise speed, m/s.
    pub cruise_mps: f64,
    /// The geofence: the airspace the simulator holds the fleet to ([`Airspace`]) seen from
    /// above, a polygon (WGS84, counter-clockwise).
    pub fence: Vec<Geodetic>,
    /// The airspace's ceiling above the drone's home, m: for the autopilot's own altitude
    /// fence (PX4's `GF_MAX_VER_DIST`, ArduPilot's `FENCE_ALT_MAX`), which a `.plan` file
    /// cannot carry.
    pub ceiling_m: f64,
}

/// Why missions cannot be written.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExportError {
    /// The scenario is not geo-referenced.
    #[error(
        "the scenario has no origin: add \"origin\": {{\"lat_deg\", \"lon_deg\", \"alt_m\"}} (the WGS84 position of its (0, 0, 0)) and plan again"
    )]
    NoOrigin,
    /// The plan has no routes.
    #[error("the plan has no routes: plan with a fleet (argus plan SCENARIO --drones K -o PLAN)")]
    NoRoutes,
    /// The scenario has no fleet to take altitudes, speed and dwell from.
    #[error(
        "the scenario has no fleet section: add \"fleet\" (its altitude_m, speed_mps, dwell_s and depot are flown)"
    )]
    NoFleet,
    /// A 2D plan's cameras would be flown lower than a drone can hold.
    #[error("fleet.altitude_m is {0} m: a 2D plan's cameras are flown at it; give at least 1 m")]
    TooLow(f64),
    /// The mission cannot be flown.
    #[error("{0}")]
    Mission(#[from] MissionError),
}

/// The missions of every routed drone of `plan`, one per sortie (routes that visit no camera
/// are left out), for `firmware`. Each mission takes off from the drone's pad and returns to
/// it: a sortie on one battery.
///
/// ```
/// use argus_sim::export::{missions, Firmware};
/// // Geo-referenced, with a fleet of two drones.
/// let s = argus_core::file::read_scenario("../datasets/field-sitl.json".as_ref()).unwrap();
/// let mut plan = argus_core::plan(&s, &Default::default()).unwrap();
/// plan.routes = argus_sim::route(&s, &plan, s.fleet.as_ref().unwrap(), 1).unwrap().routes;
/// let m = missions(&s, &plan, Firmware::Px4).unwrap();
/// assert_eq!(m.len(), 2);
/// assert_eq!(m[0].items.first().unwrap().command, 22); // take-off
/// assert_eq!(m[0].items.last().unwrap().command, 20); // return to launch
/// ```
pub fn missions(
    scenario: &Scenario,
    plan: &Plan,
    firmware: Firmware,
) -> Result<Vec<Mission>, ExportError> {
    let origin = plan
        .origin
        .or(scenario.origin)
        .ok_or(ExportError::NoOrigin)?;
    if plan.routes.is_empty() {
        return Err(ExportError::NoRoutes);
    }
    let fleet = scenario.fleet.as_ref().ok_or(ExportError::NoFleet)?;
    if !scenario.is_3d() && fleet.altitude < 1.0 {
        return Err(ExportError::TooLow(fleet.altitude));
    }
    let frame = EnuFrame::new(origin);
    let o = SimOptions::for_fleet(fleet, Environment::of(fleet));
    let pads = o.pads();
    let tasks = o.missions(scenario, plan)?;
    let radius = match plan.pose_tolerance().horizontal {
        r if r > 0.0 => r,
        _ => DEFAULT_ACCEPTANCE_M,
    };
    let air = Airspace::of(scenario, Some(plan), &tasks, &o);
    let fence = fence(&air, &frame);
    let mut out = Vec::new();
    for (k, (routes, tasks)) in by_drone(&plan.routes).iter().zip(&tasks).enumerate() {
        let home = pads.of(k);
        let writer = Writer {
            frame: &frame,
            home,
            radius,
            yaw_rate_deg: fleet.yaw_rate.to_degrees(),
            firmware,
        };
        // The drone's task list is its sorties, a battery swap between two.
        let sorties = tasks.split(|t| matches!(t, Task::Swap { .. }));
        for (route, tasks) in routes.iter().zip(sorties) {
            if route.cameras.is_empty() {
                continue;
            }
            out.push(Mission {
                drone: route.drone.clone(),
                name: route.name(routes.len()),
                home: frame.to_geodetic(home),
                cameras: route.cameras.clone(),
                items: writer.items(tasks),
                cruise_mps: fleet.speed_mps,
                fence: fence.clone(),
                ceiling_m: air.max.z - home.z,
            });
        }
    }
    Ok(out)
}

/// What one drone's items are written with.
struct Writer<'a> {
    frame: &'a EnuFrame,
    /// The drone's pad, local.
    home: DVec3,
    radius: f64,
    yaw_rate_deg: f64,
    firmware: Firmware,
}

impl Writer<'_> {
    /// A waypoint at local `p` (hold `hold_s`, yaw `yaw` degrees or NaN).
    fn waypoint(&self, p: DVec3, hold_s: f64, yaw: f64) -> MissionItem {
        MissionItem::at(
            command::NAV_WAYPOINT,
            self.frame.to_geodetic(p),
            p.z - self.home.z,
            [hold_s, self.radius, 0.0, yaw],
        )
    }

    fn items(&self, tasks: &[Task]) -> Vec<MissionItem> {
        let mut items = Vec::new();
        let mut took_off = false;
        // Where the last transit ended: a shot is taken there.
        let mut at = self.home;
        for (i, task) in tasks.iter().enumerate() {
            match task {
                Task::Fly { points, .. } => {
                    at = *points.last().expect("a path ends at its goal");
                    let mut points = points.as_slice();
                    if !took_off {
                        // The first point is straight above the pad: the take-off altitude.
                        let first = points[0];
                        items.push(MissionItem::at(
                            command::NAV_TAKEOFF,
                            self.frame.to_geodetic(self.home),
                            first.z - self.home.z,
                            [0.0, 0.0, 0.0, f64::NAN],
                        ));
                        took_off = true;
                        if first.truncate().distance(self.home.truncate()) < 1e-6 {
                            points = &points[1..];
                        }
                    }
                    // A camera's own waypoint is written with its shot.
                    let shot = matches!(tasks.get(i + 1), Some(Task::Capture { .. }));
                    let transit = if shot {
                        &points[..points.len().saturating_sub(1)]
                    } else {
                        points
                    };
                    for &p in transit {
                        items.push(self.waypoint(p, 0.0, f64::NAN));
                    }
                }
                Task::Capture {
                    yaw, tilt, dwell_s, ..
                } => {
                    self.shot(
                        &mut items,
                        at,
                        yaw.to_degrees(),
                        tilt.to_degrees(),
                        *dwell_s,
                    );
                }
                Task::Track(_) | Task::Swap { .. } => {}
                Task::Land => {
                    items.push(MissionItem::action(command::NAV_RETURN_TO_LAUNCH, [0.0; 7]))
                }
            }
        }
        items
    }

    /// The items of one shot at local `at`, heading `heading_deg` (counter-clockwise from
    /// east) and gimbal pitch `pitch_deg`.
    fn shot(
        &self,
        items: &mut Vec<MissionItem>,
        at: DVec3,
        heading_deg: f64,
        pitch_deg: f64,
        dwell_s: f64,
    ) {
        let yaw = compass_deg(heading_deg);
        let capture = MissionItem::action(
            command::IMAGE_START_CAPTURE,
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        );
        match self.firmware {
            Firmware::Px4 => {
                items.push(MissionItem::action(
                    command::DO_GIMBAL_MANAGER_PITCHYAW,
                    [pitch_deg, 0.0, f64::NAN, f64::NAN, 0.0, 0.0, 0.0],
                ));
                items.push(self.waypoint(at, dwell_s, yaw));
                items.push(capture);
            }
            Firmware::ArduPilot => {
                items.push(MissionItem::action(
                    command::DO_MOUNT_CONTROL,
                    [
                        pitch_deg,
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                        MOUNT_MODE_MAVLINK_TARGETING,
                    ],
                ));
                items.push(self.waypoint(at, 0.0, f64::NAN));
                items.push(MissionItem::action(
                    command::CONDITION_YAW,
                    [yaw, self.yaw_rate_deg, 0.0, 0.0, 0.0, 0.0, 0.0],
                ));
                items.push(capture);
                // Stay while turning (at most half a turn) and holding the dwell.
                let hold = dwell_s + 180.0 / self.yaw_rate_deg.max(1e-9);
                items.push(MissionItem::at(
                    command::NAV_LOITER_TIME,
                    self.frame.to_geodetic(at),
                    at.z - self.home.z,
                    [hold.ceil(), 0.0, 0.0, f64::NAN],
                ));
            }
        }
    }
}

/// The airspace the simulator holds the fleet to ([`Airspace::of`]) seen from above,
/// counter-clockwise, in WGS84.
fn fence(air: &Airspace, frame: &EnuFrame) -> Vec<Geodetic> {
    air.corners()
        .into_iter()
        .map(|p| frame.to_geodetic(p.extend(0.0)))
        .collect()
}
