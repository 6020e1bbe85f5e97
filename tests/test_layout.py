#!/usr/bin/env python3
"""The test tree mirrors the sources (docs/design.md, "Tests").

tests/ROOM/NAME_test.cpp checks the source ROOM/.../NAME.cpp (or .hpp), for ROOM one of
the library folders sim, collide, render, app. A test file that looks at one aspect of a
source may add a word: tests/collide/contact_law_energy_test.cpp checks
collide/contact_law.cpp. Tests of whole runs and whole scenes, which check no single
source, live in tests/end_to_end/ under the behaviour's name. Nothing else in a room's
test folder may end in _test.cpp, and no test file may be named test_*.cpp.

Usage: test_layout.py SOURCE_DIR. Lists every misplaced test file and exits 1 when there
is one (the ctest test_layout)."""
import os
import sys

ROOMS = ("sim", "collide", "render", "app")


def source_names(root):
    names = set()
    for folder, _, files in os.walk(root):
        for f in files:
            stem, ext = os.path.splitext(f)
            if ext in (".cpp", ".hpp"):
                names.add(stem)
    return names


def mirrored(test_stem, names):
    """True when the test's name, or a prefix of it ending at a word, names a source."""
    words = test_stem.split("_")
    return any("_".join(words[:k]) in names for k in range(len(words), 0, -1))


def main():
    source_dir = sys.argv[1]
    tests = os.path.join(source_dir, "tests")
    problems = []
    for folder, _, files in os.walk(tests):
        for f in files:
            if f.startswith("test_") and f.endswith(".cpp"):
                problems.append(f"{os.path.relpath(os.path.join(folder, f), source_dir)}: "
                                "test files are named NAME_test.cpp, not test_NAME.cpp")
    for room in ROOMS:
        names = source_names(os.path.join(source_dir, room))
        for f in sorted(os.listdir(os.path.join(tests, room))):
            if not f.endswith("_test.cpp"):
                continue
            if not mirrored(f[: -len("_test.cpp")], names):
                problems.append(f"tests/{room}/{f}: names no source in {room}/ "
                                "(rename it for the source it checks, or move a whole-run "
                                "test to tests/end_to_end/)")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
