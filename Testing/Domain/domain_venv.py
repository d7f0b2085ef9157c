#!/usr/bin/env python3
"""domain_venv.py - the virtual environment of Testing/Domain's tests: PyPI
`triangle` (Shewchuk's Triangle 1.6) and `numpy`, made once under the build
tree (ctest fixture Domain.Venv; Testing/Benchmarks/run_benchmarks.py makes its
own the same way).

    python3 domain_venv.py VENV      make VENV if it is not usable yet

Exit 0 when VENV's python imports triangle and numpy (its versions printed);
SKIP_CODE (77) with a line "SKIPPED: ..." when the venv cannot be made (no
venv module, pip or the package index unavailable): the ctest is then
skipped, never passed.

usable() and ensure() take the packages and the import check as arguments,
so that another venv of the test suite is made the same way
(Testing/Layout/function_lengths.py: lizard).
"""

import os
import subprocess
import sys

SKIP_CODE = 77
PACKAGES = ["triangle", "numpy"]
_CHECK = "import triangle, numpy; print('triangle', getattr(triangle, '__version__', '?'), 'numpy', numpy.__version__)"


def python_of(venv):
    return os.path.join(venv, "bin", "python")


def usable(venv, packages=PACKAGES, check=_CHECK):
    """(python, versions) when VENV's python runs `check` (an import of
    `packages` printing their versions), else (None, why)."""
    python = python_of(venv)
    if not os.path.exists(python):
        return None, "no virtual environment at %s" % venv
    done = subprocess.run([python, "-c", check], capture_output=True, text=True)
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["exit status %d" % done.returncode])[-1]
        return None, "%s cannot import %s (%s)" % (python, " and ".join(packages), last)
    return python, done.stdout.strip()


def run_in_venv(venv, script, skip_hint):
    """Run `script` again (this process is replaced) with VENV's python and
    the same arguments plus --in-venv, where `import triangle` works. Returns
    SKIP_CODE, after a line "SKIPPED: ... (skip_hint)", when VENV is not
    usable; never returns otherwise."""
    python, why = usable(os.path.abspath(venv))
    if python is None:
        print("SKIPPED: Triangle not available (%s; %s)" % (why, skip_hint), flush=True)
        return SKIP_CODE
    sys.stdout.flush()
    os.execv(python, [python, os.path.abspath(script)] + sys.argv[1:] + ["--in-venv"])


def ensure(venv, packages=PACKAGES, check=_CHECK):
    """Make VENV with `packages` from the package index unless it already
    passes `check`: (python, versions), or (None, why) when it cannot."""
    python, versions = usable(venv, packages, check)
    if python:
        return python, versions
    print("setting up %s: %s -m venv, pip install %s" % (venv, sys.executable, " ".join(packages)), flush=True)
    steps = [[sys.executable, "-m", "venv", venv],
             [python_of(venv), "-m", "pip", "install", "--quiet", "--disable-pip-version-check"] + list(packages)]
    for step in steps:
        try:
            done = subprocess.run(step, capture_output=True, text=True, timeout=240)
        except subprocess.TimeoutExpired:
            return None, "`%s` took more than 240 s" % " ".join(step[:4])
        if done.returncode != 0:
            last = (done.stderr.strip().splitlines() or ["exit status %d" % done.returncode])[-1]
            return None, "`%s` failed (%s)" % (" ".join(step[:4]), last)
    return usable(venv, packages, check)


def main():
    if len(sys.argv) != 2:
        print("usage: domain_venv.py VENV", file=sys.stderr)
        return 2
    python, what = ensure(os.path.abspath(sys.argv[1]))
    if python is None:
        print("SKIPPED: Triangle not available: %s" % what)
        return SKIP_CODE
    print("venv %s: %s" % (python, what))
    return 0


if __name__ == "__main__":
    sys.exit(main())
