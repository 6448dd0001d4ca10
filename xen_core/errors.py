"""The one exception type that the CLI turns into a one-line reason."""


class XenError(Exception):
    """A user-facing error: bad input, a missing or corrupt file, a wrong column.

    The message is a single line that says what is wrong and, where it helps,
    what to do about it. ``xen`` prints it and exits with status 2.
    """
