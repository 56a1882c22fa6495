//! Every output tabulated on a grid, interpolated by tensor-product cubic Lagrange weights.

use super::{Matrix, ODD_OUTPUTS, OUTPUT_COUNT};
use crate::numerics::interpolation::cubic_weights;
use serde::{Deserialize, Serialize};

/// Every output tabulated on a grid that includes straight tow, for tensor-product cubic
/// interpolation; odd outputs are mirrored for port turns.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tables {
    /// Grid: speeds [kn], turn rates [deg/s] starting at 0, cable payed out [ft].
    pub grid: Matrix,
    /// Values per output (order of [`OUTPUTS`]), speed fastest-varying.
    pub values: Vec<Vec<f64>>,
}

impl Tables {
    /// Every output (order of [`OUTPUTS`]) interpolated at speed [kn], turn rate [deg/s]
    /// (signed), cable payed out [ft]; inputs are clamped into the grid. The weights are
    /// computed once for all outputs.
    pub fn values_at(
        &self,
        speed_kn: f64,
        turn_rate_deg_per_s: f64,
        cable_payed_out_ft: f64,
    ) -> [f64; OUTPUT_COUNT] {
        let g = &self.grid;
        let (iu, wu, nu) = cubic_weights(&g.speeds_kn, speed_kn);
        let (ir, wr, nr) = cubic_weights(&g.turn_rates_deg_per_s, turn_rate_deg_per_s.abs());
        let (il, wl, nl) = cubic_weights(&g.cable_payed_out_ft, cable_payed_out_ft);
        let (su, sr) = (g.speeds_kn.len(), g.turn_rates_deg_per_s.len());
        let mut out = [0.0; OUTPUT_COUNT];
        for (a, wa) in wl.iter().enumerate().take(nl) {
            for (b, wb) in wr.iter().enumerate().take(nr) {
                let row = ((il + a) * sr + ir + b) * su + iu;
                let w = wa * wb;
                for (c, wuc) in wu.iter().enumerate().take(nu) {
                    let wc = w * wuc;
                    for (o, v) in out.iter_mut().zip(&self.values) {
                        *o += wc * v[row + c];
                    }
                }
            }
        }
        if turn_rate_deg_per_s < 0.0 {
            for (o, odd) in out.iter_mut().zip(ODD_OUTPUTS) {
                if odd {
                    *o = -*o;
                }
            }
        }
        out
    }

    /// Interpolated output `index` (of [`OUTPUTS`]) at speed [kn], turn rate [deg/s] (signed),
    /// cable payed out [ft]; inputs are clamped into the grid.
    pub fn value(
        &self,
        index: usize,
        speed_kn: f64,
        turn_rate_deg_per_s: f64,
        cable_payed_out_ft: f64,
    ) -> f64 {
        let g = &self.grid;
        let (iu, wu, nu) = cubic_weights(&g.speeds_kn, speed_kn);
        let (ir, wr, nr) = cubic_weights(&g.turn_rates_deg_per_s, turn_rate_deg_per_s.abs());
        let (il, wl, nl) = cubic_weights(&g.cable_payed_out_ft, cable_payed_out_ft);
        let (su, sr) = (g.speeds_kn.len(), g.turn_rates_deg_per_s.len());
        let v = &self.values[index];
        let mut sum = 0.0;
        for a in 0..nl {
            for b in 0..nr {
                for c in 0..nu {
                    sum += wl[a] * wr[b] * wu[c] * v[((il + a) * sr + ir + b) * su + iu + c];
                }
            }
        }
        if ODD_OUTPUTS[index] && turn_rate_deg_per_s < 0.0 {
            -sum
        } else {
            sum
        }
    }
}
