//! Value parsers of flags whose syntax is the command line's own (lists, `ID@T`); names
//! parse with their types' `FromStr`.

use argus_core::geo::Geodetic;
use argus_core::model::Altitudes;

/// The numbers of `s` between `separator`s.
fn numbers(s: &str, separator: char) -> Result<Vec<f64>, String> {
    s.split(separator)
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| format!("\"{x}\" is not a number"))
        })
        .collect()
}

pub(crate) fn parse_wind(s: &str) -> Result<[f64; 3], String> {
    let v = numbers(s, ',')?;
    match v[..] {
        [x, y] | [x, y, _] if !(x.is_finite() && y.is_finite()) => {
            Err("the wind must be finite".into())
        }
        [_, _, g] if !(g.is_finite() && g >= 0.0) => Err(format!(
            "the gusts' standard deviation is {g}, must not be negative"
        )),
        [x, y] => Ok([x, y, 0.0]),
        [x, y, g] => Ok([x, y, g]),
        _ => Err(format!("\"{s}\": expected VX,VY or VX,VY,GUST (m/s)")),
    }
}

pub(crate) fn parse_failure(s: &str) -> Result<(usize, f64), String> {
    let bad = || format!("{s}: expected ID@T, e.g. d2@30 (drone d2 at 30 s)");
    let (id, t) = s.split_once('@').ok_or_else(bad)?;
    let k: usize = id
        .strip_prefix('d')
        .and_then(|k| k.parse().ok())
        .ok_or_else(bad)?;
    let t: f64 = t.parse().map_err(|_| bad())?;
    if k == 0 || !(t >= 0.0 && t.is_finite()) {
        return Err(bad());
    }
    Ok((k - 1, t))
}

pub(crate) fn parse_altitudes(s: &str) -> Result<Altitudes, String> {
    let parts = numbers(s, ':')?;
    let (min, max, step) = match parts[..] {
        [h] => (h, h, 1.0),
        [min, max, step] => (min, max, step),
        _ => return Err("expected MIN:MAX:STEP or a single altitude".into()),
    };
    let ok = [min, max, step].iter().all(|v| v.is_finite())
        && min >= 0.0
        && max >= min
        && step > 0.0
        && (max - min) / step <= 1000.0;
    if !ok {
        return Err(format!(
            "{s}: expected 0 ≤ MIN ≤ MAX, STEP > 0 and at most 1000 altitudes"
        ));
    }
    Ok(Altitudes {
        min,
        max,
        step,
        preferred: None,
    })
}

/// `LAT,LON,ALT`: a WGS84 position (degrees, degrees, metres).
pub(crate) fn parse_origin(s: &str) -> Result<Geodetic, String> {
    match numbers(s, ',')?[..] {
        [lat, lon, alt] if lat.abs() <= 90.0 && lon.abs() <= 180.0 && alt.is_finite() => {
            Ok(Geodetic {
                lat_deg: lat,
                lon_deg: lon,
                alt_m: alt,
            })
        }
        _ => Err(format!(
            "\"{s}\": expected LAT,LON,ALT with the latitude in [-90, 90] and the longitude in [-180, 180]"
        )),
    }
}
