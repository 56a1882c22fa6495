//! What a calibration can fit: the Version B/C corrections (the FMU's `staticOffset`,
//! `current.speedDifference`, `current.direction`), the fast mode's filter constants
//! (`filter.stage1`, `filter.attack`, `filter.release`) and any number in the system file by
//! its key path (`cable.normal_drag_coefficient`, `body.yaw_moment_slope`,
//! `trailing[0].normal_drag_coefficient`, `ship.drift_angle_slope`), each within bounds.
//!
//! Values are SI (angles [rad], speeds [m/s]); reports show the corrections in deg and kn.

use crate::system::TowedSystem;
use crate::turn_rate::TurnFilterConstants;
use crate::units::KNOT;

/// One of the filter's constants.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FilterConstant {
    /// `stage1`.
    Stage1,
    /// `attack`.
    Attack,
    /// `release`.
    Release,
}

/// What a fitted parameter is.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterKey {
    /// Version B offset [rad].
    StaticOffset,
    /// Version C speed difference [m/s].
    CurrentSpeedDifference,
    /// Version C direction toward which the current sets [rad].
    CurrentDirection,
    /// A filter constant [-] (fast mode).
    Filter(FilterConstant),
    /// A system-file value by its key path [SI].
    System(String),
}

impl ParameterKey {
    /// The name in reports: the FMU's variable name, `filter.*`, or the system-file key.
    pub fn name(&self) -> String {
        match self {
            ParameterKey::StaticOffset => "staticOffset".into(),
            ParameterKey::CurrentSpeedDifference => "current.speedDifference".into(),
            ParameterKey::CurrentDirection => "current.direction".into(),
            ParameterKey::Filter(FilterConstant::Stage1) => "filter.stage1".into(),
            ParameterKey::Filter(FilterConstant::Attack) => "filter.attack".into(),
            ParameterKey::Filter(FilterConstant::Release) => "filter.release".into(),
            ParameterKey::System(key) => key.clone(),
        }
    }

    /// Whether changing it needs the model run again (rather than the corrections only).
    pub fn needs_simulation(&self) -> bool {
        matches!(self, ParameterKey::Filter(_) | ParameterKey::System(_))
    }

    /// The unit reports give it in, and the factor from SI to that unit.
    pub fn display_unit(&self) -> (&'static str, f64) {
        match self {
            ParameterKey::StaticOffset | ParameterKey::CurrentDirection => {
                ("deg", 180.0 / std::f64::consts::PI)
            }
            ParameterKey::CurrentSpeedDifference => ("kn", 1.0 / KNOT),
            ParameterKey::Filter(_) => ("-", 1.0),
            ParameterKey::System(key) => (system_key_unit(key), 1.0),
        }
    }
}

/// The SI unit of a system-file key, from its name.
fn system_key_unit(key: &str) -> &'static str {
    let last = key.rsplit('.').next().unwrap_or(key);
    let last = last.split('[').next().unwrap_or(last);
    match last {
        "drift_angle_slope" | "drift_angle_intercept" => "rad",
        "lift_slope" | "side_force_slope" | "pitch_moment_slope" | "yaw_moment_slope" => "1/rad",
        l if l.ends_with("coefficient") => "-",
        "length"
        | "towpoint_aft_of_cg"
        | "drum_to_water"
        | "diameter"
        | "normal_drag_width"
        | "tangential_drag_diameter"
        | "reference_length"
        | "centre_of_gravity"
        | "centre_of_buoyancy"
        | "hydrodynamic_centre"
        | "tail_attachment" => "m",
        "mass" | "lateral_added_mass" => "kg",
        "mass_per_length" | "normal_added_mass" => "kg/m",
        "wet_weight_per_length" => "N/m",
        "reference_area" => "m^2",
        "displaced_volume" => "m^3",
        "axial_stiffness" => "N",
        "density" => "kg/m^3",
        "gravity" => "m/s^2",
        _ => "SI",
    }
}

/// A parameter to fit: what, where it starts, and its bounds (SI; `None`: unbounded).
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// What it is.
    pub key: ParameterKey,
    /// Lower and upper bound [SI], or none (the current's direction is periodic).
    pub bounds: Option<(f64, f64)>,
}

/// Largest static offset fitted [rad] (30 deg).
pub const MAX_OFFSET: f64 = 30.0 * std::f64::consts::PI / 180.0;

/// Largest current speed difference fitted [m/s] (5 kn; a negative one is reported as its
/// positive with the direction turned 180 deg).
pub const MAX_CURRENT: f64 = 5.0 * KNOT;

/// Bounds of a filter constant [-].
pub const FILTER_BOUNDS: (f64, f64) = (0.01, 3.0);

/// Parses one `--fit` entry: a name, optionally `=LO:HI` bounds in SI (system keys; the
/// default is a factor of 4 either way of the value in `system`). `current` stands for both
/// `current.speedDifference` and `current.direction`.
pub fn parse_fit(entry: &str, system: &TowedSystem) -> Result<Vec<Parameter>, String> {
    let (name, range) = match entry.split_once('=') {
        Some((n, r)) => (n.trim(), Some(r.trim())),
        None => (entry.trim(), None),
    };
    let bounded = |key: ParameterKey, default: (f64, f64)| -> Result<Parameter, String> {
        let bounds = match range {
            Some(r) => parse_range(r).map_err(|e| format!("--fit {entry}: {e}"))?,
            None => default,
        };
        Ok(Parameter {
            key,
            bounds: Some(bounds),
        })
    };
    Ok(match name {
        "staticOffset" => vec![bounded(
            ParameterKey::StaticOffset,
            (-MAX_OFFSET, MAX_OFFSET),
        )?],
        "current" | "current.speedDifference" | "current.direction" => {
            if range.is_some() {
                return Err(format!(
                    "--fit {entry}: the current takes no range (its speed is fitted within \
                     +-{} kn, its direction all round)",
                    MAX_CURRENT / KNOT
                ));
            }
            let speed = Parameter {
                key: ParameterKey::CurrentSpeedDifference,
                bounds: Some((-MAX_CURRENT, MAX_CURRENT)),
            };
            let direction = Parameter {
                key: ParameterKey::CurrentDirection,
                bounds: None,
            };
            match name {
                "current.speedDifference" => vec![speed],
                "current.direction" => vec![direction],
                _ => vec![speed, direction],
            }
        }
        "filter.stage1" => vec![bounded(
            ParameterKey::Filter(FilterConstant::Stage1),
            FILTER_BOUNDS,
        )?],
        "filter.attack" => vec![bounded(
            ParameterKey::Filter(FilterConstant::Attack),
            FILTER_BOUNDS,
        )?],
        "filter.release" => vec![bounded(
            ParameterKey::Filter(FilterConstant::Release),
            FILTER_BOUNDS,
        )?],
        key => {
            let value = system_value(system, key).map_err(|e| format!("--fit {entry}: {e}"))?;
            let bounds = match range {
                Some(r) => parse_range(r).map_err(|e| format!("--fit {entry}: {e}"))?,
                None if value > 0.0 => (value / 4.0, value * 4.0),
                None if value < 0.0 => (value * 4.0, value / 4.0),
                None => {
                    return Err(format!(
                        "--fit {entry}: the system's value is 0, so give the range to fit \
                         within: --fit {key}=LO:HI (SI)"
                    ));
                }
            };
            for end in [bounds.0, bounds.1] {
                with_system_value(system, key, end)
                    .and_then(|s| s.validate().map_err(|e| e.to_string()))
                    .map_err(|e| format!("--fit {entry}: bound {end}: {e}"))?;
            }
            vec![Parameter {
                key: ParameterKey::System(key.to_string()),
                bounds: Some(bounds),
            }]
        }
    })
}

/// `LO:HI` with LO < HI, both finite.
fn parse_range(text: &str) -> Result<(f64, f64), String> {
    let (lo, hi) = text
        .split_once(':')
        .ok_or_else(|| format!("range '{text}' is not LO:HI"))?;
    let parse = |s: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("'{s}' in range '{text}' is not a finite number"))
    };
    let (lo, hi) = (parse(lo)?, parse(hi)?);
    if lo >= hi {
        return Err(format!("range '{text}' is empty (LO must be below HI)"));
    }
    Ok((lo, hi))
}

/// One step of a key path: a table key and an optional array index.
fn path_parts(key: &str) -> Result<Vec<(&str, Option<usize>)>, String> {
    key.split('.')
        .map(|part| match part.find('[') {
            Some(i) => {
                let index = part[i + 1..]
                    .strip_suffix(']')
                    .and_then(|n| n.parse().ok())
                    .ok_or_else(|| format!("'{part}' in '{key}' is not NAME[INDEX]"))?;
                Ok((&part[..i], Some(index)))
            }
            None => Ok((part, None)),
        })
        .collect()
}

/// The value of a numeric system-file key [SI]. Optional keys that the file leaves out
/// (`ship.towpoint_aft_of_cg`, `ship.drift_angle_slope`, `ship.drift_angle_intercept`) give
/// the value the model uses.
pub fn system_value(system: &TowedSystem, key: &str) -> Result<f64, String> {
    match key {
        "ship.towpoint_aft_of_cg" => return Ok(system.ship.towpoint_offset()),
        "ship.drift_angle_slope" => return Ok(system.ship.drift_slope()),
        "ship.drift_angle_intercept" => return Ok(system.ship.drift_intercept()),
        _ => {}
    }
    let document = toml::Value::try_from(system).map_err(|e| e.to_string())?;
    let mut value = &document;
    for (name, index) in path_parts(key)? {
        value = value
            .get(name)
            .ok_or_else(|| format!("the system file has no key '{key}'"))?;
        if let Some(i) = index {
            value = value
                .get(i)
                .ok_or_else(|| format!("'{key}': index {i} is past the end"))?;
        }
    }
    value
        .as_float()
        .or_else(|| value.as_integer().map(|i| i as f64))
        .ok_or_else(|| format!("'{key}' is not a number in the system file"))
}

/// `system` with the numeric key `key` set to `value` [SI] (not yet validated).
pub fn with_system_value(
    system: &TowedSystem,
    key: &str,
    value: f64,
) -> Result<TowedSystem, String> {
    let mut document = toml::Value::try_from(system).map_err(|e| e.to_string())?;
    let parts = path_parts(key)?;
    let mut slot = &mut document;
    for (n, (name, index)) in parts.iter().enumerate() {
        let last = n + 1 == parts.len();
        let table = slot
            .as_table_mut()
            .ok_or_else(|| format!("'{key}' does not lead through tables"))?;
        if last && index.is_none() && !table.contains_key(*name) {
            // An optional key the file leaves out.
            table.insert((*name).to_string(), toml::Value::Float(value));
            slot = table.get_mut(*name).expect("just inserted");
            break;
        }
        slot = table
            .get_mut(*name)
            .ok_or_else(|| format!("the system file has no key '{key}'"))?;
        if let Some(i) = index {
            slot = slot
                .get_mut(*i)
                .ok_or_else(|| format!("'{key}': index {i} is past the end"))?;
        }
    }
    if !(slot.is_float() || slot.is_integer()) {
        return Err(format!("'{key}' is not a number in the system file"));
    }
    *slot = toml::Value::Float(value);
    document
        .try_into::<TowedSystem>()
        .map_err(|e| format!("'{key}': {}", e.message()))
}

/// The filter constants with one of them set.
pub fn with_filter_constant(
    constants: TurnFilterConstants,
    which: FilterConstant,
    value: f64,
) -> TurnFilterConstants {
    let mut c = constants;
    match which {
        FilterConstant::Stage1 => c.stage1 = value,
        FilterConstant::Attack => c.attack = value,
        FilterConstant::Release => c.release = value,
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn system_keys_read_and_write_through_the_file_format() {
        let system = TowedSystem::default_system();
        assert_eq!(
            system_value(&system, "cable.normal_drag_coefficient").unwrap(),
            0.05
        );
        let changed =
            with_system_value(&system, "trailing[1].normal_drag_coefficient", 1.4).unwrap();
        assert_eq!(
            system_value(&changed, "trailing[1].normal_drag_coefficient").unwrap(),
            1.4
        );
        // Optional keys the file leaves out read as the model's value and can be set.
        let x = system_value(&system, "ship.towpoint_aft_of_cg").unwrap();
        assert!((x - system.ship.length / 2.0).abs() < 1e-12);
        let drift = with_system_value(&system, "ship.drift_angle_slope", 0.2).unwrap();
        assert_eq!(drift.ship.drift_slope(), 0.2);
        assert!(system_value(&system, "cable.colour").is_err());
        assert!(with_system_value(&system, "cable.name", 1.0).is_err());
    }

    #[test]
    fn fit_entries_take_default_or_given_bounds_and_reject_invalid_ones() {
        let system = TowedSystem::default_system();
        let p = parse_fit("cable.normal_drag_coefficient", &system).unwrap();
        assert_eq!(p[0].bounds, Some((0.0125, 0.2)));
        let p = parse_fit("body.yaw_moment_slope=-0.5:-0.01", &system).unwrap();
        assert_eq!(p[0].bounds, Some((-0.5, -0.01)));
        assert_eq!(parse_fit("current", &system).unwrap().len(), 2);
        let e = parse_fit("cable.normal_drag_coefficient=-1:0.1", &system).unwrap_err();
        assert!(e.contains("bound -1"), "{e}");
        let e = parse_fit("body.pitch_moment_coefficient", &system).unwrap_err();
        assert!(e.contains("LO:HI"), "{e}");
        assert!(parse_fit("staticOffset=1:0", &system).is_err());
    }
}
