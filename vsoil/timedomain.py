r"""Time-domain passages: roughness realizations, IFFT and ODE passages, rational half-space.

Issue 4, part 2. A vehicle (quarter car, eq 19) drives at constant speed
:math:`V` over a seeded random roughness profile (eqs 34-35) on a soft soil
half-space (eqs 10-14). Two routes give time histories:

* **IFFT (linear).** The profile seen by the tyre is :math:`y(t) = \mathrm{profile}(Vt)`;
  every response is the inverse FFT of transfer function x FFT(y), with the
  transfer functions of :mod:`vsoil.linear` (eqs 24-30) evaluated on the FFT grid
  (:func:`ifft_passage`).
* **State space (linear or non-linear).** The half-space dynamic stiffness
  :math:`K_{hs}=1/\alpha_{hs}` (loss-less Miller-Pursey, eqs 10-13) is replaced by
  a stable, passive rational model fitted by vector fitting
  (:func:`fit_half_space`); in series with it sits a lumped Keedwell compaction
  dashpot (eq 36 integrated over the eq 40/43 stress field by power
  equivalence, :class:`CompactionLaw`). The coupled ODE is integrated with
  :func:`scipy.integrate.solve_ivp` (LSODA by default) (:func:`simulate_passage`).

:func:`wayside_field` turns a contact-force history into wayside vertical particle
velocities with Lamb's point-load Green's function (:mod:`vsoil.farfield`).

Conventions
-----------
Time factor :math:`e^{+i\omega t}` (as in the whole package). Heights and vehicle
displacements are positive **up**; the soil displacement under the tyre
:math:`w` and the compaction :math:`y_c` are positive **down** (into the soil);
the contact force :math:`F` is the dynamic (zero-mean) compressive force, positive
when the tyre presses on the ground. The roughness is the displacement source
between soil and tyre, :math:`y_{veh} + w = y` (eq 24):

.. math:: F = k_T(y - w - x_U),\qquad w = w_{hs} + y_c .

All quantities SI. Rheology in the stress / strain-rate reading R1 of
:mod:`vsoil.nonlinear`: :math:`a` [1/Pa], :math:`B` [s^-1 (Pa/s)^-m], :math:`m` [-],
eq (36) :math:`\dot\varepsilon_c = B|\dot\sigma|^m\sinh(a\sigma)`.

See ``docs/timedomain.md`` for the derivations and the measured numbers.

References
----------
.. [1] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, J. Terramechanics 45
   (2008) 121-136.
.. [2] B. Gustavsen, A. Semlyen, "Rational approximation of frequency domain
   responses by vector fitting", IEEE Trans. Power Delivery 14 (1999) 1052-1061.
.. [3] P. D. Welch, "The use of fast Fourier transform for the estimation of power
   spectra", IEEE Trans. Audio Electroacoust. 15 (1967) 70-73.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field

import numpy as np
from scipy import integrate, special
from scipy.interpolate import CubicSpline

from . import halfspace, roughness
from .checks import positive_scalar

__all__ = [
    "RoughnessProfile",
    "roughness_realization",
    "RationalStiffness",
    "vector_fit",
    "fit_half_space",
    "zener_tyre",
    "CompactionLaw",
    "stress_moment",
    "compaction_function",
    "harmonic_equivalent_damping",
    "phasor_equivalent_damping",
    "closure_rate",
    "PassageResult",
    "ifft_passage",
    "simulate_passage",
    "rut_from_sinkage",
    "rut_statistics",
    "wayside_field",
    "COMPACTION_RULES",
    "TYRE_MODELS",
]

#: Loading / unloading rules of the compaction dashpot (see :func:`closure_rate`).
COMPACTION_RULES = ("ratchet", "symmetric", "loading")
#: Tyre damping models: eq (19)'s hysteretic k(1+i eta) (frequency domain only) and
#: its causal standard-linear-solid (Zener) replacement used in the state space.
TYRE_MODELS = ("hysteretic", "zener")
#: Default band of the rational half-space fit [Hz].
FIT_BAND = (0.1, 200.0)
#: Gravity [m/s^2] (only for the static-weight variant).
GRAVITY = 9.81


# ---------------------------------------------------------------------------
# validation helpers
# ---------------------------------------------------------------------------


_pos = positive_scalar


def _check_rheology(rheology):
    if rheology is None:
        raise ValueError("rheology: missing (mapping with a [1/Pa], B [s^-1 (Pa/s)^-m], m [-])")
    try:
        a, B, m = (rheology[k] for k in ("a", "B", "m"))
    except (KeyError, TypeError):
        raise ValueError(f"rheology must be a mapping with keys a, B, m; got {rheology!r}") from None
    a = _pos("rheology.a", a)
    B = _pos("rheology.B", B)
    m = float(m)
    if not math.isfinite(m) or not 0.0 <= m < 1.0:
        raise ValueError(f"rheology.m must lie in [0, 1) for the time-domain law, got {rheology['m']!r}")
    return a, B, m


# ---------------------------------------------------------------------------
# 1. roughness realization, eqs (34)-(35)
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class RoughnessProfile:
    """A seeded roughness realization along the path.

    Attributes
    ----------
    x : ndarray
        Path coordinate x_n = n dx, n = 0..N-1 [m]. The profile is periodic with
        period ``length`` = N dx.
    height : ndarray
        Profile height y(x_n) [m], zero mean (no DC component).
    wavenumber : ndarray
        Spatial frequencies Omega_k = k / length, k = 1..N//2 [cycle/m].
    psd : ndarray
        One-sided S_xx(Omega_k) used [m^2/(cycle/m)] (eq 34 with b of eq 35).
    amplitude : ndarray
        Amplitude of each cosine, sqrt(2 S_xx dOmega) for ``random_phase`` [m].
    dx, length : float
        [m].
    seed : int or None
    method : str
        ``"random_phase"`` or ``"gaussian"``.
    """

    x: np.ndarray
    height: np.ndarray
    wavenumber: np.ndarray
    psd: np.ndarray
    amplitude: np.ndarray
    dx: float
    length: float
    seed: object
    method: str

    @property
    def expected_variance(self):
        """sum_k S_xx(Omega_k) dOmega over the realised bins [m^2] (eq 34 discretised)."""
        return float(np.sum(self.psd[:-1] if self._has_nyquist else self.psd) / self.length)

    @property
    def _has_nyquist(self):
        return self.x.size % 2 == 0


def _roughness_source(source, radius):
    """(roughness params, radius) from a case (has 'roughness') or a params mapping."""
    if not isinstance(source, dict):
        raise ValueError(f"roughness source must be a case or a roughness mapping, got {type(source).__name__}")
    if "roughness" in source:
        params = source["roughness"]
        radius = source.get("contact_radius", radius) if radius is None else radius
    else:
        params = source
    try:
        c_sp = _pos("roughness.c_sp", params["c_sp"])
        n = float(params["n"])
    except KeyError as exc:
        raise ValueError(f"roughness.{exc.args[0]}: missing") from None
    if not math.isfinite(n):
        raise ValueError(f"roughness.n must be finite, got {params['n']!r}")
    contact_filter = params.get("contact_filter", "a")
    if contact_filter not in roughness.CONTACT_FILTERS:
        raise ValueError(f"roughness.contact_filter must be one of {roughness.CONTACT_FILTERS}")
    if contact_filter != "none":
        if radius is None:
            raise ValueError("radius (contact radius [m]) is required by the contact filter of eq (35)")
        radius = _pos("radius", radius)
    return dict(c_sp=c_sp, n=n, contact_filter=contact_filter,
                n_filtered=float(params.get("n_filtered", 5.0))), radius


def spatial_exponent(wavenumber, *, n, radius, contact_filter="a", n_filtered=5.0):
    r"""Exponent b(Omega) of the spatial PSD, eq (35) expressed in Omega [-].

    With :math:`f = V\Omega` and :math:`f_{crit}=V/(2r)`, the ratio
    :math:`f/f_{crit} = 2r\Omega` does not depend on the speed, so the spatial
    profile depends on the contact radius only (:math:`\Omega_{crit}=1/(2r)`).
    """
    if contact_filter == "none":
        return np.full(np.shape(wavenumber), float(n))
    # f_crit = V/(2r) with V = 1 m/s: f = Omega numerically
    return roughness.roughness_exponent(np.asarray(wavenumber, float), n=n,
                                        f_crit=1.0 / (2.0 * radius),
                                        contact_filter=contact_filter, n_filtered=n_filtered)


def roughness_realization(source, *, length, dx, seed, radius=None, method="random_phase"):
    r"""Seeded random roughness profile from the spatial PSD, eqs (34)-(35).

    .. math::
       S_{xx}(\Omega) = C_{sp}\,\Omega^{-b(\Omega)},\qquad
       y(x_n) = \sum_{k=1}^{N/2-1} A_k\cos(2\pi\Omega_k x_n + \varphi_k),\quad
       A_k = \sqrt{2 S_{xx}(\Omega_k)\,\Delta\Omega},\ \Delta\Omega = 1/L,

    :math:`\Omega` in cycle/m, :math:`S_{xx}` one-sided in m^2/(cycle/m). Built as one
    inverse real FFT. ``random_phase``: :math:`\varphi_k` uniform on
    :math:`[0,2\pi)`, so the variance is exactly :math:`\sum_k S_{xx}\Delta\Omega`;
    ``gaussian``: complex Gaussian coefficients (a Gaussian process; the
    amplitudes are Rayleigh distributed, the variance is random). The DC and
    Nyquist bins are zero.

    Parameters
    ----------
    source : mapping
        A validated case (uses ``roughness`` and ``contact_radius``) or a
        roughness mapping (``c_sp`` [m^2/(cycle/m)], ``n``, ``contact_filter``,
        ``n_filtered``); then ``radius`` [m] is needed unless the filter is "none".
    length : float
        Path length L [m]; N = round(L/dx) samples (L is adjusted to N dx).
    dx : float
        Sample spacing [m].
    seed : int
        Seed of :func:`numpy.random.default_rng`; the same seed gives identical numbers.
    radius : float, optional
        Contact radius r [m] (overrides the case's).
    method : {"random_phase", "gaussian"}

    Returns
    -------
    RoughnessProfile

    Raises
    ------
    ValueError
        Non-positive length or dx, fewer than 8 samples, unknown method,
        missing roughness keys.
    """
    params, radius = _roughness_source(source, radius)
    length = _pos("length", length)
    dx = _pos("dx", dx)
    if method not in ("random_phase", "gaussian"):
        raise ValueError(f"method must be 'random_phase' or 'gaussian', got {method!r}")
    N = int(round(length / dx))
    if N < 8:
        raise ValueError(f"length/dx = {length / dx:.3g}: need at least 8 samples")
    L = N * dx
    k = np.arange(1, N // 2 + 1)
    Om = k / L
    b = spatial_exponent(Om, n=params["n"], radius=radius, contact_filter=params["contact_filter"],
                         n_filtered=params["n_filtered"])
    S = roughness.spatial_psd(Om, c_sp=params["c_sp"], exponent=b)
    A = np.sqrt(2.0 * S / L)
    rng = np.random.default_rng(seed)
    if method == "random_phase":
        phase = rng.uniform(0.0, 2.0 * np.pi, size=k.size)
        coef = 0.5 * A * np.exp(1j * phase)
    else:
        g = rng.standard_normal((2, k.size))
        coef = 0.5 * A * (g[0] + 1j * g[1]) / np.sqrt(2.0)
    if N % 2 == 0:
        coef[-1] = 0.0  # Nyquist bin: a real cosine of random amplitude; dropped
    X = np.concatenate([[0.0], coef]) * N
    y = np.fft.irfft(X, n=N)
    return RoughnessProfile(x=np.arange(N) * dx, height=y, wavenumber=Om, psd=S, amplitude=A,
                            dx=dx, length=L, seed=seed, method=method)


# ---------------------------------------------------------------------------
# 3. rational (vector-fitted) half-space stiffness
# ---------------------------------------------------------------------------


def _basis(s, poles):
    """Real-coefficient partial-fraction columns: 1/(s-p) for a real pole; for a
    pair (p, p*) the two columns 1/(s-p) + 1/(s-p*) and i/(s-p) - i/(s-p*)."""
    cols = []
    for p in poles:
        if p.imag == 0.0:
            cols.append(1.0 / (s - p.real))
        else:
            u, v = 1.0 / (s - p), 1.0 / (s - np.conj(p))
            cols.append(u + v)
            cols.append(1j * (u - v))
    return np.array(cols).T


def _real_block(poles):
    """Real state matrix A and input vector b whose C(sI-A)^-1 b is the _basis
    combination with coefficients C (Gustavsen & Semlyen 1999, App.)."""
    n = sum(1 if p.imag == 0.0 else 2 for p in poles)
    A = np.zeros((n, n))
    b = np.zeros(n)
    i = 0
    for p in poles:
        if p.imag == 0.0:
            A[i, i] = p.real
            b[i] = 1.0
            i += 1
        else:
            A[i:i + 2, i:i + 2] = [[p.real, p.imag], [-p.imag, p.real]]
            b[i] = 2.0
            i += 2
    return A, b


def _tidy_poles(z):
    """Flip unstable poles to the left half plane and keep one of each conjugate pair."""
    z = np.where(z.real > 0.0, -z.real + 1j * z.imag, z)
    out = []
    for zz in z:
        if abs(zz.imag) <= 1e-10 * abs(zz):
            out.append(complex(zz.real, 0.0))
        elif zz.imag > 0:
            out.append(complex(zz))
    return np.array(sorted(out, key=abs))


def _lstsq_real(M, rhs):
    Mr = np.vstack([M.real, M.imag])
    rr = np.concatenate([rhs.real, rhs.imag])
    sc = np.linalg.norm(Mr, axis=0)
    sc[sc == 0] = 1.0
    return np.linalg.lstsq(Mr / sc, rr, rcond=None)[0] / sc


def vector_fit(s, data, *, n_pairs, weight=None, iterations=15, static=None):
    r"""Vector fitting of :math:`f(s)=d+e\,s+\sum_i r_i/(s-p_i)` (Gustavsen & Semlyen 1999).

    Pole relocation: with the starting poles :math:`a_i`, solve the linear
    least-squares problem :math:`(\sigma f)(s_k) \approx \sum c_i/(s_k-a_i)+d+e s_k`,
    :math:`\sigma(s)=1+\sum \tilde c_i/(s-a_i)`; the zeros of :math:`\sigma` (the
    eigenvalues of :math:`A-b\tilde c^T`) are the new poles. Unstable poles are
    flipped, :math:`p\to-\bar p`. Finally the residues, d and e are fitted with the
    poles fixed; with ``static`` given, :math:`f(0)=d-\sum_i r_i/p_i` is imposed
    exactly (d eliminated).

    Parameters
    ----------
    s : complex ndarray
        Sample points :math:`i\omega_k` (any consistent scaling) [rad/s].
    data : complex ndarray
        :math:`f(s_k)`.
    n_pairs : int
        Number of complex-conjugate pole pairs (order 2 n_pairs).
    weight : ndarray, optional
        Row weights (e.g. 1/|f| for a relative fit); default 1.
    iterations : int
        Pole-relocation passes.
    static : float, optional
        Exact value of f(0) to impose.

    Returns
    -------
    poles : complex ndarray (one per pair, Im > 0, or real)
    coef : real ndarray of basis coefficients (2 per pair, 1 per real pole)
    d, e : float
    """
    s = np.asarray(s, complex)
    data = np.asarray(data, complex)
    w = np.ones(s.shape) if weight is None else np.asarray(weight, float)
    lo, hi = np.abs(s).min(), np.abs(s).max()
    im = np.geomspace(lo, hi, int(n_pairs))
    poles = -im / 100.0 + 1j * im
    for _ in range(int(iterations)):
        Phi = _basis(s, poles)
        n = Phi.shape[1]
        M = np.hstack([Phi, np.ones((s.size, 1)), s[:, None], -data[:, None] * Phi]) * w[:, None]
        x = _lstsq_real(M, data * w)
        A, b = _real_block(poles)
        poles = _tidy_poles(np.linalg.eigvals(A - np.outer(b, x[n + 2:])))
    Phi = _basis(s, poles)
    if static is None:
        M = np.hstack([Phi, np.ones((s.size, 1)), s[:, None]]) * w[:, None]
        x = _lstsq_real(M, data * w)
        coef, d, e = x[:-2], float(x[-2]), float(x[-1])
    else:
        phi0 = _basis(np.zeros(1, complex), poles).real[0]
        M = np.hstack([Phi - phi0[None, :], s[:, None]]) * w[:, None]
        x = _lstsq_real(M, (data - static) * w)
        coef, e = x[:-1], float(x[-1])
        d = float(static - phi0 @ coef)
    return poles, coef, d, e


@dataclass(frozen=True)
class RationalStiffness:
    r"""Rational dynamic stiffness :math:`K(s) = d + e\,s + \sum_i r_i/(s-p_i)` [N/m].

    ``poles`` [rad/s] holds one pole per conjugate pair (Im > 0) or a real pole;
    ``coef`` the real basis coefficients of :func:`vector_fit` [N/m rad/s];
    ``d`` [N/m] and ``e`` [N s/m] (e > 0: the high-frequency dashpot). Fit
    diagnostics: ``band`` [Hz], ``max_rel_error`` and ``rms_rel_error`` on the fit
    grid, ``check_rel_error`` on an independent 4x denser grid, ``passivity_margin``
    = min Im K / |K| on the dense passivity grid (>= 0: passive), ``passivity_band``
    [Hz], ``static_stiffness`` (exact Miller-Pursey value) [N/m].
    """

    poles: np.ndarray
    coef: np.ndarray
    d: float
    e: float
    band: tuple
    max_rel_error: float
    rms_rel_error: float
    check_rel_error: float
    passivity_margin: float
    passivity_band: tuple
    static_stiffness: float
    soil: dict = field(default_factory=dict)

    @property
    def order(self):
        """Number of poles (states of the rational part) [-]."""
        return int(sum(1 if p.imag == 0 else 2 for p in self.poles))

    @property
    def all_poles(self):
        """All poles, conjugates included [rad/s]."""
        out = []
        for p in self.poles:
            out.extend([p] if p.imag == 0 else [p, np.conj(p)])
        return np.array(out)

    def residues(self):
        """Complex residue of each entry of ``poles`` [N/m rad/s]."""
        out, i = [], 0
        for p in self.poles:
            if p.imag == 0:
                out.append(complex(self.coef[i]))
                i += 1
            else:
                out.append(complex(self.coef[i], self.coef[i + 1]))
                i += 2
        return np.array(out)

    def __call__(self, frequency):
        """K(i 2 pi f) from the pole-residue formula [N/m]."""
        s = 2j * np.pi * np.asarray(frequency, float)
        out = self.d + self.e * s
        for p, r in zip(self.poles, self.residues()):
            out = out + r / (s - p)
            if p.imag != 0:
                out = out + np.conj(r) / (s - np.conj(p))
        return out

    def state_space(self):
        """Real realization (A, b, c, d, e): K(s) = d + e s + c (sI - A)^-1 b.

        The half-space states q obey dq/dt = A q + b w_hs, and the force is
        F = d w_hs + e dw_hs/dt + c q.
        """
        A, b = _real_block(self.poles)
        return A, b, np.asarray(self.coef, float), self.d, self.e

    def state_space_response(self, frequency):
        """K(i omega) evaluated from :meth:`state_space` by a linear solve [N/m]."""
        A, b, c, d, e = self.state_space()
        s = 2j * np.pi * np.atleast_1d(np.asarray(frequency, float))
        n = A.shape[0]
        out = np.empty(s.shape, complex)
        for i, si in enumerate(s):
            out[i] = d + e * si + c @ np.linalg.solve(si * np.eye(n) - A, b)
        return out.reshape(np.shape(frequency))


def fit_half_space(*, c_p, c_s, rho, radius, band=FIT_BAND, points=400, tol=1e-3,
                   target=1e-4, max_pairs=8, passivity_band=None, passivity_points=20000):
    r"""Stable, passive rational model of the loss-less half-space stiffness :math:`K_{hs}=1/\alpha_{hs}`.

    :math:`\alpha_{hs}` is the Miller-Pursey disk receptance of eqs (10)-(13)
    (:func:`vsoil.halfspace.receptance`, no loss factor eta). The form is

    .. math:: K(s) = d + e\,s + \sum_{i=1}^{n}\frac{r_i}{s-p_i},\qquad
       K(0) = d - \sum_i \frac{r_i}{p_i} = K_{hs}(0)\ \text{(imposed exactly)},

    fitted by :func:`vector_fit` with relative weights 1/|K| on ``points``
    log-spaced frequencies over ``band``. The order grows (one pole pair at a
    time) until the maximum relative error is <= ``target`` and the model is
    passive; it must end <= ``tol`` or ``RuntimeError`` is raised.

    Stability: all Re p_i < 0 (pole flipping). Passivity (e^{+i omega t}): Im K(i omega)
    >= 0 checked on ``passivity_points`` log-spaced frequencies over
    ``passivity_band`` (default band[0]/100 to 100 band[1]); beyond it Im K ~ e omega
    with e > 0.

    Parameters
    ----------
    c_p, c_s, rho, radius : float
        [m/s], [m/s], [kg/m^3], [m].
    band : (f_lo, f_hi)
        Fit band [Hz].
    points : int
        Fit grid size.
    tol, target : float
        Required and aimed-for maximum relative error [-].
    max_pairs : int
        Largest number of pole pairs tried.

    Returns
    -------
    RationalStiffness
    """
    c_p, c_s, rho, radius = (_pos(n, v) for n, v in
                             (("c_p", c_p), ("c_s", c_s), ("rho", rho), ("radius", radius)))
    lo, hi = (_pos("band[0]", band[0]), _pos("band[1]", band[1]))
    if not lo < hi:
        raise ValueError(f"band must be increasing, got {band!r}")
    mat = dict(c_p=c_p, c_s=c_s, rho=rho, radius=radius)
    f = np.geomspace(lo, hi, int(points))
    K = 1.0 / halfspace.receptance(f, **mat)
    k0 = float((1.0 / halfspace.receptance(0.0, **mat)).real)
    f_chk = np.geomspace(lo, hi, 4 * int(points) + 1)
    K_chk = 1.0 / halfspace.receptance(f_chk, **mat)
    pb = (lo / 100.0, hi * 100.0) if passivity_band is None else tuple(passivity_band)
    f_pas = np.geomspace(pb[0], pb[1], int(passivity_points))
    w_s = 2.0 * np.pi * hi  # scaling of s
    s = 2j * np.pi * f / w_s
    best = None
    for n_pairs in range(1, int(max_pairs) + 1):
        poles, coef, d, e = vector_fit(s, K / k0, n_pairs=n_pairs, weight=np.abs(k0 / K),
                                       static=1.0)
        # undo the scaling: p = w_s p~, r = k0 w_s r~, d = k0 d~, e = k0 e~ / w_s
        model = RationalStiffness(
            poles=poles * w_s, coef=coef * k0 * w_s, d=d * k0, e=e * k0 / w_s, band=(lo, hi),
            max_rel_error=np.nan, rms_rel_error=np.nan, check_rel_error=np.nan,
            passivity_margin=np.nan, passivity_band=pb, static_stiffness=k0, soil=mat)
        err = np.abs(model(f) - K) / np.abs(K)
        Kp = model(f_pas)
        margin = float(np.min(Kp.imag / np.abs(Kp)))
        stable = bool(np.all(model.all_poles.real < 0))
        model = RationalStiffness(**{**model.__dict__, "max_rel_error": float(err.max()),
                                     "rms_rel_error": float(np.sqrt(np.mean(err**2))),
                                     "check_rel_error": float(np.max(np.abs(model(f_chk) - K_chk)
                                                                     / np.abs(K_chk))),
                                     "passivity_margin": margin})
        ok = stable and margin >= 0.0 and model.e > 0.0
        if ok and (best is None or model.max_rel_error < best.max_rel_error):
            best = model
        if ok and model.max_rel_error <= target:
            break
    if best is None or best.max_rel_error > tol:
        raise RuntimeError(f"no stable passive rational fit with max relative error <= {tol} "
                           f"up to {max_pairs} pole pairs")
    return best


# ---------------------------------------------------------------------------
# causal tyre
# ---------------------------------------------------------------------------


def zener_tyre(tire_stiffness, tire_loss_factor, omega_ref):
    r"""Causal tyre (standard linear solid) matching :math:`k_{tire}(1+i\eta)` at omega_ref.

    A spring :math:`k_a` in parallel with a Maxwell branch (:math:`k_1` in series
    with a dashpot :math:`k_1\tau`):

    .. math::
       k_T(\omega) = k_a + k_1\frac{i\omega\tau}{1+i\omega\tau},\qquad
       \tau = 1/\omega_{ref},\ k_1 = 2\eta k_{tire},\ k_a=(1-\eta)k_{tire},

    so :math:`k_T(\omega_{ref}) = k_{tire}(1+i\eta)` exactly, with the loss-factor
    peak at omega_ref. The hysteretic k(1+i eta) of eq (19) is not causal and has
    no time-domain realization.

    Returns
    -------
    dict with k_a [N/m], k_1 [N/m], tau [s], omega_ref [rad/s], and
    ``stiffness(omega)`` -> complex k_T [N/m].
    """
    k = _pos("tire_stiffness", tire_stiffness)
    eta = float(tire_loss_factor)
    if not 0.0 <= eta < 1.0:
        raise ValueError(f"tire_loss_factor must lie in [0, 1), got {tire_loss_factor!r}")
    w = _pos("omega_ref", omega_ref)
    k_a, k_1, tau = (1.0 - eta) * k, 2.0 * eta * k, 1.0 / w

    def stiffness(omega):
        iwt = 1j * np.asarray(omega, float) * tau
        return k_a + k_1 * iwt / (1.0 + iwt)

    return dict(k_a=k_a, k_1=k_1, tau=tau, omega_ref=w, stiffness=stiffness)


def _quarter_car(vehicle):
    if vehicle.model != "quarter_car":
        raise ValueError(f"the time-domain passage needs vehicle.model 'quarter_car', got {vehicle.model!r}")
    return vehicle


def _tyre_for(vehicle, tire_model):
    if tire_model not in TYRE_MODELS:
        raise ValueError(f"tire_model must be one of {TYRE_MODELS}, got {tire_model!r}")
    omega_hop = math.sqrt(vehicle.tire_stiffness / vehicle.mass)
    return zener_tyre(vehicle.tire_stiffness, vehicle.tire_loss_factor, omega_hop)


def _transfer_functions(omega, vehicle, k_T, K_soil):
    r"""Quarter car on soil: eqs (19), (24)-(30) with a general tyre stiffness k_T(omega).

    Returns transfer functions per unit roughness (dicts of complex arrays):
    F/Y, w/Y, x_U/Y, x_S/Y. At omega = 0 the vehicle follows the roughness.
    """
    omega = np.asarray(omega, float)
    ks = vehicle.suspension_stiffness + 1j * omega * vehicle.suspension_damping
    MS, MU = vehicle.sprung_mass, vehicle.mass
    above = -MU * omega**2 - MS * omega**2 * ks / (ks - MS * omega**2)
    K_veh = k_T * above / (k_T + above)
    with np.errstate(divide="ignore", invalid="ignore"):
        K_sys = 1.0 / (1.0 / K_soil + 1.0 / K_veh)
    K_sys = np.where(omega == 0, 0.0, K_sys)
    H_F = K_sys
    H_w = K_sys / K_soil
    H_veh = 1.0 - H_w  # Y_veh = F / K_veh = Y - w
    H_U = H_veh * (1.0 - K_veh / k_T)
    H_S = H_U * ks / (ks - MS * omega**2)
    return dict(F=H_F, w=H_w, U=H_U, S=H_S, K_veh=K_veh, K_sys=K_sys)


# ---------------------------------------------------------------------------
# 4. lumped Keedwell compaction law
# ---------------------------------------------------------------------------


def stress_moment(n):
    r"""Volume moment of the normalised eq (40)/(43) stress field [-].

    With :math:`\sigma = p\,\hat g`, :math:`p = F/(\pi r^2)`, lengths in units of r:
    :math:`\hat g = 1` in the hemisphere :math:`\hat R\le1` (eq 43) and
    :math:`\hat g = \tfrac32\cos\theta/\hat R^2` outside (eq 40,
    :math:`\sigma = 3F\cos\theta/(2\pi R^2)`), so

    .. math::
       \hat I_n = \int \hat g^{\,n}\,d\hat V = \frac{2\pi}{3}
       + 2\pi\Big(\frac32\Big)^{n}\frac{1}{(n+1)(2n-3)},\qquad n > 3/2.
    """
    n = np.asarray(n, float)
    if np.any(n <= 1.5):
        raise ValueError("stress_moment needs n > 3/2 (the outer integral diverges otherwise)")
    return 2.0 * np.pi / 3.0 + 2.0 * np.pi * 1.5**n / ((n + 1.0) * (2.0 * n - 3.0))


def compaction_function(x, m, *, terms=None):
    r"""Dimensionless lumped law :math:`\hat H(x) = \int \hat g^{1+m}\sinh(x\hat g)\,d\hat V` [-].

    Summed as the sinh series, term by term exact (:func:`stress_moment`):

    .. math::
       \hat H(x) = \sum_{k\ge0}\frac{x^{2k+1}}{(2k+1)!}\,\hat I_{2+m+2k},\qquad x = a\,p = \frac{aF}{\pi r^2}.

    Odd in x; :math:`\hat H \approx \hat I_{2+m}\,x` for small x.

    Parameters
    ----------
    x : array_like
        a F/(pi r^2) [-], |x| <= 400.
    m : float
        Rheological exponent [-].
    terms : int, optional
        Series length (default: enough for |x|, about 3 |x| + 30).
    """
    x = np.asarray(x, float)
    ax = np.abs(x)
    if np.any(ax > 400.0):
        raise ValueError("compaction_function: |a p| > 400 overflows the sinh series")
    K = int(terms) if terms is not None else int(3.0 * (ax.max() if ax.size else 0.0) + 30)
    total = np.zeros_like(ax)
    term = ax.copy()  # x^(2k+1)/(2k+1)!
    for k in range(K):
        total += term * stress_moment(2.0 + m + 2.0 * k)
        term = term * ax * ax / ((2 * k + 2) * (2 * k + 3))
    return np.sign(x) * total


class CompactionLaw:
    r"""Lumped Keedwell compaction dashpot of the tyre contact (eq 36 + eqs 40, 43).

    Power equivalence: the dashpot rate :math:`\dot y_c` at the contact force F
    dissipates what eq (36) dissipates in the stress field
    :math:`\sigma = F g(R,\theta)` (:math:`\dot\sigma = \dot F g`):

    .. math::
       F\dot y_c = \int\sigma\,\dot\varepsilon_c\,dV
       \ \Rightarrow\ \dot y_c = B\,|\dot F|^m \int g^{1+m}\sinh(aFg)\,dV
       = B\,|\dot F|^m\,\pi^{-1-m}r^{1-2m}\,\hat H\!\left(\frac{aF}{\pi r^2}\right),

    with :math:`\hat H` of :func:`compaction_function`, tabulated here as a cubic
    spline of :math:`\ln(\hat H(x)/x)` on a uniform x grid (``x_max``, ``nodes``).
    For small aF, :math:`\dot y_c \approx aB\,G(m,r)\,F|\dot F|^m` with
    :math:`G = \hat I_{2+m}/(\pi^{2+m}r^{1+2m}) = \int g^{2+m}dV`, the geometry factor of
    eqs (41)-(44).

    Parameters
    ----------
    a, B, m : float
        [1/Pa], [s^-1 (Pa/s)^-m], [-].
    radius : float
        Contact radius r [m].
    x_max : float
        Largest tabulated a p [-] (beyond it the series is summed directly).
    nodes : int
        Table size.
    """

    def __init__(self, *, a, B, m, radius, x_max=40.0, nodes=801):
        self.a, self.B, self.m = _check_rheology({"a": a, "B": B, "m": m})
        self.radius = _pos("radius", radius)
        self.area = math.pi * self.radius**2
        self.prefactor = self.B * math.pi ** (-1.0 - self.m) * self.radius ** (1.0 - 2.0 * self.m)
        self.x_max = _pos("x_max", x_max)
        x = np.linspace(0.0, self.x_max, int(nodes))
        ratio = np.empty_like(x)
        ratio[0] = stress_moment(2.0 + self.m)
        ratio[1:] = compaction_function(x[1:], self.m) / x[1:]
        spl = CubicSpline(x, np.log(ratio), bc_type=((1, 0.0), "not-a-knot"))
        self._h = x[1] - x[0]
        self._c = np.ascontiguousarray(spl.c.T)  # (nodes-1, 4), highest power first
        self._x0 = x
        self.I2m = float(ratio[0])

    @property
    def geometry_factor(self):
        """G(m, r) = int g^(2+m) dV [m^(-1-2m)] (eqs 41-44)."""
        return self.I2m / (math.pi ** (2.0 + self.m) * self.radius ** (1.0 + 2.0 * self.m))

    def H_hat(self, x):
        """Tabulated :math:`\\hat H(x)` [-] (vectorised; series beyond x_max)."""
        x = np.asarray(x, float)
        ax = np.abs(x)
        out = np.empty_like(ax)
        inside = ax <= self.x_max
        idx = np.minimum((ax[inside] / self._h).astype(int), self._c.shape[0] - 1)
        t = ax[inside] - self._x0[idx]
        c = self._c[idx]
        out[inside] = ax[inside] * np.exp(((c[:, 0] * t + c[:, 1]) * t + c[:, 2]) * t + c[:, 3])
        if np.any(~inside):
            out[~inside] = compaction_function(ax[~inside], self.m)
        return np.sign(x) * out

    def _H_scalar(self, x):
        ax = abs(x)
        if ax > self.x_max:
            return math.copysign(float(compaction_function(min(ax, 400.0), self.m)), x)
        i = min(int(ax / self._h), self._c.shape[0] - 1)
        t = ax - self._x0[i]
        c = self._c[i]
        return math.copysign(ax * math.exp(((c[0] * t + c[1]) * t + c[2]) * t + c[3]), x)

    def coefficient(self, force):
        r"""b(F) = B pi^(-1-m) r^(1-2m) H^(aF/(pi r^2)) so that dy_c/dt = b(F) |dF/dt|^m [m s^-1 (N/s)^-m]."""
        return self.prefactor * self.H_hat(self.a * np.asarray(force, float) / self.area)

    def coefficient_scalar(self, force):
        """Scalar, allocation-free :meth:`coefficient` (used in the ODE right-hand side)."""
        return self.prefactor * self._H_scalar(self.a * force / self.area)

    def rate(self, force, force_rate, rule="symmetric"):
        r"""Compaction rate :math:`\dot y_c` [m/s] for given F [N] and dF/dt [N/s].

        ``symmetric``: :math:`B|\dot F|^m\int g^{1+m}\sinh(aFg)dV` (odd in F);
        ``ratchet``: the same, set to 0 where F <= 0; ``loading``: also 0 where dF/dt <= 0.
        """
        if rule not in COMPACTION_RULES:
            raise ValueError(f"rule must be one of {COMPACTION_RULES}, got {rule!r}")
        F = np.asarray(force, float)
        Fd = np.asarray(force_rate, float)
        out = self.coefficient(F) * np.abs(Fd) ** self.m
        if rule in ("ratchet", "loading"):
            out = np.where(F > 0, out, 0.0)
        if rule == "loading":
            out = np.where(Fd > 0, out, 0.0)
        return out


def harmonic_equivalent_damping(law, amplitude, omega, *, rule="symmetric", points=65536):
    r"""Equivalent linear dashpot of the lumped law under F = F0 cos(omega t) [N s/m].

    :math:`C = F_0^2/(2\bar W)`, :math:`\bar W = \langle F\dot y_c\rangle` over one
    period with :math:`\dot F = -\omega F_0\sin\omega t` (midpoint rule, ``points``
    per period; relative error O(points^-(1+m)) from the kink of :math:`|\sin|^m`,
    about 3e-8 with the default). At small
    :math:`aF_0` and ``symmetric``:

    .. math::
       \bar W \to aB\,G\,\omega^m F_0^{2+m}\,\langle\cos^2\theta\,|\sin\theta|^m\rangle,
       \quad \langle\cos^2|\sin|^m\rangle = \frac{\Gamma(\frac{m+1}{2})}{2\sqrt\pi\,\Gamma(2+\frac m2)},

    i.e. the eq (41)-(45) C_eq with eq (39)'s phasor factor :math:`\tfrac12\cos(m\pi/2)`
    replaced by the exact time average (equal at m = 0; 0.863 of it at m = 1/2).
    ``ratchet`` dissipates exactly half of ``symmetric``.
    """
    F0, om = np.broadcast_arrays(np.asarray(amplitude, float), np.asarray(omega, float))
    shape = F0.shape
    F0, om = F0.ravel(), om.ravel()
    th = (np.arange(int(points)) + 0.5) * 2.0 * np.pi / int(points)
    F = F0[:, None] * np.cos(th)[None, :]
    Fd = -(om * F0)[:, None] * np.sin(th)[None, :]
    W = np.mean(F * law.rate(F, Fd, rule), axis=1)
    return (F0**2 / (2.0 * W)).reshape(shape)


def phasor_equivalent_damping(amplitude, omega, *, a, B, m, radius, time_average="phasor"):
    r"""C_eq of eqs (41)-(45), written independently of :mod:`vsoil.nonlinear` [N s/m].

    .. math::
       C_{eq} = \frac{1}{2c(m)\,aB\,G(m,r)\,\omega^m|F|^m},\qquad
       c = \tfrac12\cos\frac{m\pi}{2}\ (\text{phasor, eq 39})\quad\text{or}\quad
       c = \frac{\Gamma(\frac{m+1}{2})}{2\sqrt\pi\Gamma(2+\frac m2)}\ (\text{``literal''}),

    :math:`G = \hat I_{2+m}/(\pi^{2+m}r^{1+2m})` (:func:`stress_moment`; the exact
    angular factor 1/(3+m) of eq 42).
    """
    a, B, m = _check_rheology({"a": a, "B": B, "m": m})
    r = _pos("radius", radius)
    G = float(stress_moment(2.0 + m)) / (math.pi ** (2.0 + m) * r ** (1.0 + 2.0 * m))
    if time_average == "phasor":
        c = 0.5 * math.cos(m * math.pi / 2.0)
    elif time_average == "literal":
        c = special.gamma((m + 1.0) / 2.0) / (2.0 * math.sqrt(math.pi) * special.gamma(2.0 + m / 2.0))
    else:
        raise ValueError("time_average must be 'phasor' or 'literal'")
    F = np.abs(np.asarray(amplitude, float))
    return 1.0 / (2.0 * c * a * B * G * np.asarray(omega, float) ** m * F**m)


def closure_rate(v, c, m):
    r"""Root z of :math:`z + c|z|^m = v` on the branch with the sign of v [same unit as v].

    In the passage ODE, :math:`z = \dot F/k_{T\infty}` is the tyre-closure rate left
    after compaction, :math:`v` the closure rate without it, :math:`c = b(F)k_{T\infty}^m`
    and :math:`\dot y_c = v - z`. For c >= 0 and v >= 0 the left side is increasing on
    [0, v]: one root there (loading, continuous with the elastic solution
    z = v at c = 0). For v < 0 there is exactly one root with z < 0,
    :math:`|z| > c^{1/(1-m)}` (other roots with z > 0 exist when the law is
    non-unique; they are not taken). For c < 0 (tension, ``symmetric`` law) by
    symmetry z(v, c) = -z(-v, -c). v = 0 gives z = 0. m = 1/2 in closed form,
    m = 0 explicit, else Brent's method.
    """
    if c == 0.0 or v == 0.0 and c > 0.0:
        return v
    if c < 0.0:
        return -closure_rate(-v, -c, m)
    if m == 0.0:
        return v - c
    V = abs(v)
    if m == 0.5:
        if v > 0.0:
            q = 2.0 * V / (c + math.sqrt(c * c + 4.0 * V))
            return q * q
        q = 0.5 * (c + math.sqrt(c * c + 4.0 * V))
        return -q * q
    from scipy.optimize import brentq

    if v > 0.0:
        return brentq(lambda z: z + c * z**m - V, 0.0, V, xtol=1e-300, rtol=1e-14)
    lo = c ** (1.0 / (1.0 - m))
    return -brentq(lambda z: z - c * z**m - V, lo, lo + V / (1.0 - m) + 1e-300,
                   xtol=1e-300, rtol=1e-14)


# ---------------------------------------------------------------------------
# passage result
# ---------------------------------------------------------------------------


@dataclass
class PassageResult:
    """Time histories of one passage (SI; sign conventions in the module doc).

    time [s], vehicle_x [m] = V t, roughness [m] (height under the tyre, up),
    sprung_displacement, unsprung_displacement [m] (up), sprung_acceleration,
    unsprung_acceleration [m/s^2] (up), contact_force [N] (dynamic, compression
    positive), soil_displacement [m] (w = w_hs + y_c, down), sinkage [m] (y_c,
    compaction dashpot, down), path_x [m] and rut_depth [m] (down) on the path
    grid. ``info`` holds the solver statistics, run time and the model options.
    """

    time: np.ndarray
    vehicle_x: np.ndarray
    roughness: np.ndarray
    sprung_displacement: np.ndarray
    unsprung_displacement: np.ndarray
    sprung_acceleration: np.ndarray
    unsprung_acceleration: np.ndarray
    contact_force: np.ndarray
    soil_displacement: np.ndarray
    sinkage: np.ndarray
    path_x: np.ndarray
    rut_depth: np.ndarray
    speed: float
    radius: float
    route: str
    nonlinear: bool
    info: dict = field(default_factory=dict)

    @property
    def dt(self):
        """Output sample interval [s]."""
        return float(self.time[1] - self.time[0])

    def series(self):
        """The time-history variables as a dict name -> array."""
        return {k: getattr(self, k) for k in (
            "roughness", "sprung_displacement", "unsprung_displacement", "sprung_acceleration",
            "unsprung_acceleration", "contact_force", "soil_displacement", "sinkage")}


def _case_parts(case):
    from .study.config import validate_case
    from .study.stages import characterize_case
    from .vehicle import vehicle_from_config

    if not isinstance(case, dict):
        raise ValueError(f"case must be a mapping, got {type(case).__name__}")
    case = validate_case(case)
    soil = characterize_case(case)
    vehicle = _quarter_car(vehicle_from_config(case["vehicle"]))
    return case, soil, vehicle


# ---------------------------------------------------------------------------
# 2. linear passage by inverse FFT
# ---------------------------------------------------------------------------


def ifft_passage(case, *, length, dx, seed, profile=None, tire_model="hysteretic",
                 soil_loss_factor=None, half_space="exact", fit=None, method="random_phase"):
    r"""Linear passage by inverse FFT of transfer function x roughness spectrum.

    The tyre sees :math:`y(t) = \mathrm{profile}(Vt)`, sampled at dt = dx/V; with
    :math:`Y_k` = rfft(y) on :math:`f_k = k/T`,

    .. math::
       q(t_n) = \mathrm{irfft}\big[H_q(\omega_k)\,Y_k\big],\qquad
       H_F = K_{sys},\ H_w = \frac{K_{sys}}{K_{soil}},\ H_U = (1-H_w)\Big(1-\frac{K_{veh}}{k_T}\Big),\
       H_S = H_U\frac{k_s}{k_s - M_S\omega^2}

    (eqs 24-30), accelerations with :math:`-\omega^2`. The result is the periodic
    steady state of the periodic profile (no start transient).

    Parameters
    ----------
    case : mapping
        One config case (validated here). Vehicle model must be ``quarter_car``.
    length, dx, seed : see :func:`roughness_realization` (ignored with ``profile``).
    profile : RoughnessProfile, optional
    tire_model : {"hysteretic", "zener"}
        ``hysteretic`` = eq (19) exactly (as :mod:`vsoil.linear`); ``zener`` = the
        causal tyre of :func:`zener_tyre` used by :func:`simulate_passage`.
    soil_loss_factor : float, optional
        eta of eq (14); default the case's soil eta (eq 9) as in :mod:`vsoil.linear`.
        0 gives the loss-less half-space of the state-space model.
    half_space : {"exact", "rational"}
        Miller-Pursey receptance, or the rational fit ``fit`` (default: fitted here).

    Returns
    -------
    PassageResult (route "ifft", sinkage and rut 0)
    """
    case, soil, vehicle = _case_parts(case)
    V, r = float(case["speed"]), float(case["contact_radius"])
    if profile is None:
        profile = roughness_realization(case, length=length, dx=dx, seed=seed, method=method)
    y = profile.height
    N = y.size
    dt = profile.dx / V
    f = np.fft.rfftfreq(N, dt)
    omega = 2.0 * np.pi * f
    mat = dict(c_p=float(soil.c_p), c_s=float(soil.c_s), rho=float(soil.rho), radius=r)
    eta = float(soil.eta) if soil_loss_factor is None else float(soil_loss_factor)
    if half_space == "exact":
        alpha = halfspace.receptance(f, **mat)
        K_soil = (1.0 + 1j * eta) / alpha
    elif half_space == "rational":
        fit = fit_half_space(**mat) if fit is None else fit
        K_soil = (1.0 + 1j * eta) * fit(f)
    else:
        raise ValueError(f"half_space must be 'exact' or 'rational', got {half_space!r}")
    if tire_model == "hysteretic":
        k_T = vehicle.tire_stiffness * (1.0 + 1j * vehicle.tire_loss_factor) + 0.0 * omega
    else:
        k_T = _tyre_for(vehicle, tire_model)["stiffness"](omega)
    H = _transfer_functions(omega, vehicle, k_T, K_soil)
    Y = np.fft.rfft(y)

    def back(h):
        return np.fft.irfft(h * Y, n=N)

    t = np.arange(N) * dt
    zeros = np.zeros(N)
    return PassageResult(
        time=t, vehicle_x=V * t, roughness=y.copy(), sprung_displacement=back(H["S"]),
        unsprung_displacement=back(H["U"]), sprung_acceleration=back(-omega**2 * H["S"]),
        unsprung_acceleration=back(-omega**2 * H["U"]), contact_force=back(H["F"]),
        soil_displacement=back(H["w"]), sinkage=zeros.copy(), path_x=profile.x.copy(),
        rut_depth=zeros.copy(), speed=V, radius=r, route="ifft", nonlinear=False,
        info=dict(tire_model=tire_model, soil_loss_factor=eta, half_space=half_space,
                  seed=profile.seed, dx=profile.dx, length=profile.length,
                  roughness_method=profile.method))


# ---------------------------------------------------------------------------
# 4. state-space passage (linear or non-linear) by solve_ivp
# ---------------------------------------------------------------------------


class _PeriodicInput:
    """Periodic cubic-spline input y(t), dy/dt(t) on a uniform grid, scalar fast path."""

    def __init__(self, y, dt):
        n = y.size
        self.period = n * dt
        tt = np.arange(n + 1) * dt
        spl = CubicSpline(tt, np.concatenate([y, y[:1]]), bc_type="periodic")
        self._c = np.ascontiguousarray(spl.c.T)
        self.dt = dt
        self.n = n

    def __call__(self, t):
        tm = t % self.period
        i = min(int(tm / self.dt), self.n - 1)
        s = tm - i * self.dt
        c3, c2, c1, c0 = self._c[i]
        return ((c3 * s + c2) * s + c1) * s + c0, (3.0 * c3 * s + 2.0 * c2) * s + c1


def _upsample(y, factor):
    """Band-limited (FFT zero-padding) upsampling of a periodic sequence."""
    if factor == 1:
        return np.asarray(y, float)
    N = y.size
    X = np.fft.rfft(y)
    if N % 2 == 0:
        X[-1] = 0.0
    Xu = np.zeros(N * factor // 2 + 1, complex)
    Xu[:X.size] = X * factor
    return np.fft.irfft(Xu, n=N * factor)


def _periodic_state(profile, V, vehicle, tyre, fit, t0, force_rate=False):
    """State of the linear state-space model at time t0 in its periodic steady state.

    Each state is a linear functional of the roughness with a known transfer
    function (rational half-space, Zener tyre, no dashpot); evaluated as the
    Fourier sum of transfer function x rfft(profile) at t0.
    """
    y = profile.height
    N = y.size
    dt = profile.dx / V
    f = np.fft.rfftfreq(N, dt)
    omega = 2.0 * np.pi * f
    s = 1j * omega
    H = _transfer_functions(omega, vehicle, tyre["stiffness"](omega), fit(f))
    A, b, _, _, _ = fit.state_space()
    lam, Vec = np.linalg.eig(A)
    bb = np.linalg.solve(Vec, b.astype(complex))
    Hq = (Vec[None, :, :] @ (bb[None, :] / (s[:, None] - lam[None, :]))[:, :, None])[:, :, 0]
    Hq = Hq * H["w"][:, None]
    H_delta = 1.0 - H["w"] - H["U"]
    H_F1 = tyre["k_1"] * s * tyre["tau"] / (1.0 + s * tyre["tau"]) * H_delta
    Y = np.fft.rfft(y)
    wgt = np.full(f.size, 2.0 / N)
    wgt[0] = 1.0 / N
    if N % 2 == 0:
        wgt[-1] = 0.0
    ph = wgt * Y * np.exp(1j * omega * t0)

    def val(h):
        return float(np.sum(h * ph).real)

    if force_rate:
        return val(s * H["F"])
    nh = A.shape[0]
    z = np.zeros(7 + nh)
    z[0], z[1] = val(H["S"]), val(s * H["S"])
    z[2], z[3] = val(H["U"]), val(s * H["U"])
    z[4], z[5] = val(H_F1), val(H["w"])
    z[6:6 + nh] = (Hq * ph[:, None]).sum(axis=0).real
    return z


def rut_from_sinkage(time, sinkage, *, path_x, speed, radius):
    r"""Rut depth along the path from the compaction history [m].

    Rule (contact patch of length 2r): the lumped dashpot compacts the soil under
    the whole patch uniformly, so the point x receives the increments of y_c
    while it lies under the patch, :math:`|x - Vt| < r`:

    .. math:: \mathrm{rut}(x) = y_c\Big(\frac{x+r}{V}\Big) - y_c\Big(\frac{x-r}{V}\Big),

    i.e. the compaction rate averaged over the patch passage time 2r/V, times 2r/V.
    ``time`` must cover [(x_min - r)/V, (x_max + r)/V]; linear interpolation in time.
    """
    t1 = (np.asarray(path_x) + radius) / speed
    t0 = (np.asarray(path_x) - radius) / speed
    if t0.min() < time[0] - 1e-12 or t1.max() > time[-1] + 1e-12:
        raise ValueError("the sinkage history does not cover the patch passage of every path point")
    return np.interp(t1, time, sinkage) - np.interp(t0, time, sinkage)


def simulate_passage(case, *, length, dx, seed, rheology=None, nonlinear=True, rule="ratchet",
                     profile=None, fit=None, include_static_load=False, warmup=None,
                     initial="periodic", input_upsample=2, rate_filter=None, method="LSODA",
                     rtol=1e-6, atol_scale=1e-9, max_step=None, roughness_method="random_phase"):
    r"""Passage of the quarter car over a seeded profile, state space + solve_ivp.

    Model (dynamic parts about the static equilibrium):

    .. math::
       M_S\ddot x_S = -k_s(x_S-x_U) - C_s(\dot x_S-\dot x_U),\qquad
       M_U\ddot x_U = k_s(x_S-x_U) + C_s(\dot x_S-\dot x_U) + F,

       F = k_a\delta + F_1,\quad \dot F_1 = k_1\dot\delta - F_1/\tau,\quad
       \delta = y(t) - w_{hs} - y_c - x_U \quad(\text{Zener tyre, } :func:`zener_tyre`),

       F = d\,w_{hs} + e\,\dot w_{hs} + c\,q,\quad \dot q = A q + b\,w_{hs}
       \quad(\text{rational half-space, } :func:`fit_half_space`),

       \dot y_c = b(F)\,|\dot F|^m \quad(\text{lumped eq 36, } :class:`CompactionLaw`).

    The half-space relation is solved for :math:`\dot w_{hs}` (e > 0), and the
    implicit compaction relation is reduced to the scalar :func:`closure_rate`
    with :math:`\dot F = k_{T\infty}\,z`, :math:`k_{T\infty}=k_a+k_1`.

    Parameters
    ----------
    case : mapping
        One config case (validated); quarter car.
    length, dx, seed : float, float, int
        Path length [m], output / profile spacing [m], roughness seed.
    rheology : mapping, optional
        ``a`` [1/Pa], ``B`` [s^-1 (Pa/s)^-m], ``m`` [-]; default ``case["rheology"]``.
        Needed only if ``nonlinear``.
    nonlinear : bool
        With the compaction dashpot (True) or without it (the linear state-space model).
    rule : {"ratchet", "symmetric", "loading"}
        ``ratchet`` (default): compaction wherever F > 0 (compression), at
        :math:`B|\dot F|^m` x ..., never recovered (y_c non-decreasing).
        ``symmetric``: the odd law as written (y_c follows tension too and oscillates).
        ``loading``: compaction only while F > 0 and dF/dt > 0.
    profile : RoughnessProfile, optional
        Use this profile instead of generating one.
    fit : RationalStiffness, optional
        Half-space model (default :func:`fit_half_space` of the case's soil).
    include_static_load : bool
        Evaluate the dashpot at F + (M_S + M_U) g instead of the dynamic F (the
        paper, and the default, ignore the static weight).
    warmup : float, optional
        Time [s] driven before x = 0 on the periodic continuation of the profile
        (default: r/V for the linear model, r/V + 2 s with the dashpot, so that
        the transient of switching the dashpot on has decayed before x = 0).
    initial : {"periodic", "rest"}
        Initial state at t = -warmup: the periodic steady state of the *linear*
        state-space model (from its transfer functions, so the linear run has no
        start transient at all), or rest (all states 0).
    input_upsample : int
        The profile is band-limited-upsampled (FFT zero padding) by this factor
        before the periodic cubic spline that feeds y(t), dy/dt to the ODE (the
        spline of the raw samples deviates from the band-limited signal by ~1e-3
        near the Nyquist frequency).
    rate_filter : float, optional
        Time constant tau_f [s] of a first-order filter on the force rate used by
        the law, :math:`\dot y_c = b(F)|r_F|^m`, :math:`\tau_f\dot r_F = \dot F - r_F`
        (one more state). Without it (default for ``loading``) the implicit relation
        is solved exactly by :func:`closure_rate`. ``ratchet`` and ``symmetric`` need
        it (default 0.1 ms): with compaction during unloading the implicit relation
        has a jump at every force reversal and, for m < 1, several roots (the law
        is not Lipschitz at dF/dt = 0); the filter makes the ODE well posed.
    method : str
        solve_ivp method ("LSODA" default, "Radau", "BDF").
    rtol, atol_scale : float
        Relative tolerance; absolute tolerances = atol_scale x state scales.
    max_step : float, optional
        [s]; default 2 dt_out.

    Returns
    -------
    PassageResult (route "state_space")
    """
    case, soil, vehicle = _case_parts(case)
    if rule not in COMPACTION_RULES:
        raise ValueError(f"rule must be one of {COMPACTION_RULES}, got {rule!r}")
    if nonlinear:
        a, B, m = _check_rheology(rheology if rheology is not None else case.get("rheology"))
    V, r = float(case["speed"]), float(case["contact_radius"])
    if profile is None:
        profile = roughness_realization(case, length=length, dx=dx, seed=seed,
                                        method=roughness_method)
    mat = dict(c_p=float(soil.c_p), c_s=float(soil.c_s), rho=float(soil.rho), radius=r)
    fit = fit_half_space(**mat) if fit is None else fit
    A_h, b_h, c_h, d_h, e_h = fit.state_space()
    nh = A_h.shape[0]
    tyre = _tyre_for(vehicle, "zener")
    k_a, k_1, tau = tyre["k_a"], tyre["k_1"], tyre["tau"]
    k_inf = k_a + k_1
    MS, MU = vehicle.sprung_mass, vehicle.mass
    ks, cs = vehicle.suspension_stiffness, vehicle.suspension_damping
    dt_out = profile.dx / V
    if warmup is None:
        warmup = 1.001 * r / V + (2.0 if nonlinear else 0.0)
    warmup = float(warmup)
    if initial not in ("periodic", "rest"):
        raise ValueError(f"initial must be 'periodic' or 'rest', got {initial!r}")
    up = int(input_upsample)
    if up < 1:
        raise ValueError(f"input_upsample must be an integer >= 1, got {input_upsample!r}")
    inp = _PeriodicInput(_upsample(profile.height, up), dt_out / up)
    law = CompactionLaw(a=a, B=B, m=m, radius=r) if nonlinear else None
    F_static = (MS + MU) * GRAVITY if include_static_load else 0.0
    rule_code = COMPACTION_RULES.index(rule)
    if rate_filter is None and nonlinear and rule != "loading":
        rate_filter = 1e-4
    filt = nonlinear and rate_filter is not None
    tau_f = _pos("rate_filter", rate_filter) if filt else 0.0
    # state: [x_S, v_S, x_U, v_U, F_1, w_hs, q (nh), y_c, (r_F)]
    iw, iq, iy = 5, 6, 6 + nh
    n_state = 7 + nh + (1 if filt else 0)
    ncalls = [0]
    m_ = m if nonlinear else 0.0

    def rhs_parts(t, z):
        ncalls[0] += 1
        xs, vs, xu, vu, F1, w = z[0], z[1], z[2], z[3], z[4], z[5]
        q = z[iq:iy]
        yc = z[iy]
        yr, ydr = inp(t)
        delta = yr - w - yc - xu
        F = k_a * delta + F1
        wd = (F - d_h * w - c_h @ q) / e_h
        v0 = ydr - wd - vu  # tyre closure rate without compaction
        ycd = 0.0
        if nonlinear:
            Fc = F + F_static
            if rule_code == 0 and Fc <= 0.0:
                bF = 0.0
            else:
                bF = law.coefficient_scalar(Fc)
            if filt:
                rF = z[iy + 1]
                if bF != 0.0 and not (rule_code == 2 and (Fc <= 0.0 or rF <= 0.0)):
                    ycd = bF * abs(rF) ** m_
            elif bF != 0.0:
                v1 = v0 - F1 / (tau * k_inf)
                if rule_code == 2 and (Fc <= 0.0 or v1 <= 0.0):
                    ycd = 0.0
                else:
                    zz = closure_rate(v1, bF * k_inf**m_, m_)
                    ycd = v1 - zz
        dd = v0 - ycd
        ssp = ks * (xs - xu) + cs * (vs - vu)
        out = np.empty(n_state)
        out[0] = vs
        out[1] = -ssp / MS
        out[2] = vu
        out[3] = (ssp + F) / MU
        out[4] = k_1 * dd - F1 / tau
        out[5] = wd
        out[iq:iy] = A_h @ q + b_h * w
        out[iy] = ycd
        if filt:
            Fd = k_a * dd + out[4]
            out[iy + 1] = (Fd - z[iy + 1]) / tau_f
        return out, F

    def rhs(t, z):
        return rhs_parts(t, z)[0]

    # linear Jacobian (exact for nonlinear=False)
    J = np.zeros((n_state, n_state))
    J[0, 1] = 1.0
    J[1, 0], J[1, 1], J[1, 2], J[1, 3] = -ks / MS, -cs / MS, ks / MS, cs / MS
    J[2, 3] = 1.0
    # F = k_a (y - w - y_c - x_U) + F_1
    dF = np.zeros(n_state)
    dF[2], dF[iw], dF[iy], dF[4] = -k_a, -k_a, -k_a, 1.0
    J[3, :] = dF / MU
    J[3, 0] += ks / MU
    J[3, 1] += cs / MU
    J[3, 2] -= ks / MU
    J[3, 3] -= cs / MU
    dwd = dF / e_h
    dwd[iw] -= d_h / e_h
    dwd[iq:iy] -= c_h / e_h
    J[iw, :] = dwd
    # dd = ydr - wd - vu
    ddd = -dwd.copy()
    ddd[3] -= 1.0
    J[4, :] = k_1 * ddd
    J[4, 4] -= 1.0 / tau
    J[iq:iy, iq:iy] = A_h
    J[iq:iy, iw] = b_h

    # state scales for the absolute tolerances
    y_rms = float(np.std(profile.height)) or 1e-3
    F_scale = k_a * y_rms
    scales = np.full(n_state, y_rms)
    scales[[1, 3]] = y_rms * 2.0 * np.pi * 5.0
    scales[4] = F_scale
    scales[iq:iy] = F_scale
    scales[iw] = F_scale / fit.static_stiffness
    scales[iy] = max(F_scale / fit.static_stiffness, 1e-6)
    if filt:
        scales[iy + 1] = F_scale * 2.0 * np.pi * 5.0
    atol = atol_scale * scales
    N = profile.height.size
    t_out = np.arange(N) * dt_out
    t_end = t_out[-1] + r / V + dt_out
    t_rut = np.concatenate([t_out - r / V, t_out + r / V])
    t_all = np.unique(np.concatenate([t_out, t_rut[(t_rut >= -warmup) & (t_rut <= t_end)],
                                      [-warmup, t_end]]))
    t0 = -warmup
    if t_rut.min() < t0:
        raise ValueError("warmup must be >= r/V so the rut of the first path points is covered")
    kw = dict(rtol=rtol, atol=atol, t_eval=t_all,
              max_step=2.0 * dt_out if max_step is None else float(max_step))
    if method in ("LSODA", "Radau", "BDF") and not nonlinear:
        kw["jac"] = (lambda t, z: J) if method == "LSODA" else J
    wall = _time.perf_counter()
    z0 = np.zeros(n_state)
    if initial == "periodic":
        z0[:7 + nh] = _periodic_state(profile, V, vehicle, tyre, fit, t0)
        if filt:
            z0[iy + 1] = _periodic_state(profile, V, vehicle, tyre, fit, t0, force_rate=True)
    sol = integrate.solve_ivp(rhs, (t0, t_end), z0, method=method, **kw)
    wall = _time.perf_counter() - wall
    if sol.status != 0:
        raise RuntimeError(f"passage ODE failed: {sol.message}")
    Z = sol.y
    tt = sol.t
    pick = np.searchsorted(tt, t_out)
    if not np.array_equal(tt[pick], t_out):
        raise RuntimeError("solve_ivp did not return the requested output times")
    Zo = Z[:, pick]
    acc_s = np.empty(N)
    acc_u = np.empty(N)
    Fo = np.empty(N)
    yr = np.empty(N)
    n_before = ncalls[0]
    for j in range(N):
        d, Fj = rhs_parts(t_out[j], Zo[:, j])
        acc_s[j], acc_u[j], Fo[j] = d[1], d[3], Fj
        yr[j] = inp(t_out[j])[0]
    ncalls[0] = n_before
    sink = Z[iy]
    rut = rut_from_sinkage(tt, sink, path_x=profile.x, speed=V, radius=r)
    info = dict(method=method, rtol=rtol, nfev=int(sol.nfev), njev=int(getattr(sol, "njev", 0)),
                nlu=int(getattr(sol, "nlu", 0)), run_time_s=wall, warmup_s=warmup,
                initial=initial, input_upsample=up, rate_filter_s=tau_f if filt else None,
                rule=rule if nonlinear else "none", include_static_load=bool(include_static_load),
                static_load_N=F_static, fit_order=fit.order, fit_max_rel_error=fit.max_rel_error,
                fit_band_Hz=fit.band, tire_model="zener", tyre=dict(k_a=k_a, k_1=k_1, tau=tau),
                seed=profile.seed, dx=profile.dx, length=profile.length,
                roughness_method=profile.method)
    if nonlinear:
        info["rheology"] = {"a": a, "B": B, "m": m}
    return PassageResult(
        time=t_out, vehicle_x=V * t_out, roughness=yr, sprung_displacement=Zo[0].copy(),
        unsprung_displacement=Zo[2].copy(), sprung_acceleration=acc_s,
        unsprung_acceleration=acc_u, contact_force=Fo, soil_displacement=Zo[iw] + Zo[iy],
        sinkage=Zo[iy].copy(), path_x=profile.x.copy(), rut_depth=rut, speed=V, radius=r,
        route="state_space", nonlinear=bool(nonlinear), info=info)


def rut_statistics(result):
    """Mean, rms, standard deviation, max and min of the rut depth [m], and the mean
    compaction rate [m/s] (dict)."""
    rut = np.asarray(result.rut_depth, float)
    return dict(mean=float(rut.mean()), rms=float(np.sqrt(np.mean(rut**2))),
                std=float(rut.std()), max=float(rut.max()), min=float(rut.min()),
                final_sinkage=float(result.sinkage[-1]))


# ---------------------------------------------------------------------------
# 5. wayside vibration field
# ---------------------------------------------------------------------------


def _green_table(c_p, c_s, rho, r0_max, step=0.05, switch_wavelengths=None):
    """Cubic spline of g(r0) = mu r u_z/P (hybrid point load) on [0, r0_max] [-]."""
    from . import farfield

    n = int(math.ceil(r0_max / step)) + 4
    r0 = np.arange(n) * step
    f_ref = 1.0
    dist = np.maximum(r0, 1e-6) * c_s / (2.0 * np.pi * f_ref)
    G = farfield.hybrid_point_load(dist, f_ref, c_p=c_p, c_s=c_s, rho=rho,
                                   switch_wavelengths=switch_wavelengths)
    g = G * rho * c_s**2 * dist
    return CubicSpline(r0, g)


def wayside_field(result, grid_x, grid_y, frame_times, *, c_p, c_s, rho, band=None,
                  r_min=None, chunk=512, switch_wavelengths=None):
    r"""Vertical particle velocity on the ground surface during the passage [m/s].

    The contact-force history (dynamic part, over the record duration T, taken as
    periodic) is written as harmonics :math:`F(t)=\sum_k\mathrm{Re}[F_k e^{i\omega_k t}]`
    (one-sided rfft). Each radiates from the vehicle's *current* position
    (quasi-static source position, Doppler shift neglected: V/c_R = 0.1 for the
    paper's clay at 5.56 m/s):

    .. math::
       v(x,y,t) = \sum_k \mathrm{Re}\big[i\omega_k F_k\,G(r(t),f_k)\,e^{i\omega_k t}\big],
       \qquad r(t) = \sqrt{(x - x_{veh}(t))^2 + y^2},

    G = :func:`vsoil.farfield.hybrid_point_load` [m/N] (Lamb's point load, exact near,
    Rayleigh-only far). G(r, f) = g(2 pi f r/c_S)/(mu r) with g tabulated once on a
    1-D grid in r0 = k_S r (cubic spline, 0.05 step); then for each frequency
    chunk the matrix :math:`r\,u` on a uniform r grid (10 points per shortest
    Rayleigh wavelength) times the frame phasors is one matrix product, and the
    receivers are interpolated in r (4-point Lagrange on r u, then / r).

    Parameters
    ----------
    result : PassageResult
        Needs ``time``, ``vehicle_x``, ``contact_force`` (uniform time grid).
    grid_x, grid_y : 1-D arrays
        Receiver coordinates [m]: x along the path (the vehicle drives along y = 0
        from x = 0), y the offset from it.
    frame_times : 1-D array
        Times of the frames [s], within the record.
    c_p, c_s, rho : float
        Soil [m/s], [m/s], [kg/m^3].
    band : (f_lo, f_hi), optional
        Frequencies kept [Hz] (default all but DC, up to the Nyquist frequency).
    r_min : float, optional
        Smallest source distance [m] (default the contact radius; the point-load
        field is singular at r = 0).
    chunk : int
        Frequencies per matrix product.

    Returns
    -------
    ndarray, shape (frame, y, x)
        Vertical particle velocity [m/s], positive **downward** (the sign of u_z
        in :mod:`vsoil.farfield`, compression force positive).
    """
    gx = np.asarray(grid_x, float).ravel()
    gy = np.asarray(grid_y, float).ravel()
    ft = np.asarray(frame_times, float).ravel()
    if gx.size == 0 or gy.size == 0 or ft.size == 0:
        raise ValueError("grid_x, grid_y and frame_times must be non-empty")
    if not (np.all(np.isfinite(gx)) and np.all(np.isfinite(gy)) and np.all(np.isfinite(ft))):
        raise ValueError("grid_x, grid_y and frame_times must be finite")
    c_p, c_s, rho = _pos("c_p", c_p), _pos("c_s", c_s), _pos("rho", rho)
    t = np.asarray(result.time, float)
    F = np.asarray(result.contact_force, float)
    N = t.size
    dt = t[1] - t[0]
    if ft.min() < t[0] - 1e-9 or ft.max() > t[-1] + dt:
        raise ValueError("frame_times must lie within the record")
    f = np.fft.rfftfreq(N, dt)
    Fk = np.fft.rfft(F - F.mean()) * (2.0 / N)
    lo, hi = (f[1], f[-1]) if band is None else (float(band[0]), float(band[1]))
    keep = (f >= lo) & (f <= hi) & (f > 0)
    if N % 2 == 0:
        keep[-1] = False  # Nyquist bin (its 2/N weight would double it)
    f, Fk = f[keep], Fk[keep]
    if f.size == 0:
        raise ValueError("no frequency of the record lies in the band")
    mu = rho * c_s**2
    r_min = float(result.radius) if r_min is None else _pos("r_min", r_min)
    xv = np.interp(ft, t, result.vehicle_x)
    dxr = gx[None, None, :] - xv[:, None, None]
    R = np.maximum(np.sqrt(dxr**2 + gy[None, :, None] ** 2), r_min)  # (frame, y, x)
    r_max = float(R.max())
    from .soil import rayleigh_speed

    c_r = float(rayleigh_speed(c_p, c_s))
    dr = min(c_r / f.max() / 10.0, max(r_max - r_min, 1e-3) / 8.0)
    nr = int(math.ceil((r_max - r_min) / dr)) + 4
    rg = r_min + (np.arange(nr) - 1) * dr  # one node below r_min for the 4-point stencil
    rg[0] = max(rg[0], 1e-3 * r_min)
    spline = _green_table(c_p, c_s, rho, 2.0 * np.pi * f.max() * rg[-1] / c_s,
                          switch_wavelengths=switch_wavelengths)
    Q = np.zeros((nr, ft.size))  # r u on the r grid, per frame
    for i0 in range(0, f.size, int(chunk)):
        fc = f[i0:i0 + int(chunk)]
        wc = 2.0 * np.pi * fc
        g = spline(np.outer(rg, wc / c_s)) / mu  # r G(r, f)  [m^2/N]
        ph = (1j * wc * Fk[i0:i0 + int(chunk)])[:, None] * np.exp(1j * np.outer(wc, ft))
        Q += (g @ ph).real
    # 4-point Lagrange interpolation of r u in r, per frame
    pos = (R - rg[0]) / dr
    i = np.clip(np.floor(pos).astype(int) - 1, 0, nr - 4)
    s = pos - (i + 1)
    w0 = -s * (s - 1.0) * (s - 2.0) / 6.0
    w1 = (s + 1.0) * (s - 1.0) * (s - 2.0) / 2.0
    w2 = -(s + 1.0) * s * (s - 2.0) / 2.0
    w3 = (s + 1.0) * s * (s - 1.0) / 6.0
    fr = np.arange(ft.size)[:, None, None]
    Qt = Q.T  # (frame, nr)
    out = (w0 * Qt[fr, i] + w1 * Qt[fr, i + 1] + w2 * Qt[fr, i + 2] + w3 * Qt[fr, i + 3])
    return out / R


@dataclass(frozen=True)
class PassageStage:
    """A case's passage with its wayside field and ISO 2631-1 ride assessment."""

    result: PassageResult
    field: tuple
    ride: object
    seed: int


def run_passage(case):
    """The time-domain passage of a validated case (its ``passage`` block).

    Non-linear with the Keedwell rut when the case has ``rheology`` (linear state
    space otherwise), the wayside particle velocity on the ``field_x`` x ``field_y``
    grid at ``frames`` instants (:func:`wayside_field`), and the ISO 2631-1 ride of
    the sprung mass (:func:`vsoil.assessment.ride_assessment`, Wk weighting).
    """
    from .assessment import ride_assessment
    from .study.stages import characterize_case

    p = case["passage"]
    rheo = case.get("rheology")
    result = simulate_passage(case, length=p["length"], dx=p["dx"], seed=p["seed"],
                              rheology=rheo, nonlinear=rheo is not None, rule=p["rule"])
    soil = characterize_case(case)
    gx = np.linspace(p["field_x"][0], p["field_x"][1], int(p["field_x"][2]))
    gy = np.linspace(p["field_y"][0], p["field_y"][1], int(p["field_y"][2]))
    frames = np.linspace(result.time[0], result.time[-1], int(p["frames"]))
    velocity = wayside_field(result, gx, gy, frames, c_p=float(soil.c_p), c_s=float(soil.c_s),
                             rho=float(soil.rho), band=tuple(p["field_band"]))
    ride = ride_assessment(result.sprung_acceleration, 1.0 / result.dt)
    return PassageStage(result, (frames, gx, gy, velocity), ride, int(p["seed"]))
