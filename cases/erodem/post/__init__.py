"""erodem post-processing: wear of a pipe bend against bend angle, wall maps, peaks, comparisons.

Points are placed on the bend by erodem_gas.bend (bend.json -> bend angle theta, circumferential
angle phi, leg position). Modules: wearfile (the
`fix wear/siem` CSV), binning (area-weighted wear rates per bin), peaks (zone peak finder),
plotting (matplotlib, Agg), post (post_case and the erodem-post CLI), compare (erodem-compare),
totals (erodem-total-wear). Conventions: docs/post.md.
"""

from .errors import InputError, PostError

__all__ = ["InputError", "PostError"]
