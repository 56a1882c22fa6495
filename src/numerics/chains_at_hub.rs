//! Direct solution of a linear system whose unknowns form chains of 3-vectors ("arms"), each
//! chain joined at its last block to one 6-vector (the "hub"): block-tridiagonal along every
//! arm, and a 3x6 / 6x3 coupling between an arm's last block and the hub. Elimination runs
//! along each arm from its free end towards the hub (block Thomas), so a factorisation and a
//! solve cost O(blocks) with fixed-size 3x3 and 6x6 blocks.
//!
//! The matrix is general (not assumed symmetric); no pivoting across blocks, so it suits
//! block-diagonally dominant matrices such as `M - c_v dF/dv - c_q dF/dq` of a lumped-mass
//! system at a small step.

use nalgebra::{Matrix3, Matrix3x6, Matrix6, Matrix6x3, Vector3, Vector6};

/// One arm: `diagonal[i]` is block `(i, i)`, `lower[i]` block `(i + 1, i)`, `upper[i]` block
/// `(i, i + 1)`, numbered from the free end (0) to the block next to the hub (`len - 1`);
/// `to_hub` is block `(len - 1, hub)` and `from_hub` block `(hub, len - 1)`.
#[derive(Debug, Clone, Default)]
pub struct Arm {
    /// Diagonal blocks.
    pub diagonal: Vec<Matrix3<f64>>,
    /// Blocks below the diagonal, one fewer than the diagonal ones.
    pub lower: Vec<Matrix3<f64>>,
    /// Blocks above the diagonal, one fewer than the diagonal ones.
    pub upper: Vec<Matrix3<f64>>,
    /// Coupling of the last block's rows to the hub's unknowns.
    pub to_hub: Matrix3x6<f64>,
    /// Coupling of the hub's rows to the last block's unknowns.
    pub from_hub: Matrix6x3<f64>,
}

impl Arm {
    /// Number of 3-blocks.
    pub fn len(&self) -> usize {
        self.diagonal.len()
    }

    /// Whether the arm has no blocks.
    pub fn is_empty(&self) -> bool {
        self.diagonal.is_empty()
    }

    /// Empties the arm and makes room for `n` blocks of zeros.
    pub fn reset(&mut self, n: usize) {
        self.diagonal.clear();
        self.diagonal.resize(n, Matrix3::zeros());
        self.lower.clear();
        self.lower.resize(n.saturating_sub(1), Matrix3::zeros());
        self.upper.clear();
        self.upper.resize(n.saturating_sub(1), Matrix3::zeros());
        self.to_hub = Matrix3x6::zeros();
        self.from_hub = Matrix6x3::zeros();
    }
}

/// The system: its arms and the hub's own 6x6 block.
#[derive(Debug, Clone, Default)]
pub struct ChainsAtHub {
    /// The arms.
    pub arms: Vec<Arm>,
    /// The hub's block.
    pub hub: Matrix6<f64>,
}

/// One arm's factors: the inverses of the eliminated diagonal blocks and `S_i^-1 U_i`.
#[derive(Debug, Clone, Default)]
struct ArmFactors {
    inverse_pivots: Vec<Matrix3<f64>>,
    /// `S_i^-1 U_i` for `i < len - 1`, `S_last^-1 to_hub` apart.
    right: Vec<Matrix3<f64>>,
    last_to_hub: Matrix3x6<f64>,
}

/// A factorisation of [`ChainsAtHub`], reused for any number of right-hand sides.
#[derive(Debug, Clone, Default)]
pub struct ChainsAtHubFactors {
    arms: Vec<ArmFactors>,
    lower: Vec<Vec<Matrix3<f64>>>,
    from_hub: Vec<Matrix6x3<f64>>,
    inverse_hub: Matrix6<f64>,
    forward: Vec<Vec<Vector3<f64>>>,
}

/// A pivot block (named by arm and block, or the hub as `arm = None`) was singular.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SingularBlock {
    /// The arm, `None` for the hub.
    pub arm: Option<usize>,
    /// Block within the arm (0 for the hub).
    pub block: usize,
}

impl ChainsAtHubFactors {
    /// Factorises `system` into `self` (reusing its memory).
    pub fn factorise(&mut self, system: &ChainsAtHub) -> Result<(), SingularBlock> {
        let n_arms = system.arms.len();
        self.arms.resize_with(n_arms, ArmFactors::default);
        self.lower.resize_with(n_arms, Vec::new);
        self.from_hub.resize(n_arms, Matrix6x3::zeros());
        self.forward.resize_with(n_arms, Vec::new);
        let mut hub = system.hub;
        for (a, arm) in system.arms.iter().enumerate() {
            let f = &mut self.arms[a];
            let n = arm.len();
            f.inverse_pivots.clear();
            f.right.clear();
            self.lower[a].clear();
            self.lower[a].extend_from_slice(&arm.lower);
            self.from_hub[a] = arm.from_hub;
            if n == 0 {
                continue;
            }
            let mut pivot = arm.diagonal[0];
            for i in 0..n {
                let inverse = pivot.try_inverse().ok_or(SingularBlock {
                    arm: Some(a),
                    block: i,
                })?;
                f.inverse_pivots.push(inverse);
                if i + 1 < n {
                    let right = inverse * arm.upper[i];
                    pivot = arm.diagonal[i + 1] - arm.lower[i] * right;
                    f.right.push(right);
                }
            }
            f.last_to_hub = f.inverse_pivots[n - 1] * arm.to_hub;
            hub -= arm.from_hub * f.last_to_hub;
        }
        self.inverse_hub = hub.try_inverse().ok_or(SingularBlock {
            arm: None,
            block: 0,
        })?;
        Ok(())
    }

    /// Solves in place: `arms[a][i]` and `hub` hold the right-hand side on entry, the solution
    /// on return (blocks numbered as in [`Arm`]).
    pub fn solve(&mut self, arms: &mut [&mut [Vector3<f64>]], hub: &mut Vector6<f64>) {
        let mut y_hub = *hub;
        for (a, r) in arms.iter_mut().enumerate() {
            let f = &self.arms[a];
            let n = r.len();
            debug_assert_eq!(n, f.inverse_pivots.len());
            if n == 0 {
                continue;
            }
            // Forward: y_i = r_i - L_{i-1} S_{i-1}^-1 y_{i-1}, kept as S_i^-1 y_i.
            let z = &mut self.forward[a];
            z.clear();
            let mut y = r[0];
            for i in 0..n {
                if i > 0 {
                    y = r[i] - self.lower[a][i - 1] * z[i - 1];
                }
                z.push(f.inverse_pivots[i] * y);
            }
            y_hub -= self.from_hub[a] * z[n - 1];
        }
        *hub = self.inverse_hub * y_hub;
        for (a, r) in arms.iter_mut().enumerate() {
            let f = &self.arms[a];
            let n = r.len();
            if n == 0 {
                continue;
            }
            let z = &self.forward[a];
            let mut x = z[n - 1] - f.last_to_hub * *hub;
            r[n - 1] = x;
            for i in (0..n - 1).rev() {
                x = z[i] - f.right[i] * x;
                r[i] = x;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A pseudo-random number in [-1, 1) from a counter (reproducible without a crate).
    fn noise(k: &mut u64) -> f64 {
        *k = k
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*k >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    fn random_system(lengths: &[usize], seed: u64) -> ChainsAtHub {
        let mut k = seed;
        let m3 = |k: &mut u64, diag: f64| {
            Matrix3::from_fn(|i, j| noise(k) + if i == j { diag } else { 0.0 })
        };
        let arms = lengths
            .iter()
            .map(|&n| {
                let mut arm = Arm::default();
                arm.reset(n);
                for d in &mut arm.diagonal {
                    *d = m3(&mut k, 8.0);
                }
                for b in arm.lower.iter_mut().chain(arm.upper.iter_mut()) {
                    *b = m3(&mut k, 0.0);
                }
                arm.to_hub = Matrix3x6::from_fn(|_, _| noise(&mut k));
                arm.from_hub = Matrix6x3::from_fn(|_, _| noise(&mut k));
                arm
            })
            .collect();
        let hub = Matrix6::from_fn(|i, j| noise(&mut k) + if i == j { 10.0 } else { 0.0 });
        ChainsAtHub { arms, hub }
    }

    /// The same system as one dense matrix: the arms' blocks in order, then the hub.
    fn dense(s: &ChainsAtHub) -> DMatrix<f64> {
        let n: usize = s.arms.iter().map(|a| 3 * a.len()).sum::<usize>() + 6;
        let mut m = DMatrix::zeros(n, n);
        let hub = n - 6;
        let mut at = 0;
        for arm in &s.arms {
            for i in 0..arm.len() {
                let r = at + 3 * i;
                m.view_mut((r, r), (3, 3)).copy_from(&arm.diagonal[i]);
                if i + 1 < arm.len() {
                    m.view_mut((r + 3, r), (3, 3)).copy_from(&arm.lower[i]);
                    m.view_mut((r, r + 3), (3, 3)).copy_from(&arm.upper[i]);
                }
            }
            if !arm.is_empty() {
                let last = at + 3 * (arm.len() - 1);
                m.view_mut((last, hub), (3, 6)).copy_from(&arm.to_hub);
                m.view_mut((hub, last), (6, 3)).copy_from(&arm.from_hub);
            }
            at += 3 * arm.len();
        }
        m.view_mut((hub, hub), (6, 6)).copy_from(&s.hub);
        m
    }

    #[test]
    fn solution_matches_a_dense_lu_solve_with_two_arms_one_of_them_empty_or_short() {
        for lengths in [vec![5, 7], vec![0, 4], vec![1, 1], vec![30, 0]] {
            let system = random_system(&lengths, 7 + lengths[0] as u64);
            let mut factors = ChainsAtHubFactors::default();
            factors.factorise(&system).unwrap();
            let mut k = 99;
            let mut rhs: Vec<Vec<Vector3<f64>>> = lengths
                .iter()
                .map(|&n| {
                    (0..n)
                        .map(|_| Vector3::from_fn(|_, _| noise(&mut k)))
                        .collect()
                })
                .collect();
            let mut hub = Vector6::from_fn(|_, _| noise(&mut k));
            let flat: Vec<f64> = rhs
                .iter()
                .flatten()
                .flat_map(|v| v.iter().copied())
                .chain(hub.iter().copied())
                .collect();
            let expected = dense(&system)
                .lu()
                .solve(&nalgebra::DVector::from_vec(flat))
                .unwrap();
            {
                let mut views: Vec<&mut [Vector3<f64>]> =
                    rhs.iter_mut().map(|v| v.as_mut_slice()).collect();
                factors.solve(&mut views, &mut hub);
            }
            let got: Vec<f64> = rhs
                .iter()
                .flatten()
                .flat_map(|v| v.iter().copied())
                .chain(hub.iter().copied())
                .collect();
            let worst = got
                .iter()
                .zip(expected.iter())
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(worst < 1e-12, "{lengths:?}: off by {worst}");
        }
    }

    #[test]
    fn a_singular_pivot_is_named() {
        let mut system = random_system(&[3, 2], 1);
        system.arms[1].diagonal[0] = Matrix3::zeros();
        let mut factors = ChainsAtHubFactors::default();
        assert_eq!(
            factors.factorise(&system),
            Err(SingularBlock {
                arm: Some(1),
                block: 0
            })
        );
    }
}
