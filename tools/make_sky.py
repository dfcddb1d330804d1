#!/usr/bin/env python3
"""Writes a procedural clear sky as a lat-long (equirectangular) Radiance RGBE image.

The sky is Preetham, Shirley and Smits' analytic model ("A Practical Analytic Model for
Daylight", SIGGRAPH 1999): the Perez et al. distribution
    F(theta, gamma) = (1 + A exp(B / cos theta)) (1 + C exp(D gamma) + E cos^2 gamma)
for the luminance Y and the chromaticities x and y, with coefficients linear in the turbidity
(their appendix A.2), scaled to the model's zenith values (Yz from their eq. for chi, xz and yz
from the cubic fits in theta_s): value = zenith * F(theta, gamma) / F(0, theta_s), where theta is
the view direction's angle from the zenith and gamma its angle from the sun.

The sun is a disc of angular radius 0.2667 degrees whose radiance is the extraterrestrial sun's
(luminance 2.0e9 cd/m^2, white) attenuated along the optical air mass by Rayleigh and aerosol
(Angstrom, beta = 0.04608 T - 0.04586, alpha = 1.3) scattering, as in the model's appendix,
evaluated at 650, 550 and 450 nm for R, G and B; ozone and water vapour are left out. Each pixel
holds the sun's share of its solid angle (found by supersampling), so the disc's power is right
even when it is smaller than a pixel. Below the horizon is a grey Lambertian ground of albedo
`--ground` lit by the sky and sun above it (no shadowing).

Colours go from xyY to XYZ to linear Rec.709/sRGB primaries. The image is scaled so that a white
horizontal Lambertian surface lit by the sky alone (no sun) has radiance 1: the sky's mean
radiance is then about 1 and the sun adds several times that.

Mapping (glint's and OpenImageIO's lat-long convention, +y up): row 0 is the zenith; column s
(0..1 across) looks along phi = 2 pi s with phi measured from -z towards +x, so s = 1/2 is +z.
--sun-azimuth is phi in degrees (the sun appears at s = azimuth / 360).

The bundled sky was made with
    python3 tools/make_sky.py scenes/textures/sky.hdr --width 256 --height 128 \
        --turbidity 3 --sun-elevation 35 --sun-azimuth 200
"""
import argparse
import math

import numpy as np

SUN_RADIUS = math.radians(0.2667)
SUN_LUMINANCE_KCD = 2.0e6  # extraterrestrial, in kcd/m^2 (the model's unit for Y)
XYZ_TO_RGB = np.array([[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]])


def perez(theta, gamma, coeffs):
    a, b, c, d, e = coeffs
    cos_theta = np.maximum(np.cos(theta), 1e-3)
    return (1 + a * np.exp(b / cos_theta)) * (1 + c * np.exp(d * gamma) + e * np.cos(gamma) ** 2)


def perez_coefficients(t):
    luminance = (0.1787 * t - 1.4630, -0.3554 * t + 0.4275, -0.0227 * t + 5.3251, 0.1206 * t - 2.5771,
                 -0.0670 * t + 0.3703)
    x = (-0.0193 * t - 0.2592, -0.0665 * t + 0.0008, -0.0004 * t + 0.2125, -0.0641 * t - 0.8989,
         -0.0033 * t + 0.0452)
    y = (-0.0167 * t - 0.2608, -0.0950 * t + 0.0092, -0.0079 * t + 0.2102, -0.0441 * t - 1.6537,
         -0.0109 * t + 0.0529)
    return luminance, x, y


def zenith_values(t, theta_s):
    chi = (4.0 / 9.0 - t / 120.0) * (math.pi - 2 * theta_s)
    yz = (4.0453 * t - 4.9710) * math.tan(chi) - 0.2155 * t + 2.4192
    ts = np.array([theta_s ** 3, theta_s ** 2, theta_s, 1.0])
    tt = np.array([t * t, t, 1.0])
    mx = np.array([[0.00166, -0.00375, 0.00209, 0.0], [-0.02903, 0.06377, -0.03202, 0.00394],
                   [0.11693, -0.21196, 0.06052, 0.25886]])
    my = np.array([[0.00275, -0.00610, 0.00317, 0.0], [-0.04214, 0.08970, -0.04153, 0.00516],
                   [0.15346, -0.26756, 0.06670, 0.26688]])
    return yz, tt @ mx @ ts, tt @ my @ ts


def direction(s, t):
    """Unit directions of lat-long coordinates (glint's mapping), stacked on the last axis."""
    phi, theta = 2 * np.pi * s, np.pi * t
    return np.stack([np.sin(theta) * np.sin(phi), np.cos(theta), -np.sin(theta) * np.cos(phi)], axis=-1)


def sky_rgb(dirs, sun, turbidity, theta_s):
    """Preetham sky radiance (linear RGB, kcd/m^2 scale) for unit directions above the horizon."""
    theta = np.arccos(np.clip(dirs[..., 1], -1, 1))
    gamma = np.arccos(np.clip(dirs @ sun, -1, 1))
    coeffs = perez_coefficients(turbidity)
    zenith = zenith_values(turbidity, theta_s)
    big_y, x, y = (z * perez(theta, gamma, c) / perez(0.0, theta_s, c) for z, c in zip(zenith, coeffs))
    xyz = np.stack([x * big_y / y, big_y, (1 - x - y) * big_y / y], axis=-1)
    return np.maximum(xyz @ XYZ_TO_RGB.T, 0.0)


def sun_rgb(turbidity, theta_s):
    """The sun's radiance (kcd/m^2 scale) through the air mass of its zenith angle."""
    zenith_deg = math.degrees(theta_s)
    air_mass = 1.0 / (math.cos(theta_s) + 0.15 * (93.885 - zenith_deg) ** -1.253)
    beta = 0.04608 * turbidity - 0.04586
    wavelengths = np.array([0.650, 0.550, 0.450])  # micrometres, for R, G, B
    rayleigh = np.exp(-0.008735 * wavelengths ** -4.08 * air_mass)
    aerosol = np.exp(-beta * wavelengths ** -1.3 * air_mass)
    return SUN_LUMINANCE_KCD * rayleigh * aerosol


def render(width, height, turbidity, elevation_deg, azimuth_deg, ground_albedo, supersample=4, sun_supersample=64):
    theta_s = math.radians(90.0 - elevation_deg)
    sun = direction(np.array(azimuth_deg / 360.0), np.array(theta_s / math.pi))
    # Sky: the mean over a supersample grid in each pixel, weighted by solid angle (sin theta).
    k = supersample
    offsets = (np.arange(k) + 0.5) / k
    s = (np.arange(width)[:, None] + offsets[None, :]).reshape(-1) / width
    t = (np.arange(height)[:, None] + offsets[None, :]).reshape(-1) / height
    tt, ss = np.meshgrid(t, s, indexing="ij")
    dirs = direction(ss, tt)
    above = dirs[..., 1] > 0
    radiance = np.zeros(dirs.shape)
    radiance[above] = sky_rgb(dirs[above], sun, turbidity, theta_s)
    weight = np.sin(np.pi * tt)[..., None]
    # Horizontal irradiance of the sky, from the fine grid (solid angle 2 pi^2 sin theta ds dt).
    cell = 2 * np.pi ** 2 / (width * k * height * k)
    sky_irradiance = np.sum(radiance[..., 1] * np.maximum(dirs[..., 1], 0) * weight[..., 0]) * cell
    sun_radiance = sun_rgb(turbidity, theta_s)
    sun_solid_angle = 2 * np.pi * (1 - math.cos(SUN_RADIUS))
    irradiance = sky_irradiance + sun_radiance * sun_solid_angle * max(math.cos(theta_s), 0.0)
    ground = ground_albedo * irradiance / np.pi
    radiance[~above] = ground[None, :] * np.ones((np.count_nonzero(~above), 1))
    image = (radiance * weight).reshape(height, k, width, k, 3).sum(axis=(1, 3))
    image /= weight.reshape(height, k, width, k, 1).sum(axis=(1, 3))
    # Sun: its share of each nearby pixel's solid angle, from a finer grid.
    sun_s, sun_t = azimuth_deg / 360.0 * width, theta_s / math.pi * height
    reach = 2 + int(math.ceil(SUN_RADIUS / math.pi * height * 2 / max(math.sin(theta_s), 0.05)))
    n = sun_supersample
    for py in range(max(0, int(sun_t) - reach), min(height, int(sun_t) + reach + 1)):
        for px in range(int(sun_s) - reach, int(sun_s) + reach + 1):
            x = px % width
            fs = (x + (np.arange(n) + 0.5) / n) / width
            ft = (py + (np.arange(n) + 0.5) / n) / height
            gt, gs = np.meshgrid(ft, fs, indexing="ij")
            d = direction(gs, gt)
            w = np.sin(np.pi * gt)
            inside = (d @ sun) > math.cos(SUN_RADIUS)
            share = np.sum(w * inside) / np.sum(w)
            image[py, x] += share * sun_radiance
    scale = np.pi / sky_irradiance  # a white floor under the sky alone has radiance 1
    return (image * scale).astype(np.float32)


def write_rgbe(path, image):
    """Radiance RGBE (.hdr) with run-length encoded scanlines (the 'new' format, Ward's rgbe.c)."""
    height, width, _ = image.shape
    top = image.max(axis=2)
    mantissa, exponent = np.frexp(top)
    scale = np.where(top > 1e-32, mantissa * 256.0 / np.where(top > 1e-32, top, 1.0), 0.0)
    rgbe = np.zeros((height, width, 4), dtype=np.uint8)
    rgbe[..., :3] = np.clip(image * scale[..., None], 0, 255).astype(np.uint8)
    rgbe[..., 3] = np.where(top > 1e-32, exponent + 128, 0).astype(np.uint8)
    out = bytearray(b"#?RADIANCE\n# made by glint tools/make_sky.py (Preetham 1999 sky)\n"
                    b"FORMAT=32-bit_rle_rgbe\n\n")
    out += f"-Y {height} +X {width}\n".encode()
    for row in rgbe:
        out += bytes([2, 2, width >> 8, width & 255])
        for c in range(4):
            out += rle(row[:, c].tobytes())
    with open(path, "wb") as f:
        f.write(out)


def rle(data):
    """Runs of 3 or more equal bytes become (128 + count, value); the rest literal (count, bytes)."""
    out, i, n = bytearray(), 0, len(data)
    while i < n:
        run = 1
        while i + run < n and run < 127 and data[i + run] == data[i]:
            run += 1
        if run >= 3:
            out += bytes([128 + run, data[i]])
            i += run
            continue
        start = i
        while i < n and i - start < 128:
            if i + 2 < n and data[i] == data[i + 1] == data[i + 2]:
                break
            i += 1
        out += bytes([i - start]) + data[start:i]
    return bytes(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("output")
    ap.add_argument("--width", type=int, default=256)
    ap.add_argument("--height", type=int, default=128)
    ap.add_argument("--turbidity", type=float, default=3.0, help="atmospheric turbidity, 2 (clear) to 10 (hazy)")
    ap.add_argument("--sun-elevation", type=float, default=35.0, help="degrees above the horizon")
    ap.add_argument("--sun-azimuth", type=float, default=200.0, help="degrees from -z towards +x")
    ap.add_argument("--ground", type=float, default=0.3, help="albedo of the ground below the horizon")
    args = ap.parse_args()
    if not (1 <= args.turbidity <= 10):
        ap.error("--turbidity must be in [1, 10] (the model's fitted range is 2 to 10)")
    if not (0 < args.sun_elevation <= 90):
        ap.error("--sun-elevation must be in (0, 90]")
    if args.width < 8 or args.height < 4 or args.width > 32767:
        ap.error("--width must be in [8, 32767] and --height at least 4")
    image = render(args.width, args.height, args.turbidity, args.sun_elevation, args.sun_azimuth, args.ground)
    write_rgbe(args.output, image)


if __name__ == "__main__":
    main()
