#!/usr/bin/env python3
"""check_tool.py - the tool ruppert-mesh against the option and statistic
tables it prints with --describe (ctest Contract.Tool, issue 20).

    python3 check_tool.py RUPPERT_MESH DATA_DIR WORK_DIR

Checks, for every option of MeshOptionTable.h with tool flags:
  - --help has one entry for it: a line that starts with its spellings and
    the value's placeholder ("  -q, --min-angle DEG ...");
  - Real and Integer: the minimum and the maximum are accepted, and minimum - 1
    (and maximum + 1 where the maximum is finite and not 2^53) exit with
    status 2 and one stderr line naming the spelling and saying "out of
    range" (the range check runs while parsing: `--describe` after the
    option makes an accepted value cost no mesh);
  - Choice: every name and alias meshes Data/letter-a.poly and the --stats
    JSON's "options" reports the choice's name; a bogus name exits 2 with one
    line listing every name;
and for the statistic table, a mesh of letter-a with --stats (and one with
--smooth 2), not --quiet (the summary reads statistics by their names): the JSON has every statistic's key path, of a JSON type that
fits its kind (smoothing rows only with smoothing), and its "options" object
has exactly the keys of the options with tool flags plus "size_field", each
the table's default when no option is given (a choice by name, a flag as a
bool).

The tool's one spelling of its own: --max-memory also takes sizes (800M, 2G)
and "none" for the table's -1; for it the check is also that "none" is
accepted (the JSON reports -1), besides the table's range as for the rest.

Exit 0 when all agree, 1 otherwise.
"""

import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import contract_table  # noqa: E402

EXIT_USAGE = 2
# Options with tool flags whose values the tool spells its own way (see above).
OWN_SPELLING = {"max_memory"}


def run(tool, args, timeout=60):
    return subprocess.run([tool] + args, capture_output=True, text=True, timeout=timeout)


def printed(value):
    """A number as the command line takes it: 45 not 45.0, 1e-06 as repr."""
    return str(int(value)) if float(value).is_integer() else repr(value)


def check_help(checks, tool, rows):
    done = run(tool, ["--help"])
    checks.check(done.returncode == 0, "--help exited %d" % done.returncode)
    lines = done.stdout.splitlines()
    for row in rows:
        names = contract_table.spellings(row)
        placeholder = row["tool_flags"].split(" ", 1)[1] if " " in row["tool_flags"] else ""
        # An entry of the help: the spellings start the line.
        pattern = r"^\s*" + r",\s*".join(re.escape(n) for n in names) + r"(?![\w-])"
        if placeholder:
            pattern += r"\s+" + re.escape(placeholder) + r"(?!\w)"
        found = [line for line in lines if re.search(pattern, line)]
        checks.check(len(found) == 1, "--help: %d entries for %r (option %s), want 1"
                     % (len(found), row["tool_flags"], row["key"]))


def check_refused(checks, done, what, spelling, words):
    """An exit with status 2 and one stderr line naming spelling and saying words."""
    lines = done.stderr.strip().splitlines()
    checks.check(done.returncode == EXIT_USAGE, "%s: exit status %d, want %d (stderr: %r)"
                 % (what, done.returncode, EXIT_USAGE, done.stderr.strip()))
    if checks.check(len(lines) == 1, "%s: %d stderr lines, want 1: %r" % (what, len(lines), done.stderr)):
        for word in [spelling] + words:
            checks.check(word in lines[0], "%s: the message does not say %r: %r" % (what, word, lines[0]))


def check_ranges(checks, tool, rows, poly, out):
    for row in rows:
        if row["kind"] not in ("real", "integer"):
            continue
        names = contract_table.spellings(row)
        long_name = names[-1]
        if row["key"] in OWN_SPELLING:
            stats = mesh_stats(checks, tool, poly, os.path.dirname(out), "max-memory-none", [long_name, "none"])
            if stats is not None:
                got = stats.get("options", {}).get(row["key"])
                checks.check(got == row["minimum"], "%s none: the --stats options say %s=%r, want the table's %r"
                             % (long_name, row["key"], got, row["minimum"]))
        accepted = [row["minimum"]]
        refused = [row["minimum"] - 1]
        if not contract_table.unbounded_maximum(row):
            accepted.append(row["maximum"])
            refused.append(row["maximum"] + 1)
        for value in accepted:
            done = run(tool, [long_name, printed(value), "--describe"])
            checks.check(done.returncode == 0, "%s %s (in the table's range [%s, %s]) refused: exit %d, %s"
                         % (long_name, printed(value), row["minimum"], row["maximum"], done.returncode,
                            done.stderr.strip()))
        for name in names:
            for value in refused:
                what = "%s %s (the table's range is [%s, %s])" % (name, printed(value), row["minimum"], row["maximum"])
                check_refused(checks, run(tool, [poly, out, name, printed(value)]), what, name, ["out of range"])


def mesh_stats(checks, tool, poly, work, label, args, quiet=True):
    """The --stats JSON of one mesh of poly with args; None if the tool failed.
    Not quiet: the summary is printed too (it reads statistics by name)."""
    out = os.path.join(work, label + ".vtu")
    stats = os.path.join(work, label + ".json")
    if os.path.exists(stats):
        os.remove(stats)
    done = run(tool, [poly, out, "--stats", stats] + (["--quiet"] if quiet else []) + args)
    if not checks.check(done.returncode == 0, "%s: ruppert-mesh %s %s: exit %d: %s" % (
            label, os.path.basename(poly), " ".join(args) or "(no option)", done.returncode, done.stderr.strip())):
        return None
    checks.check(quiet or "triangles" in done.stdout, "%s: no summary on stdout: %r" % (label, done.stdout))
    with open(stats) as f:
        return json.load(f)


def check_choices(checks, tool, rows, poly, work):
    for row in rows:
        if row["kind"] != "choice":
            continue
        long_name = contract_table.spellings(row)[-1]
        names = [c["name"] for c in row["choices"]]
        spelled = [(c["name"], c["name"]) for c in row["choices"]]
        spelled += [(c["alias"], c["name"]) for c in row["choices"] if c["alias"]]
        for text, name in spelled:
            stats = mesh_stats(checks, tool, poly, work, "%s-%s" % (row["key"], text), [long_name, text])
            if stats is not None:
                got = stats.get("options", {}).get(row["key"])
                checks.check(got == name, "%s %s: the --stats options say %s=%r, want %r"
                             % (long_name, text, row["key"], got, name))
        done = run(tool, [poly, os.path.join(work, "bogus.vtu"), long_name, "bogus-choice"])
        check_refused(checks, done, "%s bogus-choice" % long_name, long_name, ["bogus-choice"] + names)
        if done.stderr.strip():
            listed = done.stderr.strip().splitlines()[0].rsplit(" one of ", 1)[-1]
            checks.check(listed == ", ".join(names), "%s bogus-choice: lists %r, want the table's names %r"
                         % (long_name, listed, ", ".join(names)))


def statistic(stats, key):
    node = stats
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return KeyError
        node = node[part]
    return node


def fits(kind, value):
    if kind == "count":
        return isinstance(value, int) and not isinstance(value, bool)
    if kind == "real":
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind == "flag":
        return isinstance(value, bool)
    if kind == "text":
        return isinstance(value, str)
    if kind == "histogram":
        return isinstance(value, list) and len(value) == 12 and all(isinstance(v, int) for v in value)
    if kind == "places":
        return isinstance(value, list) and all(isinstance(v, dict) and {"x", "y", "z", "cause"} <= set(v)
                                               for v in value)
    return False


def table_default(row):
    """The table's default as the --stats JSON writes it."""
    if row["kind"] == "choice":
        return next(c["name"] for c in row["choices"] if c["value"] == row["default"])
    if row["kind"] == "flag":
        return bool(row["default"])
    if row["kind"] == "text":
        return ""
    return row["default"]


def check_statistics(checks, tool, table, rows, poly, work):
    for label, args, smoothed in (("defaults", [], False), ("smooth-2", ["--smooth", "2"], True)):
        stats = mesh_stats(checks, tool, poly, work, label, args, quiet=False)
        if stats is None:
            continue
        for row in table["statistics"]:
            value = statistic(stats, row["key"])
            if row["only_with_smoothing"] and not smoothed:
                checks.check(value is KeyError, "%s: the JSON has %s without smoothing" % (label, row["key"]))
                continue
            if checks.check(value is not KeyError, "%s: the --stats JSON has no %s (statistic %s)"
                            % (label, row["key"], row["vtk_array"])):
                checks.check(fits(row["kind"], value), "%s: %s = %r is not a %s"
                             % (label, row["key"], value, row["kind"]))
        if smoothed:
            checks.check(statistic(stats, "smoothing.sweeps") not in (KeyError, 0),
                         "%s: smoothing.sweeps is %r" % (label, statistic(stats, "smoothing.sweeps")))
        options = stats.get("options", {})
        wanted = sorted([row["key"] for row in rows] + ["size_field"])
        checks.check(sorted(options) == wanted, "%s: the --stats options keys %s, want %s (missing %s, extra %s)"
                     % (label, sorted(options), wanted, sorted(set(wanted) - set(options)),
                        sorted(set(options) - set(wanted))))
        for row in rows:
            if row["key"] not in options:
                continue
            want = 2 if label == "smooth-2" and row["key"] == "smooth" else table_default(row)
            got = options[row["key"]]
            # bool is an int in Python: a flag must be a bool, a number must not be one.
            same = got == want and isinstance(got, bool) == isinstance(want, bool)
            checks.check(same, "%s: the --stats options say %s=%r, the table's default is %r"
                         % (label, row["key"], got, want))


def main():
    if len(sys.argv) != 4:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    tool, data, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    poly = os.path.join(data, "letter-a.poly")
    table = contract_table.describe(tool)
    rows = [row for row in table["options"] if row["tool_flags"]]
    checks = contract_table.Checks("Contract.Tool")
    checks.check(len(rows) > 10, "only %d options have tool flags" % len(rows))
    check_help(checks, tool, rows)
    check_ranges(checks, tool, rows, poly, os.path.join(work, "refused.vtu"))
    check_choices(checks, tool, rows, poly, work)
    check_statistics(checks, tool, table, rows, poly, work)
    return checks.finish()


if __name__ == "__main__":
    contract_table.main_guard(main)
