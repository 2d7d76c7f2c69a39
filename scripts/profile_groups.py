#!/usr/bin/env python3
"""Shares of a `perf record` profile by render stage, with inlined frames resolved.

The render loop is one symbol (`simd::dispatched`, everything inlined into it), so `perf report`
sorts nearly all samples under one name. This script resolves each sampled address's inline
chain with `addr2line -i` and assigns the sample to a stage by the snell functions in that chain
(`--by group`), to the innermost snell function (`--by function`) or to its source line
(`--by line`). Used by docs/design/speed-limits.md:

    perf record -F 999 -o room.data target/profiling/snell render --threads 1 ...
    python3 scripts/profile_groups.py room.data target/profiling/snell --by group

`--symbol dispatched` keeps only samples in the render loop; `--pid` and `--time T0,T1` (perf's
timestamps, `perf script -F pid,time`) pick one render out of a longer run such as the bench's
scaling series. The binary needs line tables (`cargo build --profile profiling`).
"""
import argparse
import collections
import re
import subprocess

# Stage of a sample: the first rule that matches any snell frame of its inline chain.
RULES = [
    ("hit records", lambda f, l: "hit_record" in f or "hit_point" in f),
    ("shadow-ray queries",
     lambda f, l: l.startswith("src/accel/")
     and ("any_where" in f or f.endswith("::any") or "occluded" in f)),
    ("closest-hit queries",
     lambda f, l: l.startswith("src/accel/")
     and ("closest" in f or "intersect_in" in f or "traverse" in f)),
    ("ray offsets", lambda f, l: l.startswith("src/accel/ray.rs")),
    ("textures", lambda f, l: "texture" in l),
    ("environment light", lambda f, l: l.startswith(("src/light/env", "src/scene/environment"))),
    ("other lights", lambda f, l: l.startswith("src/light/")),
    ("BSDF", lambda f, l: l.startswith("src/bsdf/")),
    ("sampler and warps", lambda f, l: l.startswith("src/sampling")),
    ("film", lambda f, l: l.startswith("src/film")),
]


def text_mapping(binary):
    """(virtual address − file offset) of the binary's executable segment."""
    elf = subprocess.run(["readelf", "-lW", binary], capture_output=True, text=True).stdout
    for line in elf.splitlines():
        f = line.split()
        # LOAD offset vaddr paddr filesz memsz FLAGS… align, the flags one token per letter group
        if f and f[0] == "LOAD" and "E" in f[6:-1]:
            return int(f[2], 16) - int(f[1], 16)
    raise SystemExit(f"{binary}: no executable LOAD segment")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data")
    ap.add_argument("binary")
    ap.add_argument("--by", choices=["group", "function", "line"], default="group")
    ap.add_argument("--symbol", help="keep samples whose symbol contains this")
    ap.add_argument("--pid")
    ap.add_argument("--time", help="T0,T1: keep samples between these perf timestamps")
    ap.add_argument("--top", type=int, default=30)
    a = ap.parse_args()
    t0, t1 = (float(x) for x in a.time.split(",")) if a.time else (float("-inf"), float("inf"))
    name = a.binary.split("/")[-1]
    script = subprocess.run(
        ["perf", "script", "-i", a.data, "-F", "pid,time,ip,sym", "--show-mmap-events"],
        capture_output=True, text=True,
    ).stdout.splitlines()
    maps = []  # (start, end, file offset) of the binary's executable mappings
    for line in script:
        if "PERF_RECORD_MMAP" in line and "r-xp" in line and line.rstrip().endswith("/" + name):
            m = re.search(r"\[(0x[0-9a-f]+)\((0x[0-9a-f]+)\) @ (0x[0-9a-f]+)", line)
            start, size, off = (int(x, 16) for x in m.groups())
            maps.append((start, start + size, off))
    delta = text_mapping(a.binary)
    counts, total = collections.Counter(), 0
    for line in script:
        f = line.split()
        if "PERF_RECORD" in line or len(f) < 3:
            continue
        pid, t = f[0], float(f[1].rstrip(":"))
        if (a.pid and pid != a.pid) or not t0 <= t <= t1:
            continue
        if a.symbol and a.symbol not in " ".join(f[3:]):
            continue
        total += 1
        ip = int(f[2], 16)
        hit = next((ip - s + off + delta for s, e, off in maps if s <= ip < e), None)
        counts[hex(hit) if hit is not None else "outside"] += 1
    addrs = [x for x in counts if x != "outside"]
    out = subprocess.run(
        ["addr2line", "-f", "-i", "-C", "-a", "-e", a.binary],
        input="\n".join(addrs) + "\n", capture_output=True, text=True,
    ).stdout.splitlines()
    chains, cur, i = {}, None, 0
    while i < len(out):
        if re.fullmatch(r"0x[0-9a-f]+", out[i]):
            cur = int(out[i], 16)
            chains[cur] = []
            i += 1
        else:
            chains[cur].append((out[i], out[i + 1] if i + 1 < len(out) else "?"))
            i += 2
    shares = collections.Counter()
    for addr, n in counts.items():
        chain = chains.get(int(addr, 16), []) if addr != "outside" else []
        # snell's own frames, innermost first, with generics and the repository prefix cut.
        own = []
        for fn, loc in chain:
            if "/src/" in loc and "/rustc/" not in loc and "/.cargo/" not in loc:
                fn = re.sub(r"<[^<>]*>", "", re.sub(r"<[^<>]*>", "", fn))
                own.append((fn, "src/" + loc.split("/src/", 1)[1].split(" ")[0]))
        if not own:
            label = "other (outside snell's code)"
        elif a.by == "group":
            label = next((g for g, rule in RULES if any(rule(fn, loc) for fn, loc in own)),
                         "path loop: " + own[0][1].split(":")[0])
        elif a.by == "function":
            label = own[0][1].split(":")[0] + " " + "::".join(own[0][0].split("::")[-2:])
        else:
            label = own[0][1]
        shares[label] += n
    for label, n in shares.most_common(a.top):
        print(f"{100 * n / max(total, 1):6.2f} %  {label}")
    print(f"{total} samples")


if __name__ == "__main__":
    main()
