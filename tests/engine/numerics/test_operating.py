"""Operating variables: a single point stays a numpy float64 scalar, a sweep an array, with numpy's semantics
(the limit cases: NaN propagates, division by zero gives inf rather than raising, as a 0-d array would)."""

import numpy as np
import pytest

from rotor_engine.numerics.operating import as_float, broadcast, ones_like, positive_part, sqrt


@pytest.mark.parametrize("value", [3, 3.0, np.float64(3.0), np.int64(3), np.asarray(3.0), True])
def test_a_single_number_becomes_a_float64_scalar(value):
    converted = as_float(value)
    assert type(converted) is np.float64 and converted == float(value)


def test_a_sweep_becomes_a_float_array_and_broadcasts():
    assert as_float([1, 2]).dtype == float and as_float([1, 2]).tolist() == [1.0, 2.0]
    collective, climb = broadcast([0.1, 0.2, 0.3], 2.0)
    assert collective.shape == climb.shape == (3,) and climb.tolist() == [2.0] * 3
    single = broadcast(0.1, 2)
    assert all(type(v) is np.float64 for v in single) and single == (0.1, 2.0)


def test_scalars_keep_numpy_semantics_where_python_floats_would_not():
    with np.errstate(divide="ignore", invalid="ignore"):
        assert as_float(1.0) / as_float(0.0) == np.inf  # a Python float raises ZeroDivisionError
        assert np.isnan(as_float(-1.0) ** 0.5)  # a Python float gives a complex number


def test_ones_like_and_positive_part_match_numpy_in_shape_and_value():
    array = np.array([-2.0, 0.0, 3.0, np.nan])
    np.testing.assert_array_equal(positive_part(array), np.maximum(array, 0.0))
    np.testing.assert_array_equal(ones_like(array), np.ones_like(array))
    assert positive_part(as_float(-2.0)) == 0.0 and positive_part(as_float(3.0)) == 3.0
    assert np.isnan(positive_part(as_float(np.nan)))  # NaN propagates, as np.maximum's does
    assert ones_like(as_float(5.0)) == 1.0 and np.ndim(ones_like(as_float(5.0))) == 0
    assert ones_like(np.zeros((2, 3))).shape == (2, 3)


@pytest.mark.parametrize("value", [-2.0, -0.0, 0.0, 3.0, 1e-300, np.nan, np.inf])
def test_scalar_helpers_give_numpys_value_and_type(value):
    """The scalar paths against the ufuncs they stand in for: same float64 type, same value, same sign of zero."""
    with np.errstate(invalid="ignore"):
        for ours, theirs in ((positive_part(value), np.maximum(np.float64(value), 0.0)),
                             (sqrt(value), np.sqrt(np.float64(value)))):
            assert type(ours) is np.float64
            np.testing.assert_array_equal(ours, theirs)
            assert np.signbit(ours) == np.signbit(theirs)


def test_sqrt_is_correctly_rounded_on_scalars_as_on_arrays():
    values = np.random.default_rng(3).uniform(0.0, 2.0, 20_000)
    assert [sqrt(v) for v in values] == np.sqrt(values).tolist()  # x ** 0.5 differs in ~1e-3 of these
