#!/usr/bin/env python3
"""Worst-case stack depth of a firmware function from GCC's own per-function figures.

Build the firmware for the target with the call-graph and stack-usage dumps, e.g.
    cmake -S . -B build/stack -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchain/arm-none-eabi.cmake \
          -DCMAKE_BUILD_TYPE=Release -DMHT_HOST=OFF -DMHT_TARGET=k64f \
          -DCMAKE_CXX_FLAGS="-fstack-usage -fcallgraph-info=su"
    cmake --build build/stack --target mht_firmware
then
    tests/stack_usage.py build/stack 'ControlStepINS_3Q16EE3run' --budget 2048

Every .ci file (VCG call graph, one per translation unit) gives each function's frame size
and its calls; a call to a function defined in another unit is resolved by its mangled name.
The depth of a function is its frame plus the deepest of its callees. Exit status 1 when the
depth exceeds the budget, or when the answer is not a bound: recursion, a dynamic frame, or a
call to a function with no figure. Known leaves without a figure (compiler built-ins and
libgcc's hand-written ARM helpers) are counted with the conservative sizes in KNOWN_LEAVES.
"""
import argparse
import pathlib
import re
import sys

NODE = re.compile(r'^node: \{ title: "([^"]+)" label: "((?:[^"\\]|\\.)*)"')
EDGE = re.compile(r'^edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
UNIT_PREFIX = re.compile(r'^[^:"]+\.(?:cpp|cc|cxx|c|S):')
BYTES = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')
# Leaf routines GCC gives no figure for: newlib's memcpy/memset and libgcc's assembly helpers
# push at most a few registers; 16 bytes each is a conservative count.
KNOWN_LEAVES = {name: 16 for name in (
    "memcpy", "memset", "memmove", "__aeabi_idiv", "__aeabi_idivmod", "__aeabi_uidiv",
    "__aeabi_uidivmod", "__aeabi_ldivmod", "__aeabi_uldivmod", "__clzsi2", "__clzdi2",
    "__aeabi_llsl", "__aeabi_llsr", "__aeabi_lasr", "__aeabi_lmul")}


def key(title):
    # "path/file.cpp:_Z..." for a function of that unit; "_Z..." for an external one.
    # The unit's path is absolute or relative to the build directory (Ninja: "../../x.cpp").
    return title.split(":", 1)[1] if UNIT_PREFIX.match(title) else title


def load(build_dir):
    frames, kinds, names, calls = {}, {}, {}, {}
    for ci in pathlib.Path(build_dir).rglob("*.ci"):
        for line in ci.read_text(errors="replace").splitlines():
            m = NODE.match(line)
            if m:
                k = key(m.group(1))
                label = m.group(2)
                names.setdefault(k, label.split("\\n")[0])
                b = BYTES.search(label)
                if b:
                    frames[k] = max(frames.get(k, 0), int(b.group(1)))
                    kinds[k] = b.group(2)
                continue
            m = EDGE.match(line)
            if m:
                calls.setdefault(key(m.group(1)), set()).add(key(m.group(2)))
    return frames, kinds, names, calls


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build_dir")
    ap.add_argument("root", help="substring of the root function's mangled name")
    ap.add_argument("--budget", type=int, default=0, help="bytes; 0 = report only")
    args = ap.parse_args()
    frames, kinds, names, calls = load(args.build_dir)
    roots = sorted(k for k in frames if args.root in k)
    if not roots:
        print(f"no function matching {args.root!r} in {args.build_dir}", file=sys.stderr)
        return 1
    problems = []
    memo = {}

    def depth(k, stack):
        if k in memo:
            return memo[k]
        if k in stack:
            problems.append(f"recursion through {names.get(k, k)}")
            return 0, [k]
        if k not in frames:
            if k in KNOWN_LEAVES:
                return KNOWN_LEAVES[k], [k]
            problems.append(f"no stack figure for {names.get(k, k)}")
            return 0, [k]
        if kinds.get(k) != "static":
            problems.append(f"{kinds.get(k)} frame in {names.get(k, k)}")
        best, path = 0, []
        for c in sorted(calls.get(k, ())):
            d, p = depth(c, stack | {k})
            if d > best:
                best, path = d, p
        memo[k] = (frames[k] + best, [k] + path)
        return memo[k]

    status = 0
    for r in roots:
        total, path = depth(r, frozenset())
        print(f"{names.get(r, r)}: worst-case stack {total} bytes")
        for k in path:
            print(f"  {frames.get(k, KNOWN_LEAVES.get(k, 0)):5d}  {names.get(k, k)}")
        if args.budget and total > args.budget:
            print(f"  over the budget of {args.budget} bytes")
            status = 1
    for p in sorted(set(problems)):
        print("not a bound:", p)
    return 1 if problems else status


if __name__ == "__main__":
    sys.exit(main())
