#!/usr/bin/env python3
"""function_lengths.py - the layout rule "functions one can hold": no C++
function in the given folders longer than a given number of lines.

    python3 function_lengths.py setup VENV
    python3 function_lengths.py check --venv VENV --max-lines N --root SOURCE_DIR DIR...

setup makes VENV, a virtual environment with PyPI `lizard` (a function
parser for C++ and other languages), the way Testing/Domain/domain_venv.py
makes the Triangle venv: once, under the build tree (ctest fixture
Layout.Venv). check runs lizard from VENV over the C++ sources (.h, .cxx,
...) under each DIR of SOURCE_DIR and lists every function longer than N
lines, longest first, as

    Filters/vtkRuppertMeshFilter.cxx:404-626: vtkRuppertMeshFilter::MeshWhole, 223 lines (203 NLOC)

A function's length is its span, from the line its signature starts on to
its closing brace, comments and blank lines included: what a reader has to
hold. lizard's NLOC (lines with code) is printed beside it and is never the
larger of the two, so a function within the span is within NLOC too.

Exit 0 when no function is too long; 1 when some are (or lizard cannot
read the sources); SKIP_CODE (77) with a line "SKIPPED: ..." when the venv
cannot be made (no venv module, pip or the package index unavailable): the
ctest is then skipped, never passed.
"""

import argparse
import csv
import io
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "Domain"))
import domain_venv  # noqa: E402

SKIP_CODE = domain_venv.SKIP_CODE
PACKAGES = ["lizard"]
_CHECK = "import importlib.metadata as m, lizard; print('lizard', m.version('lizard'))"


def setup(venv):
    python, what = domain_venv.ensure(os.path.abspath(venv), PACKAGES, _CHECK)
    if python is None:
        print("SKIPPED: lizard not available: %s" % what)
        return SKIP_CODE
    print("venv %s: %s" % (python, what))
    return 0


def functions(python, root, folders):
    """(file, first line, last line, name, span, nloc) of every C++ function
    lizard finds under root/folder for each folder; paths relative to root."""
    # -l cpp: C and C++ files only (.c, .cc, .cpp, .cxx, .h, .hpp, ...).
    done = subprocess.run([python, "-m", "lizard", "--csv", "-l", "cpp"] + folders,
                          cwd=root, capture_output=True, text=True)
    if not done.stdout.strip():
        last = (done.stderr.strip().splitlines() or ["exit status %d" % done.returncode])[-1]
        raise RuntimeError("lizard found no function under %s (%s)" % (", ".join(folders), last))
    found = []
    # One row per function: NLOC, CCN, tokens, parameters, length, location,
    # file, name, long name, first line, last line.
    for row in csv.reader(io.StringIO(done.stdout)):
        nloc, span, path, name, first, last = int(row[0]), int(row[4]), row[6], row[7], int(row[9]), int(row[10])
        found.append((os.path.normpath(path), first, last, name, span, nloc))
    return found


def check(args):
    python, why = domain_venv.usable(os.path.abspath(args.venv), PACKAGES, _CHECK)
    if python is None:
        print("SKIPPED: lizard not available (%s; the ctest Layout.Venv makes the venv)" % why)
        return SKIP_CODE
    try:
        found = functions(python, args.root, args.folders)
    except RuntimeError as error:
        print("FAILED: %s" % error)
        return 1
    too_long = sorted((f for f in found if f[4] > args.max_lines), key=lambda f: (-f[4], f[0], f[1]))
    for path, first, last, name, span, nloc in too_long:
        print("%s:%d-%d: %s, %d lines (%d NLOC)" % (path, first, last, name, span, nloc))
    longest = max(found, key=lambda f: f[4])
    print("%d functions in %s; the longest: %s, %d lines (%s:%d)"
          % (len(found), ", ".join(args.folders), longest[3], longest[4], longest[0], longest[1]))
    if too_long:
        print("FAILED: %d function(s) longer than %d lines: split each into named steps"
              % (len(too_long), args.max_lines))
        return 1
    print("every function within %d lines" % args.max_lines)
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    make = commands.add_parser("setup", help="make the venv with lizard")
    make.add_argument("venv")
    rule = commands.add_parser("check", help="list the functions longer than --max-lines")
    rule.add_argument("--venv", required=True)
    rule.add_argument("--max-lines", type=int, required=True)
    rule.add_argument("--root", required=True, help="the source tree; DIRs and the paths printed are relative to it")
    rule.add_argument("folders", nargs="+", metavar="DIR")
    args = parser.parse_args()
    if args.command == "setup":
        return setup(args.venv)
    return check(args)


if __name__ == "__main__":
    sys.exit(main())
