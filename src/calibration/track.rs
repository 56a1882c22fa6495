//! The ship's motion as the models see it, from a coarse log: headings and speeds averaged the
//! way the paper's analysts did (a local straight-line fit of the heading over
//! [`HEADING_WINDOW`], a mean of the speed over [`SPEED_WINDOW`]), the log split into runs at
//! gaps, each run resampled on a uniform grid; and the log cut into straight legs and turns.
//!
//! SI: times [s], headings [rad], rates [rad/s], speeds [m/s], lengths [m].

use super::log::TrialLog;

/// Width of the window of the local straight-line fit of the ship heading [s] (at 2 s and 1 deg
/// resolution, 15 samples: the rate to about 0.01 deg/s).
pub const HEADING_WINDOW: f64 = 30.0;

/// Width of the window of the mean ship speed and cable payed out [s].
pub const SPEED_WINDOW: f64 = 60.0;

/// A time gap longer than this many median sample intervals, and longer than
/// [`MIN_GAP`], splits the log into runs simulated separately [-].
pub const GAP_INTERVALS: f64 = 5.0;

/// Shortest time gap that splits the log [s].
pub const MIN_GAP: f64 = 60.0;

/// Step of the grid the models run on [s].
pub const GRID_STEP: f64 = 1.0;

/// A ship turning slower than this is on a straight leg [rad/s] (0.05 deg/s).
pub const STRAIGHT_RATE: f64 = 0.05 * std::f64::consts::PI / 180.0;

/// A ship turning faster than this is in a turn [rad/s] (0.15 deg/s).
pub const TURNING_RATE: f64 = 0.15 * std::f64::consts::PI / 180.0;

/// Shortest straight leg [s].
pub const MIN_LEG: f64 = 120.0;

/// A turn through at least this much is a full turn [rad] (330 deg).
pub const FULL_TURN: f64 = 330.0 * std::f64::consts::PI / 180.0;

/// A stretch of the log without gaps, resampled.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// First and one-past-last log row.
    pub rows: (usize, usize),
    /// Grid times, uniform from the run's first row [s].
    pub times: Vec<f64>,
    /// Smoothed ship heading at the grid times, unwrapped [rad].
    pub heading: Vec<f64>,
    /// Smoothed ship yaw rate [rad/s].
    pub rate: Vec<f64>,
    /// Mean ship speed [m/s].
    pub speed: Vec<f64>,
    /// Mean cable payed out [m].
    pub cable_payed_out: Vec<f64>,
}

impl Run {
    /// Linear interpolation of a grid column at time `t` (clamped into the run) [-].
    pub fn at(&self, column: &[f64], t: f64) -> f64 {
        let n = self.times.len();
        if n == 1 {
            return column[0];
        }
        let step = self.times[1] - self.times[0];
        let x = ((t - self.times[0]) / step).clamp(0.0, (n - 1) as f64);
        let i = (x.floor() as usize).min(n - 2);
        let w = x - i as f64;
        column[i] * (1.0 - w) + column[i + 1] * w
    }
}

/// What part of the maneuver a stretch of the log is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SegmentKind {
    /// Straight leg.
    Leg,
    /// Turn through 330 deg or more.
    #[serde(rename = "full turn")]
    FullTurn,
    /// Shorter turn (a course change).
    Turn,
}

/// A straight leg or a turn.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// What it is.
    pub kind: SegmentKind,
    /// First and one-past-last log row.
    pub rows: (usize, usize),
    /// Mean ship heading (legs) [rad], or the heading change (turns, signed) [rad].
    pub heading: f64,
    /// Mean yaw rate [rad/s].
    pub rate: f64,
}

impl Segment {
    /// A short name: `leg 000 deg`, `full turn starboard 0.30 deg/s`.
    pub fn name(&self) -> String {
        match self.kind {
            SegmentKind::Leg => {
                format!(
                    "leg {:03.0} deg",
                    self.heading.to_degrees().rem_euclid(360.0)
                )
            }
            SegmentKind::FullTurn | SegmentKind::Turn => format!(
                "{} {} {:.0} deg at {:.2} deg/s",
                if self.kind == SegmentKind::FullTurn {
                    "full turn"
                } else {
                    "turn"
                },
                if self.rate > 0.0 { "starboard" } else { "port" },
                self.heading.abs().to_degrees(),
                self.rate.abs().to_degrees()
            ),
        }
    }
}

/// The log's ship motion, smoothed, split and resampled; and its legs and turns.
#[derive(Debug, Clone, PartialEq)]
pub struct ShipTrack {
    /// The runs, in time order.
    pub runs: Vec<Run>,
    /// Smoothed ship heading at each log row [rad].
    pub heading: Vec<f64>,
    /// Smoothed yaw rate at each log row [rad/s].
    pub rate: Vec<f64>,
    /// Mean speed at each log row [m/s].
    pub speed: Vec<f64>,
    /// Legs and turns, in time order.
    pub segments: Vec<Segment>,
    /// The run of each log row.
    pub run_of_row: Vec<usize>,
}

/// Median of the positive differences of `times` [s].
fn median_interval(times: &[f64]) -> f64 {
    let mut d: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    d.sort_by(f64::total_cmp);
    d[d.len() / 2]
}

/// Rows `lo..hi` whose times are within `half` of row `i`'s, with finite values in `column`.
fn window<'a>(
    times: &'a [f64],
    column: &'a [f64],
    (lo, hi): (usize, usize),
    i: usize,
    half: f64,
) -> impl Iterator<Item = (f64, f64)> + 'a {
    let t = times[i];
    let start = lo + times[lo..i].partition_point(|&s| s < t - half);
    let end = i + times[i..hi].partition_point(|&s| s <= t + half);
    (start..end)
        .filter(move |&j| column[j].is_finite())
        .map(move |j| (times[j] - t, column[j]))
}

/// Value and slope at row `i` of the local straight-line fit over `half` either side; falls
/// back to the nearest finite neighbours when the window holds fewer than three values.
fn local_line(
    times: &[f64],
    column: &[f64],
    rows: (usize, usize),
    i: usize,
    half: f64,
) -> (f64, f64) {
    let points: Vec<(f64, f64)> = window(times, column, rows, i, half).collect();
    if points.len() >= 3 {
        let n = points.len() as f64;
        let mt = points.iter().map(|p| p.0).sum::<f64>() / n;
        let my = points.iter().map(|p| p.1).sum::<f64>() / n;
        let sxx: f64 = points.iter().map(|p| (p.0 - mt).powi(2)).sum();
        let sxy: f64 = points.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
        if sxx > 0.0 {
            let slope = sxy / sxx;
            return (my - slope * mt, slope);
        }
    }
    // Nearest finite values before and after (inclusive of i).
    let before = (rows.0..=i).rev().find(|&j| column[j].is_finite());
    let after = (i..rows.1).find(|&j| column[j].is_finite());
    match (before, after) {
        (Some(a), Some(b)) if a != b => {
            let slope = (column[b] - column[a]) / (times[b] - times[a]);
            (column[a] + slope * (times[i] - times[a]), slope)
        }
        (Some(a), _) | (_, Some(a)) => {
            // One value, or i itself: the slope from the next pair the run has.
            let other = (a + 1..rows.1)
                .find(|&j| column[j].is_finite())
                .or_else(|| (rows.0..a).rev().find(|&j| column[j].is_finite()));
            let slope = other.map_or(0.0, |b| (column[b] - column[a]) / (times[b] - times[a]));
            (column[a] + slope * (times[i] - times[a]), slope)
        }
        (None, None) => (f64::NAN, 0.0),
    }
}

/// Mean over `half` either side of row `i`, or the nearest finite value.
fn local_mean(times: &[f64], column: &[f64], rows: (usize, usize), i: usize, half: f64) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for (_, v) in window(times, column, rows, i, half) {
        sum += v;
        n += 1;
    }
    if n > 0 {
        sum / n as f64
    } else {
        local_line(times, column, rows, i, half).0
    }
}

impl ShipTrack {
    /// The track of `log`.
    pub fn new(log: &TrialLog) -> ShipTrack {
        let n = log.len();
        let interval = median_interval(&log.time);
        let gap = (GAP_INTERVALS * interval).max(MIN_GAP);
        let mut bounds = Vec::new();
        let mut start = 0;
        for i in 1..n {
            if log.time[i] - log.time[i - 1] > gap {
                bounds.push((start, i));
                start = i;
            }
        }
        bounds.push((start, n));
        let mut heading = vec![f64::NAN; n];
        let mut rate = vec![0.0; n];
        let mut speed = vec![f64::NAN; n];
        let mut cable = vec![f64::NAN; n];
        let mut run_of_row = vec![0; n];
        let mut runs = Vec::new();
        for (r, &rows) in bounds.iter().enumerate() {
            for i in rows.0..rows.1 {
                let (h, slope) =
                    local_line(&log.time, &log.ship_heading, rows, i, 0.5 * HEADING_WINDOW);
                heading[i] = h;
                rate[i] = slope;
                speed[i] = local_mean(&log.time, &log.ship_speed, rows, i, 0.5 * SPEED_WINDOW);
                cable[i] = local_mean(&log.time, &log.cable_payed_out, rows, i, 0.5 * SPEED_WINDOW);
                run_of_row[i] = r;
            }
            let (t0, t1) = (log.time[rows.0], log.time[rows.1 - 1]);
            let steps = ((t1 - t0) / GRID_STEP).ceil().max(1.0) as usize;
            let times: Vec<f64> = (0..=steps).map(|k| t0 + k as f64 * GRID_STEP).collect();
            let resample = |column: &[f64]| -> Vec<f64> {
                let mut j = rows.0;
                times
                    .iter()
                    .map(|&t| {
                        while j + 1 < rows.1 && log.time[j + 1] < t {
                            j += 1;
                        }
                        if j + 1 >= rows.1 {
                            return column[rows.1 - 1];
                        }
                        let (ta, tb) = (log.time[j], log.time[j + 1]);
                        let w = ((t - ta) / (tb - ta)).clamp(0.0, 1.0);
                        column[j] * (1.0 - w) + column[j + 1] * w
                    })
                    .collect()
            };
            runs.push(Run {
                rows,
                heading: resample(&heading),
                rate: resample(&rate),
                speed: resample(&speed),
                cable_payed_out: resample(&cable),
                times,
            });
        }
        let segments = segments(&log.time, &heading, &rate, &bounds);
        ShipTrack {
            runs,
            heading,
            rate,
            speed,
            segments,
            run_of_row,
        }
    }
}

/// The legs and turns of each run, from the smoothed heading and rate at the log rows.
fn segments(times: &[f64], heading: &[f64], rate: &[f64], runs: &[(usize, usize)]) -> Vec<Segment> {
    let mut out = Vec::new();
    for &(lo, hi) in runs {
        let mut i = lo;
        while i < hi {
            let turning = rate[i].abs() > TURNING_RATE;
            let straight = rate[i].abs() < STRAIGHT_RATE;
            if !(turning || straight) {
                i += 1;
                continue;
            }
            let mut j = i;
            if straight {
                while j < hi && rate[j].abs() < STRAIGHT_RATE {
                    j += 1;
                }
                if times[j - 1] - times[i] >= MIN_LEG {
                    let mean = heading[i..j].iter().sum::<f64>() / (j - i) as f64;
                    out.push(Segment {
                        kind: SegmentKind::Leg,
                        rows: (i, j),
                        heading: mean,
                        rate: rate[i..j].iter().sum::<f64>() / (j - i) as f64,
                    });
                }
            } else {
                let sign = rate[i].signum();
                while j < hi && rate[j] * sign > STRAIGHT_RATE {
                    j += 1;
                }
                let change = heading[j - 1] - heading[i];
                let duration = times[j - 1] - times[i];
                if duration > 0.0 {
                    out.push(Segment {
                        kind: if change.abs() >= FULL_TURN {
                            SegmentKind::FullTurn
                        } else {
                            SegmentKind::Turn
                        },
                        rows: (i, j),
                        heading: change,
                        rate: change / duration,
                    });
                }
            }
            i = j.max(i + 1);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calibration::log::TrialLog;

    /// A log of a ship on 000 for 300 s, then turning to starboard at 0.5 deg/s for 800 s,
    /// headings rounded to whole degrees every 2 s, with a 200 s gap in the middle of the turn.
    fn log() -> TrialLog {
        let mut text = String::from(
            "time [s],ship.heading [deg],ship.speed [kn],cablePayedOut [ft],body.heading [deg]\n",
        );
        let mut t = 0.0;
        while t <= 1100.0 {
            let h: f64 = if t < 300.0 { 0.0 } else { 0.5 * (t - 300.0) };
            if !(600.0..800.0).contains(&t) {
                text += &format!("{t},{},15,520,{}\n", h.round().rem_euclid(360.0), 0);
            }
            t += 2.0;
        }
        TrialLog::parse(&text, "synthetic").unwrap()
    }

    #[test]
    fn averaging_recovers_the_rate_from_whole_degree_headings() {
        let log = log();
        let track = ShipTrack::new(&log);
        let mid_turn = log.time.iter().position(|&t| t == 500.0).unwrap();
        assert!(
            (track.rate[mid_turn].to_degrees() - 0.5).abs() < 0.02,
            "{}",
            track.rate[mid_turn].to_degrees()
        );
        assert!((track.heading[mid_turn].to_degrees() - 100.0).abs() < 0.3);
    }

    #[test]
    fn a_gap_splits_the_log_and_legs_and_turns_are_found() {
        let track = ShipTrack::new(&log());
        assert_eq!(track.runs.len(), 2);
        let kinds: Vec<SegmentKind> = track.segments.iter().map(|s| s.kind).collect();
        assert_eq!(kinds[0], SegmentKind::Leg, "{:?}", track.segments);
        assert!(
            kinds[1..].iter().all(|&k| k == SegmentKind::Turn),
            "{:?}",
            track.segments
        );
        assert_eq!(track.segments[0].name(), "leg 000 deg");
        // Uniform grid over the first run, the heading interpolated on it.
        let run = &track.runs[0];
        assert_eq!(run.times[1] - run.times[0], GRID_STEP);
        assert!((run.at(&run.heading, 500.0).to_degrees() - 100.0).abs() < 0.3);
    }
}
