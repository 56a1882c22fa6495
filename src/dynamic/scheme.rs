//! Time schemes for second-order systems split into positions `q` and velocities `v`. A scheme
//! takes any right-hand side; the models supply it.

/// The right-hand side of `dq/dt = Q(t, q, v)`, `dv/dt = A(t, q, v)`.
pub trait SplitRightHandSide {
    /// `dv/dt` at `(t, q, v)` into `dv` (same length as `v`).
    fn velocity_rate(&mut self, t: f64, q: &[f64], v: &[f64], dv: &mut [f64]);
    /// `dq/dt` at `(t, q, v)` into `dq` (same length as `q`).
    fn position_rate(&mut self, t: f64, q: &[f64], v: &[f64], dq: &mut [f64]);
    /// Called after every step to project the state back onto its manifold (e.g. unit
    /// quaternions); the default does nothing.
    fn project(&mut self, _q: &mut [f64], _v: &mut [f64]) {}
}

/// Semi-implicit (symplectic) Euler: `v1 = v0 + h A(t0, q0, v0)`, `q1 = q0 + h Q(t1, q0, v1)`.
///
/// One right-hand-side evaluation per step. For an oscillator of frequency `omega` [rad/s] with
/// damping ratio `zeta` it is stable for `omega h < 2 (sqrt(1 + zeta^2) - zeta)` and, undamped,
/// neither adds nor removes energy on average, which suits the lightly damped axial waves of a
/// lumped-mass line (the stiffest part of the system).
#[derive(Debug, Clone, Default)]
pub struct SemiImplicitEuler {
    dq: Vec<f64>,
    dv: Vec<f64>,
}

impl SemiImplicitEuler {
    /// Largest stable `omega h` for an oscillator with damping ratio `zeta` [-].
    pub fn stability_limit(zeta: f64) -> f64 {
        2.0 * ((1.0 + zeta * zeta).sqrt() - zeta)
    }

    /// One step of length `h` [s] from time `t` [s].
    pub fn step<R: SplitRightHandSide + ?Sized>(
        &mut self,
        rhs: &mut R,
        t: f64,
        h: f64,
        q: &mut [f64],
        v: &mut [f64],
    ) {
        self.dv.resize(v.len(), 0.0);
        rhs.velocity_rate(t, q, v, &mut self.dv);
        for (vi, ai) in v.iter_mut().zip(&self.dv) {
            *vi += h * ai;
        }
        self.dq.resize(q.len(), 0.0);
        rhs.position_rate(t + h, q, v, &mut self.dq);
        for (qi, ri) in q.iter_mut().zip(&self.dq) {
            *qi += h * ri;
        }
        rhs.project(q, v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x'' = -omega^2 x - 2 zeta omega x'.
    struct Oscillator {
        omega: f64,
        zeta: f64,
    }

    impl SplitRightHandSide for Oscillator {
        fn velocity_rate(&mut self, _t: f64, q: &[f64], v: &[f64], dv: &mut [f64]) {
            dv[0] = -self.omega * self.omega * q[0] - 2.0 * self.zeta * self.omega * v[0];
        }
        fn position_rate(&mut self, _t: f64, _q: &[f64], v: &[f64], dq: &mut [f64]) {
            dq[0] = v[0];
        }
    }

    fn amplitude_after(omega_h: f64, zeta: f64, steps: usize) -> f64 {
        let mut rhs = Oscillator { omega: 1.0, zeta };
        let (mut q, mut v) = ([1.0], [0.0]);
        let mut scheme = SemiImplicitEuler::default();
        for i in 0..steps {
            scheme.step(&mut rhs, i as f64 * omega_h, omega_h, &mut q, &mut v);
        }
        q[0].hypot(v[0])
    }

    #[test]
    fn undamped_oscillator_keeps_its_amplitude_below_the_stability_limit() {
        // Symplectic Euler conserves a modified energy: the amplitude stays bounded.
        assert!(amplitude_after(0.5, 0.0, 100_000) < 1.5);
        assert!(amplitude_after(1.9, 0.0, 100_000) < 20.0);
    }

    #[test]
    fn damped_oscillator_is_stable_inside_and_unstable_outside_the_limit() {
        // The Jury criterion of the scheme's amplification matrix gives
        // omega h < 2 (sqrt(1 + zeta^2) - zeta).
        let zeta = 0.2;
        let limit = SemiImplicitEuler::stability_limit(zeta);
        assert!(amplitude_after(0.98 * limit, zeta, 20_000) < 1.0);
        assert!(amplitude_after(1.02 * limit, zeta, 200) > 1e3);
    }
}
