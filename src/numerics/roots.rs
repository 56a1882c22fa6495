//! Scalar root finding: bracket search and Brent's method. Model-agnostic: the function is a
//! closure that may fail with the model's own error.

/// Why a root could not be found.
#[derive(Debug, Clone, PartialEq)]
pub enum RootError<E> {
    /// The function itself failed.
    Function(E),
    /// No sign change was found; `best` is the argument with the smallest |f| seen.
    NoBracket {
        best: f64,
        residual: f64,
        evaluations: usize,
    },
    /// Brent's method ran out of iterations.
    NoConvergence {
        x: f64,
        residual: f64,
        evaluations: usize,
    },
}

/// A root with the count of function evaluations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The argument.
    pub x: f64,
    /// The function there.
    pub residual: f64,
    /// Function evaluations used (bracketing included).
    pub evaluations: usize,
    /// The last secant slope seen (or the caller's guess): a slope guess for a nearby problem.
    pub slope: f64,
}

/// Most halvings of one step whose trial the function fails at.
const MAX_RETREATS: usize = 8;

/// Finds a root of `f` near `x0` and brackets it before Brent's method polishes it.
///
/// The first trial is the Newton step with `slope_guess` (an estimate of f'); later trials are
/// secant steps, and once two trials straddle the root Brent's method takes over; a trial that
/// makes |f| grow turns the search round, and a step (Brent's too) to where `f` fails is halved
/// back toward the last point (at most [`MAX_RETREATS`] times). All trials stay inside
/// `[lower, upper]`. Brent's method then finds the root to `tolerance` in x. A secant step
/// shorter than the tolerance ends the search at once (a warm start near the root).
pub fn find_root<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    x0: f64,
    slope_guess: f64,
    lower: f64,
    upper: f64,
    tolerance: f64,
    max_evaluations: usize,
) -> Result<Root, RootError<E>> {
    let mut evaluations = 0;
    let mut eval = |x: f64, n: &mut usize| -> Result<f64, RootError<E>> {
        *n += 1;
        f(x).map_err(RootError::Function)
    };
    let (mut a, mut fa) = (x0, eval(x0, &mut evaluations)?);
    if fa == 0.0 {
        return Ok(Root {
            x: a,
            residual: 0.0,
            evaluations,
            slope: slope_guess,
        });
    }
    let (mut best, mut best_residual) = (a, fa.abs());
    let first_step = -fa / slope_guess;
    if first_step.abs() <= 0.5 * tolerance {
        return Ok(Root {
            x: a,
            residual: fa,
            evaluations,
            slope: slope_guess,
        });
    }
    let mut b = (a + first_step).clamp(lower, upper);
    loop {
        if evaluations >= max_evaluations || b == a {
            return Err(RootError::NoBracket {
                best,
                residual: best_residual,
                evaluations,
            });
        }
        let fb;
        (b, fb) = step_back_where_it_fails(&mut |x| eval(x, &mut evaluations), a, b)?;
        if fb.abs() < best_residual {
            best = b;
            best_residual = fb.abs();
        }
        let slope = if b != a {
            (fb - fa) / (b - a)
        } else {
            slope_guess
        };
        if fb == 0.0 {
            return Ok(Root {
                x: b,
                residual: 0.0,
                evaluations,
                slope,
            });
        }
        if fa.signum() != fb.signum() {
            return match brent(
                &mut |x| eval(x, &mut evaluations),
                a,
                fa,
                b,
                fb,
                tolerance,
                max_evaluations,
            ) {
                Ok((x, residual, slope)) => Ok(Root {
                    x,
                    residual,
                    evaluations,
                    slope,
                }),
                Err(RootError::NoConvergence { x, residual, .. }) => {
                    Err(RootError::NoConvergence {
                        x,
                        residual,
                        evaluations,
                    })
                }
                Err(other) => Err(other),
            };
        }
        let next = if fb.abs() < fa.abs() {
            let secant = -fb / slope;
            if secant.abs() <= 0.5 * tolerance {
                // The secant iteration has converged without needing a bracket.
                return Ok(Root {
                    x: b,
                    residual: fb,
                    evaluations,
                    slope,
                });
            }
            // Progress: a secant step (superlinear near the root; an overshoot closes a bracket).
            a = b;
            fa = fb;
            b + secant
        } else {
            // Going the wrong way (or stalled): look beyond the anchor on the other side.
            a - 2.0 * (b - a)
        };
        b = next.clamp(lower, upper);
    }
}

/// `f` at `to`; where it fails (the model has no answer there) the step from `from`, which
/// evaluated, was too far: halved back toward `from`, at most [`MAX_RETREATS`] times. The point
/// taken and `f` there.
fn step_back_where_it_fails<E>(
    f: &mut impl FnMut(f64) -> Result<f64, RootError<E>>,
    from: f64,
    to: f64,
) -> Result<(f64, f64), RootError<E>> {
    let mut x = to;
    let mut retreats = 0;
    loop {
        match f(x) {
            Ok(value) => return Ok((x, value)),
            Err(error) if retreats == MAX_RETREATS => return Err(error),
            Err(_) => {
                retreats += 1;
                x = from + 0.5 * (x - from);
            }
        }
    }
}

/// Brent's method on a bracket `[a, b]` with `f(a) f(b) < 0`; returns the root, f there and the
/// secant slope of the last two points.
fn brent<E>(
    f: &mut impl FnMut(f64) -> Result<f64, RootError<E>>,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
    tolerance: f64,
    max_evaluations: usize,
) -> Result<(f64, f64, f64), RootError<E>> {
    if fa.abs() < fb.abs() {
        std::mem::swap(&mut a, &mut b);
        std::mem::swap(&mut fa, &mut fb);
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..max_evaluations {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * tolerance;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok((b, fb, (fb - fc) / (b - c)));
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
                if d.abs() <= 0.5 * tolerance {
                    // The interpolation step is below the tolerance: b is the root to within it.
                    return Ok((b, fb, (fb - fa) / (b - a)));
                }
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        let step = if d.abs() > tol { d } else { tol.copysign(m) };
        (b, fb) = step_back_where_it_fails(f, a, a + step)?;
        // A step shortened where `f` failed still lies inside the bracket.
        d = b - a;
    }
    Err(RootError::NoConvergence {
        x: b,
        residual: fb,
        evaluations: max_evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cube_root_of_two_from_a_distant_guess() {
        let root = find_root(
            |x: f64| Ok::<_, ()>(x * x * x - 2.0),
            5.0,
            1.0,
            -10.0,
            10.0,
            1e-12,
            100,
        )
        .unwrap();
        assert!((root.x - 2f64.cbrt()).abs() < 1e-11);
    }

    #[test]
    fn turns_round_when_the_first_step_goes_the_wrong_way() {
        let root = find_root(
            |x: f64| Ok::<_, ()>(x - 1.0),
            3.0,
            -0.5,
            -10.0,
            10.0,
            1e-12,
            100,
        )
        .unwrap();
        assert!((root.x - 1.0).abs() < 1e-11);
    }

    #[test]
    fn a_trial_where_the_function_fails_is_halved_back_until_it_evaluates() {
        // f fails below 0.5 (the model has no answer there); the first Newton step from 3
        // with a slope guess ten times too steep lands at -7.
        let f = |x: f64| {
            if x < 0.5 {
                Err("no answer")
            } else {
                Ok(x - 1.0)
            }
        };
        let root = find_root(f, 3.0, 0.2, -10.0, 10.0, 1e-12, 100).unwrap();
        assert!((root.x - 1.0).abs() < 1e-11);
        // Where every trial but the start fails, the function's error comes back.
        let never = |x: f64| if x == 3.0 { Ok(2.0) } else { Err("no answer") };
        let error = find_root(never, 3.0, 1.0, -10.0, 10.0, 1e-12, 100).unwrap_err();
        assert_eq!(error, RootError::Function("no answer"));
    }

    #[test]
    fn reports_no_bracket_with_the_best_point() {
        let err = find_root(
            |x: f64| Ok::<_, ()>(x * x + 1.0),
            3.0,
            1.0,
            -10.0,
            10.0,
            1e-12,
            60,
        )
        .unwrap_err();
        match err {
            RootError::NoBracket { best, residual, .. } => {
                assert!(residual >= 1.0 && (best * best + 1.0 - residual).abs() < 1e-12);
            }
            other => panic!("unexpected {other:?}"),
        }
    }
}
