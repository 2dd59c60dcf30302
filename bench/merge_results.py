#!/usr/bin/env python3
"""Merges Google Benchmark JSON files (stdout) and prints time(stride)/time(adolc) to stderr."""
import json
import sys

merged = None
for path in sys.argv[1:]:
    with open(path) as f:
        part = json.load(f)
    if merged is None:
        merged = part
    else:
        merged["benchmarks"].extend(part["benchmarks"])
json.dump(merged, sys.stdout, indent=2)
sys.stdout.write("\n")

times = {b["name"]: b["real_time"] for b in merged["benchmarks"]
         if b.get("run_type") == "iteration" and not b.get("error_occurred")}
print(f"\n{'benchmark':52} {'stride':>12} {'adolc':>12} {'ratio':>8}", file=sys.stderr)
for name, t in sorted(times.items()):
    if "_stride/" not in name:
        continue
    other = name.replace("_stride/", "_adolc/")
    if other in times:
        label = name.replace("_stride/", "/")
        print(f"{label:52} {t:10.1f}us {times[other]:10.1f}us {t / times[other]:8.3f}",
              file=sys.stderr)
