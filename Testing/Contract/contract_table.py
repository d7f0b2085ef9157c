"""contract_table.py - the option and statistic tables as `ruppert-mesh
--describe` prints them (Filters/Engine/MeshOptionTable.h and
MeshStatisticTable.h), for the Contract checks; and the way they report.

Plain Python 3 (the system's python3 and ParaView's pvpython both import it:
a script's own folder is on sys.path).
"""

import json
import subprocess
import sys

# An Integer option without a bound of its own has the maximum 2^53
# (option::kLargestCount); a Real one has infinity, null in the JSON.
LARGEST_COUNT = 2.0 ** 53


def describe(tool):
    """The JSON of `tool --describe` (a dict: options, statistics, vertex_kinds)."""
    done = subprocess.run([tool, "--describe"], capture_output=True, text=True, timeout=60)
    if done.returncode != 0:
        raise SystemExit("FAIL: %s --describe exited %d: %s" % (tool, done.returncode, done.stderr.strip()))
    return json.loads(done.stdout)


def unbounded_maximum(row):
    """Whether the table gives option row no upper bound (null, or >= 2^53 for integers)."""
    maximum = row["maximum"]
    return maximum is None or (row["kind"] == "integer" and maximum >= LARGEST_COUNT)


def spellings(row):
    """The tool's spellings of option row, without the value's placeholder:
    ["-q", "--min-angle"] of "-q,--min-angle DEG"."""
    flags = row["tool_flags"]
    return flags.split(" ")[0].split(",") if flags else []


class Checks:
    """Collects failures; each one is a line naming what disagrees with the table."""

    def __init__(self, name):
        self.name = name
        self.failures = []
        self.count = 0

    def check(self, condition, message):
        self.count += 1
        if not condition:
            self.failures.append(message)
            print("FAIL: " + message, flush=True)
        return condition

    def finish(self):
        if self.failures:
            print("%s: %d of %d checks failed" % (self.name, len(self.failures), self.count))
            return 1
        print("%s: all %d checks passed" % (self.name, self.count))
        return 0


def main_guard(main):
    try:
        sys.exit(main())
    except SystemExit:
        raise
    except Exception:  # a crash of the check itself is a failure, with its traceback
        import traceback
        traceback.print_exc()
        sys.exit(1)
