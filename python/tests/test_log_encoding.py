"""The CDR run log (``simulation.log_encoding = "cdr"``) through the gnc package.

The reference decoder is Foxglove's ``mcap-ros2-support`` (``mcap_ros2.decoder``), a
public implementation of ROS 2 ``.msg`` + CDR, independent of our writer and of
``gnc.read_mcap``; the same scenario logged as JSON is the second reference.
"""

from pathlib import Path

import numpy as np
import pytest

import gnc

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"


def short(name, duration_s, encoding):
    sc = gnc.load_scenario(SCENARIOS / f"{name}.toml")
    sc["simulation"]["duration_s"] = duration_s
    sc["simulation"]["log_encoding"] = encoding
    sc["simulation"].pop("log_topics", None)
    return sc


@pytest.fixture(scope="module")
def both_logs(tmp_path_factory):
    """eo_orbit_raise to past its first burn start: every topic but /magnetic/state."""
    paths = {}
    for enc in ("json", "cdr"):
        out = tmp_path_factory.mktemp(f"log_{enc}")
        gnc.run(short("eo_orbit_raise", 760.0, enc), out_dir=out)
        paths[enc] = out / "run.mcap"
    return paths


def test_cdr_channels_have_ros2msg_schemas(both_logs):
    schemas = gnc.mcap_schemas(both_logs["cdr"])
    assert "/thrusters/command" in schemas and "/cmg/state" in schemas
    for topic, info in schemas.items():
        assert info["message_encoding"] == "cdr", topic
        assert info["encoding"] == "ros2msg", topic
        assert info["name"].startswith("gnc/msg/"), info["name"]
        assert "float64 t_s" in info["schema"], topic


def test_cdr_and_json_logs_read_the_same(both_logs):
    js = gnc.read_mcap(both_logs["json"])
    cd = gnc.read_mcap(both_logs["cdr"])
    assert sorted(js) == sorted(cd)
    for topic, cols in js.items():
        assert sorted(cols) == sorted(cd[topic]), topic
        for k, a in cols.items():
            b = cd[topic][k]
            assert a.shape == b.shape and a.dtype == b.dtype, (topic, k, a.dtype, b.dtype)
            if a.dtype == np.float64:
                # JSON text round trip: shortest repr, parsed back by Python exactly.
                np.testing.assert_array_equal(a, b, err_msg=f"{topic} {k}")
            else:
                assert np.array_equal(a, b), (topic, k)


def test_reference_ros2_decoder_agrees(both_logs):
    mcap_ros2_decoder = pytest.importorskip("mcap_ros2.decoder")
    from mcap.reader import make_reader

    ours = gnc.read_mcap(both_logs["cdr"])
    seen = {}
    with open(both_logs["cdr"], "rb") as f:
        reader = make_reader(f, decoder_factories=[mcap_ros2_decoder.DecoderFactory()])
        for _, channel, _, msg in reader.iter_decoded_messages(log_time_order=True):
            i = seen.get(channel.topic, 0)
            seen[channel.topic] = i + 1
            cols = ours[channel.topic]
            for k, col in cols.items():
                ref = getattr(msg, k)
                got = col[i]
                if isinstance(ref, (list, tuple)):
                    np.testing.assert_array_equal(np.asarray(ref, dtype=col.dtype), got)
                elif col.dtype == np.float64:
                    assert (np.isnan(ref) and np.isnan(got)) or ref == got, (channel.topic, k)
                else:
                    assert ref == got, (channel.topic, k, ref, got)
    assert seen == {t: len(c["t_s"]) for t, c in ours.items()}


def test_a_truncated_message_is_a_clear_error():
    from gnc import _cdr

    schema = "float64 t_s\nuint8 k\nfloat64[3] v\n"
    good = _cdr.CDR_HEADER_LE + np.array([1.5]).tobytes() + b"\x07" + b"\0" * 7
    good += np.array([1.0, np.nan, -2.0]).tobytes()
    cols = _cdr.decode_channel(schema, [good, good])
    assert cols["t_s"].tolist() == [1.5, 1.5]
    assert cols["k"].tolist() == [7, 7] and cols["k"].dtype == np.int64
    assert np.isnan(cols["v"][1, 1]) and cols["v"].shape == (2, 3)
    with pytest.raises(ValueError, match="schema gives 44 bytes"):
        _cdr.decode_channel(schema, [good, good[:-1]])
    # Not a flat fixed-size schema: left to other readers.
    assert _cdr.decode_channel("string s\n", [good]) is None


def test_uncompressed_chunks_read_the_same(both_logs, tmp_path):
    sc = short("eo_orbit_raise", 760.0, "cdr")
    sc["simulation"]["log_compression"] = "none"
    gnc.run(sc, out_dir=tmp_path)
    plain = gnc.read_mcap(tmp_path / "run.mcap")
    zstd = gnc.read_mcap(both_logs["cdr"])
    assert sorted(plain) == sorted(zstd)
    for topic, cols in zstd.items():
        for k, a in cols.items():
            np.testing.assert_array_equal(plain[topic][k], a, err_msg=f"{topic} {k}")
    assert (tmp_path / "run.mcap").stat().st_size > both_logs["cdr"].stat().st_size
