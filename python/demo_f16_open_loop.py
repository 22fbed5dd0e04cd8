"""The F-16 demo: a trimmed level flight of 60 s, a trimmed coordinated turn and an elevator
doublet at xcg 0.30, flown with fmpy from dist/F16.fmu; CSV and PNG files under out/."""

import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flightfmu.f16 import doublet, fly  # noqa: E402
from flightfmu.plots import plt, save_csv, time_panels as plot  # noqa: E402

DEG = 180.0 / math.pi


def main(args=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--dist", default="dist")
    parser.add_argument("--out", default="out")
    args = parser.parse_args(args)
    os.makedirs(args.out, exist_ok=True)
    fmu = os.path.join(args.dist, "F16.fmu")
    written = []

    rows, trim = fly(fmu, stop_time=60.0)
    csv, png = os.path.join(args.out, "f16_trimmed.csv"), os.path.join(args.out, "f16_trimmed.png")
    save_csv(csv, rows)
    dh, dvt = rows["h"][-1] - rows["h"][0], rows["vt"][-1] - rows["vt"][0]
    plot(png, rows, f"F-16 trimmed at 153 m/s, sea level, xcg 0.35: 60 s with the trim inputs (Δh {dh:.2e} m, ΔV {dvt:.2e} m/s)", [
        ("altitude [m]", [("h", 1.0, "b-")]),
        ("airspeed [m/s]", [("vt", 1.0, "b-")]),
        ("angles [deg]", [("alpha", DEG, "b-"), ("theta", DEG, "r--")]),
        ("elevator [deg]", [("elevator", DEG, "b-")]),
    ])
    written += [csv, png]
    print(f"trimmed flight: throttle {trim['trim_throttle']:.4f}, elevator {trim['trim_elevator'] * DEG:.4f} deg; "
          f"after 60 s altitude changed {dh:.3e} m, airspeed {dvt:.3e} m/s")

    rows, trim = fly(fmu, parameters={"trim_mode": 2, "trim_turn_rate": 0.05}, stop_time=60.0)
    csv, png = os.path.join(args.out, "f16_turn.csv"), os.path.join(args.out, "f16_turn.png")
    save_csv(csv, rows)
    fig, (track, angles) = plt.subplots(1, 2, figsize=(12, 5))
    track.plot(rows["pos_e"], rows["pos_n"], "b-")
    track.plot(rows["pos_e"][0], rows["pos_n"][0], "go", label="start")
    track.set_xlabel("east [m]")
    track.set_ylabel("north [m]")
    track.set_aspect("equal")
    track.grid(True, alpha=0.3)
    track.legend()
    track.set_title("ground track")
    for name, style in [("phi", "b-"), ("psi", "r-"), ("alpha", "g-"), ("beta", "k-")]:
        angles.plot(rows["time"], rows[name] * DEG, style, label=name)
    angles.set_xlabel("time [s]")
    angles.set_ylabel("[deg]")
    angles.grid(True, alpha=0.3)
    angles.legend()
    fig.suptitle("F-16 trimmed in a coordinated turn at 0.05 rad/s (2.9°/s), 153 m/s, sea level, xcg 0.35: 60 s open loop")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    written += [csv, png]
    print(f"coordinated turn: bank {rows['phi'][0] * DEG:.2f} deg, heading after 60 s {rows['psi'][-1] * DEG:.2f} deg "
          f"(expected {0.05 * 60 * DEG:.2f}), altitude change {rows['h'][-1] - rows['h'][0]:.2e} m")

    rows, trim = fly(fmu, parameters={"xcg": 0.30}, stop_time=20.0, elevator=doublet)
    csv, png = os.path.join(args.out, "f16_doublet.csv"), os.path.join(args.out, "f16_doublet.png")
    save_csv(csv, rows)
    plot(png, rows, "F-16 elevator doublet (±2° for 1 s each) at xcg 0.30, 153 m/s, sea level", [
        ("elevator [deg]", [("elevator_cmd", DEG, "k--"), ("elevator", DEG, "b-")]),
        ("alpha [deg]", [("alpha", DEG, "b-")]),
        ("q [deg/s]", [("q", DEG, "b-")]),
        ("nz [g]", [("nz", 1.0, "b-")]),
        ("theta [deg]", [("theta", DEG, "b-")]),
        ("altitude [m]", [("h", 1.0, "b-")]),
        ("airspeed [m/s]", [("vt", 1.0, "b-")]),
    ])
    written += [csv, png]
    i = np.argmax(np.abs(rows["nz"] - 1.0))
    print(f"doublet: largest load factor change {rows['nz'][i] - 1.0:+.2f} g at t = {rows['time'][i]:.2f} s, "
          f"alpha from {rows['alpha'].min() * DEG:.2f} to {rows['alpha'].max() * DEG:.2f} deg")
    print("wrote:\n  " + "\n  ".join(os.path.abspath(p) for p in written))


if __name__ == "__main__":
    main()
