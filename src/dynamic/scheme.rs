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
    /// Solves the last factorised Newton matrix, carried to the positions `q` (e.g. turned
    /// with them, where the model knows how its matrix turns), for `r`, in place.
    fn solve(&mut self, q: &[f64], r: &mut [f64]);
    /// Projects the state back onto its manifold after a step; the default does nothing.
    fn project(&mut self, _q: &mut [f64], _v: &mut [f64]) {}
    /// Whether a Newton matrix made at `(q0, v0)` may still serve at `(q, v)`: near enough
    /// that its stiffness and damping differ from the true matrix's by a bounded factor (so
    /// that a correction it gives is not much smaller than the true one). The default: when
    /// the lengths agree.
    fn matrix_serves(&self, q0: &[f64], v0: &[f64], q: &[f64], v: &[f64]) -> bool {
        q0.len() == q.len() && v0.len() == v.len()
    }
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
///
/// What it carries from step to step ([`Sdirk2Memory`]: where its factorisation was made and
/// the last two steps' stage rates, from which each stage's guess is extrapolated) only changes
/// how fast Newton converges, not where; a caller that saves a state saves it too
/// ([`Sdirk2::memory`], [`Sdirk2::restore`]) so that a restored run continues bit for bit.
#[derive(Debug, Clone, Default)]
pub struct Sdirk2 {
    /// The settings.
    pub newton: NewtonSettings,
    memory: Sdirk2Memory,
    /// Whether the factorisation has been made or has contracted an iteration since
    /// [`Sdirk2::new_interval`]; until then no stage is accepted on its first iteration.
    trusted: bool,
    /// The contraction last measured with the factorisation since it was made or since
    /// [`Sdirk2::new_interval`] [-]: what a first iteration leaves is about
    /// `theta / (1 - theta)` of its correction.
    theta: Option<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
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

/// What [`Sdirk2`] carries from one step to the next: the point its factorisation was made
/// at and the stage rates of the last two steps.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sdirk2Memory {
    /// `gamma h` the factorisation is for [s] (0: none).
    pub factorised_gh: f64,
    /// Time of the factorisation's linearisation point [s].
    pub t: f64,
    /// Positions and velocities of the linearisation point (empty without a factorisation).
    pub q: Vec<f64>,
    pub v: Vec<f64>,
    /// Step length the stage rates are of [s] (0: none).
    pub rates_h: f64,
    /// The last step's stage rates, then the step's before (empty where not known).
    pub k1: Vec<f64>,
    pub k2: Vec<f64>,
    pub k1_before: Vec<f64>,
    pub k2_before: Vec<f64>,
}

/// Reals before the vectors in [`Sdirk2Memory::to_reals`]: `factorised_gh`, `t`, `rates_h`
/// and the number of steps whose rates are known.
const MEMORY_HEADER: usize = 4;

impl Sdirk2Memory {
    /// The memory as reals for positions of length `nq` and velocities of length `nv`: the
    /// header, then `q`, `v` (if factorised), `k1`, `k2` (if a step is known), `k1_before`,
    /// `k2_before` (if two are). What is of another layout (the winch remeshed since) is left
    /// out: the scheme's next step would not use it; so is the factorisation unless
    /// `with_factorisation` (the caller cannot save what else it was made from).
    pub fn to_reals(&self, nq: usize, nv: usize, with_factorisation: bool) -> Vec<f64> {
        let factorised = with_factorisation
            && self.factorised_gh > 0.0
            && self.q.len() == nq
            && self.v.len() == nv;
        let known = if self.k1.len() != nv {
            0
        } else if self.k1_before.len() != nv {
            1
        } else {
            2
        };
        let mut out = vec![
            if factorised { self.factorised_gh } else { 0.0 },
            if factorised { self.t } else { 0.0 },
            if known > 0 { self.rates_h } else { 0.0 },
            known as f64,
        ];
        if factorised {
            out.extend_from_slice(&self.q);
            out.extend_from_slice(&self.v);
        }
        let parts = [&self.k1, &self.k2, &self.k1_before, &self.k2_before];
        for part in &parts[..2 * known] {
            out.extend_from_slice(part);
        }
        out
    }

    /// What [`Sdirk2Memory::to_reals`] wrote for positions of length `nq` and velocities of
    /// length `nv`, checked: the lengths, every value finite, a positive `gamma h` and step.
    pub fn from_reals(reals: &[f64], nq: usize, nv: usize) -> Result<Sdirk2Memory, String> {
        let Some(&[gh, t, rates_h, steps]) = reals.get(..MEMORY_HEADER) else {
            return Err(format!(
                "{} reals, fewer than the {MEMORY_HEADER}-real header",
                reals.len()
            ));
        };
        if let Some(x) = reals.iter().find(|x| !x.is_finite()) {
            return Err(format!("a value of {x}"));
        }
        if !(0.0..=1.0).contains(&gh) || !(0.0..=1.0).contains(&rates_h) {
            return Err(format!(
                "a factorisation for gamma h = {gh} s or rates of steps of {rates_h} s \
                 (allowed: [0, 1] s)"
            ));
        }
        let factorised = gh > 0.0;
        let known = match steps {
            0.0 => 0,
            1.0 => 1,
            2.0 => 2,
            _ => return Err(format!("{steps} steps of rates (allowed: 0, 1, 2)")),
        };
        if (known > 0) != (rates_h > 0.0) {
            return Err(format!("{known} steps of rates of steps of {rates_h} s"));
        }
        let expected = MEMORY_HEADER + if factorised { nq + nv } else { 0 } + 2 * known * nv;
        if reals.len() != expected {
            return Err(format!(
                "{} reals, where the layout and header need {expected}",
                reals.len()
            ));
        }
        let mut rest = &reals[MEMORY_HEADER..];
        let mut take = |n: usize| {
            let (head, tail) = rest.split_at(n);
            rest = tail;
            head.to_vec()
        };
        let (q, v) = if factorised {
            (take(nq), take(nv))
        } else {
            (Vec::new(), Vec::new())
        };
        let step = |k: usize| if known >= k { nv } else { 0 };
        Ok(Sdirk2Memory {
            factorised_gh: gh,
            t: if factorised { t } else { 0.0 },
            q,
            v,
            rates_h,
            k1: take(step(1)),
            k2: take(step(1)),
            k1_before: take(step(2)),
            k2_before: take(step(2)),
        })
    }
}

/// How much work the Newton iterations did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NewtonCounts {
    /// Residual evaluations [-].
    pub iterations: u64,
    /// Factorisations [-].
    pub factorisations: u64,
}

/// The smallest contraction a first iteration is taken to have [-] (a measured one can be
/// smaller by chance).
const SMALLEST_CONTRACTION: f64 = 0.01;

/// Below this velocity correction [m/s, rad/s] a second iteration counts as converged
/// whatever its contraction (which rounding sets there): a thousandth of the tolerance.
const CONTRACTION_FLOOR: f64 = 1e-3;

impl Sdirk2 {
    /// `gamma = 1 - 1/sqrt(2)` [-].
    pub const GAMMA: f64 = 1.0 - std::f64::consts::FRAC_1_SQRT_2;

    /// Forgets the factorisation and the rates: the next step factorises afresh and starts
    /// from zero rates.
    pub fn forget(&mut self) {
        self.memory = Sdirk2Memory::default();
        self.trusted = false;
        self.theta = None;
    }

    /// Starts a new interval of the inputs (a communication step): the factorisation, made
    /// before it, is not trusted until an iteration with it has contracted, so the first
    /// stage takes at least two iterations (a restored [`Sdirk2::restore`] memory is treated
    /// alike).
    pub fn new_interval(&mut self) {
        self.trusted = false;
        self.theta = None;
    }

    /// What the scheme carries to its next step.
    pub fn memory(&self) -> &Sdirk2Memory {
        &self.memory
    }

    /// Continues from `memory` (of the same right-hand side's layout), factorising again at
    /// its linearisation point: `rhs` must be as it was when that factorisation was made.
    /// `false` if the Newton matrix there is singular (the memory is then forgotten).
    pub fn restore<R: ImplicitRightHandSide + ?Sized>(
        &mut self,
        rhs: &mut R,
        memory: Sdirk2Memory,
    ) -> bool {
        self.memory = memory;
        self.trusted = false;
        self.theta = None;
        let m = &self.memory;
        if m.factorised_gh > 0.0
            && !rhs.factorise(
                m.t,
                &m.q,
                &m.v,
                m.factorised_gh,
                m.factorised_gh * m.factorised_gh,
            )
        {
            self.forget();
            return false;
        }
        true
    }

    /// Stage `stage`'s guess (1 or 2) for a step of `h` [s] into `k`: the last step's rate
    /// extrapolated over the two last steps when they were of `h`; `false` if no step is
    /// known.
    fn guess(&self, stage: usize, h: f64, k: &mut [f64]) -> bool {
        let m = &self.memory;
        let (last, before) = if stage == 1 {
            (&m.k1, &m.k1_before)
        } else {
            (&m.k2, &m.k2_before)
        };
        if last.len() != k.len() {
            return false;
        }
        if before.len() == k.len() && m.rates_h == h {
            for ((ki, a), b) in k.iter_mut().zip(last).zip(before) {
                *ki = 2.0 * a - b;
            }
        } else {
            k.copy_from_slice(last);
        }
        true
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
        let m = &self.memory;
        if m.q.len() != nq || m.v.len() != nv || m.factorised_gh != gh {
            // A new layout (the winch remeshed) or step: the factorisation does not apply.
            self.memory.factorised_gh = 0.0;
        }
        for buf in [
            &mut self.k1,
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
        if !self.guess(1, h, &mut k) {
            k.iter_mut().for_each(|x| *x = 0.0);
        }
        let result = self.stage(rhs, t + gh, gh, q, &mut k);
        self.k1 = k;
        result?;
        self.v1.copy_from_slice(&self.vs);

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
        if !self.guess(2, h, &mut k2) {
            k2.copy_from_slice(&self.k1);
        }
        let result = self.stage(rhs, t + h, gh, q, &mut k2);
        self.k2 = k2;
        result?;

        // The step's rates become the last step's (the previous last the one before, if of
        // the same length).
        let m = &mut self.memory;
        if m.rates_h == h && m.k1.len() == nv {
            std::mem::swap(&mut m.k1_before, &mut m.k1);
            std::mem::swap(&mut m.k2_before, &mut m.k2);
        } else {
            m.k1_before.clear();
            m.k2_before.clear();
        }
        m.k1.clear();
        m.k1.extend_from_slice(&self.k1);
        m.k2.clear();
        m.k2.extend_from_slice(&self.k2);
        m.rates_h = h;
        q.copy_from_slice(&self.qs);
        v.copy_from_slice(&self.vs);
        rhs.project(q, v);
        // The factorisation is kept only while it serves the state reached: so it always
        // serves the state it is saved with (which a restore checks).
        if m.factorised_gh > 0.0 && !rhs.matrix_serves(&m.q, &m.v, q, v) {
            m.factorised_gh = 0.0;
        }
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

    /// Factorises the Newton matrix at the stage's state at `t` [s] and remembers where.
    fn factorise<R: ImplicitRightHandSide + ?Sized>(
        &mut self,
        rhs: &mut R,
        t: f64,
        gh: f64,
    ) -> bool {
        self.counts.factorisations += 1;
        let m = &mut self.memory;
        m.factorised_gh = 0.0;
        if !rhs.factorise(t, &self.qs, &self.vs, gh, gh * gh) {
            return false;
        }
        m.factorised_gh = gh;
        m.t = t;
        m.q.clear();
        m.q.extend_from_slice(&self.qs);
        m.v.clear();
        m.v.extend_from_slice(&self.vs);
        self.trusted = true;
        self.theta = None;
        true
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
            if self.memory.factorised_gh == 0.0 {
                if factorisations == s.factorisations {
                    return Err(NonConvergence {
                        iterations,
                        residual: last,
                    });
                }
                factorisations += 1;
                since_factorisation = 0;
                if !self.factorise(rhs, t, gh) {
                    return Err(NonConvergence {
                        iterations,
                        residual: f64::INFINITY,
                    });
                }
            }
            rhs.residual(t, &self.qs, &self.vs, k, &mut self.r);
            rhs.solve(&self.qs, &mut self.r);
            iterations += 1;
            since_factorisation += 1;
            self.counts.iterations += 1;
            let (mut largest, mut finite) = (0.0f64, true);
            for (ki, di) in k.iter_mut().zip(&self.r) {
                *ki -= di;
                largest = largest.max((gh * di).abs());
                finite &= di.is_finite();
            }
            if !(finite && largest.is_finite()) {
                // Start the stage again from zero with a fresh factorisation.
                k.iter_mut().for_each(|x| *x = 0.0);
                self.memory.factorised_gh = 0.0;
                last = f64::INFINITY;
                continue;
            }
            // The corrections of simplified Newton shrink by the contraction `theta` each
            // iteration, so what is left after this one is about `theta / (1 - theta)` of it.
            let measured = since_factorisation > 1;
            let theta = if measured {
                largest / last
            } else {
                self.theta.map_or(1.0, |th| th.max(SMALLEST_CONTRACTION))
            };
            let left = if theta < 1.0 {
                largest * theta / (1.0 - theta)
            } else {
                largest
            };
            // A factorisation from before this interval is trusted once it has contracted an
            // iteration (or the corrections are down to rounding).
            let contracts =
                theta <= s.slowest_contraction || largest <= CONTRACTION_FLOOR * s.tolerance;
            if measured && contracts {
                self.trusted = true;
                self.theta = Some(theta);
            }
            if left <= s.tolerance && (self.trusted || measured && contracts) {
                self.stage_state(rhs, gh, q0, k);
                return Ok(());
            }
            if (measured && !contracts) || since_factorisation >= s.iterations_per_factorisation {
                self.memory.factorised_gh = 0.0;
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
        fn solve(&mut self, _q: &[f64], r: &mut [f64]) {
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
