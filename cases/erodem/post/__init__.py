"""erodem post-processing: wear of a pipe bend against bend angle, wall maps, peaks, comparisons.

Modules: geometry (bend.json -> bend angle, circumferential angle, leg position), wearfile (the
`fix wear/siem` CSV), binning (area-weighted wear rates per bin), peaks (zone peak finder),
plotting (matplotlib, Agg), post (post_case and the erodem-post CLI), compare (erodem-compare),
totals (erodem-total-wear). Conventions: docs/post.md.
"""

from .errors import PostError

__all__ = ["PostError"]
