"""Close-up brightness of a generated scene (`fabricgen generate`) as its
area light turns about the swatch's normal.

usage: rotate_light.py scene.xml outdir res spp az1 az2 ...
  [--across]  turn the swatch 90° about its normal (floats across the view)

Needs the Mitsuba 3 venv (numpy, mitsuba for EXR) and the fabricgen binary
(FABRICGEN, default target/release/fabricgen); writes outdir/azNNN.exr and
prints the mean and 99th-percentile luminance of each.
Azimuth 0 = the light on the camera's side (+z), 180 = opposite it, 90 =
across the view (+x). The light keeps its height (70) and its horizontal
distance from the swatch centre (28.65, as generated)."""
import math, os, re, subprocess, sys
import numpy as np
import mitsuba as mi
mi.set_variant("scalar_rgb")
scene, out, res, spp = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
across = "--across" in sys.argv
azs = [float(a) for a in sys.argv[5:] if a != "--across"]
os.makedirs(out, exist_ok=True)
text = open(scene).read()
if across:
    text = text.replace('<scale value="4"/>', '<scale value="4"/><rotate y="1" angle="90"/>', 1)
# the key light, facing down (the default and satin placements)
LIGHT = r'<rotate x="1" angle="90"/>\s*<scale value="15"/>\s*<translate x="[^"]*" y="70" z="[^"]*"/>' 
fb = os.environ.get("FABRICGEN", "target/release/fabricgen")
r = math.hypot(14.0, 25.0)
for az in azs:
    x = 24.0 + r * math.sin(math.radians(az))
    z = r * math.cos(math.radians(az))
    t = re.sub(LIGHT, f'<rotate x="1" angle="90"/><scale value="15"/><translate x="{x:.3f}" y="70" z="{z:.3f}"/>', text)
    assert t != text, "light not found"
    p = os.path.join(os.path.dirname(os.path.abspath(scene)), f"_rot_{int(az)}.xml")
    open(p, "w").write(t)
    exr = os.path.join(out, f"az{int(az):03d}.exr")
    subprocess.run([fb, "render", p, "-o", exr, "--spp", spp, "-D", f"res={res}"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.remove(p)
    a = np.array(mi.Bitmap(exr), dtype=np.float64)[..., :3]
    lum = a @ np.array([0.2126, 0.7152, 0.0722])
    print(f"az {az:5.0f}: mean {lum.mean():.4f}  p99 {np.percentile(lum, 99):.4f}", flush=True)
