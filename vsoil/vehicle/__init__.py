"""The vehicle: the paper's quarter car and its reductions, whole machines, tyres, the road input.

======================  ==============================================================================
module                  holds
======================  ==============================================================================
``quarter_car``         the point dynamic stiffness of vehicle models 1-4 and body responses,
                        eqs (15)-(21) and (28)-(30); its names are re-exported here
``machine``             several axles on a rigid body (bounce, pitch, roll): wheels, body inertia,
                        static loads, rigid-ground modes, the stiffness above the tyres; re-exports
                        the names of its two parts below
``machine_roughness``   the roughness under each wheel of a machine: the coherence of two tracks,
                        each patch's contact filter, eq (35)
``machine_solve``       a machine's coupled solve through the ground compliance matrix, eq (24)
                        generalised, and its spectra: sinkage per wheel, eqs (31)-(32), the seat's a_w
``tyre``                the tyre's contact patch from wheel load and inflation pressure
``roughness``           terrain roughness: PSD, contact filter, band amplitudes, realizations,
                        eqs (22)-(23), (34)-(35)
======================  ==============================================================================

Physics only: numpy and scipy, SI units, no I/O (docs/design.md).
"""

from vsoil.vehicle.quarter_car import *  # noqa: F401,F403  (``vsoil.vehicle.Vehicle`` as before the move)
from vsoil.vehicle.quarter_car import __all__  # noqa: F401
