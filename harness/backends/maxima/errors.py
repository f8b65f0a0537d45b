"""The errors of the Maxima backend."""


class MaximaError(Exception):
    """Base class of the errors of this backend."""


class MaximaTranslationError(MaximaError):
    """A SymPy node that the printer does not know how to translate."""


class MaximaUnavailable(MaximaError):
    """No maxima binary."""


class MaximaTimeout(MaximaError):
    """A request ran over its time limit; the process was killed."""


class MaximaCrashed(MaximaError):
    """The process died, or its output could not be read."""
