//! Range checks on scalar inputs, shared by every layer: each returns the value when it
//! is in range and otherwise an [`InvalidValue`] naming it, so an error message always
//! says which input was wrong, what it was and what was expected.

/// An input outside its allowed range.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("invalid {name} = {value:?}: {expected}")]
pub struct InvalidValue {
    /// The input's name (a parameter, flag or key).
    pub name: &'static str,
    /// The value that was given.
    pub value: f64,
    /// What was expected.
    pub expected: &'static str,
}

fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<f64, InvalidValue> {
    if ok {
        Ok(value)
    } else {
        Err(InvalidValue {
            name,
            value,
            expected,
        })
    }
}

/// `value` if it is finite and `> 0`.
pub fn positive(name: &'static str, value: f64) -> Result<f64, InvalidValue> {
    check(
        name,
        value,
        value.is_finite() && value > 0.0,
        "a finite number > 0",
    )
}

/// `value` if it is finite and `≥ 0`.
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, InvalidValue> {
    check(
        name,
        value,
        value.is_finite() && value >= 0.0,
        "a finite number >= 0",
    )
}

/// `value` if it is finite.
pub fn finite(name: &'static str, value: f64) -> Result<f64, InvalidValue> {
    check(name, value, value.is_finite(), "a finite number")
}

/// The range checks as serde field deserializers (`#[serde(deserialize_with = ...)]`):
/// the number is checked as it is read, so a file format that knows where the value is
/// (TOML) reports the error at its line. The error names no key; the caller's format
/// adds it.
#[cfg(feature = "serde")]
pub mod de {
    use serde::{de::Error, Deserialize, Deserializer};

    fn read<'de, D: Deserializer<'de>>(
        d: D,
        check: fn(&'static str, f64) -> Result<f64, super::InvalidValue>,
    ) -> Result<f64, D::Error> {
        let v = f64::deserialize(d)?;
        check("value", v)
            .map_err(|e| D::Error::custom(format!("expected {}, got {v:?}", e.expected)))
    }

    /// A finite number `> 0`.
    pub fn positive<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        read(d, super::positive)
    }

    /// A finite number `≥ 0`.
    pub fn non_negative<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        read(d, super::non_negative)
    }

    /// A finite number.
    pub fn finite<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        read(d, super::finite)
    }

    /// An optional finite number `> 0`.
    pub fn positive_option<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
        Ok(Some(positive(d)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_messages() {
        assert_eq!(positive("refresh", 0.5), Ok(0.5));
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(positive("refresh", bad).is_err());
        }
        assert_eq!(non_negative("margin", 0.0), Ok(0.0));
        assert!(non_negative("margin", -1e-300).is_err());
        assert!(non_negative("margin", f64::INFINITY).is_err());
        assert_eq!(finite("x", -3.0), Ok(-3.0));
        assert!(finite("x", f64::NEG_INFINITY).is_err());
        let e = positive("refresh", -2.0).unwrap_err();
        assert_eq!(e.to_string(), "invalid refresh = -2.0: a finite number > 0");
        // Huge values print in exponent form, so a one-line error stays one short line.
        assert_eq!(
            positive("radius", -1e200).unwrap_err().to_string(),
            "invalid radius = -1e200: a finite number > 0"
        );
    }
}
