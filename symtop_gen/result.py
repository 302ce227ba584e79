"""The one result type of every run."""
from dataclasses import dataclass, field
from typing import Optional

import numpy as np


@dataclass
class SimulationResult:
    """t (s), y (6, len(t)), final state, status and reason, counters, conserved-quantity drift."""
    t: np.ndarray
    y: np.ndarray
    t_final: float
    y_final: np.ndarray
    status: int
    message: str
    stop_reason: Optional[str]
    n_steps: int
    n_rhs: int
    method: str
    drift: dict = field(default_factory=dict)
    crossings: list = field(default_factory=list)   # [(t, "partly_lit"|"fully_lit")], issue 4.2

    @property
    def success(self):
        return self.status >= 0
