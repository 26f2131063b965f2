#!/usr/bin/env python3
"""Lists the C++ functions longer than a limit (default 120 lines), longest first.

    python3 scripts/long_functions.py [--max N] [--with-bindings] [PATH ...]   (default PATH: cpp)

A function is a brace block at namespace or class scope whose header has a parameter list
and is not a control statement; its length counts the lines from its opening to its
closing brace. Comments, strings and raw strings are blanked first, so braces inside them
do not count. Lambdas and local classes count toward the function that holds them. The
binding lists (cpp/**/bind_*.cpp, cpp/bindings/) are left out unless --with-bindings.
Exits 1 when a function is over the limit."""

from __future__ import annotations

import argparse
import pathlib
import re
import sys

SCOPE = re.compile(r"\b(namespace|class|struct|union|enum)\b[^()]*$|extern\s+\"")
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|else|do|return)\b")
NAME = re.compile(r"([~\w:<>]+)\s*\([^()]*")


def blank_comments_and_strings(src: str) -> str:
    """The source with comments and string/char literals replaced by spaces (newlines kept)."""
    out: list[str] = []
    i, n = 0, len(src)
    while i < n:
        if src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
        elif src.startswith("/*", i):
            j = src.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif src.startswith('R"', i) and (m := re.match(r'R"([^(\s]*)\(', src[i:])):
            end = src.find(")" + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
        elif src[i] == "'" and i > 0 and src[i - 1].isdigit():  # a digit separator: 1'000
            out.append(src[i])
            i += 1
            continue
        elif src[i] in "\"'":
            q, j = src[i], i + 1
            while j < n and src[j] != q:
                j += 2 if src[j] == "\\" else 1
            j += 1
        else:
            out.append(src[i])
            i += 1
            continue
        out.append(re.sub(r"[^\n]", " ", src[i:j]))
        i = j
    return "".join(out)


def functions(path: pathlib.Path) -> list[tuple[int, int, str]]:
    """(length in lines, first line, name) of every function defined in `path`."""
    text = blank_comments_and_strings(path.read_text(errors="replace"))
    stack: list[tuple[str, int, str]] = []  # (kind, offset of "{", header)
    found = []
    last = 0
    for i, c in enumerate(text):
        if c not in ";{}":
            continue
        if c == "{":
            header = text[last:i].strip()
            at_scope = all(kind == "scope" for kind, _, _ in stack)
            if at_scope and SCOPE.search(header):
                kind = "scope"
            elif at_scope and ")" in header and not header.endswith("=") and not CONTROL.match(header):
                kind = "function"
            else:
                kind = "inner"
            stack.append((kind, i, header))
        elif c == "}" and stack:
            kind, start, header = stack.pop()
            if kind == "function":
                first = text.count("\n", 0, start) + 1
                length = text.count("\n", start, i) + 1
                m = NAME.search(header)
                found.append((length, first, m.group(1) if m else header[-60:]))
        last = i + 1
    return found


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="*", default=["cpp"])
    ap.add_argument("--max", type=int, default=120, help="longest allowed function, in lines (default 120)")
    ap.add_argument("--with-bindings", action="store_true", help="count the binding lists too")
    args = ap.parse_args()
    rows = []
    for root in map(pathlib.Path, args.paths):
        files = [root] if root.is_file() else sorted(root.rglob("*"))
        for p in files:
            if p.suffix not in (".cpp", ".h", ".hpp", ".cc"):
                continue
            if not args.with_bindings and (p.name.startswith("bind_") or "bindings" in p.parts):
                continue
            rows += [(n, str(p), line, name) for n, line, name in functions(p) if n > args.max]
    for n, p, line, name in sorted(rows, reverse=True):
        print(f"{n:5d}  {p}:{line}  {name}")
    return 1 if rows else 0


if __name__ == "__main__":
    sys.exit(main())
