"""mcl.load / mcl.load_text, findings and attributes: what mcl-check and mcl-gen --attrs report."""
import json
import os

import pytest

import mcl
from conftest import FIXTURES, HATCHBACK

BROKEN = 'attr float size (0, 1, 0.5);\nstart Car;\nCar -> container(Whel);\nWheel -> render(Tyre);\n'


def check_json(mcl_check, path):
    result = mcl_check("--format", "json", path)
    return json.loads(result.stdout)["diagnostics"]


def test_version_is_the_tools_version(mcl_gen):
    assert mcl_gen("--version").stdout.decode().split() == ["mcl-gen", mcl.__version__]


def test_load_a_clean_program():
    program = mcl.load(HATCHBACK)
    assert program.path == HATCHBACK
    assert program.may_generate
    assert program.errors == []
    program.check()  # does not raise
    assert "hatchback.mcl" in repr(program)


LANG_FIXTURES = os.path.join(os.path.dirname(FIXTURES), "..", "lang", "fixtures")


@pytest.mark.parametrize("path", [os.path.join(FIXTURES, "broken.mcl"), os.path.join(FIXTURES, "limits.mcl")] + [
    os.path.normpath(os.path.join(LANG_FIXTURES, name)) for name in
    ("mcl005_overloads.mcl", "mcl008_duplicates.mcl", "mcl102_model_never_rendered.mcl", "mcl109_division.mcl")])
def test_diagnostics_are_what_mcl_check_reports(mcl_check, path):
    expected = check_json(mcl_check, path)
    assert expected
    found = mcl.load(path).diagnostics
    assert [d.code for d in found] == [e["code"] for e in expected]
    for d, e in zip(found, expected):
        assert d.severity == e["severity"]
        assert d.message == e["message"]
        assert os.path.realpath(d.file) == os.path.realpath(e["path"])
        start, end = e["range"]["start"], e["range"]["end"]
        assert (d.line, d.column, d.end_line, d.end_column) == (start["line"], start["column"], end["line"], end["column"])
        assert [n.message for n in d.notes] == [n["message"] for n in e["notes"]]
        assert [n.line for n in d.notes] == [n["range"]["start"]["line"] if n["range"] else None for n in e["notes"]]


def test_a_program_with_errors_loads_but_is_refused(tmp_path, mcl_gen):
    path = tmp_path / "broken.mcl"
    path.write_text(BROKEN)
    program = mcl.load(path)
    assert not program.may_generate
    assert program.errors and all(d.severity == "error" for d in program.errors)
    first = program.errors[0]
    assert first.code == "MCL002" and first.line == 3
    assert str(first).startswith("%s:3:" % path) and "error[MCL002]" in str(first)
    with pytest.raises(mcl.ProgramError) as refused:
        program.generate(seed=1)
    error = refused.value
    assert isinstance(error, mcl.MclError)
    assert (error.code, error.file, error.line, error.column) == (first.code, first.file, first.line, first.column)
    assert error.end_line == first.end_line and error.end_column == first.end_column
    assert error.diagnostics == (first,)
    assert "MCL002" in str(error)
    with pytest.raises(mcl.ProgramError):
        program.attributes
    with pytest.raises(mcl.ProgramError):
        program.check()
    with pytest.raises(mcl.ProgramError):
        mcl.generate(path)
    # The same verdict as the tool.
    assert mcl_gen(path, "-o", tmp_path / "x.glb").returncode == 1


def test_a_suppressed_warning_is_gone_and_an_error_cannot_be_suppressed(tmp_path):
    text = "attr float unused (0, 1, 0.5);\nstart Car;\nCar -> container(1, 1, 1, Car2);\nCar2 -> container(Car2);\n"
    warned = mcl.load_text(text, tmp_path / "w.mcl")
    codes = [d.code for d in warned.diagnostics]
    assert "MCL103" in codes
    quiet = mcl.load_text("// mcl-ignore-file MCL103\n" + text, tmp_path / "w.mcl")
    assert "MCL103" not in [d.code for d in quiet.diagnostics]
    refused = mcl.load_text("// mcl-ignore-file MCL002\n" + BROKEN, tmp_path / "b.mcl")
    assert not refused.may_generate


def test_load_text_reads_parts_and_includes_next_to_its_path():
    with open(HATCHBACK) as f:
        text = f.read()
    program = mcl.load_text(text, HATCHBACK)
    assert program.may_generate
    assert program.generate(seed=3).glb == mcl.load(HATCHBACK).generate(seed=3).glb
    # The text replaces the file: an edit shows without touching the disk.
    edited = mcl.load_text(text.replace("start Hatchback;", "start Hatchbak;"), HATCHBACK)
    assert not edited.may_generate
    assert any(d.code == "MCL009" or d.code == "MCL002" for d in edited.errors)


def test_a_missing_file_is_a_finding(tmp_path):
    program = mcl.load(tmp_path / "nothing.mcl")
    assert not program.may_generate
    assert program.errors[0].file == str(tmp_path / "nothing.mcl")
    with pytest.raises(mcl.ProgramError):
        program.generate()


def test_a_refused_configuration_stops_generation(tmp_path, mcl_gen):
    (tmp_path / ".mcl-check.json").write_text("{ not json")
    path = tmp_path / "ok.mcl"
    path.write_text("start Car;\nCar -> container(Car2);\nCar2 -> container(1, 0.5, 1, Car3);\nCar3 -> container(Car3);\n")
    program = mcl.load(path)
    assert not program.may_generate
    with pytest.raises(mcl.ConfigError) as refused:
        program.generate()
    assert ".mcl-check.json" in str(refused.value)
    tool = mcl_gen(path, "-o", tmp_path / "x.glb")
    assert tool.returncode == 2
    assert str(refused.value) in tool.stderr.decode()


def test_allow_roots_lets_a_part_outside_the_folder_be_read(tmp_path):
    parts = os.path.join(FIXTURES, "parts", "wheel")
    text = 'model Tyre "%s";\nstart Car;\nCar -> render(Tyre);\n' % parts
    assert "MCL019" in [d.code for d in mcl.load_text(text, tmp_path / "abs.mcl").errors]
    assert mcl.load_text(text, tmp_path / "abs.mcl", allow_roots=[FIXTURES]).may_generate


def test_attributes_are_what_mcl_gen_lists(mcl_gen):
    expected = json.loads(mcl_gen(HATCHBACK, "--attrs", "--json").stdout)["attributes"]
    found = mcl.load(HATCHBACK).attributes
    assert len(found) == len(expected) > 0
    for a, e in zip(found, expected):
        assert isinstance(a, mcl.Attribute)
        assert (a.name, a.type, a.origin) == (e["name"], e["type"], e["origin"])
        assert a.min == e.get("min") and a.max == e.get("max")
        assert a.default == e["default"] and type(a.default) is type(e["default"])
        assert a.line == e.get("line") and a.column == e.get("column")
        assert a.doc == e.get("doc", "")
        assert a.enum_values == tuple(e.get("values", ()))
    rims = next(a for a in found if a.name == "rim_style")
    assert (rims.type, rims.enum_values, rims.default) == ("enum", ("steel", "spoke5", "sport"), "spoke5")
    seats = next(a for a in found if a.name == "seats")
    assert (seats.type, seats.min, seats.max, seats.default) == ("int", 2, 5, 5)
    assert next(a for a in found if a.name == "has_spoiler").default is False


def test_load_text_without_a_path_stands_for_a_file_in_the_current_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    program = mcl.load_text(BROKEN)
    assert program.path == str(tmp_path / "untitled.mcl")
    assert program.errors[0].file == str(tmp_path / "untitled.mcl") and program.errors[0].line == 3
    assert not (tmp_path / "untitled.mcl").exists()  # nothing is written


def test_an_enum_attribute_lists_its_values_as_mcl_gen_does(mcl_gen):
    path = os.path.join(FIXTURES, "enums.mcl")
    expected = json.loads(mcl_gen(path, "--attrs", "--json").stdout)["attributes"][0]
    style = mcl.load(path).attributes[0]
    assert (style.name, style.type, style.default, style.enum_values) == ("style", "enum", "coupe", ("sedan", "coupe", "wagon"))
    assert (expected["type"], expected["default"], tuple(expected["values"])) == ("enum", "coupe", style.enum_values)
    assert style.min is None and style.max is None and "min" not in expected
