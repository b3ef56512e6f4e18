#!/usr/bin/env python3
"""The frames of a `relief export` sheet as rows on white, one row per
pitch (highest first), each in yaw order, for the README's pictures:

    python3 tools/sheet_rows.py SHEET_FOLDER OUT.png

Reads the sheet's TexturePacker JSON for where each frame lies; needs
ImageMagick's `convert`."""

import json
import os
import subprocess
import sys
import tempfile


def main():
    folder, out = sys.argv[1], sys.argv[2]
    with open(os.path.join(folder, "sheet.json")) as f:
        frames = json.load(f)["frames"]
    rows = {}
    for name in sorted(frames):
        frame = frames[name]
        rows.setdefault(frame["relief"]["pitch"], []).append(frame["frame"])
    sheet = os.path.join(folder, "sheet.png")
    with tempfile.TemporaryDirectory() as scratch:
        row_files = []
        for i, pitch in enumerate(sorted(rows, reverse=True)):
            args = ["convert", "-background", "white"]
            for r in rows[pitch]:
                crop = f"{r['w']}x{r['h']}+{r['x']}+{r['y']}"
                args += ["(", sheet, "-crop", crop, "+repage", ")"]
            row = os.path.join(scratch, f"row{i}.png")
            subprocess.run(args + ["+append", "+repage", row], check=True)
            row_files.append(row)
        subprocess.run(
            ["convert", "-background", "white"] + row_files + ["+repage", "-append", "-flatten", out],
            check=True,
        )


if __name__ == "__main__":
    main()
