#!/usr/bin/env python3
"""Writes COUNT valid JCFs with random, seeded combinations of shaders, properties, lights and
post chains (bench/scale_bench.sh). Property values come from small sets, as a designer's styles
share most of their choices, so configs repeat variants the way an app's styles do."""
import argparse
import json
import os
import random

LIGHTS = [
    {"type": "directional", "position": [1, 1, 2], "intensity": 1.0},
    {"type": "directional", "position": [-1, 2, 1], "color": [255, 240, 220], "intensity": 0.8},
    {"type": "point", "position": [2, 2, 2], "intensity": 0.7},
    {"type": "directional", "position": [1, 1, 2], "shadow": "hard", "strength": 0.5},
    {"type": "point", "position": [-2, 0, 1.5], "color": [255, 80, 200], "intensity": 0.6,
     "movable": True},
]


def surface_shader(rng, name):
    if rng.random() < 0.5:
        return {"name": name, "shader": "basic",
                "properties": {"smoothness": rng.choice([0.2, 0.5, 0.8]),
                               "metallic": rng.choice([0, 0.3])}}
    return {"name": name, "shader": "toon",
            "properties": {"steps": rng.choice([2, 3, 4]), "exponent": rng.choice([1, 2]),
                           "scale": 0.5, "bias": 0.65,
                           "hull_size": rng.choice([0, 0.3]),
                           "outline_bias": rng.choice([0, 0.3])}}


def post_effects(rng):
    chain = []
    if rng.random() < 0.4:
        chain.append({"name": "dof", "shader": "dofPost",
                      "properties": {"layers": rng.choice([[0, 0, 0.7, 0.9], [0, 0, 0.6, 0.9]])}})
    if rng.random() < 0.4:
        chain.append({"name": "ssao", "shader": "ssaoPost",
                      "properties": {"samples": rng.choice([8, 16]),
                                     "intensity": rng.choice([1, 2])}})
    rng.shuffle(chain)
    return chain


def config(rng):
    atom = surface_shader(rng, "atoms")
    shaders = [atom]
    connector = "atoms"
    if rng.random() < 0.3:
        shaders.append(surface_shader(rng, "bonds"))
        connector = "bonds"
    post = post_effects(rng)
    shaders += post
    return {
        "camera": {"orthographic": rng.random() < 0.25,
                   "bgcolor": rng.choice([[255, 255, 255], [0, 0, 0], [30, 30, 40]])},
        "mapping": {"atom": "atoms", "connector": connector,
                    "post_effects": [p["name"] for p in post]},
        "shaders": shaders,
        "lights": rng.sample(LIGHTS, rng.choice([1, 1, 2])),
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--count", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(args.out, exist_ok=True)
    for i in range(args.count):
        with open(os.path.join(args.out, f"style{i:04d}.json"), "w") as f:
            json.dump(config(rng), f, indent=2)


if __name__ == "__main__":
    main()
