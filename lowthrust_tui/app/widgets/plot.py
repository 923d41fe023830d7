"""A PlotextPlot that can be drawn again: theme changes, resizes, any refresh.

plotext's ``build`` rewrites the figure's own data as it goes (it takes the log of log-scaled
data, drops the signals of an unused axis), so a second build of the same figure fails
(``math domain error``, IndexError: issue 11 defect 2, a theme change with a calculator's
plot open). :class:`StablePlot` builds a copy each time and keeps the figure as drawn.
"""

from __future__ import annotations

import copy

from textual_plotext import PlotextPlot


class StablePlot(PlotextPlot):
    """PlotextPlot whose every render builds from the data as plotted."""

    def render(self):
        figure = self._plot
        self._plot = copy.deepcopy(figure)
        try:
            return super().render()
        finally:
            self._plot = figure
