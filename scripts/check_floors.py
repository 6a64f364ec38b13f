#!/usr/bin/env python3
"""Checks the floors of CONTRIBUTING.md: lower floors never include higher ones, nor a floor
its sibling; each floor includes only its own third-party libraries; no io/ library links the
Ceres problems (calib), only calib_options.

    core <- body, kinematics <- calib, retarget <- batch <- io <- workflows <- app

Reads every product source's #include lines and every product folder's mannequin_library
DEPS. Prints one line per breach (file:line: what) and exits 1 if there is any, else 0.
Run from anywhere: scripts/check_floors.py (CTest: Floors.IncludesAndLinksRunDown).
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# Floor of each product folder, lowest first; floors of one level are siblings (neither
# includes the other).
LEVEL = {"core": 0, "body": 1, "kinematics": 1, "calib": 2, "retarget": 2,
         "batch": 3, "io": 4, "workflows": 5, "app": 6}

# Third-party headers by the first part of their path, and the floors (or folders under one)
# that may include them. Headers not named here (the standard library, POSIX) are free.
THIRD_PARTY = {
    "Eigen": ("core", "body", "kinematics", "calib", "retarget", "io", "workflows", "app"),
    "ceres": ("calib",),
    "tbb": ("retarget", "workflows", "app"),
    "oneapi": ("retarget", "workflows", "app"),
    "yaml-cpp": ("io",),
    "nlohmann": ("io",),
    "tiny_gltf.h": ("io/mesh",),
    "png.h": ("io/render",),
    "zlib.h": ("io",),
    "assimp": ("io/mesh/assimp",),
    "opencv2": ("io/render/draw", "io/render/video"),
    "CLI": ("app",),
}
# Folders that hold a floor's code but not its third-party libraries.
NO_THIRD_PARTY = {"calib/options": ("ceres",)}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def floor_of(rel):
    return rel.parts[0] if rel.parts and rel.parts[0] in LEVEL else None


def under(rel, folder):
    return rel.as_posix().startswith(folder.rstrip("/") + "/")


def check_include(rel, number, kind, target, breaches):
    own = floor_of(rel)
    first = target.split("/")[0]
    where = f"{rel}:{number}"
    if kind == '"':
        other = first if first in LEVEL else None
        if first in ("tests", "bench", "fuzz"):
            breaches.append(f"{where}: product code includes {target}")
        elif other and other != own and LEVEL[other] >= LEVEL[own]:
            way = "sideways" if LEVEL[other] == LEVEL[own] else "up"
            breaches.append(f"{where}: {own} includes {target} ({way} a floor)")
        return
    allowed = THIRD_PARTY.get(first)
    if allowed is None:
        return
    if not any(own == a or under(rel, a) for a in allowed):
        breaches.append(f"{where}: {own} includes <{target}> (only {', '.join(allowed)})")
    for folder, banned in NO_THIRD_PARTY.items():
        if under(rel, folder) and first in banned:
            breaches.append(f"{where}: {folder} includes <{target}> (it has no {first})")


def check_sources(breaches):
    paths = (p for floor in LEVEL for p in (ROOT / floor).rglob("*"))
    for path in sorted(paths):
        rel = path.relative_to(ROOT)
        if path.suffix not in (".h", ".cc", ".in") or not path.is_file():
            continue
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if m:
                check_include(rel, number, m.group(1), m.group(2), breaches)


def check_links(breaches):
    for lists in sorted(ROOT.glob("*/**/CMakeLists.txt")):
        rel = lists.parent.relative_to(ROOT)
        own = floor_of(rel)
        if own is None:
            continue
        text = lists.read_text()
        for m in re.finditer(r"mannequin_library\((\w+)\s+DEPS([^)]*)\)", text):
            for dep in re.findall(r"mannequin::(\w+)", m.group(2)):
                other = dep.split("_")[0]
                if other not in LEVEL:
                    continue
                if other != own and LEVEL[other] >= LEVEL[own]:
                    breaches.append(f"{rel}/CMakeLists.txt: {m.group(1)} links {dep} (above it)")
                # io/ parses and prints: the solves' types live in calib_options, so that the
                # parsers and their fuzz targets neither compile nor link Ceres.
                if own == "io" and dep == "calib":
                    breaches.append(f"{rel}/CMakeLists.txt: {m.group(1)} links calib "
                                    "(Ceres); io needs calib_options only")


def main():
    breaches = []
    check_sources(breaches)
    check_links(breaches)
    for b in breaches:
        print(b)
    print(f"check_floors: {len(breaches)} breach(es)", file=sys.stderr)
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
