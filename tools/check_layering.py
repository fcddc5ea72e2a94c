#!/usr/bin/python3
"""The include rules of the source tree (docs/ARCHITECTURE.md), checked.

    tools/check_layering.py     # exit 1 naming every include that breaks a rule

The link graph (tools/architecture.py) says which library may use which; these
rules say what a folder's files may #include, so that a header cannot reach
past the seam that the link graph draws:

  * the runtime of the vergence component and the libraries it serves the real
    head with (src/vergence, src/cameras, src/head, components/vergence_component)
    include nothing of the simulator (src/sim) or the rig (src/rig). The one
    exception is the component's --train mode (train.cpp), which learns on the
    in-process simulated rig by design;
  * the real axis client (src/can) includes nothing of the drive emulator
    (src/emulator), the simulator or the rig;
  * src/common includes only src/common; src/head only src/head and src/common;
  * no process folder under components/ includes another's files.
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCES = (".h", ".hpp", ".cpp", ".cc", ".c")

# (folders the rule applies to, files exempt with the reason, include prefixes forbidden or allowed)
NO_SIMULATOR = {
    "folders": ["src/vergence", "src/cameras", "src/head", "components/vergence_component"],
    "exempt": {"components/vergence_component/train.cpp": "--train learns on the in-process simulated rig"},
    "forbidden": ["sim/", "rig/"],
}
# The real axis client: nothing of the drive emulator or the simulator.
REAL_CLIENT = {
    "folders": ["src/can"],
    "forbidden": ["emulator/", "sim/", "rig/"],
}
ONLY = [
    ("src/common", ["common/"]),
    ("src/head", ["head/", "common/"]),
]


def files_under(folder):
    for base, _, names in os.walk(os.path.join(ROOT, folder)):
        for n in sorted(names):
            if n.endswith(SOURCES):
                path = os.path.join(base, n)
                yield os.path.relpath(path, ROOT), path


def includes(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield number, m.group(1)


def project_include(target, rel):
    """True when `target` names a file of the project (not a generated or system header)."""
    here = os.path.dirname(os.path.join(ROOT, rel))
    return any(os.path.exists(os.path.join(d, target)) for d in (here, os.path.join(ROOT, "src"), ROOT,
                                                                  os.path.join(ROOT, "components"), os.path.join(ROOT, "tests")))


def main():
    problems = []
    for folder in NO_SIMULATOR["folders"]:
        for rel, path in files_under(folder):
            if rel in NO_SIMULATOR["exempt"]:
                continue
            for number, target in includes(path):
                if any(target.startswith(p) for p in NO_SIMULATOR["forbidden"]):
                    problems.append(f"{rel}:{number}: includes \"{target}\": the vergence runtime and the real "
                                    "head's libraries use nothing of src/sim or src/rig")
    for folder in REAL_CLIENT["folders"]:
        for rel, path in files_under(folder):
            for number, target in includes(path):
                if any(target.startswith(p) for p in REAL_CLIENT["forbidden"]):
                    problems.append(f"{rel}:{number}: includes \"{target}\": the real axis client (src/can) uses "
                                    "nothing of the drive emulator (src/emulator) or the simulator")
    for folder, allowed in ONLY:
        for rel, path in files_under(folder):
            for number, target in includes(path):
                own_folder = os.path.exists(os.path.join(os.path.dirname(path), target))
                if own_folder or not project_include(target, rel):
                    continue
                if not any(target.startswith(p) for p in allowed):
                    problems.append(f"{rel}:{number}: includes \"{target}\": {folder} may include only "
                                    + ", ".join(allowed))
    components = os.path.join(ROOT, "components")
    names = sorted(d for d in os.listdir(components) if os.path.isdir(os.path.join(components, d)))
    for name in names:
        for rel, path in files_under(os.path.join("components", name)):
            for number, target in includes(path):
                head = target.split("/", 1)[0]
                if head == name or head not in names or "/" not in target:
                    continue
                in_component = os.path.exists(os.path.join(components, target))
                in_library = os.path.exists(os.path.join(ROOT, target)) or os.path.exists(os.path.join(ROOT, "src", target))
                if in_component and not in_library:
                    problems.append(f"{rel}:{number}: includes \"{target}\", a file of another process "
                                    f"(components/{head}); shared code belongs in a library")
    for p in problems:
        print(p)
    if problems:
        print(f"check_layering: {len(problems)} include(s) break the rules (tools/check_layering.py)")
        return 1
    print("check_layering: every include follows the rules")
    return 0


if __name__ == "__main__":
    sys.exit(main())
