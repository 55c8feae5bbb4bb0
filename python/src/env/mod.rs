//! `gnc.env` — the environment models of `sim::env` on numpy arrays. Each area registers
//! its functions (named `env_*` in the native module; `python/gnc/env.py` gives them their
//! public names).
use pyo3::prelude::*;

mod atmosphere;
mod ephemeris;
mod frames;
mod geomag;
mod gravity;
mod orbit;
mod surface;

/// Adds every `env_*` function to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    frames::register(m)?;
    gravity::register(m)?;
    ephemeris::register(m)?;
    atmosphere::register(m)?;
    surface::register(m)?;
    geomag::register(m)?;
    orbit::register(m)?;
    Ok(())
}
