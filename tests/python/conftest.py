import numpy as np
import pytest

import cwpy


@pytest.fixture
def rng():
    return np.random.default_rng(20261214)


@pytest.fixture
def n_leo():
    return cwpy.mean_motion(6378.0 + 220.0)
