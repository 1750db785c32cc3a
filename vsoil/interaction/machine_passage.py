r"""Time-domain passage of a whole machine: every wheel over the path, the rear wheel on the front's rut.

The machine of :mod:`vsoil.vehicle.machine` (a rigid body with bounce, pitch and, with two tracks,
roll on N wheels, each with its unsprung mass, suspension and tyre) drives at constant
speed :math:`V` over a seeded roughness profile (eqs 34-35) on a compacting soil. Each
wheel is the contact of the quarter-car passage (:func:`vsoil.interaction.passage.simulate_passage`):
its own causal Zener tyre (:func:`vsoil.interaction.passage.zener_tyre`, matched at the wheel's own
hop frequency :math:`\sqrt{k_{tire}/m_w}`), its own stable rational half-space of its own
contact radius (:func:`vsoil.ground.rational.fit_half_space`), one-sided contact (lift-off) and the
lumped Keedwell compaction law (eq 36 over the eq 40/43 field,
:class:`vsoil.ground.compaction.CompactionLaw`) of its own radius; the wheels are coupled through
the rigid body.

**Soil state per track.** The wheels with y >= 0 run on the first (left) track, those with
y < 0 on the second (right) track; each track holds ONE settlement array c(x) on a grid of
soil cells of width V h (h the time step). Every wheel compacts the cells under its own
patch and its sinkage is the patch average of the cells under it, so a rear wheel meets
the settlement the front wheel left (its sinkage starts from the front's rut) and compacts
it further (the hardening closure of eq (1), :class:`vsoil.ground.compaction.Hardening`, bounds
the total by the Proctor-maximum settlement). The wheel at x_w (from the centre of
gravity, forward positive) is at X_w(t) = V t + x_w - x_front along the path: the front
wheel passes x = 0 at t = 0, and the wheel at x_w meets the path point x at
t = (x - x_w)/V + x_front / V.

**Not modelled: the ground cross-coupling between the patches.** The frequency-domain
solve (:func:`vsoil.vehicle.machine.solve`) couples the contacts through the ground compliance
H_ij (Lamb's point load with the Rayleigh disk factors); its off-diagonal terms are
delayed Rayleigh waves, :math:`\propto e^{-i\omega d/c_R}`, which have no low-order
stable rational (state-space) form. Here every contact sees only its own half-space
(the diagonal of H, ``cross="none"`` in the frequency domain). ``docs/machine.md`` gives
the size of the omission for ``config/sites/two_axle.yaml`` (z_rms and force rms per
wheel with and without the cross terms).

Numerics. As in :func:`vsoil.interaction.passage.simulate_passage`: the linear part (body, suspensions,
unsprung masses, tyres, half-spaces; a MIMO state space with one displacement input per
wheel) is exact -- its response to the band-limited roughness is the periodic steady
state (transfer functions at the steps by the chirp z-transform), its response to the
inputs u'_w = -s_w + g_w is stepped by the exact first-order-hold discretization. The step
h = (2 r_ref/V)/N_p is that of the smallest contact radius r_ref; a wheel of another
radius, or whose position is not a whole number of cells from the reference wheel, covers
fractional cells at its patch edges (the exact time average over the step of a sharp
patch moving one cell, and the exact overlap at the step's end: for cells aligned with the
patch they are the quarter car's trapezoidal weights 1/2, 1, ..., 1, 1/2). Per step and
wheel the scalar compaction increment is solved implicitly
(:func:`vsoil.interaction.passage._law_step`) on the wheel's own effective stiffness; the
wheel-to-wheel terms of the one-step stiffness (through the body, :math:`O(h^4)` relative
to the diagonal, reported in ``info["step_coupling"]``) are taken with the other wheels'
sinkage before the step's increments (a Jacobi step: the order of the wheels does not
matter); the step-end forces and the state update are exact for the increments and gaps
found. No energy balance is computed for the machine.

Conventions as in :mod:`vsoil.interaction.passage`: heights and vehicle displacements positive up,
soil displacement, sinkage, rut and the compaction positive down, the contact force F the
dynamic compressive force (the contact force is W_w + F_w, W_w the static wheel load). SI
units throughout.

References
----------
.. [1] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, J. Terramechanics 45
   (2008) 121-136.
.. [2] ISO 2631-1:1997, whole-body vibration (W_k weighting).
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np

from vsoil import assessment
from vsoil.checks import positive_scalar
from vsoil.ground.compaction import COMPACTION_RULES, LAW_ORDERS, CompactionLaw, Hardening, check_rheology
from vsoil.vehicle.machine import Machine
from vsoil.interaction.passage import (
    CONTACTS,
    STATIC_LOADS,
    _check_profile,
    _choice,
    _ContactSystem,
    _law_step,
    _patch_steps,
    _rational_half_space,
    _rfft_weights,
    _trig_eval,
)

__all__ = ["MachinePassageResult", "simulate_machine_passage", "track_of"]


def track_of(machine):
    """Track index of every wheel: 0 for y >= 0 (left / centre line), 1 for y < 0 (right).

    Parameters
    ----------
    machine : Machine
        The machine (:class:`vsoil.vehicle.machine.Machine`).

    Returns
    -------
    numpy.ndarray
        Integer track index per wheel [-].
    """
    return np.array([1 if float(w.y) < 0.0 else 0 for w in machine.wheels], dtype=int)


def _ramp_integral(u):
    """R(u) = int_0^u clip(v, 0, 1) dv [-]: 0, u^2/2, u - 1/2."""
    u = np.asarray(u, float)
    return np.where(u <= 0.0, 0.0, np.where(u < 1.0, 0.5 * u * u, u - 0.5))


def _patch_weights(frac, L):
    """Window weights of a patch L cells long whose rear edge is at ``frac`` in [0, 1) cells.

    Over the step the patch moves one cell forward. ``wstep[k]``: the time average over the
    step of the covered fraction of window cell k (where the step's compaction goes);
    ``wend[k]``: the covered fraction at the step's end divided by L (the sinkage average).
    """
    n = int(math.ceil(frac + L + 1.0 - 1e-12))
    k = np.arange(n, dtype=float)
    R = _ramp_integral
    wstep = (R(k + 1.0 - frac) - R(k - frac)) - (R(k + 1.0 - frac - L) - R(k - frac - L))
    lo, hi = frac + 1.0, frac + 1.0 + L
    wend = np.clip(np.minimum(k + 1.0, hi) - np.maximum(k, lo), 0.0, None) / L
    return wstep, wend


class _MachineSystem:
    r"""The machine on its contacts as a MIMO state space ż = A z + B u, F = C z + D u.

    States: body displacements b (kept degrees of freedom), their rates, then per wheel
    [x_U, v_U, F_1', w_hs, q] (the wheel rows of :class:`vsoil.interaction.passage._ContactSystem`, its
    x_S, v_S being the body displacement and rate above the wheel, B_w = (T b)_w). Inputs u_w,
    the displacement source between ground and tyre of each wheel. The body obeys
    :math:`M_b\ddot b = T^T Q`, :math:`Q_w = k_w (x_U - B_w) + c_w (v_U - \dot B_w)`.
    """

    def __init__(self, machine, fits):
        T_all = machine.kinematic_matrix()
        keep = np.flatnonzero(np.any(T_all != 0.0, axis=0))
        T = T_all[:, keep]
        if np.linalg.matrix_rank(T) < T.shape[1]:
            raise ValueError("the wheel layout does not restrain the body (rank-deficient kinematic "
                             "matrix): the wheels must not all lie on one line through a free axis")
        self.keep = keep
        self.dofs = tuple(machine.body_dofs[k] for k in keep)
        self.T = T
        self.Mb = machine.body_inertia()[keep]
        nb = T.shape[1]
        self.nb = nb
        self.wheels = []
        for w, fit in zip(machine.wheels, fits):
            for name in ("tire_stiffness", "suspension_stiffness"):
                if not math.isfinite(float(getattr(w, name))):
                    raise ValueError(f"the time-domain machine passage needs a finite {name} at every "
                                     f"wheel, got {getattr(w, name)!r}")
            if not float(w.unsprung_mass) > 0.0:
                raise ValueError(f"the time-domain machine passage needs unsprung_mass > 0 at every wheel, "
                                 f"got {w.unsprung_mass!r}")
            if not float(w.tire_loss_factor) < 1.0:
                raise ValueError(f"tire_loss_factor must lie in [0, 1) for the Zener tyre, got "
                                 f"{w.tire_loss_factor!r}")
            veh = SimpleNamespace(sprung_mass=float(machine.body_mass), mass=float(w.unsprung_mass),
                                  suspension_stiffness=float(w.suspension_stiffness),
                                  suspension_damping=float(w.suspension_damping),
                                  tire_stiffness=float(w.tire_stiffness),
                                  tire_loss_factor=float(w.tire_loss_factor))
            self.wheels.append(_ContactSystem(veh, fit))
        nw = len(self.wheels)
        self.nw = nw
        sizes = [s.n - 2 for s in self.wheels]
        self.sizes = sizes
        self.offsets = 2 * nb + np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(int)
        n = 2 * nb + int(sum(sizes))
        self.n = n
        A = np.zeros((n, n))
        B = np.zeros((n, nw))
        CF = np.zeros((nw, n))
        DF = np.zeros(nw)
        Qrow = np.zeros((nw, n))
        A[:nb, nb:2 * nb] = np.eye(nb)
        for w, (s, o) in enumerate(zip(self.wheels, self.offsets)):
            m = s.n - 2
            loc = slice(o, o + m)
            # suspension force on the body, Q_w = ks (x_U - B_w) + cs (v_U - dB_w/dt)
            Qrow[w, :nb] = -s.ks * T[w]
            Qrow[w, nb:2 * nb] = -s.cs * T[w]
            Qrow[w, o] = s.ks
            Qrow[w, o + 1] = s.cs
            # the wheel's rows: columns x_S, v_S of the quarter car are B_w, dB_w/dt
            A[loc, :nb] = np.outer(s.A[2:, 0], T[w])
            A[loc, nb:2 * nb] = np.outer(s.A[2:, 1], T[w])
            A[loc, loc] = s.A[2:, 2:]
            B[loc, w] = s.B[2:]
            CF[w, loc] = s.CF[2:]
            DF[w] = s.DF
        A[nb:2 * nb] = (T.T @ Qrow) / self.Mb[:, None]
        self.A, self.B, self.CF, self.DF, self.Qrow = A, B, CF, DF, Qrow
        self.static_gain = -np.linalg.solve(A, B)

    def transfer(self, omega):
        """(H_z [K, n, nw], H_F [K, nw, nw]) per unit input at omega [rad/s] (periodic steady state)."""
        # (i omega I - A) H_z = B solved directly, in blocks of frequencies (the eigenvectors of
        # A are ill-conditioned for a symmetric machine: cond ~ 1e10 with roll)
        # The wheels couple only through the body: with P = i omega I - A split into body (b) and
        # wheel (w) rows, P_ww is block diagonal, so each wheel's block is solved on its own and the
        # body from the Schur complement S = P_bb - P_bw P_ww^-1 P_wb (B has no body rows):
        #   S z_b = -P_bw P_ww^-1 B,   z_w = P_ww^-1 (B_w - P_wb z_b)
        # (exact block elimination; ~ n_w m^3 instead of (n_w m)^3 per frequency)
        s = 1j * np.asarray(omega, float)
        nb2, nw, A = 2 * self.nb, self.nw, self.A
        Hz = np.empty((s.size, self.n, nw), complex)
        A_bb, A_bw = A[:nb2, :nb2], A[:nb2, nb2:]
        for k in range(0, s.size, 256):
            blk = s[k:k + 256]
            Y = np.empty((blk.size, self.n - nb2, nw + nb2), complex)  # P_ww^-1 [B_w, -P_wb]
            for o, m in zip(self.offsets, self.sizes):
                loc, row = slice(o, o + m), slice(o - nb2, o - nb2 + m)
                rhs = np.concatenate([self.B[loc], A[loc, :nb2]], axis=1) + 0j
                Y[:, row] = np.linalg.solve(blk[:, None, None] * np.eye(m)[None] - A[loc, loc][None],
                                            np.broadcast_to(rhs, (blk.size,) + rhs.shape))
            S = blk[:, None, None] * np.eye(nb2)[None] - A_bb[None] - A_bw[None] @ Y[:, :, nw:]
            z_b = np.linalg.solve(S, A_bw[None] @ Y[:, :, :nw])
            Hz[k:k + 256, :nb2] = z_b
            Hz[k:k + 256, nb2:] = Y[:, :, :nw] + Y[:, :, nw:] @ z_b
        HF = np.einsum("wi,kij->kwj", self.CF, Hz) + np.diag(self.DF)[None]
        return Hz, HF

    def discretize(self, h):
        """Exact first-order-hold discretization over h [s]: z1 = Phi z0 + G0 u0 + G1 u1."""
        from scipy.linalg import expm

        n, nw = self.n, self.nw
        M = np.zeros((n + 2 * nw, n + 2 * nw))
        M[:n, :n] = self.A * h
        M[:n, n:n + nw] = self.B * h
        M[n:n + nw, n + nw:] = np.eye(nw)
        E = expm(M)
        Phi, P0, P1 = E[:n, :n], E[:n, n:n + nw], E[:n, n + nw:] * h
        G1 = P1 / h
        return dict(Phi=Phi, G0=P0 - G1, G1=G1)


@dataclass
class MachinePassageResult:
    """Time histories of a machine passage (SI; sign conventions in the module doc).

    Wheel arrays have the wheel on axis 0, in the machine's order.

    Parameters
    ----------
    time : numpy.ndarray
        Output times t [s], spacing dx/V; the front wheel is at x = 0 at t = 0, the
        last wheel reaches the path's last point at the end.
    path_x : numpy.ndarray
        Path grid, the profile's points [m].
    wheel_position : numpy.ndarray
        Position of each wheel along the path, X_w(t) = V t + x_w - x_front, shape
        (wheels, time) [m].
    wheel_track : numpy.ndarray
        Track of each wheel (0: y >= 0, 1: y < 0) [-].
    radius : numpy.ndarray
        Contact radius :term:`r` of each wheel [m].
    wheel_load : numpy.ndarray
        Static load W_w of each wheel [N].
    roughness : numpy.ndarray
        Roughness under each wheel, positive up, (wheels, time) [m].
    contact_force : numpy.ndarray
        Dynamic contact force F_w, compression positive, (wheels, time) [N].
    sinkage : numpy.ndarray
        Compaction sinkage s_w, the patch average of the track's settlement under the
        wheel, positive down, (wheels, time) [m].
    gap : numpy.ndarray
        Tyre-ground gap g_w, > 0 in lift-off, (wheels, time) [m].
    unsprung_displacement : numpy.ndarray
        Unsprung-mass displacement x_U, positive up, (wheels, time) [m].
    soil_displacement : numpy.ndarray
        Soil displacement under each tyre w_hs + s, positive down, (wheels, time) [m].
    body_dofs : tuple
        Names of the body degrees of freedom kept (those some wheel restrains).
    body_displacement : numpy.ndarray
        Body displacements (bounce [m], pitch [rad], roll [rad]), (dofs, time).
    body_acceleration : numpy.ndarray
        Body accelerations [m/s^2, rad/s^2], (dofs, time).
    driver_acceleration : numpy.ndarray
        Vertical acceleration at the driver's seat, positive up [m/s^2].
    a_w : float
        ISO 2631-1 W_k-weighted r.m.s. of ``driver_acceleration``
        (:func:`vsoil.assessment.weighted_rms`; IIR filter above 200 Hz sampling, FFT
        weighting below) [m/s^2].
    rut_after_wheel : numpy.ndarray
        Settlement of the wheel's track on the path grid just after that wheel has
        passed, positive down, (wheels, path) [m].
    rut : numpy.ndarray
        Settlement of each track after the whole machine, (tracks, path) [m].
    speed : float
        Speed :term:`V` [m/s].
    nonlinear : bool
        Whether the soil compacts.
    info : dict
        Run statistics (step, steps, cells per patch, lift-off fractions per wheel,
        the step coupling, wall time) and the model options.
    wheel_xy : numpy.ndarray
        Wheel positions (x_w, y_w) from the centre of gravity, shape (wheels, 2) [m]
        (:meth:`vsoil.vehicle.machine.Machine.positions`).
    """

    time: np.ndarray
    path_x: np.ndarray
    wheel_position: np.ndarray
    wheel_track: np.ndarray
    radius: np.ndarray
    wheel_load: np.ndarray
    roughness: np.ndarray
    contact_force: np.ndarray
    sinkage: np.ndarray
    gap: np.ndarray
    unsprung_displacement: np.ndarray
    soil_displacement: np.ndarray
    body_dofs: tuple
    body_displacement: np.ndarray
    body_acceleration: np.ndarray
    driver_acceleration: np.ndarray
    a_w: float
    rut_after_wheel: np.ndarray
    rut: np.ndarray
    speed: float
    nonlinear: bool
    info: dict = field(default_factory=dict)
    wheel_xy: np.ndarray = None

    @property
    def liftoff(self):
        """Boolean (wheels, time): the tyre is off the ground (gap > 0)."""
        return np.asarray(self.gap) > 0.0

    @property
    def dt(self):
        """Output sample interval [s]."""
        return float(self.time[1] - self.time[0])


def _per_wheel(name, value, n, kind):
    """One object for every wheel, or a sequence of n of them; checked with ``kind``."""
    items = list(value) if isinstance(value, (list, tuple)) else [value] * n
    if len(items) != n:
        raise ValueError(f"{name} must be one object or one per wheel ({n}), got {len(items)}")
    if kind is not None and not all(isinstance(v, kind) for v in items):
        raise ValueError(f"{name} must be a vsoil.ground.compaction.{kind.__name__} (or one per wheel)")
    return items


def simulate_machine_passage(profile, *, machine, soil, speed, rheology=None, nonlinear=True,
                             rule="ratchet", law_order="full", contact="one_sided",
                             static_load="dynamic_only", hardening=False, compactability=None,
                             second_profile=None, input_gain=None, wheel_loads=None, fits=None, law=None,
                             warmup=None,
                             steps_per_patch=None, max_step=5.0e-4, rate_filter=None, progress=None):
    r"""Passage of a whole machine over a seeded profile on a compacting soil (time stepping).

    All wheels at once, coupled through the rigid body (module doc): per wheel w

    .. math::
       m_w\ddot x_{U,w} = -Q_w + F_w,\quad Q_w = k_w(x_{U,w}-B_w) + c_w(\dot x_{U,w}-\dot B_w),
       \quad M_b\ddot b = T^TQ,\quad B = Tb,

       F_w = k_{a,w}\delta_w + F_{1,w},\quad \delta_w = y_w(t) - w_{hs,w} - s_w + g_w - x_{U,w}
       \quad(\text{Zener tyre}),\qquad F_w = K_{hs,w}(w_{hs,w})\quad(\text{rational half-space}),

    with :math:`y_w(t)` the track's profile at X_w(t) = V t + x_w - x_front, and the
    settlement c(x) of the track compacting under every patch at the rate of the lumped
    Keedwell law (eq 36), :math:`s_w` the patch average of c under wheel w (as the
    quarter car, :func:`vsoil.interaction.passage.simulate_passage`, whose result a one-wheel machine,
    :func:`vsoil.vehicle.machine.machine_from_vehicle`, reproduces to round-off). The ground
    cross-coupling between patches is not modelled (module doc).

    Parameters
    ----------
    profile : RoughnessProfile
        Roughness of the first track (y >= 0) along the path
        (:func:`vsoil.vehicle.roughness.roughness_realization`); its spacing dx [m] is the output
        spacing, dt_out = dx / V [s].
    machine : Machine
        The machine (:class:`vsoil.vehicle.machine.Machine`), finite suspensions and tyres,
        unsprung masses > 0.
    soil : SoilProperties
        Soil (``c_p``, ``c_s`` [m/s], ``rho`` [kg/m^3]; the half-space is loss-less).
    speed : float
        Speed :term:`V` [m/s].
    rheology : mapping, optional
        Keedwell parameters of eq (36): ``a`` [1/Pa], ``B`` [s^-1 (Pa/s)^-m], ``m`` [-];
        required if ``nonlinear`` (and ``law`` is not given). Each wheel's lumped law has
        its own radius.
    nonlinear : bool
        With compaction (True) or without (lift-off still applies).
    rule : {"ratchet", "symmetric", "loading"}
        Loading / unloading rule (:data:`vsoil.ground.compaction.COMPACTION_RULES`).
    law_order : {"full", "first_order"}
        The whole sinh series or its first term (:data:`vsoil.ground.compaction.LAW_ORDERS`).
    contact : {"one_sided", "bilateral"}
        One-sided contact (W_w + F_w >= 0, lift-off) or the linear bilateral contact.
    static_load : {"dynamic_only", "included"}
        Force in the law: F_w, or W_w + F_w.
    hardening : bool
        Scale every wheel's rate by the remaining compactability of the cells under it.
    compactability : Hardening or sequence of Hardening, optional
        The soil's :class:`vsoil.ground.compaction.Hardening` (eq 1), one for all wheels or one
        per wheel (its depth follows the wheel's radius); needed by ``hardening``.
    second_profile : RoughnessProfile, optional
        Roughness of the second track (y < 0), same dx and length as ``profile``; default
        the first track's profile (identical tracks). Refused for a one-track machine.
    input_gain : array_like, optional
        Real gain per wheel on each rfft line of its track's profile, shape (wheels,
        N // 2 + 1) [-], e.g. the contact-filter ratio sqrt(S_YY(r_w) / S_YY(r_profile)) of
        eq (35) for a wheel of another radius than the profile's (as
        :func:`vsoil.vehicle.machine.solve` scales its inputs); default 1.
    wheel_loads : array_like, optional
        Static wheel loads W_w [N]; default :meth:`vsoil.vehicle.machine.Machine.static_wheel_loads`.
    fits : sequence of RationalStiffness, optional
        Half-space model per wheel (default :func:`vsoil.ground.rational.fit_half_space` of the
        soil and the wheel's radius).
    law : object or sequence, optional
        The compaction law itself (scalar interface of :class:`vsoil.ground.compaction.CompactionLaw`,
        e.g. :class:`vsoil.ground.compaction.ConstantRateLaw`), one for all wheels or one per wheel.
    warmup : float, optional
        Time [s] driven before the front wheel reaches x = 0 (default 1.001 r_front/V + 2 s
        with compaction, 1.001 r_front/V without); >= r_front / V.
    steps_per_patch : int, optional
        N_p, steps per patch passage time 2 r_ref / V of the smallest radius (default: the
        smallest N_p with h <= dt_out / 2 and h <= ``max_step``), >= 2.
    max_step : float
        Largest step [s].
    rate_filter : float, optional
        Time constant of a first-order filter on the force rate in the law [s] (default none).
    progress : callable, optional
        Called as ``progress(fraction)`` about every 1 % of the integration.

    Returns
    -------
    MachinePassageResult
        Time histories per wheel and of the body, the ride at the driver's seat and the
        rut of each track after each wheel and after the machine.

    Raises
    ------
    ValueError
        Not a Machine or a RoughnessProfile, a second profile that does not match or is not
        needed, a bad ``input_gain``, non-positive speed, unknown options, missing rheology, hardening without
        compactability, infinite stiffness or zero unsprung mass, bad ``wheel_loads``,
        ``fits``, ``steps_per_patch``, ``rate_filter`` or ``warmup``.
    """
    wall = _time.perf_counter()
    profile = _check_profile(profile)
    if not isinstance(machine, Machine):
        raise ValueError(f"machine must be a vsoil.vehicle.machine.Machine, got {type(machine).__name__}")
    _choice("rule", rule, COMPACTION_RULES)
    _choice("law_order", law_order, LAW_ORDERS)
    _choice("contact", contact, CONTACTS)
    _choice("static_load", static_load, STATIC_LOADS)
    V = positive_scalar("speed", speed)
    nw = machine.n_wheels
    radii = machine.radii()
    track = track_of(machine)
    n_tracks = int(track.max()) + 1
    if second_profile is not None:
        second_profile = _check_profile(second_profile)
        if n_tracks == 1:
            raise ValueError("second_profile is given but every wheel runs on one track (y >= 0)")
        if second_profile.height.shape != profile.height.shape or second_profile.dx != profile.dx:
            raise ValueError("second_profile must have the dx and the number of points of profile")
    profiles = [profile, profile if second_profile is None else second_profile][:n_tracks]
    if nonlinear:
        if law is None:
            a, B, m = check_rheology(rheology)
            cache = {}
            laws = [cache.setdefault(float(r), CompactionLaw(a=a, B=B, m=m, radius=float(r), order=law_order))
                    for r in radii]
        else:
            laws = _per_wheel("law", law, nw, None)
    else:
        laws = [None] * nw
    if hardening and compactability is None:
        raise ValueError("hardening needs the soil's compactability (vsoil.ground.compaction.Hardening)")
    hards = _per_wheel("compactability", compactability, nw, Hardening) if hardening else [None] * nw
    if wheel_loads is None:
        W = machine.static_wheel_loads()
    else:
        W = np.asarray(wheel_loads, float)
        if W.shape != (nw,) or not np.all(np.isfinite(W)) or not np.all(W > 0):
            raise ValueError(f"wheel_loads must be {nw} finite loads > 0 N, got {wheel_loads!r}")
    tau_f = 0.0 if rate_filter is None else float(rate_filter)
    if tau_f < 0.0 or not math.isfinite(tau_f):
        raise ValueError(f"rate_filter must be >= 0 s, got {rate_filter!r}")
    if fits is None:
        cache = {}
        fits = [cache.setdefault(float(r), _rational_half_space(soil, float(r))) for r in radii]
    else:
        fits = list(fits)
        if len(fits) != nw:
            raise ValueError(f"fits must hold one rational half-space per wheel ({nw}), got {len(fits)}")
    sysm = _MachineSystem(machine, fits)
    x_w = machine.positions()[:, 0]
    d = x_w - x_w.max()  # offset of each wheel behind the front one [m], <= 0
    dt_out = profile.dx / V
    r_ref = float(radii.min())
    Np, h = _patch_steps(2.0 * r_ref / V, dt_out, max_step, steps_per_patch)
    lead = float(np.max((radii + d) / V))  # time for the front-most patch edge to reach x = 0 [s]
    if warmup is None:
        warmup = 1.001 * lead + (2.0 if nonlinear else 0.0)
    warmup = float(warmup)
    if not warmup >= lead:
        raise ValueError("warmup must be >= r_front/V so the rut of the first path points is covered")
    N = profile.height.size
    wheelbase = float(-d.min())
    N_out = N + int(math.ceil(wheelbase / profile.dx - 1e-9))
    t_out = np.arange(N_out) * dt_out
    t0 = -warmup
    t_last = (N - 1) * dt_out + float(np.max((radii - d) / V))  # the last patch leaves the path end
    M = int(math.ceil((max(t_out[-1], t_last) + h - t0) / h))
    t_steps = t0 + h * np.arange(M + 1)
    # roughness part: periodic steady state; wheel w sees its track's profile shifted by d_w
    Yk = np.stack([np.fft.rfft(p.height) for p in profiles])[track]  # (wheels, K)
    omega_0 = 2.0 * np.pi / (N * dt_out)
    omega = omega_0 * np.arange(Yk.shape[1])
    Yw = Yk * np.exp(1j * omega[None, :] * d[:, None] / V)
    if input_gain is not None:
        gain = np.asarray(input_gain, float)
        if gain.shape != Yw.shape or not np.all(np.isfinite(gain)) or np.any(gain < 0):
            raise ValueError(f"input_gain must be finite gains >= 0 of shape {Yw.shape} (wheels, N // 2 + 1), "
                             f"got shape {gain.shape}")
        Yw = Yw * gain
    Hz, HF = sysm.transfer(omega)
    cy = _rfft_weights(N)[None, :] * Yw
    F_coef = np.einsum("kwj,jk->kw", HF, cy)
    Fy_steps = _trig_eval(F_coef, omega_0, t0, 0.5 * h, 2 * M + 1)[0::2]
    z_y_out = np.fft.irfft(np.einsum("kij,jk->ki", Hz, Yw), n=N, axis=0)[np.arange(N_out) % N]
    F_y_out = np.fft.irfft(np.einsum("kwj,jk->kw", HF, Yw), n=N, axis=0)[np.arange(N_out) % N]
    y_out = _trig_eval(cy.T, omega_0, 0.0, dt_out, N_out)  # (time, wheels)
    disc = sysm.discretize(h)
    # soil cells of each track: cell j spans o + [j, j + 1] V h; wheel w's patch rear edge
    # is at cell a_w + i at step i
    cw = V * h
    o = V * t0 + float(np.min(d - radii))
    wins = []
    for w in range(nw):
        a = (d[w] - radii[w] - float(np.min(d - radii))) / cw
        if abs(a - round(a)) < 1e-9:
            a = float(round(a))
        k0 = int(math.floor(a))
        L = 2.0 * radii[w] / cw
        if abs(L - round(L)) < 1e-9:
            L = float(round(L))
        wstep, wend = _patch_weights(a - k0, L)
        wins.append((k0, wstep, wend, L))
    n_cells = M + max(k0 + ws.size for k0, ws, _, _ in wins) + 1
    cells = [np.zeros(n_cells) for _ in range(n_tracks)]
    after = np.full((nw, n_cells), np.nan)
    run = _march(Fy=Fy_steps, disc=disc, sysm=sysm, h=h, laws=laws, rule=rule, W=W,
                 law_static=static_load == "included", one_sided=contact == "one_sided",
                 wins=wins, cells=cells, track=track, hards=hards, tau_f=tau_f, after=after,
                 progress=progress)
    cell_x = o + (np.arange(n_cells) + 0.5) * cw
    rut = np.array([np.interp(profile.x, cell_x, c) for c in cells])
    rut_after = np.array([np.interp(profile.x, cell_x, np.nan_to_num(after[w], nan=0.0)) for w in range(nw)])
    # outputs at the output times
    from scipy.interpolate import CubicHermiteSpline

    Zd = run["Z"] @ sysm.A.T + run["U"] @ sysm.B.T
    zp = CubicHermiteSpline(t_steps, run["Z"], Zd, axis=0)(t_out)
    up = np.stack([np.interp(t_out, t_steps, run["U"][:, w]) for w in range(nw)], axis=1)
    s_out = np.stack([np.interp(t_out, t_steps, run["S"][:, w]) for w in range(nw)], axis=1)
    g_out = np.stack([np.interp(t_out, t_steps, run["G"][:, w]) for w in range(nw)], axis=1)
    zt = z_y_out + zp
    F_out = F_y_out + zp @ sysm.CF.T + up * sysm.DF[None, :]
    if contact == "one_sided":
        F_out = np.maximum(F_out, -W[None, :])
    Q = zt @ sysm.Qrow.T
    bdd = (Q @ sysm.T) / sysm.Mb[None, :]
    nb = sysm.nb
    m_u = np.array([s.MU for s in sysm.wheels])
    xU = zt[:, sysm.offsets]
    w_hs = zt[:, sysm.offsets + 3]
    T_drv = machine.kinematic_matrix([machine.driver_x], [machine.driver_y])[:, sysm.keep]
    a_drv = bdd @ T_drv[0]
    fs = 1.0 / dt_out
    wk_method = "iir" if fs > 200.0 else "fft"  # the IIR W_k needs its 100 Hz band below Nyquist
    a_w = float(assessment.weighted_rms(a_drv, fs, method=wk_method))
    i0 = int(math.ceil(-t0 / h - 1e-9))
    lift = run["G"][i0:] > 0.0
    step_keff = run["Keff"]
    diag = np.abs(np.diag(step_keff))
    off = np.abs(step_keff - np.diag(np.diag(step_keff)))
    info = dict(method="exact FOH stepping + per-step closure per wheel (Jacobi over the wheels)",
                steps=int(M), step_s=h, steps_per_patch=Np, reference_radius_m=r_ref,
                cells_per_patch=[float(L) for _, _, _, L in wins], warmup_s=warmup,
                rule=rule if nonlinear else "none", law_order=law_order if nonlinear else "none",
                contact=contact, static_load=static_load, hardening=bool(hardening), wk_method=wk_method,
                tracks=n_tracks, identical_tracks=n_tracks == 2 and second_profile is None,
                wheel_offset_m=d.tolist(), ground_cross_coupling="none",
                step_coupling=float(off.max() / diag.min()) if nw > 1 else 0.0,
                fit_order=[f.order for f in fits], fit_max_rel_error=[f.max_rel_error for f in fits],
                tyre=[dict(k_a=s.k_a, k_1=s.k_1, tau=s.tau) for s in sysm.wheels],
                seed=profile.seed, dx=profile.dx, length=profile.length,
                liftoff_fraction_time=lift.mean(axis=0).tolist(),
                max_gap_m=run["G"].max(axis=0).tolist(), final_sinkage_m=run["S"][-1].tolist())
    if nonlinear and rheology is not None and law is None:
        info["rheology"] = {k: float(rheology[k]) for k in ("a", "B", "m")}
    info["run_time_s"] = _time.perf_counter() - wall
    return MachinePassageResult(
        time=t_out, path_x=profile.x.copy(), wheel_position=(V * t_out[None, :] + d[:, None]),
        wheel_track=track, radius=radii, wheel_load=W, roughness=y_out.T.copy(),
        contact_force=F_out.T.copy(), sinkage=s_out.T.copy(), gap=g_out.T.copy(),
        unsprung_displacement=xU.T.copy(), soil_displacement=(w_hs + s_out).T.copy(),
        body_dofs=sysm.dofs, body_displacement=zt[:, :nb].T.copy(), body_acceleration=bdd.T.copy(),
        driver_acceleration=a_drv, a_w=a_w, rut_after_wheel=rut_after, rut=rut, speed=V,
        nonlinear=bool(nonlinear), info=info, wheel_xy=np.asarray(machine.positions(), float))


def _gaps(Fnew, W, K, Keff):
    """Gaps g >= 0 [m] of the wheels that would pull (W + F < 0), all at once (a small linear
    complementarity problem by active sets): K_AA g_A = -(W + F)_A, F_A = -W_A."""
    nw = len(W)
    active = [w for w in range(nw) if W[w] + Fnew[w] < 0.0]
    for _ in range(nw + 1):
        if len(active) == 1:
            w = active[0]
            gA = np.array([-(W[w] + Fnew[w]) / K[w][w]])
        else:
            gA = np.linalg.solve(Keff[np.ix_(active, active)], [-(W[w] + Fnew[w]) for w in active])
        F = [Fnew[j] + sum(K[j][a] * g for a, g in zip(active, gA)) for j in range(nw)]
        keep = [a for a, g in zip(active, gA) if g > 0.0]
        more = [j for j in range(nw) if j not in active and W[j] + F[j] < 0.0]
        if len(keep) == len(active) and not more:
            break
        active = sorted(keep + more)
        if not active:
            return [0.0] * nw, Fnew
    gap = [0.0] * nw
    for a, g in zip(active, gA):
        gap[a] = float(g)
        F[a] = -W[a]
    return gap, F


def _march(*, Fy, disc, sysm, h, laws, rule, W, law_static, one_sided, wins, cells, track, hards,
           tau_f, after, progress=None):
    """Step the machine over len(Fy) - 1 steps of h [s]; ``cells`` (one array per track) and
    ``after`` (each wheel's track state just behind it) are updated in place."""
    M = Fy.shape[0] - 1
    n, nw = sysm.n, sysm.nw
    Phi, G0, G1 = disc["Phi"], disc["G0"], disc["G1"]
    CF, DF = sysm.CF, sysm.DF
    Mstep = np.ascontiguousarray(np.column_stack([Phi, G0, G1]))
    crow = np.column_stack([CF @ Phi, CF @ G0, np.zeros((nw, nw))])
    Keff = CF @ G1 + np.diag(DF)
    K = [[float(v) for v in row] for row in Keff]
    Wl = [float(W[w]) if law_static else 0.0 for w in range(nw)]
    Wf = [float(v) for v in W]
    solves = [None if laws[w] is None else _law_step(laws[w], rule, h, tau_f, Wl[w]) for w in range(nw)]
    u = np.zeros(nw)
    zx = np.zeros(n + 2 * nw)
    zx[:n] = sysm.static_gain @ u
    F = Fy[0] + CF @ zx[:n] + DF * u
    Z, U, S, G = [zx[:n].copy()], [u.copy()], [np.zeros(nw)], [np.zeros(nw)]
    Fn = [float(v) for v in F]
    rF = [0.0] * nw
    sv = [0.0] * nw
    s_pre = [0.0] * nw
    znew = np.empty(n)
    next_report, step_report = 0, max(1, M // 100)
    views = [(cells[track[w]], k0, ws, we) for w, (k0, ws, we, _) in enumerate(wins)]
    g_plain = [float(ws @ we) for _, ws, we, _ in wins]  # d s / d Delta without hardening
    for i in range(M):
        if progress is not None and i >= next_report:
            progress(i / M)
            next_report = i + step_report
        zx[n:n + nw] = u
        Fk = Fy[i + 1] + crow @ zx
        for w in range(nw):
            c, k0, ws, we = views[w]
            s_pre[w] = float(we @ c[k0 + i:k0 + i + ws.size])
        # every wheel's law sees the others' sinkage before the step's increments (Jacobi: the
        # order of the wheels does not matter); the step-end forces take them all
        F0s = [float(Fk[w]) - sum(K[w][j] * s_pre[j] for j in range(nw)) for w in range(nw)]
        for w in range(nw):
            c, k0, ws, we = views[w]
            blk = c[k0 + i:k0 + i + ws.size]
            hard = hards[w]
            gw = float((hard.factor(blk) * ws * we).sum()) if hard is not None else g_plain[w]
            Kw = K[w]
            F0 = F0s[w]
            delta = 0.0
            if solves[w] is not None and gw > 0.0 and not (one_sided and Wf[w] + F0 <= 0.0):
                Kd = Kw[w] * gw
                delta = solves[w](F0, Fn[w], Kd, rF[w])
                if one_sided and Wf[w] + F0 - Kd * delta < 0.0:
                    delta = max(0.0, (Wf[w] + F0) / Kd)
            if delta != 0.0:
                blk[:] = hard.advance(blk, ws * delta) if hard is not None else blk + ws * delta
            sv[w] = float(we @ blk)
            after[w, k0 + i] = c[k0 + i]
        Fnew = [float(Fk[w]) - sum(K[w][j] * sv[j] for j in range(nw)) for w in range(nw)]
        gap = [0.0] * nw
        if one_sided and any(Wf[w] + Fnew[w] < 0.0 for w in range(nw)):
            gap, Fnew = _gaps(Fnew, Wf, K, Keff)
        u = np.array([-sv[w] + gap[w] for w in range(nw)])
        zx[n + nw:] = u
        Mstep.dot(zx, out=znew)
        zx[:n] = znew
        zx[n + nw:] = 0.0
        if tau_f > 0.0:
            rF = [(tau_f * rF[w] + (Fnew[w] - Fn[w])) / (tau_f + h) for w in range(nw)]
        Z.append(znew.copy())
        U.append(u)
        S.append(np.array(sv))
        G.append(np.array(gap))
        Fn = Fnew
    if progress is not None:
        progress(1.0)
    # cells a wheel's window still covers at the end: their state is the final one
    for w, (c, k0, ws, we) in enumerate(views):
        tail = slice(k0 + M, k0 + M + ws.size)
        after[w, tail] = c[tail]
    return dict(Z=np.array(Z), U=np.array(U), S=np.array(S), G=np.array(G), Keff=Keff)
