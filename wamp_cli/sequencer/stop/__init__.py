"""When the tabu search stops: small criteria, combined (after PyVRP's `pyvrp/stop/`).

Each criterion is called once per iteration with the search's `Progress` and says whether to
stop. `FirstOf` stops at the first that does. The sequencer combines an interrupt (`Interrupted`)
with either work budgets (`MaxIterations`, `NoImprovement`), which make a run repeatable, or
the paper's clock (`Deadline`, `StallTime`: "stopped when no new incumbent arrives for a
quarter of a second").
"""

from .criteria import FirstOf, Progress, StoppingCriterion
from .deadline import Deadline
from .interrupted import Interrupted
from .max_iterations import MaxIterations
from .no_improvement import PARTIAL_FACTOR, NoImprovement
from .stall_time import StallTime

__all__ = [
    "Deadline",
    "FirstOf",
    "Interrupted",
    "MaxIterations",
    "NoImprovement",
    "PARTIAL_FACTOR",
    "Progress",
    "StallTime",
    "StoppingCriterion",
]
