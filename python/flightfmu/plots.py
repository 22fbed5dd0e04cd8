"""Figures and CSV files of results (numpy structured arrays with a `time` column)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def save_csv(path, rows):
    np.savetxt(path, np.column_stack([rows[n] for n in rows.dtype.names]), delimiter=",",
               header=",".join(rows.dtype.names), comments="")


def time_panels(path, rows, title, panels, time="time"):
    """One panel per (label, [(column, scale, style, legend), ...]) over time."""
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.1 * len(panels)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (label, curves) in zip(axes, panels):
        for curve in curves:
            name, scale, style = curve[:3]
            legend = curve[3] if len(curve) > 3 else name
            ax.plot(rows[time], rows[name] * scale, style, label=legend)
        ax.set_ylabel(label)
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(True, alpha=0.3)
        if len(curves) > 1:
            ax.legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
