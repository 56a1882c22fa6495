//! The demo's maneuver: a turn entry and exit at the paper's trial condition (15 kn, 520 ft
//! payed out), where the modes differ most: the steady-state metamodel without its filter
//! jumps to the steady heading difference the moment the turn rate changes, while the body
//! takes a minute to swing out and back.

/// 1 kn [m/s].
const KNOT: f64 = 1852.0 / 3600.0;
/// 1 ft [m].
const FOOT: f64 = 0.3048;

/// The ship's speed [m/s]: 15 kn.
pub const SPEED: f64 = 15.0 * KNOT;
/// Cable payed out [m]: 520 ft.
pub const CABLE_PAYED_OUT: f64 = 520.0 * FOOT;
/// The communication step [s].
pub const STEP: f64 = 0.2;

/// (duration [s], yaw rate [rad/s]) legs from heading 0: 60 s straight, 120 s of a starboard
/// turn at 1 deg/s, then 180 s straight again.
pub const LEGS: [(f64, f64); 3] = [
    (60.0, 0.0),
    (120.0, std::f64::consts::PI / 180.0),
    (180.0, 0.0),
];

/// The maneuver's length [s].
pub fn duration() -> f64 {
    LEGS.iter().map(|(duration, _)| duration).sum()
}

/// The ship's heading `time` [s] into the maneuver, unwrapped [rad].
pub fn heading(time: f64) -> f64 {
    let (mut start, mut heading) = (0.0, 0.0);
    for (duration, rate) in LEGS {
        heading += rate * (time - start).clamp(0.0, duration);
        start += duration;
    }
    heading
}

/// The ship's yaw rate `time` [s] into the maneuver [rad/s] (a leg's rate from its start on).
pub fn yaw_rate(time: f64) -> f64 {
    let mut start = 0.0;
    for (duration, rate) in LEGS {
        if time < start + duration {
            return rate;
        }
        start += duration;
    }
    0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_turn_is_120_deg_to_starboard_between_60_and_180_s() {
        assert_eq!(heading(60.0), 0.0);
        assert!((heading(180.0).to_degrees() - 120.0).abs() < 1e-12);
        assert!((heading(duration()).to_degrees() - 120.0).abs() < 1e-12);
        assert_eq!(yaw_rate(59.9), 0.0);
        assert!((yaw_rate(60.0).to_degrees() - 1.0).abs() < 1e-12);
        assert_eq!(yaw_rate(180.0), 0.0);
    }
}
