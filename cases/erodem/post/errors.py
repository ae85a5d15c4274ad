"""The exception type of erodem.post: a bad input that the user can fix (file, key, value).

CLIs catch InputError (PostError and the bend geometry's BendError: erodem_gas.errors), print its
message on one line and exit with status 2; nothing else is caught, so a real bug still shows its
traceback.
"""
from erodem_gas.errors import InputError


class PostError(InputError):
    """Bad input: the message names the file/keyword, the bad value and what is allowed."""
