"""Renders a scene with Mitsuba 3 for `fabricgen compare SCENE.xml --mitsuba`.

Run by fabricgen with the Python that has the `mitsuba` module; the request
is one JSON object on standard input:
  {"probe": true}                       -> report the version and RGB variants
  {"scene", "defines", "spp", "seeds", "sensor", "variant", "threads", "outputs"}
                                        -> render once per seed, write EXRs
The answer is one line on standard output starting with FABRICGEN_RESULT,
followed by JSON. Errors go to standard error with exit code 1.
Needs only the mitsuba package (no numpy).
"""
import glob
import json
import os
import sys
import time

# Fastest first; compare only uses RGB variants (our renderer is RGB).
PREFERRED = ["cuda_ad_rgb", "llvm_ad_rgb", "scalar_rgb"]


def find_libllvm():
    """Dr.Jit's LLVM backend needs libLLVM; point it at a system copy if unset."""
    if "DRJIT_LIBLLVM_PATH" in os.environ:
        return
    pats = ["/lib/x86_64-linux-gnu/libLLVM.so*", "/usr/lib/x86_64-linux-gnu/libLLVM*.so*",
            "/usr/lib/llvm-*/lib/libLLVM*.so*", "/lib/aarch64-linux-gnu/libLLVM.so*",
            "/usr/lib/aarch64-linux-gnu/libLLVM*.so*", "/opt/homebrew/opt/llvm/lib/libLLVM.dylib",
            "/usr/local/opt/llvm/lib/libLLVM.dylib"]
    for pat in pats:
        found = sorted(glob.glob(pat))
        if found:
            os.environ["DRJIT_LIBLLVM_PATH"] = found[-1]
            return


def usable(mi, dr, variant):
    """Whether `variant` is compiled in and its backend runs here."""
    if variant not in mi.variants():
        return False
    try:
        mi.set_variant(variant)
        dr.eval(dr.ones(mi.Float, 4))
        return True
    except Exception:  # noqa: BLE001 (no GPU, no libLLVM: the variant is unusable)
        return False


def pick(mi, dr, wanted):
    if wanted:
        if wanted not in mi.variants():
            fail(f"Mitsuba variant {wanted!r} is not in this build; it has: {', '.join(mi.variants())}")
        if not wanted.endswith("_rgb"):
            fail(f"variant {wanted!r}: compare needs an RGB variant (ours renders RGB), e.g. llvm_ad_rgb")
        if not usable(mi, dr, wanted):
            fail(f"variant {wanted!r} does not run here (llvm_*: install libLLVM or set "
                 "DRJIT_LIBLLVM_PATH; cuda_*: needs an NVIDIA GPU)")
        return wanted
    for v in PREFERRED:
        if usable(mi, dr, v):
            return v
    fail(f"no RGB variant of Mitsuba runs here (tried {', '.join(PREFERRED)})")


def fail(message):
    print(message, file=sys.stderr)
    sys.exit(1)


def main():
    req = json.load(sys.stdin)
    find_libllvm()
    import drjit as dr
    import mitsuba as mi
    if req.get("probe"):
        print("FABRICGEN_RESULT " + json.dumps({
            "version": mi.__version__, "variants": mi.variants(),
            "python": sys.executable}), flush=True)
        return
    variant = pick(mi, dr, req.get("variant"))
    mi.set_variant(variant)
    threads = req.get("threads")
    # The calling thread renders too: a pool of N - 1 gives N threads.
    pool = max(1, threads - 1) if threads else dr.thread_count()
    mi.set_log_level(mi.LogLevel.Warn)
    t0 = time.perf_counter()
    # Mitsuba 3.9.1 deadlocks in OpenEXR I/O (an envmap or a bitmap texture
    # being read, an image written) with a one-worker pool: I/O gets two.
    dr.set_thread_count(max(2, pool))
    try:
        scene = mi.load_file(req["scene"], **req.get("defines", {}))
    except Exception as e:  # noqa: BLE001
        fail(f"Mitsuba could not load {req['scene']}: {e}")
    load_s = time.perf_counter() - t0
    sensors = scene.sensors()
    sensor = req.get("sensor", 0)
    if not 0 <= sensor < len(sensors):
        fail(f"sensor {sensor} asked for, but Mitsuba finds {len(sensors)} in {req['scene']}")
    times = []
    for seed, out in zip(req["seeds"], req["outputs"]):
        dr.set_thread_count(pool)
        t = time.perf_counter()
        img = mi.render(scene, spp=req["spp"], seed=seed, sensor=sensor)
        dr.eval(img)
        dr.sync_thread()
        times.append(time.perf_counter() - t)
        channels = img.shape[2]
        if channels < 3:
            fail(f"the film gives {channels} channels; compare needs RGB")
        if channels > 3 and len(scene.integrator().aov_names()) > 0:
            # moment / aov: R, G, B come first, then the AOV channels; the
            # image compared is that first RGB layer.
            img = img[:, :, 0:3]
        bmp = mi.Bitmap(img)
        bmp = bmp.convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.Float32, srgb_gamma=False)
        dr.set_thread_count(max(2, pool))
        bmp.write(out)
    film = sensors[sensor].film()
    print("FABRICGEN_RESULT " + json.dumps({
        "version": mi.__version__, "variant": variant, "load_s": load_s,
        "render_s": times, "threads": pool + 1,
        "size": [int(x) for x in film.crop_size()],
        "python": sys.executable}), flush=True)


if __name__ == "__main__":
    main()
