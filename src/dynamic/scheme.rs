//! Time schemes for second-order systems split into positions `q` and velocities `v`. A scheme
//! takes any right-hand side; the models supply it.
//!
//! Two schemes: [`SemiImplicitEuler`], explicit, one right-hand side a step, stable only below
//! the period of the stiffest mode (the reference); and [`Sdirk2`], implicit and L-stable, whose
//! step is set by accuracy alone, solved by Newton's method on the model's own Jacobian
//! ([`ImplicitRightHandSide`]).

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

/// What an implicit scheme needs of a second-order model `M(q) dv/dt = G(t, q, v)`,
/// `dq/dt = v` (positions may live on a manifold, moved by velocity-space displacements).
pub trait ImplicitRightHandSide {
    /// The positions `q0` moved by the displacement `dx` (velocity-space, e.g. a rotation
    /// vector for an attitude) into `q`.
    fn displace(&self, q0: &[f64], dx: &[f64], q: &mut [f64]);
    /// The residual `M(q) a - G(t, q, v)` of the equations of motion for the velocity rate `a`
    /// into `r`; `r` is zero when `a` is the model's velocity rate at `(t, q, v)`.
    fn residual(&mut self, t: f64, q: &[f64], v: &[f64], a: &[f64], r: &mut [f64]);
    /// Factorises the Newton matrix `M - c_v dG/dv - c_q dG/dq` at `(t, q, v)` (the Jacobian
    /// of [`ImplicitRightHandSide::residual`] in `a` when `v` moves by `c_v da` and `q` by
    /// `c_q da`, the mass matrix's own change left out); `false` if it is singular.
    fn factorise(&mut self, t: f64, q: &[f64], v: &[f64], c_v: f64, c_q: f64) -> bool;
    /// Solves the last factorised Newton matrix for `r`, in place.
    fn solve(&mut self, r: &mut [f64]);
    /// Projects the state back onto its manifold after a step; the default does nothing.
    fn project(&mut self, _q: &mut [f64], _v: &mut [f64]) {}
}

/// Why an implicit step failed: Newton's method did not converge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NonConvergence {
    /// Newton iterations spent on the stage that failed.
    pub iterations: usize,
    /// Largest velocity correction of the last iteration [m/s or rad/s] (infinite if the
    /// Newton matrix was singular or the residual not finite).
    pub residual: f64,
}

/// Settings of the Newton iteration of [`Sdirk2`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonSettings {
    /// Converged when the largest velocity correction, or what the iteration's contraction
    /// says is left after it, is below this [m/s, rad/s].
    pub tolerance: f64,
    /// Iterations with one factorisation before it is renewed [-].
    pub iterations_per_factorisation: usize,
    /// Factorisations a stage may use before the step is given up [-].
    pub factorisations: usize,
    /// A contraction (correction over the previous one) above this renews the factorisation
    /// [-].
    pub slowest_contraction: f64,
}

impl Default for NewtonSettings {
    fn default() -> Self {
        NewtonSettings {
            tolerance: 1e-7,
            iterations_per_factorisation: 6,
            factorisations: 3,
            slowest_contraction: 0.5,
        }
    }
}

/// Alexander's two-stage, second-order, L-stable, stiffly accurate singly diagonally implicit
/// Runge-Kutta scheme (SIAM J. Numer. Anal. 14, 1977): `gamma = 1 - 1/sqrt(2)`, stages at
/// `t + gamma h` and `t + h`, the second stage the new state.
///
/// Chosen over generalized-alpha for this model because it is a one-step scheme: the state is
/// positions and velocities alone (no acceleration history to save in an FMU state or to remesh
/// when the winch adds or removes a node), it restarts exactly after any change of inputs, and
/// L-stability removes modes far above `1/h` (the axial waves of a real, stiff cable) without a
/// damping parameter to tune; both stages share `gamma h`, so one factorisation of the Newton
/// matrix serves both stages and every step of the same length.
///
/// Each stage solves for its velocity rate `k` with `v = v0 + ... + gamma h k` and
/// `q = q0 + ... + gamma h v` by simplified Newton: the factorisation is kept while the iteration
/// contracts, renewed when it does not, and the step fails ([`NonConvergence`]) after
/// [`NewtonSettings::factorisations`] of them, so the caller can cut it.
#[derive(Debug, Clone, Default)]
pub struct Sdirk2 {
    /// The settings.
    pub newton: NewtonSettings,
    /// Step length the current factorisation is for [s] (0: none).
    factorised_for: f64,
    /// The last step's stage rates, each the guess of the same stage of the next step: the
    /// stiff components' rates differ from stage to stage but repeat from step to step.
    k1: Vec<f64>,
    k2: Vec<f64>,
    /// Whether `k2` holds the last step's second stage (else stage 2 starts from `k1`).
    k2_known: bool,
    v1: Vec<f64>,
    base_v: Vec<f64>,
    base_dx: Vec<f64>,
    dx: Vec<f64>,
    qs: Vec<f64>,
    vs: Vec<f64>,
    r: Vec<f64>,
    /// Newton iterations and factorisations so far [-].
    pub counts: NewtonCounts,
}

/// How much work the Newton iterations did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NewtonCounts {
    /// Residual evaluations [-].
    pub iterations: u64,
    /// Factorisations [-].
    pub factorisations: u64,
}

impl Sdirk2 {
    /// `gamma = 1 - 1/sqrt(2)` [-].
    pub const GAMMA: f64 = 1.0 - std::f64::consts::FRAC_1_SQRT_2;

    /// Forgets the factorisation: the next step factorises afresh (so that a run's result
    /// depends on its state and inputs only, wherever it was restored from).
    pub fn forget(&mut self) {
        self.factorised_for = 0.0;
        self.k1.iter_mut().for_each(|k| *k = 0.0);
        self.k2_known = false;
    }

    /// One step of length `h` [s] from time `t` [s]. On error `q` and `v` are unchanged.
    pub fn step<R: ImplicitRightHandSide + ?Sized>(
        &mut self,
        rhs: &mut R,
        t: f64,
        h: f64,
        q: &mut [f64],
        v: &mut [f64],
    ) -> Result<(), NonConvergence> {
        let (nq, nv) = (q.len(), v.len());
        let g = Self::GAMMA;
        let gh = g * h;
        if self.k1.len() != nv {
            // A new layout (the winch remeshed): nothing of the last one applies.
            self.factorised_for = 0.0;
            self.k1.clear();
            self.k1.resize(nv, 0.0);
            self.k2_known = false;
        }
        if self.factorised_for != h {
            self.factorised_for = 0.0;
        }
        for buf in [
            &mut self.k2,
            &mut self.v1,
            &mut self.base_v,
            &mut self.base_dx,
            &mut self.dx,
            &mut self.vs,
            &mut self.r,
        ] {
            buf.resize(nv, 0.0);
        }
        self.qs.resize(nq, 0.0);

        // Stage 1: v1 = v + gh k1, q1 = q + gh v1.
        self.base_v.copy_from_slice(v);
        for (d, vi) in self.base_dx.iter_mut().zip(v.iter()) {
            *d = gh * vi;
        }
        let mut k = std::mem::take(&mut self.k1);
        self.stage(rhs, t + gh, gh, q, &mut k)?;
        self.v1.copy_from_slice(&self.vs);
        self.k1 = k;

        // Stage 2: v2 = v + (1 - g) h k1 + gh k2, q2 = q + (1 - g) h v1 + gh v2.
        let w = (1.0 - g) * h;
        for (((bv, bx), (vi, ki)), v1) in self
            .base_v
            .iter_mut()
            .zip(self.base_dx.iter_mut())
            .zip(v.iter().zip(&self.k1))
            .zip(&self.v1)
        {
            *bv = vi + w * ki;
            *bx = w * v1 + gh * *bv;
        }
        let mut k2 = std::mem::take(&mut self.k2);
        if !self.k2_known {
            k2.copy_from_slice(&self.k1);
        }
        let result = self.stage(rhs, t + h, gh, q, &mut k2);
        self.k2 = k2;
        self.k2_known = result.is_ok();
        result?;
        q.copy_from_slice(&self.qs);
        v.copy_from_slice(&self.vs);
        rhs.project(q, v);
        Ok(())
    }

    /// The stage's velocities `vs = base_v + gh k` and positions `qs = q0 + base_dx + gh^2 k`.
    fn stage_state<R: ImplicitRightHandSide + ?Sized>(
        &mut self,
        rhs: &R,
        gh: f64,
        q0: &[f64],
        k: &[f64],
    ) {
        for ((vs, dx), ((bv, bx), ki)) in self
            .vs
            .iter_mut()
            .zip(self.dx.iter_mut())
            .zip(self.base_v.iter().zip(&self.base_dx).zip(k))
        {
            *vs = bv + gh * ki;
            *dx = bx + gh * gh * ki;
        }
        rhs.displace(q0, &self.dx, &mut self.qs);
    }

    /// Solves one stage at time `t` for its velocity rate `k` (guess on entry) with
    /// `v = base_v + gh k`, `q = q0 + base_dx + gh^2 k`; leaves the stage's state in `qs`,
    /// `vs`.
    fn stage<R: ImplicitRightHandSide + ?Sized>(
        &mut self,
        rhs: &mut R,
        t: f64,
        gh: f64,
        q0: &[f64],
        k: &mut [f64],
    ) -> Result<(), NonConvergence> {
        let s = self.newton;
        let mut iterations = 0;
        let mut factorisations = 0;
        let mut last = f64::INFINITY;
        let mut since_factorisation = 0;
        loop {
            self.stage_state(rhs, gh, q0, k);
            if self.factorised_for == 0.0 {
                if factorisations == s.factorisations {
                    return Err(NonConvergence {
                        iterations,
                        residual: last,
                    });
                }
                factorisations += 1;
                self.counts.factorisations += 1;
                since_factorisation = 0;
                if !rhs.factorise(t, &self.qs, &self.vs, gh, gh * gh) {
                    return Err(NonConvergence {
                        iterations,
                        residual: f64::INFINITY,
                    });
                }
                self.factorised_for = gh / Self::GAMMA;
            }
            rhs.residual(t, &self.qs, &self.vs, k, &mut self.r);
            rhs.solve(&mut self.r);
            iterations += 1;
            since_factorisation += 1;
            self.counts.iterations += 1;
            let mut largest = 0.0f64;
            for (ki, di) in k.iter_mut().zip(&self.r) {
                *ki -= di;
                largest = largest.max((gh * di).abs());
            }
            if !largest.is_finite() {
                // Start the stage again from its guess with a fresh factorisation.
                k.iter_mut().for_each(|x| *x = 0.0);
                self.factorised_for = 0.0;
                last = f64::INFINITY;
                continue;
            }
            // The corrections of simplified Newton shrink by the contraction `theta` each
            // iteration, so what is left after this one is about `theta / (1 - theta)` of it.
            let theta = largest / last;
            let left = if since_factorisation > 1 && theta < 1.0 {
                largest * theta / (1.0 - theta)
            } else {
                largest
            };
            if left <= s.tolerance {
                self.stage_state(rhs, gh, q0, k);
                return Ok(());
            }
            if (since_factorisation > 1 && largest > s.slowest_contraction * last)
                || since_factorisation >= s.iterations_per_factorisation
            {
                self.factorised_for = 0.0;
            }
            last = largest;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x'' = -omega^2 x - 2 zeta omega x'.
    struct Oscillator {
        omega: f64,
        zeta: f64,
        pivot: f64,
    }

    impl SplitRightHandSide for Oscillator {
        fn velocity_rate(&mut self, _t: f64, q: &[f64], v: &[f64], dv: &mut [f64]) {
            dv[0] = -self.omega * self.omega * q[0] - 2.0 * self.zeta * self.omega * v[0];
        }
        fn position_rate(&mut self, _t: f64, _q: &[f64], v: &[f64], dq: &mut [f64]) {
            dq[0] = v[0];
        }
    }

    impl ImplicitRightHandSide for Oscillator {
        fn displace(&self, q0: &[f64], dx: &[f64], q: &mut [f64]) {
            q[0] = q0[0] + dx[0];
        }
        fn residual(&mut self, _t: f64, q: &[f64], v: &[f64], a: &[f64], r: &mut [f64]) {
            r[0] = a[0] + self.omega * self.omega * q[0] + 2.0 * self.zeta * self.omega * v[0];
        }
        fn factorise(&mut self, _t: f64, _q: &[f64], _v: &[f64], c_v: f64, c_q: f64) -> bool {
            self.pivot = 1.0 + c_v * 2.0 * self.zeta * self.omega + c_q * self.omega * self.omega;
            true
        }
        fn solve(&mut self, r: &mut [f64]) {
            r[0] /= self.pivot;
        }
    }

    /// `(q, v)` after `steps` SDIRK2 steps of `h` from `(1, 0)`.
    fn sdirk2_after(omega: f64, zeta: f64, h: f64, steps: usize) -> (f64, f64) {
        let mut rhs = Oscillator {
            omega,
            zeta,
            pivot: 1.0,
        };
        let (mut q, mut v) = ([1.0], [0.0]);
        let mut scheme = Sdirk2::default();
        for i in 0..steps {
            scheme
                .step(&mut rhs, i as f64 * h, h, &mut q, &mut v)
                .unwrap();
        }
        (q[0], v[0])
    }

    #[test]
    fn sdirk2_damps_modes_far_above_the_step_and_is_second_order_below() {
        // L-stability: an undamped mode with omega h = 1000 is gone after a few steps.
        let (q, v) = sdirk2_after(1e4, 0.0, 0.1, 5);
        assert!(q.abs() < 1e-3 && v.abs() < 1e-3 * 1e4, "{q} {v}");
        // Second order: halving the step quarters the phase error of x'' = -x at t = 2 pi
        // (seen in the velocity, which crosses zero there).
        let error = |steps: usize| {
            let h = std::f64::consts::TAU / steps as f64;
            let (_, v) = sdirk2_after(1.0, 0.0, h, steps);
            v.abs()
        };
        let ratio = error(200) / error(400);
        assert!((3.6..4.4).contains(&ratio), "error ratio {ratio}");
    }

    fn amplitude_after(omega_h: f64, zeta: f64, steps: usize) -> f64 {
        let mut rhs = Oscillator {
            omega: 1.0,
            zeta,
            pivot: 1.0,
        };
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
