//! Construction-time parameter errors (one error type for the crate).
use core::fmt;

/// A parameter rejected at construction: which one, the value given, what is allowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamError {
    /// Name of the parameter, as in the params struct (e.g. `"tau1_s[2]"`).
    pub field: &'static str,
    /// The offending value (NaN when the problem is not a single number).
    pub value: f64,
    /// Human-readable allowed range, e.g. `"finite and > 0"`.
    pub allowed: &'static str,
}

impl ParamError {
    pub(crate) const fn new(field: &'static str, value: f64, allowed: &'static str) -> Self {
        Self {
            field,
            value,
            allowed,
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter `{}` = {} is out of range (allowed: {})",
            self.field, self.value, self.allowed
        )
    }
}

#[cfg(feature = "std")]
impl std::error::Error for ParamError {}

/// `Ok(x)` when `x` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, x: f64) -> Result<f64, ParamError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(ParamError::new(field, x, "finite and > 0"))
    }
}

/// `Ok(x)` when `x` is finite and `>= 0`.
pub(crate) fn non_negative(field: &'static str, x: f64) -> Result<f64, ParamError> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(ParamError::new(field, x, "finite and >= 0"))
    }
}
