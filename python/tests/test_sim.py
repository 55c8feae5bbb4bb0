"""Scenario runs, scenario errors, MCAP logs and plots through the gnc package."""

import copy
import json
import math
import signal
import time
from pathlib import Path

import numpy as np
import pytest

import gnc

TOPICS = {"/truth/state", "/sensor/packet", "/fsw/telemetry", "/actuator/state"}
SERIES = {
    "t_s": (),
    "att_err_euler312_arcsec": (3,),
    "att_err_angle_arcsec": (),
    "omega_body_rad_s": (3,),
    "q_body_eci": (4,),
    "h_body_nms": (3,),
    "torque_cmd_body_nm": (3,),
    "eps_f_rad": (3,),
    "status": (),
}
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def short_scenario(duration_s=300.0, settle_after_s=200.0):
    sc = gnc.default_scenario()
    sc["simulation"]["duration_s"] = duration_s
    sc["metrics"]["settle_after_s"] = settle_after_s
    return sc


@pytest.fixture(scope="module")
def logged_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    return gnc.run(short_scenario(), out_dir=out), out


def test_native_module_is_the_installed_extension():
    assert gnc._gnc.__file__.endswith((".so", ".pyd"))
    assert isinstance(gnc.__version__, str) and gnc.__version__


def test_default_scenario_round_trips_and_is_the_shipped_toml():
    sc = gnc.default_scenario()
    assert sc["name"] == "eo_attitude_hold"
    assert "kind" in sc["actuator"]
    assert gnc.load_scenario(sc) == sc
    assert "[simulation]" in gnc.DEFAULT_SCENARIO_TOML


def test_short_default_run_holds_attitude_to_arcseconds():
    res = gnc.run(short_scenario())
    m = res["summary"]["metrics"]
    assert m["settle_after_s"] == 200.0
    assert m["att_err_rms_arcsec"] < 3.0
    assert m["att_err_max_arcsec"] < 10.0
    assert res["summary"]["sim_time_s"] == 300.0
    assert res["summary"]["mcap_path"] is None

    series = res["series"]
    assert set(series) == set(SERIES)
    n = len(series["t_s"])
    assert n == int(300.0 / 0.25) + 1  # log every 0.25 s, both ends included
    for key, tail in SERIES.items():
        assert isinstance(series[key], np.ndarray)
        assert series[key].shape == (n, *tail), key
    assert series["t_s"].dtype == np.float64
    np.testing.assert_allclose(series["t_s"][-1], 300.0)
    np.testing.assert_allclose(np.linalg.norm(series["q_body_eci"], axis=1), 1.0, atol=1e-12)
    # The summary's statistics are those of the series after settling.
    after = series["att_err_angle_arcsec"][series["t_s"] >= 200.0]
    assert np.max(after) <= m["att_err_max_arcsec"] + 1e-9
    # The 3-1-2 angles agree with the total angle at small errors.
    e = series["att_err_euler312_arcsec"][series["t_s"] >= 200.0]
    np.testing.assert_allclose(np.linalg.norm(e, axis=1), after, rtol=1e-3, atol=1e-6)


def test_runs_are_deterministic_and_the_seed_overrides_the_scenario():
    sc = short_scenario(duration_s=60.0, settle_after_s=30.0)
    a = gnc.run(sc)
    b = gnc.run(sc)
    c = gnc.run(sc, seed=7)
    assert a["summary"]["seed"] == 1 and c["summary"]["seed"] == 7
    np.testing.assert_array_equal(a["series"]["q_body_eci"], b["series"]["q_body_eci"])
    assert not np.array_equal(a["series"]["eps_f_rad"], c["series"]["eps_f_rad"])


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda s: s["simulation"].__setitem__("bogus_s", 1.0), "simulation.bogus_s"),
        (lambda s: s.__setitem__("extra_table", {}), "extra_table"),
        (lambda s: s["fsw"]["k_per_s2"].__setitem__(1, -1.0), "fsw.k_per_s2[1]"),
        (lambda s: s["sensors"].__setitem__("t_q_s", 0.0), "sensors.t_q_s"),
        (lambda s: s["orbit"].__setitem__("altitude_km", 50.0), "orbit.altitude_km"),
        (lambda s: s["fsw"].__setitem__("t_u_s", 0.3), "fsw.t_u_s"),
        (lambda s: s["fsw"]["tau1_s"].__setitem__(0, "fast"), "fsw.tau1_s"),
        (lambda s: s["simulation"].pop("duration_s"), "simulation"),
        (lambda s: s["orbit"].__setitem__("raan_deg", math.nan), "orbit.raan_deg"),
        (lambda s: s["metrics"].__setitem__("settle_after_s", 400.0), "metrics.settle_after_s"),
        (lambda s: s["initial_attitude"].__setitem__("axis_body", {1, 2, 3}), "initial_attitude.axis_body"),
    ],
)
def test_bad_scenario_dict_raises_value_error_naming_the_field(edit, field):
    sc = short_scenario()
    edit(sc)
    with pytest.raises(ValueError) as info:
        gnc.run(sc)
    msg = str(info.value)
    assert f"`{field}`" in msg, msg


def test_unknown_key_message_lists_the_allowed_keys():
    sc = short_scenario()
    sc["simulation"]["durration_s"] = 1.0
    with pytest.raises(ValueError, match=r"unknown field `durration_s`.*`duration_s`"):
        gnc.run(sc)


def test_bad_seed_and_bad_scenario_type():
    with pytest.raises(ValueError, match="`seed`"):
        gnc.run(short_scenario(), seed=-1)
    with pytest.raises(TypeError):
        gnc.run(42)


def test_numpy_values_in_the_dict_are_accepted():
    sc = short_scenario(duration_s=10.0, settle_after_s=5.0)
    sc["spacecraft"]["inertia_kg_m2"] = np.diag([1200.0, 1000.0, 800.0])
    sc["simulation"]["duration_s"] = np.float64(10.0)
    sc["simulation"]["seed"] = np.int64(3)
    res = gnc.run(sc)
    assert res["summary"]["seed"] == 3 and len(res["series"]["t_s"]) == 41


def test_run_file_and_located_toml_errors(tmp_path):
    text = gnc.DEFAULT_SCENARIO_TOML.replace("duration_s = 900.0", "duration_s = 60.0").replace(
        "settle_after_s = 300.0", "settle_after_s = 30.0"
    )
    good = tmp_path / "short.toml"
    good.write_text(text, encoding="utf-8")
    res = gnc.run(good)  # a pathlib.Path
    assert res["summary"]["sim_time_s"] == 60.0
    assert len(res["series"]["t_s"]) == 241
    assert gnc.run(str(good), seed=5)["summary"]["seed"] == 5
    assert gnc.load_scenario(good)["simulation"]["duration_s"] == 60.0

    lines = text.splitlines()
    line_no = next(i for i, l in enumerate(lines, 1) if l.startswith("k_per_s2"))
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("k_per_s2 = [0.0506, 0.0506, 0.0506]", "k_per_s2 = [0.0506, -1.0, 0.0506]"))
    with pytest.raises(ValueError) as info:
        gnc.run(bad)
    msg = str(info.value)
    assert str(bad) in msg and f":{line_no}:" in msg and "`fsw.k_per_s2[1]`" in msg, msg

    with pytest.raises(ValueError, match="cannot read"):
        gnc.run(tmp_path / "missing.toml")


def test_out_dir_writes_mcap_and_summary(logged_run):
    res, out = logged_run
    mcap_path = out / "run.mcap"
    assert mcap_path.is_file() and mcap_path.stat().st_size > 0
    assert (out / "summary.json").is_file()
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk == res["summary"]
    assert Path(res["summary"]["mcap_path"]) == mcap_path


def test_read_mcap_returns_the_four_topics_as_arrays(logged_run):
    pytest.importorskip("mcap")
    res, out = logged_run
    topics = gnc.read_mcap(out / "run.mcap")
    assert TOPICS <= set(topics)
    n = len(res["series"]["t_s"])
    for topic in TOPICS:
        fields = topics[topic]
        assert fields["t_s"].shape == (n,), topic
        np.testing.assert_array_equal(fields["t_s"], res["series"]["t_s"])
    truth = topics["/truth/state"]
    assert truth["q_body_eci"].shape == (n, 4) and truth["r_eci_m"].shape == (n, 3)
    np.testing.assert_array_equal(truth["att_err_angle_arcsec"], res["series"]["att_err_angle_arcsec"])
    np.testing.assert_array_equal(truth["q_body_eci"], res["series"]["q_body_eci"])
    fsw = topics["/fsw/telemetry"]
    assert fsw["control_frame"].dtype == bool and fsw["frame"].dtype == np.int64
    np.testing.assert_array_equal(fsw["status"], res["series"]["status"])
    np.testing.assert_array_equal(fsw["eps_f_rad"], res["series"]["eps_f_rad"])
    np.testing.assert_array_equal(
        topics["/actuator/state"]["torque_cmd_body_nm"], res["series"]["torque_cmd_body_nm"]
    )
    assert res["summary"]["messages_logged"] == sum(len(f["t_s"]) for f in topics.values())


def test_mcap_schemas_are_json_schemas_matching_the_fields(logged_run):
    pytest.importorskip("mcap")
    res, out = logged_run
    schemas = gnc.mcap_schemas(str(out / "run.mcap"))
    topics = gnc.read_mcap(out / "run.mcap")
    assert set(schemas) == set(topics) and TOPICS <= set(schemas)
    names = {t: s["name"] for t, s in schemas.items()}
    assert {t: names[t] for t in TOPICS} == {
        "/truth/state": "gnc.TruthState",
        "/sensor/packet": "gnc.SensorPacket",
        "/fsw/telemetry": "gnc.FswTelemetry",
        "/actuator/state": "gnc.ActuatorState",
    }
    for topic, info in schemas.items():
        assert info["encoding"] == "jsonschema"
        assert info["message_encoding"] == "json"
        assert info["message_count"] == len(topics[topic]["t_s"])
        assert set(info["schema"]["properties"]) == set(topics[topic])


def test_plot_writes_png_from_a_result_and_from_an_mcap(logged_run, tmp_path):
    pytest.importorskip("matplotlib")
    from gnc.plot import attitude_error_series, plot_attitude_error

    res, out = logged_run
    png = plot_attitude_error(res, tmp_path / "fig" / "err.png", title="short hold")
    data = Path(png).read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 10_000

    pytest.importorskip("mcap")
    png2 = plot_attitude_error(out / "run.mcap", str(tmp_path / "err_mcap.png"))
    assert Path(png2).read_bytes()[:8] == PNG_MAGIC
    t, e, a, info = attitude_error_series(out / "run.mcap")
    assert info["scenario"] == "eo_attitude_hold"  # from summary.json beside run.mcap
    assert info["metrics"] == res["summary"]["metrics"]
    np.testing.assert_array_equal(a, res["series"]["att_err_angle_arcsec"])
    assert e.shape == (len(t), 3)
    with pytest.raises(ValueError, match="att_err"):
        plot_attitude_error({"series": {"t_s": np.zeros(3)}}, tmp_path / "x.png")


@pytest.mark.skipif(not hasattr(signal, "setitimer"), reason="needs POSIX interval timers")
def test_keyboard_interrupt_stops_a_long_run_cleanly(tmp_path):
    """The run releases the GIL and still reacts to Ctrl-C (SIGINT-like handler)."""

    def handler(signum, frame):
        raise KeyboardInterrupt

    sc = short_scenario(duration_s=1.0e6, settle_after_s=10.0)  # minutes of work
    sc["simulation"]["log_every_s"] = 5.0  # keep the partial log small
    old = signal.signal(signal.SIGALRM, handler)
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        start = time.monotonic()
        with pytest.raises(KeyboardInterrupt):
            gnc.run(sc, out_dir=tmp_path)
        assert time.monotonic() - start < 5.0
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    # The stopped run closed its log: it is a complete, readable MCAP file.
    if _has_mcap():
        topics = gnc.read_mcap(tmp_path / "run.mcap")
        assert TOPICS <= set(topics) and len(topics["/truth/state"]["t_s"]) > 0


def _has_mcap():
    try:
        import mcap  # noqa: F401
    except ImportError:
        return False
    return True


def test_gil_is_released_during_a_run():
    """A Python thread keeps running while the simulation runs."""
    import threading

    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    th = threading.Thread(target=ticker)
    th.start()
    try:
        start = time.monotonic()
        gnc.run(short_scenario(duration_s=3000.0, settle_after_s=100.0))
        elapsed = time.monotonic() - start
    finally:
        stop.set()
        th.join()
    during = [t for t in ticks if start <= t <= start + elapsed]
    # Without the release the ticker would be frozen for the whole run.
    assert elapsed < 0.05 or len(during) >= 5


def test_default_scenario_is_a_fresh_copy():
    a = gnc.default_scenario()
    b = copy.deepcopy(a)
    a["simulation"]["duration_s"] = 1.0
    assert gnc.default_scenario() == b
