"""Muscle presets of paper 2's synthetic person: MVC and endurance time of each muscle.

The paper's MVC 0.09 mV / T_end 40 s (latissimus dorsi, Sec. III-D), 0.17 mV / 94.6 s (triceps,
Sec. III-E), and the recovery rates R = 0.1 or 0.5 it tried.  The paper gives no numbers for the
anterior deltoid (Sec. III-C); ours are marked as such.
"""

from __future__ import annotations

from dataclasses import dataclass

from repro.synthetic.human._common import _key

__all__ = ["MusclePreset", "MUSCLES", "RECOVERY_RATES", "muscle_preset"]


@dataclass(frozen=True)
class MusclePreset:
    """A muscle's calibration values.

    Attributes
    ----------
    name : canonical name (``"latissimus_dorsi"``).
    mvc : maximum voluntary contraction, linear-envelope mV.
    t_end_s : endurance time at 0.3 MVC, s.
    source : where the numbers come from (paper section, or "ours").

    Examples
    --------
    >>> from repro.synthetic.human import MUSCLES
    >>> p = MUSCLES["triceps"]
    >>> p.name, p.mvc, p.t_end_s, round(p.capacity, 4)
    ('triceps', 0.17, 94.6, 5.7196)
    """

    name: str
    mvc: float
    t_end_s: float
    source: str

    @property
    def capacity(self) -> float:
        """C_F of Eq. (12), s."""
        from repro.fatigue.model import fatigue_capacity  # noqa: PLC0415

        return fatigue_capacity(self.t_end_s)


MUSCLES = {
    "latissimus_dorsi": MusclePreset(
        "latissimus_dorsi", 0.09, 40.0, "paper 2, Sec. III-D (tuned, not calibrated)"
    ),
    "triceps": MusclePreset("triceps", 0.17, 94.6, "paper 2, Sec. III-E (calibrated)"),
    "anterior_deltoid": MusclePreset(
        "anterior_deltoid", 0.25, 60.0, "ours: paper 2, Sec. III-C calibrates it but reports no values"
    ),
}

#: The two recovery rates R the paper tried (Sec. III-C/D/E).
RECOVERY_RATES = (0.1, 0.5)


def muscle_preset(name: str) -> MusclePreset:
    """The preset of a named muscle (spaces, hyphens and case ignored); ValueError lists the known ones.

    Examples
    --------
    >>> from repro.synthetic.human import muscle_preset
    >>> muscle_preset("Latissimus Dorsi").mvc
    0.09
    >>> muscle_preset("biceps")
    Traceback (most recent call last):
        ...
    ValueError: unknown muscle 'biceps'; known muscles: anterior_deltoid, latissimus_dorsi, triceps
    """
    key = _key(name)
    if key not in MUSCLES:
        raise ValueError(f"unknown muscle {name!r}; known muscles: {', '.join(sorted(MUSCLES))}")
    return MUSCLES[key]
