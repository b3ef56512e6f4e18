#!/usr/bin/env python3
"""Checks the house rules on imports inside `src/`:

1. Dependencies point down only, in the layers of the architecture:
   math <- scene <- model <- view, timeline <- render <- the app
   (lib.rs's plugins) <- headless, viewer, editor <- cli, fuzz.
   `logging` serves every layer above math.
2. No cycle between files: if a.rs uses b.rs, b.rs does not use a.rs,
   directly or through others. A module's own `mod` declarations and
   `pub use` re-exports of its children do not count (they are how a folder
   names its parts, not a use).
3. Only `render/` imports `bevy::render`.

Prints each violation and exits 1, or prints a summary and exits 0.
Usage: python3 tools/check_imports.py
"""

import re
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / "src"

# Layer of each top-level module; a module may use its own layer and below.
LAYERS = {
    "math": 0,
    "logging": 1,
    "scene": 1,
    "model": 2,
    "view": 3,
    "timeline": 3,
    "live": 3,
    "render": 4,
    "<root>": 5,
    "headless": 6,
    "viewer": 6,
    "editor": 6,
    "cli": 7,
    "fuzz": 7,
}


def module_of(path: Path) -> tuple[str, ...]:
    """`src/render/fur/mod.rs` -> ("render", "fur")."""
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    if parts[-1] in ("mod", "lib", "main"):
        parts = parts[:-1]
    return tuple(parts)


def strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    return re.sub(r'"(\\.|[^"\\])*"', '""', text)


def use_trees(text: str):
    """Each `use` statement's path tree, with whether it is a `pub use`."""
    for m in re.finditer(r"\b(pub(?:\([^)]*\))?\s+)?use\s+([^;]+);", text):
        yield m.group(2), m.group(1) is not None


def expand(tree: str) -> list[str]:
    """`a::{b, c::{d}}` -> [`a::b`, `a::c::d`] (names only, no `as`)."""
    tree = re.sub(r"\s+", "", tree)
    out = []

    def walk(prefix: str, t: str):
        if "{" not in t:
            for item in split_top(t):
                item = item.split("as")[0] if "as" in item and "::" not in item.split("as")[-1] else item
                out.append(prefix + item)
            return
        head, _, rest = t.partition("{")
        inner = rest[: rest.rfind("}")]
        for item in split_top(inner):
            walk(prefix + head, item)

    walk("", tree)
    return out


def split_top(t: str) -> list[str]:
    items, depth, cur = [], 0, ""
    for ch in t:
        if ch == "," and depth == 0:
            items.append(cur)
            cur = ""
            continue
        depth += ch == "{"
        depth -= ch == "}"
        cur += ch
    if cur:
        items.append(cur)
    return [i for i in items if i]


def resolve(path: str, here: tuple[str, ...], modules: set[tuple[str, ...]], is_dir: bool):
    """The longest known module that `path`, used in module `here`, names."""
    parts = path.split("::")
    if parts[0] == "crate":
        base, rest = (), parts[1:]
    elif parts[0] in ("super", "self"):
        # In `x/mod.rs` and `x.rs` alike, `super` is x's parent.
        base = here
        rest = parts
        while rest and rest[0] in ("super", "self"):
            if rest[0] == "super":
                base = base[:-1]
            rest = rest[1:]
    else:
        return None
    best = base
    for i in range(1, len(rest) + 1):
        candidate = base + tuple(rest[:i])
        if candidate in modules:
            best = candidate
    return best


def collect(text, scope, here, f, modules, edges):
    """Adds to `edges[here]` every module that `text`, read in `scope`, uses."""
    known = set(modules)
    paths = []
    for tree, public in use_trees(text):
        for p in expand(tree):
            target = resolve(p, scope, known, f.name == "mod.rs")
            # A folder's re-export of its own child names a part.
            if public and target is not None and target[: len(here)] == here:
                continue
            paths.append(p)
    paths += re.findall(r"\b(?:crate|super)(?:::\w+)+", text)
    for p in paths:
        target = resolve(p, scope, known, f.name == "mod.rs")
        if target is None or target == here or target == scope:
            continue
        # A parent using its own child (declared with `mod`) names a part.
        if target[: len(here)] == here and here:
            continue
        edges[here].add(target)


def main() -> int:
    files = sorted(SRC.rglob("*.rs"))
    modules = {module_of(f): f for f in files}
    problems = []
    edges: dict[tuple, set[tuple]] = {m: set() for m in modules}
    test_edges: dict[tuple, set[tuple]] = {m: set() for m in modules}
    for f in files:
        here = module_of(f)
        whole = strip_comments(f.read_text())
        if "bevy::render" in whole and (not here or here[0] != "render"):
            problems.append(f"{f.relative_to(SRC.parent)}: imports bevy::render outside render/")
        # The tests at the bottom of a file are an inline module one level
        # deeper (its `super` is the file's module); a `tests.rs` file is
        # all tests. Tests may use any file of their layer or below, but
        # their uses are not the module's and make no cycle.
        split = re.search(r"#\[cfg\(test\)\]\s*mod\s+\w+\s*\{", whole)
        if f.name == "tests.rs":
            collect(whole, here, here, f, modules, test_edges)
        elif split:
            collect(whole[: split.start()], here, here, f, modules, edges)
            collect(whole[split.start():], here + ("#tests",), here, f, modules, test_edges)
        else:
            collect(whole, here, here, f, modules, edges)

    for src in modules:
        for dst in edges[src] | test_edges[src]:
            a = LAYERS.get(src[0] if src else "<root>")
            b = LAYERS.get(dst[0] if dst else "<root>")
            if a is None or b is None:
                problems.append(f"{'::'.join(src) or 'lib'} -> {'::'.join(dst) or 'lib'}: module without a layer")
            elif b > a:
                problems.append(f"arrow up: {'::'.join(src) or 'lib'} uses {'::'.join(dst) or 'crate root'}")
    # Cycles: strongly connected components of the file graph (Tarjan).
    index, low, stack, on, sccs, counter = {}, {}, [], set(), [], [0]

    def connect(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges.get(v, ()):
            if w not in modules:
                continue
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                sccs.append(comp)

    sys.setrecursionlimit(10000)
    for v in modules:
        if v not in index:
            connect(v)
    for comp in sccs:
        names = sorted("::".join(m) or "lib" for m in comp)
        problems.append("cycle: " + " <-> ".join(names))
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        return 1
    n = sum(len(t) for t in edges.values())
    print(f"imports: {len(modules)} files, {n} uses between them, no cycle, no arrow up")
    return 0


if __name__ == "__main__":
    sys.exit(main())
