"""B-mode image formation: fixed tissue scatterers, depth-dependent PSF, envelope, attenuation, log compression.

The complex (IQ) echo at a pixel is the sum over the resolution cell of the tissue's scatterers:
``a = sqrt(echo) · n(X) + specular`` where ``n`` is a fixed complex Gaussian lattice in tissue
coordinates (per volunteer, sampled trilinearly at each pixel's undeformed tissue point, so the speckle
moves with the tissue and decorrelates over ~0.5 mm of elevational motion) and ``specular`` the coherent
reflection of interfaces. The field is attenuated (two-way, net of TGC), weighted by the column's
coupling and convolved with a Gaussian PSF: constant axial width, lateral width narrowest at the focus
``w(s) = w_f·sqrt(1 + ((s - F)/z_R)²)`` (applied in depth bands). Electronic noise grows with depth as
the TGC gain does. The envelope ``|a|`` of fully developed speckle is Rayleigh distributed; it is log
compressed into the display dynamic range.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from dopus_sim.anatomy import SCATTER_SHAPE, SCATTER_SPACING_MM, Volunteer
from dopus_sim.config import RenderConfig
from dopus_sim.tissue import ALPHA_TGC

DISPLAY_TOP_DB = 41.0       # display maximum above the mean speckle intensity of echogenicity 1
PSF_BANDS = 12
_SKEW = np.array([[1.0, 0.0, 0.0], [0.37, 1.0, 0.0], [0.23, 0.0, 1.0]], dtype=np.float32)


def scatterers(vol: Volunteer, pts: np.ndarray) -> np.ndarray:
    """Complex scatterer amplitude (..., 2) float32 at tissue points (..., 3) mm (fixed in the tissue).

    The lattice is sampled nearest-neighbour across the plane (cells of 0.2 mm, below the PSF width)
    and linearly along x, the elevational direction of a transverse scan, so that the speckle
    decorrelates smoothly over one 0.5 mm cell of elevational motion.
    """
    nx, ny, nz = SCATTER_SHAPE
    g = (pts @ _SKEW.T) * (1.0 / np.asarray(SCATTER_SPACING_MM, dtype=np.float32))
    gx = g[..., 0]
    fx = np.floor(gx)
    w = (gx - fx)[..., None]
    ix0 = fx.astype(np.int32) & (nx - 1)
    ix1 = (ix0 + 1) & (nx - 1)
    yz = (np.rint(g[..., 1]).astype(np.int32) & (ny - 1)) * nz + (np.rint(g[..., 2]).astype(np.int32) & (nz - 1))
    f = vol.scatter_field
    lo = f[ix0 * (ny * nz) + yz]
    hi = f[ix1 * (ny * nz) + yz]
    lo += (hi - lo) * w
    # linear interpolation between independent samples lowers the variance by w² + (1-w)²: undo it
    lo *= 1.0 / np.sqrt(w * w + (1.0 - w) * (1.0 - w))
    return lo


def _gauss(sigma_px: float) -> np.ndarray:
    half = max(1, int(np.ceil(3.0 * sigma_px)))
    x = np.arange(-half, half + 1, dtype=np.float32)
    k = np.exp(-0.5 * (x / max(sigma_px, 1e-3)) ** 2)
    return (k / np.sqrt(np.sum(k * k))).astype(np.float32)  # unit energy: speckle variance preserved


@dataclass(frozen=True)
class PsfBands:
    """Axial kernel and one lateral kernel per band of rows (lateral width varies with depth)."""

    axial: np.ndarray
    bands: tuple[tuple[int, int, np.ndarray], ...]

    @classmethod
    def build(cls, cfg: RenderConfig, s_mm: np.ndarray, du_mm: float) -> PsfBands:
        ds = float(s_mm[1] - s_mm[0])
        edges = np.linspace(0, len(s_mm), PSF_BANDS + 1).astype(int)
        bands = []
        for r0, r1 in zip(edges[:-1], edges[1:], strict=True):
            s = float(np.mean(s_mm[r0:r1]))
            w = cfg.lateral_psf_mm * np.sqrt(1.0 + ((s - cfg.focus_mm) / cfg.rayleigh_range_mm) ** 2)
            bands.append((int(r0), int(r1), _gauss(w / du_mm)))
        return cls(_gauss(cfg.axial_psf_mm / ds), tuple(bands))

    def apply(self, field: np.ndarray) -> np.ndarray:
        """Convolve a (H, W, 2) float32 IQ field with the PSF."""
        one = np.ones(1, dtype=np.float32)
        out = cv2.sepFilter2D(field, -1, one, self.axial, borderType=cv2.BORDER_REFLECT_101)
        for r0, r1, k in self.bands:
            out[r0:r1] = cv2.sepFilter2D(out[r0:r1], -1, k, one, borderType=cv2.BORDER_REFLECT_101)
        return out


def transmission(alpha: np.ndarray, s_mm: np.ndarray, frequency_mhz: float) -> np.ndarray:
    """Two-way echo amplitude factor from the attenuation above each pixel, net of the TGC (H, W)."""
    ds_cm = float(s_mm[1] - s_mm[0]) * 0.1
    excess = (alpha - np.float32(ALPHA_TGC)) * np.float32(2.0 * frequency_mhz * ds_cm)
    loss_db = np.cumsum(excess, axis=0) - 0.5 * excess   # attenuation down to the pixel centre
    return np.power(np.float32(10.0), loss_db * np.float32(-1.0 / 20.0)).astype(np.float32)


def iq_field(vol: Volunteer, pts: np.ndarray, echo: np.ndarray, specular: np.ndarray,
             gain: np.ndarray) -> np.ndarray:
    """Pre-PSF IQ field (H, W, 2): scatterers weighted by sqrt(echo), plus specular, times ``gain``."""
    field = scatterers(vol, pts)
    field *= np.sqrt(echo)[..., None]
    field[..., 0] += specular
    field *= gain[..., None]
    return field


def noise_sigma(cfg: RenderConfig, vol: Volunteer, s_mm: np.ndarray) -> np.ndarray:
    """Electronic noise standard deviation per row: grows with the TGC gain, noise_db at the deepest row."""
    tgc_db = 2.0 * cfg.frequency_mhz * ALPHA_TGC * (s_mm - s_mm[-1]) * 0.1
    return (np.sqrt(vol.echo_muscle) * 10.0 ** ((cfg.noise_db + tgc_db) / 20.0)).astype(np.float32)


def envelope(field: np.ndarray, psf: PsfBands, noise_rows: np.ndarray | None,
             rng: np.random.Generator | None) -> np.ndarray:
    """|PSF * field + noise| (H, W) float32."""
    out = psf.apply(field)
    if noise_rows is not None and rng is not None:
        out += rng.standard_normal(out.shape, dtype=np.float32) * (noise_rows * np.float32(np.sqrt(0.5)))[
            :, None, None]
    return cv2.magnitude(np.ascontiguousarray(out[..., 0]), np.ascontiguousarray(out[..., 1]))


def log_compress(env: np.ndarray, cfg: RenderConfig) -> np.ndarray:
    """Envelope -> 8-bit display: 20·log10, gain, ``dynamic_range_db`` mapped onto 0..255."""
    power = np.maximum(env * env, np.float32(1e-12))
    db = cv2.log(power) * np.float32(10.0 / np.log(10.0))
    scale = 255.0 / cfg.dynamic_range_db
    offset = (cfg.dynamic_range_db - DISPLAY_TOP_DB + cfg.gain_db) * scale
    grey = db * np.float32(scale) + np.float32(offset)
    return np.clip(grey, 0, 255).astype(np.uint8)
