#!/usr/bin/env python3
"""Runs brdf_values.slang through facet-run on every requested backend and compares each word with the value
computed here, independently of Facet, from the formulas (glTF 2.0 appendix B, KHR_lights_punctual).

usage: check_brdf_values.py FACET_RUN SHADER SEARCH_DIR...   (backends: $FACET_BACKENDS or all three)
"""
import math
import os
import subprocess
import sys

SCALE = 100000.0


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v] if n > 0 else [0.0, 0.0, 0.0]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def ggx_d(n_h, alpha):
    a2 = alpha * alpha
    d = n_h * n_h * (a2 - 1) + 1
    return a2 / (math.pi * d * d)


def smith_v(n_l, n_v, alpha):
    a2 = alpha * alpha
    return 0.5 / (n_l * math.sqrt(n_v * n_v * (1 - a2) + a2) + n_v * math.sqrt(n_l * n_l * (1 - a2) + a2))


def schlick(f0, v_h):
    return f0 + (1 - f0) * (1 - v_h) ** 5


def directions(wi, wo):
    n = [0.0, 1.0, 0.0]
    h = normalize([a + b for a, b in zip(wi, wo)])
    return dot(n, wi), dot(n, wo), dot(n, h), dot(wo, h)


def ggx(f0, roughness, wi, wo):
    """F D V cos for one channel."""
    alpha = max(roughness * roughness, 0.002)
    n_l, n_v, n_h, v_h = directions(wi, wo)
    return schlick(f0, v_h) * ggx_d(n_h, alpha) * smith_v(n_l, n_v, alpha) * n_l


def metallic_roughness(base, metallic, roughness, wi, wo):
    alpha = max(roughness * roughness, 0.002)
    n_l, n_v, n_h, v_h = directions(wi, wo)
    f0 = 0.04 * (1 - metallic) + base * metallic
    f = schlick(f0, v_h)
    c_diff = base * (1 - metallic)
    return ((1 - f) * c_diff / math.pi + f * ggx_d(n_h, alpha) * smith_v(n_l, n_v, alpha)) * n_l


def ggx_albedo(f0, roughness, n_v):
    # Karis' analytic fit of the split-sum table (the library's ambient estimate).
    c0 = [-1.0, -0.0275, -0.572, 0.022]
    c1 = [1.0, 0.0425, 1.04, -0.04]
    r = [roughness * a + b for a, b in zip(c0, c1)]
    a004 = min(r[0] * r[0], 2 ** (-9.28 * n_v)) * r[0] + r[1]
    return min(max(f0 * (-1.04 * a004 + r[2]) + (1.04 * a004 + r[3]), 0.0), 1.0)


def expected():
    up = [0.0, 1.0, 0.0]
    at60 = [math.sqrt(0.75), 0.5, 0.0]
    wo45 = [-math.sqrt(0.5), math.sqrt(0.5), 0.0]
    values = {}
    values[0] = 1.0
    values[1] = 2.0 * 0.5 / math.pi * 0.5
    values[2] = ggx(0.04, 0.5, up, up)
    values[3] = ggx(0.04, 0.5, at60, wo45)
    values[4] = metallic_roughness(1.0, 1.0, 0.3, at60, wo45)
    values[5] = metallic_roughness(0.25, 1.0, 0.3, at60, wo45)
    values[6] = metallic_roughness(0.8, 0.0, 0.7, at60, wo45)
    window = (1 - (2.0 / 4.0) ** 4) ** 2
    values[7] = 100.0 / 4.0 * window / math.pi
    d2 = 4.0 + 4.0 * math.tan(math.pi / 6) ** 2
    t = max(0.0, min(1.0, (math.cos(math.pi / 6) - 0.8) / (0.95 - 0.8)))
    values[8] = 100.0 / d2 * t * t * math.cos(math.pi / 6) / math.pi
    values[9] = 1 / SCALE  # flags: exactly 1
    values[10] = 1 / SCALE
    values[11] = ggx_albedo(0.04, 0.5, 1.0)
    values[12] = (1 - math.exp(-1.0)) ** (1 / 2.2)
    values[13] = 0.5 / math.pi + 0.5
    s = ggx_albedo(1.0, 0.3, math.sqrt(0.5))
    values[14] = s  # metal: no diffuse; occlusion 1
    values[15] = 0.5 / math.pi + ggx(0.04, 0.5, up, up)
    return [round(values[i] * SCALE) for i in range(16)]


def main():
    facet_run, shader, search = sys.argv[1], sys.argv[2], sys.argv[3:]
    backends = [b for b in os.environ.get("FACET_BACKENDS", "vulkan,gl-egl,gl-osmesa").split(",") if b]
    want = expected()
    failures = []
    for backend in backends:
        command = [facet_run, "--backend", backend]
        for d in search:
            command += ["-I", d]
        command.append(shader)
        run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            failures.append(f"{backend}: facet-run failed ({run.returncode}):\n{run.stderr}")
            continue
        words = [int(line, 16) for line in run.stdout.split() if line.strip()]
        got = [w - (1 << 32) if w >= 1 << 31 else w for w in words]
        if len(got) != len(want):
            failures.append(f"{backend}: {len(got)} words, expected {len(want)}")
            continue
        for i, (g, w) in enumerate(zip(got, want)):
            tolerance = max(3, abs(w) * 2e-4)  # float32 on the GPU against doubles here
            if abs(g - w) > tolerance:
                failures.append(f"{backend}: word {i}: {g / SCALE} on the GPU, {w / SCALE} expected")
        print(f"{backend}: " + " ".join(str(g) for g in got))
    print("expected: " + " ".join(str(w) for w in want))
    if failures:
        print("\n".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
