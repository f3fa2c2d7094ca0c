//! The inverse discrete Fourier transform behind the road synthesis,
//! `x[n] = Σ_k X[k]·e^{+2πi·kn/N}` (unnormalised, as rustfft's inverse), for N a power of two.
//!
//! Written here rather than taken from rustfft for one reason: the FMU's traces must be the
//! same to the last bit on every platform it ships for, and rustfft computes its twiddle
//! factors with the platform C library's sine and cosine, which differ in the last bit
//! between glibc and MinGW's runtime. Here the twiddles come from the `libm` crate, and the
//! arithmetic (an iterative radix-2 decimation in time) is plain IEEE 754 double precision,
//! the same everywhere. A test checks it against rustfft.

use num_complex::Complex64;

/// Transforms `values` in place; their number must be a power of two.
pub fn inverse_in_place(values: &mut [Complex64]) {
    let count = values.len();
    assert!(
        count.is_power_of_two(),
        "the transform needs a power of two"
    );
    if count < 2 {
        return;
    }
    // Bit-reversed order.
    let bits = count.trailing_zeros();
    for index in 0..count {
        let reversed = index.reverse_bits() >> (usize::BITS - bits);
        if index < reversed {
            values.swap(index, reversed);
        }
    }
    // e^{+2πi·k/N} for k < N/2.
    let twiddles: Vec<Complex64> = (0..count / 2)
        .map(|k| {
            let (sine, cosine) = libm::sincos(2.0 * std::f64::consts::PI * k as f64 / count as f64);
            Complex64::new(cosine, sine)
        })
        .collect();
    let mut length = 2;
    while length <= count {
        let half = length / 2;
        let stride = count / length;
        for start in (0..count).step_by(length) {
            for offset in 0..half {
                let twiddle = twiddles[offset * stride];
                let lower = values[start + offset];
                let upper = values[start + offset + half] * twiddle;
                values[start + offset] = lower + upper;
                values[start + offset + half] = lower - upper;
            }
        }
        length *= 2;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_rustfft() {
        let count = 1 << 12;
        let input: Vec<Complex64> = (0..count)
            .map(|k| {
                let k = k as f64;
                Complex64::new((0.37 * k).sin() / (1.0 + k), (1.3 * k).cos() * 0.01)
            })
            .collect();
        let mut ours = input.clone();
        inverse_in_place(&mut ours);
        let mut reference = input;
        rustfft::FftPlanner::new()
            .plan_fft_inverse(count)
            .process(&mut reference);
        let scale = reference
            .iter()
            .map(|value| value.norm())
            .fold(0.0, f64::max);
        for (a, b) in ours.iter().zip(&reference) {
            assert!((a - b).norm() < 1e-13 * scale, "{a} against {b}");
        }
    }
}
