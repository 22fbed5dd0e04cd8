import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "python"))


def dist(name: str) -> str:
    path = os.path.join(ROOT, "dist", name)
    if not os.path.exists(path):
        pytest.fail(f"{path} is missing: run `cargo xtask dist` (or `cargo xtask test`) first")
    return path


def dist3(name: str) -> str:
    """dist/fmi3/<name>, the FMI 3.0 archive or system."""
    return dist(os.path.join("fmi3", name))


@pytest.fixture(autouse=True, scope="session")
def quiet_libcosim():
    """libcosim logs every FMU load and unload at debug level; keep its warnings and errors."""
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)


def assert_libcosim_matches(ssp: str, ours, checked: dict, step: float, stop: float):
    """Runs `ssp` in libcosim and compares, at every step, the variables `checked`
    ({component: (FMU file, [names])}) with the runner's results `ours`, to 1e-9."""
    import numpy as np
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    execution = CosimExecution.from_ssp_file(ssp_path=ssp, step_size=int(round(step * 1e9)))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    slaves = {info.name.decode(): info.index for info in execution.slave_infos()}
    vrs = {}
    for component, (fmu, names) in checked.items():
        by_name = {v.name: v.valueReference for v in read_model_description(dist(fmu)).modelVariables}
        vrs[component] = [by_name[n] for n in names]
    for k in range(int(round(stop / step))):
        assert execution.step()
        for component, (_, names) in checked.items():
            theirs = observer.last_real_values(slave_index=slaves[component], variable_references=vrs[component])
            mine = [ours[f"{component}.{n}"][k + 1] for n in names]
            np.testing.assert_allclose(theirs, mine, rtol=1e-9, atol=1e-9, err_msg=f"{component} at step {k}")


def importer(variable: str) -> str:
    """The importer program named by the environment variable `variable` (FMUCHECK, FMUSIM,
    OMSIMULATOR); the test is skipped when it is not set."""
    path = os.environ.get(variable)
    if not path:
        pytest.skip(f"importer tests skipped: {variable} is not set (docs/platforms.md says how to point it at the program)")
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        pytest.fail(f"{variable}={path} is not an executable file")
    return os.path.abspath(path)


def pytest_terminal_summary(terminalreporter):
    """One line for each importer whose tests were skipped, with how many; the Markdown
    examples not run (test_examples.py), counted and each with its reason."""
    reasons: dict[str, int] = {}
    examples = []
    for report in terminalreporter.stats.get("skipped", []):
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        reason = reason.removeprefix("Skipped: ")
        if "importer tests skipped" in reason:
            reasons[reason] = reasons.get(reason, 0) + 1
        elif reason.startswith("example not run: "):
            examples.append(reason.removeprefix("example not run: "))
    for reason, count in reasons.items():
        terminalreporter.write_line(f"{reason}: {count} tests")
    if examples:
        terminalreporter.write_line(f"examples not run: {len(examples)}: {'; '.join(examples)}")
