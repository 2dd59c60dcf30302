"""A command's walk: the path a reader follows from one function through the house (issue P's
"walks"), and how often it climbs back up the order of docs/design.md.

    /usr/bin/python3 bench/walks.py [--depth D] [--trace] FUNCTION...

FUNCTION is a name such as `stride::apps::run_solve`. The walk reads the function's body in
source order and, at each call of a stride function (not the standard library's, Eigen's or a
solver's), goes into that function's definition, reads it the same way to depth D (default 2:
the function, what it calls, and what those call), and comes back. A function already read is
not read again, as a reader would not. The walk is the list of rooms (top-level folders) the
reader stands in, a return to the caller counting as standing in the caller's room again.

Printed for each function:
- climbs: the steps from a room to one higher in the order (back up: from mpc/ to apps/, say);
- entries: for each file entered more than once from another file, how many times;
- the rooms in order, runs of one room shown once (with --trace: every function visited).

Needs Debian's python3-clang-14 (run with /usr/bin/python3) and a configured build/ for the
flags (build/compile_commands.json); the flags are the union of every include folder there, so
any commit's tree can be read with them.
"""
import argparse
import json
import pathlib
import re
import sys

import clang.cindex as ci

ROOT = pathlib.Path(__file__).resolve().parent.parent
BUILT = ROOT  # the tree build/ was configured for
ORDER = ["ad", "linalg", "problem", "backends", "strategies", "mpc", "config", "io", "study",
         "compare", "apps"]
RANK = {r: i for i, r in enumerate(ORDER)}
ci.Config.set_library_file("/usr/lib/llvm-14/lib/libclang-14.so.1")


def flags(build):
    """The union of the include folders and the language flags of every compile command."""
    out = {"-std=c++20", "-DNDEBUG"}
    for c in json.loads((build / "compile_commands.json").read_text()):
        for m in re.finditer(r"(-I\s*\S+|-isystem\s+\S+|-D\S+)", c["command"]):
            flag = m.group(1).replace("-isystem ", "-isystem")
            if str(BUILT) not in flag:  # another tree's own folders come from ROOT below
                out.add(flag)
    out |= {f"-I{ROOT / r / 'include'}" for r in ORDER} | {f"-I{ROOT / r / 'src'}" for r in ORDER}
    out.add(f"-I{ROOT / 'apps'}")
    return sorted(out) + ["-xc++", "-I/usr/lib/llvm-14/lib/clang/14.0.6/include"]


def room_of(path):
    try:
        rel = pathlib.Path(path).resolve().relative_to(ROOT)
    except ValueError:
        return None
    return rel.parts[0] if rel.parts and rel.parts[0] in RANK else None


class House:
    def __init__(self, build):
        self.args = flags(build)
        self.index = ci.Index.create()
        self.parsed = set()
        self.definitions = {}  # USR -> cursor of the definition

    def parse(self, path):
        if path in self.parsed:
            return
        self.parsed.add(path)
        tu = self.index.parse(str(path), args=self.args)
        for c in tu.cursor.walk_preorder():
            if c.is_definition() and c.kind in FUNCTIONS and room_of(c.location.file.name if
                                                                     c.location.file else ""):
                self.definitions.setdefault(c.get_usr(), c)

    def definition(self, decl):
        """The definition of a stride function declared at `decl`: in its TU, else in the .cpp
        files of its room that spell its name."""
        usr = decl.get_usr()
        if usr in self.definitions:
            return self.definitions[usr]
        d = decl.get_definition()
        if d is not None and d.location.file and room_of(d.location.file.name):
            self.definitions[usr] = d
            return d
        room = room_of(decl.location.file.name) if decl.location.file else None
        if room is None:
            return None
        for p in sorted((ROOT / room).rglob("*.cpp")):
            if usr in self.definitions:
                break
            if re.search(r"\b" + re.escape(decl.spelling) + r"\s*\(", p.read_text()):
                self.parse(p)
        return self.definitions.get(usr)


FUNCTIONS = {ci.CursorKind.FUNCTION_DECL, ci.CursorKind.CXX_METHOD, ci.CursorKind.CONSTRUCTOR,
             ci.CursorKind.FUNCTION_TEMPLATE}


def calls(cursor):
    """The stride functions `cursor`'s body calls, in source order, each once."""
    seen, out = set(), []
    for c in cursor.walk_preorder():
        if c.kind not in (ci.CursorKind.CALL_EXPR,):
            continue
        ref = c.referenced
        if ref is None or ref.location.file is None or not room_of(ref.location.file.name):
            continue
        if ref.get_usr() not in seen:
            seen.add(ref.get_usr())
            out.append(ref)
    return out


def trivial(d):
    """What a reader takes in at the call without going there: a definition of one or two lines
    (an accessor, an aggregate's implicit constructor)."""
    return d.extent.end.line - d.extent.start.line < 2


def walk(house, start, depth):
    """The rooms and files stood in, in reading order, with the function each step is in."""
    steps, read = [], set()

    def visit(fn, level):
        read.add(fn.get_usr())
        here = (room_of(fn.location.file.name), fn.location.file.name, fn.spelling)
        steps.append(here)
        if level == depth:
            return
        for ref in calls(fn):
            d = house.definition(ref)
            if d is None or d.get_usr() in read or trivial(d):
                continue
            visit(d, level + 1)
            steps.append(here)  # back in the caller

    visit(start, 0)
    return steps


def find(house, name):
    *scope, fn = name.split("::")
    for usr, c in house.definitions.items():
        if c.spelling == fn and qualified(c).endswith(name):
            return c
    for room in ORDER:
        for p in sorted((ROOT / room).rglob("*.cpp")):
            if re.search(r"\b" + re.escape(fn) + r"\s*\(", p.read_text()):
                house.parse(p)
                for c in house.definitions.values():
                    if c.spelling == fn and qualified(c).endswith(name):
                        return c
    raise SystemExit(f"walks: no definition of {name}")


def qualified(c):
    parts = []
    while c is not None and c.kind != ci.CursorKind.TRANSLATION_UNIT:
        if c.spelling:
            parts.append(c.spelling)
        c = c.semantic_parent
    return "::".join(reversed(parts))


def report(name, steps, trace):
    climbs = sum(1 for a, b in zip(steps, steps[1:]) if RANK[b[0]] > RANK[a[0]])
    entries = {}
    for a, b in zip(steps, steps[1:]):
        if a[1] != b[1]:
            entries[b[1]] = entries.get(b[1], 0) + 1
    rooms = [s[0] for i, s in enumerate(steps) if i == 0 or steps[i - 1][0] != s[0]]
    reentries = len(rooms) - len(set(rooms))
    print(f"{name}: {climbs} climbs back up, {reentries} re-entries of a room, "
          f"{len(set(s[2] for s in steps))} functions read")
    for f, n in sorted(entries.items(), key=lambda kv: -kv[1]):
        if n > 1:
            print(f"  enters {pathlib.Path(f).relative_to(ROOT)} {n} times")
    print("  rooms: " + " ".join(rooms))
    if trace:
        for room, f, fn in steps:
            print(f"    {room:10s} {pathlib.Path(f).relative_to(ROOT)}: {fn}")
    return climbs


def main(argv):
    global ROOT
    ap = argparse.ArgumentParser()
    ap.add_argument("--depth", type=int, default=2)
    ap.add_argument("--trace", action="store_true")
    ap.add_argument("--build", default=str(BUILT / "build"))
    ap.add_argument("--root", help="another tree to read (a worktree of an older commit)")
    ap.add_argument("functions", nargs="+")
    a = ap.parse_args(argv)
    if a.root:
        ROOT = pathlib.Path(a.root).resolve()
    house = House(pathlib.Path(a.build))
    for name in a.functions:
        report(name, walk(house, find(house, name), a.depth), a.trace)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
