"""Vibration assessment: ISO 2631-1 ride comfort, ISO 2631-2 in buildings and DIN 4150 wayside guideline values.

The package turns vsoil results into the numbers that standards judge, one module per standard:

=================  ==================================================================================
module             holds
=================  ==================================================================================
``iso2631_1``      whole-body vibration of the sprung mass, ISO 2631-1:1997: the W_k weighting (analog
                   filter of Annex A, digital by the bilinear transform), a_w, running r.m.s. / MTVV,
                   crest factor, VDV, a_w from an acceleration PSD, the Annex C comfort scale
``iso2631_2``      vibration in buildings, ISO 2631-2:2003: the W_m weighting (1-80 Hz)
``din4150_3``      building damage from short-term vibration, DIN 4150-3: the Table 1 foundation
                   guideline values v_i [mm/s] against the dominant frequency
``din4150_2``      perception of people in buildings, DIN 4150-2: the KB weighting of the velocity,
                   KB_F(t), KB_Fmax, KB_FTm / KB_FTr, the Table 1 guide values A_u, A_o, A_r
=================  ==================================================================================

Every name of the modules is re-exported here (``vsoil.assessment.wk_weighting``,
``vsoil.assessment.din4150_3_check`` ... as before the package had parts).

The building criteria are for building foundations (DIN 4150-3) and for floors
inside buildings (DIN 4150-2). vsoil predicts *free-field* ground vibration; a
comparison of that with these values is a screening indicator only, see
``docs/assessment.md``.

Units: accelerations [m/s^2], velocities for DIN 4150 [mm/s], frequencies [Hz],
times [s], sampling rates [Hz]. Pure numpy/scipy.
"""

from vsoil.assessment.iso2631_1 import (  # noqa: F401
    CREST_FACTOR_LIMIT, ISO2631_COMFORT_SCALE, ISO2631_TABLE3_WK, MTVV_RATIO_LIMIT, TWO_PI, VDV_RATIO_LIMIT,
    WK_PARAMETERS, RideAssessment, _frequency, _wk_sections_analog, acceleration_psd, comfort_reaction,
    crest_factor, mtvv, ride_assessment, rms, running_rms, vdv, weighted_rms, weighted_rms_from_psd,
    wk_filter, wk_sos, wk_weighting)
from vsoil.assessment.iso2631_2 import WM_PARAMETERS, wm_weighting  # noqa: F401
from vsoil.assessment.din4150_3 import (  # noqa: F401
    _BUILDING_CLASS_ALIASES, DIN4150_3_CORNER_FREQUENCIES, DIN4150_3_FOUNDATION, DIN4150_3_TOP_FLOOR,
    Din4150_3Check, _building_class, din4150_3_check, din4150_3_guideline)
from vsoil.assessment.din4150_2 import (  # noqa: F401
    DIN4150_2_ASSESSMENT_PERIOD, DIN4150_2_TABLE1, KB_CORNER_FREQUENCY, KB_FTM_THRESHOLD, KB_TAKT,
    KB_TIME_CONSTANT, din4150_2_check, din4150_2_guide_values, kb_f, kb_fmax, kb_ftm, kb_ftr, kb_weighting)
