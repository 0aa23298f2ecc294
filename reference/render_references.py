#!/usr/bin/env python3
"""Render the Mitsuba 3 reference images for FabricGen-rs' renderer tests.

Pinned version: mitsuba==3.9.1 (the script refuses any other version).

Setup (once; the venv is git-ignored):
    python3 -m venv .venv && .venv/bin/pip install mitsuba==3.9.1 numpy
    # optional, much faster than scalar_rgb: LLVM for the llvm_ad_rgb variant
    apt-get install -y libllvm19
    export DRJIT_LIBLLVM_PATH=/lib/x86_64-linux-gnu/libLLVM.so.19.1

Run (from the repository root):
    .venv/bin/python reference/render_references.py [names...]   # render all / named scenes
    .venv/bin/python reference/render_references.py --check       # only verify the files exist
    .venv/bin/python reference/render_references.py --list        # list the scenes
    .venv/bin/python reference/render_references.py --table       # README metrics table from meta.json
    .venv/bin/python reference/render_references.py --index       # rewrite reference/index.json (also done after renders)
Options: --variant llvm_ad_rgb|scalar_rgb (default: llvm_ad_rgb if it loads,
else scalar_rgb), --threads N (total threads incl. the calling one, default 2, minimum 2), --ref-scale F (multiply ref spp, for quick trials).

For every scene in SCENES this writes, in reference/<name>/:
  ref.exr          float32 RGB, ref_spp samples/pixel (sum of passes of PASS_SPP spp,
                   pass k rendered with seed 1000*k, so the first pass has seed 0);
  mitsuba_test.exr float32 RGB, the same scene at test_spp with seed 1 (one render);
  mitsuba_test2.exr the same at test_spp with seed 2: with mitsuba_test.exr, the pair of
                   equal-spp Mitsuba renders the reference tests compare ours against
                   (`--test2-only` renders just this file, leaving ref.exr as it is);
  meta.json        spp, seeds, variant, size, -D defines, and Mitsuba's own error of
                   mitsuba_test.exr against ref.exr (rmse, rel_mse, mae, bias per channel).
Metrics (a = mitsuba_test, b = ref, over all pixels and the 3 channels):
  rmse    = sqrt(mean((a-b)^2))
  rel_mse = mean((a-b)^2 / (b^2 + 1e-2))
  mae     = mean(|a-b|)
  bias[c] = (mean(a_c) - mean(b_c)) / mean(b_c)       (per channel r, g, b)
"""
import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
MITSUBA_VERSION = "3.9.1"
PASS_SPP = 256          # samples per pass for the reference (bounds JIT memory)
TEST_SEED = 1
TEST2_SEED = 2
REF_SEED_STRIDE = 1000  # ref pass k uses seed REF_SEED_STRIDE * k

# name -> (test_spp, ref_spp, defines passed to mi.load_file, what it isolates)
SCENES = {
    "cbox":             (32, 4096, {"res": "128"}, "the real Mitsuba cbox.xml as is: path max_depth 6, tent filter, obj meshes, smooth dielectric and conductor spheres, area light"),
    "simple":           (64, 8192, {"res": "128"}, "the real Mitsuba simple.xml as is: direct integrator, ASCII ply teapot, two point lights, box filter, no fov given (focal_length default 50mm = 46.79 deg diagonal, x_fov 34.02 on a square film), default float16 film (the EXRs here are float32)"),
    "bunny_ply":        (16, 2048, {}, "binary little-endian PLY without normals (computed), area light, path max_depth 3"),
    "shapes":           (32, 4096, {}, "rectangle, cube, disk, sphere (center/radius and to_world); rotate and non-uniform scale"),
    "flip_normals":     (32, 4096, {}, "one-sided area lights, one-sided diffuse from behind, flip_normals on rectangle emitter/diffuse and sphere"),
    "face_normals":     (32, 4096, {}, "obj with vn (smooth) vs face_normals=true vs obj without vn (computed normals); point light"),
    "texture":          (32, 4096, {}, "bitmap reflectance (sRGB PNG, bilinear) on rectangle, obj quad (vt flip), cube, sphere uv"),
    "twosided":         (32, 4096, {}, "twosided with one child and with front/back children vs one-sided diffuse"),
    "constant_env":     (32, 4096, {}, "constant environment emitter, visible background, path max_depth 4"),
    "hide_emitters":    (32, 4096, {}, "path hide_emitters=true with a constant environment and a camera-facing area light"),
    "fov_x":            (16, 4096, {}, "fov_axis=x on a 96x64 film (emitters only, box filter)"),
    "fov_y":            (16, 4096, {}, "fov_axis=y on a 96x64 film"),
    "fov_diagonal":     (16, 4096, {}, "fov_axis=diagonal on a 96x64 film"),
    "fov_smaller":      (16, 4096, {}, "fov_axis=smaller on a 64x96 film (= x here)"),
    "fov_larger":       (16, 4096, {}, "fov_axis=larger on a 64x96 film (= y here)"),
    "clip":             (32, 4096, {}, "near_clip / far_clip as camera-space z planes"),
    "crop":             (16, 4096, {}, "crop_offset_x/y, crop_width/height (64x48 window of a 128x96 film), gaussian filter at the crop border"),
    "rfilter_box":      (64, 8192, {}, "box reconstruction filter (emitters only, sub-pixel detail)"),
    "rfilter_gaussian": (64, 8192, {}, "default gaussian filter (no rfilter tag)"),
    "rfilter_tent":     (64, 8192, {}, "tent filter"),
    "path_depth2":      (32, 4096, {}, "path max_depth=2 (direct only) in a Cornell box with boxes"),
    "path_depth3":      (32, 4096, {}, "path max_depth=3 with rr_depth=1 (Russian roulette at every bounce)"),
    "direct_samples":   (16, 2048, {}, "direct integrator, emitter_samples=3, bsdf_samples=2"),
    "envmap":           (16, 2048, {}, "envmap.exr (512x256) with to_world rotation and scale 1.5, visible background, diffuse + mirror spheres: importance sampling and MIS of the map, path max_depth 3"),
    "spot_directional": (32, 2048, {}, "spot (cutoff/beam_width falloff), spot with a projected bitmap texture, directional (direction, rgb irradiance); path max_depth 3"),
    "thinlens":         (32, 2048, {}, "thinlens: aperture_radius 0.12, focus_distance 5, fov_axis y on a 96x72 film; depth of field in front of and behind the focal plane"),
    "orthographic":     (32, 2048, {}, "orthographic with a scaled to_world (extent) and lookat, near/far clip; area sphere light"),
    "checkerboard":     (32, 2048, {}, "checkerboard (to_uv, defaults, nested bitmap color1); EXR bitmap (clamp) and HDR/RGBE bitmap (nearest, mirror, to_uv)"),
    "textured_area_light": (32, 2048, {}, "area lights with checkerboard radiance on a rectangle, an obj quad (vt) and a disk ((r, phi) uv); path max_depth 3"),
    "bitmap_area_light": (32, 2048, {}, "area lights with a bitmap (sRGB PNG) radiance on a rectangle and an obj quad (vt); Mitsuba samples them by texel luminance, we by area"),
    "sampler_stratified":  (12, 4096, {}, "stratified sampler (sample_count 12 rounded to 16), direct integrator, elliptical disk area light (soft shadows), box filter"),
    "sampler_multijitter": (12, 4096, {}, "multijitter sampler (sample_count 12: a 4x3 grid), direct integrator, elliptical disk area light (soft shadows), box filter"),
    "sampler_ldsampler":   (8, 4096, {}, "ldsampler (sample_count 8 rounded to 16), direct integrator, elliptical disk area light (soft shadows), box filter"),
    "xml_features":     (32, 4096, {}, "XML: default/$, id/ref, include, matrix, value= forms of translate/rotate/scale/point, single-number rgb"),
    "spongecake_volpath": (32, 2048, {}, "spongecake (one layer of isotropic flakes, T 1, random-walk multiple scattering) on a rectangle vs Mitsuba volpath through a thin homogeneous medium with the sggx phase (S = I) in a null cube (mitsuba_scene.xml)"),
    "metals":           (32, 2048, {}, "conductor presets Au/Cu/Al, roughconductor ggx/beckmann, isotropic and anisotropic, eta/k, sample_visible=false, bitmap alpha"),
    "glass":            (32, 2048, {}, "dielectric, thindielectric, roughdielectric ggx/beckmann (iso, aniso, named and numeric IORs, specular_transmittance)"),
    "plastics":         (32, 2048, {}, "plastic and roughplastic, nonlinear on/off, int_ior, textured diffuse_reflectance, specular_reflectance"),
    "normalmap":        (32, 2048, {}, "normalmap, bumpmap, blendbsdf (bitmap weight), mask (bitmap opacity) over twosided"),
    "nested_wrappers":  (32, 2048, {}, "wrappers nested without limits: blendbsdf of blendbsdf, normalmap under blendbsdf, twosided of blendbsdf of normalmap with a bumpmap back side, mask of blendbsdf of mask over twosided"),
    "null_bsdf":        (32, 2048, {}, "null BSDF: an invisible sphere that blocks shadow rays, blendbsdf of null and diffuse, mask of blendbsdf of null and roughconductor"),
    "rfilter_mitchell": (64, 8192, {}, "mitchell reconstruction filter, Mitsuba's defaults B = C = 1/3, radius 2 px (emitters only, sub-pixel detail)"),
    "rfilter_lanczos":  (64, 8192, {}, "lanczos reconstruction filter, Mitsuba's default lobes = 3 (radius 3 px; emitters only, sub-pixel detail)"),
    "legacy_v05":       (32, 2048, {}, "a Mitsuba 0.5 file upgraded as Mitsuba 3 does: camelCase names, diffuseReflectance of diffuse, uscale/vscale/uoffset/voffset to to_uv; includes at 0.6.0 and 3.0.0 keep their own version"),
    "area_emitter_ref": (32, 2048, {}, "top-level area emitters with ids referenced from shapes (a ref before the declaration, a named ref), and one never referenced that lights nothing"),
    "spectra":          (32, 2048, {}, "spectra converted as Mitsuba's RGB variants do: wavelength:value reflectances (D65, clamped) and radiance/intensity (no D65), a .spd reflectance, single-valued spectra as radiance (not white) and reflectance (grey), a d65 environment with scale"),
    "serialized":       (32, 2048, {}, "serialized meshes: three in one file (version 4 dictionary), shape_index, single and double precision, stored normals, computed normals, texture coordinates, face_normals"),
    "instancing":       (32, 4096, {}, "shapegroup + instance: a group of an obj mesh, sphere, disk and textured rectangle instanced three times (a forward reference, rotate/uniform scale/translate, translate), a group of a cube and a face_normals obj under a non-uniform scale, a group never instanced (renders nothing)"),
    # plugins (issue 16)
    "principled":       (32, 2048, {}, "principled BSDF: defaults, metallic, spec_trans glass-like (eta), clearcoat, sheen + sheen_tint + flatness, anisotropic + spec_tint half-metal, one transmissive principled (specular) inside a blendbsdf, a twosided principled floor with a bitmap base_color"),
    # volpath (issue 16)
    "volpath_glass_hg":       (32, 2048, {}, "volpath: smooth dielectric sphere holding a homogeneous medium, hg g 0.7, rgb albedo, sample_emitters false; max_depth 24"),
    "volpath_fog_null":       (32, 2048, {}, "volpath: top-level fog medium referenced as a null cube's interior, a diffuse sphere inside the fog, area light outside: NEE through null boundaries and media"),
    "volpath_rough_boundary": (32, 2048, {}, "volpath: roughdielectric ggx sphere and beckmann cube holding media (isotropic default phase; hg g -0.4, absorbing); max_depth 16"),
    "volpath_camera_fog":     (32, 2048, {}, "volpath: sensor medium (camera inside a fog filling a null sphere), point light and area light in the fog, environment seen through it"),
    "volpath_spectral":       (32, 2048, {}, "volpath: coloured sigma_t with scale (spectral free flights), and grey sigma_t with coloured albedo and has_spectral_extinction false; max_depth 32"),
    "direct_projective": (32, 2048, {}, "direct_projective in a forward render: one emitter and one BSDF sample with MIS, as direct (diffuse, roughconductor and roughplastic under an area light and a constant environment)"),
    "moment":           (32, 2048, {}, "moment integrator over path (max_depth 5) and direct: the RGB layer Mitsuba writes is the first nested integrator's image"),
    "aov":              (32, 2048, {}, "aov integrator (depth, sh_normal, albedo AOVs) over path (max_depth 5): the RGB layer Mitsuba writes is the nested integrator's image"),
    "polarizer":        (32, 2048, {}, "polarizer (theta, transmittance), retarder (delta, coloured transmittance) and circular in an RGB variant: pass-throughs of weight 0.5 T, T, 0.5 T in front of diffuse spheres, area light and constant environment"),
    # curves (issue 16)
    "cylinder":         (32, 2048, {}, "cylinder: open tube by p0/p1/radius and by to_world (rotate, uniform scale), checkerboard uv (to_uv), twosided inner wall, flip_normals one-sided, a thin cylinder area emitter"),
    "linearcurve":      (32, 2048, {}, "linearcurve: a curve file of tapered helices, a zigzag with sharp joints, a tapered two-point cone; to_world scales positions, not radii; checkerboard uv over all segments"),
    "bsplinecurve":     (32, 2048, {}, "bsplinecurve: a curve file of tapered helical strands, a four-point curve of bulging radius, a straight tube from collinear points, an arch of radius 0 at its ends (no caps); to_world scales positions, not radii; checkerboard uv over all segments"),
}

# Scenes whose Mitsuba side is a different file in the scene's folder (ours uses
# plugins Mitsuba lacks); our renderer always reads scene.xml.
MITSUBA_SIDE = {
    "spongecake_volpath": "mitsuba_scene.xml",
}


def scene_path(name):
    return os.path.join(HERE, name, "scene.xml")


def mitsuba_scene_path(name):
    """The file Mitsuba renders: scene.xml, or the scene's MITSUBA_SIDE file."""
    return os.path.join(HERE, name, MITSUBA_SIDE.get(name, "scene.xml"))


def write_index():
    """reference/index.json: every scene with its test spp, ref spp, defines, purpose."""
    idx = [{"name": n, "scene": f"reference/{n}/scene.xml", "test_spp": t, "ref_spp": r,
            "defines": d, "isolates": w} for n, (t, r, d, w) in SCENES.items()]
    with open(os.path.join(HERE, "index.json"), "w") as f:
        json.dump({"mitsuba_version": MITSUBA_VERSION, "scenes": idx}, f, indent=1)
        f.write("\n")


def check(names):
    missing = []
    for n in names:
        for f in ("scene.xml", "ref.exr", "mitsuba_test.exr", "mitsuba_test2.exr", "meta.json"):
            p = os.path.join(HERE, n, f)
            if not os.path.isfile(p):
                missing.append(p)
    for p in missing:
        print("MISSING", os.path.relpath(p, HERE))
    print(f"checked {len(names)} scenes: {'OK' if not missing else str(len(missing)) + ' files missing'}")
    return 0 if not missing else 1


def pick_variant(mi, wanted):
    if wanted:
        mi.set_variant(wanted)
        return wanted
    try:
        mi.set_variant("llvm_ad_rgb")
        import drjit as dr
        dr.eval(dr.ones(mi.Float, 4))   # forces LLVM to load
        return "llvm_ad_rgb"
    except Exception as e:  # noqa: BLE001
        print(f"llvm_ad_rgb unavailable ({e}); using scalar_rgb "
              "(set DRJIT_LIBLLVM_PATH to libLLVM.so.19.1 for speed)")
        mi.set_variant("scalar_rgb")
        return "scalar_rgb"


def metrics(np, a, b):
    d = a.astype(np.float64) - b.astype(np.float64)
    b64 = b.astype(np.float64)
    mb = b64.reshape(-1, 3).mean(axis=0)
    ma = a.astype(np.float64).reshape(-1, 3).mean(axis=0)
    return {
        "rmse": float(np.sqrt(np.mean(d * d))),
        "rel_mse": float(np.mean(d * d / (b64 * b64 + 1e-2))),
        "mae": float(np.mean(np.abs(d))),
        "bias": [float((ma[c] - mb[c]) / mb[c]) if mb[c] != 0 else 0.0 for c in range(3)],
        "mean_ref": [float(x) for x in mb],
        "mean_test": [float(x) for x in ma],
    }


def write_exr(mi, np, path, arr):
    # Mitsuba 3.9.1 deadlocks in OpenEXR I/O (read and write) when the Dr.Jit
    # pool has a single worker (dr.set_thread_count(1)): use 2 around the I/O.
    import drjit as dr
    saved = dr.thread_count()
    dr.set_thread_count(max(2, saved))
    try:
        _write_exr(mi, np, path, arr)
    finally:
        dr.set_thread_count(saved)


def _write_exr(mi, np, path, arr):
    arr = np.ascontiguousarray(arr, dtype=np.float32)
    assert arr.ndim == 3 and arr.shape[2] == 3, arr.shape
    bmp = mi.Bitmap(arr, mi.Bitmap.PixelFormat.RGB)
    assert bmp.pixel_format() == mi.Bitmap.PixelFormat.RGB
    assert bmp.component_format() == mi.Struct.Type.Float32
    bmp.write(path)
    back = mi.Bitmap(path)   # verify what is on disk
    assert back.pixel_format() == mi.Bitmap.PixelFormat.RGB, back
    assert back.component_format() == mi.Struct.Type.Float32, back
    assert back.channel_count() == 3


def load(mi, path, defines):
    # Mitsuba 3.9.1 deadlocks reading an EXR texture (envmap.exr) with a
    # one-worker Dr.Jit pool, as in write_exr: load with two.
    import drjit as dr
    saved = dr.thread_count()
    dr.set_thread_count(max(2, saved))
    try:
        return mi.load_file(path, **defines)
    finally:
        dr.set_thread_count(saved)


def render(mi, dr, np, scene, spp, seed):
    img = mi.render(scene, spp=spp, seed=seed)
    a = np.array(img, dtype=np.float32)
    # Integrators with AOVs (moment, aov) give R, G, B first, then their AOV
    # channels: the reference is that first RGB layer.
    if a.shape[2] > 3 and len(scene.integrator().aov_names()) > 0:
        a = np.ascontiguousarray(a[:, :, :3])
    if a.shape[2] != 3:
        raise RuntimeError(f"film gives {a.shape[2]} channels, expected RGB")
    return a


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("names", nargs="*")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--table", action="store_true", help="print the README metrics table from meta.json")
    ap.add_argument("--index", action="store_true", help="only (re)write reference/index.json")
    ap.add_argument("--variant", default=None)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--ref-scale", type=float, default=1.0)
    ap.add_argument("--test2-only", action="store_true",
                    help="render only mitsuba_test2.exr (seed 2) and add it to meta.json")
    args = ap.parse_args()
    names = args.names or list(SCENES)
    for n in names:
        if n not in SCENES:
            sys.exit(f"unknown scene {n!r}; known: {', '.join(SCENES)}")
    if args.list:
        for n in names:
            t, r, d, what = SCENES[n]
            print(f"{n:18s} test_spp={t:<4d} ref_spp={r:<5d} {d or ''} {what}")
        return 0
    if args.check:
        return check(names)
    if args.index:
        write_index()
        return 0
    if args.table:
        for n in names:
            with open(os.path.join(HERE, n, "meta.json")) as f:
                m = json.load(f)
            e = m["metrics_mitsuba_test_vs_ref"]
            print(f"| {n} | {SCENES[n][3]} | {m['width']}×{m['height']} | {m['test_spp']} | {m['ref_spp']} | "
                  f"{e['rmse']:.4g} | {e['rel_mse']:.4g} | {e['mae']:.4g} | "
                  + ", ".join(f"{b:+.4f}" for b in e["bias"]) + " |")
        return 0

    lib = "/lib/x86_64-linux-gnu/libLLVM.so.19.1"
    if "DRJIT_LIBLLVM_PATH" not in os.environ and os.path.exists(lib):
        os.environ["DRJIT_LIBLLVM_PATH"] = lib
    import numpy as np
    import mitsuba as mi
    import drjit as dr
    if mi.__version__ != MITSUBA_VERSION:
        sys.exit(f"mitsuba {mi.__version__} found, {MITSUBA_VERSION} required")
    variant = pick_variant(mi, args.variant)
    # The calling thread works too: a pool of N-1 workers gives N threads in all
    # (Mitsuba's scalar log then reports "N threads").
    dr.set_thread_count(max(1, args.threads - 1))
    mi.set_log_level(mi.LogLevel.Warn)
    print(f"mitsuba {mi.__version__}, variant {variant}, {args.threads} threads")

    t_all = time.time()
    if args.test2_only:
        for i, n in enumerate(names):
            test_spp, _, defines, _ = SCENES[n]
            scene = load(mi, mitsuba_scene_path(n), defines)
            t1 = time.time()
            test2 = render(mi, dr, np, scene, test_spp, TEST2_SEED)
            t_test2 = time.time() - t1
            d = os.path.join(HERE, n)
            write_exr(mi, np, os.path.join(d, "mitsuba_test2.exr"), test2)
            with open(os.path.join(d, "meta.json")) as f:
                meta = json.load(f)
            meta["test2_seed"] = TEST2_SEED
            meta["test2_variant"] = variant
            meta["render_seconds"]["test2"] = round(t_test2, 3)
            with open(os.path.join(d, "meta.json"), "w") as f:
                json.dump(meta, f, indent=2)
                f.write("\n")
            print(f"[{i + 1}/{len(names)}] {n:18s} test2 {test_spp} spp {t_test2:.2f}s", flush=True)
        print(f"done in {time.time() - t_all:.1f}s")
        return 0
    for i, n in enumerate(names):
        test_spp, ref_spp, defines, what = SCENES[n]
        if args.ref_scale != 1.0:
            ref_spp = max(1, int(round(ref_spp * args.ref_scale)))
        t0 = time.time()
        scene = load(mi, mitsuba_scene_path(n), defines)
        film = scene.sensors()[0].film()
        # reference: passes of PASS_SPP, seeds 0, 1000, 2000, ...
        npass = max(1, -(-ref_spp // PASS_SPP))
        per = -(-ref_spp // npass)
        acc = None
        seeds = []
        for k in range(npass):
            seeds.append(REF_SEED_STRIDE * k)
            a = render(mi, dr, np, scene, per, seeds[-1]).astype(np.float64)
            acc = a if acc is None else acc + a
        ref = (acc / npass).astype(np.float32)
        t_ref = time.time() - t0
        t1 = time.time()
        test = render(mi, dr, np, scene, test_spp, TEST_SEED)
        t_test = time.time() - t1
        t1 = time.time()
        test2 = render(mi, dr, np, scene, test_spp, TEST2_SEED)
        t_test2 = time.time() - t1
        d = os.path.join(HERE, n)
        write_exr(mi, np, os.path.join(d, "ref.exr"), ref)
        write_exr(mi, np, os.path.join(d, "mitsuba_test.exr"), test)
        write_exr(mi, np, os.path.join(d, "mitsuba_test2.exr"), test2)
        m = metrics(np, test, ref)
        meta = {
            "name": n,
            "isolates": what,
            "scene": f"reference/{n}/scene.xml",
            "mitsuba_scene": f"reference/{n}/{MITSUBA_SIDE.get(n, 'scene.xml')}",
            "mitsuba_version": mi.__version__,
            "variant": variant,
            "defines": defines,
            "width": int(ref.shape[1]),
            "height": int(ref.shape[0]),
            "film_size": [int(x) for x in film.size()],
            "crop_offset": [int(x) for x in film.crop_offset()],
            "test_spp": test_spp,
            "test_seed": TEST_SEED,
            "test2_seed": TEST2_SEED,
            "ref_spp": per * npass,
            "ref_passes": npass,
            "ref_spp_per_pass": per,
            "ref_seeds": seeds if len(seeds) <= 4 else
                f"{REF_SEED_STRIDE}*k for k in 0..{npass - 1} (one pass per seed, mean of passes)",
            "metrics_mitsuba_test_vs_ref": m,
            "metric_definitions": {
                "rmse": "sqrt(mean((a-b)^2)) over all pixels and channels, a=mitsuba_test, b=ref",
                "rel_mse": "mean((a-b)^2/(b^2+1e-2))",
                "mae": "mean(|a-b|)",
                "bias": "per channel (mean(a_c)-mean(b_c))/mean(b_c)",
            },
            "render_seconds": {"ref": round(t_ref, 2), "test": round(t_test, 3), "test2": round(t_test2, 3)},
            "threads": args.threads,
        }
        with open(os.path.join(d, "meta.json"), "w") as f:
            json.dump(meta, f, indent=2)
            f.write("\n")
        print(f"[{i + 1}/{len(names)}] {n:18s} {ref.shape[1]}x{ref.shape[0]} "
              f"test {test_spp} / ref {per * npass} spp  ref {t_ref:6.1f}s  "
              f"rmse {m['rmse']:.4g} relmse {m['rel_mse']:.4g} "
              f"bias {' '.join(f'{b:+.4f}' for b in m['bias'])}", flush=True)
    write_index()
    print(f"done in {time.time() - t_all:.1f}s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
