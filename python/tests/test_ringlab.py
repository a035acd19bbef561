"""The Python package against the command line (docs: README "Python").

Needs the `ringlab` binary of the same checkout (RINGLAB_BIN, default
target/release/ringlab, which `cargo test --release` builds) and the test
extras (pytest, pandas, dask[distributed]).
"""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import ringlab

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MOTORED = os.path.join(ROOT, "presets", "crf450r_motored.toml")
DISTORTED = os.path.join(ROOT, "presets", "crf450r_motored_distorted.toml")
BIN = os.environ.get("RINGLAB_BIN", os.path.join(ROOT, "target", "release", "ringlab"))


def cli(*args):
    if not os.path.exists(BIN):
        pytest.fail(f"the ringlab binary {BIN} is missing: build it (cargo build --release) or set RINGLAB_BIN")
    return subprocess.run([BIN, *args], capture_output=True, text=True)


def close(a, b, rel):
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)
    return a == b


@pytest.mark.parametrize("model", ["rigid", "flexible", "blowby"])
def test_run_matches_the_cli_summary(tmp_path, model):
    out = tmp_path / "run"
    p = cli("run", MOTORED, "--model", model, "--set", "engine.speed_rpm=2500", "--out", str(out), "--quiet")
    assert p.returncode == 0, p.stderr
    want = json.loads((out / "summary.json").read_text())
    got = ringlab.run(MOTORED, model=model, set={"engine.speed_rpm": 2500}).summary
    assert set(got) == set(want)
    for k in want:
        if k == "wall_time_s":
            continue
        # The same solver on the same input: equal to round-off (1e-9).
        assert close(got[k], want[k], 1e-9), (k, got[k], want[k])


def test_cycle_columns_are_cycle_csv(tmp_path):
    out = tmp_path / "run"
    assert cli("run", MOTORED, "--out", str(out), "--quiet").returncode == 0
    with open(out / "cycle.csv") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    r = ringlab.run(MOTORED)
    assert list(r.cycle) == header
    for i, h in enumerate(header):
        # cycle.csv holds 7 significant figures; the arrays full precision.
        np.testing.assert_allclose(r.cycle[h], data[:, i], rtol=1e-6, atol=0, equal_nan=True, err_msg=h)
    df = r.to_pandas()
    assert list(df.columns) == header and len(df) == len(data)


@pytest.mark.parametrize(
    "args, kwargs",
    [
        (["--set", "engine.speed_rpm=-5"], {"set": {"engine.speed_rpm": -5}}),
        (["--set", "ring.no_such_key=1"], {"set": ["ring.no_such_key=1"]}),
        (["--model", "stiff"], {"model": "stiff"}),
    ],
)
def test_errors_carry_the_cli_message(tmp_path, args, kwargs):
    p = cli("run", MOTORED, *args, "--out", str(tmp_path / "x"))
    assert p.returncode != 0
    message = p.stderr.strip().splitlines()[-1]
    assert message.startswith("error: ")
    with pytest.raises(ringlab.RinglabError) as e:
        ringlab.run(MOTORED, **kwargs)
    assert str(e.value) == message[len("error: "):]


def test_missing_preset_file():
    with pytest.raises(ringlab.RinglabError, match="no_such.toml"):
        ringlab.run("no_such.toml")


def test_preset_dict_round_trip():
    d = ringlab.load_preset(MOTORED)
    assert d["engine"]["speed_rpm"] == 2000
    d["engine"]["speed_rpm"] = 3000
    a = ringlab.run(d).summary
    b = ringlab.run(MOTORED, set={"engine.speed_rpm": 3000}).summary
    assert close(a["mean_power_friction_W"], b["mean_power_friction_W"], 1e-12)
    d["engine"]["speed_rpm"] = -1
    with pytest.raises(ringlab.RinglabError, match="speed_rpm"):
        ringlab.run(d)


def test_fields_modes_and_conform():
    r = ringlab.run(MOTORED, model="flexible", fields=[0.0, 90.0])
    f = r.fields(90.0)
    assert set(np.unique(f["crank_deg"])) == {90.0}
    assert f["h_um"].min() > 0
    m = ringlab.modes(MOTORED, count=4)
    assert m.radial.shape == (len(m.kind), len(m.theta_deg))
    flex = m.frequency_hz[[k == "flexible" for k in m.kind]]
    assert len(flex) == 4 and np.all(np.diff(flex) > 0)
    c = ringlab.conform(DISTORTED)
    assert 0 < c.summary["contact_fraction"] <= 1
    assert "gap_um" in c.table


def test_sweep_in_process_matches_the_cli_sweep(tmp_path):
    out = tmp_path / "sw"
    p = cli("sweep", MOTORED, "--vary", "engine.speed_rpm=1500,2500", "--vary", "model.kind=rigid,flexible", "--out", str(out))
    assert p.returncode == 0, p.stderr
    with open(out / "sweep.csv") as f:
        want = list(csv.DictReader(f))
    df = ringlab.sweep(MOTORED, vary={"engine.speed_rpm": [1500, 2500], "model.kind": ["rigid", "flexible"]})
    assert list(df.columns) == list(want[0].keys())
    assert len(df) == len(want)
    for (_, row), w in zip(df.iterrows(), want):
        assert row["model.kind"] == w["model.kind"]
        for c in df.columns:
            if c in ("model.kind", "wall_time_s"):
                continue
            # sweep.csv holds 7 significant figures.
            assert close(float(row[c]), float(w[c]), 2e-6), (c, row[c], w[c])
    assert math.isnan(df["mean_power_gas_W"][0])  # rigid: no gas model


def test_sweep_on_a_dask_cluster_with_two_workers():
    distributed = pytest.importorskip("distributed")
    vary = {"engine.speed_rpm": [1500, 2000, 2500], "model.kind": ["rigid", "flexible"]}
    local = ringlab.sweep(MOTORED, vary=vary)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            remote = ringlab.sweep(MOTORED, vary=vary, client=client)
            # Both workers took cases.
            assert len(client.scheduler_info()["workers"]) == 2
    assert list(remote.columns) == list(local.columns)
    cols = [c for c in local.columns if c not in ("model.kind", "wall_time_s")]
    np.testing.assert_allclose(remote[cols].to_numpy(float), local[cols].to_numpy(float), rtol=1e-9)
    assert list(remote["model.kind"]) == list(local["model.kind"])


def test_a_run_releases_the_gil_and_stops_on_ctrl_c():
    import _thread
    import threading
    import time

    # While a run solves, other Python threads run (the GIL is released).
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.005)

    t = threading.Thread(target=tick)
    t.start()
    try:
        ringlab.run(DISTORTED, model="flexible", set={"numerics.max_cycles": 2})
    finally:
        done.set()
        t.join()
    assert len(ticks) > 20, f"{len(ticks)} ticks during the run"

    # Ctrl-C (a SIGINT delivered to the main thread) stops a long run: 50
    # cycles, minutes uninterrupted (a tolerance of 1e-300 is never met;
    # with 1e-12 the cycle was periodic after 3 cycles, 2.5 s).
    # Python's own SIGINT handler is installed for the test: a Python
    # started with SIGINT ignored (a background job of a non-interactive
    # shell, `nohup ... &`) keeps it ignored, and then interrupt_main does
    # nothing and the run goes on to its end (which is how CI once saw it
    # end without the interrupt).
    import signal

    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        timer = threading.Timer(0.3, _thread.interrupt_main)
        timer.start()
        t0 = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            ringlab.run(DISTORTED, model="flexible", set={"numerics.max_cycles": 50, "numerics.periodicity_tol": 1e-300})
        timer.cancel()
        # Between slices of 50 steps: well within a second of the interrupt.
        assert time.perf_counter() - t0 < 3.0
    finally:
        signal.signal(signal.SIGINT, previous)
