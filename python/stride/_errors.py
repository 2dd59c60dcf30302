"""stride's exceptions: a bad configuration value, a failed evaluation, an interrupted solve."""


class ConfigError(ValueError):
    """A configuration value stride does not allow: names the key, the value and what is."""

    def __init__(self, message, key="", value="", allowed=""):
        super().__init__(message)
        self.key = key
        self.value = value
        self.allowed = allowed

    def __reduce__(self):
        return (ConfigError, (str(self), self.key, self.value, self.allowed))


class EvaluationError(ArithmeticError):
    """An evaluation of the NLP met a NaN or Inf; the message names where."""


class SolveInterrupted(KeyboardInterrupt):
    """Ctrl-C during stride.solve: the solver stopped at its next iteration.

    ``result`` is the solve's Result at that point (status "interrupted", the last iterate).
    """

    def __init__(self, result):
        super().__init__("stride.solve interrupted at iteration %d" % result.iterations)
        self.result = result
