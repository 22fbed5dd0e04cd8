"""The runner's errors and warnings."""

from __future__ import annotations

import numpy as np


class RunWarning(UserWarning):
    """Something in the SSP that SSP says to ignore, e.g. a bound parameter the FMU lacks, or a
    warning an FMU logged (fmi2Warning) during a call that succeeded."""


class RunError(Exception):
    """A run that could not start or could not go on; ``results`` holds the rows computed."""

    def __init__(self, message: str, results: np.ndarray | None = None):
        super().__init__(message)
        self.results = results


def with_article(word: str) -> str:
    """"a Real", "an Integer", "an output", ..."""
    return f"{'an' if word[:1].lower() in 'aeiou' else 'a'} {word}"
