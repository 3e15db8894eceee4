#!/usr/bin/env python3
"""Instructions per function of a guest run, from the profile= output of
bench/qemu_insn_count.c and the ELF's symbols (arm-none-eabi-nm):

    bench/target_profile.py replay.elf pcs.txt [--per N]

prints the functions by executed instructions (self, not including callees), with the
share of the total and, with --per N, the count per call of the bracketed operation
(e.g. N = the number of update() calls of the replay)."""
import argparse
import bisect
import subprocess
from collections import defaultdict


def symbols(elf):
    out = subprocess.run(["arm-none-eabi-nm", "-n", "-C", elf], capture_output=True, text=True, check=True).stdout
    starts, names = [], []
    for line in out.splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[1] in "TtWw":
            starts.append(int(parts[0], 16) & ~1)
            names.append(parts[2])
    return starts, names


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("elf")
    ap.add_argument("profile")
    ap.add_argument("--per", type=float, default=0, help="divide the counts by this many calls")
    ap.add_argument("--top", type=int, default=25)
    a = ap.parse_args()
    starts, names = symbols(a.elf)
    per_function = defaultdict(int)
    with open(a.profile) as f:
        for line in f:
            addr, count = line.split()
            i = bisect.bisect_right(starts, int(addr, 16)) - 1
            per_function[names[i] if i >= 0 else "?"] += int(count)
    total = sum(per_function.values())
    print(f"{'instructions':>14} {'share':>6} {'per call':>9}  function")
    for name, n in sorted(per_function.items(), key=lambda kv: -kv[1])[: a.top]:
        per = f"{n / a.per:9.1f}" if a.per else ""
        print(f"{n:14d} {100 * n / total:5.1f}% {per:>9}  {name}")
    print(f"{total:14d} total")


if __name__ == "__main__":
    main()
