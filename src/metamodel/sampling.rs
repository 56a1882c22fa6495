//! The conditions the solver is run at, and its outputs there in the file's units.

use crate::error::SolveError;
use crate::steady::{Condition, SteadySolution, SteadySolver};
use crate::system::TowedSystem;
use crate::units::{FOOT, KNOT};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The conditions the solver is run at: ship speed [kn], turn rate [deg/s] and cable payed out
/// [ft] (the units of the paper's Table 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Matrix {
    /// Ship speeds [kn].
    pub speeds_kn: Vec<f64>,
    /// Turn-rate magnitudes [deg/s].
    pub turn_rates_deg_per_s: Vec<f64>,
    /// Cable payed out [ft].
    pub cable_payed_out_ft: Vec<f64>,
}

impl Matrix {
    /// The paper's Table 3: 7.5 to 30 kn, 0.1 to 1.0 deg/s, 100 to 600 ft payed out.
    pub fn paper() -> Matrix {
        Matrix {
            speeds_kn: vec![7.5, 10.0, 15.0, 20.0, 25.0, 30.0],
            turn_rates_deg_per_s: vec![0.1, 0.25, 0.5, 0.75, 1.0],
            cable_payed_out_ft: vec![100.0, 200.0, 300.0, 400.0, 500.0, 600.0],
        }
    }

    /// The shipped fit's matrix: the paper's Table 3 with turn rates on to 3 deg/s (1.5, 2,
    /// 2.5, 3), the tightest steady turns of the ships that tow such a system (a frigate's
    /// full-rudder turn runs well over 1 deg/s). The paper's form is fitted on the part
    /// within [`PAPER_FORM_TURN_RATE_DEG_PER_S`] only; the tables cover it all.
    pub fn extended() -> Matrix {
        Matrix {
            turn_rates_deg_per_s: vec![0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0],
            ..Matrix::paper()
        }
    }

    /// The part of this matrix the paper's form is fitted on: turn rates up to
    /// [`PAPER_FORM_TURN_RATE_DEG_PER_S`] (all of them if fewer than three are), and the
    /// indices of those rates in this matrix.
    pub fn paper_form_part(&self) -> (Matrix, Vec<usize>) {
        let within: Vec<usize> = (0..self.turn_rates_deg_per_s.len())
            .filter(|&i| self.turn_rates_deg_per_s[i] <= PAPER_FORM_TURN_RATE_DEG_PER_S)
            .collect();
        let rates = if within.len() >= 3 {
            within
        } else {
            (0..self.turn_rates_deg_per_s.len()).collect()
        };
        let part = Matrix {
            turn_rates_deg_per_s: rates
                .iter()
                .map(|&i| self.turn_rates_deg_per_s[i])
                .collect(),
            ..self.clone()
        };
        (part, rates)
    }

    /// A denser matrix over the paper's envelope.
    pub fn dense() -> Matrix {
        let span = |lo: f64, hi: f64, n: usize| {
            (0..n)
                .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
                .collect()
        };
        Matrix {
            speeds_kn: span(7.5, 30.0, 10),
            turn_rates_deg_per_s: span(0.1, 1.0, 10),
            cable_payed_out_ft: span(100.0, 600.0, 11),
        }
    }

    /// Off-grid validation conditions: the midpoints between this matrix's points.
    pub fn midpoints(&self) -> Matrix {
        let mid = |v: &[f64]| v.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        Matrix {
            speeds_kn: mid(&self.speeds_kn),
            turn_rates_deg_per_s: mid(&self.turn_rates_deg_per_s),
            cable_payed_out_ft: mid(&self.cable_payed_out_ft),
        }
    }

    /// Every condition, speed fastest-varying, then turn rate, then cable payed out.
    pub fn conditions(&self) -> Vec<(f64, f64, f64)> {
        let mut out = Vec::new();
        for &l in &self.cable_payed_out_ft {
            for &r in &self.turn_rates_deg_per_s {
                for &u in &self.speeds_kn {
                    out.push((u, r, l));
                }
            }
        }
        out
    }
}

/// The largest turn rate the paper's algebraic form is fitted to [deg/s]: the paper's trial
/// envelope (its Table 3), where the paper validated the form. Its quadratic in the turn rate
/// is kept there; beyond, DH follows the table.
pub const PAPER_FORM_TURN_RATE_DEG_PER_S: f64 = 1.0;

/// How many outputs the metamodel predicts.
pub const OUTPUT_COUNT: usize = 19;

/// The outputs the metamodel predicts, in the order of [`Sample::values`]. The cable's angles
/// at the tow point give the direction of its force on the ship ([`towpoint_force`]); from
/// [`ARRAY`] on, the hydrophone array's place ([`crate::array::ArrayPlacement`]): its heading
/// differences, the depths of its ends, then their trails and cross-trails.
pub const OUTPUTS: [&str; OUTPUT_COUNT] = [
    "heading_difference_deg",
    "body_depth_m",
    "body_trail_m",
    "body_cross_trail_m",
    "body_roll_deg",
    "body_pitch_deg",
    "body_yaw_deg",
    "body_speed_m_per_s",
    "towpoint_tension_n",
    "towpoint_cable_depression_deg",
    "towpoint_cable_azimuth_deg",
    "array_heading_difference_deg",
    "array_centre_heading_difference_deg",
    "array_head_depth_m",
    "array_tail_depth_m",
    "array_head_trail_m",
    "array_head_cross_trail_m",
    "array_tail_trail_m",
    "array_tail_cross_trail_m",
];

/// Where the tow point's tension and the cable's angles there are in [`OUTPUTS`].
pub const TENSION: usize = 8;
pub const DEPRESSION: usize = 9;
pub const AZIMUTH: usize = 10;
/// Where the array's outputs start in [`OUTPUTS`] (eight of them, in the order listed there).
pub const ARRAY: usize = 11;

/// The outputs that are heading differences which can pass 180 deg (the array's, in the
/// tightest turns): the tables hold them unwrapped along the turn rate (continuous, within
/// +-360 deg), and [`array_placement`] wraps them into (-180, 180] deg.
pub const WRAPPED_OUTPUTS: [usize; 2] = [ARRAY, ARRAY + 1];

/// The angle [deg] a difference of two angles `difference` [deg] stands for, in
/// [-180, 180] deg: exact for whole turns (360 deg gives 0).
pub fn angle_between_deg(difference: f64) -> f64 {
    difference - 360.0 * (difference / 360.0).round()
}

/// Which outputs are odd in the turn rate (the rest are even).
pub const ODD_OUTPUTS: [bool; OUTPUT_COUNT] = [
    true, false, false, true, true, false, true, false, false, false, true, true, true, false,
    false, false, true, false, true,
];

/// The cable's angles where it leaves the ship's tow point [rad] from its force on the ship
/// `force` (ship axes: x forward, y starboard, z down) [N]: the depression below the horizontal
/// (positive down) and the azimuth of its horizontal part from astern (positive to
/// starboard).
pub fn towpoint_cable_angles(force: &Vector3<f64>) -> (f64, f64) {
    let horizontal = force.x.hypot(force.y);
    (force.z.atan2(horizontal), force.y.atan2(-force.x))
}

/// The force of the cable on the ship (ship axes) [N] of `tension` [N] along the cable's
/// angles at the tow point ([`towpoint_cable_angles`]) [rad]: its magnitude is `tension`.
pub fn towpoint_force(tension: f64, depression: f64, azimuth: f64) -> Vector3<f64> {
    let (sin_d, cos_d) = depression.sin_cos();
    let (sin_a, cos_a) = azimuth.sin_cos();
    Vector3::new(-cos_d * cos_a, cos_d * sin_a, sin_d) * tension
}

/// The solver's outputs at one condition, in the units of [`OUTPUTS`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Ship speed [kn].
    pub speed_kn: f64,
    /// Turn rate [deg/s] (non-negative: starboard).
    pub turn_rate_deg_per_s: f64,
    /// Cable payed out [ft].
    pub cable_payed_out_ft: f64,
    /// Outputs in the order of [`OUTPUTS`].
    pub values: [f64; OUTPUT_COUNT],
}

fn sample_values(s: &SteadySolution) -> [f64; OUTPUT_COUNT] {
    let (depression, azimuth) = towpoint_cable_angles(&s.placement.towpoint_force);
    [
        s.heading_difference.to_degrees(),
        s.placement.body_depth,
        s.placement.body_trail,
        s.placement.body_cross_trail,
        s.placement.body_roll.to_degrees(),
        s.placement.body_pitch.to_degrees(),
        s.placement.body_yaw.to_degrees(),
        s.placement.body_speed,
        s.placement.towpoint_tension,
        depression.to_degrees(),
        azimuth.to_degrees(),
        s.placement.array.heading_difference.to_degrees(),
        s.placement.array.centre_heading_difference.to_degrees(),
        s.placement.array.head.z,
        s.placement.array.tail.z,
        s.placement.array.head.x,
        s.placement.array.head.y,
        s.placement.array.tail.x,
        s.placement.array.tail.y,
    ]
}

/// The array's place ([`crate::array::ArrayPlacement`], SI) from the metamodel's outputs `v`
/// (order and units of [`OUTPUTS`]).
pub fn array_placement(v: &[f64; OUTPUT_COUNT]) -> crate::array::ArrayPlacement {
    let a = &v[ARRAY..];
    // Wrapped only where the table's unwrapped value passes 180 deg (inside, wrapping would
    // change the last bits of the value the table gives).
    let wrapped = |deg: f64| {
        if deg.abs() <= 180.0 {
            deg.to_radians()
        } else {
            crate::turn_rate::wrap_difference(deg.to_radians())
        }
    };
    crate::array::ArrayPlacement {
        heading_difference: wrapped(a[0]),
        centre_heading_difference: wrapped(a[1]),
        head: Vector3::new(a[4], a[5], a[2]),
        tail: Vector3::new(a[6], a[7], a[3]),
    }
}

/// Solves one condition (speed [kn], turn rate [deg/s], cable payed out [ft]).
pub fn sample_one(system: &TowedSystem, (u, r, l): (f64, f64, f64)) -> Result<Sample, SolveError> {
    let solver = SteadySolver::new(system.clone());
    let c = Condition {
        ship_speed: u * KNOT,
        turn_rate: r.to_radians(),
        cable_payed_out: l * FOOT,
    };
    let solution = solver.solve_cold(&c)?;
    Ok(Sample {
        speed_kn: u,
        turn_rate_deg_per_s: r,
        cable_payed_out_ft: l,
        values: sample_values(&solution),
    })
}

/// Solves every condition one after another (the caller may parallelise instead).
pub fn solve_sequentially(
    system: &TowedSystem,
    conditions: &[(f64, f64, f64)],
) -> Vec<Result<Sample, SolveError>> {
    conditions.iter().map(|&c| sample_one(system, c)).collect()
}
