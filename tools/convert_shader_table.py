#!/usr/bin/env python3
"""Converts ../shared/data/shaders.json (the game's 4008 programs, MIT, from ssbh_wgpu) into the
compact line format embedded by src/shader_db: one program per line,

    NAME FLAGS COMPLEXITY ATTRS PARAMS

FLAGS is a string of 0/1 for discard, premultiplied, receives_shadow, sh, lighting,
anisotropic_rotation. ATTRS and PARAMS are comma lists ("-" when empty); parameters are shortened
(CustomVector -> V, CustomFloat -> F, CustomBoolean -> B, Texture -> T, BlendState -> BS,
RasterizerState -> RS) and samplers are dropped because SamplerN always accompanies TextureN.
"""
import json, sys

src = sys.argv[1] if len(sys.argv) > 1 else "../shared/data/shaders.json"
dst = sys.argv[2] if len(sys.argv) > 2 else "assets/shader_programs.txt"
SHORT = [("CustomVector", "V"), ("CustomFloat", "F"), ("CustomBoolean", "B"),
         ("Texture", "T"), ("BlendState", "BS"), ("RasterizerState", "RS")]

def short(p):
    for long, s in SHORT:
        if p.startswith(long):
            return s + p[len(long):]
    raise SystemExit("unknown parameter " + p)

programs = json.load(open(src))["shaders"]
with open(dst, "w") as out:
    out.write("# smush_viewer shader program table, converted from ssbh_wgpu's shaders.json (MIT, see LICENSE-ssbh_wgpu.txt)\n")
    for s in programs:
        flags = "".join("1" if s[k] else "0" for k in
                        ["discard", "premultiplied", "receives_shadow", "sh", "lighting", "anisotropic_rotation"])
        params = [short(p) for p in s["params"] if not p.startswith("Sampler")]
        out.write("%s %s %.4f %s %s\n" % (s["name"], flags, s["complexity"],
                  ",".join(s["attrs"]) or "-", ",".join(params) or "-"))
print(len(programs), "programs ->", dst)
