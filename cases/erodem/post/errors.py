"""The one exception type of erodem.post: a bad input that the user can fix (file, key, value).

CLIs print its message on one line and exit with status 2; nothing else is caught, so a real bug
still shows its traceback.
"""


class PostError(Exception):
    """Bad input: the message names the file/keyword, the bad value and what is allowed."""
