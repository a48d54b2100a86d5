#!/usr/bin/env python3
"""Check docs/architecture.md against the code.

Usage: check_architecture.py SOURCE_ROOT includes   every #include of world/host against "Host layers"
       check_architecture.py SOURCE_ROOT targets    every CMake link of plugin/ and world/ against the map
       check_architecture.py --self-test            the checks on a small tree of their own

includes: a file of world/host/src/LAYER/ or world/host/include/pushbench/host/LAYER/ may include
"pushbench/host/L/..." only for L its own layer or one its row of the "Host layers" table names
under "may include"; a header of its own folder by a bare name ("x.hpp") is its own layer. Any
other pushbench/host include (one without a layer, an unknown layer) is refused too.

targets: for every target a CMakeLists.txt under plugin/ or world/ defines (add_library,
add_executable, pb_add_core_library, pushbench_add_controller), every name target_link_libraries
gives it is either a target of the tree, whose folder must be the target's own folder or one the
folder's row of the "Map" table names under "may include", or an outside library, whose name the
row must name (EXTERNAL below says which name stands for which link). A folder the row names that
no target of the folder links is a stale row, refused too.
One line per problem, exit 1 if any.
"""
import os
import re
import sys
import tempfile

# Link names of outside libraries -> the name the map table uses; None: the C/C++ runtime and
# system libraries, which every row may use.
EXTERNAL = {
    "Eigen3::Eigen": "Eigen", "yaml-cpp": "yaml-cpp", "NLopt::nlopt": "NLopt",
    "PkgConfig::URDFDOM": "urdfdom", "PkgConfig::TINYXML": "tinyxml", "PkgConfig::ODE": "ODE",
    "GLPK::GLPK": "GLPK", "nlohmann_json::nlohmann_json": "nlohmann-json", "HDF5::HDF5": "HDF5",
    "CLI11::CLI11": "CLI11", "PkgConfig::CPPHTTPLIB": "cpp-httplib",
    "Threads::Threads": None, "${CMAKE_DL_LIBS}": None, "m": None,
}
# Targets that are an alias of another folder's (the SDK's exported names).
ALIASES = {"pushbench::abi": "pushbench_abi"}
KEYWORDS = {"PUBLIC", "PRIVATE", "INTERFACE", "LINK_PUBLIC", "LINK_PRIVATE"}

CELL = re.compile(r"`([^`]+)`")


def table_rows(text, heading):
    """The rows (lists of cells) of the first table after the heading that starts with `heading`."""
    rows, inside = [], False
    for line in text.splitlines():
        if line.startswith("#"):
            if inside and rows:
                break
            inside = line.lstrip("#").strip().startswith(heading)
            continue
        if inside and line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if cells and not set(cells[0]) <= set("-: "):
                rows.append(cells)
        elif inside and rows:
            break
    return rows[1:]  # without the header row


# ---- includes ----

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def host_layers(doc):
    layers = {}
    for cells in table_rows(doc, "Host layers"):
        m = CELL.match(cells[0])
        if m:
            layers[m.group(1).rstrip("/")] = {n.rstrip("/") for n in CELL.findall(cells[-1])}
    return layers


def check_includes(root):
    doc = open(os.path.join(root, "docs/architecture.md"), encoding="utf-8").read()
    layers = host_layers(doc)
    if not layers:
        return ["docs/architecture.md: no \"Host layers\" table"]
    problems = []
    host = os.path.join(root, "world/host")
    for base in ("src", "include/pushbench/host"):
        top = os.path.join(host, base)
        for dirpath, _, files in os.walk(top):
            rel = os.path.relpath(dirpath, top)
            for name in sorted(files):
                if not name.endswith((".cpp", ".hpp", ".h")):
                    continue
                path = os.path.relpath(os.path.join(dirpath, name), root)
                layer = rel.split(os.sep)[0]
                if layer not in layers:
                    problems.append(f"{path}: in no layer of docs/architecture.md \"Host layers\"")
                    continue
                for lineno, line in enumerate(open(os.path.join(dirpath, name), encoding="utf-8"), 1):
                    m = INCLUDE.match(line)
                    if not m or not m.group(1).startswith("pushbench/host/"):
                        continue
                    parts = m.group(1).split("/")
                    target = parts[2] if len(parts) > 3 else None
                    if target not in layers:
                        problems.append(f"{path}:{lineno}: {m.group(1)}: in no layer")
                    elif target != layer and target not in layers[layer]:
                        problems.append(f"{path}:{lineno}: {m.group(1)}: layer {layer} may not include {target}")
    return problems


# ---- targets ----

DEFINE = re.compile(r"\b(add_library|add_executable|pb_add_core_library|pushbench_add_controller)\(\s*([A-Za-z0-9_]+)")
LINK = re.compile(r"\btarget_link_libraries\(([^)]*)\)", re.S)


def cmake_text(path):
    return "\n".join(line.split("#", 1)[0] if not line.lstrip().startswith("#") else ""
                     for line in open(path, encoding="utf-8"))


def folder_rows(doc):
    rows = {}
    for cells in table_rows(doc, "Map"):
        m = CELL.match(cells[0])
        if m:
            rows[m.group(1).rstrip("/")] = cells[-1]
    return rows


def row_folder(rows, cmake_dir):
    """The most specific row naming cmake_dir or a parent of it."""
    best = None
    for f in rows:
        if cmake_dir == f or cmake_dir.startswith(f + "/"):
            if best is None or len(f) > len(best):
                best = f
    return best


def check_targets(root):
    doc = open(os.path.join(root, "docs/architecture.md"), encoding="utf-8").read()
    rows = folder_rows(doc)
    defined, links = {}, []  # target -> row folder; (row folder, target, linked name)
    for top in ("plugin", "world"):
        for dirpath, dirs, files in os.walk(os.path.join(root, top)):
            dirs[:] = [d for d in dirs if d not in ("node_modules",)]
            if "CMakeLists.txt" not in files:
                continue
            rel = os.path.relpath(dirpath, root)
            folder = row_folder(rows, rel)
            text = cmake_text(os.path.join(dirpath, "CMakeLists.txt"))
            for m in DEFINE.finditer(text):
                if m.group(2) != "name" and folder:
                    defined[m.group(2)] = folder
            for m in LINK.finditer(text):
                words = m.group(1).split()
                links += [(folder, rel, words[0], w) for w in words[1:] if w not in KEYWORDS]
    problems, used = [], {}
    for folder, rel, target, name in links:
        if folder is None:
            problems.append(f"{rel}/CMakeLists.txt: {target}: its folder has no row in docs/architecture.md \"Map\"")
            continue
        allowed = rows[folder]
        name = ALIASES.get(name, name)
        if name in defined:
            other = defined[name]
            used.setdefault(folder, set()).add(other)
            if other != folder and not any(other == f or (f.endswith("/*") and other.startswith(f[:-1]))
                                           for f in (n.rstrip("/") for n in CELL.findall(allowed))):
                problems.append(f"{rel}/CMakeLists.txt: {target} links {name} ({other}/), "
                                f"which the row of {folder}/ does not name")
        elif name in EXTERNAL:
            if EXTERNAL[name] and EXTERNAL[name] not in allowed:
                problems.append(f"{rel}/CMakeLists.txt: {target} links {name}, "
                                f"but the row of {folder}/ does not name {EXTERNAL[name]}")
        else:
            problems.append(f"{rel}/CMakeLists.txt: {target} links {name}: neither a target of the tree "
                            f"nor an outside library check_architecture.py knows")
    for folder, allowed in rows.items():
        for n in CELL.findall(allowed):
            n = n.rstrip("/")
            if n.startswith(("plugin/", "world/")) and not n.endswith("*") and n in rows \
                    and folder in used and n not in used[folder]:
                problems.append(f"docs/architecture.md: the row of {folder}/ names {n}, which no target of it links")
    return problems


# ---- self-test ----

def write(root, path, text):
    full = os.path.join(root, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w", encoding="utf-8") as f:
        f.write(text)


DOC = """# x
## Map
| folder | owns | may include |
|---|---|---|
| `plugin/a/` | a | Eigen |
| `plugin/b/` | b | `plugin/a`, yaml-cpp |
| `world/host/` | host | `plugin/a`, `plugin/b` |
## Host layers
| layer | owns | may include |
|---|---|---|
| `util/` | u | — |
| `run/` | r | `util/` |
"""


def self_test():
    failures = []
    with tempfile.TemporaryDirectory() as root:
        write(root, "docs/architecture.md", DOC)
        write(root, "plugin/a/CMakeLists.txt", "pb_add_core_library(pb_a x.cpp)\n"
                                               "target_link_libraries(pb_a PUBLIC Eigen3::Eigen)\n")
        write(root, "plugin/b/CMakeLists.txt", "add_library(pb_b x.cpp)\ntarget_link_libraries(pb_b PUBLIC pb_a yaml-cpp)\n")
        write(root, "world/host/CMakeLists.txt", "add_library(pb_host x.cpp)\n"
                                                 "target_link_libraries(pb_host PRIVATE pb_a\n  pb_b)\n")
        write(root, "world/host/src/util/f.cpp", '#include "pushbench/host/util/f.hpp"\n')
        write(root, "world/host/src/run/r.cpp", '#include "pushbench/host/util/f.hpp"\n#include "r.hpp"\n')
        if check_targets(root) or check_includes(root):
            failures.append(f"a clean tree: {check_targets(root) + check_includes(root)}")
        write(root, "world/host/src/util/g.cpp", '#include "pushbench/host/run/r.hpp"\n')
        write(root, "world/host/src/misc/h.cpp", '#include "pushbench/host/f.hpp"\n')
        got = check_includes(root)
        for want in ("g.cpp:1: pushbench/host/run/r.hpp: layer util may not include run",
                     "misc/h.cpp: in no layer"):
            if not any(want in p for p in got):
                failures.append(f"includes: not found: {want} in {got}")
        write(root, "plugin/a/CMakeLists.txt", "pb_add_core_library(pb_a x.cpp)\n"
                                               "target_link_libraries(pb_a PUBLIC Eigen3::Eigen pb_b NLopt::nlopt)\n")
        write(root, "world/host/CMakeLists.txt", "add_library(pb_host x.cpp)\ntarget_link_libraries(pb_host PRIVATE pb_a)\n")
        got = check_targets(root)
        for want in ("pb_a links pb_b (plugin/b/), which the row of plugin/a/ does not name",
                     "pb_a links NLopt::nlopt, but the row of plugin/a/ does not name NLopt",
                     "the row of world/host/ names plugin/b, which no target of it links"):
            if not any(want in p for p in got):
                failures.append(f"targets: not found: {want} in {got}")
    for f in failures:
        print("self-test: " + f)
    return 1 if failures else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 3 or sys.argv[2] not in ("includes", "targets"):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    problems = (check_includes if sys.argv[2] == "includes" else check_targets)(sys.argv[1])
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
