#!/usr/bin/python3
"""The ladder plot script draws a PNG from a ladder CSV and refuses an empty one."""
import os
import subprocess
import sys

script, outdir = sys.argv[1], sys.argv[2]
os.makedirs(outdir, exist_ok=True)
csv_path = os.path.join(outdir, "ladder-test.csv")
png_path = os.path.join(outdir, "ladder-test.png")
with open(csv_path, "w") as f:
    f.write("# device: test\n")
    f.write("knob,setting,ms,rmse,max_error,fraction_over_1_255,pareto,variant\n")
    f.write("step,0.5,10,0.01,0.1,0.01,1,v\nstep,1,5,0.02,0.2,0.02,1,v\nkernel,nearest,6,0.05,0.3,0.1,0,v\n")
if os.path.exists(png_path):
    os.remove(png_path)
subprocess.run([sys.executable, script, csv_path, png_path, "test"], check=True)
assert os.path.getsize(png_path) > 1000, "no plot written"
with open(png_path, "rb") as f:
    assert f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG"
empty = os.path.join(outdir, "ladder-empty.csv")
with open(empty, "w") as f:
    f.write("knob,setting,ms,rmse,max_error,fraction_over_1_255,pareto,variant\n")
r = subprocess.run([sys.executable, script, empty, png_path], capture_output=True, text=True)
assert r.returncode != 0 and "no ladder rows" in r.stderr, r.stderr
print("quality_plot.py: ok")
