#!/usr/bin/env python3
"""The layering check (issue 12): reads every #include of the library, the solvers and the CLI and
fails on an include against the allowed directions

    core -> ins -> estimators | solvers -> harness -> cli,   io beside harness (at the edge),
    sim on core and ins only

i.e. an area may include itself and the areas listed for it below, nothing else; yaml-cpp only in
io/ and cli/; Ceres only in solvers/; matio (<matio.h>) only in io/. Usage: check_layering.py [ROOT]; --self-test checks the
checker on a tree of its own with one forbidden include of each kind. Exit 0 clean, 1 violations.
"""
import os
import re
import sys
import tempfile

ALLOWED = {
    "core": {"core"},
    "ins": {"core", "ins"},
    "sim": {"core", "ins", "sim"},
    "estimators": {"core", "ins", "estimators"},
    "solvers": {"core", "ins", "estimators", "solvers"},
    "harness": {"core", "ins", "estimators", "harness"},
    # io is the edge to files: it reads and writes what every layer below it defines, the
    # comparison's options included; nothing below it (and not harness) includes it.
    "io": {"core", "ins", "sim", "estimators", "harness", "io"},
    "cli": {"core", "ins", "sim", "estimators", "solvers", "harness", "io", "cli"},
}
THIRD_PARTY = {"yaml-cpp": {"io", "cli"}, "ceres": {"solvers"}, "matio": {"io"}}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')


def area_of(rel):
    parts = rel.split("/")
    if parts[0] in ("src", "include") and len(parts) > 2:
        area = parts[2] if parts[0] == "include" else parts[1]
        return area if area in ALLOWED else None
    if parts[0] == "solvers":
        return "solvers"
    return None


def check(root):
    problems = []
    for top in ("src", "include", "solvers"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                area = area_of(rel)
                if area is None:
                    continue
                with open(path, encoding="utf-8", errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        inc = m.group(1)
                        first = inc.split("/")[0]
                        if first == "driftlab" and "/" in inc:
                            target = inc.split("/")[1]
                            if target in ALLOWED and target not in ALLOWED[area]:
                                problems.append(f"{rel}:{lineno}: {area}/ includes {inc} "
                                                f"({target}/ is not below {area}/)")
                        for lib, users in THIRD_PARTY.items():
                            # a directory (<ceres/ceres.h>) or a header of its own (<matio.h>)
                            named = first == lib or first.startswith(lib + ".") or first.startswith(lib + "_")
                            if named and area not in users:
                                problems.append(f"{rel}:{lineno}: {area}/ includes {inc} "
                                                f"(only {', '.join(sorted(users))} may)")
    return problems


def self_test():
    cases = {
        "include/driftlab/ins/a.h": '#include "driftlab/io/flight_loader.h"\n',
        "src/estimators/b.cpp": '#include "driftlab/harness/compare.h"\n',
        "src/core/c.cpp": "#include <yaml-cpp/yaml.h>\n",
        "src/harness/d.cpp": "#include <ceres/ceres.h>\n",
        "src/cli/e.cpp": "#include <matio.h>\n",
        "include/driftlab/core/ok.h": '#include "driftlab/core/time.h"\n#include <vector>\n',
        "src/io/ok.cpp": '#include "driftlab/estimators/estimator.h"\n#include <yaml-cpp/yaml.h>\n'
                         "#include <matio.h>\n",
        "solvers/ok.cpp": '#include <ceres/ceres.h>\n#include "driftlab/ins/strapdown.h"\n',
    }
    with tempfile.TemporaryDirectory() as root:
        for rel, text in cases.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        problems = check(root)
    expected = {"include/driftlab/ins/a.h", "src/estimators/b.cpp", "src/core/c.cpp",
                "src/harness/d.cpp", "src/cli/e.cpp"}
    found = {p.split(":")[0] for p in problems}
    if found != expected or len(problems) != 5:
        print("check_layering self-test FAILED: expected violations in", sorted(expected),
              "found", problems)
        return 1
    print("check_layering self-test passed: 5 forbidden includes found, 3 allowed files clean")
    return 0


def main():
    if "--self-test" in sys.argv[1:]:
        return self_test()
    args = [a for a in sys.argv[1:] if not a.startswith("-")]
    root = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    problems = check(root)
    for p in problems:
        print("layering:", p)
    if problems:
        print(f"layering: {len(problems)} forbidden include(s) (tools/check_layering.py)")
        return 1
    print("layering: clean")
    return 0


if __name__ == "__main__":
    sys.exit(main())
