"""repro._checks.check_vector: the check every engine-bound vector goes through."""

from __future__ import annotations

import numpy as np
import pytest

from repro._checks import check_vector


@pytest.mark.parametrize(
    "values",
    [
        [0.1, 0.2, 0.3],
        (0.1, 0.2, 0.3),
        np.array([0.1, 0.2, 0.3]),
        [1, 2, 3],
        np.arange(3),
        [np.float32(1), 2.0, 3],
    ],
)
def test_good_vectors_come_back_as_lists_of_floats(values):
    out = check_vector(values, 3, "v")
    assert isinstance(out, list) and all(isinstance(v, float) for v in out)
    np.testing.assert_array_equal(out, np.asarray(values, dtype=float))


@pytest.mark.parametrize(
    "values, error, match",
    [
        ([0.0, np.nan, 0.0], ValueError, "1 NaN or infinite"),
        (np.array([np.inf, -np.inf, 0.0]), ValueError, "2 NaN or infinite"),
        ([0.0, 1.0], ValueError, "3 components, got 2"),
        (np.zeros((3, 1)), ValueError, "flat vector"),
        ("abc", TypeError, "sequence of 3 numbers"),
        (None, TypeError, "sequence"),
        (5.0, TypeError, "sequence"),
        ([0.0, "x", 1.0], TypeError, "numbers"),
        ([0.0, 1j, 1.0], TypeError, "numbers"),
    ],
)
def test_bad_vectors_raise_naming_the_argument(values, error, match):
    with pytest.raises(error, match=f"tau.*{match}|{match}.*") as info:
        check_vector(values, 3, "tau")
    assert "tau" in str(info.value)


def test_huge_finite_values_whose_sum_overflows_are_kept():
    assert check_vector([1e308, 1e308, 0.0], 3, "v") == [1e308, 1e308, 0.0]
