"""Every cadmus::Error as a Python exception (docs/python.md, "Errors").

One class per error code, all under cadmus.Error. str(e) is the message the
command line prints (each file:line:column problem on its own line); .file,
.line and .column say where the first problem is, .diagnostics lists them all.
"""


class Diagnostic:
    """One problem in one file: file, line and column (1-based, 0 when unknown), message."""

    __slots__ = ("file", "line", "column", "message")

    def __init__(self, file, line, column, message):
        self.file, self.line, self.column, self.message = file, line, column, message

    def text(self):
        """'file:line:column: message', as compilers and editors write it."""
        if self.line <= 0:
            return f"{self.file}: {self.message}"
        return f"{self.file}:{self.line}:{self.column}: {self.message}"

    def __repr__(self):
        return f"Diagnostic({self.text()!r})"


class Error(Exception):
    """A problem Cadmus found: .code ('validation', ...), .message, .file, .line,
    .column (of the first diagnostic; None, 0, 0 when the problem is not in a file)
    and .diagnostics (every problem found, in file order)."""

    code = "error"

    def __init__(self, message, diagnostics=()):
        super().__init__(message)
        self.message = message
        self.diagnostics = list(diagnostics)
        first = self.diagnostics[0] if self.diagnostics else None
        self.file = first.file if first else None
        self.line = first.line if first else 0
        self.column = first.column if first else 0

    def cli_text(self):
        """Exactly what `cadmus` prints on its standard error for this problem."""
        if self.diagnostics:
            return "\n".join(d.text() for d in self.diagnostics)
        return f"cadmus: error: {self.message}"


def _subclass(name, code, doc, *bases):
    return type(name, (Error,) + bases, {"code": code, "__doc__": doc})


# cadmus::ErrorCode -> class; a few also are the Python built-in they resemble.
InvalidArgumentError = _subclass("InvalidArgumentError", "invalid_argument",
                                 "A value that can never be right.", ValueError)
ImproperModelError = _subclass("ImproperModelError", "improper_model",
                               "A model the method cannot represent.")
SizeMismatchError = _subclass("SizeMismatchError", "size_mismatch",
                              "Two things that must agree in size do not.", ValueError)
FileNotFound = _subclass("FileNotFound", "file_not_found",
                         "A file named by the user, a scenario or a plant does not exist.",
                         FileNotFoundError)
ParseError = _subclass("ParseError", "parse", "A file is not what it should be (YAML syntax, a field's kind).")
ValidationError = _subclass("ValidationError", "validation",
                            "A file, a name or a value that is wrong (unknown name, out of range).",
                            ValueError)
CompileError = _subclass("CompileError", "compile", "A plant's equations did not compile.")
LoadError = _subclass("LoadError", "load", "A compiled plant cannot be loaded.")
AbiMismatchError = _subclass("AbiMismatchError", "abi_mismatch", "A compiled plant of another plant ABI.")
LinkOpenError = _subclass("LinkOpenError", "link_open", "The controller link cannot be opened.")
BindError = _subclass("BindError", "bind", "A socket (UDP link, monitor) cannot be bound.")
NonFiniteStateError = _subclass("NonFiniteStateError", "non_finite_state", "A state became NaN or infinite.")
ControllerError = _subclass("ControllerError", "controller_exit",
                            "The controller program could not start, or ended the run by exiting.")
InputOutputError = _subclass("InputOutputError", "io", "Reading or writing a file failed.", OSError)
ModelRefusedError = _subclass("ModelRefusedError", "model_refused", "A model refused its parameters.")
StateError = _subclass("StateError", "state_machine",
                       "A call out of order (a set after the run ended, a sink after the start).")

_BY_CODE = {cls.code: cls for cls in (
    InvalidArgumentError, ImproperModelError, SizeMismatchError, FileNotFound, ParseError,
    ValidationError, CompileError, LoadError, AbiMismatchError, LinkOpenError, BindError,
    NonFiniteStateError, ControllerError, InputOutputError, ModelRefusedError, StateError)}

ERRORS = ["Error", "Diagnostic"] + sorted(cls.__name__ for cls in _BY_CODE.values())


def _from_cadmus(code, message, diagnostics):
    """Called by the extension's exception translator with the C++ error's parts."""
    cls = _BY_CODE.get(code, Error)
    e = cls.__new__(cls)
    Error.__init__(e, message, [Diagnostic(*d) for d in diagnostics])
    if issubclass(cls, OSError):  # OSError's own constructor would take the message apart
        e.args = (message,)
    return e
