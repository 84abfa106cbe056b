"""Program.generate(): the bytes mcl-gen writes, the arrays behind them, and every refusal."""
import json
import os
import threading
import time

import numpy as np
import pytest

import mcl
from conftest import FIXTURES, HATCHBACK

LIMITS = os.path.join(FIXTURES, "limits.mcl")


@pytest.fixture(scope="module")
def hatchback():
    return mcl.load(HATCHBACK)


@pytest.mark.parametrize("seed, values, randomize, arguments", [
    (0, {}, False, []),
    (7, {}, True, ["--randomize"]),
    (3, {"seats": 3, "has_spoiler": True, "power": 0.9}, False, ["--set", "seats=3", "--set", "has_spoiler=true",
                                                                "--set", "power=0.9"]),
    (11, {"seats": "2", "has_spoiler": "false"}, True, ["--randomize", "--set", "seats=2", "--set", "has_spoiler=false"]),
])
def test_glb_is_byte_identical_to_mcl_gen(tmp_path, mcl_gen, hatchback, seed, values, randomize, arguments):
    out = tmp_path / "car.glb"
    assert mcl_gen(HATCHBACK, "--seed", seed, *arguments, "-o", out).returncode == 0
    vehicle = hatchback.generate(seed=seed, values=values, randomize=randomize)
    assert vehicle.glb == out.read_bytes()
    assert vehicle.seed == seed


def test_colours_are_those_of_mcl_gen(tmp_path, mcl_gen, hatchback):
    out = tmp_path / "car.glb"
    assert mcl_gen(HATCHBACK, "--primary", "#ff0000", "--secondary", "#00ff00", "-o", out).returncode == 0
    assert hatchback.generate(primary="#ff0000", secondary="#00ff00").glb == out.read_bytes()
    assert mcl_gen(HATCHBACK, "--original-colors", "-o", out).returncode == 0
    assert hatchback.generate(original_colors=True).glb == out.read_bytes()
    with pytest.raises(mcl.MclError, match="primary expects #rrggbb"):
        hatchback.generate(primary="red")


def test_the_module_level_generate_is_load_then_generate(hatchback):
    assert mcl.generate(HATCHBACK, seed=5, randomize=True).glb == hatchback.generate(seed=5, randomize=True).glb


def test_values_reports_every_attribute_as_used(hatchback):
    attributes = {a.name: a for a in hatchback.attributes}
    given = hatchback.generate(values={"seats": 3, "has_spoiler": True})
    assert set(given.values) == set(attributes)
    assert given.values["seats"] == 3 and type(given.values["seats"]) is int
    assert given.values["has_spoiler"] is True
    assert given.values["power"] == attributes["power"].default
    drawn = hatchback.generate(seed=9, randomize=True)
    for name, value in drawn.values.items():
        a = attributes[name]
        if a.min is not None:
            assert a.min <= value <= a.max, name
    assert drawn.values != hatchback.generate(seed=10, randomize=True).values


def test_arrays_describe_the_generated_meshes(hatchback):
    vehicle = hatchback.generate(seed=2, randomize=True)
    parts = vehicle.parts
    assert parts and all(isinstance(p, mcl.Part) for p in parts)
    total_vertices = total_triangles = 0
    merged = []
    for part in parts:
        n = len(part.positions)
        assert part.positions.shape == (n, 3) and part.positions.dtype == np.float32
        assert part.normals.shape == (n, 3) and part.normals.dtype == np.float32
        assert part.colors.shape == (n, 4) and part.colors.dtype == np.float32
        assert part.indices.dtype == np.uint32 and part.indices.shape[1] == 3
        assert part.indices.size == 0 or part.indices.max() < n
        np.testing.assert_allclose(np.linalg.norm(part.normals, axis=1), 1, atol=1e-3)
        assert part.transform.shape == (4, 4)
        np.testing.assert_array_equal(part.transform[:3, 3], part.translation)
        np.testing.assert_array_equal(part.transform[:3, :3], np.eye(3))
        homogeneous = np.c_[part.positions, np.ones(n)] @ part.transform.T
        merged.append(homogeneous[:, :3])
        total_vertices += n
        total_triangles += len(part.indices)
        assert part.name in repr(part)
    assert (vehicle.vertex_count, vehicle.triangle_count) == (total_vertices, total_triangles)
    assert vehicle.positions.shape == (total_vertices, 3)
    assert vehicle.normals.shape == (total_vertices, 3) and vehicle.colors.shape == (total_vertices, 4)
    assert vehicle.indices.shape == (total_triangles, 3) and vehicle.indices.max() < total_vertices
    np.testing.assert_allclose(vehicle.positions, np.concatenate(merged), atol=1e-5)
    lo, hi = vehicle.bounds
    np.testing.assert_allclose(lo, vehicle.positions.min(axis=0), atol=1e-6)
    np.testing.assert_allclose(hi, vehicle.positions.max(axis=0), atol=1e-6)
    # The car stands on the ground and is about as long as its attribute says.
    assert abs(lo[1]) < 0.05
    assert abs((hi[2] - lo[2]) - vehicle.values["length"]) < 0.3 * vehicle.values["length"]
    # The same triangles merged as per part: the first part's triangles come first.
    first = parts[0]
    np.testing.assert_array_equal(vehicle.indices[:len(first.indices)], first.indices)


def test_arrays_are_read_only_and_outlive_the_vehicle(hatchback):
    vehicle = hatchback.generate(seed=4)
    positions = vehicle.positions
    part_positions = vehicle.parts[0].positions
    expected = positions.copy()
    with pytest.raises(ValueError):
        positions[0, 0] = 1.0
    with pytest.raises(ValueError):
        part_positions[0, 0] = 1.0
    del vehicle
    hatchback.generate(seed=5)  # would reuse freed memory if the views did not keep it alive
    np.testing.assert_array_equal(positions, expected)


def test_write_writes_what_mcl_gen_writes(tmp_path, mcl_gen, hatchback):
    vehicle = hatchback.generate(seed=6, randomize=True)
    for extension in ("glb", "gltf", "obj"):
        mine, theirs = tmp_path / ("mine." + extension), tmp_path / ("theirs." + extension)
        vehicle.write(str(mine))
        assert mcl_gen(HATCHBACK, "--seed", 6, "--randomize", "-o", theirs).returncode == 0
        if extension == "obj":  # each names its own material library, which is the same
            assert mine.read_bytes().replace(b"mtllib mine.mtl", b"mtllib theirs.mtl") == theirs.read_bytes()
            assert (tmp_path / "mine.mtl").read_bytes() == (tmp_path / "theirs.mtl").read_bytes()
        else:
            assert mine.read_bytes() == theirs.read_bytes(), extension
    assert (tmp_path / "mine.glb").read_bytes() == vehicle.glb


def test_write_errors_raise_write_error(tmp_path, hatchback):
    vehicle = hatchback.generate()
    with pytest.raises(mcl.WriteError, match="must end in .glb, .gltf or .obj"):
        vehicle.write(str(tmp_path / "car.png"))
    with pytest.raises(mcl.WriteError) as missing:
        vehicle.write(str(tmp_path / "no" / "such" / "folder" / "car.glb"))
    assert isinstance(missing.value, OSError) and isinstance(missing.value, mcl.MclError)


def test_bad_attribute_values_raise_with_code_and_place(hatchback):
    with pytest.raises(mcl.AttributeValueError) as unknown:
        hatchback.generate(values={"seatz": 3})
    assert unknown.value.code == "MCL201" and "seats" in str(unknown.value)  # did you mean
    with pytest.raises(mcl.AttributeValueError) as outside:
        hatchback.generate(values={"seats": 9})
    error = outside.value
    assert error.code == "MCL201" and error.file == HATCHBACK
    seats = next(a for a in hatchback.attributes if a.name == "seats")
    assert error.line == seats.line
    assert isinstance(error, mcl.GenerationError) and isinstance(error, ValueError)
    with pytest.raises(mcl.AttributeValueError, match="not whole|whole"):
        hatchback.generate(values={"seats": 2.5})
    with pytest.raises(mcl.AttributeValueError, match="is not a number, true or false"):
        hatchback.generate(values={"seats": "three"})
    with pytest.raises(mcl.AttributeValueError):
        hatchback.generate(values={"power": float("nan")})
    with pytest.raises(TypeError, match="expected bool, int, float or str"):
        hatchback.generate(values={"seats": [3]})
    with pytest.raises(TypeError, match="expected a dict"):
        hatchback.generate(values=[("seats", 3)])
    with pytest.raises(TypeError, match="names must be str"):
        hatchback.generate(values={3: 3})


@pytest.mark.parametrize("values, code", [({"n": 100}, "MCL202"), ({"copies": 100000}, "MCL203")])
def test_generation_errors_raise_generation_error(mcl_gen, tmp_path, values, code):
    program = mcl.load(LIMITS)
    with pytest.raises(mcl.GenerationError) as failed:
        program.generate(values=values)
    assert failed.value.code == code and not isinstance(failed.value, mcl.AttributeValueError)
    assert failed.value.file == LIMITS and failed.value.line is not None
    assert code in str(failed.value)
    name, value = next(iter(values.items()))
    tool = mcl_gen(LIMITS, "--set", "%s=%s" % (name, value), "-o", tmp_path / "x.glb")
    assert tool.returncode == 1 and code in tool.stderr.decode()


def test_threads_generate_at_once_and_agree(hatchback):
    seeds = list(range(20, 36))
    expected = {s: hatchback.generate(seed=s, randomize=True).glb for s in seeds}
    found = {}

    def work(mine):
        for s in mine:
            found[s] = hatchback.generate(seed=s, randomize=True).glb

    threads = [threading.Thread(target=work, args=(seeds[i::4],)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert found == expected


def test_generation_releases_the_gil():
    # One long generation (8 000 containers) while another Python thread wakes every millisecond:
    # with the GIL held for the whole call, that thread could not run until the call returned.
    program = mcl.load(LIMITS)
    stop = threading.Event()
    gaps = []

    def keep_time():
        last = time.perf_counter()
        while not stop.wait(0.001):
            now = time.perf_counter()
            gaps.append(now - last)
            last = now

    ticker = threading.Thread(target=keep_time)
    ticker.start()
    time.sleep(0.02)
    gaps.clear()
    started = time.perf_counter()
    program.generate(values={"copies": 8000})
    duration = time.perf_counter() - started
    stop.set()
    ticker.join()
    assert duration > 0.05, "the generation must be long enough to tell"
    assert len(gaps) > 3 and max(gaps) < duration / 2, (max(gaps), duration)


def test_the_benchmark_loop_runs_the_same_generation(hatchback):
    wall, cpu = mcl._benchmark_cpp(HATCHBACK, [1, 2, 3])
    assert wall > 0 and cpu > 0
    with pytest.raises(mcl.ProgramError):
        mcl._benchmark_cpp(os.path.join(FIXTURES, "broken.mcl"), [1])


def test_values_are_those_of_the_batch_manifest(tmp_path, mcl_gen):
    assert mcl_gen(HATCHBACK, "--count", 3, "--seed", 40, "--randomize", "--out-dir", tmp_path).returncode == 0
    program = mcl.load(HATCHBACK)
    for line in open(tmp_path / "manifest.jsonl"):
        entry = json.loads(line)
        vehicle = program.generate(seed=entry["seed"], randomize=True)
        assert vehicle.values == entry["values"]
        assert vehicle.triangle_count == entry["triangles"]
        np.testing.assert_allclose(vehicle.bounds[0], entry["bounds"]["min"], rtol=0, atol=0)
        np.testing.assert_allclose(vehicle.bounds[1], entry["bounds"]["max"], rtol=0, atol=0)
        assert (tmp_path / entry["file"]).read_bytes() == vehicle.glb


def test_values_none_and_empty_are_the_defaults(hatchback):
    defaults = hatchback.generate(seed=1).glb
    assert hatchback.generate(seed=1, values=None).glb == defaults
    assert hatchback.generate(seed=1, values={}).glb == defaults
    assert hatchback.generate(seed=1, values={"seats": 3}).glb != defaults


def test_a_vehicle_without_geometry_has_empty_arrays_and_no_bounds(tmp_path, mcl_gen):
    text = "start Car;\nCar -> container(0.5, 1, 1, Left, Box);\nBox -> 1 < 0 ? container(Car);\n"
    program = mcl.load_text(text, tmp_path / "empty.mcl")
    assert program.may_generate and {d.severity for d in program.diagnostics} == {"warning"}
    vehicle = program.generate()
    assert vehicle.bounds is None and vehicle.parts == [] and vehicle.triangle_count == 0
    assert vehicle.positions.shape == (0, 3) and vehicle.colors.shape == (0, 4) and vehicle.indices.shape == (0, 3)
    (tmp_path / "empty.mcl").write_text(text)
    assert mcl_gen(tmp_path / "empty.mcl", "-o", tmp_path / "empty.glb").returncode == 0
    assert vehicle.glb == (tmp_path / "empty.glb").read_bytes()


def test_limits_are_those_of_mcl_gen(tmp_path, mcl_gen):
    program = mcl.load(LIMITS)
    with pytest.raises(mcl.GenerationError) as deep:
        program.generate(values={"n": 100})
    assert "64" in str(deep.value)
    raised = program.generate(values={"n": 100}, max_depth=128)
    assert mcl_gen(LIMITS, "--set", "n=100", "--max-depth", 128, "-o", tmp_path / "deep.glb").returncode == 0
    assert raised.glb == (tmp_path / "deep.glb").read_bytes()
    with pytest.raises(mcl.GenerationError) as containers:
        program.generate(max_containers=3)
    assert containers.value.code == "MCL203"
    with pytest.raises(mcl.GenerationError) as triangles:
        program.generate(max_triangles=10)
    assert triangles.value.code == "MCL204"
