"""Peak finder for binned wear curves: the wear zones of the extrados (docs/model.md, finding 1).

Steps (docs/post.md):
1. empty bins (NaN) count as zero wear;
2. light smoothing with the 1-2-1 kernel (edge bins: (2 y0 + y1) / 3), which removes single-bin
   noise but keeps a zone one bin wide;
3. candidates are the local maxima of the smoothed curve (> left neighbour, >= right neighbour;
   the first and last bins qualify too, since zone 3 of the paper sits at the bend outlet);
4. a candidate's prominence is its smoothed height minus the higher of the two minima found by
   walking left and right until the curve rises above the candidate (or the end of the curve;
   a side with no bins does not count); candidates below min_prominence x the curve's maximum go;
5. greedy selection by smoothed height, dropping candidates closer than min_separation to one
   already chosen, up to n peaks;
6. each peak is reported at the bin with the largest raw value among the peak bin and its two
   neighbours (so the value is a real binned rate), and the list is ordered by that value.
"""

from dataclasses import dataclass

import numpy as np

DEFAULT_N_PEAKS = 3
DEFAULT_MIN_SEPARATION_DEG = 15.0
DEFAULT_MIN_PROMINENCE = 0.05   # fraction of the smoothed curve's maximum


@dataclass
class Peak:
    rank: int          # 1 = largest
    x: float           # bin centre of the peak (deg for bend-angle curves)
    value: float       # raw binned value there
    smoothed: float    # smoothed value at the candidate bin
    prominence: float  # in the curve's units
    index: int         # bin index of x


def smooth121(y):
    y = np.nan_to_num(np.asarray(y, dtype=float), nan=0.0)
    if len(y) < 2:
        return y.copy()
    s = np.empty_like(y)
    s[1:-1] = 0.25 * (y[:-2] + 2.0 * y[1:-1] + y[2:])
    s[0] = (2.0 * y[0] + y[1]) / 3.0
    s[-1] = (2.0 * y[-1] + y[-2]) / 3.0
    return s


def _prominence(s, i):
    h = s[i]
    sides = []
    for step in (-1, 1):
        j, lowest, seen = i + step, np.inf, False
        while 0 <= j < len(s) and s[j] <= h:
            lowest = min(lowest, s[j])
            seen = True
            j += step
        if seen or 0 <= j < len(s):
            sides.append(lowest if seen else h)
    return h - max(sides) if sides else h


def find_peaks(x, y, n=DEFAULT_N_PEAKS, min_separation=DEFAULT_MIN_SEPARATION_DEG,
               min_prominence=DEFAULT_MIN_PROMINENCE):
    """Up to n peaks of the binned curve y(x); see the module docstring."""
    x = np.asarray(x, dtype=float)
    raw = np.nan_to_num(np.asarray(y, dtype=float), nan=0.0)
    s = smooth121(raw)
    if len(s) == 0 or not np.max(s) > 0:
        return []
    cand = []
    for i in range(len(s)):
        left_ok = i == 0 or s[i] > s[i - 1]
        right_ok = i == len(s) - 1 or s[i] >= s[i + 1]
        if left_ok and right_ok and s[i] > 0:
            p = _prominence(s, i)
            if p >= min_prominence * np.max(s):
                cand.append((s[i], i, p))
    chosen = []
    for h, i, p in sorted(cand, key=lambda c: -c[0]):
        if all(abs(x[i] - x[j]) >= min_separation for _, j, _ in chosen):
            chosen.append((h, i, p))
        if len(chosen) == n:
            break
    peaks = []
    for h, i, p in chosen:
        lo, hi = max(0, i - 1), min(len(raw), i + 2)
        j = lo + int(np.argmax(raw[lo:hi]))
        peaks.append(Peak(rank=0, x=float(x[j]), value=float(raw[j]), smoothed=float(h),
                          prominence=float(p), index=j))
    peaks.sort(key=lambda pk: -pk.value)
    for r, pk in enumerate(peaks, start=1):
        pk.rank = r
    return peaks
