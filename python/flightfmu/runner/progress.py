"""A progress bar for long runs."""

from __future__ import annotations

import sys
import time as wallclock


class Progress:
    """A one-line progress bar on stderr: it appears once a run has taken half a second and
    is redrawn at most five times a second."""

    def __init__(self, on: bool, stop: float):
        self.on, self.stop = on, stop
        self.started = self.drawn = wallclock.monotonic()
        self.shown = False

    def update(self, done: float, t: float, force: bool = False):
        if not self.on:
            return
        now = wallclock.monotonic()
        if not force and (now - self.started < 0.5 or now - self.drawn < 0.2):
            return
        self.drawn, self.shown = now, True
        bar = "#" * int(30 * done)
        sys.stderr.write(f"\r[{bar:<30}] {100 * done:5.1f}%  t = {t:.2f} / {self.stop:g} s  ({now - self.started:.1f} s)")
        sys.stderr.flush()

    def close(self):
        if self.shown:
            sys.stderr.write("\n")
            sys.stderr.flush()
