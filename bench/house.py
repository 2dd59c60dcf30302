"""The whole house: which library includes which (issue P's picture), checked against the one-way
order of docs/design.md.

    python3 bench/house.py [--dot FILE]

Reads every C++ file under each library folder and counts its `#include "stride/<lib>/..."`
lines by the folder it stands in and the library it names. Prints the rooms with their lines of
code, the arrows (who includes whom, how many times), and the arrows that point up the order
(a lower room including a higher one) or close a circle; exits 1 when there is any. With --dot,
writes the picture as Graphviz for `dot -Tpng`.
"""
import collections
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
# The order of docs/design.md: each room may include only rooms before it.
ORDER = ["ad", "linalg", "problem", "backends", "strategies", "mpc", "config", "io", "study",
         "compare", "apps"]
# Rooms beside each other (neither above the other): they must not include each other.
SIBLINGS = {("ad", "linalg"), ("study", "compare")}
INCLUDE = re.compile(r'#include\s+[<"]stride/(\w+)/')


def main(argv):
    lines = {}
    arrows = collections.Counter()
    for room in ORDER:
        total = 0
        for p in (ROOT / room).rglob("*"):
            if p.suffix not in (".cpp", ".hpp", ".in") or not p.is_file():
                continue
            text = p.read_text(errors="replace")
            total += text.count("\n")
            for m in INCLUDE.finditer(text):
                if m.group(1) != room:
                    arrows[(room, m.group(1))] += 1
        lines[room] = total
    rank = {r: i for i, r in enumerate(ORDER)}
    up = [(a, b) for (a, b) in arrows if b in rank and
          (rank[b] > rank[a] or (a, b) in SIBLINGS or (b, a) in SIBLINGS)]
    unknown = [(a, b) for (a, b) in arrows if b not in rank]
    total = sum(lines.values())
    print("rooms (lines, share of the house):")
    for r in ORDER:
        print(f"  {r:11s} {lines[r]:6d}  {100 * lines[r] / total:4.1f} %")
    print("arrows (includer -> included: #includes):")
    for (a, b), n in sorted(arrows.items(), key=lambda kv: (rank[kv[0][0]], kv[0][1])):
        print(f"  {a} -> {b}: {n}")
    print(f"arrows up or between siblings: {len(up)}" + "".join(f"\n  {a} -> {b}" for a, b in up))
    # The order is total, so a circle needs an arrow up: none up, none round.
    print(f"circles: {0 if not up else 'see the arrows up'}")
    if unknown:
        print("includes of no room: " + ", ".join(f"{a} -> {b}" for a, b in unknown))
    if "--dot" in argv:
        out = pathlib.Path(argv[argv.index("--dot") + 1])
        body = [f'  "{r}" [label="{r}\\n{lines[r]} lines"];' for r in ORDER]
        body += [f'  "{a}" -> "{b}" [label="{n}"];' for (a, b), n in arrows.items()]
        out.write_text("digraph house {\n  rankdir=BT;\n" + "\n".join(body) + "\n}\n")
    return 1 if up or unknown else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
