"""The exception types of erodem: a bad input or a failed tool that the user can fix. Every erodem
command prints the message (which names the file, keyword, value or tool and what is allowed) on
one line and exits with a non-zero status; anything else is a bug and shows its traceback.

They live here, on the gas side, because imports run one way (erodem -> erodem_gas): the case
tool and the post-processing (erodem.post.PostError) derive from or use these.
"""


class InputError(Exception):
    """Any user-fixable error of erodem (base of CaseError, BendError, erodem.post.PostError)."""


class CaseError(InputError):
    """A bad case input or a failed tool of `erodem-case` (printed as one line, exit status 1)."""


class BendError(InputError):
    """A bad bend description (bend.json) or bad points given to the bend geometry."""
