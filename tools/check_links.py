#!/usr/bin/env python3
"""Fails, naming file, line and target, when a relative link or image in
one of the repository's Markdown files points at nothing: `[text](path)`,
`[text](path#anchor)` (the file must exist; an anchor into a Markdown file
must be one of its headings) and `<img src="path">`. Web links are not
followed (CI has no network).

Usage: python3 tools/check_links.py
"""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LINK = re.compile(r"\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)|<img[^>]*\bsrc=\"([^\"]+)\"")


def anchors(markdown: Path) -> set[str]:
    """GitHub's anchors for the headings of `markdown`."""
    out = set()
    for line in markdown.read_text().splitlines():
        m = re.match(r"#+\s+(.*)", line)
        if m:
            text = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower())
            out.add(text.replace(" ", "-"))
    return out


def main() -> int:
    files = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard", "*.md"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout.split()
    broken, checked = [], 0
    for name in files:
        path = ROOT / name
        if not path.exists():
            continue
        in_code = False
        for number, line in enumerate(path.read_text().splitlines(), 1):
            if line.lstrip().startswith("```"):
                in_code = not in_code
            if in_code:
                continue
            for m in LINK.finditer(line):
                target = m.group(1) or m.group(2)
                if re.match(r"[a-z]+:", target):
                    continue
                checked += 1
                file_part, _, anchor = target.partition("#")
                dest = (path.parent / file_part).resolve() if file_part else path
                if not dest.exists():
                    broken.append(f"{name}:{number}: {target}: no such file")
                elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                    broken.append(f"{name}:{number}: {target}: no heading #{anchor} in {file_part or name}")
    for b in broken:
        print(b, file=sys.stderr)
    if broken:
        return 1
    print(f"links: {checked} relative links in {len(files)} Markdown files, all found")
    return 0


if __name__ == "__main__":
    sys.exit(main())
