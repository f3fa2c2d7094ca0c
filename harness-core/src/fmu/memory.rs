//! The memory guard of a run held in memory (a trace, or the samples to rate): a run whose
//! samples would not fit is refused before it starts, for one FMU and for a system alike.

/// The most bytes a run may hold in memory, unless the machine reports less memory
/// available (then half of that).
const MEMORY_LIMIT: u64 = 8 << 30;

/// Below this many bytes the machine's available memory is not consulted.
const SMALL_RUN_BYTES: u64 = 1 << 26;

const GIBIBYTE: f64 = (1u64 << 30) as f64;

/// The memory a run may hold: [`MEMORY_LIMIT`], or half the memory the operating system
/// reports available if that is less (read by the `sysinfo` crate on every platform it
/// supports; the fixed limit where it reports nothing).
pub fn memory_limit() -> u64 {
    let available = sysinfo::System::new().map_or(0, |mut system| {
        system.refresh_memory();
        system.available_memory()
    });
    match available {
        0 => MEMORY_LIMIT,
        available => (available / 2).min(MEMORY_LIMIT),
    }
}

/// Whether `samples` samples of `variables` values (and their time) fit in the memory a
/// run may hold, or why not.
pub fn fits_in_memory(samples: u64, variables: usize) -> Result<(), String> {
    let bytes = samples
        .saturating_mul(variables as u64 + 1)
        .saturating_mul(8);
    if bytes <= SMALL_RUN_BYTES {
        return Ok(());
    }
    let limit = memory_limit();
    if bytes <= limit {
        return Ok(());
    }
    Err(format!(
        "{samples} samples of {variables} variables need {:.1} GiB in memory, more than the \
         {:.1} GiB allowed here: use a longer step or a shorter run, or stream the samples to \
         a file (simulate --out without rating)",
        bytes as f64 / GIBIBYTE,
        limit as f64 / GIBIBYTE
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_beyond_the_memory_limit_is_refused_and_a_small_one_is_not() {
        assert_eq!(fits_in_memory(1000, 3), Ok(()));
        // 1e9 samples of 9 variables: 80 GB, above the 8 GiB cap on every machine.
        let reason = fits_in_memory(1_000_000_000, 9).unwrap_err();
        assert!(
            reason.starts_with("1000000000 samples of 9 variables need 74.5 GiB"),
            "{reason}"
        );
        let limit = memory_limit();
        assert!(limit > 0 && limit <= MEMORY_LIMIT, "{limit}");
    }
}
