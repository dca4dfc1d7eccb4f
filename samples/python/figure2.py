#!/usr/bin/python3
"""The paper's Figure 2 from Python: the nut, the bolt and the polygon built by voxel CSG with
volt.csg, then the scene of samples/figure2 rendered into an array and written as the CLI would.

    PYTHONPATH=build/python /usr/bin/python3 samples/python/figure2.py OUT_FOLDER
"""
import pathlib
import sys
import time

import numpy as np
import volt

samples = pathlib.Path(__file__).resolve().parent.parent
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)
start = time.time()
for part in ("nut", "bolt", "polygon"):
    volume = volt.csg(samples / f"{part}.csg")  # the files' own voxel sizes
    volume.write(out / f"{part}.vdb")
# The scene's volumes are ../NAME.vdb beside its folder: read it from text, its paths against a
# folder inside `out`.
scene_dir = out / "figure2"
scene_dir.mkdir(exist_ok=True)
scene = volt.Scene.from_toml((samples / "figure2" / "scene.toml").read_text(), base_dir=scene_dir)
image = volt.render(scene)
(out / "figure2.png").write_bytes(image._repr_png_())
rgba = np.asarray(image)
print(f"image {out / 'figure2.png'}: {rgba.shape[1]}x{rgba.shape[0]}, {time.time() - start:.2f} s")
