//! Evaluating a metamodel: its envelope and the outputs at one condition.

use super::{Envelope, HeadingDifferenceModel, Metamodel, OUTPUT_COUNT};

impl Metamodel {
    /// The region the metamodel was fitted over.
    pub fn envelope(&self) -> Envelope {
        let m = &self.provenance.matrix;
        let ends = |v: &[f64]| (v[0], v[v.len() - 1]);
        Envelope {
            speed_kn: ends(&m.speeds_kn),
            turn_rate_deg_per_s: m.turn_rates_deg_per_s[m.turn_rates_deg_per_s.len() - 1],
            cable_payed_out_ft: ends(&m.cable_payed_out_ft),
        }
    }

    /// Every output (order and units of [`OUTPUTS`]) at speed [kn], turn rate [deg/s]
    /// (signed) and cable payed out [ft], with DH from `model` and the rest from the tables.
    /// The caller clamps the inputs into [`Metamodel::envelope`] first.
    pub fn evaluate(
        &self,
        model: HeadingDifferenceModel,
        speed_kn: f64,
        turn_rate_deg_per_s: f64,
        cable_payed_out_ft: f64,
    ) -> [f64; OUTPUT_COUNT] {
        let mut out = self
            .tables
            .values_at(speed_kn, turn_rate_deg_per_s, cable_payed_out_ft);
        let paper = match model {
            HeadingDifferenceModel::PaperDegree2 => Some(&self.heading_difference_degree2),
            HeadingDifferenceModel::PaperDegree4 => Some(&self.heading_difference_degree4),
            HeadingDifferenceModel::Table => None,
        };
        if let Some(p) = paper {
            out[0] = p.heading_difference_deg(speed_kn, turn_rate_deg_per_s, cable_payed_out_ft);
        }
        out
    }
}
