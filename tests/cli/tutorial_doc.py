#!/usr/bin/env python3
"""docs/tutorial.md says what its files and tools do; this checks that it still does.

    tutorial_doc.py JCFC ROOT WORK

Conventions of docs/tutorial.md (the test is their only reader):
- A step file is shown whole: a line `Step file [tutorial/steps/NAME.json](tutorial/steps/NAME.json):`,
  then (after blank lines) a ```json block whose text is that file, byte for byte. Every ```json
  block of the tutorial is such a block, and every file of docs/tutorial/steps/ is shown once.
- Every step's picture is embedded as images/tutorial/NAME.png; every picture in
  docs/images/tutorial/ belongs to a step, and every picture embedded exists.
- A ```text block whose first line is `$ build/bin/jcfc ARGS` is jcfc's output for ARGS (check or
  compile, run in ROOT; `-o /tmp/x.bundle` goes to WORK): each of its other lines, except `  ...`
  (a cut), is a whole line of what jcfc prints on stdout or stderr.
Prints ok/FAIL per check; exit 1 if any failed.
"""
import re
import shlex
import subprocess
import sys
from pathlib import Path

STEP_LINE = re.compile(r"^Step file \[tutorial/steps/([^\]/]+\.json)\]\(tutorial/steps/\1\):$")
IMAGE = re.compile(r"\]\((images/tutorial/[^)]+\.png)\)")


def fences(lines):
    """(index of the opening line, info string, body lines) of each fenced block."""
    i = 0
    while i < len(lines):
        if lines[i].startswith("```"):
            info, start = lines[i][3:].strip(), i
            j = i + 1
            while j < len(lines) and lines[j] != "```":
                j += 1
            yield start, info, lines[i + 1:j]
            i = j + 1
        else:
            i += 1


def main():
    jcfc, root, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    doc = (root / "docs/tutorial.md").read_text(encoding="utf-8")
    lines = doc.split("\n")
    failed = False

    def check(name, ok, why=""):
        nonlocal failed
        print(f"ok: {name}" if ok else f"FAIL: {name}{': ' + why if why else ''}")
        failed |= not ok

    steps = sorted(p.name for p in (root / "docs/tutorial/steps").glob("*.json"))
    shown = []
    for start, info, body in fences(lines):
        if info != "json":
            continue
        k = start - 1
        while k >= 0 and lines[k] == "":
            k -= 1
        m = STEP_LINE.match(lines[k]) if k >= 0 else None
        if not m:
            check(f"the json block at docs/tutorial.md:{start + 1} names its step file", False,
                  "precede it with `Step file [tutorial/steps/NAME.json](tutorial/steps/NAME.json):`")
            continue
        name = m.group(1)
        shown.append(name)
        path = root / "docs/tutorial/steps" / name
        text = "\n".join(body) + "\n"
        check(f"docs/tutorial.md:{start + 1} shows docs/tutorial/steps/{name} as it is",
              path.is_file() and path.read_text(encoding="utf-8") == text,
              "missing" if not path.is_file() else "the block differs from the file")
    for name in steps:
        check(f"docs/tutorial/steps/{name} is shown once in docs/tutorial.md", shown.count(name) == 1,
              f"shown {shown.count(name)} times")

    embedded = IMAGE.findall(doc)
    for image in embedded:
        check(f"{image} exists", (root / "docs" / image).is_file())
    pictures = sorted(p.name for p in (root / "docs/images/tutorial").glob("*.png"))
    for name in steps:
        image = f"images/tutorial/{name[:-5]}.png"
        check(f"{image} is embedded", image in embedded)
    for picture in pictures:
        check(f"docs/images/tutorial/{picture} belongs to a step", picture[:-4] + ".json" in steps)

    bundle = str(work / "x.bundle")
    for start, info, body in fences(lines):
        if info != "text" or not body or not body[0].startswith("$ build/bin/jcfc "):
            continue
        args = shlex.split(body[0][len("$ build/bin/jcfc "):])
        where = f"docs/tutorial.md:{start + 2}: jcfc {' '.join(args)}"
        if not args or args[0] not in ("check", "compile"):
            check(where, False, "only jcfc check and jcfc compile are run")
            continue
        args = [bundle if a == "/tmp/x.bundle" else a for a in args]
        if args[0] == "compile":
            args.append("--no-cache")
        run = subprocess.run([jcfc] + args, cwd=root, capture_output=True, text=True)
        printed = set((run.stdout + run.stderr).replace(bundle, "/tmp/x.bundle").split("\n"))
        missing = [l for l in body[1:] if l.strip() != "..." and l not in printed]
        check(f"{where}: the doc's {len(body) - 1} lines are what it prints", not missing,
              "not printed (any more):\n  " + "\n  ".join(missing))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
