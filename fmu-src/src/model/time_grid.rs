//! The fixed time grid t_n = t0 + n·Δt: step counts as real numbers, the tolerance within
//! which two instants are the same, and whether Δt is resolved at an instant.

/// A step count as a real number: `count as f64` below 2^63 (the only counts a run
/// reaches, as Δt must stay above the rounding of its instants), by the signed conversion,
/// one instruction where the unsigned one takes several; 2^63 above.
#[inline]
pub(crate) fn count_as_real(count: u64) -> f64 {
    count.min(i64::MAX as u64) as i64 as f64
}

/// The tolerance within which two instants near `time` are the same, for a grid from
/// `start_time` with step `solver_step`: 1e-9·Δt plus 8 ULPs of the larger instant.
pub(crate) fn time_tolerance(solver_step: f64, start_time: f64, time: f64) -> f64 {
    1e-9 * solver_step + 8.0 * f64::EPSILON * time.abs().max(start_time.abs())
}

/// Whether Δt is well above the rounding of instants near `time` (the tolerance is under a
/// quarter step), so that consecutive grid points differ and a step count follows from an
/// instant. With Δt = 2 ms this holds for |t| below about 2.8e11 s.
pub(crate) fn resolves_step(solver_step: f64, start_time: f64, time: f64) -> bool {
    time_tolerance(solver_step, start_time, time) < 0.25 * solver_step
}

/// A step count for a message: exact below 2^53, otherwise in exponent form.
pub(crate) fn step_count_text(steps: f64) -> String {
    if steps < 9_007_199_254_740_992.0 {
        format!("{steps:.0}")
    } else {
        format!("{steps:e}")
    }
}
