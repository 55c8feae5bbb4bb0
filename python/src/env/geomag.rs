//! (being written)
use pyo3::prelude::*;

/// Adds this area's functions to the native module.
pub fn register(_m: &Bound<'_, PyModule>) -> PyResult<()> {
    Ok(())
}
