//! The ship's main dimensions and the linear manoeuvring derivatives they give.
//!
//! The default ship is the Knox-class frigate of the towed system's sea trials (USS Jesse L.
//! Brown, FF-1089; USS Donald B. Beary, FF-1085):
//!
//! - length 126.34 m: the paper's 414.5 ft for the Knox class (Calkins 1999 Sec. 5.5; the
//!   towed system's `ship.length`, docs/physics.md), the length between perpendiculars the
//!   drift-angle model uses (438 ft over all);
//! - beam 14.25 m (46 ft 9 in) and full-load displacement 4130 t (4065 long tons): the class's
//!   published general characteristics (US Navy, Knox-class frigate);
//! - draught 4.66 m: from that displacement with a block coefficient of 0.48, a frigate's
//!   (the published 24 ft 9 in, 7.54 m, is to the bottom of the bow sonar dome, not the hull's
//!   mean draught, and would give a block coefficient of 0.30).
//!
//! The linear sway and yaw derivatives are those of Clarke, Gedling and Hine (1983), "The
//! application of manoeuvring criteria in hull design using linear theory", Trans. RINA 125,
//! regressions on the main dimensions of model tests of some 40 hulls; non-dimensional in the
//! "prime" system (forces by rho/2 U^2 L^2, moments by rho/2 U^2 L^3, `v' = v/U`,
//! `r' = r L/U`, added masses by rho/2 L^3, rho/2 L^4 and rho/2 L^5).

use std::f64::consts::PI;

/// A hull's main dimensions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hull {
    /// Length between perpendiculars [m].
    pub length: f64,
    /// Beam at the waterline [m].
    pub beam: f64,
    /// Mean draught [m].
    pub draught: f64,
    /// Block coefficient [-].
    pub block_coefficient: f64,
}

/// Density of sea water [kg/m^3] (15 deg C, 35 g/kg).
pub const SEAWATER_DENSITY: f64 = 1025.0;

/// The Knox class (module docs).
pub const KNOX: Hull = Hull {
    length: 126.3396,
    beam: 14.25,
    draught: 4.66,
    block_coefficient: 0.48,
};

impl Hull {
    /// Displaced volume [m^3].
    pub fn volume(&self) -> f64 {
        self.block_coefficient * self.length * self.beam * self.draught
    }

    /// Wetted surface of the hull [m^2]: Denny-Mumford, `S = 1.7 L T + V / T`.
    pub fn wetted_surface(&self) -> f64 {
        1.7 * self.length * self.draught + self.volume() / self.draught
    }

    /// The linear derivatives of Clarke, Gedling and Hine (1983), non-dimensional.
    pub fn derivatives(&self) -> Derivatives {
        let (l, b, t, cb) = (self.length, self.beam, self.draught, self.block_coefficient);
        let s = PI * (t / l).powi(2);
        Derivatives {
            y_v: -s * (1.0 + 0.40 * cb * b / t),
            y_r: -s * (-0.5 + 2.2 * b / l - 0.080 * b / t),
            n_v: -s * (0.5 + 2.4 * t / l),
            n_r: -s * (0.25 + 0.039 * b / t - 0.56 * b / l),
            y_vdot: -s * (1.0 + 0.16 * cb * b / t - 5.1 * (b / l).powi(2)),
            y_rdot: -s * (0.67 * b / l - 0.0033 * (b / t).powi(2)),
            n_vdot: -s * (1.1 * b / l - 0.041 * b / t),
            n_rdot: -s * (1.0 / 12.0 + 0.017 * cb * b / t - 0.33 * b / l),
        }
    }
}

/// Linear sway-yaw derivatives, non-dimensional (prime system, module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derivatives {
    pub y_v: f64,
    pub y_r: f64,
    pub n_v: f64,
    pub n_r: f64,
    pub y_vdot: f64,
    pub y_rdot: f64,
    pub n_vdot: f64,
    pub n_rdot: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knox_dimensions_give_its_published_displacement() {
        // 4130 t full load (4065 long tons): the class's general characteristics.
        let mass = KNOX.volume() * SEAWATER_DENSITY;
        assert!((mass / 4130e3 - 1.0).abs() < 0.01, "{mass}");
    }

    #[test]
    fn clarke_derivatives_of_the_knox_hull_are_directionally_stable() {
        // Clarke et al. (1983) Eq. for Y'v at T/L = 0.0369, B/T = 3.06, Cb = 0.48:
        // -pi (T/L)^2 (1 + 0.4 Cb B/T) = -0.00679.
        let d = KNOX.derivatives();
        assert!((d.y_v + 0.00679).abs() < 2e-5, "{}", d.y_v);
        // Linear directional stability: C = Y'v (N'r - m' x'g) - N'v (Y'r - m') > 0 (x'g = 0).
        let m = KNOX.volume() / (0.5 * KNOX.length.powi(3));
        let c = d.y_v * d.n_r - d.n_v * (d.y_r - m);
        assert!(c > 0.0, "{c}");
        // Added mass and inertia in sway and yaw are positive (the derivatives negative).
        assert!(d.y_vdot < 0.0 && d.n_rdot < 0.0);
    }
}
