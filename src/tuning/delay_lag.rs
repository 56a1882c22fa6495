//! The delay-and-lag turn-rate filter: an alternative to the paper's two-stage filter that
//! `towsim tune-filter` tunes beside it (docs/physics.md Sec. 8.3).

/// Constants of the delay-and-lag turn-rate filter, multiples of the transit time
/// `scope / speed` [s] (dimensionless). An alternative to the paper's two-stage filter: the
/// body answers a change of the ship's turn rate roughly when the tow point's track reaches it,
/// so the raw rate is delayed by a fraction of the transit time, then smoothed by one linear
/// low-pass.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DelayLagConstants {
    /// Transport delay `delay * scope / speed` [s].
    pub delay: f64,
    /// Low-pass after the delay: `tau = lag * scope / speed` [s].
    pub lag: f64,
}

/// State of the delay-and-lag filter: the raw rates of the recent sample intervals (only those
/// the delay can still reach, so the buffer is bounded by delay / sample interval) and the
/// low-pass output at the latest sample time.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DelayLagFilter {
    /// `(start, end, rate)`: `rate` [rad/s] held from `start` to `end` [s], oldest first.
    history: std::collections::VecDeque<(f64, f64, f64)>,
    /// The rate before the oldest interval [rad/s].
    before: f64,
    /// Time of the state [s].
    time: f64,
    /// Low-pass output at `time` [rad/s].
    output: f64,
}

impl DelayLagFilter {
    /// A filter settled at `rate` [rad/s] at time `time` [s].
    pub fn settled(time: f64, rate: f64) -> DelayLagFilter {
        DelayLagFilter {
            history: Default::default(),
            before: rate,
            time,
            output: rate,
        }
    }

    /// The raw rate at time `t` [s], held beyond the latest interval [rad/s].
    fn raw_at(&self, t: f64) -> f64 {
        let mut rate = self.before;
        for &(start, end, r) in &self.history {
            if t <= start {
                return rate;
            }
            rate = r;
            if t <= end {
                return r;
            }
        }
        rate
    }

    /// The output at `until` [s] (>= the state's time) without changing the state: the lag
    /// integrated exactly over the pieces of the delayed, piecewise-constant raw rate.
    /// `delay` and `tau` [s].
    pub fn output_at(&self, until: f64, delay: f64, tau: f64) -> f64 {
        let mut y = self.output;
        let mut t = self.time;
        while t < until {
            // The delayed input is constant up to the next interval end shifted by the delay.
            let next = self
                .history
                .iter()
                .flat_map(|&(start, end, _)| [start + delay, end + delay])
                .find(|&s| s > t)
                .map_or(until, |s| s.min(until));
            let x = self.raw_at(0.5 * (t + next) - delay);
            y = if tau > 0.0 {
                x + (y - x) * (-(next - t) / tau).exp()
            } else {
                x
            };
            t = next;
        }
        y
    }

    /// Records `rate` [rad/s] held over the interval from the state's time to `end` [s] and
    /// advances the state to `end`; drops intervals the delay can no longer reach.
    pub fn push(&mut self, end: f64, rate: f64, delay: f64, tau: f64) {
        if end <= self.time {
            return;
        }
        self.history.push_back((self.time, end, rate));
        self.output = self.output_at(end, delay, tau);
        self.time = end;
        while let Some(&(_, oldest_end, r)) = self.history.front() {
            if oldest_end < self.time - delay && self.history.len() > 1 {
                self.before = r;
                self.history.pop_front();
            } else {
                break;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEG: f64 = std::f64::consts::PI / 180.0;

    #[test]
    fn delay_lag_filter_delays_a_step_then_lags_it_with_a_bounded_history() {
        // A rate step at t = 1 s, sampled every 0.2 s, delayed by 2 s and lagged by 1 s: zero
        // until 3 s, then 1 - exp(-(t - 3) / 1).
        let (delay, tau) = (2.0, 1.0);
        let mut filter = DelayLagFilter::settled(0.0, 0.0);
        for k in 1..=100 {
            let end = k as f64 * 0.2;
            let rate = if end > 1.0 + 1e-9 { DEG } else { 0.0 };
            filter.push(end, rate, delay, tau);
            for t in [end, end + 0.1] {
                let expected = if t <= 3.0 {
                    0.0
                } else {
                    DEG * (1.0 - (-(t - 3.0) / tau).exp())
                };
                let got = filter.output_at(t, delay, tau);
                assert!(
                    (got - expected).abs() < 1e-12 * DEG,
                    "{t}: {got} {expected}"
                );
            }
            // Only the intervals the delay can reach are kept.
            assert!(filter.history.len() <= 12, "{}", filter.history.len());
        }
    }
}
