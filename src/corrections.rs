//! The sea-trial corrections of the heading difference (docs/physics.md Sec. 7): Version B adds the
//! static offset, Version C corrects for an ocean current whose speed differs between the
//! surface and the body's depth (paper Eqs. 41-45). Every mode's DH goes through them, in the
//! FMU and in the calibration alike.
//!
//! SI: angles [rad], speeds [m/s].

/// A current whose speed differs between the surface and the body's depth (Version C).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OceanCurrent {
    /// The current's speed at the surface minus at the body's depth [m/s].
    pub speed_difference: f64,
    /// Direction toward which the current sets, clockwise from north [rad].
    pub direction: f64,
}

/// The corrections' inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SeaTrialCorrections {
    /// Version B: added to the model's DH [rad].
    pub static_offset: f64,
    /// Version C, when applied.
    pub current: Option<OceanCurrent>,
}

impl SeaTrialCorrections {
    /// The corrected DH [rad] from the model's symmetric DH `dh` [rad] for the ship at
    /// `heading` [rad] and `speed` [m/s] through the water.
    pub fn apply(&self, dh: f64, heading: f64, speed: f64) -> f64 {
        let offset = dh + self.static_offset;
        match self.current {
            Some(c) => current_corrected(offset, heading, speed, c.direction, c.speed_difference),
            None => offset,
        }
    }
}

/// Version C (docs/physics.md Sec. 7, paper Eqs. 41-45): the heading difference `dh` [rad] (with
/// the Version B offset) corrected for a current setting toward `set` [rad] whose speed at the
/// surface exceeds that at the body's depth by `difference` [m/s], for the ship at `heading`
/// [rad] and `speed` [m/s].
pub fn current_corrected(dh: f64, heading: f64, speed: f64, set: f64, difference: f64) -> f64 {
    let body_heading = heading - dh;
    let u = set - body_heading;
    let a = (difference * u.sin() / (speed + difference * u.cos())).atan();
    let corrected_body_heading = body_heading + a;
    heading - corrected_body_heading
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn version_c_follows_the_paper_equations() {
        let deg = std::f64::consts::PI / 180.0;
        // No current difference: unchanged.
        assert!((current_corrected(5.0 * deg, 1.0, 7.7, 0.3, 0.0) - 5.0 * deg).abs() < 1e-15);
        // Current setting 90 deg to starboard of the body heading pushes the body's heading
        // toward it: DH'' = DH' - atan(dUc / U).
        let dh = 5.0 * deg;
        let heading = 0.0;
        let set = (heading - dh) + 90.0 * deg;
        let corrected = current_corrected(dh, heading, 7.7, set, 1.0);
        assert!((corrected - (dh - (1.0_f64 / 7.7).atan())).abs() < 1e-12);
    }

    #[test]
    fn version_b_adds_the_offset_before_the_current() {
        let c = SeaTrialCorrections {
            static_offset: 0.08,
            current: Some(OceanCurrent {
                speed_difference: 0.6,
                direction: 1.2,
            }),
        };
        let expected = current_corrected(0.1 + 0.08, 0.4, 7.0, 1.2, 0.6);
        assert_eq!(c.apply(0.1, 0.4, 7.0), expected);
        let offset_only = SeaTrialCorrections {
            static_offset: 0.08,
            current: None,
        };
        assert_eq!(offset_only.apply(0.1, 0.4, 7.0), 0.1 + 0.08);
    }
}
