"""The dataset example of docs/python.md, run as written."""
import csv
import os
import re
import time

import mcl
from conftest import HATCHBACK, SOURCE_DIR


def dataset_example():
    text = open(os.path.join(SOURCE_DIR, "docs", "python.md")).read()
    section = text[text.index("## A dataset"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_dataset_example_runs_as_written(tmp_path, monkeypatch):
    code = dataset_example()
    assert "examples/hatchback/hatchback.mcl" in code
    monkeypatch.chdir(tmp_path)
    started = time.perf_counter()
    exec(compile(code.replace("examples/hatchback/hatchback.mcl", HATCHBACK), "docs/python.md", "exec"), {})
    print("dataset example: %.2f s" % (time.perf_counter() - started))
    rows = list(csv.DictReader(open(tmp_path / "vehicles.csv")))
    assert len(rows) == 1000
    program = mcl.load(HATCHBACK)
    names = [a.name for a in program.attributes]
    assert list(rows[0]) == ["file", "seed", *names, "min_x", "min_y", "min_z", "max_x", "max_y", "max_z"]
    assert len(os.listdir(tmp_path / "vehicles")) == 1000
    row = rows[123]
    vehicle = program.generate(seed=123, randomize=True)
    assert (tmp_path / "vehicles" / row["file"]).read_bytes() == vehicle.glb
    assert [row[n] for n in names] == [str(vehicle.values[n]) for n in names]
    assert float(row["max_z"]) - float(row["min_z"]) > 3
