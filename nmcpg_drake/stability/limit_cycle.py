"""Limit cycles of simulated systems: Poincare return map, fixed point, Floquet multipliers.

The same code serves any system simulated by Drake, through a small :class:`Flow` adapter:

* a Poincare *section* is a scalar function g(x) of the state; the section is crossed where g
  changes sign in the chosen direction. The simulation advances in fixed increments ``dt``
  and the crossing is located by linear interpolation of g between two samples, so the
  return map P is continuous in its argument (no quantisation to the step).
* P(x) is the state at the next crossing after leaving x. Coordinates that the dynamics
  do not depend on (cyclic ones, like the biped's forward position) are not part of x.
* The fixed point x* = P(x*) is found by iterating P (simulation converges onto a stable
  orbit), then refined by Newton (Levenberg-Marquardt where Newton overshoots) on
  P(x) - x with the finite-difference Jacobian, from the closest return; Newton also
  finds an unstable orbit, which iteration cannot.
* The Jacobian J of P at x* is taken by central differences, step ``eps`` times each
  coordinate's scale; it is recomputed at ``eps / 10`` to check the step (the two agree
  where the map is linear over the step; a contact that starts or ends within the step
  makes them differ). A perturbation along the flow maps to the same point (J f = 0), and
  every image lies on the section, so one eigenvalue of J is 0: the one of least modulus
  is dropped (``floquet_multipliers``); the others are the Floquet multipliers. The
  orbit is stable when all lie inside the unit circle.
"""

from __future__ import annotations

import dataclasses

import numpy as np


class Flow:
    """What the analysis needs of a simulation. Subclass and implement the four methods."""

    dt: float  # s, the increment between section checks

    def start(self, x: np.ndarray) -> None:
        """Sets the state to x at time 0."""
        raise NotImplementedError

    def advance(self) -> None:
        """Advances by ``dt``."""
        raise NotImplementedError

    def state(self) -> np.ndarray:
        raise NotImplementedError

    def section(self, x: np.ndarray) -> float:
        """g(x); the section is g = 0, crossed in the direction of ``direction``."""
        raise NotImplementedError

    direction: int = +1  # +1: g rises through 0; -1: g falls through 0
    min_return_time: float = 0.0  # s, crossings earlier than this after the start are ignored


LM_DAMPINGS = (0.0, 1e-4, 1e-2, 1.0)  # Levenberg-Marquardt lambdas tried, in order
STEP_LENGTHS = 0.5 ** np.arange(7)  # fractions of each step tried, in order: 1 ... 1/64


class SectionNotReached(RuntimeError):
    pass


def return_map(flow: Flow, x: np.ndarray, *, max_time: float,
               returns: int = 1) -> tuple[np.ndarray, float]:
    """(P(x), return time) from state x; with ``returns`` = k, P composed k times (the map
    of a gait whose pattern repeats every k crossings) and the sum of the k times."""
    total = 0.0
    for _ in range(returns):
        x, t = _next_crossing(flow, x, max_time=max_time)
        total += t
    return x, total


def pattern_returns(iterates, scale, *, max_returns: int = 4) -> tuple[int, list]:
    """(k, errors): how many returns a sequence of return-map iterates takes to repeat.
    For k = 1 ... ``max_returns``, e_k is the largest |x_(i+k) - x_i| / scale (over the
    coordinates) over the last ``2 max_returns`` iterates; k is the smallest with e_k at
    most twice the least e. A motion that repeats every return gives 1, one that
    alternates between two (a flip of the one-return orbit) 2, and so on. Where the
    iterates are still settling onto a one-return orbit whose multiplier is near -1, this
    can give 2: the k-fold map's fixed point is then the same orbit, and its multipliers
    the k-th powers of the one-return map's, so the orbit's stability reads the same."""
    iterates = np.asarray(iterates, dtype=float)
    tail = 2 * max_returns
    if len(iterates) < tail + max_returns:
        raise ValueError(f"need at least {tail + max_returns} iterates, got {len(iterates)}")
    n = len(iterates)
    errors = [float(np.max(np.abs(iterates[n - tail:] - iterates[n - tail - k:n - k])
                           / scale)) for k in range(1, max_returns + 1)]
    least = min(errors)
    return next(k for k, e in enumerate(errors, start=1) if e <= 2 * least), errors


def _next_crossing(flow: Flow, x: np.ndarray, *, max_time: float) -> tuple[np.ndarray, float]:
    flow.start(np.asarray(x, dtype=float))
    t = 0.0
    previous = flow.state()
    g_previous = flow.direction * flow.section(previous)
    while t < max_time:
        flow.advance()
        t += flow.dt
        current = flow.state()
        if not np.all(np.isfinite(current)):
            raise SectionNotReached(f"the state became non-finite at t = {t:.3f} s")
        g = flow.direction * flow.section(current)
        if t >= flow.min_return_time and g_previous < 0 <= g:
            alpha = g_previous / (g_previous - g)
            return previous + alpha * (current - previous), t - flow.dt + alpha * flow.dt
        previous, g_previous = current, g
    raise SectionNotReached(f"no section crossing within {max_time} s")


@dataclasses.dataclass
class LimitCycle:
    fixed_point: np.ndarray
    period: float
    residual: float  # |P(x*) - x*| / scale, max over coordinates
    multipliers: np.ndarray  # complex Floquet multipliers, largest modulus first
    multipliers_check: np.ndarray  # the same at a tenth of the difference step
    jacobian: np.ndarray
    convergence: list  # residual after each iteration and Newton step

    @property
    def max_abs_multiplier(self) -> float:
        return float(np.max(np.abs(self.multipliers))) if len(self.multipliers) else 0.0

    @property
    def orbitally_stable(self) -> bool:
        return self.max_abs_multiplier < 1.0


def jacobian(flow, x, scale, *, eps, max_time, returns: int = 1) -> np.ndarray:
    n = len(x)
    J = np.zeros((n, n))
    for i in range(n):
        h = eps * scale[i]
        plus, minus = x.copy(), x.copy()
        plus[i] += h
        minus[i] -= h
        J[:, i] = (return_map(flow, plus, max_time=max_time, returns=returns)[0]
                   - return_map(flow, minus, max_time=max_time, returns=returns)[0]) / (2 * h)
    return J


def floquet_multipliers(J: np.ndarray) -> np.ndarray:
    """Eigenvalues of the return map's Jacobian J on the full state without the one of the
    flow direction, largest modulus first.

    P maps every state onto the section, so J maps everything into the section's tangent
    space T, and J f = 0 for the flow direction f. The eigenvalues of J are therefore those
    of J restricted to T (the Floquet multipliers) and one more, exactly 0: the one dropped
    is the eigenvalue of least modulus. (Were another multiplier ~0 as well, the two are
    the same to within the differences' error.) Dropping instead the eigenvalue whose
    eigenvector lies closest to f (docs/design.md) fails where f is nearly
    tangent to the section: measured on a biped gait, it dropped a multiplier of 1.56."""
    values = np.linalg.eigvals(J)
    values = values[np.argsort(-np.abs(values))]
    return values[:-1]


def find_limit_cycle(flow: Flow, x0, *, scale=None, max_time: float = 10.0,
                     iterations: int = 30, newton_steps: int = 3, eps: float = 1e-5,
                     tolerance: float = 1e-9, valid=None, progress=None,
                     returns: int = 1, secant_steps: int = 12,
                     coarse_eps: float | None = None) -> LimitCycle:
    """Converges onto the orbit by iterating P, refines by Newton, linearises.

    Iterating P converges onto a stable orbit. An unstable one (inside an irregular,
    aperiodic walk, for instance) is never reached that way, so Newton starts from the
    iterate that came back closest to itself, in two phases, coarse then fine:

    * up to ``secant_steps`` secant steps: the Jacobian of P(x) - x by differences at
      ``coarse_eps`` (default 10 ``eps``), then Broyden's rank-one update after each step
      (one map evaluation a step). A secant over a whole step sees the map's trend where
      the map bends on a small scale (a contact starting a plant step sooner or later, we
      think) and its local derivative is a poor guide. Each step is shortened (1, 1/2,
      ..., 1/64) to the first that lowers the residual; where none does, the Jacobian is
      taken afresh once, and where that does not help either, the phase ends.
    * up to ``newton_steps`` Newton steps in coordinates divided by ``scale``, with the
      Jacobian taken afresh at ``eps`` every step (2n map evaluations): the Newton step,
      then Levenberg-Marquardt steps of growing damping (lambda = 1e-4, 1e-2, 1), each
      shortened as above; the first that lowers the residual is taken; where none does,
      the search ends. Near the orbit this converges quadratically.

    Measured on an evolved biped gait: either phase alone stalled (secant at a residual of
    1.2e-3, Newton at 2e-4), while the two in turn reached 5e-10.

    The residual reported is that of the point returned, whatever the outcome, so a failed
    search is visible. ``valid(x)``, if given, says whether a state still belongs to the
    motion analysed (a biped that has fallen does not): iteration stops at the first
    invalid image, and both phases keep to valid points. ``returns`` = k analyses the
    k-fold map (a pattern that repeats every k crossings); its multipliers are those of k
    periods.
    """
    if coarse_eps is None:
        coarse_eps = 10 * eps
    x = np.asarray(x0, dtype=float)
    scale = np.ones_like(x) if scale is None else np.asarray(scale, dtype=float)
    search = _Search(flow, scale=scale, max_time=max_time, returns=returns, eps=eps,
                     valid=valid, progress=progress)
    x = search.iterate(x, iterations=iterations, tolerance=tolerance)
    P, _ = search.P_of(x)
    residual = search.residual_of(x, P)
    x, P, residual = search.secant(x, P, residual, steps=secant_steps, tolerance=tolerance,
                                   coarse_eps=coarse_eps)
    x, P, residual = search.newton(x, P, residual, steps=newton_steps, tolerance=tolerance)
    P, period = search.P_of(x)
    residual = search.residual_of(x, P)
    J = search.J_of(x)
    J_check = jacobian(flow, x, scale, eps=eps / 10, max_time=max_time, returns=returns)
    return LimitCycle(fixed_point=x, period=period, residual=residual,
                      multipliers=floquet_multipliers(J),
                      multipliers_check=floquet_multipliers(J_check),
                      jacobian=J, convergence=search.convergence)


class _Search:
    """``find_limit_cycle``'s phases over one flow, section map and scale; ``convergence``
    collects the residual after every iterate and step."""

    def __init__(self, flow: Flow, *, scale, max_time, returns, eps, valid, progress):
        self.flow, self.scale, self.max_time, self.returns = flow, scale, max_time, returns
        self.eps, self.valid, self.progress = eps, valid, progress
        self.convergence = []

    def residual_of(self, point, image):
        return float(np.max(np.abs(image - point) / self.scale))

    def P_of(self, point):
        return return_map(self.flow, point, max_time=self.max_time, returns=self.returns)

    def J_of(self, point, eps=None):
        return jacobian(self.flow, point, self.scale, eps=self.eps if eps is None else eps,
                        max_time=self.max_time, returns=self.returns)

    def ok(self, point):
        return self.valid is None or self.valid(point)

    def _say(self, text):
        if self.progress:
            self.progress(text)

    def iterate(self, x, *, iterations, tolerance):
        """Iterates P; returns the iterate that came back closest to itself."""
        best_x, best_residual = x, np.inf
        for _ in range(iterations):
            x_next, _ = self.P_of(x)
            residual = self.residual_of(x, x_next)
            self.convergence.append(residual)
            if not self.ok(x_next):
                self._say("iterate: the motion left the analysed set; stopping")
                break
            if residual < best_residual:
                best_x, best_residual = x, residual
            x = x_next
            self._say(f"iterate: residual {residual:.2e}")
            if residual < tolerance:
                break
        return best_x

    def candidates(self, x, step):
        """(candidate, its image, its residual, length) along ``step`` (unscaled), for each
        step length tried, where the candidate and its image are valid."""
        for length in STEP_LENGTHS:
            candidate = x + length * step
            if not self.ok(candidate):
                continue
            try:
                P_candidate, _ = self.P_of(candidate)
            except SectionNotReached:
                continue
            if self.ok(P_candidate):
                yield (candidate, P_candidate, self.residual_of(candidate, P_candidate),
                       length)

    def secant(self, x, P, residual, *, steps, tolerance, coarse_eps):
        """Coarse: secant (Broyden) steps from a Jacobian at the coarse difference step."""
        A = None  # the Jacobian of F(x) = P(x) - x
        fresh = False  # whether A was computed at this x (not updated)
        taken = 0
        while taken < steps and residual >= tolerance:
            if A is None:
                A = self.J_of(x, eps=coarse_eps) - np.eye(len(x))
                fresh = True
            F = P - x
            step = np.linalg.lstsq(A, -F, rcond=None)[0]
            accepted = next((c for c in self.candidates(x, step) if c[2] < residual), None)
            if accepted is None:
                if fresh:
                    break  # the secant model does not help further: on to the fine steps
                A = None  # the updated Jacobian misled: take it afresh at this point
                continue
            candidate, P_candidate, new_residual, length = accepted
            s_ = candidate - x
            y_ = (P_candidate - candidate) - F
            A = A + np.outer(y_ - A @ s_, s_) / (s_ @ s_)  # Broyden's update
            fresh = False
            x, P, residual = candidate, P_candidate, new_residual
            taken += 1
            self.convergence.append(residual)
            self._say(f"secant (length {length:g}): residual {residual:.2e}")
        return x, P, residual

    def newton(self, x, P, residual, *, steps, tolerance):
        """Fine: Newton / Levenberg-Marquardt, a fresh Jacobian at the difference step each
        step."""
        scale = self.scale
        taken = 0
        while taken < steps and residual >= tolerance:
            # In scaled coordinates z = x / scale: A = dF/dz / scale, F = (P(x) - x) / scale.
            A = (self.J_of(x) - np.eye(len(x))) * scale[None, :] / scale[:, None]
            F = (P - x) / scale
            accepted = None
            for lam in LM_DAMPINGS:
                if lam == 0.0:
                    step = np.linalg.lstsq(A, -F, rcond=None)[0]
                else:
                    step = np.linalg.solve(A.T @ A + lam * np.eye(len(x)), -A.T @ F)
                accepted = next((c + (lam,) for c in self.candidates(x, step * scale)
                                 if c[2] < residual), None)
                if accepted:
                    break
            if accepted is None:
                self._say("newton: no step lowers the residual; stopping")
                break
            x, P, residual, length, lam = accepted
            taken += 1
            self.convergence.append(residual)
            self._say(f"newton (lambda {lam:g}, length {length:g}): residual {residual:.2e}")
        return x, P, residual


def perturbation_growth(flow: Flow, x, *, scale=None, amplitudes=(1e-6, 1e-5, 1e-4, 1e-3),
                        returns_count: int = 10, max_time: float = 10.0, seed: int = 0,
                        valid=None, returns: int = 1) -> list[dict]:
    """What the multipliers promise, tested: from the fixed point x, a perturbation of each
    amplitude (relative to ``scale``, in a random direction of the seeded generator) is
    mapped once onto the section, then followed for ``returns_count`` more returns;
    ``growth`` is the deviation from x (max over coordinates, relative) after them over the
    deviation after the first. A stable orbit shrinks every small enough perturbation by
    about max |multiplier| ** returns_count; where the map is smooth only on a smaller
    scale than the amplitude (contacts), the perturbation can grow whatever the multipliers
    say. A motion that leaves the ``valid`` set, or reaches no section, counts as growth
    inf."""
    x = np.asarray(x, dtype=float)
    scale = np.ones_like(x) if scale is None else np.asarray(scale, dtype=float)
    direction = np.random.default_rng(seed).uniform(-1.0, 1.0, len(x))
    direction /= np.max(np.abs(direction))

    def deviation(y):
        return float(np.max(np.abs(y - x) / scale))

    rows = []
    for amplitude in amplitudes:
        y = x + amplitude * direction * scale
        first, growth = None, None
        for _ in range(returns_count + 1):
            try:
                y, _ = return_map(flow, y, max_time=max_time, returns=returns)
            except SectionNotReached:
                growth = np.inf
                break
            if valid is not None and not valid(y):
                growth = np.inf
                break
            if first is None:
                first = deviation(y)
        if growth is None:
            growth = deviation(y) / first if first > 0 else 0.0
        rows.append({"amplitude": float(amplitude), "returns": returns_count,
                     "growth": float(growth)})
    return rows


class DrakeFlow(Flow):
    """A Flow over a Drake Simulator: ``get_state`` / ``set_state`` map the analysed state
    vector to and from the simulator's context."""

    def __init__(self, simulator, *, dt, get_state, set_state, section, direction=+1,
                 min_return_time=0.0, reset=None):
        self.simulator = simulator
        self.context = simulator.get_mutable_context()
        self.dt = dt
        self._get, self._set, self._section = get_state, set_state, section
        self.direction = direction
        self.min_return_time = min_return_time
        self._reset = reset
        self._n = 0

    def start(self, x):
        if self._reset is not None:
            self._reset(self.context)
        self.context.SetTime(0.0)
        self._set(self.context, x)
        self.simulator.Initialize()
        self._n = 0

    def advance(self):
        self._n += 1
        self.simulator.AdvanceTo(self._n * self.dt)

    def state(self):
        return np.array(self._get(self.context), dtype=float)

    def section(self, x):
        return self._section(x)
