#!/usr/bin/env python3
"""One Markdown table from the JSON files of `relief bench --json` (benches/gpu.sh):
a row per run, a column per bench (scene, size, MSAA), frames per second
from the wall clock and the GPU's median milliseconds per frame (timestamp
queries), and the paper's Table 1 (turtle, 800x600, AMD R9 290) beside."""

import json
import os
import sys

# Rivers et al., Table 1: frames per second, turtle, 800x600.
PAPER = {
    "effect solid": 1035,
    "effect phong": 103,
    "effect cel": 104,
    "effect lava": 102,
    "effect environment": 100,
    "effect gooch": 99,
    "effect hatching": 96,
    "effect screen_hatching": 71,
    "effect fur (soft, over phong)": 41,
}


def main(paths):
    benches = []
    for path in paths:
        with open(path) as f:
            bench = json.load(f)
        name = os.path.basename(path)[: -len(".json")]
        benches.append((name, bench))
    if not benches:
        print("no bench results")
        return
    adapters = sorted({b["adapter"] for _, b in benches})
    labels = []
    for _, bench in benches:
        for run in bench["runs"]:
            if run["label"] not in labels:
                labels.append(run["label"])
    print(f"Adapter: {', '.join(adapters)}; frames per second (GPU ms per frame, median).\n")
    head = ["run", "paper (R9 290)"] + [name for name, _ in benches]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for label in labels:
        row = [label, str(PAPER.get(label, ""))]
        for _, bench in benches:
            run = next((r for r in bench["runs"] if r["label"] == label), None)
            if run is None:
                row.append("")
                continue
            gpu = run.get("gpu_ms", {}).get("median")
            cell = f"{run['fps']:.0f}"
            if gpu is not None:
                cell += f" ({gpu:.2f})"
            row.append(cell)
        print("| " + " | ".join(row) + " |")
    # Where a Phong frame's GPU time goes, per bench.
    print("\nPhong frame, GPU ms per pass (median):\n")
    for name, bench in benches:
        run = next((r for r in bench["runs"] if r["label"] == "effect phong"), None)
        if run and run.get("gpu_passes_ms"):
            passes = ", ".join(
                f"{p} {v['median']:.2f}" for p, v in sorted(run["gpu_passes_ms"].items())
            )
            print(f"- {name}: {passes}")


if __name__ == "__main__":
    main(sys.argv[1:])
