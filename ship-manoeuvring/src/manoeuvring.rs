//! The 3-DOF surge-sway-yaw manoeuvring model, in ship axes at the centre of gravity (x
//! forward, y to starboard, z down; heading clockwise from north; positive rudder turns the
//! ship to starboard):
//!
//! ```text
//! (m - X_udot) du/dt = T - R(u) + m v r + X_ext
//! (m - Y_vdot) dv/dt - Y_rdot dr/dt = Y_v v + (Y_r - m u) r + Y_delta (delta + delta_0) + Y_ext
//! -N_vdot dv/dt + (I_z - N_rdot) dr/dt = N_v v + N_r r + N_delta (delta + delta_0) + N_ext
//! ```
//!
//! Sway and yaw are the linear model with the derivatives of Clarke et al. (1983) from the
//! main dimensions ([`crate::hull`]), dimensional with the speed through the water `U`
//! (`Y_v = rho/2 L^2 U Y'_v`, ...). The rudder's force acts at the stern, half a length aft
//! of the centre of gravity (`N'_delta = -Y'_delta / 2`), proportional to `U^2`. Surge: the
//! thrust `T` of the propulsion demand (the resistance at the demanded speed: the ship makes
//! that speed straight ahead with no external force), the resistance `R(u) = rho/2 S C_T u|u|`,
//! and the centripetal coupling `m v r` by which a ship loses speed in a turn. The external
//! force (the tow's) enters at its point of attack: its moment about the centre of gravity is
//! `N_ext = x F_y - y F_x`. The rudder follows its command at the steering gear's rate.

use crate::hull::{Derivatives, Hull, SEAWATER_DENSITY};
use fmi_layer::snapshot::{Reader, SnapshotError, Writer, finite};

/// The model's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    pub hull: Hull,
    /// Total resistance coefficient `C_T` on the wetted surface [-].
    pub resistance_coefficient: f64,
    /// Non-dimensional rudder force derivative `Y'_delta` [-] (per rad; negative: a positive
    /// rudder pushes the stern to port).
    pub rudder_force_derivative: f64,
    /// The rudder angle the hull behaves as if it had at zero rudder, `delta_0` [rad] (see
    /// [`Parameters::knox`]).
    pub rudder_bias: f64,
    /// Largest rudder angle either side [rad].
    pub rudder_limit: f64,
    /// Largest rudder rate [rad/s].
    pub rudder_rate: f64,
    /// Radius of gyration in yaw [m].
    pub yaw_radius_of_gyration: f64,
}

impl Parameters {
    /// The Knox-class frigate: its hull ([`crate::hull::KNOX`], where each main dimension
    /// comes from) and these coefficients:
    ///
    /// - `C_T = 0.0030`: the ITTC 1957 friction line `C_F = 0.075 / (log10 Re - 2)^2` gives
    ///   0.00157 at 15 kn (`Re = U L / nu = 8.2e8`, `nu = 1.19e-6 m^2/s`); a form factor of
    ///   about 1.1, the residuary resistance of a slender hull at a Froude number of 0.22 and
    ///   the usual correlation allowance of 0.0004 bring it to about 0.003 (the test
    ///   `an_aft_force_settles_the_speed_where_resistance_plus_force_equals_thrust` checks the
    ///   effective power it gives at 15 kn is a frigate's, 1 to 3 MW);
    /// - the rudder's force derivative `Y'_delta` and bias `delta_0`: calibrated (the rudder's
    ///   area and inflow are not published) so that 15 deg of rudder at about 12.8 kn with the
    ///   default towed system coupled through the packaged FMUs (fast mode, 520 ft payed out)
    ///   gives the turn rates of the paper's Table 8 (USS Brown, file 21: -15 deg, 12.825 kn,
    ///   -0.81 deg/s; file 23: +15 deg, 12.798 kn, +1.022 deg/s) whichever drift angle the tow
    ///   takes: the tow's force turns with the drift angle it assumes, so the ship turns 1.5 %
    ///   faster when the tow takes its calibrated formula (`driftAngleSource = formula`) than
    ///   when it takes the ship's own sway (`swayVelocity`), and the rudder is calibrated to the
    ///   mean of the two (within 0.9 % of the trials' rates with either, checked to 1 % by
    ///   `tests/fmu-tests/tests/towed_ship.rs`; docs/physics.md Sec. 15). `Y'_delta = -0.000934`
    ///   is a third in magnitude of the Mariner's 0.00278 (Chislett and Strom-Tejsen 1965, planar-motion tests), as a
    ///   frigate's single rudder is small for its length. The bias `delta_0 = +1.76 deg`
    ///   carries the port/starboard difference: Brown turned 26 % faster to starboard than to
    ///   port at the same rudder, as a single-screw ship does whose propeller (its transverse
    ///   force and the asymmetric flow it gives the rudder) turns it to one side at zero
    ///   rudder; the model's hull and propeller behave as if the rudder stood at
    ///   `delta + delta_0`, so the ship steers straight with a standing rudder of `-delta_0`;
    /// - the rudder's limit, 35 deg either side, and its rate, 65 deg in 28 s: SOLAS II-1/29
    ///   (35 deg one side to 30 deg the other in 28 s);
    /// - the yaw radius of gyration, a quarter of the length: the usual estimate for a ship's
    ///   yaw inertia (no published value for the class).
    pub fn knox() -> Parameters {
        Parameters {
            hull: crate::hull::KNOX,
            resistance_coefficient: 0.0030,
            rudder_force_derivative: RUDDER_FORCE_DERIVATIVE,
            rudder_bias: RUDDER_BIAS_DEG.to_radians(),
            rudder_limit: 35f64.to_radians(),
            rudder_rate: (65.0 / 28.0f64).to_radians(),
            yaw_radius_of_gyration: 0.25 * crate::hull::KNOX.length,
        }
    }

    /// Mass [kg].
    pub fn mass(&self) -> f64 {
        SEAWATER_DENSITY * self.hull.volume()
    }

    /// Resistance at surge speed `u` [m/s], positive aft for `u > 0` [N].
    pub fn resistance(&self, u: f64) -> f64 {
        0.5 * SEAWATER_DENSITY
            * self.hull.wetted_surface()
            * self.resistance_coefficient
            * u
            * u.abs()
    }

    /// The thrust of the propulsion demand `speed` [m/s]: what holds that speed straight ahead
    /// with no external force [N].
    pub fn thrust(&self, speed: f64) -> f64 {
        self.resistance(speed)
    }

    /// The steady surge speed straight ahead at the demand `speed` with the external surge
    /// force `x_ext` [N] (positive forward): `R(u) = T + X_ext` [m/s].
    pub fn steady_speed(&self, speed: f64, x_ext: f64) -> f64 {
        let net = self.thrust(speed) + x_ext;
        net.signum() * (net.abs() / self.resistance(1.0)).sqrt()
    }
}

/// `Y'_delta` of [`Parameters::knox`] (calibrated, see there).
pub const RUDDER_FORCE_DERIVATIVE: f64 = -0.000_934;
/// `delta_0` of [`Parameters::knox`] [deg] (calibrated, see there).
pub const RUDDER_BIAS_DEG: f64 = 1.76;

/// What the ship is given over a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// Rudder command [rad], within the rudder limit.
    pub rudder_command: f64,
    /// Propulsion demand: the speed the thrust holds straight ahead [m/s].
    pub speed_demand: f64,
    /// External force in ship axes (surge, sway, heave) [N].
    pub force: [f64; 3],
    /// Its point of attack relative to the centre of gravity in ship axes [m].
    pub point: [f64; 3],
}

/// The ship's motion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// Surge velocity [m/s].
    pub u: f64,
    /// Sway velocity at the centre of gravity, positive to starboard [m/s].
    pub v: f64,
    /// Yaw rate, positive to starboard [rad/s].
    pub r: f64,
    /// Heading, clockwise from north, continuous (not wrapped) [rad].
    pub heading: f64,
    /// Position of the centre of gravity north and east of the start [m].
    pub north: f64,
    pub east: f64,
    /// Rudder angle [rad].
    pub rudder: f64,
}

impl State {
    /// Writes the motion: u, v, r, heading, north, east, rudder (f64 each, by their bits).
    pub fn write_snapshot(&self, w: &mut Writer) {
        w.f64s(&[
            self.u,
            self.v,
            self.r,
            self.heading,
            self.north,
            self.east,
            self.rudder,
        ]);
    }

    /// Reads what [`State::write_snapshot`] wrote; every value must be finite.
    pub fn read_snapshot(r: &mut Reader<'_>) -> Result<State, SnapshotError> {
        let values = r.f64s("the motion")?;
        let n = values.len();
        let motion: [f64; 7] = values.try_into().map_err(|_| {
            SnapshotError::Invalid(format!("the state's motion has {n} values, this FMU's 7"))
        })?;
        for x in motion {
            finite("the motion", x)?;
        }
        let [u, v, r, heading, north, east, rudder] = motion;
        Ok(State {
            u,
            v,
            r,
            heading,
            north,
            east,
            rudder,
        })
    }

    /// Straight ahead at `speed` [m/s] on `heading` [rad].
    pub fn straight(speed: f64, heading: f64) -> State {
        State {
            u: speed,
            heading,
            ..State::default()
        }
    }

    /// Speed through the water [m/s].
    pub fn speed(&self) -> f64 {
        self.u.hypot(self.v)
    }
}

/// The model of one ship: its parameters and the dimensional coefficients they give.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ship {
    pub parameters: Parameters,
    derivatives: Derivatives,
    /// Mass [kg] and yaw inertia [kg m^2].
    mass: f64,
    inertia: f64,
}

/// Longest internal integration step [s].
const MAX_STEP: f64 = 0.05;

/// Longest step [s] one [`Ship::step`] is asked to take: a million internal steps (about a
/// quarter of a second's computing), so that no step size can make it loop without end.
pub const LONGEST_STEP: f64 = 1e6 * MAX_STEP;

impl Ship {
    pub fn new(parameters: Parameters) -> Ship {
        let mass = parameters.mass();
        Ship {
            parameters,
            derivatives: parameters.hull.derivatives(),
            mass,
            inertia: mass * parameters.yaw_radius_of_gyration.powi(2),
        }
    }

    /// The model of `parameters` with the linear derivatives `derivatives` in place of those
    /// its hull's dimensions give (a study of the derivatives' effect).
    pub fn with_derivatives(parameters: Parameters, derivatives: Derivatives) -> Ship {
        Ship {
            derivatives,
            ..Ship::new(parameters)
        }
    }

    /// The linear derivatives the model uses.
    pub fn derivatives(&self) -> &Derivatives {
        &self.derivatives
    }

    /// The time derivative of `s` under `inputs`: (du, dv, dr) [m/s^2, rad/s^2] and the
    /// rates of heading, north, east and rudder.
    fn rates(&self, s: &State, inputs: &Inputs) -> State {
        let p = &self.parameters;
        let d = &self.derivatives;
        let (rho, l, m) = (SEAWATER_DENSITY, p.hull.length, self.mass);
        let speed = s.speed();
        let q1 = 0.5 * rho * l * l;
        let q2 = q1 * l;
        let q3 = q2 * l;
        let [fx, fy, _] = inputs.force;
        let [px, py, _] = inputs.point;
        let n_ext = px * fy - py * fx;
        let delta = s.rudder + p.rudder_bias;
        let y_delta = q1 * speed * speed * p.rudder_force_derivative;
        let n_delta = -0.5 * l * y_delta;
        let y =
            q1 * speed * d.y_v * s.v + (q2 * speed * d.y_r - m * s.u) * s.r + y_delta * delta + fy;
        let n = q2 * speed * d.n_v * s.v + q3 * speed * d.n_r * s.r + n_delta * delta + n_ext;
        // The mass matrix of sway and yaw, and its inverse applied to (Y, N).
        let (a, b) = (m - q2 * d.y_vdot, -q3 * d.y_rdot);
        let (c, e) = (-q3 * d.n_vdot, self.inertia - q3 * l * d.n_rdot);
        let det = a * e - b * c;
        let dv = (e * y - b * n) / det;
        let dr = (a * n - c * y) / det;
        // X_udot = -0.05 m, the usual added mass in surge.
        let du =
            (p.thrust(inputs.speed_demand) - p.resistance(s.u) + m * s.v * s.r + fx) / (1.05 * m);
        let (sin, cos) = s.heading.sin_cos();
        let command = inputs.rudder_command.clamp(-p.rudder_limit, p.rudder_limit);
        // The steering gear turns at its rate toward the command (a first-order lag of 1 s
        // near it, so that the rate is continuous).
        let rudder_rate = (command - s.rudder).clamp(-p.rudder_rate, p.rudder_rate);
        State {
            u: du,
            v: dv,
            r: dr,
            heading: s.r,
            north: s.u * cos - s.v * sin,
            east: s.u * sin + s.v * cos,
            rudder: rudder_rate,
        }
    }

    /// `s` advanced by `h` [s] under `inputs` (held over the step): classical Runge-Kutta in
    /// equal steps of at most [`MAX_STEP`]; `h` at most [`LONGEST_STEP`] (the caller's to
    /// check).
    pub fn step(&self, s: &State, inputs: &Inputs, h: f64) -> State {
        let n = (h / MAX_STEP).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        let mut s = *s;
        for _ in 0..n {
            let k1 = self.rates(&s, inputs);
            let k2 = self.rates(&add(&s, &k1, dt / 2.0), inputs);
            let k3 = self.rates(&add(&s, &k2, dt / 2.0), inputs);
            let k4 = self.rates(&add(&s, &k3, dt), inputs);
            let sum = add(&add(&add(&k1, &k2, 2.0), &k3, 2.0), &k4, 1.0);
            s = add(&s, &sum, dt / 6.0);
        }
        s
    }

    /// The steady turn at surge speed `u` [m/s] with the rudder at `rudder` [rad] and the
    /// external sway force `y_ext` [N] and yaw moment `n_ext` [N m]: (sway velocity [m/s], yaw
    /// rate [rad/s]) where the sway and yaw equations balance (the linear model's steady
    /// state, its speed through the water `U = sqrt(u^2 + v^2)` found by fixed-point
    /// iteration from `U = u`).
    pub fn steady_turn(&self, u: f64, rudder: f64, y_ext: f64, n_ext: f64) -> (f64, f64) {
        let p = &self.parameters;
        let d = &self.derivatives;
        let l = p.hull.length;
        let q1 = 0.5 * SEAWATER_DENSITY * l * l;
        let (q2, q3) = (q1 * l, q1 * l * l);
        let delta = rudder + p.rudder_bias;
        let mut turn = (0.0, 0.0);
        for _ in 0..20 {
            let speed = u.hypot(turn.0);
            let y_delta = q1 * speed * speed * p.rudder_force_derivative;
            let n_delta = -0.5 * l * y_delta;
            // [Y_v, Y_r - m u; N_v, N_r] (v, r) = -(Y_delta delta + Y_ext, N_delta delta + N_ext)
            let (a, b) = (q1 * speed * d.y_v, q2 * speed * d.y_r - self.mass * u);
            let (c, e) = (q2 * speed * d.n_v, q3 * speed * d.n_r);
            let (f, g) = (-(y_delta * delta + y_ext), -(n_delta * delta + n_ext));
            let det = a * e - b * c;
            turn = ((e * f - b * g) / det, (a * g - c * f) / det);
        }
        turn
    }
}

/// `s + k h`, component by component.
fn add(s: &State, k: &State, h: f64) -> State {
    State {
        u: s.u + k.u * h,
        v: s.v + k.v * h,
        r: s.r + k.r * h,
        heading: s.heading + k.heading * h,
        north: s.north + k.north * h,
        east: s.east + k.east * h,
        rudder: s.rudder + k.rudder * h,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const KNOT: f64 = 1852.0 / 3600.0;

    fn knox() -> Ship {
        Ship::new(Parameters::knox())
    }

    /// `s` after `duration` [s] under `inputs`, in 0.2 s steps.
    fn run(ship: &Ship, mut s: State, inputs: &Inputs, duration: f64) -> State {
        for _ in 0..(duration / 0.2).round() as usize {
            s = ship.step(&s, inputs, 0.2);
        }
        s
    }

    #[test]
    fn straight_ahead_at_the_demanded_speed_is_a_steady_state() {
        let ship = Ship::new(Parameters {
            rudder_bias: 0.0,
            ..Parameters::knox()
        });
        let s = State::straight(15.0 * KNOT, 0.3);
        let inputs = Inputs {
            speed_demand: 15.0 * KNOT,
            ..Inputs::default()
        };
        let after = run(&ship, s, &inputs, 60.0);
        assert!((after.u - s.u).abs() < 1e-12 && after.r == 0.0 && after.v == 0.0);
        // 60 s on 0.3 rad: the track's direction is the heading.
        assert!((after.east.atan2(after.north) - 0.3).abs() < 1e-12);
        assert!((after.north.hypot(after.east) - 60.0 * s.u).abs() < 1e-9);
    }

    #[test]
    fn an_aft_force_settles_the_speed_where_resistance_plus_force_equals_thrust() {
        // R(u) = T - F: with R quadratic, u = U sqrt(1 - F / R(U)).
        let ship = knox();
        let p = ship.parameters;
        let demand = 15.0 * KNOT;
        let force = -28e3;
        // Straight ahead: the rudder held at the standing rudder that cancels the bias.
        let inputs = Inputs {
            rudder_command: -p.rudder_bias,
            speed_demand: demand,
            force: [force, 0.0, 0.0],
            point: [-63.0, 0.0, 0.0],
        };
        let start = State {
            rudder: -p.rudder_bias,
            ..State::straight(demand, 0.0)
        };
        let after = run(&ship, start, &inputs, 1800.0);
        let expected = demand * (1.0 + force / p.resistance(demand)).sqrt();
        assert!(
            (after.u - expected).abs() < 1e-4,
            "{} {}",
            after.u,
            expected
        );
        assert!((p.steady_speed(demand, force) - expected).abs() < 1e-12);
        // The resistance at 15 kn is of the order of a frigate's: 1.7 MW effective power.
        let power = p.resistance(demand) * demand;
        assert!((1.0e6..3.0e6).contains(&power), "{power}");
    }

    #[test]
    fn rudder_turns_the_ship_to_its_side_and_settles_on_the_steady_turn() {
        let ship = Ship::new(Parameters {
            rudder_bias: 0.0,
            ..Parameters::knox()
        });
        let speed = 12.8 * KNOT;
        let hold = |rudder: f64| {
            let inputs = Inputs {
                rudder_command: rudder,
                speed_demand: speed,
                ..Inputs::default()
            };
            run(&ship, State::straight(speed, 0.0), &inputs, 1200.0)
        };
        let starboard = hold(15f64.to_radians());
        let port = hold(-15f64.to_radians());
        assert!(starboard.r > 0.0 && port.r < 0.0);
        assert!(
            (starboard.r + port.r).abs() < 1e-12,
            "symmetric without bias"
        );
        // The turn settles where the sway and yaw equations balance at the speed it settles
        // at (a ship loses speed in a turn).
        assert!(starboard.u < speed);
        let (v, r) = ship.steady_turn(starboard.u, 15f64.to_radians(), 0.0, 0.0);
        assert!(
            (starboard.r - r).abs() < 1e-6 * r.abs(),
            "{} {r}",
            starboard.r
        );
        assert!((starboard.v - v).abs() < 1e-6, "{} {v}", starboard.v);
        // In a starboard turn the centre of gravity drifts to port (outward).
        assert!(v < 0.0);
    }

    #[test]
    fn a_side_force_at_the_stern_makes_the_moment_its_lever_gives() {
        // A starboard force at the stern turns the bow to port: N = x F_y with x < 0.
        let ship = knox();
        let speed = 12.8 * KNOT;
        let (_, free) = ship.steady_turn(speed, 15f64.to_radians(), 0.0, 0.0);
        let (fy, x) = (5e3, -63.0);
        let (_, towed) = ship.steady_turn(speed, 15f64.to_radians(), fy, x * fy);
        assert!(towed < free, "{towed} {free}");
        let inputs = Inputs {
            rudder_command: 0.0,
            speed_demand: speed,
            force: [0.0, fy, 0.0],
            point: [x, 0.0, 0.0],
        };
        let s = ship.step(&State::straight(speed, 0.0), &inputs, 0.2);
        let with_bias_only = ship.step(
            &State::straight(speed, 0.0),
            &Inputs {
                force: [0.0; 3],
                ..inputs
            },
            0.2,
        );
        assert!(s.r < with_bias_only.r);
    }

    #[test]
    fn the_rudder_moves_at_the_steering_gears_rate_and_stops_at_its_limit() {
        let ship = knox();
        let p = ship.parameters;
        let inputs = Inputs {
            rudder_command: 1.0,
            speed_demand: 15.0 * KNOT,
            ..Inputs::default()
        };
        let s = ship.step(&State::straight(15.0 * KNOT, 0.0), &inputs, 2.0);
        assert!((s.rudder - 2.0 * p.rudder_rate).abs() < 1e-12);
        let s = ship.step(&s, &inputs, 60.0);
        assert!((s.rudder - p.rudder_limit).abs() < 1e-3, "{}", s.rudder);
    }
}
