//! The winch's limits, as the system file's optional `[winch]` table gives them, and their
//! defaults (derived from the default system where a figure of the system sets them).

use super::TowedSystem;
use serde::{Deserialize, Serialize};

/// The `[winch]` table: every key optional, absent keys take [`WinchLimits`]' defaults.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WinchSpec {
    /// Most cable payed out from the drum [m]; default all of it (drum to water plus the
    /// cable's length).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_length: Option<f64>,
    /// Least cable payed out the winch hauls in to [m]; default the drum-to-water length plus
    /// [`DEFAULT_SHORTEST_SCOPE`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_length: Option<f64>,
    /// Fastest the winch pays out or hauls in [m/s]; default [`DEFAULT_MAX_SPEED`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_speed: Option<f64>,
    /// Largest change of the winch's speed [m/s^2]; default [`DEFAULT_MAX_ACCELERATION`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_acceleration: Option<f64>,
    /// Tension at the tow point above which the winch renders in tension mode, and which is
    /// reported as an over-tension in every mode [N]; default [`DEFAULT_RATED_TENSION`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rated_tension: Option<f64>,
}

/// Shortest immersed scope the winch hauls in to by default [m]: the time-domain model's mesh
/// needs two cable segments (of 4 m) above the body, and a body this close under the stern is
/// recovered, not towed.
pub const DEFAULT_SHORTEST_SCOPE: f64 = 10.0;

/// The least `min_length` above the drum-to-water length [m]: the time-domain model's two
/// shortest segments (2 x 4 m).
pub const LEAST_SCOPE: f64 = 8.0;

/// Fastest winch by default [m/s]: 1 m/s (about 200 ft/min), a towed-sonar handling winch's
/// line speed, and the speed the time-domain model's winch always ran at.
pub const DEFAULT_MAX_SPEED: f64 = 1.0;

/// Largest change of winch speed by default [m/s^2]: full speed in 2 s.
pub const DEFAULT_MAX_ACCELERATION: f64 = 0.5;

/// Rated tension by default [N]: twice the default system's steady tow-point tension at the
/// corner of its envelope that pulls hardest (20 kn, all 600 ft of cable out, straight tow:
/// 53.5 kN), rounded up to 110 kN, so that no steady tow of the default system
/// reaches it and a snatch of twice the steady tension does.
pub const DEFAULT_RATED_TENSION: f64 = 110_000.0;

/// The winch's limits, resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WinchLimits {
    /// Most cable payed out [m].
    pub max_length: f64,
    /// Least cable payed out [m].
    pub min_length: f64,
    /// Fastest payout or haul-in [m/s].
    pub max_speed: f64,
    /// Largest change of speed [m/s^2].
    pub max_acceleration: f64,
    /// Rated tension at the tow point [N].
    pub rated_tension: f64,
}

impl TowedSystem {
    /// The winch's limits: the `[winch]` table's, defaults for what it leaves out.
    pub fn winch_limits(&self) -> WinchLimits {
        let defaults = WinchLimits {
            max_length: self.max_cable_payed_out(),
            min_length: self.ship.drum_to_water + DEFAULT_SHORTEST_SCOPE,
            max_speed: DEFAULT_MAX_SPEED,
            max_acceleration: DEFAULT_MAX_ACCELERATION,
            rated_tension: DEFAULT_RATED_TENSION,
        };
        let Some(spec) = &self.winch else {
            return defaults;
        };
        WinchLimits {
            max_length: spec.max_length.unwrap_or(defaults.max_length),
            min_length: spec.min_length.unwrap_or(defaults.min_length),
            max_speed: spec.max_speed.unwrap_or(defaults.max_speed),
            max_acceleration: spec.max_acceleration.unwrap_or(defaults.max_acceleration),
            rated_tension: spec.rated_tension.unwrap_or(defaults.rated_tension),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::steady::{Condition, SteadySolver};
    use crate::units::{FOOT, KNOT};

    #[test]
    fn the_default_rated_tension_is_twice_the_default_systems_hardest_steady_pull() {
        let system = TowedSystem::default_system();
        let hardest = SteadySolver::new(system.clone())
            .solve_cold(&Condition {
                ship_speed: 20.0 * KNOT,
                turn_rate: 0.0,
                cable_payed_out: system.max_cable_payed_out(),
            })
            .unwrap()
            .placement
            .towpoint_tension;
        assert!(
            (2.0 * hardest..2.0 * hardest + 5_000.0).contains(&DEFAULT_RATED_TENSION),
            "hardest steady pull {hardest} N"
        );
        assert_eq!(system.max_cable_payed_out(), 610.0 * FOOT);
    }

    #[test]
    fn a_winch_table_sets_only_what_it_names() {
        let text = format!(
            "{}\n[winch]\nmax_speed = 1.5\nrated_tension = 30000.0\n",
            TowedSystem::default_system().to_toml_string()
        );
        let system = TowedSystem::from_toml_str(&text, "winch.toml").unwrap();
        let limits = system.winch_limits();
        let defaults = TowedSystem::default_system().winch_limits();
        assert_eq!(limits.max_speed, 1.5);
        assert_eq!(limits.rated_tension, 30_000.0);
        assert_eq!(limits.max_length, defaults.max_length);
        assert_eq!(limits.min_length, defaults.min_length);
        assert_eq!(limits.max_acceleration, DEFAULT_MAX_ACCELERATION);
        assert!(system.to_toml_string().contains("[winch]"));
        assert!(
            !TowedSystem::default_system()
                .to_toml_string()
                .contains("[winch]"),
            "the default system writes no winch table, so its digest is unchanged"
        );
    }

    #[test]
    fn winch_limits_outside_their_ranges_are_refused_with_the_range() {
        let base = TowedSystem::default_system().to_toml_string();
        for (key, value, range) in [
            ("max_speed", "0.0", "[0.01, 10] m/s"),
            ("max_acceleration", "-1.0", "[0.01, 10] m/s^2"),
            ("rated_tension", "1e12", "[100, 100000000] N"),
            ("max_length", "1e6", "to the cable's length"),
            ("min_length", "1.0", "drum_to_water + 8"),
        ] {
            let text = format!("{base}\n[winch]\n{key} = {value}\n");
            let message = TowedSystem::from_toml_str(&text, "winch.toml")
                .unwrap_err()
                .to_string();
            assert!(
                message.contains(&format!("winch.{key}")) && message.contains(range),
                "{message}"
            );
        }
    }
}
