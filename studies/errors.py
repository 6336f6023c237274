"""Errors a user can cause, reported as one line naming the key and the rule (exit status 2)."""


class SceneError(ValueError):
    """Invalid input: `key` names the scene key (``section.key``), `rule` says what it must satisfy."""

    def __init__(self, key: str, rule: str, got=None):
        self.key, self.rule, self.got = key, rule, got
        text = f"{key}: {rule}"
        if got is not None:
            text += f" (got {got!r})"
        super().__init__(text)


class NotAvailable(RuntimeError):
    """A capability the user asked for has not landed yet (exit status 3); never faked."""
