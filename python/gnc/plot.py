"""Plots of simulation runs (matplotlib, Agg backend; ``pip install 'gnc[plot]'``).

The figures are drawn on a :class:`matplotlib.figure.Figure` with the Agg canvas, so
importing this module never changes pyplot's global backend and works without a display.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Dict, Optional, Tuple, Union

import numpy as np

__all__ = [
    "attitude_error_series",
    "cmg_series",
    "dipole_series",
    "plot_attitude_error",
    "plot_cmg",
    "plot_dipole",
    "plot_thrusters",
    "thruster_series",
]

PathLike = Union[str, "os.PathLike[str]"]


def _sidecar_info(source: PathLike) -> Dict[str, Any]:
    """Scenario name and metrics of an MCAP log from the ``summary.json`` beside it.

    A run's ``out_dir`` holds ``summary.json`` beside ``run.mcap``; when it is missing,
    unreadable or names another log, the scenario is the file name and no metrics.
    """
    mcap_path = Path(os.fspath(source))
    sidecar = mcap_path.with_name("summary.json")
    summary = None
    if sidecar.is_file():
        try:
            summary = json.loads(sidecar.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            summary = None
    if isinstance(summary, Mapping) and summary.get("mcap_path") is not None:
        same = Path(summary["mcap_path"]).name == mcap_path.name
        summary = summary if same else None
    if isinstance(summary, Mapping):
        return {"scenario": summary.get("scenario"), "metrics": summary.get("metrics")}
    return {"scenario": mcap_path.name}


def attitude_error_series(
    source: Union[Mapping, PathLike],
) -> Tuple[np.ndarray, np.ndarray, np.ndarray, Dict[str, Any]]:
    """The true attitude error of a run, from a :func:`gnc.run` result or an MCAP log.

    Parameters
    ----------
    source : dict or str or os.PathLike
        A :func:`gnc.run` result (``{"summary": ..., "series": ...}``), its ``series``
        dict alone, or the path of a run's MCAP file (topic ``/truth/state``; a
        ``summary.json`` beside it, as :func:`gnc.run` writes, supplies the scenario name
        and metrics).

    Returns
    -------
    tuple
        ``(t_s, euler312_arcsec, angle_arcsec, info)``: time (n,), the error as 3-1-2
        (roll, yaw, pitch) angles in arcsec (n, 3), the total error angle in arcsec (n,),
        and ``info`` (``scenario`` name and ``metrics`` when known).

    Raises
    ------
    ValueError
        When the source lacks the attitude-error series.
    """
    info: Dict[str, Any] = {}
    if isinstance(source, Mapping):
        series = source.get("series", source)
        summary = source.get("summary")
        if isinstance(summary, Mapping):
            info["scenario"] = summary.get("scenario")
            info["metrics"] = summary.get("metrics")
    elif isinstance(source, (str, os.PathLike)):
        from . import read_mcap

        topics = read_mcap(source)
        series = topics.get("/truth/state")
        if series is None:
            raise ValueError(
                f"{os.fspath(source)}: no `/truth/state` topic in the MCAP file "
                f"(topics: {sorted(topics)})"
            )
        info.update(_sidecar_info(source))
    else:
        raise TypeError(
            "source must be a gnc.run() result dict or an MCAP path, "
            f"got {type(source).__name__}"
        )
    missing = [
        k
        for k in ("t_s", "att_err_euler312_arcsec", "att_err_angle_arcsec")
        if k not in series
    ]
    if missing:
        raise ValueError(f"source lacks the series {missing}")
    t = np.asarray(series["t_s"], dtype=np.float64)
    e = np.asarray(series["att_err_euler312_arcsec"], dtype=np.float64).reshape(-1, 3)
    a = np.asarray(series["att_err_angle_arcsec"], dtype=np.float64)
    if not (len(t) == len(e) == len(a)):
        raise ValueError(
            f"series lengths differ: t_s {len(t)}, att_err_euler312_arcsec {len(e)}, "
            f"att_err_angle_arcsec {len(a)}"
        )
    return t, e, a, info


def plot_attitude_error(
    source: Union[Mapping, PathLike],
    png_path: PathLike,
    title: Optional[str] = None,
    dpi: int = 120,
) -> Path:
    """Plot the true attitude error of a run and save it as a PNG.

    Top: the error as 3-1-2 angles (roll φ1, yaw φ2, pitch φ3) in arcsec against time.
    Bottom: the total error angle in arcsec on a log scale. When the source is a
    :func:`gnc.run` result, the settling time and the RMS/max after it are marked.

    Parameters
    ----------
    source : dict or str or os.PathLike
        A :func:`gnc.run` result dict (or its ``series``), or a run's MCAP path.
    png_path : str or os.PathLike
        Output file (parent directories are created).
    title : str, optional
        Figure title; defaults to the scenario name.
    dpi : int, optional
        Resolution (default 120).

    Returns
    -------
    pathlib.Path
        ``png_path``.

    Raises
    ------
    ImportError
        matplotlib is missing (``pip install 'gnc[plot]'``).
    ValueError
        The source lacks the attitude-error series.
    """
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("plotting needs matplotlib: pip install 'gnc[plot]'") from exc

    t, e, a, info = attitude_error_series(source)
    metrics = info.get("metrics") or {}
    settle = metrics.get("settle_after_s")

    fig = Figure(figsize=(9.0, 6.5), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax1, ax2 = fig.subplots(2, 1, sharex=True)

    for k, (label, color) in enumerate(
        (("roll φ1 (x)", "tab:blue"), ("yaw φ2 (y)", "tab:orange"), ("pitch φ3 (z)", "tab:green"))
    ):
        ax1.plot(t, e[:, k], lw=0.8, color=color, label=label)
    ax1.set_ylabel("3-1-2 error angles (arcsec)")
    ax1.grid(True, alpha=0.3)
    ax1.legend(loc="upper right", fontsize="small")
    # The transient (degrees) would flatten the steady state: zoom on the settled part.
    if settle is not None and np.any(t >= settle):
        tail = e[t >= settle]
        finite = tail[np.isfinite(tail)]
        if finite.size:
            lim = 1.2 * float(np.max(np.abs(finite)))
            if lim > 0:
                ax1.set_ylim(-lim, lim)
                ax1.set_title(
                    f"y-range from t ≥ {settle:g} s (transient clipped)", fontsize="small", loc="left"
                )

    positive = np.where(a > 0, a, np.nan)
    ax2.semilogy(t, positive, lw=0.8, color="tab:red", label="total angle")
    ax2.set_ylabel("total error angle (arcsec)")
    ax2.set_xlabel("time (s)")
    ax2.grid(True, which="both", alpha=0.3)

    if settle is not None:
        for ax in (ax1, ax2):
            ax.axvline(settle, color="0.4", ls="--", lw=0.8)
        rms = metrics.get("att_err_rms_arcsec")
        mx = metrics.get("att_err_max_arcsec")
        if rms is not None and mx is not None:
            ax2.axhline(rms, color="0.2", ls=":", lw=0.8, label=f"RMS after {settle:g} s: {rms:.2f}″")
            ax2.axhline(mx, color="0.5", ls=":", lw=0.8, label=f"max after {settle:g} s: {mx:.2f}″")
    ax2.legend(loc="upper right", fontsize="small")

    fig.suptitle(title if title is not None else f"True attitude error — {info.get('scenario') or 'run'}")
    out = Path(os.fspath(png_path))
    if out.parent and not out.parent.exists():
        out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi, format="png")
    return out


# --------------------------------------------------------------------------------------
# CMG cluster (SPEC §2)
# --------------------------------------------------------------------------------------

# MCAP `/cmg/state` field → run() series key, where they differ.
_CMG_MCAP_FIELDS = {
    "beta_rad": "beta_rad",
    "rate_cmd_rad_s": "gimbal_rate_cmd_rad_s",
    "h_body_nms": "h_body_nms",
    "f_rho": "f_rho",
    "t_s": "t_s",
}
_CMG_SERIES = ("t_s", "beta_rad", "gimbal_rate_cmd_rad_s", "h_body_nms", "f_rho")


def cmg_series(
    source: Union[Mapping, PathLike],
) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, Dict[str, Any]]:
    """The CMG cluster's logged state, from a :func:`gnc.run` result or an MCAP log.

    Parameters
    ----------
    source : dict or str or os.PathLike
        A :func:`gnc.run` result of a CMG scenario (``{"summary": ..., "series": ...}``),
        its ``series`` dict alone, a :func:`gnc.read_mcap` result, or the path of a run's
        MCAP file (topic ``/cmg/state``: ``t_s``, ``beta_rad``, ``rate_cmd_rad_s``,
        ``h_body_nms``, ``f_rho``; a ``summary.json`` beside it supplies the scenario name
        and metrics).

    Returns
    -------
    tuple
        ``(t_s, beta_rad, rate_cmd_rad_s, h_body_nms, f_rho, info)``: time (n,), gimbal
        angles (n, 4) in rad, held gimbal-rate commands (n, 4) in rad/s, cluster momentum
        (n, 3) in N·m·s (body axes), the distribution function ``f_ρ`` (n,), and ``info``
        (``scenario`` name and ``metrics`` when known).

    Raises
    ------
    ValueError
        When the source has no CMG series (e.g. a run with the ideal torque actuator) or
        the series lengths differ.
    TypeError
        When the source is neither a mapping nor a path.
    """
    info: Dict[str, Any] = {}
    if isinstance(source, Mapping):
        if "/cmg/state" in source:  # a read_mcap() result
            topic = source["/cmg/state"]
            series = {_CMG_MCAP_FIELDS[k]: v for k, v in topic.items() if k in _CMG_MCAP_FIELDS}
        else:
            series = source.get("series", source)
            summary = source.get("summary")
            if isinstance(summary, Mapping):
                info["scenario"] = summary.get("scenario")
                info["metrics"] = summary.get("metrics")
    elif isinstance(source, (str, os.PathLike)):
        from . import read_mcap

        topics = read_mcap(source)
        topic = topics.get("/cmg/state")
        if topic is None:
            raise ValueError(
                f"{os.fspath(source)}: no `/cmg/state` topic in the MCAP file (a run "
                f"without the CMG cluster?; topics: {sorted(topics)})"
            )
        series = {_CMG_MCAP_FIELDS[k]: v for k, v in topic.items() if k in _CMG_MCAP_FIELDS}
        info.update(_sidecar_info(source))
    else:
        raise TypeError(
            "source must be a gnc.run() result dict or an MCAP path, "
            f"got {type(source).__name__}"
        )
    missing = [k for k in _CMG_SERIES if k not in series]
    if missing:
        raise ValueError(
            f"source lacks the CMG series {missing} (was the run made with "
            '`actuator.kind = "cmg2spe"`?)'
        )
    t = np.asarray(series["t_s"], dtype=np.float64)
    beta = np.asarray(series["beta_rad"], dtype=np.float64).reshape(-1, 4)
    rate = np.asarray(series["gimbal_rate_cmd_rad_s"], dtype=np.float64).reshape(-1, 4)
    h = np.asarray(series["h_body_nms"], dtype=np.float64).reshape(-1, 3)
    f = np.asarray(series["f_rho"], dtype=np.float64).reshape(-1)
    lengths = {
        "t_s": len(t),
        "beta_rad": len(beta),
        "gimbal_rate_cmd_rad_s": len(rate),
        "h_body_nms": len(h),
        "f_rho": len(f),
    }
    if len(set(lengths.values())) != 1:
        raise ValueError(f"CMG series lengths differ: {lengths}")
    return t, beta, rate, h, f, info


def plot_cmg(
    source: Union[Mapping, PathLike],
    png_path: PathLike,
    title: Optional[str] = None,
    dpi: int = 120,
) -> Path:
    """Plot the CMG cluster's state over a run (SPEC §2) and save it as a PNG.

    Four panels against time: the gimbal angles ``β_p`` (deg); the held gimbal-rate
    commands ``u_p = Sat(β̇^m, Qntr(β̇_0, v_p))`` (rad/s); the cluster momentum ``H``
    (N·m·s, body axes: components and ``|H|``); and ``|f_ρ(β)|`` of the distribution
    function on a log scale (0 on the distribution surface). When the summary's CMG
    metrics are known, ``max |f_ρ|`` and the smallest pair determinant are marked.

    Parameters
    ----------
    source : dict or str or os.PathLike
        A :func:`gnc.run` result dict of a CMG scenario (or its ``series``), or a run's
        MCAP path (topic ``/cmg/state``).
    png_path : str or os.PathLike
        Output file (parent directories are created).
    title : str, optional
        Figure title; defaults to the scenario name.
    dpi : int, optional
        Resolution (default 120).

    Returns
    -------
    pathlib.Path
        ``png_path``.

    Raises
    ------
    ImportError
        matplotlib is missing (``pip install 'gnc[plot]'``).
    ValueError
        The source lacks the CMG series.
    """
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("plotting needs matplotlib: pip install 'gnc[plot]'") from exc

    t, beta, rate, h, f, info = cmg_series(source)
    metrics = info.get("metrics") or {}
    cmg_metrics = metrics.get("cmg") if isinstance(metrics, Mapping) else None

    fig = Figure(figsize=(9.0, 10.0), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax_b, ax_u, ax_h, ax_f = fig.subplots(4, 1, sharex=True)
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:red")

    for p in range(4):
        ax_b.plot(t, np.degrees(beta[:, p]), lw=0.8, color=colors[p], label=f"β{p + 1}")
    ax_b.set_ylabel("gimbal angle (deg)")
    ax_b.grid(True, alpha=0.3)
    ax_b.legend(loc="upper right", fontsize="small", ncol=4)

    for p in range(4):
        ax_u.plot(t, rate[:, p], lw=0.8, color=colors[p], drawstyle="steps-post", label=f"u{p + 1}")
    ax_u.set_ylabel("gimbal-rate command (rad/s)")
    ax_u.grid(True, alpha=0.3)
    ax_u.legend(loc="upper right", fontsize="small", ncol=4)

    for k, (label, color) in enumerate((("H_x", "tab:blue"), ("H_y", "tab:orange"), ("H_z", "tab:green"))):
        ax_h.plot(t, h[:, k], lw=0.8, color=color, label=label)
    ax_h.plot(t, np.linalg.norm(h, axis=1), lw=1.0, color="k", label="|H|")
    ax_h.set_ylabel("cluster momentum (N·m·s)")
    ax_h.grid(True, alpha=0.3)
    ax_h.legend(loc="upper right", fontsize="small", ncol=4)

    abs_f = np.abs(f)
    positive = np.where(abs_f > 0, abs_f, np.nan)
    ax_f.semilogy(t, positive, lw=0.8, color="tab:purple", label="|f_ρ(β)|")
    ax_f.set_ylabel("|f_ρ| (distribution function)")
    ax_f.set_xlabel("time (s)")
    ax_f.grid(True, which="both", alpha=0.3)
    if isinstance(cmg_metrics, Mapping):
        mx = cmg_metrics.get("max_abs_f_rho")
        if mx is not None and mx > 0:
            ax_f.axhline(mx, color="0.4", ls=":", lw=0.8, label=f"max |f_ρ|: {mx:.3g}")
        det = cmg_metrics.get("min_pair_det")
        if det is not None:
            ax_f.set_title(f"smallest pair determinant |sin Δβ|: {det:.3g}", fontsize="small", loc="left")
    ax_f.legend(loc="upper right", fontsize="small")

    fig.suptitle(title if title is not None else f"CMG cluster (2-SPE) — {info.get('scenario') or 'run'}")
    out = Path(os.fspath(png_path))
    if out.parent and not out.parent.exists():
        out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi, format="png")
    return out


# --------------------------------------------------------------------------------------
# MCAP topics of the propulsion runs (SPEC §3, §4)
# --------------------------------------------------------------------------------------


def _matplotlib():
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("plotting needs matplotlib: pip install 'gnc[plot]'") from exc
    return Figure, FigureCanvasAgg


def _topic(
    source: Union[Mapping, PathLike], topic: str, fields: Tuple[str, ...], what: str
) -> Tuple[Mapping, Dict[str, Any]]:
    """One topic's columns from an MCAP path, a read_mcap() dict or the topic dict itself."""
    info: Dict[str, Any] = {}
    if isinstance(source, Mapping):
        if topic in source:
            cols = source[topic]
        elif all(k in source for k in fields):
            cols = source
        else:
            raise ValueError(
                f"source has no `{topic}` topic ({what}; keys: {sorted(map(str, source))})"
            )
    elif isinstance(source, (str, os.PathLike)):
        from . import read_mcap

        topics = read_mcap(source)
        cols = topics.get(topic)
        if cols is None:
            raise ValueError(
                f"{os.fspath(source)}: no `{topic}` topic in the MCAP file ({what}; "
                f"topics: {sorted(topics)})"
            )
        info.update(_sidecar_info(source))
    else:
        raise TypeError(
            "source must be an MCAP path or a gnc.read_mcap() result dict, "
            f"got {type(source).__name__}"
        )
    missing = [k for k in fields if k not in cols]
    if missing:
        raise ValueError(f"`{topic}` lacks the fields {missing}")
    return cols, info


def _columns(cols: Mapping, spec: Dict[str, int], topic: str) -> Dict[str, np.ndarray]:
    """Float64 columns reshaped to (n,) (width 0) or (n, width); lengths must agree."""
    out: Dict[str, np.ndarray] = {}
    for key, width in spec.items():
        a = np.asarray(cols[key], dtype=np.float64)
        out[key] = a.reshape(-1) if width == 0 else a.reshape(-1, width)
    lengths = {k: len(v) for k, v in out.items()}
    if len(set(lengths.values())) > 1:
        raise ValueError(f"`{topic}` field lengths differ: {lengths}")
    return out


def _save(fig: Any, png_path: PathLike, dpi: int) -> Path:
    out = Path(os.fspath(png_path))
    if out.parent and not out.parent.exists():
        out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi, format="png")
    return out


def _runs(mask: np.ndarray) -> list:
    """(start, stop) index pairs of the runs of True in a boolean array (stop exclusive)."""
    m = np.concatenate([[False], np.asarray(mask, dtype=bool), [False]])
    edges = np.flatnonzero(m[1:] != m[:-1])
    return list(zip(edges[0::2], edges[1::2]))


_THRUSTER_FIELDS = {
    "t_s": 0,
    "force_body_n": 3,
    "torque_body_nm": 3,
    "firing": 0,
    "mass_kg": 0,
    "semi_major_axis_m": 0,
}


def thruster_series(source: Union[Mapping, PathLike]) -> Dict[str, Any]:
    """The realised thrust of a run (topic ``/thrusters/state``, SPEC §3).

    Parameters
    ----------
    source : dict or str or os.PathLike
        The path of a run's MCAP file (a ``summary.json`` beside it supplies the scenario
        name and metrics), a :func:`gnc.read_mcap` result, or its ``/thrusters/state``
        dict.

    Returns
    -------
    dict
        ``t_s`` (n,); ``force_body_n`` (n, 3) the total thrust ``R^e = Σ P_p`` (N, body
        axes); ``torque_body_nm`` (n, 3) its moment about O (N·m); ``firing`` (n,) the
        number of thrusters on; ``mass_kg`` (n,); ``semi_major_axis_m`` (n,) the
        osculating semi-major axis; ``delta_a_m`` (n,) its change from the first sample;
        ``info`` (``scenario`` and ``metrics`` when known).

    Raises
    ------
    ValueError
        The source has no ``/thrusters/state`` topic (a run without thrusters) or its
        fields are missing or of different lengths.
    """
    cols, info = _topic(
        source, "/thrusters/state", tuple(_THRUSTER_FIELDS), "a run without thrusters?"
    )
    out: Dict[str, Any] = _columns(cols, _THRUSTER_FIELDS, "/thrusters/state")
    a = out["semi_major_axis_m"]
    out["delta_a_m"] = a - a[0] if len(a) else a.copy()
    out["info"] = info
    return out


def plot_thrusters(
    source: Union[Mapping, PathLike],
    png_path: PathLike,
    title: Optional[str] = None,
    t_range_s: Optional[Tuple[float, float]] = None,
    dpi: int = 120,
) -> Path:
    """Plot the thrust of a run (SPEC §3, §8 — the content of EO figure 5) as a PNG.

    Top: the components of the total thrust ``R^e = Σ_p P_p``, ``P_p = −p_p e_p`` (N, body
    axes) against time, with the intervals where any thruster fires shaded. Bottom: the
    change of the osculating semi-major axis ``a(t) − a(t_0)`` (m); a burn of impulse
    ``Δv m`` along the velocity raises it by about ``2 a Δv / v``.

    Parameters
    ----------
    source : dict or str or os.PathLike
        A run's MCAP path (topic ``/thrusters/state``), a :func:`gnc.read_mcap` result, or
        the topic dict.
    png_path : str or os.PathLike
        Output file (parent directories are created).
    title : str, optional
        Figure title; defaults to the scenario name.
    t_range_s : tuple of (float, float), optional
        Time window to show (e.g. one session); the whole run when omitted. ``Δa`` is
        still measured from the first logged sample.
    dpi : int, optional
        Resolution (default 120).

    Returns
    -------
    pathlib.Path
        ``png_path``.

    Raises
    ------
    ImportError
        matplotlib (or, for a path, ``mcap``) is missing.
    ValueError
        The source lacks ``/thrusters/state``.
    """
    Figure, FigureCanvasAgg = _matplotlib()
    s = thruster_series(source)
    t, f, da, firing = s["t_s"], s["force_body_n"], s["delta_a_m"], s["firing"]
    if t_range_s is not None:
        t0, t1 = float(t_range_s[0]), float(t_range_s[1])
        keep = (t >= t0) & (t <= t1)
        t, f, da, firing = t[keep], f[keep], da[keep], firing[keep]

    fig = Figure(figsize=(9.0, 6.5), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax_f, ax_a = fig.subplots(2, 1, sharex=True)

    for k, (label, color) in enumerate(
        (("R_x", "tab:blue"), ("R_y", "tab:orange"), ("R_z", "tab:green"))
    ):
        ax_f.plot(t, f[:, k], lw=0.9, color=color, drawstyle="steps-post", label=label)
    for ax in (ax_f, ax_a):
        for n, (i, j) in enumerate(_runs(firing > 0)):
            t_end = t[j] if j < len(t) else t[-1]
            label = "firing" if n == 0 and ax is ax_f else None
            ax.axvspan(t[i], t_end, color="0.85", lw=0, zorder=0, label=label)
    ax_f.set_ylabel("thrust, body axes (N)")
    ax_f.grid(True, alpha=0.3)
    ax_f.legend(loc="upper right", fontsize="small", ncol=4)

    ax_a.plot(t, da, lw=1.0, color="tab:purple", label="a − a(t₀)")
    if len(da):
        ax_a.set_title(f"final Δa: {da[-1]:.2f} m", fontsize="small", loc="left")
    ax_a.set_ylabel("semi-major axis change (m)")
    ax_a.set_xlabel("time (s)")
    ax_a.grid(True, alpha=0.3)
    ax_a.legend(loc="upper left", fontsize="small")

    scen = s["info"].get("scenario") or "run"
    fig.suptitle(title if title is not None else f"Thrusters (PWM) — {scen}")
    return _save(fig, png_path, dpi)


_MAGNETIC_FIELDS = {
    "t_s": 0,
    "dipole_body_am2": 3,
    "b_body_t": 3,
    "torque_body_nm": 3,
    "kappa": 0,
    "h_at_plan_body_nms": 3,
    "on_times_s": 3,
}


def dipole_series(source: Union[Mapping, PathLike]) -> Dict[str, Any]:
    """The magnetorquers of a run (topic ``/magnetic/state``, SPEC §4).

    Parameters
    ----------
    source : dict or str or os.PathLike
        The path of a run's MCAP file, a :func:`gnc.read_mcap` result, or its
        ``/magnetic/state`` dict.

    Returns
    -------
    dict
        Per logged sample: ``t_s`` (n,), ``dipole_body_am2`` (n, 3) the dipole ``L^m``
        (A·m²), ``b_body_t`` (n, 3) the induction (T), ``torque_body_nm`` (n, 3)
        ``L^m × B`` (N·m), ``kappa`` (n,) of the last plan (NaN before the first),
        ``h_at_plan_body_nms`` (n, 3) the momentum ``H_r^a`` the last plan unloads,
        ``on_times_s`` (n, 3) its on-times. Per plan (one entry each time the plan
        changes): ``plan_t_s`` (k,) the first sample with it, ``plan_kappa`` (k,),
        ``plan_h_body_nms`` (k, 3), ``plan_on_times_s`` (k, 3). ``info`` (``scenario`` and
        ``metrics`` when known).

    Raises
    ------
    ValueError
        The source has no ``/magnetic/state`` topic (a run without magnetorquers) or its
        fields are missing or of different lengths.
    """
    cols, info = _topic(
        source, "/magnetic/state", tuple(_MAGNETIC_FIELDS), "a run without magnetorquers?"
    )
    out: Dict[str, Any] = _columns(cols, _MAGNETIC_FIELDS, "/magnetic/state")
    kappa, h, on = out["kappa"], out["h_at_plan_body_nms"], out["on_times_s"]
    valid = np.isfinite(kappa)
    changed = np.ones(len(kappa), dtype=bool)
    if len(kappa) > 1:
        same_h = np.all(h[1:] == h[:-1], axis=1)
        same_on = np.all(on[1:] == on[:-1], axis=1)
        both_nan = ~np.isfinite(kappa[1:]) & ~np.isfinite(kappa[:-1])
        same_k = (kappa[1:] == kappa[:-1]) | both_nan
        changed[1:] = ~(same_h & same_on & same_k)
    first = valid & changed
    out["plan_t_s"] = out["t_s"][first]
    out["plan_kappa"] = kappa[first]
    out["plan_h_body_nms"] = h[first]
    out["plan_on_times_s"] = on[first]
    out["info"] = info
    return out


def plot_dipole(
    source: Union[Mapping, PathLike],
    png_path: PathLike,
    title: Optional[str] = None,
    dpi: int = 120,
) -> Path:
    """Plot the magnetorquers of a run (SPEC §4, §9 — the content of EO figure 7) as a PNG.

    Three panels against time: the dipole components ``l_i`` (A·m², body axes; each axis
    at ``s_i l^m`` during its PWM window ``[t_r + T_zu^m, t_r + T_zu^m + τ_i)``); the
    momentum ``|H_r^a|`` (N·m·s) each unloading plan works on, one point per plan; and
    ``κ = ⟨b_r, m_r⟩`` of each plan with the thruster threshold ``|κ| = 1/2`` (SPEC §4:
    below it the magnetorquers act alone).

    Parameters
    ----------
    source : dict or str or os.PathLike
        A run's MCAP path (topic ``/magnetic/state``), a :func:`gnc.read_mcap` result, or
        the topic dict.
    png_path : str or os.PathLike
        Output file (parent directories are created).
    title : str, optional
        Figure title; defaults to the scenario name.
    dpi : int, optional
        Resolution (default 120).

    Returns
    -------
    pathlib.Path
        ``png_path``.

    Raises
    ------
    ImportError
        matplotlib (or, for a path, ``mcap``) is missing.
    ValueError
        The source lacks ``/magnetic/state``.
    """
    Figure, FigureCanvasAgg = _matplotlib()
    s = dipole_series(source)
    t, dip = s["t_s"], s["dipole_body_am2"]

    fig = Figure(figsize=(9.0, 8.0), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax_l, ax_h, ax_k = fig.subplots(3, 1, sharex=True)

    for k, (label, color) in enumerate(
        (("l_x", "tab:blue"), ("l_y", "tab:orange"), ("l_z", "tab:green"))
    ):
        ax_l.plot(t, dip[:, k], lw=0.8, color=color, drawstyle="steps-post", label=label)
    ax_l.set_ylabel("dipole, body axes (A·m²)")
    ax_l.grid(True, alpha=0.3)
    ax_l.legend(loc="upper left", fontsize="small", ncol=3)

    tp = s["plan_t_s"]
    hn = np.linalg.norm(s["plan_h_body_nms"], axis=1) if len(tp) else np.zeros(0)
    ax_h.plot(
        tp, hn, lw=0.8, color="k", marker=".", ms=3, drawstyle="steps-post", label="|H^a| at plan"
    )
    if len(hn):
        ax_h.set_title(
            f"{len(tp)} plans; |H^a| first {hn[0]:.3g}, last {hn[-1]:.3g} N·m·s",
            fontsize="small",
            loc="left",
        )
    ax_h.set_ylabel("|H| at plans (N·m·s)")
    ax_h.grid(True, alpha=0.3)
    ax_h.legend(loc="upper right", fontsize="small")

    ax_k.plot(tp, s["plan_kappa"], lw=0, color="tab:red", marker=".", ms=3, label="κ")
    for y in (-0.5, 0.5):
        ax_k.axhline(y, color="0.4", ls="--", lw=0.8)
    ax_k.set_ylim(-1.05, 1.05)
    ax_k.set_ylabel("κ = ⟨b, m⟩ (|κ| > ½: thrusters)")
    ax_k.set_xlabel("time (s)")
    ax_k.grid(True, alpha=0.3)
    ax_k.legend(loc="upper right", fontsize="small")

    scen = s["info"].get("scenario") or "run"
    fig.suptitle(title if title is not None else f"Magnetic unloading — {scen}")
    return _save(fig, png_path, dpi)
