"""Checks that a PNG written by a plot script is a real picture.

A picture passes when it exists, has the expected size in pixels (when given) and is not blank:
the variance of its grey levels (0..1) is above VARIANCE_MIN.  Pictures can also be required
to be colourful: at least a given fraction of the pixels saturated (the particles or the bars,
not just axes and text); COLOURED_MIN is the usual fraction for discs and bars.
"""

import os

import matplotlib.image as mpimg
import numpy as np

VARIANCE_MIN = 1e-3
COLOURED_MIN = 0.01
SATURATION_MIN = 0.25


def read_rgb(path):
    """The PNG as an (H, W, 3) float array in 0..1."""
    img = mpimg.imread(path)
    if img.dtype != np.float32 and img.dtype != np.float64:
        img = img / 255.0
    return img[..., :3] if img.ndim == 3 else np.repeat(img[..., None], 3, axis=2)


def grey_variance(rgb):
    """Variance of the grey levels of an RGB image."""
    return float(np.var(rgb @ np.array([0.299, 0.587, 0.114])))


def coloured_fraction(rgb):
    """Fraction of pixels whose saturation (max - min channel) is above SATURATION_MIN."""
    return float(np.mean(rgb.max(axis=2) - rgb.min(axis=2) > SATURATION_MIN))


def problems(path, size=None, coloured_min=0.0):
    """What is wrong with the PNG at path (an empty list when nothing is)."""
    if not os.path.isfile(path):
        return ["%s does not exist" % path]
    rgb = read_rgb(path)
    found = []
    height, width = rgb.shape[:2]
    if size is not None and (abs(width - size[0]) > 1 or abs(height - size[1]) > 1):
        found.append("%s is %dx%d pixels, expected %dx%d" % (path, width, height, *size))
    if grey_variance(rgb) <= VARIANCE_MIN:
        found.append("%s is blank (grey variance %.2g)" % (path, grey_variance(rgb)))
    if coloured_fraction(rgb) < coloured_min:
        found.append("%s has almost no colour (%.2g%% coloured pixels)"
                     % (path, 100 * coloured_fraction(rgb)))
    return found
