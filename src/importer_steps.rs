//! For the tests of time arithmetic: the steps importers hand over.

/// `count` communication steps of 0.2 s, `(time, step)` [s], as three kinds of importer hand
/// them over: exact; as differences of times summed in floating point (`t += 0.2`, as fmpy and
/// most loops keep time); as differences of whole nanoseconds turned into seconds (libcosim's
/// clock, `n / 1e9`).
pub fn importer_steps(count: usize) -> [Vec<(f64, f64)>; 3] {
    let exact = (0..count).map(|k| (k as f64 * 0.2, 0.2)).collect();
    let mut t = 0.0;
    let summed = (0..count)
        .map(|_| {
            let (start, end) = (t, t + 0.2);
            t = end;
            (start, end - start)
        })
        .collect();
    let seconds = |k: usize| (k as u64 * 200_000_000) as f64 / 1e9;
    let nanoseconds = (0..count)
        .map(|k| (seconds(k), seconds(k + 1) - seconds(k)))
        .collect();
    [exact, summed, nanoseconds]
}
