"""How far one gaussian-mip level is from the exact Gaussian on a lone texel.

The f64 model behind `MIP_TEXELS_PER_SIGMA` (src/effect/bloom_passes.rs):
a unit texel at every sub-texel phase of the smaller grid is halved by
tents (1, 3, 3, 1 / 8, the picture mirrored past its edge), blurred there by
the exact Gaussian with the halvings' and the upsample's variance taken off
sigma, and upsampled bilinearly to full size, as tent_down.wgsl,
blur_gaussian_linear.wgsl and combine.wgsl do — or by the cubic B-spline,
as combine_cubic.wgsl does for a narrow level at half size (its variance, a
third of a texel squared, taken off sigma instead: the figures behind
`CUBIC_BELOW_TEXELS`). The tables are the worst relative RMS over the
phases against SciPy's Gaussian of the texel, by the level's factor and the
texels sigma spans there.

    python3 tools/lone_texel_model.py        (needs NumPy and SciPy; seconds)
"""

import numpy as np
from scipy.ndimage import gaussian_filter


def mirrored(index, length):
    index = np.where(index < 0, -index - 1, index)
    return np.where(index >= length, 2 * length - 1 - index, index)


def tent_halving(line):
    """Halves axis 0: output j weighs input texels 2j-1 ... 2j+2 by 1, 3, 3, 1 / 8."""
    half = line.shape[0] // 2
    out = np.zeros((half,) + line.shape[1:])
    for offset, weight in zip((-1, 0, 1, 2), (1 / 8, 3 / 8, 3 / 8, 1 / 8)):
        out += weight * line[mirrored(2 * np.arange(half) + offset, line.shape[0])]
    return out


def bilinear_up(line, length):
    """Samples axis 0 at the centres of `length` texels, as a linear sampler does."""
    at = (np.arange(length) + 0.5) * line.shape[0] / length - 0.5
    first = np.floor(at).astype(int)
    t = (at - first).reshape((-1,) + (1,) * (line.ndim - 1))
    below, above = mirrored(first, line.shape[0]), mirrored(first + 1, line.shape[0])
    return (1 - t) * line[below] + t * line[above]


def bspline_weight(x):
    x = np.abs(x)
    return np.where(x < 1, (4 - 6 * x**2 + 3 * x**3) / 6, np.where(x < 2, (2 - x) ** 3 / 6, 0.0))


def bspline_up(line, length):
    """Samples axis 0 at the centres of `length` texels by the cubic B-spline, mirrored."""
    at = (np.arange(length) + 0.5) * line.shape[0] / length - 0.5
    first = np.floor(at).astype(int)
    out = np.zeros((length,) + line.shape[1:])
    for offset in (-1, 0, 1, 2):
        weight = bspline_weight(at - (first + offset)).reshape((-1,) + (1,) * (line.ndim - 1))
        out += weight * line[mirrored(first + offset, line.shape[0])]
    return out


def level_error(sigma, factor, side=256, cubic=False):
    upsample = factor**2 / 3 if cubic else (2 * factor**2 + 1) / 12
    variance = sigma**2 - (factor**2 - 1) / 4 - upsample
    sigma_there = np.sqrt(variance) / factor
    worst = 0.0
    step = max(1, factor // 4)
    for dy in range(0, factor, step):
        for dx in range(dy, factor, step):
            image = np.zeros((side, side))
            image[side // 2 + dy, side // 2 + dx] = 1.0
            exact = gaussian_filter(image, sigma, mode="reflect", truncate=6.0)
            small = image
            for _ in range(factor.bit_length() - 1):
                small = tent_halving(tent_halving(small).T).T
            small = gaussian_filter(small, sigma_there, mode="reflect", truncate=6.0)
            up = bspline_up if cubic else bilinear_up
            level = up(up(small, side).T, side).T
            worst = max(worst, np.sqrt(((level - exact) ** 2).sum() / (exact**2).sum()))
    return worst


if __name__ == "__main__":
    spans = (2.0, 2.5, 3.0, 4.0)
    for cubic in (False, True):
        print("upsampled by the cubic B-spline" if cubic else "upsampled bilinearly")
        print("factor  " + "  ".join(f"{span:g} texels" for span in spans))
        for factor in (2, 4, 8):
            side = 256 if factor < 8 else 512
            row = [level_error(span * factor, factor, side, cubic) for span in spans]
            print(f"{factor:>6}  " + "  ".join(f"{100 * error:8.2f} %" for error in row))
