"""One plotting helper for the plots screen and the calculators (textual-plotext).

:func:`draw` redraws a :class:`~textual_plotext.PlotextPlot` from plain arrays: each
:class:`Line` without its NaN points (and without the non-positive ones on a log axis), each
:class:`Mark`, the title and axis labels. textual-plotext is imported by the caller's
module, so only the views that plot pay for it.

:class:`StablePlot` is the PlotextPlot they all draw on: plotext's ``build`` rewrites the
figure's own data as it goes (it takes the log of log-scaled data, drops the signals of an
unused axis), so a second build of the same figure fails (``math domain error``, IndexError:
issue 11 defect 2, a theme change with a calculator's plot open). It builds a copy each time
and keeps the figure as drawn.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from textual_plotext import PlotextPlot

__all__ = ["Line", "Mark", "StablePlot", "draw"]


class StablePlot(PlotextPlot):
    """PlotextPlot whose every render builds from the data as plotted."""

    #: set by :func:`draw`: until then there is nothing to plot, and plotext's empty
    #: canvas would cost the view's first paint ~0.1 s a plot (issue 10)
    drawn = False

    def render(self):
        if not self.drawn:
            return ""
        figure = self._plot
        self._plot = copy.deepcopy(figure)
        try:
            return super().render()
        finally:
            self._plot = figure


@dataclass(frozen=True)
class Line:
    """One curve: ``y`` against ``x``."""

    label: str
    x: Sequence[float]
    y: Sequence[float]


@dataclass(frozen=True)
class Mark:
    """One marked point (the current mission, the current input)."""

    x: float | None
    y: float | None
    label: str | None = None
    marker: str = "●"


def draw(widget, items: Iterable[Line | Mark], *, title: str = "", xlabel: str = "",
         ylabel: str = "", xlog: bool = False, ylog: bool = False) -> None:
    """Redraw ``widget`` (a PlotextPlot) with ``items`` in order (the order sets the colours).

    Points that are not finite, or not positive on a log axis, are left out of a line; a
    mark that is not finite (or None) is not drawn.
    """
    plt = widget.plt
    widget.drawn = True
    plt.clear_data()
    plt.clear_figure()
    for item in items:
        if isinstance(item, Mark):
            if item.x is not None and item.y is not None \
                    and np.isfinite([item.x, item.y]).all():
                plt.scatter([float(item.x)], [float(item.y)], label=item.label,
                            marker=item.marker)
            continue
        x = np.asarray(item.x, dtype=float)
        y = np.asarray(item.y, dtype=float)
        ok = np.isfinite(x) & np.isfinite(y)
        if xlog:
            ok &= x > 0
        if ylog:
            ok &= y > 0
        if ok.any():
            plt.plot(x[ok].tolist(), y[ok].tolist(), label=item.label, marker="braille")
    if xlog:
        plt.xscale("log")
    if ylog:
        plt.yscale("log")
    plt.title(title)
    plt.xlabel(xlabel)
    plt.ylabel(ylabel)
    widget.refresh()
