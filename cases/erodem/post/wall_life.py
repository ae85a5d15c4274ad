"""Remaining wall life from a run's wear: when, and where, the wall reaches an allowed loss.

The wall loses thickness at the local penetration rate r = sum W / (sum area x window) (m/s, W the
removed volume of docs/model.md eq. 27). A single triangle's rate depends on the facet size, so the
rate is averaged over a physical patch: every triangle whose centroid lies within patch_radius of
a triangle's centroid (Euclidean; on a pipe of radius R this is the geodesic disc to
(r/R)^2 / 24 relative). The life of a patch is
    t = allowed_loss x thickness / (r x mass_scale),
mass_scale = the particle mass flow the life is wanted at over the one the run represents (wear is
linear in the feed of a dilute one-way-coupled flow). What the figure assumes: a constant wear
rate (the wall's shape does not change as it wears) and the same flow for the whole life.

Uncertainty. SIEM's magnitude scales with 1/p (the flow pressure, not given by the paper), so a life
is absolute only with a calibrated p; otherwise it is relative (`calibrated=False`, to be shown
as such). The statistical part: the minimum over thousands of noisy patches is biased short and
1/rate is skewed, so the batches (sub-windows) are bootstrapped, the hot spot re-selected in each
replicate, and the (1 - confidence) quantile of the replicates' shortest life is the one-sided
lower bound. A hot spot whose rate has a batch-means relative standard error above max_rel_se
gets no life: the run cannot support one.
"""

from dataclasses import dataclass, field

import numpy as np

from .errors import PostError

DEFAULT_PATCH_RADIUS_M = 5e-3     # a 10 mm disc: ~6 facets of the generated 4 mm wall
DEFAULT_ALLOWED_LOSS = 0.5        # fraction of the thickness
DEFAULT_CONFIDENCE = 0.95         # one-sided
DEFAULT_MAX_REL_SE = 0.2          # hot-spot rate's relative standard error above which no life
DEFAULT_REPLICATES = 400
# Patch radii of the patch-size sweep (m): from about one 4 mm facet to a 40 mm disc (~ the pipe
# diameter), so the report shows how far the shortest life depends on the averaging patch.
PATCH_RADII_M = (2.5e-3, 5e-3, 10e-3, 20e-3)


@dataclass
class WallLife:
    """The shortest remaining life of the wall and where it is."""
    life_s: float                 # shortest patch life from the whole window (nan if refused)
    lower_bound_s: float          # one-sided bootstrap lower bound (nan if refused or 1 batch)
    hot_spot: int                 # index of the triangle at the centre of the shortest-lived patch
    hot_rate_m_s: float           # its patch-averaged penetration rate (at the wanted mass flow)
    hot_rel_se: float             # batch-means relative s.e. of that rate (nan with 1 batch)
    hot_impacts: float            # impacts in the hot patch over the window (nan when unknown)
    refused: str                  # empty, or why no life is given
    calibrated: bool              # True only with a calibrated flow pressure
    patch_life_s: np.ndarray = field(repr=False, default=None)  # life of every patch, s
    patch_rate_m_s: np.ndarray = field(repr=False, default=None)  # its rate (wanted mass flow)
    settings: dict = field(default_factory=dict)


def _check(thickness_m, allowed_loss, patch_radius_m, confidence):
    if not (np.isfinite(thickness_m) and thickness_m > 0):
        raise PostError(f"wall life: thickness = {thickness_m!r} m must be > 0")
    if not (np.isfinite(allowed_loss) and 0 < allowed_loss <= 1):
        raise PostError(f"wall life: allowed loss = {allowed_loss!r} must lie in (0, 1] "
                        "(a fraction of the thickness)")
    if not (np.isfinite(patch_radius_m) and patch_radius_m >= 0):
        raise PostError(f"wall life: patch radius = {patch_radius_m!r} m must be >= 0")
    if not 0.5 <= confidence < 1:
        raise PostError(f"wall life: confidence = {confidence!r} must lie in [0.5, 1)")


def patches(centroid, radius_m, chunk=256):
    """For every triangle the indices of the triangles within radius_m of its centroid, as
    (flat index array, start offsets) for np.add.reduceat."""
    return patches_for(centroid, [radius_m], chunk)[0]


def patches_for(centroid, radii_m, chunk=256):
    """patches() for several radii from one pass over the pairwise distances: [(flat, offsets)]
    in the order of radii_m. Every patch holds its own triangle (distance 0), so no segment of
    np.add.reduceat is empty."""
    c = np.asarray(centroid, dtype=float)
    flats, counts = [[] for _ in radii_m], [[] for _ in radii_m]
    for lo in range(0, len(c), chunk):
        d2 = ((c[lo:lo + chunk, None, :] - c[None, :, :]) ** 2).sum(axis=2)
        for k, r in enumerate(radii_m):
            i, j = np.nonzero(d2 <= r * r)        # row-major: grouped by triangle, in order
            flats[k].append(j)
            counts[k].append(np.bincount(i, minlength=len(d2)))
    out = []
    for f, n in zip(flats, counts):
        n = np.concatenate(n)
        out.append((np.concatenate(f), np.concatenate([[0], np.cumsum(n)[:-1]])))
    return out


def patch_rates(W, area, duration_s, flat, offsets):
    """Patch-averaged penetration rate (m/s) of every patch: sum W / (sum area x duration)."""
    return (np.add.reduceat(np.asarray(W, float)[flat], offsets)
            / (np.add.reduceat(np.asarray(area, float)[flat], offsets) * duration_s))


def wall_life(centroid, area, W_batches, batch_duration_s, thickness_m, *,
              allowed_loss=DEFAULT_ALLOWED_LOSS, patch_radius_m=DEFAULT_PATCH_RADIUS_M,
              mass_scale=1.0, impacts=None, calibrated=False, confidence=DEFAULT_CONFIDENCE,
              max_rel_se=DEFAULT_MAX_REL_SE, replicates=DEFAULT_REPLICATES, seed=1, patch=None):
    """Shortest remaining life of the wall.

    centroid (N x 3, m) and area (N, m2) of the wall triangles; W_batches (B x N, m3): the
    removed volume of each triangle in each of B equal, disjoint sub-windows of batch_duration_s;
    mass_scale: wanted particle mass flow / the run's (rate_scale of a capped feed times the user's
    flow over the paper's); impacts (N): impacts per triangle over the window, for the report;
    patch: (flat, offsets) of patches_for at patch_radius_m, when already computed.
    """
    _check(thickness_m, allowed_loss, patch_radius_m, confidence)
    W = np.atleast_2d(np.asarray(W_batches, dtype=float))
    area = np.asarray(area, dtype=float)
    if W.size == 0 or W.shape[1] != len(area) or len(area) == 0:
        raise PostError("wall life: no wear data (the run has no triangles or no sub-windows)")
    if not (batch_duration_s > 0):
        raise PostError(f"wall life: batch duration = {batch_duration_s!r} s must be > 0")
    if not np.all(np.isfinite(W)) or np.any(W < 0):
        raise PostError("wall life: removed volumes must be finite and >= 0")
    if not (mass_scale > 0):
        raise PostError(f"wall life: mass scale = {mass_scale!r} must be > 0")
    B = W.shape[0]
    flat, offsets = patch if patch is not None else patches(centroid, patch_radius_m)
    allowed = allowed_loss * thickness_m
    # Removed volume of every patch in every batch (B x patches), and the patches' areas: all
    # that the life, the batch-means s.e. and the bootstrap need.
    batch_sums = np.add.reduceat(W[:, flat], offsets, axis=1)
    patch_area = np.add.reduceat(area[flat], offsets)
    window = B * batch_duration_s
    rate = batch_sums.sum(axis=0) / (patch_area * window) * mass_scale
    settings = dict(thickness_m=thickness_m, allowed_loss=allowed_loss,
                    patch_radius_m=patch_radius_m, mass_scale=mass_scale, confidence=confidence,
                    max_rel_se=max_rel_se, replicates=replicates, batches=B)
    if not np.any(rate > 0):
        return WallLife(np.nan, np.nan, -1, 0.0, np.nan, 0.0,
                        "no wear recorded (every patch's rate is 0): no life to estimate",
                        calibrated, np.full(len(area), np.inf), rate, settings)
    with np.errstate(divide="ignore"):
        life = np.where(rate > 0, allowed / np.where(rate > 0, rate, 1.0), np.inf)
    hot = int(np.argmin(life))
    hot_imp = np.nan
    if impacts is not None:
        end = offsets[hot + 1] if hot + 1 < len(offsets) else len(flat)
        hot_imp = float(np.asarray(impacts, dtype=float)[flat[offsets[hot]:end]].sum())
    rel_se, lower = np.nan, np.nan
    refused = ""
    if B >= 2:
        # Batch-means s.e. of the hot patch's rate.
        per_batch = batch_sums[:, hot]
        mean = per_batch.mean()
        rel_se = float(per_batch.std(ddof=1) / np.sqrt(B) / mean) if mean > 0 else np.inf
    if B >= 2 and replicates > 0:
        # Bootstrap over batches, the hot spot re-selected in each replicate: a replicate's
        # patch volumes are the batch sums weighted by how often each batch was drawn.
        rng = np.random.default_rng(seed)
        draws = np.stack([np.bincount(rng.integers(0, B, size=B), minlength=B)
                          for _ in range(replicates)])
        fastest = (draws @ batch_sums / (patch_area * window)).max(axis=1) * mass_scale
        with np.errstate(divide="ignore"):
            shortest = np.where(fastest > 0, allowed / np.where(fastest > 0, fastest, 1.0), np.inf)
        lower = float(np.quantile(shortest, 1 - confidence))
    if not rel_se <= max_rel_se:
        refused = (f"hot-spot rate relative s.e. {rel_se:.3g} above {max_rel_se:g}" if B >= 2
                   else "one batch: no standard error, so no life (give the run sub-windows)")
    return WallLife(float(life[hot]) if not refused else np.nan,
                    lower if not refused else np.nan, hot, float(rate[hot]), rel_se, hot_imp,
                    refused, calibrated, life, rate, settings)


def life_against_patch_size(centroid, area, W_batches, batch_duration_s, thickness_m, radii_m,
                            **kwargs):
    """Shortest life (s) for each patch radius: how the answer depends on the averaging patch."""
    return [wall_life(centroid, area, W_batches, batch_duration_s, thickness_m,
                      patch_radius_m=r, **kwargs) for r in radii_m]
