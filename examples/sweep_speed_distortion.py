"""Speed × bore distortion: a what-if study of the flexible ring, run on a
dask cluster and plotted with matplotlib.

    pip install . "dask[distributed]" pandas matplotlib
    python examples/sweep_speed_distortion.py                 # a local 2-worker cluster
    python examples/sweep_speed_distortion.py --scheduler tcp://host:8786
    python examples/sweep_speed_distortion.py --quick         # 2 × 2 cases (CI)

The motored CRF450R preset with the flexible ring, its bore made
out of round in order 2 (phase 0°, the same at every height) by 0 … 10 µm,
at 1500 … 3500 rpm. Writes DIR/sweep.csv and DIR/speed_distortion.png:
friction power and minimum film against speed, one line per amplitude.
"""

import argparse
import os
import time

import ringlab

HERE = os.path.dirname(os.path.abspath(__file__))
PRESET = os.path.join(HERE, "..", "presets", "crf450r_motored.toml")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scheduler", help="address of a running dask scheduler (default: a local cluster)")
    ap.add_argument("--workers", type=int, default=2, help="workers of the local cluster")
    ap.add_argument("--quick", action="store_true", help="2 speeds × 2 amplitudes")
    ap.add_argument("--out", default="out/speed-distortion", help="output directory")
    a = ap.parse_args()

    speeds = [1500, 3500] if a.quick else [1500, 2000, 2500, 3000, 3500]
    amplitudes = [0.0, 6.0] if a.quick else [0.0, 2.5, 5.0, 7.5, 10.0]
    vary = {
        "engine.speed_rpm": speeds,
        "liner.out_of_round_amplitudes_um": [[x] for x in amplitudes],
    }
    fixed = {
        "model.kind": "flexible",
        "liner.out_of_round_orders": [2],
        "liner.out_of_round_phases_deg": [0],
    }

    from distributed import Client, LocalCluster

    t0 = time.time()
    if a.scheduler:
        client = Client(a.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        df = ringlab.sweep(PRESET, vary=vary, set=fixed, client=client)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(f"{len(df)} cases in {time.time() - t0:.1f} s")

    df["order2_um"] = [x[0] for x in df["liner.out_of_round_amplitudes_um"]]
    os.makedirs(a.out, exist_ok=True)
    df.to_csv(os.path.join(a.out, "sweep.csv"), index=False)
    print(df[["engine.speed_rpm", "order2_um", "mean_power_friction_W", "min_h_um"]].to_string(index=False))

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no figure (pip install matplotlib)")
        return
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for amp, g in df.groupby("order2_um"):
        ax1.plot(g["engine.speed_rpm"], g["mean_power_friction_W"], marker="o", label=f"order 2: {amp:g} µm")
        ax2.plot(g["engine.speed_rpm"], g["min_h_um"], marker="o", label=f"order 2: {amp:g} µm")
    ax1.set(xlabel="engine speed (rpm)", ylabel="mean friction power (W)", title="Friction power")
    ax2.set(xlabel="engine speed (rpm)", ylabel="minimum film (µm)", title="Minimum film")
    ax1.legend()
    ax1.grid(alpha=0.3)
    ax2.grid(alpha=0.3)
    fig.suptitle("Flexible top ring, motored CRF450R: speed × order-2 bore distortion")
    path = os.path.join(a.out, "speed_distortion.png")
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
