"""Euler's equations, torque-free motion, polhodes and the intermediate-axis instability.

Mason 2001, sections 8.3-8.7. In body coordinates at the centre of mass, the
rotational Newton-Euler equation is (eq. 8.54, 8.97)

.. math:: N = I \\dot\\omega + \\omega \\times (I \\omega),

which for a principal inertia ``diag(I1, I2, I3)`` becomes Euler's equations
(eq. 8.56, and with N = 0 eq. 8.100-8.102)

.. math:: I_1 \\dot\\omega_1 + (I_3 - I_2)\\,\\omega_2 \\omega_3 = N_1

and cyclically.

With zero torque the angular momentum ``L = I w`` (fixed in space) and the
kinetic energy ``T = 1/2 w^T I w`` are conserved (eq. 8.103-8.104), and ``w``
moves on the inertia ellipsoid along a polhode. Spin about the intermediate
principal axis is unstable (exercise 8.2).

Examples
--------
>>> import sympy as sp
>>> from mechmanip.symbolic.euler import principal_euler_equations
>>> I1, I2, I3 = sp.symbols("I1 I2 I3", positive=True)
>>> w = sp.symbols("w1:4")
>>> principal_euler_equations((I1, I2, I3), w)[0]
w2*w3*(I2 - I3)/I1
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from mechmanip._values import ArrayValue
from mechmanip.errors import ShapeError, SolverError, ValidationError
from mechmanip.symbolic._checks import column_vector
from mechmanip.symbolic.compile import to_numpy
from mechmanip.symbolic.inertia import check_inertia
from mechmanip.tolerances import EVENT_HOLD_FRACTION, ODE_ATOL, ODE_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector

__all__ = [
    "SpinStability",
    "SpinStatus",
    "TorqueFreeMotion",
    "angular_acceleration",
    "euler_torque",
    "newton_euler",
    "polhode",
    "principal_euler_equations",
    "spin_stability",
    "torque_free_motion",
]


def euler_torque(inertia: Any, omega: Any, omega_dot: Any) -> sp.ImmutableMatrix:
    """Torque ``N = I w' + w x (I w)`` needed for a given angular acceleration (eq. 8.54).

    All vectors are in body coordinates at the centre of mass.

    Parameters
    ----------
    inertia : sympy matrix, shape (3, 3)
        Angular inertia about the centre of mass (any symmetric matrix).
    omega, omega_dot : sympy 3-vectors
        Angular velocity and acceleration.

    Returns
    -------
    sympy.ImmutableMatrix, shape (3, 1)

    Examples
    --------
    >>> import sympy as sp
    >>> w = sp.Matrix(sp.symbols("w1:4"))
    >>> euler_torque(sp.diag(1, 2, 3), w, [0, 0, 0]).T
    Matrix([[w2*w3, -2*w1*w3, w1*w2]])
    """
    Im = check_inertia(inertia)
    w, wd = column_vector(omega, 3, "omega"), column_vector(omega_dot, 3, "omega_dot")
    return sp.ImmutableMatrix((Im * wd + w.cross(Im * w)).applyfunc(sp.expand))


def angular_acceleration(inertia: Any, omega: Any, torque: Any = (0, 0, 0)) -> sp.ImmutableMatrix:
    """Angular acceleration ``w' = I^-1 (N - w x I w)`` from Euler's equation (eq. 8.54, 8.97).

    Parameters
    ----------
    inertia : sympy matrix, shape (3, 3)
        Non-singular angular inertia about the centre of mass.
    omega : sympy 3-vector
        Angular velocity (body coordinates).
    torque : sympy 3-vector
        Applied moment about the centre of mass (body coordinates), default 0.

    Returns
    -------
    sympy.ImmutableMatrix, shape (3, 1)

    Raises
    ------
    ValidationError
        If the inertia is singular.

    Examples
    --------
    >>> import sympy as sp
    >>> w = sp.symbols("w1:4")
    >>> angular_acceleration(sp.diag(1, 2, 3), w).T
    Matrix([[-w2*w3, w1*w3, -w1*w2/3]])
    """
    Im = check_inertia(inertia)
    if Im.det() == 0:
        raise ValidationError("Expected a non-singular inertia matrix (det I = 0)")
    w, n = column_vector(omega, 3, "omega"), column_vector(torque, 3, "torque")
    rhs = n - w.cross(Im * w)
    diagonal = Im.is_diagonal()
    out = sp.Matrix([rhs[i] / Im[i, i] for i in range(3)]) if diagonal else Im.LUsolve(rhs)
    return sp.ImmutableMatrix(out.applyfunc(sp.expand))


def principal_euler_equations(
    moments: Sequence[Any], omega: Sequence[Any], torque: Sequence[Any] = (0, 0, 0)
) -> sp.ImmutableMatrix:
    """Euler's equations for a principal inertia, solved for ``w'`` (eq. 8.56, 8.100-8.102).

    ``w1' = ((I2 - I3) w2 w3 + N1) / I1`` and cyclically.

    Parameters
    ----------
    moments : (I1, I2, I3)
        Principal moments (symbols or numbers; numbers must be positive).
    omega : (w1, w2, w3)
        Angular velocity along the principal axes.
    torque : (N1, N2, N3)
        Applied moment along the principal axes.

    Returns
    -------
    sympy.ImmutableMatrix, shape (3, 1)

    Raises
    ------
    ValidationError
        If a numeric moment is not positive.

    Examples
    --------
    >>> import sympy as sp
    >>> principal_euler_equations((1, 2, 3), sp.symbols("a b c"), (1, 0, 0)).T
    Matrix([[-b*c + 1, a*c, -a*b/3]])
    """
    if len(moments) != 3 or len(omega) != 3 or len(torque) != 3:
        raise ShapeError("Expected three moments, three rates and three torques")
    I1, I2, I3 = (sp.sympify(m) for m in moments)
    for i, m in enumerate((I1, I2, I3)):
        if m.is_number and not m.is_positive:
            raise ValidationError(f"Expected positive principal moments, got I{i + 1} = {m}")
    w1, w2, w3 = (sp.sympify(w) for w in omega)
    N1, N2, N3 = (sp.sympify(n) for n in torque)
    return sp.ImmutableMatrix(
        [
            ((I2 - I3) * w2 * w3 + N1) / I1,
            ((I3 - I1) * w3 * w1 + N2) / I2,
            ((I1 - I2) * w1 * w2 + N3) / I3,
        ]
    )


def newton_euler(
    mass: Any, inertia: Any, omega: Any, force: Any, torque: Any
) -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix]:
    """Newton-Euler equations of a free body: ``(a, w')`` from an applied wrench (eq. 8.96-8.97).

    The force gives the centre-of-mass acceleration ``a = F / m`` (any frame);
    the moment about the centre of mass gives ``w'`` by Euler's equation (body
    coordinates).

    Examples
    --------
    >>> import sympy as sp
    >>> a, wd = newton_euler(2, sp.eye(3), [0, 0, 1], [0, 0, -4], [1, 0, 0])
    >>> a.T, wd.T
    (Matrix([[0, 0, -2]]), Matrix([[1, 0, 0]]))
    """
    m = sp.sympify(mass)
    if m.is_number and not m.is_positive:
        raise ValidationError(f"Expected a positive mass, got {m}")
    F = column_vector(force, 3, "force")
    return sp.ImmutableMatrix(F / m), angular_acceleration(inertia, omega, torque)


@dataclass(frozen=True, slots=True, eq=False)
class TorqueFreeMotion(ArrayValue):
    """A numerically integrated torque-free rotation and its conserved quantities.

    Attributes
    ----------
    t : numpy.ndarray, shape (k,)
        Times.
    omega : numpy.ndarray, shape (k, 3)
        Angular velocity in body coordinates (its path is the polhode, on the
        ellipsoid ``w^T I w = 2T``).
    rotation : numpy.ndarray, shape (k, 3, 3)
        Body orientation (body to world), starting at the identity.
    momentum : numpy.ndarray, shape (k, 3)
        Angular momentum in world coordinates, ``R I w`` (conserved).
    energy : numpy.ndarray, shape (k,)
        Kinetic energy ``1/2 w^T I w`` (conserved).
    inertia : numpy.ndarray, shape (3, 3)
        The inertia used.

    Examples
    --------
    >>> m = torque_free_motion([[1, 0, 0], [0, 2, 0], [0, 0, 3]], [0.1, 1.0, 0.1], 5.0)
    >>> bool(m.momentum_drift < 1e-8 and m.energy_drift < 1e-8)
    True
    """

    t: FloatArray
    omega: FloatArray
    rotation: FloatArray
    momentum: FloatArray
    energy: FloatArray
    inertia: FloatArray

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def momentum_drift(self) -> float:
        """Largest ``|L(t) - L(0)| / |L(0)|``.

        Examples
        --------
        >>> torque_free_motion(np.eye(3), [0, 0, 1], 1.0).momentum_drift < 1e-12
        True
        """
        L0 = self.momentum[0]
        return float(np.max(np.linalg.norm(self.momentum - L0, axis=1)) / np.linalg.norm(L0))

    @property
    def energy_drift(self) -> float:
        """Largest ``|T(t) - T(0)| / T(0)``.

        Examples
        --------
        >>> torque_free_motion(np.eye(3), [0, 0, 1], 1.0).energy_drift < 1e-12
        True
        """
        return float(np.max(np.abs(self.energy - self.energy[0])) / self.energy[0])


def _skew(w: FloatArray) -> FloatArray:
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def torque_free_motion(
    inertia: ArrayLike,
    omega0: ArrayLike,
    duration: float,
    *,
    samples: int = 400,
    rtol: float = ODE_RTOL,
    atol: float = ODE_ATOL,
) -> TorqueFreeMotion:
    """Integrate torque-free rotation (eq. 8.98-8.104) with SciPy, tracking orientation.

    State: body angular velocity and orientation ``R`` (``R' = R [w]x``); the
    angular acceleration comes from :func:`angular_acceleration`, compiled by
    :mod:`mechmanip.symbolic.compile`.

    Parameters
    ----------
    inertia : array_like, shape (3, 3)
        Non-singular inertia about the centre of mass, in body coordinates.
    omega0 : array_like, shape (3,)
        Initial angular velocity (body coordinates), not zero.
    duration : float
        Integration time (> 0).
    samples : int
        Number of output times (default 400).
    rtol, atol : float
        ``solve_ivp`` (DOP853) tolerances.

    Returns
    -------
    TorqueFreeMotion

    Raises
    ------
    ValidationError
        For a singular inertia, zero initial rate or non-positive duration.
    SolverError
        If the integrator fails.

    Examples
    --------
    >>> m = torque_free_motion(np.diag([1.0, 2.0, 3.0]), [1.0, 0.0, 0.0], 2.0, samples=3)
    >>> m.omega.round(9).tolist()
    [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    """
    from scipy.integrate import solve_ivp

    Ia = as_finite_array(inertia, name="inertia", shape=(3, 3))
    check_inertia(sp.Matrix(Ia))
    if abs(np.linalg.det(Ia)) == 0.0:
        raise ValidationError("Expected a non-singular inertia matrix (det I = 0)")
    w0 = as_vector(omega0, 3, name="omega0")
    if not np.any(w0):
        raise ValidationError("Expected a non-zero initial angular velocity")
    if not np.isfinite(duration) or duration <= 0:
        raise ValidationError(f"Expected a positive duration, got {duration!r}")
    if not isinstance(samples, int) or samples < 2:
        raise ValidationError(f"Expected samples as an int >= 2, got {samples!r}")
    w = sp.symbols("w1:4", real=True)
    acc = to_numpy(angular_acceleration(sp.Matrix(Ia), w), w, backend="math")

    def rhs(_t: float, y: FloatArray) -> FloatArray:
        om = y[:3]
        R = y[3:].reshape(3, 3)
        return np.concatenate([np.array(acc(*om)), (R @ _skew(om)).ravel()])

    y0 = np.concatenate([w0, np.eye(3).ravel()])
    t_eval = np.linspace(0.0, float(duration), samples)
    sol = solve_ivp(
        rhs, (0.0, float(duration)), y0, method="DOP853", rtol=rtol, atol=atol, t_eval=t_eval
    )
    if not sol.success:
        raise SolverError(f"solve_ivp failed: {sol.message}")
    om = sol.y[:3].T.copy()
    R = sol.y[3:].T.reshape(-1, 3, 3).copy()
    L = np.einsum("kij,jl,kl->ki", R, Ia, om)
    T = 0.5 * np.einsum("ki,ij,kj->k", om, Ia, om)
    return TorqueFreeMotion(sol.t.copy(), om, R, L, T, Ia.copy())


def polhode(
    inertia: ArrayLike,
    omega0: ArrayLike,
    *,
    max_duration: float = 1e3,
    samples: int = 400,
    rtol: float = ODE_RTOL,
    atol: float = ODE_ATOL,
) -> FloatArray:
    """One closed polhode: the body angular velocity over one period (Mason 2001, 8.7).

    Integrates the torque-free Euler equations until ``w`` returns to
    ``omega0`` (detected as the zero crossing of ``(w - w0) . w'(0)`` from
    below), then resamples that period at ``samples`` equal time steps.

    Parameters
    ----------
    inertia : array_like, shape (3, 3)
        Non-singular inertia about the centre of mass.
    omega0 : array_like, shape (3,)
        Initial angular velocity.
    max_duration : float
        Give up after this time (a separatrix has an infinite period).
    samples : int
        Points on the returned curve.
    rtol, atol : float
        ``solve_ivp`` tolerances.

    Returns
    -------
    numpy.ndarray, shape (samples, 3)
        The polhode; a single repeated point for steady spin about a principal
        axis.

    Raises
    ------
    SolverError
        If no period is found within ``max_duration``.

    Examples
    --------
    >>> p = polhode(np.diag([1.0, 2.0, 3.0]), [1.0, 0.1, 0.0])
    >>> bool(np.allclose(p[0], p[-1], atol=1e-6))
    True
    """
    from scipy.integrate import solve_ivp

    Ia = as_finite_array(inertia, name="inertia", shape=(3, 3))
    check_inertia(sp.Matrix(Ia))
    if abs(np.linalg.det(Ia)) == 0.0:
        raise ValidationError("Expected a non-singular inertia matrix (det I = 0)")
    w0 = as_vector(omega0, 3, name="omega0")
    if not isinstance(samples, int) or samples < 2:
        raise ValidationError(f"Expected samples as an int >= 2, got {samples!r}")
    w = sp.symbols("w1:4", real=True)
    acc = to_numpy(angular_acceleration(sp.Matrix(Ia), w), w, backend="math")
    a0 = np.array(acc(*w0), dtype=np.float64)
    if np.linalg.norm(a0) <= atol * max(1.0, float(np.linalg.norm(w0))) ** 2:
        return np.tile(w0, (samples, 1))

    def rhs(_t: float, y: FloatArray) -> FloatArray:
        return np.array(acc(*y), dtype=np.float64)

    # ignore the trivial zero at t = 0: the event is held positive for a short time
    t_min = EVENT_HOLD_FRACTION * float(np.linalg.norm(w0) / np.linalg.norm(a0))

    def back(t: float, y: FloatArray) -> float:
        return float((y - w0) @ a0) if t > t_min else 1.0

    event: Any = back  # solve_ivp reads these attributes off the event function
    event.terminal = True
    event.direction = 1
    sol = solve_ivp(
        rhs, (0.0, max_duration), w0, method="DOP853", rtol=rtol, atol=atol, events=event
    )
    if sol.status != 1 or len(sol.t_events[0]) == 0:
        raise SolverError(f"No period found within max_duration = {max_duration}")
    period = float(sol.t_events[0][0])
    dense = solve_ivp(
        rhs,
        (0.0, period),
        w0,
        method="DOP853",
        rtol=rtol,
        atol=atol,
        t_eval=np.linspace(0.0, period, samples),
    )
    return np.asarray(dense.y.T, dtype=np.float64)


class SpinStatus(enum.Enum):
    """Linearised stability of steady spin about a principal axis (a classification).

    Not a decision status of :class:`mechmanip.results.Status`: a spin's
    stability is a property with four outcomes (unstable, neutral, degenerate,
    or undetermined while the moments are symbols), none of which is a yes or
    no to a question with a certificate, and no solver runs. So it stays its
    own classification enum, and :class:`SpinStability` is not a result.

    Examples
    --------
    >>> SpinStatus("neutral") is SpinStatus.NEUTRAL
    True
    """

    UNSTABLE = "unstable"
    NEUTRAL = "neutral"  # purely imaginary eigenvalues: linearly (marginally) stable
    DEGENERATE = "degenerate"  # a zero eigenvalue pair: equal moments
    UNDETERMINED = "undetermined"  # the sign depends on symbols


@dataclass(frozen=True, slots=True)
class SpinStability:
    """Linearisation of torque-free Euler equations about steady spin ``w = s e_k``.

    Attributes
    ----------
    axis : int
        Principal axis index k (0, 1 or 2).
    jacobian : sympy.ImmutableMatrix, shape (3, 3)
        Jacobian of ``w'`` at the steady spin.
    eigenvalues : tuple of sympy.Expr
        Its eigenvalues: ``0`` and ``+-s sqrt((I_k - I_i)(I_j - I_k) / (I_i I_j))``.
    growth_squared : sympy.Expr
        ``lambda**2`` of the transverse pair; positive means exponential growth.
    status : SpinStatus
        The verdict when the sign of ``growth_squared`` is known.

    Examples
    --------
    >>> spin_stability((1, 2, 3), 1).status
    <SpinStatus.UNSTABLE: 'unstable'>
    """

    axis: int
    jacobian: sp.ImmutableMatrix
    eigenvalues: tuple[sp.Expr, ...]
    growth_squared: sp.Expr
    status: SpinStatus


def spin_stability(moments: Sequence[Any], axis: int, *, spin: Any = 1) -> SpinStability:
    """Linearised stability of spin about a principal axis (Mason 2001, exercise 8.2).

    Perturbing ``w = s e_k + d`` in the torque-free Euler equations gives, for
    the two transverse components ``i, j``, ``lambda**2 = s**2 (I_k - I_i)(I_j -
    I_k) / (I_i I_j)`` (indices cyclic): positive, i.e. unstable, exactly when
    ``I_k`` lies strictly between the other two moments.

    Parameters
    ----------
    moments : (I1, I2, I3)
        Principal moments (numbers or symbols).
    axis : int
        0, 1 or 2.
    spin : sympy expression
        Spin rate s (default 1).

    Returns
    -------
    SpinStability

    Examples
    --------
    >>> [spin_stability((1, 2, 3), k).status.value for k in range(3)]
    ['neutral', 'unstable', 'neutral']
    """
    if axis not in (0, 1, 2):
        raise ValidationError(f"Expected axis 0, 1 or 2, got {axis!r}")
    w = sp.symbols("w1:4", real=True)
    f = principal_euler_equations(moments, w)
    J = f.jacobian(sp.Matrix(w))
    point = {w[i]: (sp.sympify(spin) if i == axis else 0) for i in range(3)}
    Js = sp.ImmutableMatrix(J.subs(point).applyfunc(sp.simplify))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    g2 = sp.factor(Js[i, j] * Js[j, i])
    lam = sp.sqrt(g2)
    eig = (sp.Integer(0), lam, -lam)
    if g2.is_positive:
        status = SpinStatus.UNSTABLE
    elif g2.is_negative:
        status = SpinStatus.NEUTRAL
    elif g2.is_zero:
        status = SpinStatus.DEGENERATE
    else:
        status = SpinStatus.UNDETERMINED
    return SpinStability(axis, Js, eig, g2, status)
