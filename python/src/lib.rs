//! # gnc-py — the Python face of `gnc-core` and `sim` (`import gnc`)
//!
//! The native module `gnc._gnc`: every `gnc_core::attitude` function on numpy float64
//! arrays (shape-checked; misuse raises `ValueError` naming the argument and the expected
//! shape), the error filter, the digital attitude law, the flight executive and the 2-SPE
//! CMG cluster (geometry, explicit law, envelope, command, three-CMG law), the eight PWM
//! thrusters (layout, explicit and optimal allocation, PWM) and the magnetic unloading law
//! as classes, and the scenario runner with the GIL released. The pure-Python package
//! `gnc` wraps it (`python/gnc/`).
//!
//! Conventions as in `gnc-core`: quaternions scalar first `(λ0, λ1, λ2, λ3)`, Hamilton
//! product, `Λ` = body in inertial, `C(Λ)` maps inertial to body components, SI units with
//! the unit in each name.
use gnc_core::fsw::FswStatus;
use pyo3::prelude::*;

mod attitude;
mod classes;
mod cmg;
mod convert;
mod env;
mod magnetic;
mod simulate;
mod thrusters;

/// Native core of the ``gnc`` package: gnc-core attitude functions and laws on numpy
/// arrays, and the sim scenario runner. Use it through ``import gnc``.
#[pymodule]
fn _gnc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(attitude::quat_mul, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quat_conj, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quat_normalize, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quat_rate, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quat_propagate, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quat_exp_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::skew, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::dcm_from_quat, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quat_from_dcm, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::euler312_from_quat, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quat_from_euler312, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::mrp_from_quat, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::quat_from_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::mrp_shadow, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::mrp_switch, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::mrp_rate, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::attitude_error, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::orbital_frame, m)?)?;

    m.add_class::<classes::PyErrorFilter>()?;
    m.add_class::<classes::PyAttitudeLaw>()?;
    m.add_class::<classes::PyFsw>()?;
    m.add_class::<cmg::PyCmg2Spe>()?;
    m.add_class::<cmg::PyGimbalRateCommand>()?;
    m.add_class::<cmg::PyDegradedCmgLaw>()?;
    m.add_class::<thrusters::PyThrusterLayout>()?;
    m.add_class::<thrusters::PyExplicitAllocator>()?;
    m.add_class::<thrusters::PyPwm>()?;
    m.add_function(wrap_pyfunction!(thrusters::allocate_explicit, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters::allocate_optimal, m)?)?;
    m.add_class::<magnetic::PyMagneticUnloading>()?;
    m.add_class::<magnetic::PyUnloadingPlan>()?;
    m.add("STATUS_ATTITUDE_INVALID", FswStatus::ATTITUDE_INVALID)?;
    m.add("STATUS_NAVIGATION_INVALID", FswStatus::NAVIGATION_INVALID)?;
    m.add("STATUS_LAW_INVALID", FswStatus::LAW_INVALID)?;
    m.add("STATUS_ACTUATOR_LIMITED", FswStatus::ACTUATOR_LIMITED)?;
    m.add("STATUS_SAFE_COMMAND", FswStatus::SAFE_COMMAND)?;

    env::register(m)?;

    m.add_function(wrap_pyfunction!(simulate::run, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::run_file, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::default_scenario_json, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::load_scenario_file, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::validate_scenario_json, m)?)?;
    m.add("DEFAULT_SCENARIO_TOML", simulate::default_scenario_toml())?;
    m.add("ARCSEC_PER_RAD", sim::scenario::runner::ARCSEC_PER_RAD)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
