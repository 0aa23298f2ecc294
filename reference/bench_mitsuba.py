#!/usr/bin/env python3
"""Time Mitsuba 3.9.1 rendering a scene, for comparison with FabricGen-rs.

    .venv/bin/python reference/bench_mitsuba.py SCENE.xml --spp N [-D k=v]... [--threads 2]
        [--variants llvm_ad_rgb,scalar_rgb] [--fresh-kernel-cache] [--seed 0]

Prints ONE JSON line on stdout, e.g.
  {"scene": "...", "spp": 32, "defines": {...}, "threads": 2, "width": 128, "height": 128,
   "llvm_cold_s": 0.41, "llvm_warm_s": 0.27, "llvm_load_s": 0.05,
   "scalar_s": 1.9, "scalar_load_s": 0.01, "mitsuba_version": "3.9.1"}
--threads N: total render threads (Dr.Jit pool of N-1 workers plus the calling thread,
which also works; minimum 2). Each variant runs in its own fresh Python process (so "cold" really is the first render
in a process). Times are wall-clock seconds of mi.render(...) until the image is
materialised as a numpy array:
  llvm_cold_s : llvm_ad_rgb, first render of the freshly loaded scene, including JIT
                tracing and compilation. Dr.Jit keeps an on-disk kernel cache
                (~/.drjit); with --fresh-kernel-cache the child gets an empty
                temporary HOME so that no cached kernel is reused (truly cold).
  llvm_warm_s : llvm_ad_rgb, second render of the same loaded scene (seed+1).
  scalar_s    : scalar_rgb, one render.
  *_load_s    : mi.load_file time (not included in the render times).
A variant that fails (e.g. LLVM not found) gives null and an "<variant>_error" entry.
LLVM: set DRJIT_LIBLLVM_PATH (e.g. /lib/x86_64-linux-gnu/libLLVM.so.19.1); if unset and
that file exists it is used.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

CHILD = r"""
import json, sys, time
import numpy as np
import mitsuba as mi, drjit as dr
a = json.loads(sys.argv[1])
mi.set_variant(a["variant"])
dr.set_thread_count(max(1, a["threads"] - 1))  # + the calling thread = threads
mi.set_log_level(mi.LogLevel.Error)
# Loading EXR files (envmaps) deadlocks with a single-worker pool in 3.9.1: load with >= 2.
dr.set_thread_count(max(2, a["threads"] - 1))
t = time.perf_counter(); scene = mi.load_file(a["scene"], **a["defines"]); load = time.perf_counter() - t
dr.set_thread_count(max(1, a["threads"] - 1))
out = {"load_s": load, "version": mi.__version__}
t = time.perf_counter(); img = np.array(mi.render(scene, spp=a["spp"], seed=a["seed"])); out["first_s"] = time.perf_counter() - t
out["height"], out["width"] = int(img.shape[0]), int(img.shape[1])
if a["second"]:
    t = time.perf_counter(); img = np.array(mi.render(scene, spp=a["spp"], seed=a["seed"] + 1)); out["second_s"] = time.perf_counter() - t
print("RESULT " + json.dumps(out))
"""


def run_child(variant, args, defines, second, fresh_cache):
    env = dict(os.environ)
    lib = "/lib/x86_64-linux-gnu/libLLVM.so.19.1"
    if "DRJIT_LIBLLVM_PATH" not in env and os.path.exists(lib):
        env["DRJIT_LIBLLVM_PATH"] = lib
    tmp = None
    if fresh_cache:
        tmp = tempfile.TemporaryDirectory()
        env["HOME"] = tmp.name
    payload = json.dumps({"variant": variant, "threads": args.threads, "scene": os.path.abspath(args.scene),
                          "defines": defines, "spp": args.spp, "seed": args.seed, "second": second})
    try:
        p = subprocess.run([sys.executable, "-c", CHILD, payload], env=env, capture_output=True, text=True)
    finally:
        if tmp:
            tmp.cleanup()
    for line in p.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:]), None
    return None, (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]


def main():
    ap = argparse.ArgumentParser(description="Time Mitsuba 3.9.1 on a scene; prints one JSON line.")
    ap.add_argument("scene")
    ap.add_argument("--spp", type=int, required=True)
    ap.add_argument("-D", dest="defines", action="append", default=[], metavar="K=V")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--variants", default="llvm_ad_rgb,scalar_rgb")
    ap.add_argument("--fresh-kernel-cache", action="store_true")
    args = ap.parse_args()
    defines = {}
    for kv in args.defines:
        k, _, v = kv.partition("=")
        defines[k] = v
    res = {"scene": args.scene, "spp": args.spp, "defines": defines, "threads": args.threads,
           "fresh_kernel_cache": args.fresh_kernel_cache}
    for v in args.variants.split(","):
        r, err = run_child(v, args, defines, second=v.startswith("llvm"),
                           fresh_cache=args.fresh_kernel_cache and v.startswith("llvm"))
        key = "llvm" if v.startswith("llvm") else "scalar"
        if r is None:
            res.update({f"{key}_error": err})
            if key == "llvm":
                res.update({"llvm_cold_s": None, "llvm_warm_s": None})
            else:
                res["scalar_s"] = None
            continue
        res["width"], res["height"], res["mitsuba_version"] = r["width"], r["height"], r["version"]
        res[f"{key}_load_s"] = round(r["load_s"], 4)
        if key == "llvm":
            res["llvm_cold_s"] = round(r["first_s"], 4)
            res["llvm_warm_s"] = round(r["second_s"], 4)
        else:
            res["scalar_s"] = round(r["first_s"], 4)
    print(json.dumps(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
