"""The layered half-space: its profile, the Kausel-Roesset stiffness matrices, the surface flexibility F(k).

The ground is a stack of horizontal, homogeneous, isotropic, linearly visco-elastic
layers (thickness h_j, P- and S-wave speeds, density, loss factor) on a homogeneous
half-space (:class:`LayeredHalfSpace`). In the horizontal-wavenumber domain the P-SV
motion of each layer is described by the exact 4x4 dynamic stiffness matrix of Kausel &
Roesset [1]_ (forces on its top and bottom faces against the displacements there), the
half-space by its 2x2 stiffness matrix; assembled like finite elements they give the
global stiffness K(k, omega) of the stack, and the vertical surface flexibility
F(k) = [K^{-1}]_{zz} (surface displacement per unit surface traction, Hankel transformed)
follows. The same matrices serve plane strain and axisymmetric loads [1]_ [2]_; the
wavenumber integrals of F (the contact receptance, the point-load Green's function) are in
:mod:`vsoil.ground.layered_receptance` and :mod:`vsoil.ground.layered_green`, all of them
importable from :mod:`vsoil.ground.layered` as before.

Conventions: time factor e^{+i omega t}; u_z positive along the load (downwards), so the
static flexibility is positive; material damping by the correspondence principle, complex
moduli G* = G (1 + i eta_S sgn omega) and M* = M (1 + i eta_P sgn omega) (M = lambda + 2G;
hysteretic, eta = 1/Q); vertical wavenumbers nu = sqrt(k^2 - k_{P,S}^2) with Re nu >= 0
(decaying or radiating downwards).

Numerics: the layer matrices are not inverted explicitly; the global system is condensed
from the half-space upwards (the stiffness of everything below an interface, seen from the
layer above, reflects the layer's up-going waves), with the up-going waves of a layer
referred to its bottom face so that only e^{-nu h} appears (no overflow, no loss of accuracy
for thick layers).

References
----------
.. [1] E. Kausel, J. M. Roesset, "Stiffness matrices for layered soils",
   Bull. Seismol. Soc. Am. 71(6) (1981) 1743-1761.
.. [2] E. Kausel, *Fundamental Solutions in Elastodynamics*, Cambridge University
   Press, 2006 (stiffness matrix method, modal solutions).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vsoil._docstrings import expand_module, library
from vsoil.checks import nonnegative, positive, positive_scalar

#: Docstring entries shared by the stiffness and flexibility functions.
_DOCS = library(r"""
.. medium
{half_space}
eta : float, optional
    Shear loss factor eta_S (complex modulus G (1 + i eta_S)) [-].
eta_p : float, optional
    Loss factor eta_P of the P-wave modulus M = lambda + 2G (M (1 + i eta_P));
    default ``eta`` [-].
.. wavenumber_frequency
wavenumber : array_like
    Horizontal wavenumber k, real >= 0 or complex [1/m].
frequency : float
    Frequency f > 0 [Hz].
.. params_surface
Parameters
----------
{wavenumber_frequency}
profile : LayeredHalfSpace
    The ground.
""")


__all__ = [
    "LayeredHalfSpace",
    "layer_stiffness",
    "halfspace_stiffness",
    "surface_stiffness",
    "surface_flexibility",
]


# ---------------------------------------------------------------------------
# profile
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class LayeredHalfSpace:
    """Horizontally layered visco-elastic ground: layers over a half-space (the last entry).

    Parameters
    ----------
    thickness : tuple of float
        Thickness of each layer above the half-space, one entry fewer than the
        speeds (empty for a homogeneous half-space) [m].
    c_p : tuple of float
        P-wave speed of each layer and of the half-space (last) [m/s].
    c_s : tuple of float
        S-wave speed of each layer and of the half-space, c_s < c_p [m/s].
    rho : tuple of float
        Density of each layer and of the half-space [kg/m^3].
    eta : tuple of float, optional
        Shear loss factor eta_S of each layer and of the half-space, >= 0 (default
        0, elastic); complex shear modulus G (1 + i eta_S) [-].
    eta_p : tuple of float, optional
        Loss factor eta_P of the P-wave modulus M = rho c_p^2 of each layer and of
        the half-space, >= 0; complex M (1 + i eta_P). Default ``eta`` (one loss
        factor for P and S, as :mod:`vsoil.ground.halfspace` has); stored resolved [-].
    """

    thickness: tuple
    c_p: tuple
    c_s: tuple
    rho: tuple
    eta: tuple = None
    eta_p: tuple = None

    def __post_init__(self):
        c_p = positive("c_p", np.atleast_1d(self.c_p)).ravel()
        n = c_p.size
        c_s = positive("c_s", np.atleast_1d(self.c_s)).ravel()
        rho = positive("rho", np.atleast_1d(self.rho)).ravel()
        eta = np.zeros(n) if self.eta is None else nonnegative("eta", np.atleast_1d(self.eta)).ravel()
        if self.eta is not None and eta.size == 1 and n > 1:
            eta = np.full(n, float(eta[0]))
        eta_p = eta if self.eta_p is None else nonnegative("eta_p", np.atleast_1d(self.eta_p)).ravel()
        if eta_p.size == 1 and n > 1:
            eta_p = np.full(n, float(eta_p[0]))
        h = np.atleast_1d(np.asarray(self.thickness, dtype=float)).ravel()
        if np.size(self.thickness) == 0:
            h = np.zeros(0)
        h = positive("thickness", h) if h.size else h
        for name, arr in (("c_s", c_s), ("rho", rho), ("eta", eta), ("eta_p", eta_p)):
            if arr.size != n:
                raise ValueError(f"{name} has {arr.size} entries, c_p has {n}")
        if h.size != n - 1:
            raise ValueError(f"thickness must have one entry fewer than c_p ({n - 1}), got {h.size}")
        if np.any(c_s >= c_p):
            raise ValueError(f"c_s must be < c_p in every layer, got c_s={c_s.tolist()}, c_p={c_p.tolist()}")
        for name, arr in (("thickness", h), ("c_p", c_p), ("c_s", c_s), ("rho", rho), ("eta", eta),
                          ("eta_p", eta_p)):
            object.__setattr__(self, name, tuple(float(v) for v in arr))

    @classmethod
    def homogeneous(cls, *, c_p, c_s, rho, eta=0.0, eta_p=None):
        """Build a homogeneous half-space (no layer).

        Parameters
        ----------
        {medium}

        Returns
        -------
        LayeredHalfSpace
            The profile with one entry (the half-space) [-].
        """
        return cls(thickness=(), c_p=(c_p,), c_s=(c_s,), rho=(rho,), eta=(eta,),
                   eta_p=None if eta_p is None else (eta_p,))

    @classmethod
    def from_quality_factors(cls, *, thickness, c_p, c_s, rho, q_p, q_s):
        """Build a profile from quality factors per layer: eta_P = 1/Q_P, eta_S = 1/Q_S.

        Parameters
        ----------
        thickness : tuple of float
            Layer thicknesses (one entry fewer than the speeds) [m].
        c_p : tuple of float
            P-wave speeds, the half-space last [m/s].
        c_s : tuple of float
            S-wave speeds [m/s].
        rho : tuple of float
            Densities [kg/m^3].
        q_p : tuple of float
            P-wave quality factors Q_P > 0 [-].
        q_s : tuple of float
            S-wave quality factors Q_S > 0 [-].

        Returns
        -------
        LayeredHalfSpace
            The profile with complex moduli G (1 + i/Q_S), M (1 + i/Q_P) [-].
        """
        q_p = positive("q_p", np.atleast_1d(q_p)).ravel()
        q_s = positive("q_s", np.atleast_1d(q_s)).ravel()
        return cls(thickness=thickness, c_p=c_p, c_s=c_s, rho=rho, eta=tuple(1.0 / q_s),
                   eta_p=tuple(1.0 / q_p))

    @property
    def n_layers(self):
        """Number of layers above the half-space.

        Returns
        -------
        int
            ``len(thickness)`` [-].
        """
        return len(self.thickness)

    def shear_modulus(self):
        """Compute the complex shear modulus of each layer, G* = rho c_s^2 (1 + i eta).

        Returns
        -------
        numpy.ndarray
            G* per layer and half-space, complex [Pa].
        """
        return np.asarray(self.rho) * np.asarray(self.c_s) ** 2 * (1.0 + 1j * np.asarray(self.eta))


def _complex_speeds(profile):
    """c_P* = c_P sqrt(1 + i eta_P), c_S* = c_S sqrt(1 + i eta_S) per entry [m/s]."""
    damp_s = np.sqrt(1.0 + 1j * np.asarray(profile.eta))
    damp_p = np.sqrt(1.0 + 1j * np.asarray(profile.eta_p))
    return np.asarray(profile.c_p) * damp_p, np.asarray(profile.c_s) * damp_s


def _radiating_sqrt(w):
    """sqrt with Re >= 0; a -0 imaginary part is mapped to +0 (sqrt(-x) = +i sqrt(x))."""
    return np.sqrt(np.asarray(w, dtype=complex) + 0.0j)


# ---------------------------------------------------------------------------
# 2x2 algebra on stacked arrays: a matrix is a tuple (a, b, c, d) = [[a, b], [c, d]]
# ---------------------------------------------------------------------------


def _mul(m, n):
    a, b, c, d = m
    e, f, g, h = n
    return (a * e + b * g, a * f + b * h, c * e + d * g, c * f + d * h)


def _inv(m):
    a, b, c, d = m
    r = 1.0 / (a * d - b * c)
    return (d * r, -b * r, -c * r, a * r)


def _add(m, n):
    return tuple(x + y for x, y in zip(m, n))


def _neg(m):
    return tuple(-x for x in m)


def _waves(k, omega, c_p, c_s, mu):
    """Displacement and traction columns of the down-going P and S waves at their reference plane.

    Fields ~ e^{i(omega t - k x)}, z down, u = grad phi + curl(psi e_y); down-going
    phi, psi ~ e^{-nu z}. Returns X (u_x, u_z rows; P, S columns), Q (sigma_xz,
    sigma_zz rows), nu_P, nu_S. The up-going waves are X_u = R X R, Q_u = -R Q R with
    R = diag(1, -1).
    """
    k_p = omega / c_p
    k_s = omega / c_s
    nu_p = _radiating_sqrt(k * k - k_p * k_p)
    nu_s = _radiating_sqrt(k * k - k_s * k_s)
    ik = 1j * k
    gam = mu * (2.0 * k * k - k_s * k_s)
    X = (-ik, nu_s, -nu_p, -ik)
    Q = (2.0 * ik * mu * nu_p, -gam, gam, 2.0 * ik * mu * nu_s)
    return X, Q, nu_p, nu_s


def _flip(m):
    """R m R with R = diag(1, -1)."""
    a, b, c, d = m
    return (a, -b, -c, d)


def _layer_parts(k, omega, h, c_p, c_s, mu):
    X, Q, nu_p, nu_s = _waves(k, omega, c_p, c_s, mu)
    e_p = np.exp(-nu_p * h)
    e_s = np.exp(-nu_s * h)
    Xu = _flip(X)
    Qu = _neg(_flip(Q))
    return X, Q, Xu, Qu, e_p, e_s


def _scale_cols(m, e_p, e_s):
    a, b, c, d = m
    return (a * e_p, b * e_s, c * e_p, d * e_s)


def _scale_rows(m, e_p, e_s):
    a, b, c, d = m
    return (a * e_p, b * e_p, c * e_s, d * e_s)


def _condense_layer(k_below, k, omega, h, c_p, c_s, mu):
    """Stiffness at the top of a layer whose bottom face rests on a medium of stiffness k_below.

    External force on the lower medium = -sigma(h) = K_b u(h) gives the up-going
    amplitudes c_u = Rf E c_d, Rf = -(Q_u + K_b X_u)^{-1} (Q + K_b X); then
    K_top = -(Q + Q_u E Rf E)(X + X_u E Rf E)^{-1}. Identical to eliminating the
    bottom degrees of freedom of the assembled Kausel-Roesset matrices.
    """
    X, Q, Xu, Qu, e_p, e_s = _layer_parts(k, omega, h, c_p, c_s, mu)
    rf = _neg(_mul(_inv(_add(Qu, _mul(k_below, Xu))), _add(Q, _mul(k_below, X))))
    erfe = _scale_cols(_scale_rows(rf, e_p, e_s), e_p, e_s)
    disp = _add(X, _mul(Xu, erfe))
    force = _add(Q, _mul(Qu, erfe))
    return _neg(_mul(force, _inv(disp)))


def _hs_stiffness(k, omega, c_p, c_s, mu):
    X, Q, _, _ = _waves(k, omega, c_p, c_s, mu)
    return _neg(_mul(Q, _inv(X)))


def _surface_k(k, omega, profile):
    c_p, c_s = _complex_speeds(profile)
    mu = profile.shear_modulus()
    kk = _hs_stiffness(k, omega, c_p[-1], c_s[-1], mu[-1])
    for j in range(profile.n_layers - 1, -1, -1):
        kk = _condense_layer(kk, k, omega, profile.thickness[j], c_p[j], c_s[j], mu[j])
    return kk


def _flex(k, omega, profile):
    """Vertical surface flexibility F(k, omega) on broadcast arrays (:func:`_flex_grid`) [m^3/N]."""
    return _flex_grid(k, omega, profile)


_FLEX_BLOCK = 2048  # wavenumbers per block of the flexibility (arrays that stay in cache)


def _flex_block(k, omega, kp2, ks2, mu, h):
    """F(k) on flat arrays k, omega (one block): the condensation of :func:`_condense_layer`, written out.

    The same algebra as :func:`_surface_k` and :func:`_flex` (tested against them), with
    the products of the wave matrices X = [[-ik, nu_S], [-nu_P, -ik]],
    Q = [[q_1, -g], [g, q_3]] (q_1 = 2 i k G nu_P, q_3 = 2 i k G nu_S,
    g = G (2k^2 - k_S^2)), X_u = R X R, Q_u = -R Q R shared, the inverses as
    adjugates over determinants, and F read off the top layer's face matrices without
    forming its stiffness: F = (D_21 S_12 - D_22 S_11) / det S (D the face
    displacements, S the face forces of the top layer's waves).
    """
    ik = 1j * k
    k2 = k * k
    om2 = omega * omega
    n = len(h)

    def waves(j):
        ks2_j = om2 * ks2[j]
        nu_p = np.sqrt(k2 - om2 * kp2[j] + 0.0j)
        nu_s = np.sqrt(k2 - ks2_j + 0.0j)
        g = mu[j] * (2.0 * k2 - ks2_j)
        t = 2.0 * mu[j] * ik
        return nu_p, nu_s, g, t * nu_p, t * nu_s

    nu_p, nu_s, g, q1, q3 = waves(n)
    # half-space: K = -Q adj(X) / det X
    r = -1.0 / (nu_p * nu_s - k2)
    a = (-q1 * ik - g * nu_p) * r
    b = (ik * g - q1 * nu_s) * r
    c = (q3 * nu_p - ik * g) * r
    d = (-g * nu_s - ik * q3) * r
    if n == 0:
        return a / (a * d - b * c)
    for j in range(n - 1, -1, -1):
        nu_p, nu_s, g, q1, q3 = waves(j)
        e_p = np.exp(-h[j] * nu_p)
        e_s = np.exp(-h[j] * nu_s)
        t1, t2, t3, t4 = ik * a, nu_p * b, nu_s * a, ik * b
        t5, t6, t7, t8 = ik * c, nu_p * d, nu_s * c, ik * d
        B11, B12, B21, B22 = q1 - t1 - t2, t3 - t4 - g, g - t5 - t6, q3 + t7 - t8
        A11, A12, A21, A22 = t2 - q1 - t1, -g - t3 - t4, g - t5 + t6, -q3 - t7 - t8
        r = -1.0 / (A11 * A22 - A12 * A21)
        e_ps = e_p * e_s * r
        e_pp = e_p * e_p * r
        e_ss = e_s * e_s * r
        M11 = (A22 * B11 - A12 * B21) * e_pp
        M12 = (A22 * B12 - A12 * B22) * e_ps
        M21 = (A11 * B21 - A21 * B11) * e_ps
        M22 = (A11 * B22 - A21 * B12) * e_ss
        # face displacements D = X + X_u M and forces S = Q + Q_u M of the layer's top
        D11 = -ik * (1.0 + M11) - nu_s * M21
        D12 = nu_s * (1.0 - M22) - ik * M12
        D21 = -nu_p * (1.0 - M11) - ik * M21
        D22 = nu_p * M12 - ik * (1.0 + M22)
        S11 = q1 * (1.0 - M11) - g * M21
        S12 = -g * (1.0 + M22) - q1 * M12
        S21 = g * (1.0 + M11) - q3 * M21
        S22 = q3 * (1.0 - M22) + g * M12
        if j == 0:
            return (D21 * S12 - D22 * S11) / (S11 * S22 - S12 * S21)
        # K = -S adj(D) / det D
        r = -1.0 / (D11 * D22 - D12 * D21)
        a = (S11 * D22 - S12 * D21) * r
        b = (S12 * D11 - S11 * D12) * r
        c = (S21 * D22 - S22 * D21) * r
        d = (S22 * D11 - S21 * D12) * r


def _flex_grid(k, omega, profile):
    """F on the grid omega (rows) x k (columns), or on broadcast arrays, in cache-sized blocks [m^3/N]."""
    c_p, c_s = _complex_speeds(profile)
    mu = profile.shear_modulus()
    kp2, ks2 = 1.0 / c_p**2, 1.0 / c_s**2
    h = profile.thickness
    k, omega = np.broadcast_arrays(np.asarray(k, dtype=complex), np.asarray(omega))
    shape = k.shape
    kf, wf = k.ravel(), omega.ravel()
    out = np.empty(kf.size, dtype=complex)
    for i in range(0, kf.size, _FLEX_BLOCK):
        s = slice(i, i + _FLEX_BLOCK)
        out[s] = _flex_block(kf[s], wf[s], kp2, ks2, mu, h)
    return out.reshape(shape)


def _as_matrix(m):
    a, b, c, d = m
    return np.stack([np.stack([a, b], axis=-1), np.stack([c, d], axis=-1)], axis=-2)


def _check_profile(profile):
    if not isinstance(profile, LayeredHalfSpace):
        raise ValueError(f"profile must be a LayeredHalfSpace, got {type(profile).__name__}")
    return profile


def _wavenumber_omega(wavenumber, frequency):
    """Checked wavenumber k (complex array, Re k >= 0) and angular frequency 2 pi f of one f > 0."""
    k = np.asarray(wavenumber)
    if np.iscomplexobj(k):
        if not np.all(np.isfinite(k)) or np.any(k.real < 0):
            raise ValueError("wavenumber must be finite with Re k >= 0")
        k = k.astype(complex)
    else:
        k = nonnegative("wavenumber", k).astype(complex)
    return k, 2.0 * np.pi * positive_scalar("frequency", frequency)


# ---------------------------------------------------------------------------
# public stiffness matrices
# ---------------------------------------------------------------------------


def layer_stiffness(wavenumber, frequency, *, thickness, c_p, c_s, rho, eta=0.0, eta_p=None):
    """Compute the 4x4 dynamic stiffness matrix of one layer (Kausel & Roesset 1981).

    Rows and columns (u_x, u_z) at the top face, then at the bottom face; fields
    ~ e^{i(omega t - k x)}, z downwards; the entries are the external forces per unit
    area on the faces for unit displacements. Built from the layer's up- and
    down-going P and SV waves, K = S D^{-1} (D: face displacements, S: face forces of
    the four waves, the up-going ones referred to the bottom face).

    Parameters
    ----------
    {wavenumber_frequency}
    thickness : float
        Layer thickness h [m].
    {medium}

    Returns
    -------
    numpy.ndarray
        Stiffness matrices, shape ``k.shape + (4, 4)``, complex [Pa/m].
    """
    k, omega = _wavenumber_omega(wavenumber, frequency)
    h = positive_scalar("thickness", thickness)
    prof = LayeredHalfSpace(thickness=(h,), c_p=(c_p, c_p), c_s=(c_s, c_s), rho=(rho, rho), eta=(eta, eta),
                            eta_p=None if eta_p is None else (eta_p, eta_p))
    cp, cs = _complex_speeds(prof)
    mu = prof.shear_modulus()[0]
    X, Q, Xu, Qu, e_p, e_s = _layer_parts(k, omega, h, cp[0], cs[0], mu)
    # D = [[X, Xu E], [X E, Xu]], S = [[-Q, -Qu E], [Q E, Qu]] (columns: down P, S; up P, S)
    D = np.block([[_as_matrix(X), _as_matrix(_scale_cols(Xu, e_p, e_s))],
                  [_as_matrix(_scale_cols(X, e_p, e_s)), _as_matrix(Xu)]])
    S = np.block([[-_as_matrix(Q), -_as_matrix(_scale_cols(Qu, e_p, e_s))],
                  [_as_matrix(_scale_cols(Q, e_p, e_s)), _as_matrix(Qu)]])
    return np.swapaxes(np.linalg.solve(np.swapaxes(D, -1, -2), np.swapaxes(S, -1, -2)), -1, -2)


def halfspace_stiffness(wavenumber, frequency, *, c_p, c_s, rho, eta=0.0, eta_p=None):
    """Compute the 2x2 dynamic stiffness matrix of a half-space (Kausel & Roesset 1981).

    Rows and columns (u_x, u_z) of its surface; external force per unit area for unit
    displacement, fields ~ e^{i(omega t - k x)}, down-going (radiating) waves only.

    Parameters
    ----------
    {wavenumber_frequency}
    {medium}

    Returns
    -------
    numpy.ndarray
        Stiffness matrices, shape ``k.shape + (2, 2)``, complex [Pa/m].
    """
    k, omega = _wavenumber_omega(wavenumber, frequency)
    prof = LayeredHalfSpace.homogeneous(c_p=c_p, c_s=c_s, rho=rho, eta=eta, eta_p=eta_p)
    cp, cs = _complex_speeds(prof)
    return _as_matrix(_hs_stiffness(k, omega, cp[0], cs[0], prof.shear_modulus()[0]))


def surface_stiffness(wavenumber, frequency, profile):
    """Compute the 2x2 stiffness of the layered half-space condensed onto its free surface.

    {params_surface}

    Returns
    -------
    numpy.ndarray
        Surface stiffness, shape ``k.shape + (2, 2)``, rows (u_x, u_z), complex [Pa/m].
    """
    k, omega = _wavenumber_omega(wavenumber, frequency)
    return _as_matrix(_surface_k(k, omega, _check_profile(profile)))


def surface_flexibility(wavenumber, frequency, profile):
    """Compute the vertical surface flexibility F(k) = [K^{-1}]_zz of the layered half-space.

    For one medium it is the closed form -k_S^2 nu_P / (G F_R(k)),
    F_R = (2k^2 - k_S^2)^2 - 4 k^2 nu_P nu_S (Lamb 1904), static limit
    (1 - nu)/(G k).

    {params_surface}

    Returns
    -------
    numpy.ndarray
        Vertical surface displacement per unit vertical surface traction in the
        wavenumber domain, complex, shape of ``wavenumber`` [m^3/N].
    """
    k, omega = _wavenumber_omega(wavenumber, frequency)
    return _flex(k, omega, _check_profile(profile))


def _frequencies(frequency):
    """Checked frequencies f > 0 [Hz]."""
    f = positive("frequency", frequency)
    return f


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
