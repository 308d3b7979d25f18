import numpy as np
import pytest

import cwpy


def test_axes():
    np.testing.assert_array_equal(cwpy.convert_frame([1, 0, 0], "rsw", "cw1960"), [0, 1, 0])
    np.testing.assert_array_equal(cwpy.convert_frame([0, 1, 0], "rsw", "cw1960"), [-1, 0, 0])
    np.testing.assert_array_equal(cwpy.convert_frame([1, 0, 0], "rsw", "lvlh"), [0, 0, -1])
    np.testing.assert_array_equal(cwpy.convert_frame([0, 0, 1], "rsw", "lvlh"), [0, -1, 0])


@pytest.mark.parametrize("a", cwpy.FRAMES)
@pytest.mark.parametrize("b", cwpy.FRAMES)
def test_round_trips_exact(rng, a, b):
    x = rng.normal(size=(5, 6))
    m = rng.normal(size=(2, 6, 6))
    np.testing.assert_array_equal(cwpy.convert_frame(cwpy.convert_frame(x, a, b), b, a), x)
    np.testing.assert_array_equal(cwpy.convert_frame(cwpy.convert_frame(m, a, b), b, a), m)


def test_stm_is_frame_covariant(n_leo, rng):
    x0 = np.r_[rng.normal(size=3), 1e-3 * rng.normal(size=3)]
    phi_d = cwpy.convert_frame(cwpy.stm(800.0, n=n_leo), "rsw", "cw1960")
    np.testing.assert_allclose(phi_d @ cwpy.convert_frame(x0, "rsw", "cw1960"),
                               cwpy.convert_frame(cwpy.propagate(x0, 800.0, n_leo), "rsw", "cw1960"),
                               rtol=1e-14, atol=1e-17)


def test_unknown_frame():
    with pytest.raises(ValueError, match=r"^to: unknown frame 'eci'"):
        cwpy.convert_frame([1, 2, 3], "rsw", "eci")
