"""Paper 2's authority arbitration: the finite state machine (Sec. III-C, Eq. 1-2) and the
Cartesian impedance law (Eq. 3-4) that turns the robot's share of authority into a command.

The closed loop that puts them together with a simulated person and the iiwa lives one layer up,
in :mod:`repro.experiments.closed_loop`.
"""

from repro.arbitration.control import *  # noqa: F403
from repro.arbitration.control import __all__ as _control_all
from repro.arbitration.fsm import *  # noqa: F403
from repro.arbitration.fsm import __all__ as _fsm_all

__all__ = [*_fsm_all, *_control_all]
