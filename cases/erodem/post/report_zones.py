"""Wear zones of the extrados curve and their numbers, for erodem-report (docs/report.md).

The paper's three zones (docs/model.md finding 1: 30-40, 100-110, 170-180 deg) are widened so that a
zone shifted by the gas velocity (finding 3: zone 1 "clearly later" at 15.24 m/s, zone 2 at
90-120 deg) still falls inside its window:
    zone 1 = 20-60 deg, zone 2 = 80-130 deg, zone 3 = 150-180 deg   (bins whose centre lies inside).
Per zone:
  zone peak  = the bin of largest rate inside the zone (angle = bin centre, value, its batch-means
               standard error; the angle's s.e. from the sub-windows' own zone-peak angles);
  real peak  = erodem.post.peaks.find_peaks (same rules as erodem-post: 1-2-1 smoothing,
               5 % prominence, 15 deg separation, but without the limit of 3 peaks) reports a
               peak whose angle lies in the zone; otherwise the zone's maximum is only the
               shoulder of a neighbouring peak or the edge of a slope;
  zone mean  = area-weighted mean rate of the zone's bins, sum W / (sum area * window), with the
               batch-means standard error over the sub-windows.
"""

import math
from dataclasses import dataclass

import numpy as np

from . import peaks as peakmod

ZONES_DEG = ((20.0, 60.0), (80.0, 130.0), (150.0, 180.0))


@dataclass
class ZoneStat:
    zone: int            # 1, 2, 3
    lo_deg: float
    hi_deg: float
    peak_deg: float      # NaN when the zone has no bin with wear
    peak_deg_sem: float  # batch-means s.e. of the sub-windows' zone-peak angles (NaN if < 2)
    peak: float          # rate at the zone peak (units of the curve)
    peak_sem: float      # NaN without sub-windows
    real_peak: bool      # the peak finder reports a peak inside the zone
    finder_peak_deg: float  # angle of that peak (NaN if none)
    mean: float          # area-weighted zone mean rate
    mean_sem: float


def zone_mask(mid, zone):
    lo, hi = zone
    return (np.asarray(mid) >= lo) & (np.asarray(mid) <= hi)


def finder_peaks(mid, rate):
    """Every prominent peak of the curve (erodem.post.peaks rules, no limit on their number)."""
    return peakmod.find_peaks(mid, rate, n=max(1, len(mid)))


def zone_peak(mid, rate, sem, zone):
    """(angle, value, sem) of the largest-rate bin with centre in the zone; NaNs if none."""
    m = zone_mask(mid, zone) & np.isfinite(rate)
    if not np.any(m) or not np.nanmax(np.where(m, rate, np.nan)) > 0:
        return math.nan, (0.0 if np.any(m) else math.nan), math.nan
    idx = np.flatnonzero(m)
    j = idx[int(np.argmax(np.asarray(rate)[idx]))]
    return (float(mid[j]), float(rate[j]),
            float(sem[j]) if sem is not None and np.isfinite(sem[j]) else math.nan)


def zone_mean(mid, W, area, duration, zone):
    """Area-weighted mean rate sum W / (sum area * duration) over the zone's bins."""
    m = zone_mask(mid, zone)
    a = float(np.sum(np.asarray(area)[m]))
    return float(np.sum(np.asarray(W)[m]) / (a * duration)) if a > 0 else math.nan


def zone_stats(curve, duration, sub_curves=(), scale=1.0, zones=ZONES_DEG):
    """ZoneStats of a binning.Curve over a window of `duration` s (rates times scale);
    sub_curves = [(curve, duration)] of the sub-windows give the zone-mean standard error."""
    mid, rate = curve.mid, np.asarray(curve.rate, float)
    found = finder_peaks(mid, rate)
    out = []
    for k, z in enumerate(zones, start=1):
        ang, val, sem = zone_peak(mid, rate, curve.rate_sem, z)
        inside = [p for p in found if z[0] <= p.x <= z[1]]
        mean = zone_mean(mid, curve.W, curve.area, duration, z)
        subs = [zone_mean(mid, c.W, c.area, d, z) for c, d in sub_curves]
        msem = (float(np.std(subs, ddof=1) / math.sqrt(len(subs))) if len(subs) >= 2
                else math.nan)
        sub_ang = [zone_peak(c.mid, np.asarray(c.rate, float), None, z)[0] for c, _ in sub_curves]
        sub_ang = [a for a in sub_ang if math.isfinite(a)]
        asem = (float(np.std(sub_ang, ddof=1) / math.sqrt(len(sub_ang))) if len(sub_ang) >= 2
                else math.nan)
        out.append(ZoneStat(zone=k, lo_deg=z[0], hi_deg=z[1], peak_deg=ang, peak_deg_sem=asem,
                            peak=val * scale,
                            peak_sem=sem * scale, real_peak=bool(inside),
                            finder_peak_deg=inside[0].x if inside else math.nan,
                            mean=mean * scale, mean_sem=msem * scale))
    return out

