//! The pieces of a serialized FMU state, written and read the same way by the layer's
//! framing and by the models' own bytes: reals as 8 little-endian bytes, an optional real
//! as a flag byte and a value.

/// The real stored at `offset` of `bytes`, which must hold its 8 bytes.
pub fn real_at(bytes: &[u8], offset: usize) -> f64 {
    f64::from_le_bytes(bytes[offset..offset + 8].try_into().expect("8 bytes"))
}

/// Appends an optional real: a flag byte, 1 when there is a value, then the value (0 when
/// there is none).
pub fn push_optional_real(bytes: &mut Vec<u8>, value: Option<f64>) {
    bytes.push(u8::from(value.is_some()));
    bytes.extend_from_slice(&value.unwrap_or(0.0).to_le_bytes());
}

/// Why the 9 bytes of an optional real are not any [`push_optional_real`] writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OptionalRealError {
    /// The flag is neither 0 nor 1.
    Flag(u8),
    /// The flag says "none", but the value is not 0.
    ValueWithoutFlag(f64),
}

/// The optional real at `offset` of `bytes`, which must hold its 9 bytes.
pub fn optional_real_at(bytes: &[u8], offset: usize) -> Result<Option<f64>, OptionalRealError> {
    let value = real_at(bytes, offset + 1);
    match bytes[offset] {
        1 => Ok(Some(value)),
        0 if value.to_bits() == 0 => Ok(None),
        0 => Err(OptionalRealError::ValueWithoutFlag(value)),
        flag => Err(OptionalRealError::Flag(flag)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn optional_reals_round_trip_and_malformed_ones_are_told_apart() {
        for value in [None, Some(0.0), Some(-2.5), Some(f64::MAX)] {
            let mut bytes = vec![7];
            push_optional_real(&mut bytes, value);
            assert_eq!(optional_real_at(&bytes, 1), Ok(value));
        }
        let mut bytes = Vec::new();
        push_optional_real(&mut bytes, Some(3.0));
        bytes[0] = 0;
        assert_eq!(
            optional_real_at(&bytes, 0),
            Err(OptionalRealError::ValueWithoutFlag(3.0))
        );
        bytes[0] = 2;
        assert_eq!(optional_real_at(&bytes, 0), Err(OptionalRealError::Flag(2)));
    }
}
