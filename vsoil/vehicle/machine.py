"""A multi-axle machine on the half-space: wheels coupled through the body and the ground.

The paper's vehicle (Hildebrand et al. [1]_, eqs 19-30) is a quarter car on one
contact. Here a rigid body (bounce z, pitch theta, optionally roll phi) rests on
N wheels; each wheel has an unsprung mass m_w, a suspension (stiffness k_w,
viscous damping c_w) and a hysteretic tyre k*_w = k_tire (1 + i eta_tire), as in
:mod:`vsoil.vehicle.quarter_car`. Wheel w sits at (x_w, y_w) from the centre of gravity (x
forward, y to the left). Time convention e^{+i omega t}; displacements of the
body, the unsprung masses and the tyre bases are upward positive, the soil
displacement under a contact and the contact force are compression positive (as
in :mod:`vsoil.interaction.linear`).

Vehicle side (from the tyre bases up). The body displacement under wheel w is
B_w = z + x_w theta + y_w phi = (T b)_w. With the suspension forces Q (on the
body, upward), the body obeys -omega^2 M_b b = T^T Q, so B = G_b Q with the body
compliance G_b = -T (omega^2 M_b)^{-1} T^T; the suspension gives U = B + S^{-1} Q
(S = diag(k_w + i omega c_w)); the unsprung masses give F = Q - m omega^2 U. So

.. math::
   K_a = (S^{-1} + G_b)^{-1} - \\operatorname{diag}(m_w\\omega^2),\\qquad
   U = K_a^{-1} F,\\qquad Y_{veh} = U + \\operatorname{diag}(1/k^*_w) F ,

the matrix generalisation of K_a in :func:`vsoil.vehicle.quarter_car_stiffness`.

Its parts, re-exported here: the roughness under each wheel (the two tracks' coherence and each
patch's contact filter) is :mod:`vsoil.vehicle.machine_roughness`; the coupled solve with the
ground compliance matrix and its spectra (:func:`solve`, :class:`MachineSolution`) is
:mod:`vsoil.vehicle.machine_solve`.

References
----------
.. [1] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, J. Terramechanics 45
   (2008) 121-136.
.. [2] T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, ch. 5
   (pitch and bounce of a two-axle body, dynamic index).
.. [3] J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, 2001, ch. 7.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import linalg

from vsoil._docstrings import expand_module, library
from vsoil.checks import finite, nonnegative, positive, positive_scalar
from vsoil.vehicle.machine_roughness import (  # noqa: F401  (re-exported)
    contact_filter_gain, isotropic_coherence, isotropic_coherence_quadrature, wheel_inputs)
from vsoil.vehicle.machine_solve import MachineSolution, _respond, solve  # noqa: F401  (re-exported)

__all__ = [
    "GRAVITY",
    "Wheel",
    "Machine",
    "MachineSolution",
    "pitch_bounce_frequencies",
    "machine_from_axles",
    "machine_from_vehicle",
    "isotropic_coherence",
    "isotropic_coherence_quadrature",
    "wheel_inputs",
    "contact_filter_gain",
    "solve",
]

#: Standard gravity [m/s^2].
GRAVITY = 9.80665


# ---------------------------------------------------------------------------
# the machine
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Wheel:
    """One wheel: position on the body, unsprung mass, suspension, tyre and contact patch.

    Parameters
    ----------
    x : float
        Longitudinal position from the centre of gravity, forward positive [m].
    y : float
        Lateral position from the centre of gravity, left positive; wheels with
        y < 0 run on the second (right) track [m].
    unsprung_mass : float
        Unsprung mass m_w, >= 0 [kg].
    tire_stiffness : float
        Tyre stiffness k_tire, > 0; ``inf`` for a rigid wheel [N/m].
    tire_loss_factor : float
        Tyre loss factor eta_tire, >= 0 [-].
    suspension_stiffness : float
        Suspension stiffness k_susp, > 0; ``inf`` for an unsuspended axle [N/m].
    suspension_damping : float
        Suspension damping coefficient C_susp, >= 0 [N s/m].
    contact_radius : float
        Radius of the equivalent circular contact patch :term:`r`
        (:func:`vsoil.vehicle.tyre.contact_radius`), > 0 [m].
    """

    x: float
    y: float
    unsprung_mass: float
    tire_stiffness: float
    tire_loss_factor: float
    suspension_stiffness: float
    suspension_damping: float
    contact_radius: float

    def __post_init__(self):
        finite("x", self.x)
        finite("y", self.y)
        nonnegative("unsprung_mass", self.unsprung_mass)
        nonnegative("tire_loss_factor", self.tire_loss_factor)
        nonnegative("suspension_damping", self.suspension_damping)
        positive_scalar("contact_radius", self.contact_radius)
        for name in ("tire_stiffness", "suspension_stiffness"):
            v = float(getattr(self, name))
            if not v > 0 or math.isnan(v):
                raise ValueError(f"{name} must be > 0 (inf allowed), got {v!r}")


@dataclass(frozen=True)
class Machine:
    """A rigid body with bounce, pitch and (optionally) roll on several wheels.

    Parameters
    ----------
    body_mass : float
        Sprung (body) mass M, > 0 [kg].
    pitch_inertia : float
        Pitch moment of inertia about the centre of gravity I_theta, > 0 [kg m^2].
    wheels : tuple of Wheel
        The wheels, at least one.
    roll_inertia : float, optional
        Roll moment of inertia I_phi, > 0; needed when a wheel has y != 0, when the
        roll degree of freedom is kept [kg m^2].
    driver_x : float, optional
        Longitudinal position of the driver's seat on the body [m].
    driver_y : float, optional
        Lateral position of the driver's seat on the body [m].
    """

    body_mass: float
    pitch_inertia: float
    wheels: tuple
    roll_inertia: float = None
    driver_x: float = 0.0
    driver_y: float = 0.0

    def __post_init__(self):
        positive_scalar("body_mass", self.body_mass)
        positive_scalar("pitch_inertia", self.pitch_inertia)
        if len(self.wheels) == 0 or not all(isinstance(w, Wheel) for w in self.wheels):
            raise ValueError("wheels must be a non-empty sequence of Wheel")
        object.__setattr__(self, "wheels", tuple(self.wheels))
        if self.has_roll:
            if self.roll_inertia is None:
                raise ValueError("roll_inertia is required when a wheel has y != 0")
            positive_scalar("roll_inertia", self.roll_inertia)
        rigid = sum(np.isinf(float(w.suspension_stiffness)) for w in self.wheels)
        if rigid > len(self.body_dofs):
            raise ValueError(f"{rigid} wheels without suspension (k_susp = inf) on a body with "
                             f"{len(self.body_dofs)} degrees of freedom: give finite suspensions")
        finite("driver_x", self.driver_x)
        finite("driver_y", self.driver_y)

    @property
    def n_wheels(self):
        """Number of wheels N [-]."""
        return len(self.wheels)

    @property
    def has_roll(self):
        """Whether the body has a roll degree of freedom (some wheel off the centre line)."""
        return any(float(w.y) != 0.0 for w in self.wheels)

    @property
    def body_dofs(self):
        """Names of the body degrees of freedom: bounce, pitch and, with two tracks, roll."""
        return ("bounce", "pitch", "roll") if self.has_roll else ("bounce", "pitch")

    def positions(self):
        """Return the wheel positions (x, y) from the centre of gravity.

        Returns
        -------
        numpy.ndarray
            Shape (N, 2) [m].
        """
        return np.array([[float(w.x), float(w.y)] for w in self.wheels])

    def radii(self):
        """Return the contact radii of the wheels.

        Returns
        -------
        numpy.ndarray
            Shape (N,), :term:`r` [m].
        """
        return np.array([float(w.contact_radius) for w in self.wheels])

    def kinematic_matrix(self, x=None, y=None):
        """Return T, the body displacement at points (x, y) per body degree of freedom.

        Row w is (1, x_w, y_w) (roll column only with :attr:`has_roll`): the upward
        displacement z + x theta + y phi (theta nose up, phi left side up).

        Parameters
        ----------
        x : array_like, optional
            Longitudinal positions [m]; default those of the wheels.
        y : array_like, optional
            Lateral positions [m]; default those of the wheels.

        Returns
        -------
        numpy.ndarray
            Shape (n_points, n_body_dofs) [-, m, m].
        """
        p = self.positions()
        x = p[:, 0] if x is None else np.atleast_1d(np.asarray(x, float))
        y = p[:, 1] if y is None else np.atleast_1d(np.asarray(y, float))
        cols = [np.ones_like(x), x] + ([y] if self.has_roll else [])
        return np.stack(cols, axis=1)

    def body_inertia(self):
        """Return the diagonal of the body mass matrix M_b about the centre of gravity.

        Returns
        -------
        numpy.ndarray
            (M, I_theta[, I_phi]) [kg, kg m^2, kg m^2].
        """
        m = [float(self.body_mass), float(self.pitch_inertia)]
        if self.has_roll:
            m.append(float(self.roll_inertia))
        return np.array(m)

    def _vec(self, name):
        return np.array([float(getattr(w, name)) for w in self.wheels])

    def static_wheel_loads(self, g=GRAVITY):
        r"""Compute the static wheel loads on rigid ground from the mass distribution.

        The body rests on the suspension and tyre springs in series,
        k_eq = 1/(1/k_susp + 1/k_tire); its static deflection b solves
        T^T diag(k_eq) T b = (M g, 0[, 0]) (weight at the centre of gravity), and the
        load of wheel w is k_eq,w (T b)_w + m_w g. For two axles on one track this
        is the statically determinate M g b/L, M g a/L, whatever the stiffnesses;
        with more supports it is the compatibility solution of the springs.

        Parameters
        ----------
        g : float, optional
            Gravitational acceleration [m/s^2].

        Returns
        -------
        numpy.ndarray
            Static load W_w of each wheel [N].

        Raises
        ------
        ValueError
            If the supports cannot carry the body (singular stiffness, e.g. one axle
            without pitch restraint).
        """
        g = positive_scalar("g", g)
        T = self.kinematic_matrix()
        with np.errstate(divide="ignore"):
            k_eq = 1.0 / (1.0 / self._vec("suspension_stiffness") + 1.0 / self._vec("tire_stiffness"))
        if not np.all(np.isfinite(k_eq)):
            raise ValueError("static loads need a finite spring (suspension or tyre) at every wheel")
        Kb = T.T @ (k_eq[:, None] * T)
        rhs = np.zeros(T.shape[1])
        rhs[0] = float(self.body_mass) * g
        if np.linalg.cond(Kb) > 1e12:
            raise ValueError("the wheels do not support the body in bounce, pitch and roll "
                             "(statically unstable arrangement)")
        b = np.linalg.solve(Kb, rhs)
        return k_eq * (T @ b) + self._vec("unsprung_mass") * g

    def with_contact_radii(self, inflation_pressure, carcass_pressure=0.0, loads=None, g=GRAVITY):
        """Return a copy whose contact radii follow from the wheel loads and the tyre pressures.

        r_w = :func:`vsoil.vehicle.tyre.contact_radius` (W_w, p_i, p_c): the mean contact
        pressure p_i + p_c carries the load (Koolen & Kuipers 1983).

        Parameters
        ----------
        inflation_pressure : float or array_like
            Inflation pressure p_i per wheel (or one for all) [Pa].
        carcass_pressure : float or array_like, optional
            Carcass-stiffness contribution p_c per wheel (or one for all) [Pa].
        loads : array_like, optional
            Wheel loads W_w; default :meth:`static_wheel_loads` [N].
        g : float, optional
            Gravitational acceleration for the static loads [m/s^2].

        Returns
        -------
        Machine
            The machine with the new contact radii.
        """
        from dataclasses import replace

        from vsoil.vehicle import tyre

        W = self.static_wheel_loads(g) if loads is None else positive("loads", loads)
        if W.shape != (self.n_wheels,):
            raise ValueError(f"loads must have shape ({self.n_wheels},), got {W.shape}")
        r = np.broadcast_to(tyre.contact_radius(W, inflation_pressure, carcass_pressure), W.shape)
        wheels = tuple(replace(w, contact_radius=float(rw)) for w, rw in zip(self.wheels, r))
        return replace(self, wheels=wheels)

    def rigid_ground_modes(self):
        """Compute the undamped natural frequencies and modes on rigid ground.

        Generalised eigenproblem K phi = omega^2 M phi (scipy.linalg.eigh) of the
        degrees of freedom (body, then unsprung masses) with the suspensions
        between body and unsprung masses and the tyres (real k_tire) to fixed
        ground. Needs finite stiffnesses and unsprung masses > 0.

        Returns
        -------
        frequency : numpy.ndarray
            Natural frequencies, ascending [Hz].
        modes : numpy.ndarray
            Mode shapes as columns, M-orthonormal [m/sqrt(kg)].
        """
        ks, kt, m = self._vec("suspension_stiffness"), self._vec("tire_stiffness"), self._vec("unsprung_mass")
        if not (np.all(np.isfinite(ks)) and np.all(np.isfinite(kt)) and np.all(m > 0)):
            raise ValueError("rigid_ground_modes needs finite stiffnesses and unsprung masses > 0")
        T = self.kinematic_matrix()
        nb, n = T.shape[1], self.n_wheels
        K = np.zeros((nb + n, nb + n))
        K[:nb, :nb] = T.T @ (ks[:, None] * T)
        K[:nb, nb:] = -T.T * ks[None, :]
        K[nb:, :nb] = K[:nb, nb:].T
        K[nb:, nb:] = np.diag(ks + kt)
        M = np.diag(np.concatenate([self.body_inertia(), m]))
        w2, modes = linalg.eigh(K, M)
        return np.sqrt(np.maximum(w2, 0.0)) / (2.0 * np.pi), modes

    def above_tyre_stiffness(self, omega):
        r"""Compute K_a, the dynamic stiffness matrix at the unsprung masses of all above the tyres.

        .. math:: K_a = \left(S^{-1} - T(\omega^2 M_b)^{-1}T^T\right)^{-1}
           - \operatorname{diag}(m_w\omega^2)

        {omega_to_stiffness_matrix}
        """
        omega = positive("omega", omega)
        w2 = omega**2
        T = self.kinematic_matrix()
        Gb = -np.einsum("ik,k,jk->ij", T, 1.0 / self.body_inertia(), T)
        s = self._vec("suspension_stiffness")[None, :] + 1j * omega[:, None] * self._vec("suspension_damping")[None, :]
        Ca = Gb[None, :, :] / w2[:, None, None] + 0j
        idx = np.arange(self.n_wheels)
        rigid = np.isinf(self._vec("suspension_stiffness"))
        Ca[:, idx[~rigid], idx[~rigid]] += 1.0 / s[:, ~rigid]
        Ka = np.linalg.inv(Ca)
        Ka[:, idx, idx] -= w2[:, None] * self._vec("unsprung_mass")[None, :]
        return Ka

    def tyre_compliance(self):
        """Return 1/k*_w for each wheel, 0 for a rigid wheel.

        Returns
        -------
        numpy.ndarray
            Shape (N,), complex [m/N].
        """
        k = self._vec("tire_stiffness")
        rigid = np.isinf(k)
        out = np.zeros(k.shape, complex)
        out[~rigid] = 1.0 / (k[~rigid] * (1.0 + 1j * self._vec("tire_loss_factor")[~rigid]))
        return out

    def base_compliance(self, omega):
        """Compute the vehicle compliance matrix at the tyre bases, Y_veh = C_veh F.

        C_veh = diag(1/k*) + K_a^{-1}: tyres in series with all above them. It is
        singular at the natural frequencies on rigid ground.

        {omega_to_compliance_matrix}
        """
        C = np.linalg.inv(self.above_tyre_stiffness(omega))
        idx = np.arange(self.n_wheels)
        C[:, idx, idx] += self.tyre_compliance()[None, :]
        return C

    def dynamic_stiffness(self, omega):
        """Compute the vehicle dynamic stiffness matrix at the tyre bases, F = K_veh Y_veh.

        K_veh = (diag(1/k*) + K_a^{-1})^{-1}; for one wheel on a bounce-only body it is
        eq (19) (:func:`vsoil.vehicle.quarter_car_stiffness`).

        {omega_to_stiffness_matrix}
        """
        return np.linalg.inv(self.base_compliance(omega))


def pitch_bounce_frequencies(mass, pitch_inertia, k_front, k_rear, a, b):
    r"""Compute the pitch and bounce natural frequencies of a two-axle rigid body on springs.

    Gillespie (1992) ch. 5: with the ride rates k_f at a forward and k_r at b behind
    the centre of gravity, mass M and pitch inertia I = M k^2,

    .. math::
       \alpha = \frac{k_f + k_r}{M},\quad \beta = \frac{k_f a - k_r b}{M},\quad
       \gamma = \frac{k_f a^2 + k_r b^2}{I},\qquad
       \omega^2_{1,2} = \frac{\alpha+\gamma}{2} \mp
       \sqrt{\frac{(\alpha-\gamma)^2}{4} + \frac{\beta^2}{k^2}} .

    Parameters
    ----------
    mass : float
        Body mass M [kg].
    pitch_inertia : float
        Pitch inertia I about the centre of gravity [kg m^2].
    k_front : float
        Front ride rate k_f [N/m].
    k_rear : float
        Rear ride rate k_r [N/m].
    a : float
        Distance from the centre of gravity forward to the front axle [m].
    b : float
        Distance from the centre of gravity back to the rear axle [m].

    Returns
    -------
    numpy.ndarray
        The two natural frequencies (lower, upper) [Hz].
    """
    M, I = positive_scalar("mass", mass), positive_scalar("pitch_inertia", pitch_inertia)
    kf, kr = positive_scalar("k_front", k_front), positive_scalar("k_rear", k_rear)
    a, b = positive_scalar("a", a), positive_scalar("b", b)
    al, be, ga = (kf + kr) / M, (kf * a - kr * b) / M, (kf * a * a + kr * b * b) / I
    root = math.sqrt(0.25 * (al - ga) ** 2 + be * be * M / I)
    w2 = np.array([0.5 * (al + ga) - root, 0.5 * (al + ga) + root])
    return np.sqrt(w2) / (2.0 * np.pi)


def machine_from_axles(*, body_mass, pitch_inertia, axle_x, unsprung_mass, tire_stiffness,
                       tire_loss_factor, suspension_stiffness, suspension_damping, contact_radius,
                       track_width=None, roll_inertia=None, driver_x=0.0, driver_y=0.0):
    """Build a :class:`Machine` from per-axle data: one wheel per axle, or two with a track width.

    Per-axle values (sequences of the length of ``axle_x``, or scalars for all)
    describe one wheel; with ``track_width`` every axle gets a left (y = +t/2) and
    a right (y = -t/2) wheel with those values.

    Parameters
    ----------
    body_mass : float
        Body mass M [kg].
    pitch_inertia : float
        Pitch inertia I_theta [kg m^2].
    axle_x : sequence of float
        Axle positions from the centre of gravity, forward positive [m].
    unsprung_mass : float or sequence of float
        Unsprung mass per wheel [kg].
    tire_stiffness : float or sequence of float
        Tyre stiffness per wheel [N/m].
    tire_loss_factor : float or sequence of float
        Tyre loss factor [-].
    suspension_stiffness : float or sequence of float
        Suspension stiffness per wheel [N/m].
    suspension_damping : float or sequence of float
        Suspension damping per wheel [N s/m].
    contact_radius : float or sequence of float
        Contact radius per wheel [m].
    track_width : float, optional
        Distance between the left and right wheels of an axle [m].
    roll_inertia : float, optional
        Roll inertia, required with ``track_width`` [kg m^2].
    driver_x : float, optional
        Driver's seat, longitudinal [m].
    driver_y : float, optional
        Driver's seat, lateral [m].

    Returns
    -------
    Machine
        The machine.
    """
    ax = finite("axle_x", np.atleast_1d(axle_x))
    per = {}
    for name, v in (("unsprung_mass", unsprung_mass), ("tire_stiffness", tire_stiffness),
                    ("tire_loss_factor", tire_loss_factor),
                    ("suspension_stiffness", suspension_stiffness),
                    ("suspension_damping", suspension_damping), ("contact_radius", contact_radius)):
        arr = np.broadcast_to(np.asarray(v, float), ax.shape)
        per[name] = arr
    ys = [0.0] if track_width is None else [0.5 * positive_scalar("track_width", track_width),
                                           -0.5 * float(track_width)]
    wheels = []
    for k, x in enumerate(ax):
        for y in ys:
            wheels.append(Wheel(x=float(x), y=y, **{n: float(a[k]) for n, a in per.items()}))
    return Machine(body_mass=body_mass, pitch_inertia=pitch_inertia, wheels=tuple(wheels),
                   roll_inertia=roll_inertia, driver_x=driver_x, driver_y=driver_y)


def machine_from_vehicle(vehicle, radius, pitch_inertia=1.0):
    """Build the one-wheel machine equivalent to a quarter car of :mod:`vsoil.vehicle.quarter_car`.

    The body is the sprung mass, the wheel sits under the centre of gravity (so
    pitch does not couple). Only ``model="quarter_car"``.

    Parameters
    ----------
    vehicle : vsoil.vehicle.quarter_car.Vehicle
        A quarter car.
    radius : float
        Contact radius :term:`r` [m].
    pitch_inertia : float, optional
        Pitch inertia of the body (does not enter the response) [kg m^2].

    Returns
    -------
    Machine
        One-wheel machine.
    """
    if vehicle.model != "quarter_car":
        raise ValueError("machine_from_vehicle needs model 'quarter_car'")
    w = Wheel(x=0.0, y=0.0, unsprung_mass=vehicle.mass, tire_stiffness=vehicle.tire_stiffness,
              tire_loss_factor=vehicle.tire_loss_factor,
              suspension_stiffness=vehicle.suspension_stiffness,
              suspension_damping=vehicle.suspension_damping, contact_radius=radius)
    return Machine(body_mass=vehicle.sprung_mass, pitch_inertia=pitch_inertia, wheels=(w,))


_DOCS = library(r"""
.. omega_in
Parameters
----------
omega : array_like
    Angular frequencies, > 0, 1-D :term:`omega` [rad/s].

Returns
-------
numpy.ndarray
.. omega_to_stiffness_matrix
{omega_in}
    Shape (n_omega, N, N), complex [N/m].
.. omega_to_compliance_matrix
{omega_in}
    Shape (n_omega, N, N), complex [m/N].
""")

# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
