//! The scenario runner of `sim` from Python: run a scenario (JSON text or a TOML file) with
//! the GIL released, get the summary and the logged series as numpy arrays.
use crate::convert::rows_out;
use numpy::PyArray1;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sim::SimError;
use sim::scenario::{
    DEFAULT_SCENARIO_NAME, DEFAULT_SCENARIO_TOML, RunOptions, RunOutput, Scenario, load_file,
    parse_json, parse_toml,
};
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Scenario and parameter errors are the caller's input: `ValueError`; anything else
/// (I/O, logging, divergence) is a run failure: `RuntimeError`.
fn sim_err(e: SimError) -> PyErr {
    match e {
        SimError::Scenario(_) | SimError::Param(_) => PyValueError::new_err(e.to_string()),
        _ => PyRuntimeError::new_err(e.to_string()),
    }
}

fn seed_arg(seed: Option<&Bound<'_, PyAny>>) -> PyResult<Option<u64>> {
    match seed {
        Some(s) if !s.is_none() => s.extract::<u64>().map(Some).map_err(|_| {
            PyValueError::new_err(format!(
                "argument `seed`: expected None or an integer in 0..=18446744073709551615, got {}",
                s.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        }),
        _ => Ok(None),
    }
}

/// Runs `scenario` on a worker thread with the GIL released. The calling thread wakes
/// every 50 ms to let Python handle signals: Ctrl-C stops the run cleanly (the MCAP log is
/// closed) and raises `KeyboardInterrupt`.
fn run_detached(
    py: Python<'_>,
    scenario: &Scenario,
    seed: Option<u64>,
    out_dir: Option<PathBuf>,
) -> PyResult<RunOutput> {
    let stop = Arc::new(AtomicBool::new(false));
    std::thread::scope(|scope| {
        let stop_flag = Arc::clone(&stop);
        let handle = scope.spawn(move || {
            sim::scenario::run(
                scenario,
                RunOptions {
                    out_dir,
                    seed,
                    stop: Some(stop_flag),
                    record_series: true,
                    ..RunOptions::default()
                },
            )
        });
        let mut interrupt = None;
        loop {
            let finished = py.detach(|| {
                let start = Instant::now();
                while !handle.is_finished() && start.elapsed() < Duration::from_millis(50) {
                    std::thread::sleep(Duration::from_millis(1));
                }
                handle.is_finished()
            });
            if finished {
                break;
            }
            if let Err(e) = py.check_signals() {
                stop.store(true, Ordering::Relaxed);
                interrupt = Some(e);
                break;
            }
        }
        let joined = py.detach(move || handle.join());
        if let Some(e) = interrupt {
            return Err(e);
        }
        match joined {
            Ok(result) => result.map_err(sim_err),
            Err(_) => Err(PyRuntimeError::new_err(
                "the simulation thread panicked (a bug in sim: please report it)",
            )),
        }
    })
}

fn flatten<const N: usize>(rows: &[[f64; N]]) -> Vec<f64> {
    rows.iter().flat_map(|r| r.iter().copied()).collect()
}

/// `(summary_json, series)` of a finished run.
fn outputs<'py>(py: Python<'py>, out: &RunOutput) -> PyResult<(String, Bound<'py, PyDict>)> {
    let summary = serde_json::to_string(&out.summary)
        .map_err(|e| PyRuntimeError::new_err(format!("serialising the summary: {e}")))?;
    let s = &out.series;
    let d = PyDict::new(py);
    d.set_item("t_s", PyArray1::from_slice(py, &s.t_s))?;
    d.set_item(
        "att_err_euler312_arcsec",
        rows_out(py, flatten(&s.att_err_euler312_arcsec), 3),
    )?;
    d.set_item(
        "att_err_angle_arcsec",
        PyArray1::from_slice(py, &s.att_err_angle_arcsec),
    )?;
    d.set_item(
        "omega_body_rad_s",
        rows_out(py, flatten(&s.omega_body_rad_s), 3),
    )?;
    d.set_item("q_body_eci", rows_out(py, flatten(&s.q_body_eci), 4))?;
    d.set_item("h_body_nms", rows_out(py, flatten(&s.h_body_nms), 3))?;
    d.set_item(
        "torque_cmd_body_nm",
        rows_out(py, flatten(&s.torque_cmd_body_nm), 3),
    )?;
    d.set_item("eps_f_rad", rows_out(py, flatten(&s.eps_f_rad), 3))?;
    d.set_item("status", PyArray1::from_slice(py, &s.status))?;
    // CMG series: present only when the scenario flies the CMG cluster.
    if !s.beta_rad.is_empty() {
        d.set_item("beta_rad", rows_out(py, flatten(&s.beta_rad), 4))?;
    }
    if !s.gimbal_rate_cmd_rad_s.is_empty() {
        d.set_item(
            "gimbal_rate_cmd_rad_s",
            rows_out(py, flatten(&s.gimbal_rate_cmd_rad_s), 4),
        )?;
    }
    if !s.f_rho.is_empty() {
        d.set_item("f_rho", PyArray1::from_slice(py, &s.f_rho))?;
    }
    Ok((summary, d))
}

/// Runs a scenario given as a JSON document.
///
/// Parameters
/// ----------
/// scenario_json : str
///     The scenario (the TOML schema of ``scenarios/*.toml`` as JSON; unknown fields are
///     errors).
/// source_name : str, optional
///     Label used in error messages (default ``"<dict>"``).
/// seed : int, optional
///     Overrides ``simulation.seed`` (0..2**64−1).
/// out_dir : str or os.PathLike, optional
///     Writes ``run.mcap`` and ``summary.json`` there (created if needed).
///
/// Returns
/// -------
/// tuple
///     ``(summary_json, series)``: the summary as JSON text (NaN/inf as ``null``) and a
///     dict of numpy arrays, one row per logging instant: ``t_s`` (n,),
///     ``att_err_euler312_arcsec`` (n, 3), ``att_err_angle_arcsec`` (n,),
///     ``omega_body_rad_s`` (n, 3), ``q_body_eci`` (n, 4), ``h_body_nms`` (n, 3),
///     ``torque_cmd_body_nm`` (n, 3), ``eps_f_rad`` (n, 3), ``status`` (n,) uint16; with
///     the CMG cluster (``actuator.kind = "cmg2spe"``) also ``beta_rad`` (n, 4) the gimbal
///     angles, ``gimbal_rate_cmd_rad_s`` (n, 4) the held commands and ``f_rho`` (n,) the
///     distribution function at the last solve (absent otherwise).
///
/// Raises
/// ------
/// ValueError
///     The scenario does not parse or is out of range (the message names the source,
///     position, field and allowed range), or a flight-software parameter is refused.
/// RuntimeError
///     The run failed (I/O, logging, numerical divergence).
/// KeyboardInterrupt
///     Ctrl-C during the run (stopped cleanly; the MCAP log is closed).
#[pyfunction]
#[pyo3(signature = (scenario_json, source_name="<dict>", seed=None, out_dir=None))]
pub fn run<'py>(
    py: Python<'py>,
    scenario_json: &str,
    source_name: &str,
    seed: Option<&Bound<'py, PyAny>>,
    out_dir: Option<PathBuf>,
) -> PyResult<(String, Bound<'py, PyDict>)> {
    let seed = seed_arg(seed)?;
    let scenario =
        parse_json(scenario_json, source_name).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let out = run_detached(py, &scenario, seed, out_dir)?;
    outputs(py, &out)
}

/// Runs a TOML scenario file.
///
/// Parameters
/// ----------
/// path : str or os.PathLike
///     The scenario file.
/// seed : int, optional
///     Overrides ``simulation.seed``.
/// out_dir : str or os.PathLike, optional
///     Writes ``run.mcap`` and ``summary.json`` there.
///
/// Returns
/// -------
/// tuple
///     ``(summary_json, series)`` as for :func:`run`.
///
/// Raises
/// ------
/// ValueError
///     Unreadable, malformed or out-of-range scenario (the message names file, line,
///     column, field and allowed range).
/// RuntimeError
///     The run failed.
#[pyfunction]
#[pyo3(signature = (path, seed=None, out_dir=None))]
pub fn run_file<'py>(
    py: Python<'py>,
    path: PathBuf,
    seed: Option<&Bound<'py, PyAny>>,
    out_dir: Option<PathBuf>,
) -> PyResult<(String, Bound<'py, PyDict>)> {
    let seed = seed_arg(seed)?;
    let scenario = load_file(&path).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let out = run_detached(py, &scenario, seed, out_dir)?;
    outputs(py, &out)
}

fn to_json(s: &Scenario) -> PyResult<String> {
    serde_json::to_string(s)
        .map_err(|e| PyRuntimeError::new_err(format!("serialising the scenario: {e}")))
}

/// The built-in default scenario (``scenarios/eo_attitude_hold.toml``) as JSON text.
///
/// Returns
/// -------
/// str
///     Every field spelled out (defaults filled in); ``json.loads`` gives a dict that
///     :func:`run` accepts back.
#[pyfunction]
pub fn default_scenario_json() -> PyResult<String> {
    let s = parse_toml(DEFAULT_SCENARIO_TOML, DEFAULT_SCENARIO_NAME)
        .map_err(|e| PyRuntimeError::new_err(format!("the built-in scenario: {e}")))?;
    to_json(&s)
}

/// Reads and validates a TOML scenario file, returning it as JSON with defaults filled in.
///
/// Parameters
/// ----------
/// path : str or os.PathLike
///
/// Returns
/// -------
/// str
///
/// Raises
/// ------
/// ValueError
///     As for :func:`run_file`.
#[pyfunction]
pub fn load_scenario_file(path: PathBuf) -> PyResult<String> {
    let s = load_file(&path).map_err(|e| PyValueError::new_err(e.to_string()))?;
    to_json(&s)
}

/// Validates a JSON scenario, returning it with defaults filled in.
///
/// Parameters
/// ----------
/// scenario_json : str
/// source_name : str, optional
///     Label used in error messages (default ``"<dict>"``).
///
/// Returns
/// -------
/// str
///
/// Raises
/// ------
/// ValueError
///     As for :func:`run`.
#[pyfunction]
#[pyo3(signature = (scenario_json, source_name="<dict>"))]
pub fn validate_scenario_json(scenario_json: &str, source_name: &str) -> PyResult<String> {
    let s =
        parse_json(scenario_json, source_name).map_err(|e| PyValueError::new_err(e.to_string()))?;
    to_json(&s)
}

/// The built-in default scenario's TOML text.
pub fn default_scenario_toml() -> &'static str {
    DEFAULT_SCENARIO_TOML
}
