#!/usr/bin/env python3
"""Fails, naming them, when a crate that the binary builds gets other
features in the tests, examples or benches, or when a crate that only runs
at build time (a proc macro, or a crate only proc macros use) is missing
from the opt-level 0 list of Cargo.toml's `[profile.dev.package]`.

Cargo resolves features separately for `cargo build` (normal and build
dependencies) and `cargo test` (dev-dependencies too): a dev-dependency
that turns on one more feature of a shared crate (Bevy, say) makes
`cargo test` compile that crate and everything above it a second time.
This compares `cargo tree -e no-dev` with `cargo tree -e all`, crate by
crate: every crate in the first must have the same feature sets in both.

Usage: python3 tools/check_features.py  (from anywhere in the repository)
"""

import re
import subprocess
import sys
import tomllib
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def feature_sets(edges: str) -> dict[str, set[str]]:
    """Each crate ("name version") with the feature sets it is built with."""
    out = subprocess.run(
        ["cargo", "tree", "--locked", "-e", edges, "--prefix", "none", "-f", "{p}|{f}"],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    crates: dict[str, set[str]] = defaultdict(set)
    for line in out.splitlines():
        if "|" not in line:
            continue
        package, features = line.split("|", 1)
        # "name vX.Y.Z (path or proc-macro)" -> "name vX.Y.Z"
        name = " ".join(package.split()[:2])
        features = features.replace("(*)", "").strip()
        crates[name].add(",".join(sorted(f for f in features.split(",") if f)))
    return crates


def build_time_only() -> set[str]:
    """Crates reached only through proc macros (by names)."""
    out = subprocess.run(
        ["cargo", "tree", "--locked", "-e", "normal,dev", "--prefix", "depth", "-f", "{p}"],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    runtime, host, stack = set(), set(), []
    for line in out.splitlines():
        m = re.match(r"(\d+)(\S+) v\S+(.*)", line)
        if not m:
            continue
        depth, name, rest = int(m.group(1)), m.group(2), m.group(3)
        while stack and stack[-1][0] >= depth:
            stack.pop()
        is_host = (stack and stack[-1][1]) or "(proc-macro)" in rest
        (host if is_host else runtime).add(name)
        stack.append((depth, is_host))
    return host - runtime


def check_build_time_crates() -> int:
    """1 (and the names) unless exactly the build-time crates are at opt-level 0."""
    manifest = tomllib.loads((ROOT / "Cargo.toml").read_text())
    packages = manifest["profile"]["dev"]["package"]
    at_zero = {name for name, p in packages.items() if p.get("opt-level") == 0}
    wanted = build_time_only()
    missing, stale = sorted(wanted - at_zero), sorted(at_zero - wanted)
    if not missing and not stale:
        print(f"profile: the {len(wanted)} crates only the build runs are at opt-level 0")
        return 0
    if missing:
        print("profile: build-time crates missing from Cargo.toml's opt-level 0 list:", file=sys.stderr)
        print("  " + " ".join(missing), file=sys.stderr)
    if stale:
        print("profile: at opt-level 0 but not (only) build-time crates:", file=sys.stderr)
        print("  " + " ".join(stale), file=sys.stderr)
    return 1


def main() -> int:
    profile = check_build_time_crates()
    binary = feature_sets("no-dev")
    everything = feature_sets("all")
    differ = sorted(
        name for name, sets in binary.items() if everything.get(name, sets) != sets
    )
    if not differ:
        print(f"features: the {len(binary)} crates the binary builds have the same features in every target")
        return profile
    print("features: these crates are built with other features by the tests, examples or benches,", file=sys.stderr)
    print("so `cargo test` compiles them (and every crate above them) a second time:", file=sys.stderr)
    for name in differ:
        def features(sets: set[str]) -> set[str]:
            return {f for s in sets for f in s.split(",") if f}

        only_all = features(everything[name]) - features(binary[name])
        extra = ", ".join(sorted(f for f in only_all if f)) or "(the same features, combined otherwise)"
        print(f"  {name}: also {extra}", file=sys.stderr)
    print("Give those features to the normal dependency in Cargo.toml, or drop them from the dev-dependency.", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
