#!/usr/bin/env python3
"""Draws the figures of one study kind: plot.py KIND DATA_DIR OUT_DIR.

`culture report` writes the tables of a study (CSV, already aggregated, with confidence
intervals) into DATA_DIR and calls this script; the module kinds/<KIND>.py draws them into
OUT_DIR as PNG and SVG. To add the figures of a new study kind, add one module there with a
function plot(data_dir, out_dir). Exit status 3 means matplotlib is missing.
"""
import importlib
import os
import sys


def main():
    if len(sys.argv) != 4:
        print("usage: plot.py KIND DATA_DIR OUT_DIR", file=sys.stderr)
        return 2
    kind, data_dir, out_dir = sys.argv[1:]
    try:
        import matplotlib

        matplotlib.use("Agg")
    except ImportError:
        print("plot.py: matplotlib is not installed", file=sys.stderr)
        return 3
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    try:
        module = importlib.import_module("kinds." + kind)
    except ModuleNotFoundError:
        print(f"plot.py: no figures for study kind '{kind}' (add runtime/results/plots/kinds/{kind}.py)",
              file=sys.stderr)
        return 2
    os.makedirs(out_dir, exist_ok=True)
    module.plot(data_dir, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
