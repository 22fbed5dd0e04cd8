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


@pytest.fixture(autouse=True, scope="session")
def quiet_libcosim():
    """libcosim logs every FMU load and unload at debug level; keep its warnings and errors."""
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)
