"""Generate vehicles from MCL rule files.

    import mcl
    program = mcl.load("examples/hatchback/hatchback.mcl")
    vehicle = program.generate(seed=7, values={"seats": 3}, randomize=True)
    vehicle.write("car.glb")            # or vehicle.glb (bytes), vehicle.positions (numpy) ...

The same analysis, configuration and verdict as mcl-check and mcl-gen: a program mcl-check
refuses raises ProgramError instead of generating. See docs/python.md.
"""
from ._types import (Attribute, AttributeValueError, ConfigError, Diagnostic, GenerationError, MclError, Note,
                     ProgramError, WriteError)
from ._mcl import Part, Program, Vehicle, __version__, _benchmark_cpp
from ._mcl import load as _load, load_text as _load_text

__all__ = ["load", "load_text", "generate", "Program", "Vehicle", "Part", "Diagnostic", "Note", "Attribute",
           "MclError", "ProgramError", "ConfigError", "GenerationError", "AttributeValueError", "WriteError",
           "__version__"]


def load(path, *, allow_roots=()):
    """Analyse the rule file at ``path`` (its includes and parts from the disk).

    Always returns a Program, errors or not: see ``Program.diagnostics`` and ``may_generate``;
    ``generate()`` and ``attributes`` raise ProgramError for a program with errors.
    ``allow_roots`` are the folders ``mcl-gen --allow-root`` would add.
    """
    return _load(str(path), [str(r) for r in allow_roots])


def load_text(text, path="untitled.mcl", *, allow_roots=()):
    """Analyse ``text`` as the contents of the rule file ``path`` (relative to the current folder
    unless absolute); its includes and parts are read from the disk next to ``path``."""
    return _load_text(text, str(path), [str(r) for r in allow_roots])


def generate(path, seed=0, values=None, **options):
    """``load(path).generate(...)`` in one call; raises ProgramError when the file has errors."""
    return load(path).generate(seed=seed, values=values, **options)
