import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU


@pytest.fixture(scope="session")
def fame():
    w = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, w])
    return st.FAME, y0, np.array([0.0, 0.0, -1.0]), RADIATION_PRESSURE_1AU, w


@pytest.fixture(scope="session")
def verdict_rows():
    from symtop_gen.derive.verify import rows
    return rows()
