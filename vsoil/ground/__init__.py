"""The ground: soil properties, the half-space and the layered ground, compaction, waves to the wayside.

=================  ==================================================================================
module             holds
=================  ==================================================================================
``soil``           derived soil properties and the Proctor loss factor, eqs (1)-(9)
``halfspace``      the disk on the elastic half-space: receptance and radiated power, eqs (10)-(14)
``layered``        the layered half-space: stiffness matrices, receptance, Green's function
``layered_modes``  the Rayleigh-wave modes of the layered half-space, every mode without gaps
``rational``       rational (vector-fitted) half-space and layered stiffness for the time domain
``rheology``       the soil-test models in one name: eq (36), App. A and B (re-exports the three below)
``keedwell``       the Keedwell rheology of eq (36), its units, force and stress forms
``proctor``        App. A: the modified Proctor blow and the fit of a
``oedometer``      App. B: oedometer curves and their fit
``compaction``     the lumped compaction law of the tyre contact (eq 36 over eqs 40/43)
``lamb``           Lamb's point load on the half-space, eq (47) with App. C damping, the hybrid
                   Green's function
``farfield``       ground vibration away from the vehicle: wayside maps, band spectra, passage fields
                   (re-exports the Green's functions of ``lamb``, eq 47)
``coupling``       the ground compliance between contact patches (half-space and layered)
``machine_field``  the wayside field of all contacts of a machine, summed coherently
``passage_map``    the 2-D wayside map of a real passage: a polyline path with turns, a finite
                   passage, a speed profile, buildings with DIN 4150-3 and ISO 2631-2 values
``moving_load``    moving loads on the layered half-space: Doppler, quasi-static part, PPV screening
                   (re-exports the three below)
``moving_green``   the moving-frame Green's function by convolution of the impulse response, the
                   speed check, the static settlement
``moving_kspace``  the moving-frame Green's function by the frequency-wavenumber integral (reference)
``moving_field``   the field of a machine's moving contacts on a receiver grid, PPV and DIN 4150
=================  ==================================================================================

Physics only: numpy and scipy, SI units, no I/O (docs/design.md).
"""
