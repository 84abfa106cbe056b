"""The exceptions and plain records of the mcl package (the native module raises and makes these)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Tuple, Union

Value = Union[bool, int, float]


class MclError(Exception):
    """Every error of the mcl package.

    ``code`` is the MCL code (``"MCL002"``, ``"MCL201"``…) when there is one; ``file``, ``line``,
    ``column``, ``end_line`` and ``end_column`` locate it in a rule file (1-based, columns in
    UTF-8 bytes, end exclusive) when it has a place; ``diagnostics`` holds the findings behind it.
    """

    def __init__(self, message: str, code: Optional[str] = None, file: Optional[str] = None,
                 line: Optional[int] = None, column: Optional[int] = None, end_line: Optional[int] = None,
                 end_column: Optional[int] = None, diagnostics: Tuple["Diagnostic", ...] = ()):
        super().__init__(message)
        self.message = message
        self.code = code
        self.file = file
        self.line = line
        self.column = column
        self.end_line = end_line
        self.end_column = end_column
        self.diagnostics = tuple(diagnostics)


class ProgramError(MclError):
    """The program may not be generated: an error left after suppressions and configuration
    (what makes mcl-check fail), or a part that cannot be loaded (MCL207)."""


class ConfigError(MclError):
    """A refused .mcl-check.json: every tool stops on it."""


class GenerationError(MclError):
    """Generating one vehicle failed: a limit (MCL202–MCL204), a negative quantity (MCL205), a
    snap without its model (MCL206), a value that became NaN or infinite (MCL208)."""


class AttributeValueError(GenerationError, ValueError):
    """An attribute value was refused (MCL201): unknown name, wrong type, outside its range."""


class WriteError(MclError, OSError):
    """Vehicle.write() could not write the file (or the extension is not .glb, .gltf or .obj)."""


@dataclass(frozen=True)
class Note:
    """A related place of a finding."""
    message: str
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]


@dataclass(frozen=True)
class Diagnostic:
    """One finding, as mcl-check reports it."""
    code: str
    severity: str  # "error", "warning", "info", "hint"
    message: str
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    end_line: Optional[int]
    end_column: Optional[int]
    notes: Tuple[Note, ...] = ()
    text: str = field(default="", compare=False)  # "path:line:col: error[CODE]: message"

    def __str__(self) -> str:
        return self.text or "%s: %s[%s]: %s" % (self.file or "mcl", self.severity, self.code, self.message)


@dataclass(frozen=True)
class Attribute:
    """One attribute of a program, as ``mcl-gen --attrs`` lists it."""
    name: str
    type: str  # "float", "int", "bool", "enum"
    min: Optional[Value]
    max: Optional[Value]
    default: Value
    origin: str  # "declared", "builtin", "shapeKey"
    doc: str
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    enum_values: Tuple[str, ...] = ()  # an enum's values (its default is one of them, by name)
