"""Pictures of the analyses, drawn from their JSON answers (``Accept: image/svg+xml`` or ``image/png``).

One function per analysis path takes the answer (in the request's unit system), the request body and the answers
of any companion requests it asked for (:class:`Companion`: the curve behind a point, the power curve behind a
performance summary), and returns a matplotlib ``Figure`` built with the object API: no pyplot, no global figure,
no display. matplotlib is imported only when a picture is asked for.

SVG is deterministic (no date, a fixed ``svg.hashsalt``) with text as ``<text>`` elements, so tests can read the
axis labels. The style is applied with ``rc_context``, which sets matplotlib's process-wide rcParams: one picture is
drawn at a time (a lock), in a worker thread.
"""

from __future__ import annotations

import importlib
import io
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: Path → module of this package whose ``PLOTS`` map draws it.
MODULES = {
    "/v1/forward/power": "power",
    "/v1/forward/performance": "power",
    "/v1/axial/bemt": "spanwise",
    "/v1/axial/momentum": "induced_velocity",
    "/v1/axial/induced-velocity-curve": "induced_velocity",
    "/v1/autorotation": "autorotation",
    "/v1/forward/rotor": "forward_rotor",
    "/v1/trim": "trim",
    "/v1/stability/flap-floquet": "stability",
    "/v1/stability/pitch-flap": "stability",
    "/v1/stability/typical-section": "stability",
    "/v1/stability/flap-lag": "stability",
}
SVG, PNG = "image/svg+xml", "image/png"
#: The house style, and what makes the SVG deterministic and its text searchable.
STYLE = {
    "svg.hashsalt": "rotor-aeromechanics-service",
    "svg.fonttype": "none",
    "font.size": 9.0,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "figure.dpi": 100.0,
}
_DRAWING = threading.Lock()


@dataclass(frozen=True)
class Companion:
    """Another request whose answer a picture needs: ``method``, ``path``, query parameters and JSON body."""

    method: str
    path: str
    query: dict[str, str]
    body: dict | None = None


@dataclass(frozen=True)
class Plot:
    """How one path is drawn: ``draw(answer, body, companions) -> Figure`` and the companion requests it needs,
    ``companions(answer, body, units) -> {name: Companion}`` (``units`` the request's ``?units=``)."""

    draw: Callable[[dict, dict | None, dict[str, dict | None]], Figure]
    companions: Callable[[dict, dict | None, str], dict[str, Companion]] | None = None


class PlotUnavailable(ValueError):
    """This answer cannot be drawn (e.g. it lacks the distribution the picture shows); ``field`` names the
    request field that would give it."""

    def __init__(self, field: str, reason: str) -> None:
        super().__init__(f"{field}: {reason}")
        self.field, self.reason = field, reason


def plot_of(path: str) -> Plot:
    """The :class:`Plot` of ``path`` (imports its module, and so matplotlib)."""
    return importlib.import_module(f"{__name__}.{MODULES[path]}").PLOTS[path]


def companions(path: str, answer: dict, body: dict | None, units: str) -> dict[str, Companion]:
    """The companion requests the picture of ``path`` needs for this answer."""
    plot = plot_of(path)
    return plot.companions(answer, body, units) if plot.companions else {}


def render(path: str, media_type: str, answer: dict, body: dict | None, extra: dict[str, Any]) -> bytes:
    """The picture of ``path`` for this answer as SVG or PNG bytes."""
    import matplotlib

    plot = plot_of(path)
    buffer = io.BytesIO()
    with _DRAWING, matplotlib.rc_context(STYLE):
        figure = plot.draw(answer, body, extra)
        if media_type == SVG:
            figure.savefig(buffer, format="svg", metadata={"Date": None})
        else:
            figure.savefig(buffer, format="png", metadata={"Software": None})
    return buffer.getvalue()
