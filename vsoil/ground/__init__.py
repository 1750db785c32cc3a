"""The ground: soil properties, the half-space and the layered ground, compaction, waves to the wayside.

========================  ==================================================================================
module                    holds
========================  ==================================================================================
``soil``                  derived soil properties and the Proctor loss factor, eqs (1)-(9)
``halfspace``             the disk on the elastic half-space: receptance and radiated power, eqs (10)-(14)
                          (re-exports the three below)
``halfspace_rayleigh``    the Rayleigh function C(zeta) of the half-space and its pole, eq (11)
``halfspace_receptance``  the receptance of the disk on the half-space, eqs (10)-(13), K_soil of eq (14)
``halfspace_power``       the power the disk radiates and its split between P, S and Rayleigh waves
``layered``               the layered half-space: stiffness matrices, receptance, Green's function
                          (re-exports the four below)
``layered_stiffness``     the layered profile, the Kausel-Roesset stiffness matrices, the flexibility F(k)
``layered_paths``         the wavenumber paths and asymptotes of the layered integrals
``layered_receptance``    the contact receptance of a disk on the layered half-space
``layered_green``         the point-load Green's function of the layered half-space, tables and maps
``layered_modes``         the Rayleigh-wave modes of the layered half-space, every mode without gaps
``rational``              rational (vector-fitted) half-space and layered stiffness for the time domain
``rheology``              the soil-test models in one name: eq (36), App. A and B (re-exports the three below)
``keedwell``              the Keedwell rheology of eq (36), its units, force and stress forms
``proctor``               App. A: the modified Proctor blow and the fit of a
``oedometer``             App. B: oedometer curves and their fit
``compaction``            the lumped compaction law of the tyre contact (eq 36 over eqs 40/43)
``lamb``                  Lamb's point load on the half-space, eq (47) with App. C damping, the hybrid
                          Green's function
``farfield``              ground vibration away from the vehicle: wayside maps, band spectra, passage fields
                          (re-exports the Green's functions of ``lamb``, eq 47, and the three below)
``wayside_map``           the wayside maps of a passage (rms, peak, PPV) on a receiver grid, the Doppler check
``band_spectra``          1/3-octave band spectra at receivers, their maxima over a passage, dominant frequency
``passage_field``         the surface velocity field of a time-domain passage, of one contact or a machine's
``coupling``              the ground compliance between contact patches (half-space and layered)
``machine_field``         the wayside field of all contacts of a machine, summed coherently
``passage_path``          the path of a real passage: a polyline with headland turns, the speed profile
                          along it, the wheels' contact points over time
``passage_map``           the 2-D wayside map of a real passage along a ``passage_path``, buildings with
                          DIN 4150-3 and ISO 2631-2 values (re-exports ``passage_path``)
``moving_load``           moving loads on the layered half-space: Doppler, quasi-static part, PPV screening
                          (re-exports the three below)
``moving_green``          the moving-frame Green's function by convolution of the impulse response, the
                          speed check, the static settlement
``moving_kspace``         the moving-frame Green's function by the frequency-wavenumber integral (reference)
``moving_field``          the field of a machine's moving contacts on a receiver grid, PPV and DIN 4150
========================  ==================================================================================

Physics only: numpy and scipy, SI units, no I/O (docs/design.md).
"""
