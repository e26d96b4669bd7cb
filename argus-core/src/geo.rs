//! Geo-referencing: a scenario's local ENU frame (x east, y north, z up, metres) tied to a
//! WGS84 origin, and the conversions ENU ↔ geodetic through ECEF.
//!
//! The ellipsoid is WGS84 (a = 6 378 137 m, f = 1/298.257223563). Geodetic → ECEF is closed
//! form; ECEF → geodetic iterates the latitude a fixed number of times
//! ([`LATITUDE_ITERATIONS`]), which converges to well below a millimetre on and near the
//! Earth's surface, poles included, and keeps the result the same on every machine.
//!
//! ```
//! use argus_core::geo::{EnuFrame, Geodetic};
//! let frame = EnuFrame::new(Geodetic { lat_deg: 52.2053, lon_deg: 0.1218, alt_m: 20.0 });
//! let p = glam::DVec3::new(1000.0, 2000.0, 30.0);
//! let g = frame.to_geodetic(p);
//! assert!((g.lat_deg - 52.223273018541896).abs() < 1e-9); // pymap3d's enu2geodetic
//! assert!((frame.to_enu(g) - p).length() < 1e-6);
//! ```

use glam::{DMat3, DVec3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// WGS84 semi-major axis, m.
pub const WGS84_A: f64 = 6_378_137.0;

/// WGS84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;

/// Iterations of the latitude in ECEF → geodetic: each gains about three orders of magnitude
/// near the surface, so five leave errors far below a millimetre.
pub const LATITUDE_ITERATIONS: usize = 6;

/// First eccentricity squared, `f (2 − f)`.
const E2: f64 = WGS84_F * (2.0 - WGS84_F);

/// The compass bearing (degrees clockwise from north, in [0, 360)) of a heading in degrees
/// counter-clockwise from east (+x), as MAVLink's yaw and maps want it.
///
/// ```
/// use argus_core::geo::compass_deg;
/// assert_eq!(compass_deg(0.0), 90.0); // east
/// assert_eq!(compass_deg(90.0), 0.0); // north
/// assert_eq!(compass_deg(-90.0), 180.0); // south
/// assert_eq!(compass_deg(180.0), 270.0); // west
/// assert_eq!(compass_deg(90.0 + 1e-15), 0.0); // never 360
/// ```
pub fn compass_deg(heading_deg: f64) -> f64 {
    let bearing = (90.0 - heading_deg).rem_euclid(360.0);
    // A bearing a rounding short of a full turn is north.
    if bearing >= 360.0 {
        0.0
    } else {
        bearing
    }
}

/// A WGS84 position: latitude and longitude in degrees, altitude in metres (a scenario's
/// `origin`: where its frame's (0, 0, 0) is, `alt_m` the altitude of its z = 0 above mean sea
/// level).
///
/// The conversions take `alt_m` as the height above the ellipsoid. Mean sea level lies up to
/// about 100 m from it (the geoid); that shifts the local frame's scale by at most 16 ppm, below
/// 2 cm at a kilometre from the origin. Give the ellipsoidal height where that matters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Geodetic {
    /// Latitude, degrees north, in [−90, 90].
    pub lat_deg: f64,
    /// Longitude, degrees east, in [−180, 180].
    pub lon_deg: f64,
    /// Altitude, metres.
    pub alt_m: f64,
}

impl Geodetic {
    /// Earth-centred, Earth-fixed coordinates, m.
    ///
    /// ```
    /// let g = argus_core::geo::Geodetic { lat_deg: 52.2053, lon_deg: 0.1218, alt_m: 20.0 };
    /// let e = g.to_ecef(); // pymap3d's geodetic2ecef: 3916937.7217891524, 8326.681951571449, …
    /// assert!((e - glam::DVec3::new(3916937.7217891524, 8326.681951571449, 5016850.786214497)).length() < 1e-6);
    /// ```
    pub fn to_ecef(self) -> DVec3 {
        let (lat, lon) = (self.lat_deg.to_radians(), self.lon_deg.to_radians());
        let n = WGS84_A / (1.0 - E2 * lat.sin().powi(2)).sqrt();
        DVec3::new(
            (n + self.alt_m) * lat.cos() * lon.cos(),
            (n + self.alt_m) * lat.cos() * lon.sin(),
            (n * (1.0 - E2) + self.alt_m) * lat.sin(),
        )
    }

    /// The geodetic position of ECEF coordinates `p`, m.
    pub fn from_ecef(p: DVec3) -> Geodetic {
        let lon = p.y.atan2(p.x);
        let r = p.x.hypot(p.y);
        // φ ← atan2(z + e² N sin φ, r), from the latitude of a sphere.
        let mut lat = p.z.atan2(r * (1.0 - E2));
        for _ in 0..LATITUDE_ITERATIONS {
            let n = WGS84_A / (1.0 - E2 * lat.sin().powi(2)).sqrt();
            lat = (p.z + E2 * n * lat.sin()).atan2(r);
        }
        let n = WGS84_A / (1.0 - E2 * lat.sin().powi(2)).sqrt();
        // The height along the normal, without dividing by cos φ (exact at the poles too).
        let alt = r * lat.cos() + p.z * lat.sin() - n * (1.0 - E2 * lat.sin().powi(2));
        Geodetic {
            lat_deg: lat.to_degrees(),
            lon_deg: lon.to_degrees(),
            alt_m: alt,
        }
    }
}

/// A local east-north-up frame at a WGS84 origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnuFrame {
    origin: Geodetic,
    origin_ecef: DVec3,
    /// Rows: the east, north and up unit vectors in ECEF.
    to_local: DMat3,
}

impl EnuFrame {
    /// The frame whose origin (0, 0, 0) is `origin`.
    pub fn new(origin: Geodetic) -> EnuFrame {
        let (lat, lon) = (origin.lat_deg.to_radians(), origin.lon_deg.to_radians());
        let east = DVec3::new(-lon.sin(), lon.cos(), 0.0);
        let north = DVec3::new(-lat.sin() * lon.cos(), -lat.sin() * lon.sin(), lat.cos());
        let up = DVec3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin());
        EnuFrame {
            origin,
            origin_ecef: origin.to_ecef(),
            to_local: DMat3::from_cols(east, north, up).transpose(),
        }
    }

    /// The frame's origin.
    pub fn origin(&self) -> Geodetic {
        self.origin
    }

    /// The geodetic position of local point `p` (x east, y north, z up, m).
    pub fn to_geodetic(&self, p: DVec3) -> Geodetic {
        Geodetic::from_ecef(self.origin_ecef + self.to_local.transpose() * p)
    }

    /// The local point of geodetic position `g`.
    pub fn to_enu(&self, g: Geodetic) -> DVec3 {
        self.to_local * (g.to_ecef() - self.origin_ecef)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// pymap3d 3.2.0's `enu2geodetic`, computed independently.
    #[test]
    fn agrees_with_pymap3d() {
        let cases = [
            (
                (52.2053, 0.1218, 20.0),
                (1000.0, 2000.0, 30.0),
                (52.223273018541896, 0.13643349966561574, 50.3919324259793),
            ),
            (
                (52.2053, 0.1218, 20.0),
                (-15000.0, 12000.0, -5.0),
                (52.31293843950348, -0.09814652746742275, 43.89462144768579),
            ),
            (
                (52.2053, 0.1218, 20.0),
                (20000.0, -20000.0, 150.0),
                (52.02520141813283, 0.41316830289254775, 232.66088850661612),
            ),
            (
                (-33.8688, 151.2093, 5.0),
                (123.456, -654.321, 12.0),
                (-33.87469900850709, 151.21063436432192, 17.034877118098574),
            ),
            (
                (89.9, 45.0, 0.0),
                (500.0, 500.0, 10.0),
                (89.90437167658892, 47.68308601524863, 10.039064920327508),
            ),
        ];
        for (o, p, want) in cases {
            let frame = EnuFrame::new(Geodetic {
                lat_deg: o.0,
                lon_deg: o.1,
                alt_m: o.2,
            });
            let g = frame.to_geodetic(DVec3::new(p.0, p.1, p.2));
            // 1e-9° is 0.1 mm.
            assert!((g.lat_deg - want.0).abs() < 1e-9, "{o:?} {p:?}: {g:?}");
            assert!((g.lon_deg - want.1).abs() < 1e-9, "{o:?} {p:?}: {g:?}");
            assert!((g.alt_m - want.2).abs() < 1e-4, "{o:?} {p:?}: {g:?}");
        }
    }

    /// ENU → geodetic → ENU returns within a millimetre everywhere within 20 km of origins
    /// all over the globe, the poles and the antimeridian included.
    #[test]
    fn round_trips_within_a_millimetre() {
        for lat in [-90.0, -89.99, -60.0, -1e-9, 0.0, 33.3, 78.0, 90.0] {
            for lon in [-180.0, -179.9, -45.0, 0.0, 120.5, 180.0] {
                let frame = EnuFrame::new(Geodetic {
                    lat_deg: lat,
                    lon_deg: lon,
                    alt_m: 312.0,
                });
                for p in [
                    DVec3::ZERO,
                    DVec3::new(20_000.0, 0.0, 0.0),
                    DVec3::new(-14_000.0, 14_000.0, 120.0),
                    DVec3::new(3.7, -19_999.0, -30.0),
                ] {
                    let back = frame.to_enu(frame.to_geodetic(p));
                    assert!((back - p).length() < 1e-3, "{lat} {lon} {p}: {back}");
                }
            }
        }
    }
}
