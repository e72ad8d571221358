"""Paper 1's features on real recordings (repro.plotting.real_recordings): draw_real_recordings draws
one row of two axes per recording and returns the study's tables."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest

from repro.experiments.real_recordings import real_recordings_study
from repro.plotting import figure_grid, sidecar_frame
from repro.plotting.real_recordings import draw_real_recordings


def test_draw_real_recordings_draws_every_recording():
    study = real_recordings_study(quick=True)
    names = list(dict.fromkeys(study.windows.recording))
    fig, axes = figure_grid((len(names), 2))
    data = draw_real_recordings(axes, study)
    panels = {"windows": study.windows, "median_frequency": study.median_frequency, "trends": study.trends}
    assert data.equals(sidecar_frame(panels))
    # the last recording's median frequency, as drawn
    mdf = study.median_frequency[study.median_frequency.recording == names[-1]]
    np.testing.assert_array_equal(axes[-1, 1].get_lines()[0].get_ydata(), mdf.mdf_hz)
    assert [ax.get_title() for ax in axes[:, 0]] == names
    with pytest.raises(TypeError, match="x 2 grid"):
        draw_real_recordings(axes[:, :1], study)
    with pytest.raises(TypeError, match="RealStudy"):
        draw_real_recordings(axes, study.windows)
    plt.close(fig)
