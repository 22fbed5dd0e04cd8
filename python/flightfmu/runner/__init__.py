"""Runs a system of FMI 2.0 and FMI 3.0 Co-Simulation FMUs (either, or a mix) described by an
SSP 1.0 file, with fmpy.

Command line::

    python -m flightfmu.runner SYSTEM.ssp [--stop 60] [--step 0.01] [--start 0]
        [--algorithm gauss-seidel|jacobi] [--set comp.var=value ...]
        [--record comp.var,...] [--out results.csv] [--quiet] [--engine python|native|auto]
        [--real-time [FACTOR]] [--replay flight.html] [--acmi flight.acmi]

(``--real-time``: simulated time held to the wall clock times FACTOR, :mod:`.pacing`, with the
Python engine; ``--replay``, ``--acmi``: the run's 3-D replay page and Tacview file,
:mod:`flightfmu.replay`.)

Python::

    from flightfmu.runner import run
    rows = run("dist/F16OpenLoop.ssp", stop=60.0, step=0.01, algorithm="jacobi",
               overrides={"Wind.step_speed": 20.0})
    rows["time"], rows["F16.vt"]          # a numpy structured array

    with System("dist/F16OpenLoop.ssp", keep_libraries=True) as system:   # many runs, unpacked once
        for speed in (10.0, 20.0):
            rows = system.run(stop=60.0, step=0.01, overrides={"Wind.step_speed": speed})

Any SSP whose system is a flat set of FMU components (ours or other vendors') runs: the
SystemStructure.ssd (or another .ssd given as the path, or an unpacked SSP directory) with
its components (``source`` relative to the SSD), connections between their variables (with an
optional ``ssc:LinearTransformation``), parameter bindings (inline ``ssv:ParameterSet`` or
``.ssv`` files, with ``prefix``; on the components and on the system with ``Component.var``
names) and the default experiment (``startTime``, ``stopTime``, and the step size of the
``com.opensimulationplatform`` annotation, as libcosim reads it). Not supported, and refused
with a message: nested systems, parameter mappings, FMI 1.0 and Model Exchange-only FMUs, and
FMI 3.0 variables other than Float64, Int32, Boolean and String (arrays, clocks, ...).

The parts, one module each: :mod:`.ssd` reads the SSD, :mod:`.component` wraps one FMU
instance (FMI 2.0 or 3.0 behind one interface), :mod:`.master` wires, orders and steps the
components (its docstring states the master algorithm exactly), :mod:`.exchange` keeps the values exchanged in the steps in arrays
and makes the FMI calls of the steps, :mod:`.recorder` keeps the results, :mod:`.progress` draws the
progress bar, :mod:`.pacing` holds a run to the clock, :mod:`.simulation` runs an SSP with them, :mod:`.cli` is
the command line; :mod:`.native` flies the same master loop in Rust (``engine="native"``: the same calls
and bytes, docs/engine.md; FMI 2.0 only).
"""

from .cli import main
from .errors import RunError, RunWarning
from .master import ALGORITHMS, signal_flow_order
from .recorder import write_csv
from .simulation import System, run
from .ssd import read_ssd

__all__ = ["ALGORITHMS", "RunError", "RunWarning", "System", "main", "read_ssd", "run", "signal_flow_order",
           "write_csv"]
