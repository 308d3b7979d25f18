import numpy as np
import pytest

import cwpy


@pytest.fixture
def rng():
    return np.random.default_rng(20261214)


@pytest.fixture
def n_leo():
    return cwpy.mean_motion(6378.0 + 220.0)


def pytest_configure(config):
    # The package's own deprecation warnings (messages "cwpy. ...", docs/conventions.md) are errors:
    # the library and the tests use only the current spellings. Tests of the old spellings catch
    # them with pytest.warns / pytest.deprecated_call.
    config.addinivalue_line("filterwarnings", r"error:cwpy\.:DeprecationWarning")
