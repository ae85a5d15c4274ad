"""Area-weighted wear rates per bin of bend angle, leg position and circumferential angle.

A triangle belongs wholly to the bin that holds its centroid. The rate of a bin is the
area-weighted mean penetration rate of its triangles,
    rate = sum_i W_i / (sum_i A_i * T)      (m/s; W removed volume, A area, T window length)
and the mass-loss rate is rho_wall * rate (kg/(m2 s)). A bin without triangles has rate NaN.
Batch means: with K >= 2 sub-windows, the standard error of a bin's rate is the sample standard
deviation of the K sub-window rates divided by sqrt(K) (sub-windows of equal length assumed).
"""

import math
from dataclasses import dataclass

import numpy as np

from erodem_gas.bend import BEND, INLET, OUTLET

from .errors import PostError

DEFAULT_BIN_DEG = 3.0        # the paper's 3-degree sectors (Fig. 11)
DEFAULT_BAND_DEG = 30.0      # extrados band: |phi| <= 15 deg around the outer wall line
DEFAULT_PHI_BIN_DEG = 10.0   # circumferential resolution of the unrolled wall map
DEFAULT_LEG_BINS = 20        # leg bins when neither --leg-bin nor the pipe diameter is known


def bin_edges(lo, hi, width, what="bin width"):
    """Edges lo, lo + width, ..., hi; the last bin is shorter when width does not divide hi - lo."""
    if not (width > 0 and math.isfinite(width)):
        raise PostError(f"{what} = {width} must be a positive number")
    if not hi > lo:
        raise PostError(f"empty range [{lo}, {hi}] for {what} {width}")
    n = max(1, math.ceil((hi - lo) / width - 1e-9))
    edges = lo + width * np.arange(n + 1, dtype=float)
    edges[-1] = hi
    return edges


def _bin_index(x, edges):
    """Bin of each x (last edge inclusive); -1 outside [edges[0], edges[-1]]."""
    i = np.searchsorted(edges, x, side="right") - 1
    i[x == edges[-1]] = len(edges) - 2
    i[(x < edges[0]) | (x > edges[-1]) | ~np.isfinite(x)] = -1
    return i


@dataclass
class Curve:
    """Wear per bin of one coordinate (bend angle in deg, or leg position in m)."""
    edges: np.ndarray
    area: np.ndarray        # m2 of wall in the bin (selected triangles)
    count: np.ndarray       # triangles in the bin
    W: np.ndarray           # removed volume in the bin, m3
    impacts: np.ndarray     # impacts in the bin
    rate: np.ndarray        # m/s, NaN for empty bins
    mass_rate: np.ndarray   # kg/(m2 s), NaN when the wall density is unknown
    rate_sem: np.ndarray = None  # m/s, batch-means standard error (None without sub-windows)
    n_windows: int = 1

    @property
    def mid(self):
        return 0.5 * (self.edges[:-1] + self.edges[1:])


def binned_curve(x, W, area, impacts, duration, rho, edges):
    """Sums per bin of x and the area-weighted mean rate (module docstring)."""
    i = _bin_index(np.asarray(x, dtype=float), edges)
    ok = i >= 0
    nb = len(edges) - 1
    sums = lambda v: np.bincount(i[ok], weights=np.asarray(v, dtype=float)[ok], minlength=nb)
    a, w = sums(area), sums(W)
    imp = np.bincount(i[ok], weights=np.nan_to_num(np.asarray(impacts, dtype=float)[ok]),
                      minlength=nb)
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = np.where(a > 0, w / (a * duration), np.nan)
    return Curve(edges=edges, area=a, count=np.bincount(i[ok], minlength=nb), W=w,
                 impacts=imp, rate=rate, mass_rate=rate * rho)


def _batch_sem(curve, sub_rates):
    k = len(sub_rates)
    if k >= 2:
        curve.rate_sem = np.std(np.vstack(sub_rates), axis=0, ddof=1) / math.sqrt(k)
        curve.n_windows = k
    return curve


@dataclass
class Profile:
    """Everything post-processing derives from one run's wear and its bend."""
    extrados: Curve         # bend, |phi| <= band/2
    wall: Curve             # bend, whole circumference
    inlet: Curve            # inlet leg, whole circumference, position in m (negative)
    outlet: Curve           # outlet leg, whole circumference, position in m
    inlet_extrados: Curve   # legs, |phi| <= band/2
    outlet_extrados: Curve
    map_theta_edges: np.ndarray
    map_phi_edges: np.ndarray
    map_area: np.ndarray    # (n_theta, n_phi) m2
    map_W: np.ndarray       # m3
    map_rate: np.ndarray    # m/s, NaN where no triangle
    total_volume_rate: float      # m3/s, whole wall
    bend_volume_rate: float       # m3/s, bend only
    total_mass_rate: float        # kg/s, NaN without wall density
    bend_mass_rate: float
    total_volume_rate_sem: float  # NaN without sub-windows
    duration: float
    wall_density: float
    n_triangles: int
    n_bend_triangles: int
    total_impacts: float
    band_deg: float
    bin_deg: float
    phi_bin_deg: float
    leg_bin_m: float


def _leg_range(axial, length):
    """Leg extent (m): bend.json's length, widened to the farthest centroid found on the leg."""
    far = float(np.nanmax(np.abs(axial))) if np.any(np.isfinite(axial)) else 0.0
    extent = max(far, length if length is not None and length > 0 else 0.0)
    return extent if extent > 0 else 1.0


def profile(wear, bend, subs=(), bin_deg=DEFAULT_BIN_DEG, band_deg=DEFAULT_BAND_DEG,
            phi_bin_deg=DEFAULT_PHI_BIN_DEG, leg_bin_m=None):
    """Bin one run's wear (total + optional sub-windows for batch means) on its bend."""
    if not (0 < band_deg <= 360):
        raise PostError(f"extrados band = {band_deg} deg must be in (0, 360]")
    part, theta, axial, phi = bend.locate(wear.centroid)
    extr = np.abs(phi) <= 0.5 * band_deg
    in_bend = part == BEND
    rho = wear.wall_density
    edges = bin_edges(0.0, bend.angle_deg, bin_deg, "bend-angle bin width (deg)")
    L_in = _leg_range(axial[part == INLET], bend.inlet_length)
    L_out = _leg_range(axial[part == OUTLET], bend.outlet_length)
    if leg_bin_m is None:
        leg_bin_m = bend.diameter if bend.diameter else max(L_in, L_out) / DEFAULT_LEG_BINS
    # Inlet edges are laid out from the bend start backwards so that bins align with it.
    in_edges = -bin_edges(0.0, L_in, leg_bin_m, "leg bin length (m)")[::-1]
    out_edges = bin_edges(0.0, L_out, leg_bin_m, "leg bin length (m)")

    def curves(w):
        def masked(mask, x, e):
            return binned_curve(np.where(mask, x, np.nan), w.W, w.area, w.impacts,
                                w.duration, rho, e)
        return (masked(in_bend & extr, theta, edges), masked(in_bend, theta, edges),
                masked(part == INLET, axial, in_edges), masked(part == OUTLET, axial, out_edges),
                masked((part == INLET) & extr, axial, in_edges),
                masked((part == OUTLET) & extr, axial, out_edges))

    main = curves(wear)
    if len(subs) >= 2:
        per_sub = [curves(s) for s in subs]
        for j, c in enumerate(main):
            _batch_sem(c, [ps[j].rate for ps in per_sub])
        tot_sem = float(np.std([s.total_volume_rate for s in subs], ddof=1) / math.sqrt(len(subs)))
    else:
        tot_sem = math.nan

    phi_edges = bin_edges(-180.0, 180.0, phi_bin_deg, "circumferential bin width (deg)")
    ti = _bin_index(np.where(in_bend, theta, np.nan), edges)
    pj = _bin_index(phi, phi_edges)
    ok = (ti >= 0) & (pj >= 0)
    shape = (len(edges) - 1, len(phi_edges) - 1)
    flat = ti[ok] * shape[1] + pj[ok]
    m_area = np.bincount(flat, weights=wear.area[ok], minlength=shape[0] * shape[1]).reshape(shape)
    m_W = np.bincount(flat, weights=wear.W[ok], minlength=shape[0] * shape[1]).reshape(shape)
    with np.errstate(invalid="ignore", divide="ignore"):
        m_rate = np.where(m_area > 0, m_W / (m_area * wear.duration), np.nan)

    total = wear.total_volume_rate
    bend_rate = float(np.sum(wear.W[in_bend]) / wear.duration)
    return Profile(extrados=main[0], wall=main[1], inlet=main[2], outlet=main[3],
                   inlet_extrados=main[4], outlet_extrados=main[5],
                   map_theta_edges=edges, map_phi_edges=phi_edges, map_area=m_area, map_W=m_W,
                   map_rate=m_rate, total_volume_rate=total, bend_volume_rate=bend_rate,
                   total_mass_rate=total * rho, bend_mass_rate=bend_rate * rho,
                   total_volume_rate_sem=tot_sem, duration=wear.duration, wall_density=rho,
                   n_triangles=len(wear), n_bend_triangles=int(np.sum(in_bend)),
                   total_impacts=float(np.nansum(wear.impacts)), band_deg=band_deg,
                   bin_deg=bin_deg, phi_bin_deg=phi_bin_deg, leg_bin_m=leg_bin_m)
