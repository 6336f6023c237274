"""Errors of the DEM engine; each names what went wrong, where, and at which step."""


class DEMError(RuntimeError):
    """Base class of run-time DEM failures."""


class OverlapError(ValueError):
    """Initial overlaps beyond the accepted threshold (names the particles)."""


class NonFiniteError(DEMError):
    """A particle's position or velocity became NaN or infinite (names step and particle)."""


class EscapedParticleError(DEMError):
    """A particle left the domain (names step and particle)."""


class TimeStepError(ValueError):
    """The time step is above the safe fraction of the critical time."""
