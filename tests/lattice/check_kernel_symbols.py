#!/usr/bin/env python3
"""Checks that the object files of the link force loops' instruction-set paths export
nothing but their table function.

    check_kernel_symbols.py OBJECT...

A path's object (LinkKernels_<path>.cpp.o) is compiled for a wider instruction set than the
rest of the library.  An inline function it emits out of line (a weak symbol) could be the
copy the linker keeps for every caller, and would then run AVX-512 code on a CPU without it.
So every globally visible symbol a path object defines must be its own table function
brittle::lattice::kernels::table_<path>().  Exit 1 with the offending symbols otherwise.
"""
import re
import subprocess
import sys


def exported(obj: str) -> list[str]:
    """The defined, globally visible symbols of an object file (demangled)."""
    out = subprocess.run(["nm", "-C", "--defined-only", obj], check=True, capture_output=True, text=True).stdout
    names = []
    for line in out.splitlines():
        parts = line.split(" ", 2)
        # upper case: global (text, data, bss, read-only, weak); u: unique global; i: indirect
        if len(parts) == 3 and len(parts[1]) == 1 and parts[1] in "TDBRGSVWui":
            names.append(parts[2])
    return names


def main(objects: list[str]) -> int:
    bad = []
    checked = 0
    for obj in objects:
        m = re.search(r"LinkKernels_(\w+)\.cpp\.o$", obj)
        if not m:
            continue
        checked += 1
        allowed = f"brittle::lattice::kernels::table_{m.group(1)}()"
        bad += [f"{obj}: {s}" for s in exported(obj) if s != allowed]
    if checked == 0:
        print("check_kernel_symbols: no LinkKernels_<path>.cpp.o among the arguments", file=sys.stderr)
        return 1
    for b in bad:
        print(f"exported by a kernel path object: {b}", file=sys.stderr)
    print(f"{checked} kernel path objects, {len(bad)} stray exported symbols")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
