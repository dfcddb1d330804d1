"""What the cross-checks against other renderers measure: linear RMSE, and the sRGB encoding FLIP is
taken on."""
import numpy as np


def srgb(linear):
    """Linear values in [0, 1] (clipped) through the sRGB curve."""
    c = np.clip(linear, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)


def rmse(a, b):
    return float(np.sqrt(np.mean((a - b) ** 2)))
