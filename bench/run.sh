#!/usr/bin/env bash
# Builds the benchmarks (Release, build-release/), runs every bench/bench_*.cpp program with
# repetitions, keeps their JSON and console output in build-release/bench-results/, and writes
# docs/performance.md: each speed and memory target of the design against the figure measured,
# the baseline measured in the same run, and the machine.
#   bench/run.sh                  all benchmarks, 5 repetitions
#   BENCH_REPETITIONS=3 bench/run.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build=${MCL_BENCH_BUILD_DIR:-$root/build-release}
repetitions=${BENCH_REPETITIONS:-5}
results=$build/bench-results

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMCL_BUILD_BENCH=ON >/dev/null
benches=()
for src in bench/bench_*.cpp; do benches+=("$(basename "$src" .cpp)"); done
# The cold-process benchmarks start these programs of the same build.
tools=(mcl-check mcl-part)
# The Python module, when this build has it (bench/bench_python.py).
python_module=()
cmake --build "$build" --target help | grep -q '^mcl_python:' && python_module=(mcl_python)
cmake --build "$build" -j "$(nproc)" --target "${benches[@]}" "${tools[@]}" "${python_module[@]}"

rm -rf "$results"
mkdir -p "$results"
for bench in "${benches[@]}"; do
  echo "== bench/run.sh: $bench"
  t0=$(date +%s)
  "$build/bench/$bench" --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true \
    --benchmark_out="$results/$bench.json" --benchmark_out_format=json | tee "$results/$bench.txt"
  echo "== bench/run.sh: $bench took $(($(date +%s) - t0)) s"
done

if [ ${#python_module[@]} -gt 0 ]; then
  echo "== bench/run.sh: bench_python"
  # The interpreter the module was built for (FindPython3 keeps it in _Python3_EXECUTABLE).
  python=$(sed -n 's/^_\{0,1\}Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt" | tail -1)
  PYTHONPATH="$build/python" "${python:-python3}" "$root/bench/bench_python.py" --repetitions "$repetitions" \
    --json "$results/bench_python.json" | tee "$results/bench_python.txt"
fi

python3 - "$results" "$repetitions" > "$results/performance.md" <<'PY'
# Reads the JSON and console output of the benchmarks and prints docs/performance.md.
import json, os, re, subprocess, sys, datetime, statistics

results, repetitions = sys.argv[1], sys.argv[2]

def load(bench):
    path = os.path.join(results, bench + ".json")
    if not os.path.exists(path):
        return None, ""
    with open(path) as f:
        data = json.load(f)
    text_path = os.path.join(results, bench + ".txt")
    text = open(text_path).read() if os.path.exists(text_path) else ""
    return data, text

def aggregate(data, run_name, what="median"):
    """The aggregate row (median, mean, stddev, cv) of one benchmark, or None."""
    if not data:
        return None
    for b in data["benchmarks"]:
        name = b.get("run_name", "")
        # Iteration counts and manual time add suffixes: "ColdCheck/Medium/iterations:30/manual_time".
        if (name == run_name or name.startswith(run_name + "/iterations:") or name.startswith(run_name + "/manual_time")
                or name.startswith(run_name + "/real_time") or name.startswith(run_name + "/min_time:")) \
                and b.get("aggregate_name") == what:
            return b
    return None

def stat(data, run_name, field):
    """(median, spread text) of a time or counter field of `run_name`."""
    med = aggregate(data, run_name, "median")
    if not med or field not in med:
        return None, ""
    cv = aggregate(data, run_name, "cv")
    sd = aggregate(data, run_name, "stddev")
    spread = ""
    if cv and field in cv:
        spread = "cv %.1f %%" % (100 * cv[field])
    elif sd and field in sd and med[field]:
        spread = "cv %.1f %%" % (100 * sd[field] / med[field])
    return med[field], spread

def unit(data, run_name):
    med = aggregate(data, run_name, "median")
    return med.get("time_unit", "ns") if med else "ns"

def fmt(v, digits=2):
    if v is None:
        return "n/a"
    if abs(v) >= 100:
        return "%.0f" % v
    return ("%." + str(digits) + "f") % v

def verdict(ok):
    return "n/a" if ok is None else ("met" if ok else "**not met**")

rows = []
notes = []
def row(target, measured, spread, baseline_name, baseline, ratio, ok):
    rows.append("| %s | %s | %s | %s | %s | %s | %s |" % (target, measured, spread or "", baseline_name, baseline, ratio, verdict(ok)))

# --- mcl-check cold process
check, _ = load("bench_check")
t, sp = stat(check, "ColdCheck/Medium", "real_time")
b, bsp = stat(check, "ColdStart/True", "real_time")
peak, _ = stat(check, "ColdCheck/Medium", "peak_MB")
row("Check a 43-rule, 31-part program incl. parts, fresh process: < 20 ms", fmt(t) + " ms", sp,
    "start of `/bin/true`", fmt(b, 3) + " ms", fmt(t / b, 1) + "×" if t and b else "n/a", t < 20 if t else None)
t1, t1sp = stat(check, "ColdCheck/OneJob", "real_time")
if t1:
    row("… the same with `--jobs 1` (parts read on one core)", fmt(t1) + " ms", t1sp, "start of `/bin/true`",
        fmt(b, 3) + " ms", fmt(t1 / b, 1) + "×" if b else "n/a", None)
tc, tcsp = stat(check, "ColdCheck/Cached", "real_time")
if tc:
    row("… the same with mcl-check's part metadata cache warm (second run)", fmt(tc) + " ms", tcsp, "start of `/bin/true`",
        fmt(b, 3) + " ms", fmt(tc / b, 1) + "×" if b else "n/a", tc < 20)
row("… peak memory of that process: < 30 MB", fmt(peak, 1) + " MB", "", "", "", "", peak < 30 if peak else None)
tg, tgsp = stat(check, "ColdCheck/MediumGltf", "real_time")
peakg, _ = stat(check, "ColdCheck/MediumGltf", "peak_MB")
if tg:
    row("The same program with the 31 parts as glTF (.glb), fresh process: < 10 ms", fmt(tg) + " ms", tgsp,
        "the same over .dae parts", fmt(t) + " ms", fmt(t / tg, 1) + "× faster" if t else "n/a", tg < 10)
    row("… peak memory of that process: < 10 MB", fmt(peakg, 1) + " MB", "", "", "", "", peakg < 10 if peakg else None)
# Files per second over 100 generated rule files, one job and all cores, against reading them.
def jobs_of(name):  # "Files/jobs/2" or "Files/jobs/2/real_time"
    parts = name.split("/")
    return int(parts[2]) if len(parts) > 2 and parts[2].isdigit() else 0
rates = sorted(((b["run_name"], b.get("files_per_s")) for b in (check or {}).get("benchmarks", [])
                if b.get("run_name", "").startswith("Files/jobs") and b.get("aggregate_name") == "median"),
               key=lambda nr: jobs_of(nr[0]))
read_rate, _ = stat(check, "ReadFiles", "files_per_s")
for name, rate in rates:
    jobs = jobs_of(name)
    row("Check 100 generated rule files in one process, %d job%s: files per second" % (jobs, "" if jobs == 1 else "s"),
        fmt(rate) + " files/s" if rate else "n/a", "", "reading the same files", fmt(read_rate) + " files/s" if read_rate else "",
        "%.1f× slower" % (read_rate / rate) if rate and read_rate else "", None)

# --- generator
gen, gen_text = load("bench_generate")
v, vsp = stat(gen, "BM_GenerateGlb/real_time/threads:1", "vehicles/s")
m, msp = stat(gen, "BM_MemcpyOutput", "files/s")
row("Generate the example car (+ write .glb), one core: ≥ 1 000 vehicles/s", fmt(v) + " vehicles/s", vsp,
    "memcpy of the output bytes", fmt(m) + " files/s", "%.1f× slower" % (m / v) if v and m else "n/a", v >= 1000 if v else None)
v2, v2sp = stat(gen, "BM_GenerateGlb/real_time/threads:2", "vehicles/s")
if v2:
    row("… two threads (all cores of this machine)", fmt(v2) + " vehicles/s", v2sp, "one thread", fmt(v) + " vehicles/s",
        "%.2f×" % (v2 / v) if v else "n/a", None)
lod = re.search(r"LOD chain of 3 levels .*?: ([\d.]+) us per vehicle against ([\d.]+) us plain, CPU time; "
                r"ratio ([\d.]+)x \(median of (\d+) rounds of (\d+) vehicles, cv ([\d.]+) %", gen_text)
if lod:
    chain_us, plain_us, ratio, rounds, count, cv = lod.groups()
    row("A LOD chain of 3 levels (`--lod 3`, generate + simplify + write): ≤ 3× a plain generation",
        "%s µs/vehicle" % fmt(float(chain_us), 1), "CPU time, median of %s rounds of %s; cv %s %%" % (rounds, count, cv),
        "plain generation in the same rounds", "%s µs/vehicle" % fmt(float(plain_us), 1), "%s×" % ratio,
        float(ratio) <= 3.0)
wear = re.search(r"wear: +([\d.]+) vehicles/s per CPU second at wear 0, +([\d.]+) at wear 1: wear costs ([\d.]+)x", gen_text)
if wear:
    plain_rate, worn_rate, ratio = wear.groups()
    row("Procedural wear (`--set wear=1`, generate + write): ≤ 2× a plain generation",
        "%s vehicles/s" % fmt(float(worn_rate)), "per CPU second", "the same vehicles at wear 0",
        "%s vehicles/s" % fmt(float(plain_rate)), "%s×" % ratio, float(ratio) <= 2.0)
mem = re.search(r"peak RSS after 100 vehicles: ([\d.]+) MB, after 10000: ([\d.]+) MB \(ratio ([\d.]+)", gen_text)
if mem:
    a, z, r = map(float, mem.groups())
    row("Memory flat: peak after 10 000 vehicles within 10 % of peak after 100", "%.1f MB" % z, "one run",
        "peak after 100", "%.1f MB" % a, "%.3f" % r, r <= 1.10)
else:
    row("Memory flat: peak after 10 000 vehicles within 10 % of peak after 100", "n/a", "", "", "", "", None)

# --- the Python module against the C++ library, one process (bench/bench_python.py)
py_path = os.path.join(results, "bench_python.json")
if os.path.exists(py_path):
    with open(py_path) as f:
        pyb = json.load(f)
    row("Generate through the Python module (generate + .glb bytes): ≤ 1.2× the C++ library's time per vehicle",
        "%.1f µs/vehicle" % pyb["python_us_per_vehicle"], "CPU time, median of %d; wall ratio %.2f×" % (
            pyb["repetitions"], pyb["wall_ratio"]),
        "the C++ library in the same process", "%.1f µs/vehicle" % pyb["cpp_us_per_vehicle"],
        "%.2f×" % pyb["ratio"], pyb["ratio"] <= 1.2)
else:
    row("Generate through the Python module: ≤ 1.2× the C++ library's time per vehicle", "n/a (no module built)",
        "", "", "", "", None)

# --- embedding: the C API against the C++ library, alternating batches of the same vehicles
_, embed_text = load("bench_embed")
em = re.search(r"C API / C\+\+ per vehicle: result handle ([\d.]+)x, caller buffer ([\d.]+)x", embed_text)
et = re.search(r"C\+\+ library: ([\d.]+) us per vehicle; C API result handle: ([\d.]+) us; C API caller buffer: ([\d.]+) us",
               embed_text)
if em and et:
    r_result, r_buffer = map(float, em.groups())
    cpp_us, result_us, buffer_us = map(float, et.groups())
    row("Generate through the C API (result handle per vehicle, + .glb): ≤ 1.2× the C++ library", "%.1f µs" % result_us,
        "one run", "the C++ library, same vehicles", "%.1f µs" % cpp_us, "%.3f×" % r_result, r_result <= 1.2)
    row("… into a caller-owned buffer (mcl_program_generate_glb)", "%.1f µs" % buffer_us, "one run",
        "the C++ library, same vehicles", "%.1f µs" % cpp_us, "%.3f×" % r_buffer, r_buffer <= 1.2)
else:
    row("Generate through the C API: ≤ 1.2× the C++ library", "n/a", "", "", "", "", None)

# --- COLLADA
col, col_text = load("bench_collada_load")
if col:
    names = sorted({b["run_name"].split("/")[1] for b in col["benchmarks"] if b["run_name"].startswith("Load/")})
    total_load = total_assimp = total_proc = 0.0
    per_file = []
    for n in names:
        load_t, _ = stat(col, "Load/" + n, "cpu_time")
        proc_t, _ = stat(col, "McLPartProcess/" + n, "real_time")
        asm_t, _ = stat(col, "AssimpInfo/" + n, "real_time")
        if load_t and asm_t:
            total_load += load_t
            total_assimp += asm_t
            total_proc += proc_t or 0
            per_file.append("| `%s` | %s | %s | %s | %s | %s |" % (n, fmt(load_t, 3), fmt(proc_t, 3), fmt(asm_t, 3),
                                                               fmt(asm_t / load_t, 1) + "×",
                                                               fmt(asm_t / proc_t, 1) + "×" if proc_t else "n/a"))
    if total_load:
        row("Load COLLADA parts ≥ 5× faster than assimp (in process, CPU time, sum over %d files)" % len(per_file),
            fmt(total_load, 2) + " ms", "", "`assimp info` (process)", fmt(total_assimp, 1) + " ms",
            "%.1f×" % (total_assimp / total_load), total_assimp / total_load >= 5)
        row("… as a fresh process (`mcl-part --json` vs `assimp info`)", fmt(total_proc, 1) + " ms", "",
            "`assimp info`", fmt(total_assimp, 1) + " ms", "%.1f×" % (total_assimp / total_proc) if total_proc else "n/a",
            total_assimp / total_proc >= 5 if total_proc else None)
        notes.append("### COLLADA files (medians, ms; processes: the child's CPU time)\n\n"
                     "| file | loadColladaFile | mcl-part process | assimp info | assimp ÷ in-process | assimp ÷ mcl-part |\n"
                     "|---|---|---|---|---|---|\n" + "\n".join(per_file))
else:
    row("Load COLLADA parts ≥ 5× faster than assimp", "n/a", "", "", "", "", None)

# --- glTF parts: the bundled parts as .glb against the same parts as .dae, and against assimp
gl, _ = load("bench_gltf_load")
if gl:
    names = sorted({b["run_name"].split("/")[1] for b in gl["benchmarks"] if b["run_name"].startswith("LoadGlb/")})
    sums = {"glb": 0.0, "dae": 0.0, "proc": 0.0, "assimp": 0.0}
    per_part = []
    for n in names:
        glb_t, _ = stat(gl, "LoadGlb/" + n, "cpu_time")
        dae_t, _ = stat(gl, "LoadDae/" + n, "cpu_time")
        proc_t, _ = stat(gl, "McLPartProcess/" + n, "real_time")
        asm_t, _ = stat(gl, "AssimpInfo/" + n, "real_time")
        if glb_t and dae_t and proc_t and asm_t:
            sums["glb"] += glb_t; sums["dae"] += dae_t; sums["proc"] += proc_t; sums["assimp"] += asm_t
            per_part.append("| `%s` | %s | %s | %s | %s | %s | %s |" % (
                n, fmt(glb_t, 1), fmt(dae_t, 1), fmt(dae_t / glb_t, 1) + "×", fmt(proc_t, 2), fmt(asm_t, 2),
                fmt(asm_t / proc_t, 1) + "×"))
    if per_part:
        gu = unit(gl, "LoadGlb/" + names[0])
        to_ms = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}.get(gu, 1.0)
        row("Load glTF parts ≥ 5× faster than assimp (the bundled .glb in process, CPU time, sum over %d parts)" % len(per_part),
            fmt(sums["glb"] * to_ms, 2) + " ms", "", "`assimp info` on the same .glb (process)", fmt(sums["assimp"], 1) + " ms",
            "%.1f×" % (sums["assimp"] / (sums["glb"] * to_ms)), sums["assimp"] / (sums["glb"] * to_ms) >= 5)
        row("… as a fresh process (`mcl-part --json` vs `assimp info`)", fmt(sums["proc"], 1) + " ms", "",
            "`assimp info`", fmt(sums["assimp"], 1) + " ms", "%.1f×" % (sums["assimp"] / sums["proc"]),
            sums["assimp"] / sums["proc"] >= 5)
        row("… the same parts as .dae in process (reported)", fmt(sums["dae"] * to_ms, 2) + " ms", "",
            "the .glb in process", fmt(sums["glb"] * to_ms, 2) + " ms", "%.1f× slower" % (sums["dae"] / sums["glb"]), None)
        under = sum(1 for line in per_part if float(line.split("|")[7].strip().rstrip("×")) < 5)
        notes.append("### glTF parts (medians; in process in %s, processes in ms: the child's CPU time)\n\n"
                     "The ≥ 5× targets are read over the parts together, the sum of the per-file times: a process "
                     "on a small part takes 1–3 ms, most of it the system starting and ending it, and a single "
                     "part's ratio swings with the load of the host. As processes, %d of the %d parts are under "
                     "5× in this run.\n\n" % (gu, under, len(per_part)) +
                     "| part | loadGltfFile .glb | loadColladaFile .dae | .dae ÷ .glb | mcl-part .glb | assimp info .glb "
                     "| assimp ÷ mcl-part |\n|---|---|---|---|---|---|---|\n" + "\n".join(per_part))

# --- front end: language server figures (proxy) and linear scaling
fe, _ = load("bench_frontend")
pa1k, pa1ksp = stat(fe, "BM_ParseAnalyze/1000", "real_time")
lex1k, _ = stat(fe, "BM_Lex/1000", "real_time")
re10k, re10ksp = stat(fe, "BM_Reanalyze/10000", "real_time")
pa10k, pa10ksp = stat(fe, "BM_ParseAnalyze/10000", "real_time")
paf10k, paf10ksp = stat(fe, "BM_ParseAnalyzeFree/10000", "real_time")
lex10k, _ = stat(fe, "BM_Lex/10000", "real_time")
parse10k, parse10ksp = stat(fe, "BM_Parse/10000", "real_time")
antlr10k, _ = stat(fe, "BM_ParseAntlrOnly/10000", "real_time")
u = unit(fe, "BM_ParseAnalyze/1000")
lsp, _ = load("bench_lsp")
def lsp_stat(prefix, field):
    if not lsp:
        return None, ""
    for b in lsp["benchmarks"]:
        if b.get("run_name", "").startswith(prefix) and b.get("aggregate_name") == "median":
            return stat(lsp, b["run_name"], field)
    return None, ""
# The headline: what a user typing waits for, didChange to the answer of a hover on the edited line.
for target, prefix, limit in (
        ("Language server: a keystroke anywhere in a 20 000-rule file and its undo, didChange to the hover's answer, under 16 ms (p99)",
         "BM_KeystrokeAnywhere/20000/", 16),
        ("… the same in a 2 000-rule file (p99; reported)", "BM_KeystrokeAnywhere/2000/", None),
        ("… an attribute's default (an edit outside every rule), 20 000 rules, under 16 ms (p99)", "BM_AttributeDefaultEdit/20000/", 16)):
    p99, p99sp = lsp_stat(prefix, "p99_ms")
    p50, _ = lsp_stat(prefix, "p50_ms")
    row(target, fmt(p99, 2) + " ms" if p99 is not None else "n/a (no bench_lsp)", p99sp, "p50 of the same run",
        fmt(p50, 2) + " ms" if p50 is not None else "", "%.2f×" % (p99 / p50) if p99 and p50 else "",
        p99 <= limit if p99 is not None and limit else None)
for target, prefix, limit in (
        ("Language server: diagnostics within 10 ms of a change on a 1 000-line file (p99)", "BM_DidChangeToDiagnostics/1000/", 10),
        ("Language server: completion under 5 ms (p99, 1 000 lines)", "BM_Completion/1000/", 5),
        ("Language server: diagnostics on a 20 000-line file under one frame, 16 ms (p99)", "BM_DidChangeToDiagnostics/20000/", 16),
        ("Language server: completion under 5 ms (p99, 20 000 lines, right after a keystroke)", "BM_Completion/20000/", 5)):
    p99, p99sp = lsp_stat(prefix, "p99_ms")
    p50, _ = lsp_stat(prefix, "p50_ms")
    row(target, fmt(p99, 2) + " ms" if p99 is not None else "n/a (no bench_lsp)", p99sp, "p50 of the same run",
        fmt(p50, 2) + " ms" if p50 is not None else "", "%.2f×" % (p99 / p50) if p99 and p50 else "",
        p99 <= limit if p99 is not None else None)
for name, what in (("BM_DidChangeGraphToDiagnostics", "an edit that changes what the graph checks read (a render)"),
                   ("BM_DidChangeSyntaxErrorToDiagnostics", "a syntax error appearing and going (a parenthesis)"),
                   ("BM_DidChangeDeclarationToDiagnostics", None)):
    p99, p99sp = lsp_stat(name + "/20000/", "p99_ms")
    p50, _ = lsp_stat(name + "/20000/", "p50_ms")
    # An edit outside every rule takes the full re-analysis: reported, not held to the frame.
    label = ("… %s, 20 000 lines, under 16 ms (p99)" % what if what else
             "… an edit outside every rule (an attribute's default: full re-analysis), 20 000 lines (p99; reported)")
    row(label, fmt(p99, 2) + " ms" if p99 is not None else "n/a", p99sp, "p50 of the same run",
        fmt(p50, 2) + " ms" if p50 is not None else "", "%.2f×" % (p99 / p50) if p99 and p50 else "",
        (p99 <= 16 if p99 is not None else None) if what else None)
for lines in (1000, 20000):
    p99, p99sp = lsp_stat("BM_Hover/%d/" % lines, "p99_ms")
    p50, _ = lsp_stat("BM_Hover/%d/" % lines, "p50_ms")
    row("Language server: hover after the diagnostics of an edit, %s lines (p99; reported)" % format(lines, ",").replace(",", " "),
        fmt(p99, 2) + " ms" if p99 is not None else "n/a", p99sp, "p50 of the same run", fmt(p50, 2) + " ms" if p50 is not None else "",
        "%.2f×" % (p99 / p50) if p99 and p50 else "", None)
kib, _ = lsp_stat("BM_MemoryPerDocument/1000", "KiB_per_document")
row("Language server: heap kept per open, analysed 1 000-line document (reported)", fmt(kib / 1024, 2) + " MiB" if kib else "n/a",
    "", "", "", "", None)
row("Front end: parse + analyse a 10 000-rule program (1.9 MB), until the result is there: < 100 ms", fmt(pa10k) + " " + u,
    pa10ksp, "lexing alone", fmt(lex10k, 3) + " " + u, "%.1f×" % (pa10k / lex10k) if pa10k and lex10k else "n/a",
    pa10k < 100 if pa10k else None)
row("… the same, freeing the result included", fmt(paf10k) + " " + u, paf10ksp, "lexing alone", fmt(lex10k, 3) + " " + u,
    "%.1f×" % (paf10k / lex10k) if paf10k and lex10k else "n/a", None)
row("… parsing alone, 10 000 rules (direct parser, ANTLR for what it does not accept)", fmt(parse10k) + " " + u,
    parse10ksp, "ANTLR parser alone", fmt(antlr10k) + " " + u, "%.1f× faster" % (antlr10k / parse10k) if parse10k and antlr10k else "n/a", None)
row("… reanalysis after typing one character, 10 000 rules (reanalyze)", fmt(re10k) + " " + u, re10ksp,
    "a full parse + analysis", fmt(pa10k) + " " + u, "%.1f× faster" % (pa10k / re10k) if re10k and pa10k else "n/a", None)
row("Front end alone: parse + analyse a 1 000-rule program", fmt(pa1k) + " " + u, pa1ksp, "lexing alone",
    fmt(lex1k, 3) + " " + u, "%.1f×" % (pa1k / lex1k) if pa1k and lex1k else "n/a", None)
if pa1k and pa10k:
    r = pa10k / pa1k
    row("Checking scales linearly: 10× the rules ≤ ~11× the time (parse + analyse, 1 000 → 10 000 rules)",
        "%.1f×" % r, "", "lexing 1 000 → 10 000", "%.1f×" % (lex10k / lex1k) if lex1k else "n/a", "", r <= 11.5)

# --- machine
def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
    except Exception:
        return ""
model = sh("lscpu | sed -n 's/^Model name: *//p' | head -1") or "unknown"
cpus = sh("nproc") or "?"
load = sh("cut -d' ' -f1-3 /proc/loadavg")
mem = sh("free -g | awk '/Mem:/ {print $2}'")
date = datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC")

print("# Performance report\n")
print("Generated by `bench/run.sh` — do not edit by hand; run it again instead.\n")
print("- Machine: %s, %s logical CPUs, %s GiB memory; load average at the end of the run: %s" % (model, cpus, mem, load))
print("- Date: %s; Release build; each benchmark %s repetitions, medians shown, spread as the coefficient of "
      "variation (stddev ÷ mean) over the repetitions." % (date, repetitions))
print("- Baselines are measured in the same run (a process that does nothing, a memcpy of the output bytes, "
      "`assimp info` on the same files, lexing the same text).")
print("- The machine is shared: other builds were running, so absolute figures carry noise; the ratios against "
      "the same-run baselines are the more reliable numbers.\n")
print("## Targets (docs: ../shared/design.md, \"Speed and memory targets\")\n")
print("| target | measured (median) | spread | baseline | baseline (median) | ratio | verdict |")
print("|---|---|---|---|---|---|---|")
print("\n".join(rows))
print()
for n in notes:
    print(n)
    print()
print("## Raw output\n")
print("The JSON of every benchmark (`--benchmark_out`) and its console output are in `build-release/bench-results/`.")
print("The thesis measured 29 ms per vehicle warm (34 vehicles/s) and 248 MB to load a 43-rule program.")
PY
cp "$results/performance.md" "$root/docs/performance.md"
echo "bench/run.sh: wrote docs/performance.md"
