#!/usr/bin/env python3
"""Scene benchmark: runs scenes through `fracture run` and prints Markdown tables.

    bench/scene_benchmark.py [SCENE.yaml ...] [--fracture BIN] [--frames N] [--threads N] [--jobs N] [--keep DIR]
    bench/scene_benchmark.py --scaling SCENE.yaml [--factors 1.4 1 0.7] [--frames N]

Default scenes: every scenes/*.yaml. Each scene runs twice, with --no-render (simulation
only) and with rendering, into a scratch folder; the numbers come from each run's
run.jsonl (elements, steps, simulated time) and the wall clock of the process (meshing
and setup included, as in the paper's figures, which include graphics and file I/O).

--jobs N runs N scenes at once (each scene's two runs one after the other); with
--threads 1 and N no more than the cores, each run has a core to itself, so its wall
time is its CPU time and the whole takes about 1/N as long. Each run's CPU time is its
own process's (os.wait4), not the sum over the runs alive at once. A line on stderr
says when each run ends.

Then a profile table: each scene's share of wall time in forces, the imex viscous solve,
the fracture test, remeshing, fragment contact (broad and narrow phase), ground and
obstacle contact, and rendering, from the rendered run's stage times.

Columns: elements at the start and end, steps, element-steps per second of the
simulation-only run, and minutes of computation per simulated second for simulation
only and for simulation plus rendering, beside the paper's Table 1 figures (minutes per
simulated second on a 195 MHz R10000, graphics and I/O included) for the example the
scene stands for, if any.

--scaling runs one scene at several mesh sizes (every mesh_size in the file multiplied
by each factor; three by default), simulation only, and fits CPU minutes per simulated
second = a N^p over the element count N at the start, printing p (CPU time, since the
wall time of a run on a shared machine grows with the others' load).

Python 3 standard library only.
"""

import argparse
import concurrent.futures
import glob
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# docs/method.md section 7 (Table 1): minutes per simulated second, min / max / average.
TABLE1 = {
    "Glass slab": (75, 667, 273),
    "Wall #1": (75, 562, 399),
    "Wall #2": (75, 2317, 1098),
    "Bowl #1": (90, 120, 109),
    "Bowl #2": (82, 135, 115),
    "Bowl #3": (90, 150, 127),
    "Bowl #4": (82, 187, 156),
    "Comparison bowl": (247, 390, 347),
    '"The End"': (622, 6667, 4665),
}

# Which Table 1 example a scene stands for, by words in its name (first match wins).
ANALOGUES = [
    (r"comparison", "Comparison bowl"),
    (r"bowl.*4", "Bowl #4"),
    (r"bowl.*3", "Bowl #3"),
    (r"bowl.*2", "Bowl #2"),
    (r"bowl_edge", "Comparison bowl"),
    (r"bowl", "Bowl #1"),
    (r"wall.*(2|heavy)", "Wall #2"),
    (r"wall", "Wall #1"),
    (r"glass", "Glass slab"),
    (r"the_?end", '"The End"'),
]


def analogue(name):
    for pattern, example in ANALOGUES:
        if re.search(pattern, name, re.IGNORECASE):
            return example
    return None


def machine():
    model, cpus = "unknown CPU", str(os.cpu_count())
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "Model name":
                model = value.strip()
            elif key.strip() == "CPU(s)":
                cpus = value.strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return model, cpus


def load_average():
    try:
        return "%.2f %.2f %.2f" % os.getloadavg()
    except OSError:
        return "unknown"


def find_fracture(given):
    if given:
        if not os.access(given, os.X_OK):
            sys.exit("scene_benchmark: --fracture %s: no executable file there" % given)
        return given
    for candidate in ("build/app/fracture", "build-perf/app/fracture"):
        path = os.path.join(ROOT, candidate)
        if os.access(path, os.X_OK):
            return path
    sys.exit("scene_benchmark: no fracture binary found; pass --fracture PATH")


def read_log(path):
    header, frames, stop = None, [], None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            obj = json.loads(line)
            if header is None:
                header = obj
            elif "stopped" in obj:
                stop = obj
            else:
                frames.append(obj)
    return header, frames, stop


def run_scene(fracture, scene, out, render, frames, threads):
    cmd = [fracture]
    if threads:
        cmd += ["--threads", str(threads)]
    # --check-mesh: the mesh invariants are checked after every frame (cheap beside the
    # steps of a frame), so a table row is also a run that kept them.
    cmd += ["run", scene, "-o", out, "-q", "--check-mesh"]
    if not render:
        cmd.append("--no-render")
    if frames is not None:
        cmd += ["--frames", str(frames)]
    start = time.monotonic()
    # Output to files, not pipes: a pipe nobody reads while the run waits would fill.
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err)
        # This child's own CPU seconds (user + system), whatever else runs beside it: on a
        # loaded machine the wall time is that times the share of the cores it got.
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        stderr = err.read().decode(errors="replace")
    wall = time.monotonic() - start
    cpu = usage.ru_utime + usage.ru_stime
    print("scene_benchmark: %s (%s) ended, exit %d, %.0f s wall, %.0f s CPU" % (
        scene_name(scene), "render" if render else "sim", proc.returncode, wall, cpu), file=sys.stderr, flush=True)
    log = os.path.join(out, "run.jsonl")
    if not os.path.exists(log):
        sys.exit("scene_benchmark: %s wrote no run.jsonl (exit %d): %s" % (" ".join(cmd), proc.returncode,
                                                                          stderr.strip()))
    header, rows, stop = read_log(log)
    if not rows:
        sys.exit("scene_benchmark: %s logged no frame" % scene)
    elements_start = sum(b["elements"] for b in header["bodies"])
    element_steps, prev_steps = 0.0, 0
    for r in rows:  # elements as at each frame, times the steps that led to it
        element_steps += (r["steps"] - prev_steps) * r["elements"]
        prev_steps = r["steps"]
    last = rows[-1]
    return {
        "wall": wall,
        "cpu": cpu,
        "exit": proc.returncode,
        "stopped": stop["stopped"] if stop else None,
        "elements_start": elements_start,
        "elements_end": last["elements"],
        "steps": last["steps"],
        "time": last["time"],
        "element_steps": element_steps,
        "stages": last.get("stage_seconds", {}),
    }


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return "%.*g" % (digits, x)


def scene_name(path):
    return os.path.splitext(os.path.basename(path))[0]


def benchmark(args, fracture):
    scenes = args.scenes or sorted(glob.glob(os.path.join(ROOT, "scenes", "*.yaml")))
    model, cpus = machine()
    print("Machine: %s, %s CPUs; load average before: %s; binary: %s%s\n" %
          (model, cpus, load_average(), os.path.relpath(fracture, ROOT),
           "; --frames %d" % args.frames if args.frames is not None else ""))
    print("| scene | elements start | elements end | steps | simulated s | element-steps/s | "
          "min/sim-s (sim) | min/sim-s (sim+render) | paper example | paper min/sim-s (min/max/avg) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    notes = []
    profiles = []  # (scene, the run whose stages the profile table shows)
    with tempfile.TemporaryDirectory(prefix="scene_benchmark_") as tmp:

        def both_runs(scene):
            name = scene_name(scene)
            # With --no-render, --keep keeps the simulation-only runs (their PLY frames and
            # run.jsonl), since there is no rendered run to keep.
            kept_sim = args.keep and args.no_render
            sim_dir = os.path.join(args.keep, name) if kept_sim else os.path.join(tmp, name + "_sim")
            sim = run_scene(fracture, scene, sim_dir, False, args.frames, args.threads)
            rendered = os.path.join(args.keep, name) if args.keep else os.path.join(tmp, name + "_render")
            full = None if args.no_render else run_scene(fracture, scene, rendered, True, args.frames, args.threads)
            if args.keep and full and full["exit"] == 0:
                # The contact sheet the README shows, from the frames just rendered.
                subprocess.run([fracture, "contact-sheet", rendered, "-n", "8", "--columns", "4", "--downscale", "3",
                                ], capture_output=True)
            return sim, full

        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            results = list(pool.map(both_runs, scenes))  # in the scenes' order
        for scene, (sim, full) in zip(scenes, results):
            name = scene_name(scene)
            per = lambda r: r["wall"] / 60.0 / r["time"] if r and r["time"] > 0 else None
            example = analogue(name)
            paper = "%d / %d / %d" % TABLE1[example] if example else "-"
            print("| %s | %d | %d | %d | %s | %s | %s | %s | %s | %s |" % (
                name, sim["elements_start"], sim["elements_end"], sim["steps"], fmt(sim["time"]),
                fmt(sim["element_steps"] / sim["wall"]), fmt(per(sim)), fmt(per(full)), example or "-", paper))
            for label, r in (("sim", sim), ("sim+render", full)):
                if r and (r["stopped"] or r["exit"]):
                    notes.append("%s (%s): exit %d, %s" % (name, label, r["exit"], r["stopped"] or ""))
            profiles.append((name, full if full and full["exit"] == 0 else sim))
            top = sorted(sim["stages"].items(), key=lambda kv: -kv[1])
            top = [(k, v) for k, v in top if "/" not in k][:4]
            notes.append("%s: %.1f s wall (sim only); largest stages: %s" % (
                name, sim["wall"], ", ".join("%s %.1f s" % kv for kv in top)))
    print()
    for n in notes:
        print("- " + n)
    print()
    print_profile(profiles)
    print("\nLoad average after: %s" % load_average())


# The profile table's columns: (heading, stage keys of run.jsonl's stage_seconds summed).
PROFILE_COLUMNS = [
    ("forces", ["forces"]),
    ("viscous solve (imex)", ["viscous_solve"]),
    ("fracture test", ["fracture/test"]),
    ("remeshing", ["fracture/remesh"]),
    ("step bound", ["step_bound"]),  # after a remesh, and after every step in reach
    ("fragment contact", ["contact:tet_contact"]),
    ("  broad phase", ["contact:tet_contact/broad"]),
    ("  narrow phase", ["contact:tet_contact/narrow"]),
    ("ground and obstacles", None),  # every other contact:* stage
    ("rendering and PNG", ["render", "png"]),
]


def profile_shares(run):
    """Per column, the share of the run's wall time (the rendered run: every stage)."""
    stages = run["stages"]
    shares = []
    for _, keys in PROFILE_COLUMNS:
        if keys is None:
            total = sum(v for k, v in stages.items() if k.startswith("contact:") and not k.startswith("contact:tet_contact"))
        else:
            total = sum(stages.get(k, 0.0) for k in keys)
        shares.append(total / run["wall"] if run["wall"] > 0 else float("nan"))
    return shares


def print_profile(profiles):
    """Where each scene's time goes: shares of the wall time of its run with rendering
    (of the simulation-only run with --no-render); the rest is setup, meshing, surface
    extraction, PLY writing, the stability monitor and logs."""
    if not profiles:
        return
    print("Profile (share of each run's wall time, from run.jsonl's stage_seconds; "
          "the step bound is found after a remesh and, under contact_bound: in_reach, after every step):\n")
    print("| scene | " + " | ".join(h.strip() if not h.startswith("  ") else "(" + h.strip() + ")"
                                   for h, _ in PROFILE_COLUMNS) + " | rest |")
    print("|---|" + "---|" * (len(PROFILE_COLUMNS) + 1))
    for name, run in profiles:
        shares = profile_shares(run)
        counted = sum(x for (h, _), x in zip(PROFILE_COLUMNS, shares) if not h.startswith("  "))
        cells = ["%.0f%%" % (100 * x) if math.isfinite(x) else "-" for x in shares]
        print("| %s | %s | %.0f%% |" % (name, " | ".join(cells), 100 * (1 - counted)))


def scaled_scene(src, factor, dst):
    with open(src) as f:
        text = f.read()

    def scale(m):
        return "%s%.6g" % (m.group(1), float(m.group(2)) * factor)

    text, count = re.subn(r"(mesh_size:\s*)([0-9.eE+-]+)", scale, text)
    if count == 0:
        sys.exit("scene_benchmark: %s has no mesh_size to scale" % src)
    text = re.sub(r"(?m)^output:.*$", "", text)
    with open(dst, "w") as f:
        f.write(text)


def scaling(args, fracture):
    model, cpus = machine()
    scene = args.scaling
    print("Scaling of %s (simulation only). Machine: %s, %s CPUs; load average before: %s%s\n" %
          (scene_name(scene), model, cpus, load_average(),
           "; --frames %d" % args.frames if args.frames is not None else ""))
    print("| mesh_size factor | elements | steps | simulated s | wall s | CPU s | CPU min/sim-s | element-steps per CPU s |")
    print("|---|---|---|---|---|---|---|---|")
    points = []
    with tempfile.TemporaryDirectory(prefix="scene_scaling_") as tmp:
        for factor in args.factors:
            # The copy sits beside the original so relative paths in it still resolve.
            dst = os.path.join(os.path.dirname(os.path.abspath(scene)),
                               ".scaling_%s_%g.yaml" % (scene_name(scene), factor))
            scaled_scene(scene, factor, dst)
            try:
                r = run_scene(fracture, dst, os.path.join(tmp, "f%g" % factor), False, args.frames, args.threads)
            finally:
                os.remove(dst)
            # Fitted on CPU time, which the machine's other load does not stretch.
            per = r["cpu"] / 60.0 / r["time"]
            points.append((r["elements_start"], per))
            print("| %g | %d | %d | %s | %s | %s | %s | %s |" % (factor, r["elements_start"], r["steps"], fmt(r["time"]),
                                                               fmt(r["wall"]), fmt(r["cpu"]), fmt(per),
                                                               fmt(r["element_steps"] / r["cpu"])))
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")
    if sxx > 0:
        print("\nFitted: CPU minutes per simulated second ~ N^%.2f over N = %s elements "
              "(explicit FEM expects about N^(4/3): N elements, and a step ~ h ~ N^(-1/3))."
              % (p, ", ".join(str(n) for n, _ in points)))
    else:
        print("\nNo fit: it needs at least two different element counts (give --factors A B ...).")
    print("Load average after: %s" % load_average())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenes", nargs="*", help="scene files (default: scenes/*.yaml)")
    ap.add_argument("--fracture", help="path of the fracture binary (default: build/app/fracture)")
    ap.add_argument("--frames", type=int, help="run only this many frames of each scene")
    ap.add_argument("--threads", type=int, help="pass --threads N to fracture")
    ap.add_argument("--jobs", type=int, default=1, help="scenes run at once (default 1)")
    ap.add_argument("--no-render", action="store_true", help="skip the runs with rendering")
    ap.add_argument("--keep", metavar="DIR", help="write the rendered runs to DIR/<scene> (not a scratch folder) "
                    "and make each one's contact sheet there (contact_sheet.png); with --no-render, "
                    "the simulation-only runs")
    ap.add_argument("--scaling", metavar="SCENE", help="scaling mode: one scene at three mesh sizes")
    ap.add_argument("--factors", type=float, nargs="+", default=[1.4, 1.0, 0.7],
                    help="mesh_size multipliers for --scaling (default 1.4 1 0.7)")
    args = ap.parse_args()
    if args.jobs < 1:
        ap.error("--jobs must be at least 1, got %d" % args.jobs)
    fracture = find_fracture(args.fracture)
    if args.scaling:
        scaling(args, fracture)
    else:
        benchmark(args, fracture)


if __name__ == "__main__":
    main()
