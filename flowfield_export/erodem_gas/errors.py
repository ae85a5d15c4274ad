"""The one exception type of the gas side and the case tool: a bad input or a failed tool that
the user can fix. `erodem-case` prints its message as one line and exits with status 1.

It lives here, not in the case tool, because imports run one way (erodem.case -> erodem_gas) and
the gas stages raise it too.
"""


class CaseError(Exception):
    """A user-facing error: the message names the file/keyword/tool and what to do."""
