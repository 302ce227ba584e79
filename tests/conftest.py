import math

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

import symtop_gen as st
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU

# Hypothesis: bounded examples (the suite stays within minutes), no example database written
# into the repository, no per-example deadline (the first call of a path compiles)
settings.register_profile("suite", max_examples=25, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.too_slow,
                                                 HealthCheck.filter_too_much,
                                                 HealthCheck.function_scoped_fixture])
settings.load_profile("suite")


@pytest.fixture(scope="session")
def fame():
    w = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, w])
    return st.FAME, y0, np.array([0.0, 0.0, -1.0]), RADIATION_PRESSURE_1AU, w


@pytest.fixture(scope="session")
def verdict_rows():
    from symtop_gen.derive.verify import rows
    return rows()
