//! The environment's error type: every refusal names the argument, the value and the
//! allowed range, so a caller (Rust, Python, CLI) can say what to fix.

/// Why an environment model refused its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvError {
    /// A numeric argument outside the model's domain of validity.
    #[error("`{argument}` = {value} is outside the allowed range {allowed}")]
    OutOfRange {
        /// Argument name as the caller spells it (e.g. `alt_m`, `utc`).
        argument: &'static str,
        /// Offending value (in the argument's unit).
        value: f64,
        /// Allowed range, human readable with its unit (e.g. `[-1000, 1e8] m`).
        allowed: String,
    },
    /// A NaN or infinite argument.
    #[error("`{argument}` is not finite ({value})")]
    NotFinite {
        /// Argument name.
        argument: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A position inside the Earth (below the model's lowest altitude).
    #[error("`{argument}` is below the surface: altitude {alt_m} m (allowed: ≥ {min_alt_m} m)")]
    BelowSurface {
        /// Argument name.
        argument: &'static str,
        /// Altitude found.
        alt_m: f64,
        /// Lowest altitude the model accepts.
        min_alt_m: f64,
    },
    /// An unknown option or force name.
    #[error("unknown {what} `{key}` (allowed: {allowed})")]
    UnknownKey {
        /// What kind of key (e.g. `force`, `constant`).
        what: &'static str,
        /// The key given.
        key: String,
        /// The allowed keys.
        allowed: String,
    },
    /// A date/time string that does not parse.
    #[error("`{argument}`: cannot parse `{text}` as a date/time ({reason})")]
    BadTime {
        /// Argument name.
        argument: &'static str,
        /// Text given.
        text: String,
        /// Parser's reason.
        reason: String,
    },
    /// Embedded data that failed to parse (a build defect, reported, never a panic).
    #[error("embedded data `{name}`: {reason}")]
    Data {
        /// Data set name.
        name: &'static str,
        /// What is wrong.
        reason: String,
    },
}

/// Checks that `value` is finite, naming the argument otherwise.
pub fn require_finite(argument: &'static str, value: f64) -> Result<f64, EnvError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(EnvError::NotFinite { argument, value })
    }
}

/// Checks `lo ≤ value ≤ hi` (and finiteness); `unit` goes into the message.
pub fn require_in_range(
    argument: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    unit: &str,
) -> Result<f64, EnvError> {
    require_finite(argument, value)?;
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(EnvError::OutOfRange {
            argument,
            value,
            allowed: format!("[{lo}, {hi}] {unit}"),
        })
    }
}

/// Checks `value > 0` (and finiteness); `unit` goes into the message.
pub fn require_positive(argument: &'static str, value: f64, unit: &str) -> Result<f64, EnvError> {
    require_finite(argument, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(EnvError::OutOfRange {
            argument,
            value,
            allowed: format!("(0, ∞) {unit}"),
        })
    }
}

/// Checks that the altitude `alt_m` is finite and not below `min_alt_m` (a model's floor).
pub fn require_not_below(
    argument: &'static str,
    alt_m: f64,
    min_alt_m: f64,
) -> Result<f64, EnvError> {
    require_finite(argument, alt_m)?;
    if alt_m < min_alt_m {
        return Err(EnvError::BelowSurface {
            argument,
            alt_m,
            min_alt_m,
        });
    }
    Ok(alt_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positive_and_floor_checks_refuse_with_the_right_error() {
        assert_eq!(require_positive("re_m", 6.4e6, "m").unwrap(), 6.4e6);
        let e = require_positive("re_m", 0.0, "m").unwrap_err();
        assert!(e.to_string().contains("(0, ∞) m"), "{e}");
        assert!(matches!(
            require_positive("re_m", f64::NAN, "m"),
            Err(EnvError::NotFinite { .. })
        ));
        assert_eq!(require_not_below("alt_m", 0.0, 0.0).unwrap(), 0.0);
        assert!(matches!(
            require_not_below("alt_m", -1.0, 0.0),
            Err(EnvError::BelowSurface {
                argument: "alt_m",
                ..
            })
        ));
        assert!(matches!(
            require_not_below("alt_m", f64::INFINITY, 0.0),
            Err(EnvError::NotFinite { .. })
        ));
    }

    #[test]
    fn range_check_names_argument_and_range() {
        let e = require_in_range("alt_m", -2000.0, -1000.0, 1e8, "m").unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("alt_m") && msg.contains("-2000") && msg.contains("[-1000, 100000000] m"),
            "{msg}"
        );
        assert!(matches!(
            require_finite("x", f64::NAN),
            Err(EnvError::NotFinite { .. })
        ));
        assert_eq!(require_in_range("x", 1.0, 0.0, 2.0, "m"), Ok(1.0));
    }
}
