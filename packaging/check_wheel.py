"""The installed wheel tried as a user would (``cargo xtask test`` runs it): in a fresh virtual
environment outside the repository, with no cargo or rustc on PATH, after
``pip install flightfmu-*.whl``. Prints each check and exits non-zero on the first failure.

    python check_wheel.py --version 0.2.0 --reference F16PaperPath.csv --work DIR
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
from importlib.metadata import metadata


def sh(*args: str) -> str:
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"FAILED: {' '.join(args)} exited with {done.returncode}\n{done.stdout}\n{done.stderr}")
    return done.stdout


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--version", required=True)
    parser.add_argument("--reference", required=True, help="the repository runner's CSV of F16PaperPath")
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    os.chdir(args.work)
    for tool in ("cargo", "rustc"):
        if shutil.which(tool):
            sys.exit(f"FAILED: {tool} is on PATH ({shutil.which(tool)}): the check must run without Rust")
    import flightfmu

    if not flightfmu.__file__.startswith(sys.prefix):
        sys.exit(f"FAILED: flightfmu imported from {flightfmu.__file__}, not from the environment {sys.prefix}")

    version = sh("flightfmu", "--version").strip()
    if version != f"flightfmu {args.version}":
        sys.exit(f"FAILED: flightfmu --version printed {version!r}, expected 'flightfmu {args.version}'")
    print(f"ok  flightfmu --version: {version}")

    listing = sh("flightfmu", "fmus")
    for name in ("F16", "DuctedFan", "FixedWingGuidance", "FixedWingAutopilot", "Sensors", "Wind", "VtolGuidance",
                 "VtolAttitude", "F16PaperPath", "DuctedFanMission"):
        if not re.search(rf"^{name}\s", listing, re.M):
            sys.exit(f"FAILED: flightfmu fmus does not list {name}:\n{listing}")
    print(f"ok  flightfmu fmus: {len(listing.splitlines())} archives, e.g.\n    " +
          "\n    ".join(listing.splitlines()[:2]))

    from fmpy import read_model_description, simulate_fmu

    fmi3 = os.path.join(os.path.dirname(flightfmu.__file__), "bundled", "fmi3")
    for name in ("F16", "DuctedFan", "FixedWingGuidance", "FixedWingAutopilot", "Sensors", "Wind", "VtolGuidance",
                 "VtolAttitude"):
        path = os.path.join(fmi3, f"{name}.fmu")
        if not os.path.exists(path) or read_model_description(path).fmiVersion != "3.0":
            sys.exit(f"FAILED: the wheel has no FMI 3.0 {name}.fmu in {fmi3}")
    wind = simulate_fmu(os.path.join(fmi3, "Wind.fmu"), stop_time=1.0)
    print(f"ok  the FMI 3.0 archives in bundled/fmi3: 8 FMUs, fmpy simulated Wind.fmu to t = {wind['time'][-1]}")

    sh("flightfmu", "run", "F16PaperPath", "--quiet", "--out", "F16PaperPath.csv")
    if open("F16PaperPath.csv", "rb").read() != open(args.reference, "rb").read():
        sys.exit("FAILED: flightfmu run F16PaperPath differs from the repository runner's result")
    print(f"ok  flightfmu run F16PaperPath: {os.path.getsize('F16PaperPath.csv')} bytes, "
          "identical to the repository runner's")

    out = sh("flightfmu", "campaign", "f16_paper_path", "--runs", "4", "--workers", "1", "--out", "campaign",
             "--no-figures", "--quiet")
    rows = open(os.path.join("campaign", "runs.csv")).read().splitlines()
    if len(rows) != 5:
        sys.exit(f"FAILED: the 4-run campaign wrote {len(rows) - 1} runs:\n{out}")
    print(f"ok  flightfmu campaign f16_paper_path --runs 4: {out.strip()}")

    sh("flightfmu", "linearize", "F16", "--out", "lin.json")
    model = json.load(open("lin.json"))
    if len(model["A"]) != len(model["states"]) or not model["states"]:
        sys.exit("FAILED: flightfmu linearize F16 wrote no linear model")
    print(f"ok  flightfmu linearize F16: {len(model['states'])} states, {len(model['inputs'])} inputs")

    readme = metadata("flightfmu").get_payload() or ""
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    snippet = next((b for b in blocks if '"dist/F16.fmu"' in b), None)
    if snippet is None:
        sys.exit("FAILED: the README (the wheel's description) has no fmpy snippet on \"dist/F16.fmu\"")
    code = "import flightfmu\n" + snippet.replace('"dist/F16.fmu"', 'flightfmu.fmu_path("F16")')
    printed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    if printed.returncode != 0:
        sys.exit(f"FAILED: the README's fmpy snippet on flightfmu.fmu_path(\"F16\"):\n{printed.stderr}")
    print(f"ok  the README's fmpy snippet on flightfmu.fmu_path(\"F16\") printed: {printed.stdout.strip()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
