"""mcl-gen --count N --shard I/K: K shards together are exactly one run, file for file and line for
line, whichever scheduler runs them (here: one after another, and GNU parallel)."""
import glob
import json
import os
import re
import shutil
import subprocess

import pytest

SOURCE_DIR = os.environ.get("MCL_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
RANDOM = os.path.join(SOURCE_DIR, "tests", "generator", "fixtures", "random.mcl")
LIMITS = os.path.join(SOURCE_DIR, "tests", "generator", "fixtures", "limits.mcl")
HATCHBACK = os.path.join(SOURCE_DIR, "examples", "hatchback", "hatchback.mcl")


def mcl_gen(*arguments):
    executable = os.environ.get("MCL_GEN")
    if not executable:
        pytest.fail("MCL_GEN is not set; run the tests through ctest (tests/batch/CMakeLists.txt)")
    return subprocess.run([executable, *map(str, arguments)], capture_output=True, text=True)


def files_of(folder):
    """{name: bytes} of the vehicles in `folder`."""
    return {os.path.basename(p): open(p, "rb").read() for p in glob.glob(os.path.join(folder, "*.glb"))}


def manifest_of(folder, count):
    """The shards' manifests in `folder`, concatenated in the order their names sort."""
    names = sorted(glob.glob(os.path.join(folder, "manifest-*-of-%d.jsonl" % count)))
    assert len(names) == count
    return "".join(open(n).read() for n in names)


def one_run(tmp_path, source, count, *options):
    folder = tmp_path / "whole"
    result = mcl_gen(source, "--count", count, "--seed", 100, "--randomize", *options, "--out-dir", folder)
    assert result.returncode == 0, result.stderr
    return folder


@pytest.mark.parametrize("source, count, shards", [
    (RANDOM, 10, 3),   # uneven: 3, 3, 4
    (RANDOM, 12, 4),   # even
    (RANDOM, 7, 7),    # one vehicle each
    (RANDOM, 3, 5),    # more shards than vehicles: some are empty
    (RANDOM, 1, 4),
    (HATCHBACK, 6, 4),
])
def test_the_union_of_the_shards_is_one_run(tmp_path, source, count, shards):
    whole = one_run(tmp_path, source, count)
    together = tmp_path / "shards"
    sizes = []
    for index in range(shards):
        before = len(files_of(together)) if together.exists() else 0
        result = mcl_gen(source, "--count", count, "--seed", 100, "--randomize", "--jobs", 2,
                         "--shard", "%d/%d" % (index, shards), "--out-dir", together)
        assert result.returncode == 0, result.stderr
        sizes.append(len(files_of(together)) - before)
    assert sum(sizes) == count and max(sizes) - min(sizes) <= 1
    assert files_of(together) == files_of(whole)
    assert manifest_of(together, shards) == open(whole / "manifest.jsonl").read()


def test_blocks_are_contiguous_and_named_to_sort(tmp_path):
    folder = tmp_path / "out"
    for index in (0, 3, 11):
        assert mcl_gen(RANDOM, "--count", 24, "--shard", "%d/12" % index, "--out-dir", folder).returncode == 0
    # Block I of K holds vehicles floor(I*N/K) .. floor((I+1)*N/K) - 1: shard 3 of 12 over 24 is 6 and 7.
    seeds = [json.loads(line)["seed"] for line in open(folder / "manifest-03-of-12.jsonl")]
    assert seeds == [6, 7]
    assert [json.loads(line)["seed"] for line in open(folder / "manifest-00-of-12.jsonl")] == [0, 1]
    assert [json.loads(line)["seed"] for line in open(folder / "manifest-11-of-12.jsonl")] == [22, 23]
    assert sorted(files_of(folder)) == sorted("random-%d.glb" % s for s in (0, 1, 6, 7, 22, 23))


def test_manifest_lines_describe_each_vehicle(tmp_path):
    folder = one_run(tmp_path, HATCHBACK, 3)
    attributes = json.loads(mcl_gen(HATCHBACK, "--attrs", "--json").stdout)["attributes"]
    lines = [json.loads(line) for line in open(folder / "manifest.jsonl")]
    assert [line["seed"] for line in lines] == [100, 101, 102]
    for line in lines:
        assert list(line) == ["file", "seed", "values", "triangles", "materials", "bounds"]
        assert os.path.getsize(folder / line["file"]) > 0
        assert list(line["values"]) == [a["name"] for a in attributes]
        for a in attributes:
            value = line["values"][a["name"]]
            assert type(value) is type(a["default"]) or (a["type"] == "float" and isinstance(value, float))
            if "min" in a:
                assert a["min"] <= value <= a["max"]
        assert line["triangles"] > 0
        lo, hi = line["bounds"]["min"], line["bounds"]["max"]
        assert all(l < h for l, h in zip(lo, hi))
        assert abs((hi[2] - lo[2]) - line["values"]["length"]) < 0.3 * line["values"]["length"]
    assert lines[0]["values"] != lines[1]["values"]
    # Attributes set on the command line are the values listed.
    folder2 = tmp_path / "set"
    assert mcl_gen(HATCHBACK, "--count", 1, "--set", "seats=3", "--out-dir", folder2).returncode == 0
    assert json.loads(open(folder2 / "manifest.jsonl").readline())["values"]["seats"] == 3


def test_manifest_options(tmp_path):
    custom = tmp_path / "elsewhere" / "list.jsonl"
    custom.parent.mkdir()
    assert mcl_gen(RANDOM, "--count", 2, "--out-dir", tmp_path / "a", "--manifest", custom).returncode == 0
    assert len(open(custom).readlines()) == 2 and not (tmp_path / "a" / "manifest.jsonl").exists()
    assert mcl_gen(RANDOM, "--count", 2, "--out-dir", tmp_path / "b", "--no-manifest").returncode == 0
    assert sorted(os.listdir(tmp_path / "b")) == ["random-0.glb", "random-1.glb"]
    assert mcl_gen(RANDOM, "--count", 2, "--dry-run", "--out-dir", tmp_path / "c").returncode == 0
    assert not (tmp_path / "c").exists()


def test_an_empty_shard_succeeds_with_an_empty_manifest(tmp_path):
    # 2 vehicles in 4 blocks: floor(I*2/4) gives the edges 0 0 1 1 2, so blocks 0 and 2 are empty.
    result = mcl_gen(RANDOM, "--count", 2, "--shard", "2/4", "--out-dir", tmp_path)
    assert result.returncode == 0, result.stderr
    assert open(tmp_path / "manifest-2-of-4.jsonl").read() == ""
    assert files_of(tmp_path) == {}
    assert "shard 2/4: vehicles 1 to 1 of 2" in result.stderr


def test_failed_vehicles_are_listed_with_their_error(tmp_path):
    result = mcl_gen(LIMITS, "--count", 2, "--set", "copies=100000", "--out-dir", tmp_path)
    assert result.returncode == 1 and "MCL203" in result.stderr
    lines = [json.loads(line) for line in open(tmp_path / "manifest.jsonl")]
    assert [(line["file"], line["seed"], line["error"]["code"]) for line in lines] == [(None, 0, "MCL203"), (None, 1, "MCL203")]
    assert "containers" in lines[0]["error"]["message"]


@pytest.mark.parametrize("arguments, message", [
    (["--count", 4, "--shard", "4/4"], "needs 0 <= I < K"),
    (["--count", 4, "--shard", "0/0"], "needs 0 <= I < K"),
    (["--count", 4, "--shard", "1"], "--shard expects I/K"),
    (["--count", 4, "--shard", "-1/4"], "--shard expects I/K"),
    (["--count", 4, "--shard", "a/b"], "--shard expects I/K"),
    (["--count", 4, "--shard", "1/4/2"], "--shard expects I/K"),
    (["--count", 4, "--shard", "0/99999999999"], "needs 0 <= I < K"),
    (["--shard", "0/4"], "--shard needs --count N"),
    (["--manifest", "m.jsonl"], "--manifest needs --count N"),
    (["--no-manifest"], "--no-manifest needs --count N"),
])
def test_bad_shards_are_usage_errors(tmp_path, arguments, message):
    result = mcl_gen(RANDOM, *arguments, "--out-dir", tmp_path)
    assert result.returncode == 2
    assert message in result.stderr
    assert os.listdir(tmp_path) == []


def test_gnu_parallel_runs_the_shards(tmp_path):
    parallel = shutil.which("parallel")
    if not parallel:
        pytest.fail("GNU parallel is not installed (scripts/setup.sh installs the Debian package 'parallel')")
    whole = one_run(tmp_path, RANDOM, 20)
    folder = tmp_path / "parallel"
    # The one-liner of docs/batch.md.
    command = [parallel, "--will-cite", "--halt", "now,fail=1", "-j", "2", os.environ["MCL_GEN"], RANDOM,
               "--count", "20", "--seed", "100", "--randomize", "--jobs", "1", "--shard", "{}/5",
               "--out-dir", str(folder), ":::", "0", "1", "2", "3", "4"]
    result = subprocess.run(command, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert files_of(folder) == files_of(whole)
    assert manifest_of(folder, 5) == open(whole / "manifest.jsonl").read()


def doc_block(heading, language):
    text = open(os.path.join(SOURCE_DIR, "docs", "batch.md")).read()
    section = text[text.index(heading):]
    return re.search(r"```%s\n(.*?)```" % language, section, re.S).group(1)


def tool_path():
    return os.path.dirname(os.environ["MCL_GEN"]) + os.pathsep + os.environ.get("PATH", "")


def test_the_slurm_job_file_of_the_docs_makes_the_batch(tmp_path):
    script = tmp_path / "mcl-dataset.sbatch"
    script.write_text(doc_block("## Slurm", "bash"))
    shards = int(re.search(r"--array=0-(\d+)", script.read_text()).group(1)) + 1
    assert re.search(r"SHARDS=\$\{SHARDS:-%d\}" % shards, script.read_text()), "SHARDS must match --array"
    whole = tmp_path / "whole"
    assert mcl_gen(RANDOM, "--count", 9, "--seed", 0, "--randomize", "--out-dir", whole).returncode == 0
    out = tmp_path / "out"
    for index in range(4):  # what Slurm sets in each array task, with a small K for the test
        env = dict(os.environ, PATH=tool_path(), SLURM_ARRAY_TASK_ID=str(index), SLURM_CPUS_PER_TASK="2",
                   SHARDS="4", N="9", RULES=RANDOM, OUT=str(out))
        result = subprocess.run(["bash", str(script)], env=env, capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
    assert files_of(out) == files_of(whole)
    assert manifest_of(out, 4) == open(whole / "manifest.jsonl").read()


def test_the_kubernetes_job_file_of_the_docs_makes_the_batch(tmp_path):
    import yaml  # python3-yaml (scripts/setup.sh)
    job = yaml.safe_load(doc_block("## Kubernetes", "yaml"))
    assert job["kind"] == "Job" and job["spec"]["completionMode"] == "Indexed"
    container = job["spec"]["template"]["spec"]["containers"][0]
    env = {e["name"]: e["value"] for e in container["env"]}
    assert int(env["SHARDS"]) == job["spec"]["completions"], "SHARDS must equal completions"
    whole = tmp_path / "whole"
    assert mcl_gen(RANDOM, "--count", 7, "--seed", 0, "--randomize", "--out-dir", whole).returncode == 0
    out = tmp_path / "out"
    for index in range(3):  # what Kubernetes sets in each pod, with a small K for the test
        pod = dict(os.environ)
        pod.update(env)
        pod.update(PATH=tool_path(), JOB_COMPLETION_INDEX=str(index), SHARDS="3", N="7", RULES=RANDOM, OUT=str(out))
        result = subprocess.run(container["command"] + container["args"], env=pod, capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
    assert files_of(out) == files_of(whole)
    assert manifest_of(out, 3) == open(whole / "manifest.jsonl").read()
