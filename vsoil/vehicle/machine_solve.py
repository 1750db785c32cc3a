"""The coupled solve of a multi-axle machine on the half-space, and its spectra.

The machine (:class:`vsoil.vehicle.machine.Machine`: a rigid body on N wheels) gives the
dynamic stiffness K_a above the tyres; the roughness under each wheel is
:func:`vsoil.vehicle.machine_roughness.wheel_inputs`. Conventions as in
:mod:`vsoil.vehicle.machine`: time e^{+i omega t}; soil displacement under a contact and
contact force compression positive.

Ground side. The soil displacement under contact i is Y_soil,i = sum_j H_ij F_j
with the ground compliance matrix H (:func:`vsoil.ground.coupling.ground_coupling`): H_ii = 1/K_soil,i
(eq 14 on the Miller-Pursey disk receptance, :mod:`vsoil.ground.halfspace`) and H_ij the
surface displacement at patch j under the load of patch i (Lamb's point load [2]_ at
the centre distance, :func:`vsoil.ground.coupling.lamb_point_load` -- the exact integral of
:func:`vsoil.ground.farfield.point_load_displacement` tabulated near, a branch-line form
far -- times the disk-averaging factors of the Rayleigh wave, and divided by the
same loss-factor term as the diagonal). Reciprocity: H_ij = H_ji.

Contact. The roughness Y_w under wheel w is shared by the soil and the vehicle
(eq 24 generalised): Y_w = Y_soil,w + Y_veh,w, so

.. math:: \\left[H + \\operatorname{diag}(1/k^*) + K_a^{-1}\\right] F = \\mathbf{Y},

an N x N complex system per frequency. For one wheel this is eq (24):
F = Y / (1/K_soil + 1/K_veh).

From the contact forces follow the soil and vehicle displacements, the body's motion and the
driver's seat, the compaction per cycle and the sinkage per passage (eqs 31-32 per wheel), and
the ISO 2631-1 [3]_ weighted r.m.s. acceleration at the seat. :mod:`vsoil.vehicle.machine`
re-exports every name.

References
----------
.. [1] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, J. Terramechanics 45
   (2008) 121-136.
.. [2] H. Lamb, "On the propagation of tremors over the surface of an elastic
   solid", Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42.
.. [3] ISO 2631-1:1997, whole-body vibration (W_k weighting; 0.5-80 Hz).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vsoil import assessment
from vsoil.interaction import linear
from vsoil.checks import positive_scalar
from vsoil.ground.coupling import GroundCoupling, ground_coupling
from vsoil.vehicle.machine_roughness import contact_filter_gain, wheel_inputs


@dataclass(frozen=True)
class MachineSolution:
    """Spectra of the multi-contact linear solve (SI units).

    Band amplitudes have shape (n_components, ..., n_f) and are transfer function x Y
    (eq 23) per input component (see :func:`~vsoil.vehicle.machine_roughness.wheel_inputs`);
    PSDs are one-sided per Hz, summed over the components.

    Parameters
    ----------
    frequency : numpy.ndarray
        Frequency grid f [Hz].
    delta_f : numpy.ndarray
        Band width of each grid point :term:`Delta f` [Hz].
    S_YY : numpy.ndarray
        Roughness PSD at the reference radius :term:`S_YY` [m^2/Hz].
    Y : numpy.ndarray
        Roughness band amplitude at the centre of gravity :term:`Y` [m].
    inputs : numpy.ndarray
        Roughness at each wheel per unit Y, (n_c, N, n_f), complex [-].
    ground : vsoil.ground.coupling.GroundCoupling
        The ground compliance matrix used.
    F : numpy.ndarray
        Contact forces, (n_c, N, n_f), complex [N].
    Y_soil : numpy.ndarray
        Soil displacement under each contact, (n_c, N, n_f), complex [m].
    Y_veh : numpy.ndarray
        Tyre-base displacements, (n_c, N, n_f), complex [m].
    Y_unsprung : numpy.ndarray
        Unsprung-mass displacements, (n_c, N, n_f), complex [m].
    body : numpy.ndarray
        Body displacements (bounce, pitch, roll), (n_c, n_body, n_f), complex [m, rad, rad].
    body_rigid : numpy.ndarray
        The same on rigid ground (Y_veh = roughness), complex [m, rad, rad].
    Y_driver : numpy.ndarray
        Body displacement at the driver's seat, (n_c, n_f), complex [m].
    Y_c : numpy.ndarray
        Compaction per cycle under each contact, eq (31b), complex [m].
    z : numpy.ndarray
        Sinkage per passage of each wheel, eq (32), complex [m].
    S_FF : numpy.ndarray
        Contact-force PSDs, (N, n_f) [N^2/Hz].
    S_soil : numpy.ndarray
        Soil-displacement PSDs, (N, n_f) [m^2/Hz].
    S_body : numpy.ndarray
        Body PSDs, (n_body, n_f) [m^2/Hz, rad^2/Hz].
    S_driver_acceleration : numpy.ndarray
        Vertical acceleration PSD at the driver's seat [(m/s^2)^2/Hz].
    a_w_driver : float
        ISO 2631-1 W_k-weighted r.m.s. acceleration at the seat over ``ride_band`` [m/s^2].
    a_w_driver_rigid : float
        The same on rigid ground [m/s^2].
    S_zz : numpy.ndarray
        Sinkage PSD of each wheel, (N, n_f) [m^2/Hz].
    z_rms : numpy.ndarray
        RMS sinkage per passage of each wheel over ``sinkage_band`` (integral over df) [m].
    compaction_ratio : float
        Y_c/Y_soil, eq (31b) [-].
    body_dofs : tuple
        Names of the body degrees of freedom.
    sinkage_band : tuple
        ``(f_lo, f_hi)`` of the z_rms integral [Hz].
    ride_band : tuple
        ``(f_lo, f_hi)`` of the a_w integral [Hz].
    """

    frequency: np.ndarray
    delta_f: np.ndarray
    S_YY: np.ndarray
    Y: np.ndarray
    inputs: np.ndarray
    ground: GroundCoupling
    F: np.ndarray
    Y_soil: np.ndarray
    Y_veh: np.ndarray
    Y_unsprung: np.ndarray
    body: np.ndarray
    body_rigid: np.ndarray
    Y_driver: np.ndarray
    Y_c: np.ndarray
    z: np.ndarray
    S_FF: np.ndarray
    S_soil: np.ndarray
    S_body: np.ndarray
    S_driver_acceleration: np.ndarray
    a_w_driver: float
    a_w_driver_rigid: float
    S_zz: np.ndarray
    z_rms: np.ndarray
    compaction_ratio: float
    body_dofs: tuple
    sinkage_band: tuple
    ride_band: tuple

    def psd(self, amplitude):
        """Compute the one-sided PSD per Hz of a band amplitude, summed over the input components.

        Parameters
        ----------
        amplitude : array_like
            Band amplitude with the component axis first, e.g. ``F`` [X].

        Returns
        -------
        numpy.ndarray
            PSD sum_c |amplitude_c|^2 / (2 delta_f) [X^2/Hz].
        """
        return np.sum(np.abs(amplitude) ** 2, axis=0) / (2.0 * self.delta_f)


def _respond(machine, omega, H, Yw):
    """F, U, Y_veh, body for roughness Yw (n_c, N, n_f) and ground compliance H (n_f, N, N)."""
    n = machine.n_wheels
    idx = np.arange(n)
    Au = np.linalg.inv(machine.above_tyre_stiffness(omega))  # U = Au F
    C = Au.copy()
    C[:, idx, idx] += machine.tyre_compliance()[None, :]
    if H is not None:
        C = C + H
    rhs = np.moveaxis(Yw, 0, -1).transpose(1, 0, 2)  # (n_f, N, n_c)
    F = np.linalg.solve(C, rhs)
    U = Au @ F
    Yv = U + machine.tyre_compliance()[None, :, None] * F
    Q = F + (omega**2)[:, None, None] * machine._vec("unsprung_mass")[None, :, None] * U
    T = machine.kinematic_matrix()
    b = -np.einsum("wk,fwc->fkc", T, Q) / (omega**2)[:, None, None] / machine.body_inertia()[None, :, None]
    back = lambda a: np.transpose(a, (2, 1, 0))  # (n_f, X, n_c) -> (n_c, X, n_f)
    return back(F), back(U), back(Yv), back(b)


def solve(frequency, *, machine, soil, speed, roughness_params, sinkage_band, ground=None,
          reference_radius=None, coherence=None, ride_band=(0.5, 80.0), receptance_method="fast",
          loss_factor_form="paper", cross="rayleigh_disk", attenuation_loss_factor=None,
          green="fast"):
    """Solve the linear multi-contact machine-soil problem over a frequency grid.

    The roughness PSD is that of :func:`vsoil.interaction.linear.input_spectrum` at
    ``reference_radius``; a wheel of another contact radius gets the amplitude
    factor sqrt(S_YY(r_w)/S_YY(r_ref)) of its own contact filter (eq 35). The ground
    compliance (the costly part, Lamb's integral at each wheel spacing) can be built
    once with :func:`vsoil.ground.coupling.ground_coupling` and passed as ``ground``.

    Parameters
    ----------
    frequency : array_like
        Strictly increasing positive 1-D grid f [Hz].
    machine : Machine
        The machine.
    soil : vsoil.ground.soil.SoilProperties
        Derived soil properties.
    speed : float
        Speed :term:`V` [m/s].
    roughness_params : mapping
        ``c_sp`` [m^2/(cycle/m)], ``n`` [-], ``contact_filter``, ``n_filtered`` [-]
        (eqs 34-35).
    sinkage_band : tuple of float
        ``(f_lo, f_hi)`` of the z_rms integral [Hz].
    ground : vsoil.ground.coupling.GroundCoupling, optional
        Precomputed ground compliance on the same grid and contacts.
    reference_radius : float, optional
        Radius of the roughness reference spectrum; default that of the first wheel [m].
    coherence : array_like or callable, optional
        Coherency of the two tracks (:func:`~vsoil.vehicle.machine_roughness.wheel_inputs`), e.g.
        ``lambda f: isotropic_coherence(f / V, B, n)`` [-].
    ride_band : tuple of float, optional
        Band of the ISO 2631-1 a_w integral [Hz].
    receptance_method : str, optional
        Passed to :func:`vsoil.ground.halfspace.receptance`.
    loss_factor_form : {"paper", "passive"}
        Form of eq (14).
    cross : {"rayleigh_disk", "centre", "none"}, optional
        Off-diagonal ground terms, see :func:`vsoil.ground.coupling.ground_coupling`.
    attenuation_loss_factor : float, optional
        Material attenuation of the waves between the patches [-].
    green : {"fast", "exact"}, optional
        Point-load Green's function of the cross terms, see :func:`vsoil.ground.coupling.ground_coupling`.

    Returns
    -------
    MachineSolution
        All spectra of the solve.
    """
    radii = machine.radii()
    r_ref = float(radii[0]) if reference_radius is None else positive_scalar("reference_radius", reference_radius)
    inp = linear.input_spectrum(frequency, speed=speed, radius=r_ref, roughness_params=roughness_params)
    f, omega, delta_f, S_YY, Y = inp.frequency, inp.omega, inp.delta_f, inp.S_YY, inp.Y
    if ground is None:
        ground = ground_coupling(f, soil=soil, positions=machine.positions(), radii=radii,
                                 receptance_method=receptance_method,
                                 loss_factor_form=loss_factor_form, cross=cross,
                                 attenuation_loss_factor=attenuation_loss_factor, green=green)
    elif ground.compliance.shape != (f.size, machine.n_wheels, machine.n_wheels) or not (
            np.array_equal(ground.frequency, f) and np.allclose(ground.positions, machine.positions())
            and np.allclose(ground.radii, radii)):
        raise ValueError("ground was built for another frequency grid or other contacts")
    E = wheel_inputs(f, positions=machine.positions(), speed=speed, coherence=coherence)
    scale = contact_filter_gain(f, radii=radii, reference_radius=r_ref, speed=speed,
                                roughness_params=roughness_params)
    inputs = E * scale[None]
    Yw = inputs * Y[None, None, :]
    F, U, Yv, b = _respond(machine, omega, ground.compliance, Yw)
    _, _, _, b_rigid = _respond(machine, omega, None, Yw)
    Y_soil = np.einsum("fij,cjf->cif", ground.compliance, F)
    Td = machine.kinematic_matrix([machine.driver_x], [machine.driver_y])[0]
    Y_driver = np.einsum("k,ckf->cf", Td, b)
    Y_driver_rigid = np.einsum("k,ckf->cf", Td, b_rigid)
    ratio = float(linear.compaction_ratio(soil.eps_c, soil.eps_e))
    cycles = np.stack([linear.passage_cycles(f, radius=float(rw), speed=speed) for rw in radii])
    Y_c = ratio * Y_soil
    z = Y_c * cycles[None]

    def psd(a):
        return np.sum(np.abs(a) ** 2, axis=0) / (2.0 * delta_f)

    S_zz = psd(z)
    z_rms = np.sqrt([linear.band_mean_square(f, s, sinkage_band) for s in S_zz])
    lo, hi = (float(v) for v in ride_band)
    band = (f >= lo) & (f <= hi)
    if np.count_nonzero(band) < 2:
        raise ValueError(f"ride_band {ride_band} holds fewer than 2 grid frequencies")
    S_acc = omega**4 * psd(Y_driver)
    S_acc_rigid = omega**4 * psd(Y_driver_rigid)
    return MachineSolution(
        frequency=f, delta_f=delta_f, S_YY=S_YY, Y=Y, inputs=inputs, ground=ground, F=F,
        Y_soil=Y_soil, Y_veh=Yv, Y_unsprung=U, body=b, body_rigid=b_rigid, Y_driver=Y_driver,
        Y_c=Y_c, z=z, S_FF=psd(F), S_soil=psd(Y_soil), S_body=psd(b),
        S_driver_acceleration=S_acc,
        a_w_driver=assessment.weighted_rms_from_psd(f[band], S_acc[band]),
        a_w_driver_rigid=assessment.weighted_rms_from_psd(f[band], S_acc_rigid[band]),
        S_zz=S_zz, z_rms=np.asarray(z_rms, float), compaction_ratio=ratio,
        body_dofs=machine.body_dofs, sinkage_band=tuple(float(v) for v in sinkage_band),
        ride_band=(lo, hi),
    )
