#!/usr/bin/env python3
"""Mitsuba 3.9.1's own RGB conversion of the spectra that renderer/src/math/spectrum.rs
tests: loads a tiny scene in scalar_rgb and prints what mi.traverse reads back, as the
expected values baked into the Rust tests (`spectra_match_mitsuba`).

    .venv/bin/python reference/spectra/mitsuba_conversion.py
"""
import os
import mitsuba as mi

mi.set_variant("scalar_rgb")
HERE = os.path.dirname(os.path.abspath(__file__))
CASES = {
    # id: (bsdf reflectance or emitter radiance, spectrum attribute)
    "refl_list": ("reflectance", 'value="400:0.2, 500:0.5, 600:0.8, 700:0.3"'),
    "refl_clamp": ("reflectance", 'value="400:0.9, 550:1.5, 700:-0.5"'),
    "refl_uniform": ("reflectance", 'value="0.5"'),
    "refl_spd": ("reflectance", 'filename="white.spd"'),
    "emit_list": ("radiance", 'value="400:1, 500:8, 600:15.6, 700:18.4"'),
    "emit_uniform": ("radiance", 'value="10"'),
    "emit_negative": ("radiance", 'value="400:-1, 500:2, 700:3"'),
}
shapes = []
for k, (what, attr) in CASES.items():
    if what == "reflectance":
        inner = f'<bsdf type="diffuse"><spectrum name="reflectance" {attr}/></bsdf>'
    else:
        inner = f'<emitter type="area"><spectrum name="radiance" {attr}/></emitter>'
    shapes.append(f'<shape type="sphere" id="{k}">{inner}</shape>')
xml = '<scene version="3.0.0">' + "".join(shapes) + "</scene>"
mi.file_resolver().prepend(HERE)
params = mi.traverse(mi.load_string(xml))
for k, (what, _) in CASES.items():
    key = f"{k}.bsdf.reflectance.value" if what == "reflectance" else f"{k}.emitter.radiance.value"
    v = params[key]
    v = [float(v)] * 3 if isinstance(v, float) else [float(x) for x in v]
    print(k, " ".join(f"{x:.9g}" for x in v))
