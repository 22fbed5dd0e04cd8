"""A campaign file (TOML) read and checked: the system, the runs, the dispersions and the
metrics; and the values each run draws from its seed."""

from __future__ import annotations

import ast
import math
import operator
import os
import re
import sys
import zlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..files import problem
from . import metrics as metric_functions

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10 has no tomllib
    import tomli as tomllib


class CampaignError(Exception):
    """What is wrong with a campaign file, named with where it is."""


# The keys of a campaign file and what each is.
KEYS = {
    "description": "a line saying what the campaign flies",
    "system": "the .ssp, relative to the campaign file, else in dist/",
    "runs": "the number of runs",
    "seed": "the base seed, from which every run's seed is derived",
    "stop": "the stop time [s]",
    "step": "the communication step [s]",
    "set": "values set in every run, {\"Component.variable\" = value}",
    "disperse": "the dispersions, {\"Component.variable\" = distribution}",
    "metrics": "the metrics of each run, {name = {function = ..., arguments}}",
    "figures": "the envelope figure: {envelope = kind, worst = metric}",
}

DISTRIBUTIONS = ("uniform = [low, high]", "normal = [mean, std] with an optional truncate = [low, high]",
                 "choice = [value, ...]", "\"seed\" (an integer seed of its own for each run)",
                 "template = \"text with {expressions}\" (of the values dispersed before it and uniform(low, high))")


@dataclass
class Dispersion:
    """One dispersed `target` (Component.variable): `kind` is uniform, normal, choice or seed."""
    target: str
    kind: str
    values: list[Any]
    truncate: tuple[float, float] | None = None

    def draw(self, run_seed: int, drawn: dict[str, Any] | None = None) -> Any:
        """The value of this dispersion in the run of `run_seed` (a template's from the values
        `drawn` before it). Each dispersion has its own stream (the run's seed and a hash of
        its name), so that adding or removing one leaves the others' values as they were."""
        rng = np.random.default_rng([run_seed, zlib.crc32(self.target.encode())])
        if self.kind == "template":
            return fill(self.values[0], drawn or {}, rng)
        if self.kind == "uniform":
            return float(rng.uniform(self.values[0], self.values[1]))
        if self.kind == "normal":
            mean, std = self.values
            while True:
                x = float(rng.normal(mean, std))
                if self.truncate is None or self.truncate[0] <= x <= self.truncate[1]:
                    return x
        if self.kind == "choice":
            return self.values[int(rng.integers(len(self.values)))]
        return int(rng.integers(1, 2 ** 31 - 1))  # seed


@dataclass
class Metric:
    name: str
    function: str
    arguments: dict[str, Any]
    unit: str = ""

    def __call__(self, rows: np.ndarray) -> float:
        return float(metric_functions.METRICS[self.function](rows, **self.arguments))

    def of_part(self, rows: np.ndarray) -> float:
        """Its value from `rows`, the recorded part of a run that failed, when they fix it
        (:func:`.metrics.defined_by_part`); else NaN."""
        if not metric_functions.defined_by_part(self.function, self.arguments, rows):
            return float("nan")
        return self(rows)


@dataclass
class Campaign:
    path: str  # the campaign file
    name: str
    description: str
    system: str  # the .ssp, resolved
    runs: int
    seed: int
    stop: float | None
    step: float | None
    fixed: dict[str, Any] = field(default_factory=dict)
    dispersions: list[Dispersion] = field(default_factory=list)
    metrics: list[Metric] = field(default_factory=list)
    envelope: str | None = None
    worst: str | None = None

    def run_seed(self, run: int) -> int:
        """The seed of run number `run` (0, 1, ...): derived from the base seed alone, so the
        same on any cluster and for any number of runs or workers."""
        return int(np.random.SeedSequence(self.seed, spawn_key=(run,)).generate_state(1, np.uint32)[0])

    def parameters(self, run_seed: int) -> dict[str, Any]:
        """The dispersed values of the run of `run_seed`, by Component.variable: the
        distributions', then the templates' in the file's order (each may use the values
        before it)."""
        drawn = {d.target: d.draw(run_seed) for d in self.dispersions if d.kind != "template"}
        for d in self.dispersions:
            if d.kind == "template":
                drawn[d.target] = d.draw(run_seed, drawn)
        return {d.target: drawn[d.target] for d in self.dispersions}


class TemplateError(ValueError):
    """What is wrong with a template's expression."""


_OPERATORS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
              ast.Pow: operator.pow, ast.USub: operator.neg, ast.UAdd: operator.pos}


def _evaluate(expression: str, names: dict[str, Any], rng) -> float:
    """An arithmetic `expression` (numbers, + - * / **, parentheses, the values `names` by
    Component.variable, uniform(low, high) drawn from `rng`), never Python's eval."""
    def value(node):
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
            return float(node.value)
        if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
            return _OPERATORS[type(node.op)](value(node.left), value(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _OPERATORS:
            return _OPERATORS[type(node.op)](value(node.operand))
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            name = f"{node.value.id}.{node.attr}"
            if name not in names:
                raise TemplateError(f"{name} is not a value dispersed before this one")
            return float(names[name])
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "uniform"
                and len(node.args) == 2 and not node.keywords):
            low, high = value(node.args[0]), value(node.args[1])
            return float(rng.uniform(low, high))
        raise TemplateError(f"{ast.unparse(node)!r}: a template holds numbers, + - * / ** and parentheses, "
                            "Component.variable values dispersed before it and uniform(low, high)")
    try:
        tree = ast.parse(expression.strip(), mode="eval")
    except SyntaxError:
        raise TemplateError(f"{expression!r} is not an arithmetic expression") from None
    return value(tree.body)


def fill(template: str, names: dict[str, Any], rng) -> Any:
    """The template's text with each {expression} replaced by its value (:func:`_evaluate`);
    a template that is one {expression} alone is that number."""
    parts = re.split(r"\{([^{}]*)\}", template)
    if len(parts) == 3 and not parts[0].strip() and not parts[2].strip():
        return _evaluate(parts[1], names, rng)
    return "".join(text if i % 2 == 0 else f"{_evaluate(text, names, rng):.6g}" for i, text in enumerate(parts))


def load(path: str, dist: str = "dist") -> Campaign:
    """Reads and checks the campaign file `path`; the system is looked for beside it, then in
    `dist`. Raises CampaignError naming the file and the key."""
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except OSError as e:
        raise CampaignError(f"{path}: {e.strerror}") from None
    except tomllib.TOMLDecodeError as e:
        raise CampaignError(f"{path}: not valid TOML: {e}") from None
    except UnicodeDecodeError:
        raise CampaignError(f"{path} is not a text file: expected a campaign file (TOML)") from None
    where = os.path.basename(path)

    def fail(message: str):
        raise CampaignError(f"{where}: {message}")

    unknown = [k for k in data if k not in KEYS]
    if unknown:
        fail(f"unknown key {unknown[0]!r}; the keys are: " + "; ".join(f"{k} ({v})" for k, v in KEYS.items()))
    for key in ("system", "runs", "seed"):
        if key not in data:
            fail(f"{key} is missing ({KEYS[key]})")
    system = data["system"]
    if not isinstance(system, str) or not system:
        fail("system must be the name of an .ssp file")
    runs, seed = data["runs"], data["seed"]
    if not isinstance(runs, int) or isinstance(runs, bool) or runs < 1:
        fail(f"runs = {runs!r}: must be a whole number of at least 1")
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        fail(f"seed = {seed!r}: must be a whole number of at least 0")
    stop, step = (_time(data, key, fail) for key in ("stop", "step"))
    campaign = Campaign(path=os.path.abspath(path), name=os.path.splitext(where)[0],
                        description=str(data.get("description", "")), system=_find_system(path, system, dist, fail),
                        runs=runs, seed=seed, stop=stop, step=step)
    campaign.fixed = {_target(t, "set", fail): v for t, v in _table(data, "set", fail).items()}
    campaign.dispersions = [_dispersion(t, d, fail) for t, d in _table(data, "disperse", fail).items()]
    both = sorted(set(campaign.fixed) & {d.target for d in campaign.dispersions})
    if both:
        fail(f"{both[0]} is both set and dispersed")
    campaign.metrics = [_metric(n, m, fail) for n, m in _table(data, "metrics", fail).items()]
    _figures(campaign, _table(data, "figures", fail), fail)
    return campaign


def _time(data: dict, key: str, fail) -> float | None:
    if key not in data:
        return None
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        fail(f"{key} = {value!r}: must be a number above 0 ({KEYS[key]})")
    return float(value)


def _table(data: dict, key: str, fail) -> dict:
    value = data.get(key, {})
    if not isinstance(value, dict):
        fail(f"{key} must be a table ({KEYS[key]})")
    return value


def _find_system(path: str, system: str, dist: str, fail) -> str:
    candidates = [os.path.join(os.path.dirname(os.path.abspath(path)), system), os.path.join(dist, system)]
    for candidate in candidates:
        if os.path.isfile(candidate):
            if (wrong := problem(candidate, "an SSP system (.ssp)", ("an SSP system",))) is not None:
                fail(f"system {system!r}: {wrong}")
            return os.path.abspath(candidate)
    fail(f"system {system!r} is neither beside the campaign file nor in {dist}/ (looked for "
         + " and ".join(candidates) + ")")


def _target(target: str, section: str, fail) -> str:
    component, dot, variable = target.partition(".")
    if not dot or not component or not variable:
        fail(f"{section}: {target!r} must be written Component.variable")
    return target


def _number(value, what: str, fail) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        fail(f"{what}: {value!r} is not a finite number")
    return float(value)


def _dispersion(target: str, spec, fail) -> Dispersion:
    _target(target, "disperse", fail)
    what = f"disperse.{target}"
    if spec == "seed":
        return Dispersion(target, "seed", [])
    if isinstance(spec, dict) and "template" in spec:
        if len(spec) != 1 or not isinstance(spec["template"], str):
            fail(f"{what}: template = \"...\" is text and stands alone")
        try:  # every expression checked before any run (names and all)
            names = {n: 1.0 for n in re.findall(r"[A-Za-z_]\w*\.\w+", spec["template"])}
            fill(spec["template"], names, np.random.default_rng(0))
        except TemplateError as e:
            fail(f"{what}: {e}")
        return Dispersion(target, "template", [spec["template"]])
    kinds = [k for k in ("uniform", "normal", "choice") if isinstance(spec, dict) and k in spec]
    if not isinstance(spec, dict) or len(kinds) != 1:
        fail(f"{what}: give one distribution: " + ", ".join(DISTRIBUTIONS))
    kind = kinds[0]
    extra = [k for k in spec if k != kind and not (kind == "normal" and k == "truncate")]
    if extra:
        fail(f"{what}: unknown key {extra[0]!r} beside {kind}")
    values = spec[kind]
    if kind == "choice":
        if not isinstance(values, list) or not values:
            fail(f"{what}: choice must be a list of one value or more")
        return Dispersion(target, kind, values)
    if not isinstance(values, list) or len(values) != 2:
        fail(f"{what}: {kind} must be " + ("[low, high]" if kind == "uniform" else "[mean, std]"))
    a, b = (_number(v, what, fail) for v in values)
    if kind == "uniform":
        if not a < b:
            fail(f"{what}: uniform [{a:g}, {b:g}]: low must be below high")
        return Dispersion(target, kind, [a, b])
    if not b > 0:
        fail(f"{what}: normal [{a:g}, {b:g}]: the standard deviation must be above 0")
    truncate = None
    if "truncate" in spec:
        bounds = spec["truncate"]
        if not isinstance(bounds, list) or len(bounds) != 2:
            fail(f"{what}: truncate must be [low, high]")
        low, high = (_number(v, what, fail) for v in bounds)
        kept = 0.5 * (math.erf((high - a) / (b * math.sqrt(2))) - math.erf((low - a) / (b * math.sqrt(2))))
        if not low < high or kept < 0.01:
            fail(f"{what}: truncate [{low:g}, {high:g}] keeps {100 * max(kept, 0):.2g} % of normal [{a:g}, {b:g}]; "
                 "keep at least 1 %")
        truncate = (low, high)
    return Dispersion(target, kind, [a, b], truncate)


def _metric(name: str, spec, fail) -> Metric:
    if not isinstance(spec, dict) or "function" not in spec:
        fail(f"metrics.{name}: write {{function = ..., its arguments, unit = ...}}; the functions: {metric_functions.catalogue()}")
    function, unit = spec["function"], spec.get("unit", "")
    if not isinstance(unit, str):
        fail(f"metrics.{name}: unit = {unit!r} must be text")
    arguments = {k: v for k, v in spec.items() if k not in ("function", "unit")}
    problem = metric_functions.check(function, arguments)
    if problem:
        fail(f"metrics.{name}: {problem}")
    after, before = arguments.get("after"), arguments.get("before")
    if after is not None and before is not None and not after <= before:
        fail(f"metrics.{name}: after = {after!r} is past before = {before!r}: the window holds no sample")
    return Metric(name, function, arguments, unit)


def _figures(campaign: Campaign, spec: dict, fail):
    unknown = [k for k in spec if k not in ("envelope", "worst")]
    if unknown:
        fail(f"figures: unknown key {unknown[0]!r}; the keys are envelope (one of "
             f"{', '.join(metric_functions.ENVELOPES)}) and worst (a metric)")
    campaign.envelope = spec.get("envelope")
    if campaign.envelope is not None and campaign.envelope not in metric_functions.ENVELOPES:
        fail(f"figures.envelope = {campaign.envelope!r}: choose one of {', '.join(metric_functions.ENVELOPES)}")
    names = [m.name for m in campaign.metrics]
    campaign.worst = spec.get("worst", names[0] if names else None)
    if campaign.worst is not None and campaign.worst not in names:
        fail(f"figures.worst = {campaign.worst!r} is not one of the metrics ({', '.join(names) or 'none'})")


def check_system(campaign: Campaign, directory: str):
    """Checks every set and dispersed Component.variable and every metric's column against
    the unpacked system in `directory`, before any run: the component and the variable
    exist, can be set (a parameter or an input), and a seed or a number goes to a variable of
    its type."""
    from fmpy import read_model_description

    from ..runner import RunError, read_ssd
    from ..runner.component import base_type

    where = os.path.basename(campaign.path)
    try:
        spec = read_ssd(directory)
    except RunError as e:
        raise CampaignError(f"{where}: system {os.path.basename(campaign.system)}: {e}") from None
    # Not validated, as the runner reads them: fmpy's validation refuses some other vendors'
    # FMUs (pythonfmu's, for one) that run.
    variables = {c.name: {v.name: v for v in read_model_description(c.source, validate=False).modelVariables}
                 for c in spec.components}

    def variable(target: str, section: str):
        component, _, name = target.partition(".")
        if component not in variables:
            raise CampaignError(f"{where}: {section}: {target}: {os.path.basename(campaign.system)} has no component "
                                f"{component} (its components are {', '.join(variables)})")
        if name not in variables[component]:
            raise CampaignError(f"{where}: {section}: {target}: {component} has no variable {name}")
        return variables[component][name]

    def settable(target: str, section: str, kinds: tuple[str, ...]):
        v = variable(target, section)
        if v.causality not in ("parameter", "input") or v.variability == "constant":
            raise CampaignError(f"{where}: {section}: {target} is a {v.variability} {v.causality}; only parameters "
                                "and inputs can be set")
        if kinds and base_type(v) not in kinds:  # an FMI 3.0 Float64 is a Real, an Int32 an Integer
            raise CampaignError(f"{where}: {section}: {target} is of type {v.type}; this distribution gives "
                                f"{' or '.join(kinds)} values")

    for target in campaign.fixed:
        settable(target, "set", ())
    for d in campaign.dispersions:
        kinds = {"seed": ("Integer",), "choice": (), "template": ()}.get(d.kind, ("Real",))
        settable(d.target, f"disperse.{d.target}", kinds)
    start = spec.start_time or 0.0
    stop = campaign.stop if campaign.stop is not None else spec.stop_time
    for m in campaign.metrics:
        for column in metric_functions.columns_needed(m.function, m.arguments):
            variable(column, f"metrics.{m.name}")
        # A window outside the flight would fail every run's metric: say so before any run.
        after, before = m.arguments.get("after"), m.arguments.get("before")
        if stop is not None and after is not None and after > stop:
            raise CampaignError(f"{where}: metrics.{m.name}: after = {after!r} is past the stop time, {stop:g} s")
        if before is not None and before < start:
            raise CampaignError(f"{where}: metrics.{m.name}: before = {before!r} is before the start time, {start:g} s")
