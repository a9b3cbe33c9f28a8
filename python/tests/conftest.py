"""Shared fixtures: small synthetic images (the tests check invariants, never bytes)."""
import numpy as np
import pytest


@pytest.fixture(scope="session")
def photo():
    """A 160 x 120 uint8 grey image: a left-to-right ramp with a dark disc."""
    y, x = np.mgrid[0:120, 0:160]
    grey = 255.0 * (0.15 + 0.8 * x / 159.0)
    grey[(x - 60) ** 2 + (y - 60) ** 2 < 35**2] = 30.0
    return grey.astype(np.uint8)
