#!/usr/bin/env python3
"""Checks the house rules on size inside `src/`:

1. No function over 120 lines.
2. At most 15 functions over 80 lines.
3. No file over 600 lines.

A function's length counts from the line of its `fn` keyword to the line of
its closing brace, comments and blank lines included (what a reader scrolls
through). Functions inside `#[cfg(test)]` modules count like any other:
a test is read as often as the code it tests.

Prints each violation and exits 1, or prints a summary and exits 0.
Usage: python3 tools/check_lengths.py [--list]   (--list: every fn over 80)
"""

import re
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / "src"

FN_LIMIT = 120
LONG_FN = 80
MAX_LONG_FNS = 15
FILE_LIMIT = 600

FN_START = re.compile(r"\bfn\s+([A-Za-z_][A-Za-z0-9_]*)")


def blank_literals(text: str) -> str:
    """The text with comments, strings and chars blanked (same line breaks),
    so that braces inside them do not count."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "r" and re.match(r'r#*"', text[i:]):
            hashes = re.match(r'r(#*)"', text[i:]).group(1)
            end = text.find('"' + hashes, i + 2 + len(hashes))
            j = n if end < 0 else end + 1 + len(hashes)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(re.sub(r"[^\n]", " ", text[i : j + 1]))
            i = j + 1
        elif c == "'" and re.match(r"'(\\.|[^\\'])'", text[i : i + 4]):
            m = re.match(r"'(\\.|[^\\'])'", text[i : i + 4])
            out.append(" " * len(m.group(0)))
            i += len(m.group(0))
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text: str):
    """(name, first line, last line) of each function with a body."""
    code = blank_literals(text)
    for m in FN_START.finditer(code):
        # The body opens at the first `{` after the signature, unless a `;`
        # comes first (a declaration in a trait or an extern block).
        j = m.end()
        depth_paren = 0
        while j < len(code):
            ch = code[j]
            if ch in "([<":
                depth_paren += 1
            elif ch in ")]>":
                depth_paren = max(0, depth_paren - 1)
            elif ch == ";" and depth_paren == 0:
                j = -1
                break
            elif ch == "{" and depth_paren == 0:
                break
            j += 1
        if j < 0 or j >= len(code):
            continue
        depth, k = 0, j
        while k < len(code):
            if code[k] == "{":
                depth += 1
            elif code[k] == "}":
                depth -= 1
                if depth == 0:
                    break
            k += 1
        first = code.count("\n", 0, m.start()) + 1
        last = code.count("\n", 0, k) + 1
        yield m.group(1), first, last


def main() -> int:
    list_all = "--list" in sys.argv[1:]
    long_fns, too_long, too_big = [], [], []
    files = sorted(SRC.rglob("*.rs"))
    for path in files:
        text = path.read_text()
        rel = path.relative_to(SRC.parent)
        lines = text.count("\n")
        if lines > FILE_LIMIT:
            too_big.append(f"{rel}: {lines} lines (limit {FILE_LIMIT})")
        for name, first, last in functions(text):
            length = last - first + 1
            if length > LONG_FN:
                long_fns.append((length, f"{rel}:{first}: fn {name}: {length} lines"))
            if length > FN_LIMIT:
                too_long.append(f"{rel}:{first}: fn {name}: {length} lines (limit {FN_LIMIT})")
    long_fns.sort(reverse=True)
    if list_all:
        for _, line in long_fns:
            print(line)
    failed = False
    for line in too_big + too_long:
        print(line)
        failed = True
    if len(long_fns) > MAX_LONG_FNS:
        print(f"{len(long_fns)} functions over {LONG_FN} lines (at most {MAX_LONG_FNS})")
        if not list_all:
            for _, line in long_fns:
                print("  " + line)
        failed = True
    if failed:
        return 1
    print(
        f"{len(files)} files, none over {FILE_LIMIT} lines; no function over "
        f"{FN_LIMIT} lines, {len(long_fns)} over {LONG_FN} (at most {MAX_LONG_FNS})"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
