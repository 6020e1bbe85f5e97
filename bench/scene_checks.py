#!/usr/bin/env python3
"""Checks on finished runs of the paper's scenes (issue 6, "Checks").

Reads out/<name>/run.jsonl (and, where a check needs fragment positions, the last
frame's PLY) of runs made with `fracture run scenes/<name>.yaml`, prints PASS / FAIL
per check and exits 1 if any check fails (2 if nothing could be checked).

    python3 bench/scene_checks.py [--out out] [--scenes scenes] [NAME ...]
    nice python3 bench/scene_checks.py --convergence scenes/bowl_3.yaml [--frames 4]

Without names it checks every scene in CHECKS whose run folder exists. Python 3
standard library only.

Fragment positions: run.jsonl gives fragment counts and volumes but not where the
pieces are, so fragments are recomputed from the last frame's PLY: connected
components of the boundary faces (faces joined by a shared vertex: the PLY's vertices
are the mesh's surface nodes, and a crack duplicates nodes, so pieces share none),
with each component's volume and centroid from the divergence theorem over its closed
surface. The number of components is compared with run.jsonl's `fragments`.
"""
import argparse
import json
import math
import os
import re
import struct
import subprocess
import sys


# ---------------------------------------------------------------- reading runs

class Run:
    def __init__(self, name, folder, scene_file):
        self.name = name
        self.folder = folder
        self.header = None
        self.frames = []
        self.stop = None
        self.non_finite = []     # (line number, what) of values that are not finite
        self.duration = None
        path = os.path.join(folder, "run.jsonl")
        with open(path) as f:
            for lineno, line in enumerate(f, 1):
                line = line.strip()
                if not line:
                    continue
                bad = []
                obj = json.loads(line, parse_constant=lambda c, bad=bad: bad.append(c) or float("nan"))
                for key, value in walk(obj):
                    if isinstance(value, float) and not math.isfinite(value):
                        bad.append(key)
                if bad:
                    self.non_finite.append((lineno, bad))
                if "frame" in obj:
                    self.frames.append(obj)
                elif "stopped" in obj:
                    self.stop = obj
                elif self.header is None:
                    self.header = obj
        if scene_file and os.path.exists(scene_file):
            with open(scene_file) as f:
                m = re.search(r"^duration:\s*([-+0-9.eE]+)", f.read(), re.M)
                if m:
                    self.duration = float(m.group(1))

    @property
    def last(self):
        return self.frames[-1] if self.frames else None

    def last_ply(self):
        if not self.frames:
            return None
        p = os.path.join(self.folder, "frame_%05d.ply" % self.last["frame"])
        return p if os.path.exists(p) else None


def walk(obj, prefix=""):
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from walk(v, prefix + "." + k if prefix else k)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from walk(v, "%s[%d]" % (prefix, i))
    else:
        yield prefix, obj


# ---------------------------------------------------------------- PLY fragments

def read_ply(path):
    """Vertices [(x, y, z)] and faces [(a, b, c, body, fracture)] of the writer's PLY
    (ASCII since the outputs issue; binary little-endian before it)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii")
    nv = int(re.search(r"element vertex (\d+)", header).group(1))
    nf = int(re.search(r"element face (\d+)", header).group(1))
    if "property list uchar int vertex_indices\nproperty int body\nproperty uchar fracture" not in header:
        raise ValueError("%s: unexpected PLY face layout" % path)
    if "format ascii 1.0" in header:
        lines = data[end:].decode("ascii").split("\n")
        verts = [tuple(float(t) for t in lines[i].split()) for i in range(nv)]
        rows = [lines[nv + i].split() for i in range(nf)]
    else:
        verts = list(struct.iter_unpack("<3f", data[end:end + 12 * nv]))
        rows = [struct.unpack_from("<B3iiB", data, end + 12 * nv + 18 * i) for i in range(nf)]
    faces = []
    for i, row in enumerate(rows):
        n, a, b, c, body, frac = (int(t) for t in row[:6])  # then the material index, if any
        if n != 3:
            raise ValueError("%s: face %d is not a triangle" % (path, i))
        faces.append((a, b, c, body, frac))
    return verts, faces


def ply_fragments(path, join="vertex"):
    """Per connected surface component: dict(volume, centroid, body, faces).

    join="vertex": faces sharing a vertex are one piece, as the simulator's fragments
    (elements sharing a node). join="edge": only faces sharing an edge, so pieces that
    a crack has cut apart except at single nodes (crack fronts pinched to a point) count
    separately; each such piece is still a closed surface, so its volume holds."""
    verts, faces = read_ply(path)
    n = len(verts) if join == "vertex" else len(faces)
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    if join == "vertex":
        for a, b, c, _, _ in faces:
            ra = find(a)
            parent[find(b)] = ra
            parent[find(c)] = ra
        root = [find(a) for a, _, _, _, _ in faces]
    else:
        first = {}
        for i, (a, b, c, _, _) in enumerate(faces):
            for e in ((a, b), (b, c), (c, a)):
                k = (min(e), max(e))
                if k in first:
                    parent[find(i)] = find(first[k])
                else:
                    first[k] = i
        root = [find(i) for i in range(len(faces))]
    comps = {}
    for (a, b, c, body, _), r in zip(faces, root):
        d = comps.setdefault(r, {"v6": 0.0, "m": [0.0, 0.0, 0.0], "body": body, "faces": 0})
        pa, pb, pc = verts[a], verts[b], verts[c]
        # Signed volume of the tetrahedron (origin, a, b, c), times 6.
        v6 = (pa[0] * (pb[1] * pc[2] - pb[2] * pc[1]) - pa[1] * (pb[0] * pc[2] - pb[2] * pc[0])
              + pa[2] * (pb[0] * pc[1] - pb[1] * pc[0]))
        d["v6"] += v6
        for k in range(3):
            d["m"][k] += v6 * (pa[k] + pb[k] + pc[k]) / 4.0
        d["faces"] += 1
    out = []
    for d in comps.values():
        vol = d["v6"] / 6.0
        cen = [m / d["v6"] for m in d["m"]] if d["v6"] != 0 else [float("nan")] * 3
        out.append({"volume": abs(vol), "centroid": cen, "body": d["body"], "faces": d["faces"]})
    return out


def crack_area(path):
    """Total area of the faces flagged as fracture surface (both sides of a crack)."""
    verts, faces = read_ply(path)
    total = 0.0
    for a, b, c, _, frac in faces:
        if frac:
            pa, pb, pc = verts[a], verts[b], verts[c]
            u = [pb[k] - pa[k] for k in range(3)]
            v = [pc[k] - pa[k] for k in range(3)]
            n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            total += 0.5 * math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2)
    return total


# ---------------------------------------------------------------- checks

def check_ran_to_end(runs, name):
    """The run has no stop line, reached the scene's duration, and every value is finite."""
    r = runs[name]
    if r.stop is not None:
        return False, "stopped: %s" % str(r.stop.get("stopped"))[:160]
    if r.non_finite:
        lineno, what = r.non_finite[0]
        return False, "non-finite value on run.jsonl line %d: %s" % (lineno, ", ".join(what[:4]))
    if not r.frames:
        return False, "no frames"
    t = r.last["time"]
    if r.duration is not None and t < r.duration * (1 - 1e-6):
        return False, "last frame at t = %g s, scene duration %g s (run still going or killed?)" % (t, r.duration)
    return True, "%d frames to t = %g s, %d steps, elements %d -> %d, %d fragments" % (
        len(r.frames), t, r.last["steps"], r.frames[0]["elements"], r.last["elements"], r.last["fragments"])


def check_energy_never_rises(runs, name, share=0.01):
    """Total energy (kinetic + elastic + gravity + contact, rigid obstacles' included)
    never rises between two frames by more than `share` of the run's energy scale: the
    largest total minus the lowest gravity energy over the frames (the energy above the
    bodies' lowest state in the run, e.g. a drop's m g h). Contact, damping and fracture
    only remove energy; every obstacle in the paper scenes is dynamic (no scripted work)."""
    frames = runs[name].frames
    if len(frames) < 2:
        return False, "fewer than two frames"
    scale = max(f["total"] for f in frames) - min(f["gravity"] for f in frames)
    if not scale > 0:
        return False, "no energy scale (%g J)" % scale
    worst, at = max((b["total"] - a["total"], b["time"]) for a, b in zip(frames, frames[1:]))
    return worst <= share * scale, "largest rise between frames %.3g J (%.2f%% of the scale %.3g J) at t = %g s" % (
        worst, 100 * worst / scale, scale, at)


def check_at_rest(runs, name, share=0.01):
    """At the last frame the bodies' kinetic energy is below `share` of its peak over the
    run (issue 16: the animation ends with its pieces lying still)."""
    frames = runs[name].frames
    peak, at = max((f["kinetic"], f["time"]) for f in frames)
    if not peak > 0:
        return False, "no motion (peak kinetic energy %g J)" % peak
    last = frames[-1]["kinetic"]
    return last < share * peak, "kinetic energy %.3g J at t = %g s, %.2f%% of its peak %.3g J at t = %g s" % (
        last, frames[-1]["time"], 100 * last / peak, peak, at)


def check_more_fragments(more, fewer):
    def check(runs, _name):
        a, b = runs[more].last["fragments"], runs[fewer].last["fragments"]
        return a > b, "%s ends in %d fragments, %s in %d" % (more, a, fewer, b)
    check.needs = [more, fewer]
    check.__doc__ = "%s ends in more fragments than %s" % (more, fewer)
    return check


def check_more_crack_area(more, fewer):
    def check(runs, _name):
        pa, pb = runs[more].last_ply(), runs[fewer].last_ply()
        if pa is None or pb is None:
            return False, "no PLY for the last frame of %s" % (more if pa is None else fewer)
        a, b = crack_area(pa), crack_area(pb)
        return a > b, "crack surface at the end: %s %.3g m^2, %s %.3g m^2" % (more, a, fewer, b)
    check.needs = [more, fewer]
    check.__doc__ = "%s ends with more crack surface than %s" % (more, fewer)
    return check


def check_small_near_impact(impact_xy, near_radius, body=0, join="vertex"):
    """Fragments whose centroid lies within near_radius (horizontally) of the impact point
    are smaller on average than those farther out (fragments from the last frame's PLY)."""
    def check(runs, name):
        r = runs[name]
        ply = r.last_ply()
        if ply is None:
            return False, "no PLY for the last frame"
        frags = [f for f in ply_fragments(ply, join) if f["body"] == body]
        note = ""
        if join == "vertex" and len(frags) != r.last["fragments"]:
            note = " (PLY components %d, run.jsonl fragments %d)" % (len(frags), r.last["fragments"])
        near, far = [], []
        for f in frags:
            dx = f["centroid"][0] - impact_xy[0]
            dy = f["centroid"][1] - impact_xy[1]
            (near if math.hypot(dx, dy) < near_radius else far).append(f["volume"])
        if not near or not far:
            return False, "%d fragments near (< %g m), %d far: need both%s" % (len(near), near_radius, len(far), note)
        mn, mf = sum(near) / len(near), sum(far) / len(far)
        return mn < mf, "%d fragments within %g m of the impact, mean volume %.3g m^3; %d farther, mean %.3g m^3%s" % (
            len(near), near_radius, mn, len(far), mf, note)
    check.__doc__ = check_small_near_impact.__doc__
    return check


def check_rising_fragments(names):
    """Fragment counts rise along names (e.g. bowls in order of falling toughness)."""
    def check(runs, _name):
        counts = [runs[n].last["fragments"] for n in names]
        ok = all(a < b for a, b in zip(counts, counts[1:]))
        return ok, ", ".join("%s %d" % (n, c) for n, c in zip(names, counts))
    check.needs = list(names)
    check.__doc__ = "fragment counts rise strictly along " + ", ".join(names)
    return check


def check_rising_pieces(names, share=0.01):
    """Counts of pieces holding at least `share` of their body's volume rise along names."""
    def check(runs, _name):
        counts = []
        for n in names:
            volumes = runs[n].last["fragment_volumes"]
            total = sum(volumes)
            counts.append(sum(1 for v in volumes if total > 0 and v >= share * total))
        ok = all(a < b for a, b in zip(counts, counts[1:]))
        return ok, ", ".join("%s %d" % (n, c) for n, c in zip(names, counts))
    check.needs = list(names)
    return check


def report_mesh_growth(paper_start, paper_end):
    """The mesh's nodes / elements at the first and last frame beside the paper's (issue 16:
    shown, not a pass or fail: the scene's snapping differs from the paper's)."""
    def check(runs, name):
        first, last = runs[name].frames[0], runs[name].last
        return None, "nodes / elements %d / %d -> %d / %d (%.1fx the elements); the paper's %d / %d -> %d / %d (%.1fx)" % (
            first["nodes"], first["elements"], last["nodes"], last["elements"], last["elements"] / first["elements"],
            paper_start[0], paper_start[1], paper_end[0], paper_end[1], paper_end[1] / paper_start[1])
    return check


BOWLS = ["bowl_1", "bowl_2", "bowl_3", "bowl_4"]  # toughness 52.9, 39.6, 33.1, 13.2

# Checks per scene, run when that scene's run folder exists. Every scene gets
# check_ran_to_end and check_energy_never_rises; a check with `needs` runs only if all
# the scenes it names have runs.
CHECKS = {
    "glass_slab": [
        ("fragments near the impact smaller than far ones",
         check_small_near_impact(impact_xy=(0.01, 0.02), near_radius=0.1)),
    ],
    # The paper (sec. 5, Fig. 9a): its wall mesh grew from 338 nodes / 1109 elements to 6892 / 8275.
    "wall": [("mesh growth beside the paper's", report_mesh_growth((338, 1109), (6892, 8275)))],
    "wall_heavy": [
        ("wall_heavy ends in more fragments than wall", check_more_fragments("wall_heavy", "wall")),
        ("wall_heavy ends with more crack surface than wall", check_more_crack_area("wall_heavy", "wall")),
    ],
    "bowl_1": [],
    "bowl_2": [],
    "bowl_3": [],
    "bowl_4": [
        ("bowl fragment counts rise as toughness falls", check_rising_fragments(BOWLS)),
        # Not in the issue: fragments count every crumb a crack face sheds; pieces of at
        # least 1% of the bowl are what one sees in the frames.
        ("bowl pieces of at least 1% of the bowl rise as toughness falls", check_rising_pieces(BOWLS)),
    ],
    "bowl_edge": [],
    "collide": [],
}


# ---------------------------------------------------------------- mesh convergence

CONVERGENCE_FACTORS = (1.0, 1 / 1.4, 0.5)  # mesh_size h, h / 1.4, h / 2


def scene_variant(text, factor, toughness_line):
    """The scene text with every mesh_size (and a fixed time_step) times factor, the material's toughness line
    replaced by toughness_line, and no output key (runs go where they are told)."""
    def scale(m):
        return "%s%.6g" % (m.group(1), float(m.group(2)) * factor)
    text, count = re.subn(r"(mesh_size:\s*)([0-9.eE+-]+)", scale, text)
    if count == 0:
        raise SystemExit("scene_checks: the scene has no mesh_size to scale")
    # A fixed explicit step must shrink with the elements (the stable step ~ h).
    text = re.sub(r"(time_step:\s*)([0-9.]+[eE][-+]?[0-9]+|[0-9]*\.[0-9]+)", scale, text)
    text, count = re.subn(r"(?m)^(\s*)(toughness|strength|fracture_energy):.*$",
                          lambda m: m.group(1) + toughness_line, text)
    if count != 1:
        raise SystemExit("scene_checks: --convergence needs exactly one toughness, strength or "
                         "fracture_energy line in the scene, found %d" % count)
    return re.sub(r"(?m)^output:.*$", "", text)


def toughness_kinds(fracture, scene, with_energy):
    """The scene's toughness as the paper's force and as the strength (and, if asked, the
    fracture energy) it means at the scene's own mesh (from `fracture check`: tau / median
    node cross-section)."""
    out = subprocess.run([fracture, "check", scene], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit("scene_checks: fracture check %s failed: %s" % (scene, out.stderr.strip()))
    m = re.search(r"node thresholds tau_n (\S+) N median .* like strength (\S+) Pa, fracture_energy (\S+) J/m\^2",
                  out.stdout)
    if not m:
        raise SystemExit("scene_checks: %s has no breakable body" % scene)
    tau, strength, energy = float(m.group(1)), float(m.group(2)), float(m.group(3))
    kinds = [("strength", "strength: %.4g" % strength, "strength %.4g Pa" % strength),
             ("tau", "toughness: %.4g" % tau, "toughness %.4g N" % tau)]
    if with_energy:
        kinds.append(("energy", "fracture_energy: %.4g" % energy, "fracture_energy %.4g J/m^2" % energy))
    return kinds


def run_outcome(folder):
    run = Run(os.path.basename(folder), folder, None)
    if not run.frames:
        return None
    last = run.last
    volumes = last["fragment_volumes"]
    total = sum(volumes)
    ply = run.last_ply()
    return {
        "time": last["time"], "elements0": run.frames[0]["elements"], "elements": last["elements"],
        "fragments": last["fragments"],
        "pieces": sum(1 for v in volumes if total > 0 and v >= 0.01 * total),
        "crack": crack_area(ply) if ply else float("nan"),
        "stopped": run.stop.get("stopped") if run.stop else None,
    }


def relative_difference(a, b):
    return abs(a - b) / max(abs(a), abs(b)) if max(abs(a), abs(b)) > 0 else 0.0


def convergence(args):
    """Runs the scene at mesh sizes h, h / 1.4, h / 2 (or the --factors given) with the
    mesh-objective strength and with the paper's tau, and checks that pieces over 1% of
    the volume and crack area differ by less than 25% between the two finest with the
    strength."""
    fracture = args.fracture or os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                             "build", "app", "fracture")
    scene = args.convergence
    with open(scene) as f:
        text = f.read()
    name = os.path.splitext(os.path.basename(scene))[0]
    base = os.path.join(args.out, "convergence", name)
    kinds = toughness_kinds(fracture, scene, args.energy)
    if args.kinds:
        wanted = args.kinds.split(",")
        unknown = [k for k in wanted if k not in [kind for kind, _, _ in kinds]]
        if unknown:
            raise SystemExit("scene_checks: --kinds: unknown %s (strength, tau, energy with --energy)" %
                             ", ".join(unknown))
        kinds = [k for k in kinds if k[0] in wanted]
    factors = sorted(set(args.factors or CONVERGENCE_FACTORS), reverse=True)
    if len(factors) < 2 or not all(0 < f for f in factors):
        raise SystemExit("scene_checks: --factors needs at least two positive mesh_size factors")
    rows = {}
    for kind, line, label in kinds:
        for factor in factors:
            folder = os.path.join(base, "%s_%.3g" % (kind, factor))
            if not args.reuse or not os.path.exists(os.path.join(folder, "run.jsonl")):
                # The copy sits beside the original so relative paths in it still resolve.
                copy = os.path.join(os.path.dirname(os.path.abspath(scene)), ".convergence_%s_%s_%.3g.yaml" %
                                    (name, kind, factor))
                with open(copy, "w") as f:
                    f.write(scene_variant(text, factor, line))
                cmd = [fracture] + (["--threads", str(args.threads)] if args.threads else []) + [
                    "run", copy, "-o", folder, "-q", "--no-render"]
                if args.frames is not None:
                    cmd += ["--frames", str(args.frames)]
                print("running: %s" % " ".join(cmd), flush=True)
                try:
                    subprocess.run(cmd, capture_output=True, text=True)
                finally:
                    os.remove(copy)
            rows[(kind, factor)] = run_outcome(folder)
    print("\n| toughness | mesh_size factor | elements at start | to t (s) | fragments | pieces over 1% | "
          "crack area (m^2, both faces) |")
    print("|---|---|---|---|---|---|---|")
    for kind, _line, label in kinds:
        for factor in factors:
            r = rows[(kind, factor)]
            if r is None:
                print("| %s | %.3g | no run | | | | |" % (label, factor))
                continue
            print("| %s | %.3g | %d | %.3g | %d | %d | %.4g |%s" % (
                label, factor, r["elements0"], r["time"], r["fragments"], r["pieces"], r["crack"],
                " stopped: %s" % str(r["stopped"])[:80] if r["stopped"] else ""))
    ok = True
    for kind, _line, label in kinds:
        a, b = rows[(kind, factors[-2])], rows[(kind, factors[-1])]
        if a is None or b is None:
            print("FAIL  %s: %s: a run is missing" % (name, label))
            ok = False
            continue
        dp, dc = relative_difference(a["pieces"], b["pieces"]), relative_difference(a["crack"], b["crack"])
        good = dp < 0.25 and dc < 0.25
        checked = kind == "strength"  # the paper's tau (and the energy) shown beside it, not held to it
        if checked:
            ok = ok and good
        print("%s  %s: %s: h/%.3g vs h/%.3g: pieces over 1%% %d vs %d (%.0f%%), crack area %.4g vs %.4g m^2 (%.0f%%)" % (
            ("PASS" if good else "FAIL") if checked else "INFO", name, label, 1 / factors[-2], 1 / factors[-1],
            a["pieces"], b["pieces"], 100 * dp,
            a["crack"], b["crack"], 100 * dc))
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("names", nargs="*", help="scenes to check (default: every scene in CHECKS with a run)")
    ap.add_argument("--out", default="out", help="folder holding the run folders (default out)")
    ap.add_argument("--scenes", default="scenes", help="folder holding the scene files (default scenes)")
    ap.add_argument("--convergence", metavar="SCENE",
                    help="mesh convergence: run SCENE at mesh sizes h, h/1.4, h/2 with the strength its "
                    "toughness means and with the toughness itself, into OUT/convergence/<name>/")
    ap.add_argument("--frames", type=int, help="--convergence: run only this many frames")
    ap.add_argument("--factors", type=float, nargs="+", metavar="F",
                    help="--convergence: mesh_size factors to run (default 1 0.714 0.5); the check compares "
                    "the two smallest")
    ap.add_argument("--kinds", help="--convergence: comma-separated toughness kinds to run (strength, tau, "
                    "energy; default all)")
    ap.add_argument("--threads", type=int, help="--convergence: fracture --threads for each run")
    ap.add_argument("--fracture", help="--convergence: the fracture binary (default build/app/fracture)")
    ap.add_argument("--reuse", action="store_true", help="--convergence: keep runs already in the folder")
    ap.add_argument("--energy", action="store_true",
                    help="--convergence: also run with the fracture_energy the toughness means (shown, not checked)")
    args = ap.parse_args()
    if args.convergence:
        return convergence(args)
    names = args.names or sorted(CHECKS)
    runs = {}
    for n in set(names) | {x for n in names for _, c in CHECKS.get(n, []) for x in getattr(c, "needs", [])}:
        folder = os.path.join(args.out, n)
        if os.path.exists(os.path.join(folder, "run.jsonl")):
            runs[n] = Run(n, folder, os.path.join(args.scenes, n + ".yaml"))
    failures = checked = 0
    for n in names:
        if n not in runs:
            print("SKIP  %s: no %s" % (n, os.path.join(args.out, n, "run.jsonl")))
            if args.names:
                failures += 1
            continue
        default = [("ran to its end, all values finite", check_ran_to_end),
                   ("total energy never rises by more than 1% of its scale between frames", check_energy_never_rises),
                   ("at rest: kinetic energy at the last frame below 1% of its peak", check_at_rest)]
        for title, check in default + CHECKS.get(n, []):
            missing = [x for x in getattr(check, "needs", []) if x not in runs]
            if missing:
                print("FAIL  %s: %s: no run of %s" % (n, title, ", ".join(missing)))
                failures += 1
                continue
            try:
                ok, detail = check(runs, n)
            except Exception as e:  # a malformed file is a failure, not a crash
                ok, detail = False, "%s: %s" % (type(e).__name__, e)
            if ok is None:  # a report, not a check
                print("INFO  %s: %s: %s" % (n, title, detail))
                continue
            checked += 1
            failures += not ok
            print("%s  %s: %s: %s" % ("PASS" if ok else "FAIL", n, title, detail))
    if checked == 0:
        print("nothing checked")
        return 2
    print("%d checks, %d failed" % (checked, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
