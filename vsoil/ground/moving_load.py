"""Moving loads on a layered half-space: the wayside field of a machine driving at constant speed.

Every contact patch s of the machine moves along the x axis, x_s(t) = x_0 + V (t - t_0) + d_s,
y = y_s, and presses on the surface with its force history F_s(t) = F_s0 + F_s,dyn(t) (compression
positive). The ground is linear, so the vertical surface displacement (positive downwards, the
convention of :mod:`vsoil.ground.layered` and :mod:`vsoil.ground.farfield`) is the superposition
of the moving loads,

.. math::
   u(x, y, t) = \\sum_s \\int_{-\\infty}^{t} h\\big(r_s(x, y, t'), t - t'\\big)\\,F_s(t')\\,dt',
   \\qquad r_s = \\sqrt{(x - x_s(t'))^2 + (y - y_s)^2},

with h(r, tau) the impulse response of the layered half-space to a vertical surface point force
(the inverse Fourier transform of the Green's function G(r, omega) of
:func:`vsoil.ground.layered.point_load_table`, time factor e^{+i omega t}). This is the
convolution of the layered transfer functions with the moving axle loads of Lombaert &
Degrande's road-traffic model [1]_ [2]_; it is exact (no Doppler or retardation approximation).
Over a record of length T the force is written as its harmonics,
F_s(t) = sum_q Re[c_{s,q} e^{i omega_q (t - t_0)}], omega_q = 2 pi q / T (q = 0: the static
load, the mean of the record), and for a harmonic load moving at V the field is steady in the
frame moving with it, X = x - x_s(t), Y = y - y_s:

.. math::
   u = \\sum_s \\sum_q \\mathrm{Re}\\big[c_{s,q}\\,e^{i\\omega_q (t - t_0)}\\,
   \\bar u(X, Y; \\omega_q)\\big],\\qquad
   \\bar u(X, Y; \\omega_0) = \\int_0^\\infty e^{-i\\omega_0\\tau}\\,
   h\\Big(\\sqrt{(X + V\\tau)^2 + Y^2},\\ \\tau\\Big)\\,d\\tau .

The moving-frame field :math:`\\bar u` is the layered Green's function in the
frequency-wavenumber domain evaluated at the Doppler-shifted frequencies omega = omega_0 + k_x V
([1]_ eq. for the moving load), the independent check:

.. math::
   \\bar u(X, Y; \\omega_0) = \\frac{1}{4\\pi^2}\\iint
   F\\big(\\sqrt{k_x^2 + k_y^2},\\ \\omega_0 + k_x V\\big)\\,e^{-i(k_x X + k_y Y)}\\,dk_x\\,dk_y,

F(k, omega) the surface flexibility of :func:`vsoil.ground.layered.surface_flexibility` [3]_
(F(k, -omega) = conj F(k, omega)). q = 0 is the quasi-static part (the moving static load), the
rest the dynamic part. The building screening uses DIN 4150-3 and DIN 4150-2 [4]_.

One name for the moving loads, in three modules by topic (every name imports from here as before):

=============================================  =============================================================
:mod:`vsoil.ground.moving_green`               the moving-frame Green's function by convolution of the
                                               impulse response (the fast path), the speed check, the
                                               static settlement
:mod:`vsoil.ground.moving_kspace`              the same by the frequency-wavenumber integral (reference)
:mod:`vsoil.ground.moving_field`               the field of a machine's contacts on a receiver grid, its
                                               PPV and DIN 4150 screening
=============================================  =============================================================

Accuracy and speed are measured in ``tests/test_moving_load.py``,
``benchmarks/bench_moving_load.py`` and ``docs/moving_load.md``.

References
----------
.. [1] G. Lombaert, G. Degrande, D. Clouteau, "Numerical modelling of free field
   traffic-induced vibrations", Soil Dyn. Earthq. Eng. 19 (2000) 473-488 (moving load on a
   layered half-space in the frequency-wavenumber domain).
.. [2] G. Lombaert, G. Degrande, "The experimental validation of a numerical model for the
   prediction of the vibrations in the free field produced by road traffic", J. Sound Vib. 262
   (2003) 309-331 (superposition of moving axle loads, quasi-static and dynamic parts).
.. [3] E. Kausel, J. M. Roesset, "Stiffness matrices for layered soils", Bull. Seismol. Soc.
   Am. 71(6) (1981) 1743-1761 (the layered flexibility F(k, omega)).
.. [4] DIN 4150-3:2016-12, Erschuetterungen im Bauwesen - Teil 3 (Table 1);
   DIN 4150-2:1999-06, Teil 2 (KB weighting); see :mod:`vsoil.assessment`.
"""

from vsoil.ground.moving_field import MovingLoadField, Screening, moving_load_field, screening  # noqa: F401
from vsoil.ground.moving_green import (  # noqa: F401
    check_speed,
    moving_frame_green,
    record_needed,
    slowest_rayleigh_speed,
    static_green,
)
from vsoil.ground.moving_kspace import moving_frame_green_wavenumber  # noqa: F401

__all__ = [
    "record_needed",
    "MovingLoadField",
    "Screening",
    "check_speed",
    "moving_frame_green",
    "moving_frame_green_wavenumber",
    "moving_load_field",
    "screening",
    "slowest_rayleigh_speed",
    "static_green",
]
