"""gnc — spacecraft GNC flight software (gnc-core) and simulator (sim) from Python.

The native module :mod:`gnc._gnc` (Rust, pyo3) provides the flight laws on numpy float64
arrays (attitude kinematics, the digital attitude law, the 2-SPE CMG cluster of SPEC §2:
:class:`Cmg2Spe`, :class:`GimbalRateCommand`, :class:`DegradedCmgLaw`; the eight PWM
thrusters of SPEC §3: :class:`ThrusterLayout`, :class:`ExplicitAllocator`,
:func:`allocate_explicit`, :func:`allocate_optimal`, :class:`Pwm`; the magnetic unloading
law of SPEC §4: :class:`MagneticUnloading`, :class:`UnloadingPlan`); this package
re-exports it and adds scenario runs returning dicts, default scenarios and MCAP log
reading. Plotting lives in :mod:`gnc.plot` (needs matplotlib).

Conventions (as in gnc-core and the project SPEC §1):

* Quaternions are arrays of shape ``(4,)``, scalar first ``(λ0, λ1, λ2, λ3)``, Hamilton
  product; ``Λ`` is the body frame B in the inertial frame I and ``Λ̇ = Λ ∘ ω / 2`` with
  ``ω`` in body axes.
* ``C(Λ)`` (:func:`dcm_from_quat`) maps inertial components to body components.
* 3-1-2 Euler angles are stored by axis: ``(φ1 roll about x, φ2 yaw about y,
  φ3 pitch about z)``, applied in the order z, x, y.
* SI units with the unit in every name (``_rad``, ``_rad_s``, ``_nm``, ``_arcsec``, ...).

Array arguments accept anything :func:`numpy.asarray` turns into float64; a wrong shape,
an unconvertible value or a non-finite entry raises :class:`ValueError` naming the
argument and the expected shape. Invalid law parameters raise :class:`ValueError` naming
the parameter and its allowed range.

Examples
--------
>>> import gnc, numpy as np
>>> h = np.sqrt(0.5)
>>> gnc.quat_mul([h, 0, 0, h], [h, h, 0, 0])      # 90° about z, then 90° about x
array([0.5, 0.5, 0.5, 0.5])
>>> sc = gnc.default_scenario()
>>> sc["simulation"]["duration_s"] = 300.0
>>> sc["metrics"]["settle_after_s"] = 200.0
>>> res = gnc.run(sc)
>>> res["summary"]["metrics"]["att_err_rms_arcsec"] < 3.0
True
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

from . import _gnc
from ._gnc import (
    ARCSEC_PER_RAD,
    DEFAULT_SCENARIO_TOML,
    STATUS_ACTUATOR_LIMITED,
    STATUS_ATTITUDE_INVALID,
    STATUS_LAW_INVALID,
    STATUS_NAVIGATION_INVALID,
    STATUS_SAFE_COMMAND,
    AttitudeLaw,
    Cmg2Spe,
    DegradedCmgLaw,
    ErrorFilter,
    ExplicitAllocator,
    Fsw,
    GimbalRateCommand,
    MagneticUnloading,
    Pwm,
    ThrusterLayout,
    UnloadingPlan,
    allocate_explicit,
    allocate_optimal,
    attitude_error,
    dcm_from_quat,
    euler312_from_quat,
    mrp_from_quat,
    mrp_rate,
    mrp_shadow,
    mrp_switch,
    orbital_frame,
    quat_conj,
    quat_exp_rotation,
    quat_from_dcm,
    quat_from_euler312,
    quat_from_mrp,
    quat_mul,
    quat_normalize,
    quat_propagate,
    quat_rate,
    skew,
)

__version__: str = _gnc.__version__

__all__ = [
    "ARCSEC_PER_RAD",
    "DEFAULT_SCENARIO_TOML",
    "STATUS_ACTUATOR_LIMITED",
    "STATUS_ATTITUDE_INVALID",
    "STATUS_LAW_INVALID",
    "STATUS_NAVIGATION_INVALID",
    "STATUS_SAFE_COMMAND",
    "AttitudeLaw",
    "Cmg2Spe",
    "DegradedCmgLaw",
    "ErrorFilter",
    "ExplicitAllocator",
    "Fsw",
    "GimbalRateCommand",
    "MagneticUnloading",
    "Pwm",
    "ThrusterLayout",
    "UnloadingPlan",
    "__version__",
    "allocate_explicit",
    "allocate_optimal",
    "attitude_error",
    "dcm_from_quat",
    "default_scenario",
    "euler312_from_quat",
    "load_scenario",
    "mcap_schemas",
    "mrp_from_quat",
    "mrp_rate",
    "mrp_shadow",
    "mrp_switch",
    "orbital_frame",
    "quat_conj",
    "quat_exp_rotation",
    "quat_from_dcm",
    "quat_from_euler312",
    "quat_from_mrp",
    "quat_mul",
    "quat_normalize",
    "quat_propagate",
    "quat_rate",
    "read_mcap",
    "run",
    "skew",
]

PathLike = Union[str, "os.PathLike[str]"]
ScenarioSource = Union[PathLike, Mapping]

_DICT_SOURCE = "<dict>"


# --------------------------------------------------------------------------------------
# Scenario dict → JSON, keeping track of which dotted field each JSON line holds, so that
# a parse error's line number (from serde_json) can be reported as a field path.
# --------------------------------------------------------------------------------------


def _plain(value: Any, path: str) -> Any:
    """Convert numpy scalars/arrays and tuples to JSON-ready Python values.

    Parameters
    ----------
    value : Any
        A scenario value.
    path : str
        Its dotted field path (for error messages).

    Returns
    -------
    Any
        ``value`` with numpy types converted (``ndarray.tolist()``, ``np.generic.item()``).

    Raises
    ------
    ValueError
        When a float is NaN or infinite (JSON has no such numbers) or a value has a type
        JSON cannot hold (the message names the field).
    """
    if isinstance(value, np.ndarray):
        value = value.tolist()
    elif isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError(
            f"{_DICT_SOURCE}: field `{path}`: value {value} is not a finite number"
        )
    if isinstance(value, (list, tuple)):
        return [_plain(v, f"{path}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, Mapping):
        return {k: _plain(v, f"{path}.{k}") for k, v in value.items()}
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    raise ValueError(
        f"{_DICT_SOURCE}: field `{path}`: a value of type {type(value).__name__} "
        "is not allowed in a scenario (use numbers, strings, booleans, lists and dicts)"
    )


def _dump_with_paths(doc: Mapping) -> Tuple[str, List[str]]:
    """Serialise a scenario mapping as JSON with one field per line.

    Parameters
    ----------
    doc : Mapping
        The scenario.

    Returns
    -------
    tuple of (str, list of str)
        The JSON text and, for each line (index = line number − 1), the dotted path of
        the field written on it (the enclosing table for braces).
    """
    lines: List[str] = []
    paths: List[str] = []

    def emit_table(table: Mapping, prefix: str, head: str) -> None:
        lines.append(head + "{")
        paths.append(prefix)
        items = list(table.items())
        for n, (key, value) in enumerate(items):
            if not isinstance(key, str):
                raise ValueError(
                    f"{_DICT_SOURCE}: field `{prefix or '<root>'}`: key {key!r} is not a string"
                )
            path = f"{prefix}.{key}" if prefix else key
            comma = "," if n + 1 < len(items) else ""
            head_k = json.dumps(key) + ": "
            if isinstance(value, Mapping):
                emit_table(value, path, head_k)
                lines[-1] += comma
            else:
                lines.append(head_k + json.dumps(_plain(value, path)) + comma)
                paths.append(path)
        lines.append("}")
        paths.append(prefix)

    emit_table(doc, "", "")
    return "\n".join(lines), paths


_POSITION = re.compile(r"^<dict>:(\d+):(\d+): (.*)$", re.DOTALL)


def _locate_dict_error(message: str, paths: List[str]) -> str:
    """Rewrite ``<dict>:LINE:COL: msg`` as ``<dict>: field `path`: msg``.

    Parameters
    ----------
    message : str
        The error text from the native parser.
    paths : list of str
        Field path per JSON line, from :func:`_dump_with_paths`.

    Returns
    -------
    str
        The message naming the field instead of a position in text the caller never saw.
    """
    m = _POSITION.match(message)
    if not m:
        return message
    line = int(m.group(1))
    text = m.group(3)
    # serde_json appends " at line L column C" to its own message: drop it too.
    text = re.sub(r" at line \d+ column \d+$", "", text)
    if 1 <= line <= len(paths) and paths[line - 1]:
        return f"{_DICT_SOURCE}: field `{paths[line - 1]}`: {text}"
    return f"{_DICT_SOURCE}: {text}"


def _dict_to_json(scenario: Mapping) -> Tuple[str, List[str]]:
    if not isinstance(scenario, Mapping):
        raise TypeError(
            f"scenario must be a path (str or os.PathLike) or a dict, got {type(scenario).__name__}"
        )
    return _dump_with_paths(scenario)


def _native_with_dict(call, scenario: Mapping, *args: Any) -> Any:
    text, paths = _dict_to_json(scenario)
    try:
        return call(text, _DICT_SOURCE, *args)
    except ValueError as e:
        raise ValueError(_locate_dict_error(str(e), paths)) from None


def _fspath_or_none(p: Optional[PathLike]) -> Optional[str]:
    return None if p is None else os.fspath(p)


# --------------------------------------------------------------------------------------
# Scenarios and runs
# --------------------------------------------------------------------------------------


def default_scenario() -> Dict[str, Any]:
    """The built-in default scenario (``scenarios/eo_attitude_hold.toml``) as a dict.

    Every field is spelled out (defaults filled in). Modify it and pass it to :func:`run`.

    Returns
    -------
    dict
        The scenario: ``name``, ``simulation`` (``duration_s``, ``dt_dynamics_s``,
        ``log_every_s``, ``seed``), ``spacecraft``, ``orbit``, ``initial_attitude``,
        ``sensors``, ``fsw``, ``actuator``, ``metrics`` ...
    """
    return json.loads(_gnc.default_scenario_json())


def load_scenario(scenario: ScenarioSource) -> Dict[str, Any]:
    """Read and validate a scenario, returning it with every default filled in.

    Parameters
    ----------
    scenario : str, os.PathLike or dict
        A TOML scenario file, or a scenario dict.

    Returns
    -------
    dict
        The validated scenario.

    Raises
    ------
    ValueError
        Unreadable, malformed or out-of-range scenario; the message names the source, the
        field (and, for files, line and column) and the allowed range.
    """
    if isinstance(scenario, (str, os.PathLike)):
        return json.loads(_gnc.load_scenario_file(os.fspath(scenario)))
    return json.loads(_native_with_dict(_gnc.validate_scenario_json, scenario))


def run(
    scenario: ScenarioSource,
    seed: Optional[int] = None,
    out_dir: Optional[PathLike] = None,
) -> Dict[str, Any]:
    """Run a simulation scenario.

    The run happens in Rust with the GIL released; Ctrl-C stops it cleanly (the MCAP log
    is closed) and raises :class:`KeyboardInterrupt`.

    Parameters
    ----------
    scenario : str, os.PathLike or dict
        A TOML scenario file (see ``scenarios/``), or a scenario dict such as
        :func:`default_scenario` returns. Unknown keys are errors.
    seed : int, optional
        Sensor-noise seed; overrides ``simulation.seed``.
    out_dir : str or os.PathLike, optional
        When given, ``run.mcap`` (topics ``/truth/state``, ``/truth/attitude_error``,
        ``/sensor/packet``, ``/fsw/telemetry``, ``/actuator/state``; ``/cmg/state`` with
        the CMG cluster; ``/thrusters/command`` and ``/thrusters/state`` with thrusters;
        ``/magnetic/state`` with magnetorquers — ``simulation.log_topics`` can select a
        subset) and ``summary.json`` are written there.

    Returns
    -------
    dict
        ``{"summary": dict, "series": dict[str, numpy.ndarray]}``. The summary holds
        ``scenario``, ``seed``, ``sim_time_s``, ``wall_time_s``, ``frames``,
        ``mcap_path`` and ``metrics`` (``att_err_rms_arcsec``, ``att_err_max_arcsec``,
        ``att_err_rms_axis_arcsec``, ``last_above_60_arcsec_s``, ...; an undefined value
        such as ``last_above_60_arcsec_s`` when never above is ``None``). The series has
        one row per logging instant: ``t_s`` (n,), ``att_err_euler312_arcsec`` (n, 3) the
        true error as 3-1-2 (roll, yaw, pitch) angles, ``att_err_angle_arcsec`` (n,),
        ``omega_body_rad_s`` (n, 3), ``q_body_eci`` (n, 4), ``h_body_nms`` (n, 3),
        ``torque_cmd_body_nm`` (n, 3), ``eps_f_rad`` (n, 3), ``status`` (n,). With the
        CMG cluster (``actuator.kind = "cmg2spe"``) the series also holds ``beta_rad``
        (n, 4) the gimbal angles, ``gimbal_rate_cmd_rad_s`` (n, 4) the held gimbal-rate
        commands and ``f_rho`` (n,) the distribution function, and
        ``summary["metrics"]["cmg"]`` the CMG figures (``max_abs_f_rho``,
        ``final_abs_f_rho``, ``min_pair_det``, ``max_envelope_ratio``,
        ``max_rate_cmd_rad_s``, ``limited_control_frames``); without CMGs those series are
        absent and ``metrics["cmg"]`` is ``None``.

    Raises
    ------
    ValueError
        The scenario does not parse or is out of range; the message names the field and
        the allowed range.
    RuntimeError
        The run failed (I/O, logging, numerical divergence).
    TypeError
        ``scenario`` is neither a path nor a mapping.
    """
    out = _fspath_or_none(out_dir)
    if isinstance(scenario, (str, os.PathLike)):
        summary_json, series = _gnc.run_file(os.fspath(scenario), seed, out)
    else:
        summary_json, series = _native_with_dict(_gnc.run, scenario, seed, out)
    return {"summary": json.loads(summary_json), "series": series}


# --------------------------------------------------------------------------------------
# MCAP logs
# --------------------------------------------------------------------------------------


def _mcap_reader():
    try:
        from mcap.reader import make_reader
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(
            "reading MCAP files needs the `mcap` package: pip install 'gnc[mcap]'"
        ) from e
    return make_reader


def _stack(values: List[Any]) -> np.ndarray:
    """Stack one field's per-message values into an array.

    Booleans give ``bool``, integers ``int64``, numbers and fixed-length lists of numbers
    ``float64`` (JSON ``null``, which is how NaN is logged, becomes NaN); anything else an
    ``object`` array.
    """
    if isinstance(values, np.ndarray):  # a CDR channel, decoded as a whole
        return values
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, bool) for v in present) and len(present) == len(values):
        return np.asarray(values, dtype=bool)
    if (
        present
        and len(present) == len(values)
        and all(isinstance(v, int) and not isinstance(v, bool) for v in present)
    ):
        return np.asarray(values, dtype=np.int64)
    try:
        return np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        out = np.empty(len(values), dtype=object)
        out[:] = values
        return out


def _scan_mcap(path: PathLike) -> Tuple[Dict[str, Dict[str, List[Any]]], Dict[str, Dict[str, Any]]]:
    from . import _cdr

    make_reader = _mcap_reader()
    fields: Dict[str, Dict[str, Any]] = {}
    schemas: Dict[str, Dict[str, Any]] = {}
    cdr_payloads: Dict[str, List[bytes]] = {}
    with open(os.fspath(path), "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=True):
            topic = channel.topic
            info = schemas.get(topic)
            if info is None:
                schema_doc: Any = None
                if schema is not None and schema.encoding == "jsonschema" and schema.data:
                    schema_doc = json.loads(schema.data)
                elif schema is not None and schema.encoding == "ros2msg":
                    schema_doc = bytes(schema.data).decode("utf-8")
                info = {
                    "name": schema.name if schema is not None else "",
                    "encoding": schema.encoding if schema is not None else "",
                    "schema": schema_doc,
                    "message_encoding": channel.message_encoding,
                    "message_count": 0,
                }
                schemas[topic] = info
                fields[topic] = {}
            info["message_count"] += 1
            if channel.message_encoding == "cdr" and info["encoding"] == "ros2msg":
                cdr_payloads.setdefault(topic, []).append(bytes(message.data))
                continue
            if channel.message_encoding != "json":
                continue
            msg = json.loads(message.data)
            cols = fields[topic]
            n = info["message_count"] - 1
            for key, value in msg.items():
                col = cols.get(key)
                if col is None:
                    col = cols[key] = [None] * n
                col.append(value)
            for key, col in cols.items():
                if len(col) < n + 1:
                    col.append(None)
    for topic, payloads in cdr_payloads.items():
        cols = _cdr.decode_channel(schemas[topic]["schema"], payloads)
        if cols is not None:
            fields[topic] = cols
    return fields, schemas


def read_mcap(path: PathLike) -> Dict[str, Dict[str, np.ndarray]]:
    """Read a run's MCAP log (JSON or CDR messages) into numpy arrays.

    Parameters
    ----------
    path : str or os.PathLike
        An MCAP file written by :func:`run` (``out_dir/run.mcap``) or the ``gnc`` CLI.

    Returns
    -------
    dict
        ``{topic: {field: numpy.ndarray}}`` with one row per message in log-time order:
        scalars stack to shape (n,), vectors to (n, 3), quaternions and the CMG arrays of
        ``/cmg/state`` (``beta_rad``, ``rate_cmd_rad_s``, ...) to (n, 4); booleans
        are ``bool``, integers ``int64``, numbers ``float64`` (logged ``null`` → NaN;
        CDR logs keep NaN as it is). CDR channels (``simulation.log_encoding = "cdr"``)
        are decoded by their flat ``ros2msg`` schema. Channels in any other encoding
        appear with no fields. Use :func:`mcap_schemas` for the schema of each topic.

    Raises
    ------
    ImportError
        The ``mcap`` package is missing (``pip install 'gnc[mcap]'``).
    """
    fields, _ = _scan_mcap(path)
    return {topic: {k: _stack(v) for k, v in cols.items()} for topic, cols in fields.items()}


def mcap_schemas(path: PathLike) -> Dict[str, Dict[str, Any]]:
    """Schemas and message counts of the channels of an MCAP file.

    Parameters
    ----------
    path : str or os.PathLike
        An MCAP file.

    Returns
    -------
    dict
        ``{topic: {"name": str, "encoding": str, "schema": dict, str or None,
        "message_encoding": str, "message_count": int}}``; ``encoding`` is
        ``"jsonschema"`` for JSON logs (``schema`` the parsed JSON Schema) and
        ``"ros2msg"`` for CDR logs (``schema`` the ``.msg`` text).
    """
    _, schemas = _scan_mcap(path)
    return schemas

from . import env  # noqa: E402  (gnc.env: environment models)
