//! Conversions between Python array-likes and the fixed-size `gnc-core` types.
//!
//! Every input goes through `numpy.asarray(x, dtype=float64)` (lists, tuples and arrays of
//! any numeric dtype are accepted), then its shape is checked. A wrong shape, a value that
//! numpy cannot turn into float64, or (where the function requires it) a non-finite entry
//! raises `ValueError` naming the argument and the expected shape.
use gnc_core::{Mat3, Quat, Vec3};
use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArrayLikeDyn, PyUntypedArray};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Whether non-finite entries are refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Finite {
    /// NaN or ±inf → `ValueError`.
    Required,
    /// Passed through (the flight software screens its own inputs).
    Allowed,
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => {
            let parts: Vec<String> = shape.iter().map(usize::to_string).collect();
            format!("({})", parts.join(", "))
        }
    }
}

/// The entries of `obj` (row-major) after checking that its shape is `expected`.
fn read(
    obj: &Bound<'_, PyAny>,
    name: &str,
    expected: &[usize],
    finite: Finite,
) -> PyResult<Vec<f64>> {
    let want = shape_text(expected);
    let arr = obj
        .extract::<PyArrayLikeDyn<'_, f64, AllowTypeChange>>()
        .map_err(|e| {
            PyValueError::new_err(format!(
                "argument `{name}`: expected a float64 array of shape {want}; \
                 cannot convert the value ({e})"
            ))
        })?;
    let view = arr.as_array();
    if view.shape() != expected {
        return Err(PyValueError::new_err(format!(
            "argument `{name}`: expected a float64 array of shape {want}, got shape {}",
            shape_text(view.shape())
        )));
    }
    let values: Vec<f64> = view.iter().copied().collect();
    if finite == Finite::Required && !values.iter().all(|x| x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "argument `{name}`: expected a finite float64 array of shape {want}, \
             got non-finite entries {values:?}"
        )));
    }
    Ok(values)
}

/// A 3-vector from an array-like of shape `(3,)`.
pub fn vec3(obj: &Bound<'_, PyAny>, name: &str, finite: Finite) -> PyResult<Vec3> {
    let v = read(obj, name, &[3], finite)?;
    Ok(Vec3::from_iterator(v))
}

/// A 3-vector from either a scalar (broadcast to all axes) or an array-like of shape `(3,)`.
pub fn vec3_or_scalar(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec3> {
    let scalar = if obj.cast::<PyUntypedArray>().is_err() {
        obj.extract::<f64>().ok()
    } else {
        None
    };
    if let Some(x) = scalar {
        if !x.is_finite() {
            return Err(PyValueError::new_err(format!(
                "argument `{name}`: expected a finite float or a float64 array of shape (3,), got {x}"
            )));
        }
        return Ok(Vec3::repeat(x));
    }
    vec3(obj, name, Finite::Required)
}

/// A quaternion (scalar first, `(λ0, λ1, λ2, λ3)`) from an array-like of shape `(4,)`.
pub fn quat(obj: &Bound<'_, PyAny>, name: &str, finite: Finite) -> PyResult<Quat> {
    let v = read(obj, name, &[4], finite)?;
    match v.as_slice() {
        [w, x, y, z] => Ok(Quat::new(*w, *x, *y, *z)),
        _ => Err(PyValueError::new_err(format!(
            "argument `{name}`: expected shape (4,)"
        ))),
    }
}

/// Four gimbal angles or rates (CMG `p = 1..4` as `[0..4]`) from an array-like of shape `(4,)`.
pub fn gimbals(obj: &Bound<'_, PyAny>, name: &str, finite: Finite) -> PyResult<[f64; 4]> {
    let v = read(obj, name, &[4], finite)?;
    match v.as_slice() {
        [a, b, c, d] => Ok([*a, *b, *c, *d]),
        _ => Err(PyValueError::new_err(format!(
            "argument `{name}`: expected shape (4,)"
        ))),
    }
}

/// Eight 3-vectors (one per thruster, `p = 1..8` as rows `0..8`) from an array-like of
/// shape `(8, 3)`, finite.
pub fn rows8x3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<[Vec3; 8]> {
    let v = read(obj, name, &[8, 3], Finite::Required)?;
    let mut out = [Vec3::zeros(); 8];
    for (slot, row) in out.iter_mut().zip(v.chunks_exact(3)) {
        *slot = Vec3::from_column_slice(row);
    }
    Ok(out)
}

/// Eight values (one per thruster) from an array-like of shape `(8,)`.
pub fn vec8(obj: &Bound<'_, PyAny>, name: &str, finite: Finite) -> PyResult<[f64; 8]> {
    let v = read(obj, name, &[8], finite)?;
    let mut out = [0.0; 8];
    out.copy_from_slice(&v);
    Ok(out)
}

/// An optional mask of eight booleans (`None` → all `false`): a sequence or numpy array of
/// 8 `bool` / `numpy.bool_` values.
pub fn mask8(obj: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<[bool; 8]> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok([false; 8]);
    };
    let bad = |why: String| {
        PyValueError::new_err(format!(
            "argument `{name}`: expected None or 8 booleans (one per thruster, True = failed \
             off); {why}"
        ))
    };
    let items: Vec<Bound<'_, PyAny>> = obj
        .try_iter()
        .map_err(|_| bad(format!("got a non-sequence of type {}", type_name(obj))))?
        .collect::<PyResult<_>>()?;
    if items.len() != 8 {
        return Err(bad(format!("got {} entries", items.len())));
    }
    let mut out = [false; 8];
    for (k, (slot, item)) in out.iter_mut().zip(items.iter()).enumerate() {
        *slot = item.extract::<bool>().map_err(|_| {
            bad(format!(
                "entry {k} is {} of type {}",
                item.repr().map(|r| r.to_string()).unwrap_or_default(),
                type_name(item)
            ))
        })?;
    }
    Ok(out)
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".to_string())
}

/// A 3×3 matrix from an array-like of shape `(3, 3)` (rows).
pub fn mat3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Mat3> {
    let v = read(obj, name, &[3, 3], Finite::Required)?;
    Ok(Mat3::from_row_iterator(v))
}

/// `ndarray(3)` of a 3-vector.
pub fn vec3_out<'py>(py: Python<'py>, v: &Vec3) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &[v.x, v.y, v.z])
}

/// `ndarray(4)` of a quaternion, scalar first.
pub fn quat_out<'py>(py: Python<'py>, q: &Quat) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &[q.w, q.i, q.j, q.k])
}

/// `ndarray(4)` of four gimbal angles or rates.
pub fn gimbals_out<'py>(py: Python<'py>, g: &[f64; 4]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, g)
}

/// `ndarray(3, 3)` of a matrix (row-major, `out[i, j] = m[(i, j)]`).
pub fn mat3_out<'py>(py: Python<'py>, m: &Mat3) -> Bound<'py, PyArray2<f64>> {
    let rows: Vec<f64> = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| m[(i, j)])
        .collect();
    rows_out(py, rows, 3)
}

/// `ndarray(8, 3)` of eight 3-vectors (rows).
pub fn rows8x3_out<'py>(py: Python<'py>, v: &[Vec3; 8]) -> Bound<'py, PyArray2<f64>> {
    rows_out(py, v.iter().flat_map(|r| [r.x, r.y, r.z]).collect(), 3)
}

/// `ndarray(n, width)` from row-major values (`values.len()` must be a multiple of `width`).
pub fn rows_out<'py>(py: Python<'py>, values: Vec<f64>, width: usize) -> Bound<'py, PyArray2<f64>> {
    let n = values.len() / width.max(1);
    match Array2::from_shape_vec((n, width), values) {
        Ok(a) => a.into_pyarray(py),
        // Unreachable for the callers' shapes; an empty array is the safe fallback.
        Err(_) => Array2::<f64>::zeros((0, width)).into_pyarray(py),
    }
}
