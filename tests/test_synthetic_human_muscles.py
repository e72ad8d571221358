"""Muscle presets of paper 2's synthetic person (repro.synthetic.human.muscles)."""

import pytest

from repro.synthetic.human import RECOVERY_RATES, muscle_preset


def test_paper_presets():
    assert muscle_preset("latissimus dorsi").mvc == 0.09
    assert muscle_preset("Latissimus-Dorsi").t_end_s == 40.0
    assert (muscle_preset("triceps").mvc, muscle_preset("triceps").t_end_s) == (0.17, 94.6)
    assert RECOVERY_RATES == (0.1, 0.5)
    assert muscle_preset("triceps").capacity == pytest.approx(5.71965, abs=1e-5)


def test_unknown_muscles_list_the_known_ones():
    with pytest.raises(ValueError, match="known muscles: anterior_deltoid, latissimus_dorsi, triceps"):
        muscle_preset("biceps")
