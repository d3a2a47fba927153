#!/usr/bin/env python3
"""Checks the module arrows of design.md section 2 (who may include whom).

Two things must follow the arrows: every #include "X/..." in src/Y/ and apps/, and the modules
each shockfrac_module(Y ...) call in CMakeLists.txt links. A module may use the modules its arrow
names and, through them, what they may use (fluid -> waveform -> core); io may take from fluid,
solid and coupling only their option structs (*_options.hpp). Prints every violation and exits 1.

Usage: check_module_arrows.py [SOURCE_DIR]    (default: the repository holding this script)
       check_module_arrows.py --self-test     (a broken and a clean tree: the check must tell them)
"""
import re
import sys
import tempfile
from pathlib import Path

# design.md section 2, arrows pointing down.
ARROWS = {
    "apps": ["run", "study", "io", "par"],
    "study": ["run", "io"],
    "run": ["coupling", "fluid", "solid", "waveform", "diagnostics", "io", "par"],
    "coupling": ["fluid", "solid"],
    "diagnostics": ["fluid", "solid"],
    "fluid": ["waveform", "core"],
    "solid": ["core"],
    "io": ["core", "waveform", "fluid", "solid", "coupling"],
    "waveform": ["core"],
    "par": ["core"],
    "core": [],
}
# io -> "the modules' option structs and plain data views": option headers only from these.
OPTIONS_ONLY = {"io": {"fluid", "solid", "coupling"}}

INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]+"([a-z_]+)/([^"]+)"', re.MULTILINE)
MODULE_CALL = re.compile(r"^[ \t]*shockfrac_module\(([^)]*)\)", re.MULTILINE)


def reachable(module):
    """The modules `module` may use: its arrows and theirs, transitively."""
    seen, todo = set(), list(ARROWS.get(module, []))
    while todo:
        m = todo.pop()
        if m not in seen:
            seen.add(m)
            todo.extend(ARROWS.get(m, []))
    return seen


def arrow_text(module):
    return f"{module} -> {', '.join(ARROWS[module]) or 'nothing'}"


def include_violations(root):
    errors = []
    folders = [p for p in sorted((root / "src").iterdir()) if p.is_dir()]
    if (root / "apps").is_dir():
        folders.append(root / "apps")
    for folder in folders:
        module = folder.name
        if module not in ARROWS:
            errors.append(f"{folder.relative_to(root)}: module '{module}' has no arrows; add it "
                          "to design.md section 2 and to ARROWS in this script")
            continue
        allowed = reachable(module) | {module}
        for source in sorted(folder.rglob("*.[ch]pp")):
            text = source.read_text(encoding="utf-8", errors="replace")
            for match in INCLUDE.finditer(text):
                target, header = match.group(1), match.group(2)
                if target not in ARROWS:
                    continue  # a header of the module's own folder ("plot_script.hpp"), not a module
                line = text.count("\n", 0, match.start()) + 1
                where = f"{source.relative_to(root)}:{line}"
                if target not in allowed:
                    errors.append(f"{where}: {module} may not include {target}/{header} "
                                  f"({arrow_text(module)})")
                elif target in OPTIONS_ONLY.get(module, set()) and not header.endswith(
                        "_options.hpp"):
                    errors.append(f"{where}: {module} may include only the option structs of "
                                  f"{target} (*_options.hpp), not {target}/{header}")
    return errors


def link_violations(root):
    errors = []
    cmake = root / "CMakeLists.txt"
    text = cmake.read_text(encoding="utf-8")
    for match in MODULE_CALL.finditer(text):
        words = match.group(1).split()
        if not words:
            continue
        module, links = words[0], words[1:]
        line = text.count("\n", 0, match.start()) + 1
        if module not in ARROWS:
            errors.append(f"CMakeLists.txt:{line}: module '{module}' has no arrows")
            continue
        for dependency in links:
            if dependency not in reachable(module):
                errors.append(f"CMakeLists.txt:{line}: shockfrac_{module} may not link "
                              f"shockfrac_{dependency} ({arrow_text(module)})")
    return errors


def check(root):
    errors = include_violations(root) + link_violations(root)
    for e in errors:
        print(e)
    return errors


def self_test():
    """A tree with one violation of each kind must give exactly those; a clean one none."""
    def tree(base, files):
        for path, text in files.items():
            (base / path).parent.mkdir(parents=True, exist_ok=True)
            (base / path).write_text(text)
        return base

    clean = {
        "CMakeLists.txt": "shockfrac_module(core)\nshockfrac_module(fluid waveform core)\n",
        "src/core/a.hpp": "#pragma once\n",
        "src/fluid/f.cpp": '#include "fluid/f.hpp"\n#include "core/a.hpp"\n',
        "src/io/case.cpp": '#include "fluid/fluid_options.hpp"\n',
    }
    broken = dict(clean)
    broken["CMakeLists.txt"] += "shockfrac_module(solid core fluid)\n"
    broken["src/fluid/g.cpp"] = '#include <vector>\n\n#include "solid/mesh.hpp"\n'
    broken["src/io/vtk.cpp"] = '#include "fluid/fluid_solver.hpp"\n'
    with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
        good = check(tree(Path(a), clean))
        bad = check(tree(Path(b), broken))
    expected = ["src/fluid/g.cpp:3: fluid may not include solid/mesh.hpp",
                "src/io/vtk.cpp:1: io may include only the option structs of fluid",
                "CMakeLists.txt:3: shockfrac_solid may not link shockfrac_fluid"]
    missing = [e for e in expected if not any(line.startswith(e) for line in bad)]
    if good or missing or len(bad) != len(expected):
        print(f"self-test FAILED: clean tree gave {good}, broken tree missed {missing}")
        return 1
    print(f"self-test passed: the broken tree gave its {len(expected)} violations")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    errors = check(root)
    if errors:
        print(f"module arrows: {len(errors)} violation(s) of design.md section 2")
        return 1
    print("module arrows: every include and every module link follows design.md section 2")
    return 0


if __name__ == "__main__":
    sys.exit(main())
