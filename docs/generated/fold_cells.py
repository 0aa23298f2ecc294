"""Renders the flat swatch of a generated scene (`fabricgen generate`) from straight above
(orthographic, a 1 cm square at its centre, image x = world x = U, image up
= -z = V) and folds the image over the draft repeat: the mean luminance of
every draft cell (end e, pick p). usage:
  fold_cells.py scene.xml out.exr res spp [light_az_deg light_elev_deg] [--grey] [--no-lists]
  (light: the default downward key light moved to that azimuth about the
  normal, 0 = +z, and elevation, facing the swatch; --grey: albedo "yarn"
  replaced by a grey 0.7; --no-lists: the per-yarn u_max lists removed)
Prints the per-end means (columns), per-pick means, the cell table and the
cell contrast. Needs the Mitsuba 3 venv and the fabricgen binary."""
import math, os, re, subprocess, sys
import numpy as np
import mitsuba as mi
mi.set_variant("scalar_rgb")
flags = [a for a in sys.argv[1:] if a.startswith("--")]
sys.argv = [sys.argv[0]] + [a for a in sys.argv[1:] if not a.startswith("--")]
scene, out, res, spp = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
text = open(scene).read()
if "--grey" in flags:
    text = text.replace('<string name="albedo" value="yarn"/>', '<rgb name="albedo" value="0.7, 0.7, 0.7"/>')
if "--no-lists" in flags:
    text = re.sub(r'\s*<string name="(warp|weft)_u_max_list" value="[^"]*"/>', "", text)
sw = text[text.index('id="fabric_swatch"'):]
ru = int(re.search(r'name="repeat_u" value="(\d+)"', sw).group(1))
rv = int(re.search(r'name="repeat_v" value="(\d+)"', sw).group(1))
draft = os.path.join(os.path.dirname(os.path.abspath(scene)), "draft.wif")
wif = open(draft).read()
ends = int(re.search(r"(?im)^threads\s*=\s*(\d+)", wif[wif.upper().index("[WARP]"):]).group(1))
picks = int(re.search(r"(?im)^threads\s*=\s*(\d+)", wif[wif.upper().index("[WEFT]"):]).group(1))
ortho = f'''<sensor type="orthographic">
        <transform name="to_world"><scale x="0.5" y="0.5"/><lookat origin="24, 10, 0" target="24, 0.02, 0" up="0, 0, -1"/></transform>
        <sampler type="independent"><integer name="sample_count" value="{spp}"/></sampler>
        <film type="hdrfilm"><integer name="width" value="{res}"/><integer name="height" value="{res}"/><rfilter type="box"/></film>
    </sensor>'''
t = re.sub(r"<sensor .*?</sensor>", "", text, flags=re.S)
t = t.replace("<bsdf type=\"fabric\" id=\"fabric_cloth\"", ortho + "\n    <bsdf type=\"fabric\" id=\"fabric_cloth\"", 1)
if len(sys.argv) > 6:
    az, el = math.radians(float(sys.argv[5])), math.radians(float(sys.argv[6]))
    d = 72.0
    x, y, z = 24 + d * math.cos(el) * math.sin(az), d * math.sin(el), d * math.cos(el) * math.cos(az)
    # the light faces the swatch centre
    t = re.sub(r'<transform name="to_world">\s*<rotate x="1" angle="90"/>\s*<scale value="15"/>\s*<translate x="10" y="70" z="25"/>\s*</transform>',
               f'<transform name="to_world"><scale value="15"/><lookat origin="{x:.3f}, {y:.3f}, {z:.3f}" target="24, 0, 0" up="0, 1, 0"/></transform>', t)
    assert "lookat origin=\"%.3f" % x in t, "light not found"
p = os.path.join(os.path.dirname(os.path.abspath(scene)), "_fold.xml")
open(p, "w").write(t)
fb = os.environ.get("FABRICGEN", "target/release/fabricgen")
subprocess.run([fb, "render", p, "-o", out, "-q"], check=True)
os.remove(p)
a = np.array(mi.Bitmap(out), dtype=np.float64)[..., :3]
lum = a @ np.array([0.2126, 0.7152, 0.0722])
n = lum.shape[0]
# pixel centre -> world x in [23.5, 24.5], z in [0.5, -0.5] (row 0 at -z... top = up = -z)
xs = 23.5 + (np.arange(n) + 0.5) / n
zs = -0.5 + (np.arange(n) + 0.5) / n  # row j: image up is -z, so row 0 is the most negative z
u = (xs - 20.0) / 8.0
v = (zs + 4.0) / 8.0  # rectangle: v grows toward -z; row 0 (z=-0.5) has the largest v
v = v[::-1]
e = np.floor(u * ru * ends).astype(int) % ends
pk = np.floor(v * rv * picks).astype(int) % picks
cells = np.zeros((picks, ends)); cnt = np.zeros((picks, ends))
for j in range(n):
    np.add.at(cells[pk[j]], e, lum[j]); np.add.at(cnt[pk[j]], e, 1)
cells = cells / np.maximum(cnt, 1)
print("mean", round(lum.mean(), 4))
print("per end", " ".join(f"{x:.3f}" for x in cells.mean(0)))
print("per pick", " ".join(f"{x:.3f}" for x in cells.mean(1)))
print("cells (pick rows, top = last pick):")
for row in cells[::-1]:
    print("  " + " ".join(f"{x:.3f}" for x in row))
print(f"cell contrast (max-min)/mean {(cells.max()-cells.min())/cells.mean():.4f}  std/mean {cells.std()/cells.mean():.4f}")
