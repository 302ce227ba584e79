# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/surface_force.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 0
# Derivation source hash: ebe593737fa55c93
"""Physical constants and parameter layouts (memo sections 3.2.2-3.2.3, eq. 36)."""
import math

import numba

SOLAR_FLUX_1AU = 1353.3
SPEED_OF_LIGHT = 299792458.0
RADIATION_PRESSURE_1AU = 4.5141229003165914e-06
PROTON_MASS = 1.67262192595e-27
WIND_DENSITY_MEMO = 10000000.0
WIND_SPEED_MEMO = 400000.0
WIND_PRESSURE_MEMO = 2.67619508152e-09
WIND_ABERRATION_MEMO = 0.07431290177497996
ORBITAL_SPEED = 29780.0
ASTRONOMICAL_UNIT = 149597870700.0
SIDEREAL_YEAR = 31558149.7635456
GEOM = ('a', 'b', 'h', 'alpha', 'A_C', 'A_T', 'D_C', 'D_T')
INERTIA = ('I_xy', 'I_z')
PARAMS = ('I_xy', 'I_z', 'p_X', 'p_Y', 'p_Z', 'P', 'k1', 'k0')
STATE = ('phi', 'theta', 'psi', 'dphi', 'dtheta', 'dpsi')


