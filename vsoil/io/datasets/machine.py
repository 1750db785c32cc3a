"""Datasets of the whole machine: its frequency-domain solve (:mod:`vsoil.vehicle.machine`), wayside field and time-domain passage."""

from __future__ import annotations

import numpy as np
import xarray as xr

from vsoil.io.datasets.attributes import _attrs, _base_attrs
from vsoil.io.datasets.linear import LINEAR_VARIABLES, SOIL_VARIABLES
from vsoil.io.datasets.wayside import _wayside_map_variables


# name -> (units, long_name, equation); dims (component, wheel, frequency), complex
MACHINE_WHEEL_AMPLITUDES = {
    "F": ("N", "tyre-soil contact force band amplitude per input component", "24 (N contacts)"),
    "Y_soil": ("m", "soil displacement under the contact, band amplitude per input component", "26b (N contacts)"),
    "Y_veh": ("m", "tyre-base displacement, band amplitude per input component", "27b (N contacts)"),
    "Y_unsprung": ("m", "unsprung mass displacement, band amplitude per input component", "30 (N contacts)"),
    "z": ("m", "dynamic sinkage per passage of the wheel, band amplitude per input component", "32"),
}
# name -> (units, long_name, equation); dims (wheel, frequency)
MACHINE_WHEEL_PSDS = {
    "S_FF": ("N2 Hz-1", "one-sided PSD of the contact force", "25a (N contacts)"),
    "S_soil": ("m2 Hz-1", "one-sided PSD of the soil displacement under the contact", "26a (N contacts)"),
    "S_zz": ("m2 Hz-1", "one-sided PSD of the dynamic sinkage per passage of the wheel", "after 32"),
    "K_soil": ("N m-1", "soil dynamic stiffness of the contact alone (1/H_ii)", "14"),
}
#: Body degree of freedom -> (units of the displacement, of its PSD, long name).
MACHINE_BODY_DOFS = {
    "bounce": ("m", "m2 Hz-1", "body bounce at the centre of mass, positive up"),
    "pitch": ("rad", "rad2 Hz-1", "body pitch, nose up positive"),
    "roll": ("rad", "rad2 Hz-1", "body roll, left side up positive"),
}


def machine_dataset(solution, machine, case, soil, *, wheel_names, loads, sweep=None, wayside=None, grid=None,
                    bands=None, grid_bands=None):
    """Pack a :class:`vsoil.vehicle.machine.MachineSolution` into an ``xarray.Dataset``.

    Coordinates ``frequency`` [Hz], ``wheel`` (names) and ``component`` (uncorrelated
    roughness inputs, :func:`vsoil.vehicle.machine.wheel_inputs`). Complex band amplitudes per
    component and wheel, PSDs per wheel (summed over the components), the body bounce,
    pitch (and roll) amplitudes and PSDs, the driver's seat acceleration PSD and a_w, the
    per-wheel z_rms, and the machine's wheel data.

    Parameters
    ----------
    solution : vsoil.vehicle.machine.MachineSolution
        Result of :func:`vsoil.vehicle.machine.solve`.
    machine : vsoil.vehicle.machine.Machine
        The machine solved.
    case : mapping
        Validated case, recorded in the attributes.
    soil : vsoil.ground.soil.SoilProperties
        Derived soil properties, stored as scalars.
    wheel_names : sequence of str
        One name per wheel.
    loads : array_like
        Static wheel loads of the contact patches [N].
    sweep : tuple of numpy.ndarray, optional
        ``(pressure, z_rms, a_w, radius)`` of :func:`vsoil.study.machine.inflation_sweep`,
        stored on the coordinate ``inflation_pressure`` [Pa].
    wayside : vsoil.study.machine.MachineWayside, optional
        The machine's wayside field: maps on (``x``, ``y``), band spectra on
        (``receiver``, ``band``), DIN 4150-3 screening per row and per receiver.
    grid : vsoil.study.machine.MachineGrid, optional
        The operator's sweep on (``grid_pressure`` [Pa], ``grid_payload`` [kg],
        ``grid_speed`` [m/s]).
    bands : vsoil.study.machine.MachineBands, optional
        The machine on the profiles of a survey's ensemble: per profile
        (``profile_z_rms``, ``profile_a_w``, ``profile_ppv`` on ``band_distance``) and their
        bands on ``percentile`` (``z_rms_band``, ``a_w_band``, ``ppv_band``).
    grid_bands : vsoil.study.machine.MachineGridBands, optional
        The operator's sweep on the same profiles (needs ``grid``): per profile
        (``profile_grid_z_rms``, ``profile_grid_a_w``, ``profile_grid_ppv``) and their bands
        on (``percentile``, ``grid_pressure``, ``grid_payload``, ``grid_speed``[, ``wheel``])
        (``z_rms_sweep_band``, ``a_w_sweep_band``, ``ppv_sweep_band``). The sweep's rut
        (``grid_rut``) stays nominal only, as the attributes say.

    Returns
    -------
    xarray.Dataset
        Spectra over ``frequency`` with their CF metadata.
    """
    s = solution
    names = [str(n) for n in wheel_names]
    if len(names) != machine.n_wheels:
        raise ValueError(f"wheel_names has {len(names)} names for {machine.n_wheels} wheels")
    n_c = s.F.shape[0]
    coords = {
        "frequency": ("frequency", s.frequency, {"units": "Hz", "long_name": "frequency"}),
        "wheel": ("wheel", np.array(names, dtype=object), {"long_name": "wheel (axle, and track with two tracks)"}),
        "component": ("component", np.arange(n_c, dtype=np.int64), {
            "units": "1", "long_name": "uncorrelated roughness input component (0: first track; 1: part of "
                                      "the second track incoherent with the first)"}),
    }
    cwf, wf = ("component", "wheel", "frequency"), ("wheel", "frequency")
    data = {
        "delta_f": (("frequency",), s.delta_f, _attrs(LINEAR_VARIABLES, "delta_f")),
        "S_YY": (("frequency",), s.S_YY, {"units": "m2 Hz-1", "long_name": "one-sided PSD of the roughness at "
                                          "the reference contact radius (that of the first wheel)", "equation": "22"}),
        "Y": (("frequency",), s.Y, _attrs(LINEAR_VARIABLES, "Y")),
        "inputs": (cwf, s.inputs, {"units": "1", "long_name": "roughness at the wheel per unit roughness at the "
                                   "centre of mass (delay, track coherence, contact filter)"}),
    }
    amplitudes = {"F": s.F, "Y_soil": s.Y_soil, "Y_veh": s.Y_veh, "Y_unsprung": s.Y_unsprung, "z": s.z}
    for name, value in amplitudes.items():
        data[name] = (cwf, value, _attrs(MACHINE_WHEEL_AMPLITUDES, name))
    psds = {"S_FF": s.S_FF, "S_soil": s.S_soil, "S_zz": s.S_zz, "K_soil": s.ground.K_soil}
    for name, value in psds.items():
        data[name] = (wf, value, _attrs(MACHINE_WHEEL_PSDS, name))
    for k, dof in enumerate(s.body_dofs):
        units, psd_units, long_name = MACHINE_BODY_DOFS[dof]
        data[f"body_{dof}"] = (("component", "frequency"), s.body[:, k], {
            "units": units, "long_name": f"{long_name}, band amplitude per input component"})
        data[f"body_{dof}_rigid"] = (("component", "frequency"), s.body_rigid[:, k], {
            "units": units, "long_name": f"{long_name} on rigid ground, band amplitude per input component"})
        data[f"S_{dof}"] = (("frequency",), s.S_body[k], {"units": psd_units, "long_name": f"one-sided PSD of the {long_name}"})
    data["Y_driver"] = (("component", "frequency"), s.Y_driver, {
        "units": "m", "long_name": "body displacement at the driver's seat, band amplitude per input component"})
    data["S_driver_acceleration"] = (("frequency",), s.S_driver_acceleration, {
        "units": "m2 s-4 Hz-1", "long_name": "one-sided PSD of the vertical acceleration at the driver's seat"})
    ride = {"ride_band_Hz": list(s.ride_band), "standard": "ISO 2631-1 W_k"}
    data["a_w"] = ((), s.a_w_driver, {**ride, "units": "m s-2", "long_name": "W_k-weighted rms vertical "
                                      "acceleration at the driver's seat"})
    data["a_w_rigid"] = ((), s.a_w_driver_rigid, {**ride, "units": "m s-2", "long_name": "W_k-weighted rms "
                                                  "vertical acceleration at the driver's seat on rigid ground"})
    lo, hi = s.sinkage_band
    data["z_rms"] = (("wheel",), s.z_rms, {"units": "m", "equation": "33", "sinkage_band_Hz": [lo, hi],
                                           "convention": "per_hz", "long_name": "rms dynamic sinkage per passage "
                                           "of the wheel, one-sided per-Hz PSD integrated over f"})
    pos = machine.positions()
    wheel_vars = {
        "wheel_x": (pos[:, 0], "m", "wheel position from the centre of mass, forward positive"),
        "wheel_y": (pos[:, 1], "m", "wheel position from the centre of mass, left positive"),
        "contact_radius": (machine.radii(), "m", "radius of the equivalent circular contact patch"),
        "static_load": (np.asarray(loads, float), "N", "static wheel load of the contact patch"),
        "unsprung_mass": (machine._vec("unsprung_mass"), "kg", "unsprung mass"),
        "tire_stiffness": (machine._vec("tire_stiffness"), "N m-1", "tyre stiffness"),
        "tire_loss_factor": (machine._vec("tire_loss_factor"), "1", "tyre loss factor"),
        "suspension_stiffness": (machine._vec("suspension_stiffness"), "N m-1", "suspension stiffness"),
        "suspension_damping": (machine._vec("suspension_damping"), "N s m-1", "suspension damping coefficient"),
    }
    for name, (value, units, long_name) in wheel_vars.items():
        data[name] = (("wheel",), value, {"units": units, "long_name": long_name})
    data["body_mass"] = ((), float(machine.body_mass), {"units": "kg", "long_name": "body (sprung) mass"})
    data["pitch_inertia"] = ((), float(machine.pitch_inertia), {"units": "kg m2", "long_name": "body pitch inertia"})
    data["compaction_ratio"] = ((), s.compaction_ratio, {
        "units": "1", "long_name": "compaction per cycle over elastic displacement eps_c/eps_e", "equation": "31"})
    data["eta"] = ((), float(soil.eta), _attrs(SOIL_VARIABLES, "eta"))
    data["c_r"] = ((), float(soil.c_r), _attrs(SOIL_VARIABLES, "c_r"))
    if sweep is not None:
        pressure, z_sweep, a_sweep, r_sweep = (np.asarray(v, float) for v in sweep)
        coords["inflation_pressure"] = ("inflation_pressure", pressure, {
            "units": "Pa", "long_name": "tyre inflation pressure of every wheel in the pressure sweep"})
        pw = ("inflation_pressure", "wheel")
        data["sweep_z_rms"] = (pw, z_sweep, {"units": "m", "equation": "33", "long_name": "rms dynamic "
                                             "sinkage per passage of the wheel, all tyres at the sweep's pressure"})
        data["sweep_a_w"] = (("inflation_pressure",), a_sweep, {**ride, "units": "m s-2", "long_name":
                             "W_k-weighted rms vertical acceleration at the driver's seat, all tyres at the "
                             "sweep's pressure"})
        data["sweep_contact_radius"] = (pw, r_sweep, {"units": "m", "long_name": "contact radius, all tyres "
                                                      "at the sweep's pressure"})
    if grid_bands is not None and grid is None:
        raise ValueError("machine_dataset: grid_bands needs the nominal sweep grid (grid=None given)")
    for part in ((_machine_wayside_variables(wayside) if wayside is not None else None),
                 (_machine_grid_variables(grid, ride) if grid is not None else None),
                 (_machine_band_variables(bands, ride) if bands is not None else None),
                 (_machine_grid_band_variables(grid_bands, ride) if grid_bands is not None else None)):
        if part is not None:
            coords.update({k: v for k, v in part[0].items() if k not in coords})
            data.update(part[1])
    attrs = _base_attrs(case, "machine solve")
    attrs["ground_cross"] = str(s.ground.cross)
    attrs["ground"] = ("layered profile of soil.layers (vsoil.ground.coupling.layered_ground_coupling)"
                       if case["soil"].get("layers") else "half-space of soil.c_p, soil.c_s (vsoil.ground.coupling.ground_coupling)")
    attrs["wayside_ground"] = ("layered point load of soil.layers (vsoil.ground.layered.point_load_table)"
                               if case["soil"].get("layers") else "Lamb's half-space point load of soil.c_p, soil.c_s")
    if bands is not None:
        attrs["bands_source"] = str(bands.source)
    if grid_bands is not None:
        attrs["sweep_bands"] = (f"z_rms_sweep_band, a_w_sweep_band, ppv_sweep_band: the operator's sweep on "
                                f"{len(grid_bands.profiles)} profiles of {grid_bands.source}; the sweep's rut "
                                "(grid_rut, with a passage block) is nominal only: a time-domain passage per point "
                                "per profile is not run")
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _machine_grid_band_variables(b, ride):
    """The operator's sweep on a survey's profiles, its bands (:class:`vsoil.study.machine.MachineGridBands`)."""
    coords = {
        "profile": ("profile", np.arange(len(b.profiles), dtype=np.int64), {
            "units": "1", "long_name": f"profile drawn from the survey's ensemble ({b.source})"}),
        "percentile": ("percentile", np.asarray(b.percentiles, float), {"units": "%", "long_name": "percentile "
                       "over the profiles"}),
    }
    g3 = ("grid_pressure", "grid_payload", "grid_speed")
    g4 = g3 + ("wheel",)
    at = f"at {b.distance:g} m from the path abreast of a +-30 m passage, layered point load of the profile"
    over = "percentile over the profiles"
    data = {
        "profile_grid_z_rms": (("profile",) + g4, b.z_rms, {"units": "m", "equation": "33", "long_name": "rms "
                               "dynamic sinkage per passage of the wheel at the sweep point on the profile"}),
        "profile_grid_a_w": (("profile",) + g3, b.a_w, {**ride, "units": "m s-2", "long_name": "W_k-weighted rms "
                             "vertical acceleration at the driver's seat at the sweep point on the profile"}),
        "profile_grid_ppv": (("profile",) + g3, b.ppv, {"units": "m s-1", "long_name": "peak particle velocity "
                             f"estimate {at}", "distance_m": b.distance}),
        "z_rms_sweep_band": (("percentile",) + g4, b.band(b.z_rms), {"units": "m", "equation": "33", "long_name":
                             f"rms dynamic sinkage per passage of the wheel at the sweep point, {over}"}),
        "a_w_sweep_band": (("percentile",) + g3, b.band(b.a_w), {**ride, "units": "m s-2", "long_name":
                           f"W_k-weighted rms vertical acceleration at the driver's seat at the sweep point, {over}"}),
        "ppv_sweep_band": (("percentile",) + g3, b.band(b.ppv), {"units": "m s-1", "long_name": "peak particle "
                           f"velocity estimate {at}, {over}", "distance_m": b.distance}),
    }
    return coords, data


def _machine_wayside_variables(result):
    """The machine's wayside maps and screening (:class:`vsoil.study.machine.MachineWayside`)."""
    coords, data = _wayside_map_variables(result)
    cls = result.building_class
    data.update({
        "receiver_ppv": (("receiver",), result.receiver_ppv, {"units": "m s-1", "long_name": "peak particle "
                         "velocity estimate at the receiver over the passage, all contacts summed coherently"}),
        "receiver_dominant_frequency": (("receiver",), result.receiver_frequency, {
            "units": "Hz", "long_name": "frequency of the largest velocity PSD at the receiver, machine abreast"}),
        "receiver_din4150_3_ratio": (("receiver",), [c.ratio for c in result.receiver_checks], {
            "units": "1", "long_name": f"receiver PPV / DIN 4150-3 guide value, line {cls}"}),
        "din4150_3_worst_ratio": ((), float(np.max(result.din_ratio)), {
            "units": "1", "long_name": f"worst PPV on the map / DIN 4150-3 guide value, line {cls}"}),
        "wayside_interpolation_error": ((), float(result.map.interpolation_error), {
            "units": "1", "long_name": "largest relative error of the rms between the nodes of the map's grid"}),
    })
    return coords, data


def _profile_variables(bands):
    """The coordinates ``profile``, ``percentile``, ``profile_layer`` and the layers of a band set's profiles."""
    n = len(bands.profiles)
    n_layers = max(len(p.c_s) for p in bands.profiles)

    def pad(rows):
        return np.array([list(r) + [np.nan] * (n_layers - len(r)) for r in rows], float)

    coords = {
        "profile": ("profile", np.arange(n, dtype=np.int64), {"units": "1", "long_name": "profile drawn from the "
                    f"survey's ensemble ({bands.source})"}),
        "percentile": ("percentile", np.asarray(bands.percentiles, float), {"units": "%", "long_name": "percentile "
                       "over the profiles"}),
        "profile_layer": ("profile_layer", np.arange(n_layers, dtype=np.int64), {
            "units": "1", "long_name": "layer of the profile, top first (the last: the half-space)"}),
    }
    data = {
        "profile_c_s": (("profile", "profile_layer"), pad(p.c_s for p in bands.profiles), {
            "units": "m s-1", "long_name": "S-wave speed of the profile's layer"}),
        "profile_c_p": (("profile", "profile_layer"), pad(p.c_p for p in bands.profiles), {
            "units": "m s-1", "long_name": "P-wave speed of the profile's layer"}),
        "profile_thickness": (("profile", "profile_layer"), pad(list(p.thickness) + [np.inf] for p in bands.profiles), {
            "units": "m", "long_name": "thickness of the profile's layer (inf: the half-space)"}),
    }
    return coords, data


def _machine_band_variables(bands, ride):
    """The machine on a survey's profiles and its bands (:class:`vsoil.study.machine.MachineBands`)."""
    coords, data = _profile_variables(bands)
    coords["band_distance"] = ("band_distance", np.asarray(bands.distances, float), {
        "units": "m", "long_name": "receiver distance from the path of the PPV band"})
    at = "over a +-30 m passage, abreast of its centre, layered point load of the profile"
    data.update({
        "profile_z_rms": (("profile", "wheel"), bands.z_rms, {"units": "m", "equation": "33", "long_name":
                          "rms dynamic sinkage per passage of the wheel on the profile"}),
        "profile_a_w": (("profile",), bands.a_w, {**ride, "units": "m s-2", "long_name": "W_k-weighted rms "
                        "vertical acceleration at the driver's seat on the profile"}),
        "profile_ppv": (("profile", "band_distance"), bands.ppv, {"units": "m s-1", "long_name":
                        f"peak particle velocity estimate {at}"}),
        "profile_dominant_frequency": (("profile", "band_distance"), bands.dominant_frequency, {
            "units": "Hz", "long_name": "frequency of the largest velocity PSD on the profile, machine abreast"}),
        "z_rms_band": (("percentile", "wheel"), bands.band(bands.z_rms), {"units": "m", "equation": "33",
                       "long_name": "rms dynamic sinkage per passage of the wheel, percentile over the profiles"}),
        "a_w_band": (("percentile",), bands.band(bands.a_w), {**ride, "units": "m s-2", "long_name":
                     "W_k-weighted rms vertical acceleration at the driver's seat, percentile over the profiles"}),
        "ppv_band": (("percentile", "band_distance"), bands.band(bands.ppv), {"units": "m s-1", "long_name":
                     f"peak particle velocity estimate {at}, percentile over the profiles"}),
    })
    return coords, data


def _machine_grid_variables(grid, ride):
    """The operator's sweep (:class:`vsoil.study.machine.MachineGrid`)."""
    coords = {
        "grid_pressure": ("grid_pressure", grid.pressure, {"units": "Pa", "long_name": "tyre inflation pressure of "
                          "every wheel in the operator's sweep"}),
        "grid_payload": ("grid_payload", grid.payload, {"units": "kg", "long_name": "payload on the body in the "
                         "operator's sweep"}),
        "grid_speed": ("grid_speed", grid.speed, {"units": "m s-1", "long_name": "speed in the operator's sweep"}),
    }
    g3 = ("grid_pressure", "grid_payload", "grid_speed")
    g4 = g3 + ("wheel",)
    at = f"at {grid.distance:g} m from the path abreast of a +-30 m passage"
    data = {
        "grid_z_rms": (g4, grid.z_rms, {"units": "m", "equation": "33", "long_name": "rms dynamic sinkage per "
                       "passage of the wheel (frequency domain), at the sweep point"}),
        "grid_contact_radius": (g4, grid.contact_radius, {"units": "m", "long_name": "contact radius at the sweep point"}),
        "grid_a_w": (g3, grid.a_w, {**ride, "units": "m s-2", "long_name": "W_k-weighted rms vertical acceleration "
                     "at the driver's seat at the sweep point"}),
        "grid_ppv": (g3, grid.ppv, {"units": "m s-1", "long_name": f"peak particle velocity estimate {at}",
                     "distance_m": grid.distance}),
        "grid_dominant_frequency": (g3, grid.dominant_frequency, {"units": "Hz", "long_name": "frequency of the "
                                    f"largest velocity PSD {at}"}),
        "grid_din4150_3_ratio": (g3, grid.din_ratio, {"units": "1", "long_name": f"PPV {at} / DIN 4150-3 guide value"}),
    }
    if grid.rut is not None:
        data["grid_rut"] = (g3, grid.rut, {"units": "m", "long_name": "rut depth after the machine (time-domain "
                            "passage of all wheels)", "comment": "nominal ground only (no band over a survey's "
                                                                  "profiles)"})
    return coords, data


def machine_passage_dataset(result, case, field=None, rut_bands=None):
    """Pack a time-domain machine passage into an ``xarray.Dataset``.

    Coordinates ``time`` [s], ``path_x`` [m], ``wheel`` (names) and ``track`` (0: y >= 0,
    1: y < 0); per wheel and time the contact force, the contact load W + F,
    the sinkage, gap, lift-off flag, roughness, unsprung and soil displacement and the wheel's
    position; the body's ``body_<dof>`` displacements and accelerations (bounce [m], pitch and
    roll [rad]), the driver's-seat acceleration and its
    ISO 2631-1 a_w; the rut of each track after each wheel (``rut_after_wheel`` on (wheel,
    path_x)) and after the machine (``rut`` on (track, path_x)) with their mean and largest
    values; the wheel data; the model options and run statistics as attributes.

    Parameters
    ----------
    result : vsoil.interaction.machine_passage.MachinePassageResult
        Result of :func:`vsoil.interaction.machine_passage.simulate_machine_passage`.
    case : mapping
        Validated machine case, recorded in the attributes; ``result.info["wheel_names"]``
        (set by :func:`vsoil.study.machine_passage.run_machine_passage`) names the wheels.
    field : tuple, optional
        ``(frame_times [s], grid_x [m], grid_y [m], velocity [m/s])`` of
        :func:`vsoil.study.machine_passage.machine_passage_field`: adds ``ground_velocity``
        (frame_time, grid_y, grid_x) and its largest magnitude per receiver ``peak_ground_velocity``.
    rut_bands : vsoil.study.machine_passage.MachineRutBands, optional
        The passage on the profiles drawn from a survey's ensemble: per profile
        (``profile_rut_mean``, ``profile_rut_max`` on (``profile``, ``track``), ``profile_rut``
        on (``profile``, ``track``, ``path_x``), ``profile_a_w``) and their 5 / 50 / 95 % bands
        on ``percentile`` (``rut_mean_band``, ``rut_max_band``, ``rut_band`` along the path,
        ``a_w_band``), with the profiles' layers (``profile_c_s``, ``profile_c_p``,
        ``profile_thickness`` on ``profile_layer``).

    Returns
    -------
    xarray.Dataset
        Time histories per wheel and of the body, the ruts and the ride value.
    """
    import json

    r = result
    nw = r.contact_force.shape[0]
    names = list(r.info.get("wheel_names", [f"wheel_{k}" for k in range(nw)]))
    coords = {
        "time": xr.Variable(("time",), r.time, {"units": "s", "long_name": "time (the front wheel at x = 0 at t = 0)"}),
        "path_x": xr.Variable(("path_x",), r.path_x, {"units": "m", "long_name": "distance along the path"}),
        "wheel": ("wheel", np.array(names, dtype=object), {"long_name": "wheel of the machine"}),
        "track": ("track", np.arange(r.rut.shape[0]), {"units": "1", "long_name": "track (0: y >= 0, 1: y < 0)"}),
    }
    wt = ("wheel", "time")
    W = np.asarray(r.wheel_load, float)
    data = {
        "contact_force": (wt, r.contact_force, {"units": "N", "long_name": "dynamic contact force, compression positive"}),
        "contact_load": (wt, W[:, None] + r.contact_force, {"units": "N", "long_name": "contact load W + F (>= 0 one-sided)"}),
        "sinkage": (wt, r.sinkage, {"units": "m", "positive": "down",
                                    "long_name": "compaction sinkage, patch average of the track's settlement"}),
        "gap": (wt, r.gap, {"units": "m", "long_name": "tyre-ground gap (> 0: lifted off)"}),
        "liftoff": (wt, r.liftoff.astype(float), {"units": "1", "long_name": "1 where the tyre is lifted off"}),
        "roughness": (wt, r.roughness, {"units": "m", "positive": "up", "long_name": "roughness height under the wheel"}),
        "unsprung_displacement": (wt, r.unsprung_displacement, {"units": "m", "positive": "up",
                                                                "long_name": "unsprung-mass displacement"}),
        "soil_displacement": (wt, r.soil_displacement, {"units": "m", "positive": "down",
                                                        "long_name": "soil displacement under the tyre w_hs + s"}),
        "wheel_position": (wt, r.wheel_position, {"units": "m", "long_name": "wheel position along the path"}),
        "driver_acceleration": (("time",), r.driver_acceleration, {"units": "m s-2", "positive": "up",
                                                                   "long_name": "vertical acceleration at the driver's seat"}),
        "a_w": ((), float(r.a_w), {"units": "m s-2", "long_name": "ISO 2631-1 Wk-weighted rms acceleration at the driver's seat"}),
        "rut_after_wheel": (("wheel", "path_x"), r.rut_after_wheel, {
            "units": "m", "positive": "down", "long_name": "settlement of the wheel's track just after the wheel has passed"}),
        "rut": (("track", "path_x"), r.rut, {"units": "m", "positive": "down",
                                             "long_name": "settlement (rut depth) of the track after the whole machine"}),
        "rut_mean": (("track",), r.rut.mean(axis=1), {"units": "m", "long_name": "mean rut depth after the machine"}),
        "rut_max": (("track",), r.rut.max(axis=1), {"units": "m", "long_name": "largest rut depth after the machine"}),
        "rut_after_wheel_mean": (("wheel",), r.rut_after_wheel.mean(axis=1), {
            "units": "m", "long_name": "mean settlement of the wheel's track just after the wheel"}),
        "wheel_track": (("wheel",), np.asarray(r.wheel_track, float), {"units": "1", "long_name": "track of the wheel"}),
        "wheel_x": (("wheel",), np.asarray(r.wheel_xy, float)[:, 0], {"units": "m", "long_name": "wheel position ahead of the centre of gravity"}),
        "wheel_y": (("wheel",), np.asarray(r.wheel_xy, float)[:, 1], {"units": "m", "long_name": "wheel position left of the centre line"}),
        "contact_radius": (("wheel",), np.asarray(r.radius, float), {"units": "m", "long_name": "contact radius"}),
        "wheel_load": (("wheel",), W, {"units": "N", "long_name": "static wheel load"}),
        "liftoff_fraction_time": (("wheel",), np.asarray(r.info.get("liftoff_fraction_time", np.zeros(nw)), float), {
            "units": "1", "long_name": "fraction of the record with the tyre lifted off"}),
    }
    units = {"bounce": ("m", "m s-2", "positive up"), "pitch": ("rad", "rad s-2", "nose up"),
             "roll": ("rad", "rad s-2", "left side up")}
    for k, dof in enumerate(r.body_dofs):
        u, ua, sense = units[dof]
        data[f"body_{dof}"] = (("time",), r.body_displacement[k], {"units": u, "long_name": f"body {dof}, {sense}"})
        data[f"body_{dof}_acceleration"] = (("time",), r.body_acceleration[k],
                                            {"units": ua, "long_name": f"body {dof} acceleration, {sense}"})
    if field is not None:
        ft, gx, gy, v = field
        coords.update(
            frame_time=xr.Variable(("frame_time",), np.asarray(ft, float), {"units": "s", "long_name": "time of the field frame"}),
            grid_x=xr.Variable(("grid_x",), np.asarray(gx, float), {"units": "m", "long_name": "receiver position along the path"}),
            grid_y=xr.Variable(("grid_y",), np.asarray(gy, float), {"units": "m", "long_name": "receiver position left of the centre line"}))
        data["ground_velocity"] = (("frame_time", "grid_y", "grid_x"), np.asarray(v, float), {
            "units": "m s-1", "positive": "down",
            "long_name": "vertical surface particle velocity of all contacts, summed coherently (farfield.moving_sources_field)"})
        data["peak_ground_velocity"] = (("grid_y", "grid_x"), np.abs(np.asarray(v, float)).max(axis=0), {
            "units": "m s-1", "long_name": "largest |vertical particle velocity| over the field frames"})
    if rut_bands is not None:
        part = _rut_band_variables(rut_bands, r)
        coords.update(part[0])
        data.update(part[1])
    attrs = _base_attrs(case, "time-domain machine passage")
    attrs.update(nonlinear=int(bool(r.nonlinear)), speed=float(r.speed), ground_cross_coupling="none",
                 seed=int(case.get("passage", {}).get("seed", -1)),
                 sign_convention="heights, vehicle displacements up; soil displacement, sinkage, rut down; "
                                 "contact force compression positive",
                 info=json.dumps(r.info, sort_keys=True, default=str))
    if rut_bands is not None:
        attrs["rut_bands_source"] = str(rut_bands.source)
        attrs["rut_bands_wall_time_s"] = float(np.sum(rut_bands.wall_time))
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _rut_band_variables(bands, result):
    """The machine passage on a survey's profiles and its bands (:class:`vsoil.study.machine_passage.MachineRutBands`)."""
    if bands.rut.shape[1:] != np.shape(result.rut):
        raise ValueError(f"rut_bands holds ruts of shape {bands.rut.shape[1:]} (track, path_x), the passage "
                         f"{np.shape(result.rut)}: not the same case")
    coords, data = _profile_variables(bands)
    on = "the time-domain machine passage on the profile (contacts fitted to its layered receptance)"
    over = "percentile over the profiles"
    data.update({
        "profile_rut": (("profile", "track", "path_x"), bands.rut, {
            "units": "m", "positive": "down", "long_name": f"rut depth of the track after the machine, {on}"}),
        "profile_rut_mean": (("profile", "track"), bands.rut_mean, {
            "units": "m", "long_name": f"mean rut depth of the track after the machine, {on}"}),
        "profile_rut_max": (("profile", "track"), bands.rut_max, {
            "units": "m", "long_name": f"largest rut depth of the track after the machine, {on}"}),
        "profile_rut_after_wheel_mean": (("profile", "wheel"), bands.rut_after_wheel_mean, {
            "units": "m", "long_name": f"mean settlement of the wheel's track just after the wheel, {on}"}),
        "profile_a_w": (("profile",), bands.a_w, {
            "units": "m s-2", "long_name": f"ISO 2631-1 Wk-weighted rms acceleration at the driver's seat, {on}"}),
        "rut_band": (("percentile", "track", "path_x"), bands.band(bands.rut), {
            "units": "m", "positive": "down", "long_name": f"rut depth of the track after the machine at each "
            f"point of the path, {over}"}),
        "rut_mean_band": (("percentile", "track"), bands.band(bands.rut_mean), {
            "units": "m", "long_name": f"mean rut depth of the track after the machine, {over}"}),
        "rut_max_band": (("percentile", "track"), bands.band(bands.rut_max), {
            "units": "m", "long_name": f"largest rut depth of the track after the machine, {over}"}),
        "a_w_band": (("percentile",), bands.band(bands.a_w), {
            "units": "m s-2", "long_name": f"ISO 2631-1 Wk-weighted rms acceleration at the driver's seat, {over}"}),
    })
    return coords, data
