#!/usr/bin/env python3
"""Fails when mrcov's own code holds a fused multiply-add instruction.

usage: no_fused_multiply_add.py OBJDUMP LIBRARY...

The build turns contraction off (-ffp-contract=off) and GCC's SLP vectoriser off, so that every
scalar operation is rounded as written; GCC's loop vectoriser can still fuse a multiply and an
add (vfmaddsub, from a loop over interleaved x and y), and the results would then depend on how
it packed the code. Eigen's vectorised exp fuses by design, and the density evaluation that
calls it is the one function allowed.
"""

import re
import subprocess
import sys

ALLOWED = ("mrcov::kernels::EvaluateDensity(",)
FUSED = re.compile(r"\tv?f(n?m(add|sub)|maddsub|msubadd)\d*[ps][sd]\b")
FUNCTION = re.compile(r"^[0-9a-f]+ <(.*)>:$")


def main() -> int:
    objdump, libraries = sys.argv[1], sys.argv[2:]
    offenders = {}
    for library in libraries:
        listing = subprocess.run(
            [objdump, "-d", "-C", "--no-show-raw-insn", library],
            check=True, capture_output=True, text=True).stdout
        function = "?"
        for line in listing.splitlines():
            named = FUNCTION.match(line)
            if named:
                function = named.group(1)
            elif FUSED.search(line) and not function.startswith(ALLOWED):
                offenders.setdefault(function, line.split("\t")[-1].strip())
    for function, instruction in sorted(offenders.items()):
        print(f"fused multiply-add in {function}: {instruction}")
    if offenders:
        print(f"{len(offenders)} function(s) with fused multiply-adds")
        return 1
    print(f"no fused multiply-add outside {', '.join(ALLOWED)} in {len(libraries)} libraries")
    return 0


if __name__ == "__main__":
    sys.exit(main())
