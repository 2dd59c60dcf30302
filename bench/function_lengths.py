"""Function lengths of stride's C++ sources (issue P's target: none over 80 lines in apps/, mpc/,
strategies/, study/, compare/, backends/).

    python3 bench/function_lengths.py [--over 80] [--tables NAME,...] [FOLDER ...]

A function is a body opened by `{` after a parameter list `)` (with qualifiers such as const,
override, noexcept or a trailing return type) outside any other function body; its length runs
from the line its signature starts on to its closing brace. Lambdas and local classes count in
the function that holds them. Comments and string literals are blanked first, so braces inside
them do not count. `--tables` names functions that are tables of keys or options (data, not
logic), which are listed but do not fail the check. Prints `lines file:line name` for each function over the limit, longest
first, and exits 1 when there is any.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT = ["apps", "mpc", "strategies", "study", "compare", "backends", "config", "io"]
NOT_FUNCTIONS = re.compile(r"^\s*(namespace|class|struct|enum|union|extern)\b")
CONTROL = re.compile(r"\b(if|for|while|switch|catch)\s*\($")
SIGNATURE_END = re.compile(
    r"\)\s*(const|override|final|noexcept|mutable|&|&&|\s|->\s*[\w:<>,&*\s]+)*$")


def blank(text):
    """Comments, strings and character literals replaced by spaces (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i)); i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end])); i = end
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i)); i = j + 1
        else:
            out.append(c); i += 1
    return "".join(out)


def functions(path):
    text = blank(path.read_text())
    depth, body_depth, start, name = 0, None, 0, ""
    statement = ""  # text since the last ; { or } outside bodies
    statement_line = 0
    line = 1
    for ch in text:
        if ch == "\n":
            line += 1
        if body_depth is None:
            if ch == "{":
                s = statement.strip()
                if s and not statement_line:
                    statement_line = line
                if (s and SIGNATURE_END.search(s) and not CONTROL.search(s)
                        and not NOT_FUNCTIONS.match(s) and "(" in s):
                    head = s[:s.find("(")].split()
                    name = head[-1] if head else "?"
                    body_depth, start = depth, statement_line
                depth += 1
                statement, statement_line = "", 0
                continue
            if ch in ";}":
                if ch == "}":
                    depth -= 1
                statement, statement_line = "", 0
                continue
            if not ch.isspace() and not statement_line:
                statement_line = line
            statement += ch
        else:
            if ch == "{":
                depth += 1
            elif ch == "}":
                depth -= 1
                if depth == body_depth:
                    yield name, start, line - start + 1
                    body_depth = None
                    statement, statement_line = "", 0


def main(argv):
    over = 80
    if "--over" in argv:
        k = argv.index("--over")
        over = int(argv[k + 1])
        argv = argv[:k] + argv[k + 2:]
    tables = set()
    if "--tables" in argv:
        k = argv.index("--tables")
        tables = set(argv[k + 1].split(","))
        argv = argv[:k] + argv[k + 2:]
    folders = argv or DEFAULT
    found = []
    for folder in folders:
        for p in sorted((ROOT / folder).rglob("*")):
            if p.suffix in (".cpp", ".hpp") and p.is_file():
                for name, start, length in functions(p):
                    if length > over:
                        found.append((length, f"{p.relative_to(ROOT)}:{start}", name))
    for length, where, name in sorted(found, reverse=True):
        print(f"{length:4d} {where} {name}" + (" (a table)" if name in tables else ""))
    return 1 if any(name not in tables for _, _, name in found) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
