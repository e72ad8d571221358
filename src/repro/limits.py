"""The library's bounds on work and memory: one named constant per kind of size.

Every count, size, duration, rate and iteration parameter of a public call is declared against one
of these (:mod:`repro._constraints`), so a value beyond them is refused before any work starts,
with a message that names the parameter; none of the paper's experiments comes near them.  A call
whose arrays would exceed :data:`MEMORY_BUDGET_BYTES` is refused by :func:`check_allocation`
before it allocates.

The bounds a user meets with their own recordings: at most :data:`MAX_CHANNELS` columns in a file,
:data:`MAX_SAMPLES` samples per channel (about 2.8 h of MYO at 200 Hz, 22 min at 1500 Hz), images of
at most :data:`MAX_IMAGE_SIDE` pixels a side.

Examples
--------
>>> from repro import limits
>>> limits.check_allocation((1000, 8), "x")
>>> limits.check_allocation((10**9, 8), "x")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
ValueError: x would need 59.6 GiB (shape (1000000000, 8) of 8-byte values), more than the 2 GiB budget ...
"""

from __future__ import annotations

import math

#: Largest magnitude accepted in an array of inputs (mV, counts, N, m, rad, s, weights): beyond it
#: squares overflow (energy operator, covariances, DTW costs).
MAX_MAGNITUDE = 1e150

#: Highest sampling or loop rate, Hz: far above any EMG amplifier, camera or control loop.
MAX_RATE_HZ = 1e6

#: Lowest rate accepted, Hz (one sample in 11.6 days): below it durations n / fs overflow.
MIN_RATE_HZ = 1e-6

#: Most samples (or integration sub-steps) one call may generate or take per channel: 2e6 float64
#: values are 16 MB per array and about a second of a Python-level loop (an FSM or DMP step).
MAX_SAMPLES = 2_000_000

#: Longest simulated or recorded duration one call may produce, s (one hour: the paper's longest
#: run is 5 min).
MAX_DURATION_S = 3600.0

#: Most channels (columns) of a recording; high-density EMG grids have 64-320.
MAX_CHANNELS = 1024

#: Most trials, demonstrations, repetitions or takes one call may generate (the paper has 30).
MAX_TRIALS = 10_000

#: Most seeds of a sweep (the project's grids use 20).
MAX_SEEDS = 10_000

#: Most iterations of an iterative solver (EM, inverse kinematics, DTW band growth).
MAX_ITERATIONS = 100_000

#: Most physics or control steps one call advances (about 80 min of the 200 Hz loop at 5 sub-steps).
MAX_STEPS = 5_000_000

#: Highest IIR filter order (Butterworth, as second-order sections): beyond it the design is
#: numerically meaningless for 200-1500 Hz EMG.
MAX_FILTER_ORDER = 32

#: Most basis functions of a DMP or components of a mixture.
MAX_BASIS = 10_000
MAX_COMPONENTS = 1024

#: Largest rendered image side, pixels, for every robot and scene view (pybullet's software
#: renderer crashes far beyond it).
MAX_IMAGE_SIDE = 4096

#: Largest allocation one call may make for its main arrays, bytes.
MEMORY_BUDGET_BYTES = 2 * 1024**3


def check_allocation(shape, what: str, *, itemsize: int = 8, copies: int = 1) -> None:
    """Refuse an allocation of ``copies`` arrays of ``shape`` beyond :data:`MEMORY_BUDGET_BYTES`.

    Parameters
    ----------
    shape : int or tuple of int
        Shape of the array the call is about to allocate (estimate it from the arguments first).
    what : str
        The argument(s) that set the shape, named in the message.
    itemsize : int, default 8
        Bytes per element (float64).
    copies : int, default 1
        How many arrays of that shape the call holds at once.

    Raises
    ------
    ValueError
        When the arrays would exceed the budget.
    """
    dims = (shape,) if isinstance(shape, (int, float)) else tuple(shape)
    nbytes = float(itemsize) * float(copies) * math.prod(float(d) for d in dims)
    if not nbytes <= MEMORY_BUDGET_BYTES:
        shown = tuple(int(d) if float(d).is_integer() else d for d in dims)
        raise ValueError(
            f"{what} would need {nbytes / 1024**3:.1f} GiB (shape {shown} of {itemsize}-byte values), "
            f"more than the {MEMORY_BUDGET_BYTES / 1024**3:g} GiB budget (repro.limits.MEMORY_BUDGET_BYTES)"
        )


#: Joint positions given to a robot may exceed its declared position limits by at most this much,
#: rad (a controller's overshoot); velocities and torques by at most :data:`JOINT_LIMIT_FACTOR`
#: times their declared limits; accelerations up to :data:`MAX_JOINT_ACCELERATION_RAD_S2`.
JOINT_POSITION_MARGIN_RAD = 0.2
JOINT_LIMIT_FACTOR = 2.0
MAX_JOINT_ACCELERATION_RAD_S2 = 1000.0

#: Most outer iterations of an inverse-kinematics solve (each stops early at convergence).
MAX_IK_ITERATIONS = 200

#: Widest CSV file read (columns), checked on the header line before anything is parsed.
MAX_CSV_COLUMNS = 250_000
