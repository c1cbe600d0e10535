"""The package's exception hierarchy.

Bad input raises one of these with a message that says what was expected and
what came.  Expected outcomes (an unreachable pose, an infeasible timing) are
never exceptions: they are statuses on result objects.
"""


class Drake6rError(Exception):
    """Base class of every error raised by drake6r and planners."""


class ModelError(Drake6rError, ValueError):
    """A robot description (model file or parameters) is malformed."""


class InputError(Drake6rError, ValueError):
    """An argument (joint vector, pose, option) is malformed."""
