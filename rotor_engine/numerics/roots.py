"""Vectorised bracketed root finding: the Illinois method, bisection and rtsafe, with one result type.

Every method solves one equation per element of its arrays (any shape) and returns a :class:`RootResult`
(``x``, ``converged``, ``iterations``, ``residual``; ``f_x`` and ``bracket`` as in
:func:`scipy.optimize.elementwise.find_root`). Sign tests compare ``np.signbit``, never the product
f(a)·f(b), which underflows to zero for tiny residuals of opposite signs (bisection compares ``np.sign``).

Elements converge on their own and are then frozen, unless ``together`` names an axis (a point converges
when all its stations have) or is ``"all"`` (the whole array at once): until its group has converged, a
converged element keeps stepping. An element's answer therefore depends only on its own equation and on
how long its group iterates.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

Together = int | Literal["all"] | None


@dataclass(frozen=True)
class RootResult:
    """Roots per element.

    Attributes
    ----------
    x : ndarray
        The answer per element.
    f_x : ndarray or None
        f at ``x`` (None from :func:`rtsafe`, whose last step is not evaluated).
    residual : ndarray or None
        |f_x|.
    bracket : tuple of ndarray
        The final bracket (a, b); for the Illinois method b is the last iterate.
    converged : ndarray of bool
        The element (with its group) met the tolerance; shape of ``x``.
    iterations : int
        Steps taken (the largest over the elements).
    y : ndarray or None
        The path value y(x) when the Illinois method follows a path (``y_bracket`` given).
    """

    x: np.ndarray
    f_x: np.ndarray | None
    residual: np.ndarray | None
    bracket: tuple[np.ndarray, np.ndarray]
    converged: np.ndarray
    iterations: int
    y: np.ndarray | None = None


def opposite_signs(u, v):
    """True where u and v have different sign bits (elementwise; never underflows, unlike u·v < 0)."""
    return np.signbit(u) != np.signbit(v)


def _group_shape(shape, together: Together) -> tuple:
    """Shape of one flag per convergence group, broadcastable to the elements' ``shape``."""
    if together is None:
        return shape
    if together == "all":
        return ()
    return tuple(1 if axis == together % len(shape) else n for axis, n in enumerate(shape))


def _grouped(settled, together: Together):
    """Per-element ``settled`` reduced over each group (kept broadcastable to the elements)."""
    if together is None:
        return settled
    if together == "all":
        return np.all(settled)
    return np.all(settled, axis=together, keepdims=True)


def illinois(
    f: Callable,
    a,
    b,
    fa,
    fb,
    *,
    xtol: float = 0.0,
    rtol: float = 0.0,
    ftol: float = 0.0,
    steptol: float | None = None,
    max_iterations: int = 100,
    active=None,
    together: Together = None,
    safeguard: int | None = None,
    least_step: bool = False,
    search: Callable | None = None,
    answer: Literal["last", "closest"] = "last",
    y_bracket: tuple | None = None,
) -> RootResult:
    """Roots of f in the brackets [a, b] by the Illinois method (regula falsi halving the retained end's f).

    An element has converged when |f(b)| ≤ ``ftol``, when the bracket is no wider than ``xtol`` + ``rtol``·|b|,
    or (with ``steptol``) when the last step was no longer than ``steptol``; the ends are checked before the
    first step too. Steps are clipped into the bracket.

    Parameters
    ----------
    f : callable
        f(x) for an array x of the elements' shape; with ``y_bracket``, f(x) returns (f(x), y(x)).
    a, b, fa, fb : ndarray
        The brackets' ends and f there (opposite signs, or a zero), the shape of the elements.
    max_iterations : int
        Step limit.
    active : ndarray of bool, optional
        Elements to solve; the others are left as given and reported not converged.
    together : None, int or "all"
        Convergence groups, see the module docstring.
    safeguard : int, optional
        Every ``safeguard``-th step, bisect where the last ``safeguard`` steps did not halve the bracket.
    least_step : bool
        Step at least half the tolerance toward a (Dekker's rule), so that once b sits on the root the next
        point lands across it and closes the bracket; the tolerance is converted to x by the bracket's dy/dx.
    search : callable, optional
        search(a, fa, b, fb, secant) gives the next point of elements whose ends do not (yet) bracket a sign
        change; those keep their last two points as (a, b). Steps are not clipped in this mode.
    answer : {"last", "closest"}
        Return b, the last iterate, or the end with the smaller |f| (an end that is a root then settles the
        element before the first step).
    y_bracket : tuple of ndarray, optional
        y at a and b: the root is sought along a path x → y(x); ``xtol`` then applies to |y_b − y_a|, and the
        result carries y at the answer.
    """
    path = y_bracket is not None
    ya, yb = y_bracket if path else (a, b)
    closest = answer == "closest"
    ra = fa  # f at a (fa itself is halved by the Illinois rule)
    width_before = np.abs(b - a) if safeguard else None

    def settled(step=None):
        done = fb == 0.0 if ftol == 0.0 else np.abs(fb) <= ftol
        bound = xtol if not rtol else rtol * np.abs(b) if not xtol else xtol + rtol * np.abs(b)
        done |= np.abs(yb - ya) <= bound
        if step is not None:
            done |= step <= steptol
        return _grouped(done, together)

    initial = settled()
    if closest:
        initial = initial | (fa == 0.0)
    done = np.zeros(np.shape(b), dtype=bool) | initial
    if active is not None:
        done |= ~active
    iterations = 0
    while iterations < max_iterations and not done.all():
        iterations += 1
        denom = fb - fa
        flat = denom == 0.0
        mid = 0.5 * (a + b)
        c = np.where(flat, mid, b - fb * (b - a) / np.where(flat, 1.0, denom))
        if safeguard or least_step:
            width = np.abs(b - a)
        if safeguard and iterations % safeguard == 0:
            c = np.where(width > 0.5 * width_before, mid, c)
            width_before = width
        if least_step:
            slope = np.abs(yb - ya) / np.maximum(width, np.finfo(float).tiny)
            least = 0.5 * xtol / np.maximum(slope, 1.0)
            short = np.abs(c - b) < least
            c = np.where(short, np.where(width <= 2.0 * least, mid, b + np.sign(a - b) * least), c)
        if search is None:
            c = np.clip(c, np.minimum(a, b), np.maximum(a, b))
        else:
            bracketed = opposite_signs(fa, fb)
            c = np.where(bracketed, c, search(a, fa, b, fb, c))
        step = None if steptol is None else np.abs(c - b)
        live = ~done
        if not live.all():
            c = np.where(live, c, b)
        if path:
            fc, yc = f(c)
        else:
            fc = f(c)
        crossed = live & opposite_signs(fc, fb)
        shift = crossed if search is None else crossed | (live & ~bracketed)
        if closest:
            ra = np.where(shift, fb, ra)
        a = np.where(shift, b, a)
        fa = np.where(shift, fb, np.where(live, 0.5 * fa, fa))
        b, fb = np.where(live, c, b), np.where(live, fc, fb)
        if path:
            ya, yb = np.where(shift, yb, ya), np.where(live, yc, yb)
        else:
            ya, yb = a, b
        done |= settled(step)
    converged = np.array(np.broadcast_to(done, np.shape(b)))
    if active is not None:
        converged &= active
    x, f_x, y = b, fb, (yb if path else None)
    if closest:
        at_a = np.abs(ra) < np.abs(fb)
        x, f_x = np.where(at_a, a, b), np.where(at_a, ra, fb)
        y = np.where(at_a, ya, yb) if path else None
    return RootResult(x=x, f_x=f_x, residual=np.abs(f_x), bracket=(a, b), converged=converged,
                      iterations=iterations, y=y)


def bisect(f: Callable, lower, upper, *, f_lower=None, rtol: float | None = None,
           max_iterations: int = 100) -> RootResult:
    """Roots of f between ``lower`` and ``upper`` (opposite signs) by bisection, every element halved each step.

    Stops when every bracket is no wider than ``rtol``·upper, or after ``max_iterations`` halvings (without
    ``rtol``, always that many). ``f_lower`` is f(lower) (or only its sign) where f cannot be evaluated at
    ``lower``. The answer ``x`` is the bracket's midpoint; ``f_x`` is not evaluated (None). Signs are compared
    with ``np.sign``, which keeps zero apart: a midpoint where f is exactly zero (frequent in the last halvings,
    where f is rounding noise) becomes the upper end.
    """
    sign = np.sign(f(lower) if f_lower is None else f_lower)
    done = False
    iterations = 0
    for iterations in range(1, max_iterations + 1):
        middle = 0.5 * (lower + upper)
        same = np.sign(f(middle)) == sign
        lower, upper = np.where(same, middle, lower), np.where(same, upper, middle)
        if rtol is not None and np.all(upper - lower <= rtol * upper):
            done = True
            break
    converged = np.full(np.shape(lower), rtol is None or done)
    return RootResult(x=0.5 * (lower + upper), f_x=None, residual=None, bracket=(lower, upper),
                      converged=converged, iterations=iterations)


def _narrow(gap, x, lower, upper, below, above) -> None:
    """rtsafe's bracket update: ``lower`` moves to x where g(x) < 0 (by its sign bit), ``upper`` elsewhere."""
    np.signbit(gap, below)
    np.copyto(lower, x, where=below)
    np.logical_not(below, above)
    np.copyto(upper, x, where=above)


def rtsafe(fdf: Callable, x, lower, upper, *, xtol: float, max_iterations: int,
           together: Together = None) -> RootResult:
    """Roots of g by Newton's method safeguarded by bisection (rtsafe), from ``x`` inside [lower, upper].

    fdf(x) returns (g(x), g'(x)) with g < 0 below the root (its arrays may be overwritten). Every evaluation
    narrows the bracket; a Newton step that leaves it, or that is not shorter than half the step two
    iterations back, is replaced by the bracket's midpoint. An element has converged when its step is no
    longer than ``xtol`` (the longest step of its group with ``together``). ``lower`` and ``upper`` may be
    overwritten. The answer is the last step's end; ``f_x`` is not evaluated (None). A Newton step no longer than
    ``xtol`` is always taken: an element that has converged keeps stepping until its group has, and its
    rounding-level steps need not halve (bisecting would throw it back to the middle of its bracket).
    """
    x = np.array(x, dtype=float)
    if x.size <= SMALL and (together == "all" or x.size == 1
                            or (together is not None and x.shape[together % x.ndim] == x.size)):  # one group
        return _rtsafe_one_group(fdf, x, lower, upper, xtol, max_iterations)
    spare, middle = np.empty_like(x), np.empty_like(x)
    below, above, leaves = np.empty(x.shape, dtype=bool), np.empty(x.shape, dtype=bool), np.empty(x.shape, dtype=bool)
    older = upper - lower  # |step| two iterations back (rtsafe's dxold), the bracket width to start
    old = older.copy()
    done = np.zeros(_group_shape(x.shape, together), dtype=bool)
    one_group = done.size == 1
    iterations = 0
    for iterations in range(1, max_iterations + 1):
        gap, slope = fdf(x)
        _narrow(gap, x, lower, upper, below, above)
        gap /= slope  # Newton step ...
        new = np.subtract(x, gap, spare)
        np.abs(gap, gap)
        older *= 0.5
        np.maximum(older, xtol, out=older)  # a step within the tolerance is always taken
        np.less(new, lower, leaves)
        leaves |= np.greater(new, upper, below)
        leaves |= np.greater(gap, older, below)
        if np.count_nonzero(leaves):  # ... or bisection where it leaves the bracket or does not halve in two steps
            np.add(lower, upper, middle)
            middle *= 0.5
            np.copyto(new, middle, where=leaves)
        step = np.subtract(new, x, older)
        np.abs(step, step)
        old, older = step, old
        if not one_group and np.count_nonzero(done):
            np.copyto(new, x, where=done)
        x, spare = new, x
        if one_group:  # every step within the tolerance (NaN is not)
            if np.count_nonzero(np.less_equal(step, xtol, below)) == step.size:
                done[...] = True
                break
            continue
        if together is None:
            done |= step <= xtol
        else:
            done |= step.max(axis=together, keepdims=True) <= xtol
        if np.count_nonzero(done) == done.size:
            break
    return RootResult(x=x, f_x=None, residual=None, bracket=(lower, upper),
                      converged=np.array(np.broadcast_to(done, x.shape)), iterations=iterations)


#: Largest array that :func:`rtsafe` solves as one group by :func:`_rtsafe_one_group` (a single point's stations).
SMALL = 512


def _rtsafe_one_group(fdf: Callable, x, lower, upper, xtol: float, max_iterations: int) -> RootResult:
    """:func:`rtsafe` for a small array that converges as one group (a single operating point's stations).

    The same method with fewer array operations, which for a few dozen elements cost more than their arithmetic:
    no per-element convergence flags; the bracket's ends kept as one (2, …) array narrowed by one masked copy; the
    step that the convergence test measures is the Newton step |g/g'| itself where no element bisected
    (|x_new − x| otherwise); the two reasons to bisect tested in one comparison, the step leaving the bracket as
    (lower − x_new)(upper − x_new) > 0 (Numerical Recipes' product test), and only when the Newton step is not
    already within ``xtol`` everywhere: the last step is taken as it is (it is the group's answer, within ``xtol``
    of an iterate inside the bracket).
    """
    shape = x.shape
    ends = np.empty((2, *shape))  # lower, upper: returned as the bracket
    ends[0], ends[1] = lower, upper
    scratch = _scratch(shape)
    (below, above, sides, offsets, lows, highs, tests, firsts, seconds, flags, fresh, old, older, half, zeros,
     tol) = scratch
    tol.fill(xtol)  # constants as arrays: a ufunc converts a Python float on every call
    np.subtract(upper, lower, older)  # |step| two iterations back, the bracket width to start
    np.copyto(old, older)
    spare = np.empty_like(x)
    done = False
    iterations = 0
    for iterations in range(1, max_iterations + 1):
        gap, slope = fdf(x)
        np.signbit(gap, below)  # lower moves to x where g(x) < 0, upper elsewhere
        np.logical_not(below, above)
        np.copyto(ends, x, where=sides)
        gap /= slope  # Newton step ...
        new = np.subtract(x, gap, spare)
        step = np.abs(gap, fresh)
        if np.count_nonzero(np.less_equal(step, tol, below)) == step.size:  # every step within it (NaN is not)
            x, done = new, True  # taken as it is, as rtsafe takes a step within xtol
            break
        older *= half
        np.maximum(older, tol, out=older)
        np.subtract(step, older, firsts)  # > 0: does not halve in two steps (and is above xtol)
        np.subtract(ends, new, offsets)
        np.multiply(lows, highs, seconds)  # > 0: leaves the bracket
        if np.count_nonzero(np.greater(tests, zeros, flags)):  # ... or bisection there
            leaves = np.logical_or(flags[0], flags[1])
            middle = np.add(ends[0], ends[1])
            middle *= 0.5
            np.copyto(new, middle, where=leaves)
            np.abs(np.subtract(new, x, step), step)
            done = np.count_nonzero(np.less_equal(step, tol, below)) == step.size  # bisected within xtol
        old, older, fresh = step, old, older
        x, spare = new, x
        if done:
            break
    _give_back(shape, scratch)
    converged = np.empty(shape, dtype=bool)
    converged.fill(done)
    return RootResult(x=x, f_x=None, residual=None, bracket=(ends[0], ends[1]), converged=converged,
                      iterations=iterations)


_SCRATCH = threading.local()


def _scratch(shape) -> tuple:
    """This thread's scratch arrays of :func:`_rtsafe_one_group` for ``shape`` (none of them is returned), with the
    views it reads: below, above, sides, offsets, lows, highs, tests, firsts, seconds, flags, three step buffers,
    and rows of 0.5, of 0.0 (2, …) and for xtol (internal)."""
    kept = getattr(_SCRATCH, "by_shape", None)
    if kept is None:
        kept = _SCRATCH.by_shape = {}
    arrays = kept.pop(shape, None)  # lent out: an fdf that itself calls rtsafe gets arrays of its own
    if arrays is None:
        sides, offsets, tests = np.empty((2, *shape), dtype=bool), np.empty((2, *shape)), np.empty((2, *shape))
        arrays = (sides[0], sides[1], sides, offsets, offsets[0], offsets[1], tests, tests[0], tests[1],
                  np.empty((2, *shape), dtype=bool), np.empty(shape), np.empty(shape), np.empty(shape),
                  np.full(shape, 0.5), np.zeros((2, *shape)), np.empty(shape))
    return arrays


def _give_back(shape, arrays) -> None:
    kept = _SCRATCH.by_shape
    if len(kept) < 16:
        kept[shape] = arrays
