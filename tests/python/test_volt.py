"""The Python module against the CLI and closed forms: arrays keep their values and place, a
volume or a render from Python is the CLI's, errors are volt.Error and TypeError."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

import volt

VOLT = os.environ["VOLT_BINARY"]


def run(*args):
    subprocess.run([VOLT, *map(str, args)], check=True, capture_output=True)


def test_arrays_round_trip_exactly_with_their_place():
    rng = np.random.default_rng(7)
    a = rng.random((7, 5, 3), dtype=np.float32)
    a[0, 0, 0] = 0.25  # the box's corners active, so that the index box is the array's
    a[-1, -1, -1] = 0.75
    v = volt.Volume.from_numpy(a, voxel_size=0.5, origin=(1.0, -2.0, 3.0))
    assert v.voxel_size == [0.5, 0.5, 0.5]
    assert v.origin == [1.0, -2.0, 3.0]
    assert v.index_box == ([0, 0, 0], [6, 4, 2])
    assert v.kind == "scalar"
    assert np.array_equal(v.to_numpy(), a)
    # [i, j, k] is x first: voxel (6, 0, 0) lies 3 units along x from the origin.
    lo, hi = v.world_box
    assert lo == [1.0, -2.0, 3.0] and hi == [4.0, 0.0, 4.0]


def test_strided_and_integer_arrays_are_copied_as_their_values(tmp_path):
    a = np.arange(1, 1 + 10 * 8 * 6, dtype=np.uint16).reshape(10, 8, 6)
    strided = a[::2, 1::2, ::-1]
    v = volt.Volume.from_numpy(strided)
    assert np.array_equal(v.to_numpy(), strided.astype(np.float32))
    v.write(tmp_path / "a.vdb")
    assert np.array_equal(volt.read(tmp_path / "a.vdb").to_numpy(), strided.astype(np.float32))
    color = np.stack([strided / 480.0, strided / 960.0, np.zeros(strided.shape)], axis=-1)
    c = volt.Volume.from_numpy(strided, color=color)
    assert c.grids == ["density", "color"]
    assert np.allclose(c.to_numpy("color"), color.astype(np.float32))


def test_a_model_from_python_is_the_clis_voxel_for_voxel(tmp_path):
    model = "difference(box([12, 12, 12]), sphere(radius = 5))"
    run("csg", model, "--voxel-size", "0.25", "-o", tmp_path / "cli.vdb")
    mine = volt.csg(model, voxel_size=0.25)
    cli = volt.read(tmp_path / "cli.vdb")
    assert mine.index_box == cli.index_box
    assert np.array_equal(mine.to_numpy(), cli.to_numpy())
    # And its volume is the box's less the ball's, within the sampling's error.
    exact = 1728.0 - 4.0 / 3.0 * np.pi * 125.0
    assert abs(mine.to_numpy().sum() * 0.25**3 / exact - 1.0) < 0.02


SCENE = """
[image]
width = 40
height = 30
[camera]
eye = [0, 0, -30]
look_at = [0, 0, 0]
[[light]]
type = "directional"
direction = [0, 0, 1]
[[object]]
volume = "ball.vdb"
"""


def test_a_render_is_the_clis_image(tmp_path):
    volt.csg("sphere(radius = 6)", voxel_size=0.5).write(tmp_path / "ball.vdb")
    (tmp_path / "scene.toml").write_text(SCENE)
    run("render", tmp_path / "scene.toml", "--width", "48", "-o", tmp_path / "cli.png")
    scene = volt.Scene.from_toml(SCENE, base_dir=tmp_path)
    image = volt.render(scene, width=48)
    rgba = np.asarray(image)
    assert rgba.shape == (30, 48, 4) and rgba.dtype == np.float32
    assert image._repr_png_() == (tmp_path / "cli.png").read_bytes()
    # A key set from Python is the CLI's --set.
    scene.set("camera.fov", 20)
    run("render", tmp_path / "scene.toml", "--width", "48", "--set", "camera.fov=20", "-o", tmp_path / "fov.png")
    assert volt.render(scene)._repr_png_() == (tmp_path / "fov.png").read_bytes()
    assert not np.array_equal(np.asarray(volt.render(scene)), rgba)


def test_errors_are_volt_error_and_type_error(tmp_path):
    assert issubclass(volt.Error, Exception)
    with pytest.raises(volt.Error, match=r"<expr>:17: expected an expression"):
        volt.csg("sphere(radius = )")
    with pytest.raises(volt.Error, match=str(tmp_path / "none.nii")):
        volt.import_scan(tmp_path / "none.nii")
    with pytest.raises(volt.Error, match="not finite"):
        volt.Volume.from_numpy(np.array([[[1.0, np.nan]]]))
    with pytest.raises(TypeError):
        volt.csg(5)
    with pytest.raises(TypeError, match="3-D array"):
        volt.Volume.from_numpy(np.zeros((4, 4)))
    with pytest.raises(TypeError, match="numbers"):
        volt.Volume.from_numpy(np.array([[["a"]]]))
    scene = volt.Scene.from_toml(SCENE, base_dir=tmp_path)
    with pytest.raises(TypeError, match="dict"):
        scene.set("camera.fov", {"a": 1})
    with pytest.raises(volt.Error, match=r"camera.fov"):
        scene.set("camera.fov", 500)


def test_ctrl_c_stops_a_render_within_a_second(tmp_path):
    # A render of many seconds in a child Python, interrupted after it has begun.
    volt.csg("sphere(radius = 6)", voxel_size=0.5).write(tmp_path / "ball.vdb")
    script = f"""
import time, volt
scene = volt.Scene.from_toml('''{SCENE}''', base_dir={str(tmp_path)!r})
print('start', flush=True)
t = time.time()
try:
    volt.render(scene, width=3000, height=3000, samples=64)
    print('finished', flush=True)
except KeyboardInterrupt:
    print('interrupted', time.time() - t, flush=True)
"""
    import signal
    import sys
    import time
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                             env={**os.environ})
    assert child.stdout.readline().strip() == "start"
    time.sleep(1.0)
    sent = time.time()
    child.send_signal(signal.SIGINT)
    out = child.communicate(timeout=30)[0]
    assert out.startswith("interrupted"), out
    assert time.time() - sent < 1.0 + 0.5  # the process ends within a second (and its start-up)


def test_frames_progress_and_two_threads_at_once(tmp_path):
    volt.csg("sphere(radius = 6)", voxel_size=0.5).write(tmp_path / "ball.vdb")
    animated = "[animation]\nframes = 3\n" + SCENE.replace(
        'eye = [0, 0, -30]', 'eye = { keys = [[0, [0, 0, -30]], [2, [30, 0, 0]]] }')
    (tmp_path / "flight.toml").write_text(animated)
    frames = list(volt.render_frames(tmp_path / "flight.toml", width=32))
    assert len(frames) == 3
    run("render", tmp_path / "flight.toml", "--width", "32", "-o", tmp_path / "f-%d.png")
    for f, image in enumerate(frames):
        assert image._repr_png_() == (tmp_path / f"f-{f}.png").read_bytes(), f
    # Progress: fractions that rise to 1; an exception from the callback stops the render.
    seen = []
    volt.render(volt.Scene(tmp_path / "flight.toml"), width=64, progress=seen.append)
    assert seen == sorted(seen) and abs(seen[-1] - 1.0) < 1e-9 and len(seen) > 1

    def stop(fraction):
        raise ValueError("enough")

    with pytest.raises(ValueError, match="enough"):
        volt.render(volt.Scene(tmp_path / "flight.toml"), width=64, progress=stop)
    # Two Python threads render at once (the GIL is released) and get what one alone gets.
    import threading
    alone = np.asarray(volt.render(volt.Scene(tmp_path / "flight.toml"), width=64, frame=1))
    results = [None, None]

    def work(i):
        results[i] = np.asarray(volt.render(volt.Scene(tmp_path / "flight.toml"), width=64, frame=1, threads=1))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, alone) for r in results)


def test_the_figure2_sample_is_the_clis_image(tmp_path):
    import sys
    root = pathlib.Path(__file__).resolve().parents[2]
    subprocess.run([sys.executable, root / "samples/python/figure2.py", tmp_path / "py"], check=True,
                   capture_output=True, env={**os.environ})
    cli = tmp_path / "cli"
    (cli / "figure2").mkdir(parents=True)
    for part in ("nut", "bolt", "polygon"):
        run("csg", root / f"samples/{part}.csg", "-o", cli / f"{part}.vdb")
    (cli / "figure2" / "scene.toml").write_text((root / "samples/figure2/scene.toml").read_text())
    run("render", cli / "figure2" / "scene.toml", "-o", cli / "figure2.png")
    assert (tmp_path / "py" / "figure2.png").read_bytes() == (cli / "figure2.png").read_bytes()


def test_ctrl_c_stops_a_model_being_sampled_within_a_second():
    script = """
import time, volt
print('start', flush=True)
try:
    volt.csg('union(for i in range(0, 200): translate([i * 4, 0, 0], sphere(radius = 3)))', voxel_size=0.02)
    print('finished', flush=True)
except KeyboardInterrupt:
    print('interrupted', flush=True)
volt.csg('sphere(radius = 1)', voxel_size=0.5)  # and the next call works as ever
print('again', flush=True)
"""
    import signal
    import sys
    import time
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env={**os.environ})
    assert child.stdout.readline().strip() == "start"
    time.sleep(1.0)
    sent = time.time()
    child.send_signal(signal.SIGINT)
    out = child.communicate(timeout=60)[0].split()
    assert out == ["interrupted", "again"], out
    assert time.time() - sent < 1.5


def test_a_render_holds_the_values_of_the_clis_exr(tmp_path):
    OpenImageIO = pytest.importorskip("OpenImageIO")
    volt.csg("sphere(radius = 6)", voxel_size=0.5).write(tmp_path / "ball.vdb")
    (tmp_path / "scene.toml").write_text(SCENE)
    run("render", tmp_path / "scene.toml", "-o", tmp_path / "cli.exr")
    exr = OpenImageIO.ImageInput.open(str(tmp_path / "cli.exr"))
    values = exr.read_image("float")
    rgba = np.asarray(volt.render(volt.Scene(tmp_path / "scene.toml")))
    assert values.shape[:2] == rgba.shape[:2]
    channels = values.shape[2]
    # The EXR stores half floats: equal to them rounded so.
    assert np.array_equal(values, rgba[:, :, :channels].astype(np.float16).astype(np.float32))
    assert rgba[:, :, :3].max() > 0.1  # the ball is lit


def test_the_clis_options_are_keywords(tmp_path):
    raw = (np.arange(4 * 3 * 2, dtype=np.uint16) + 1).reshape(2, 3, 4)  # z, y, x in the file
    (tmp_path / "a.raw").write_bytes(raw.tobytes())
    v = volt.import_scan(tmp_path / "a.raw", dims=(4, 3, 2), type="uint16", spacing=(0.5, 0.5, 2.0))
    assert v.voxel_size == [0.5, 0.5, 2.0]
    assert np.array_equal(v.to_numpy(), raw.transpose(2, 1, 0).astype(np.float32))
    run("import", tmp_path / "a.raw", "--dims", "4,3,2", "--type", "uint16", "--spacing", "0.5,0.5,2",
        "-o", tmp_path / "cli.vdb")
    assert np.array_equal(volt.read(tmp_path / "cli.vdb").to_numpy(), v.to_numpy())
    with pytest.raises(ValueError, match="open_parts"):
        volt.voxelize(tmp_path / "a.obj", open_parts="holes")
    with pytest.raises(volt.Error, match="never used"):
        volt.csg("a = sphere(radius = 1)\nsphere(radius = 2)", werror=True)


def test_sampling_reports_progress_and_a_callbacks_exception_stops_it():
    model = "union(for i in range(0, 10): translate([i * 4, 0, 0], sphere(radius = 3)))"
    seen = []
    quiet = volt.csg(model, voxel_size=0.1)
    told = volt.csg(model, voxel_size=0.1, progress=seen.append)
    assert np.array_equal(told.to_numpy(), quiet.to_numpy())
    assert seen == sorted(seen) and seen[-1] == 1.0

    def halt(fraction):
        raise RuntimeError("halt")

    with pytest.raises(RuntimeError, match="halt"):
        volt.csg(model, voxel_size=0.05, progress=halt)
    assert volt.csg("sphere(radius = 1)", voxel_size=0.5).index_box == ([-4, -4, -4], [4, 4, 4])


def test_the_vector_path_is_the_clis_and_volt_cpu_forces_one():
    out = subprocess.run([VOLT, "--version"], check=True, capture_output=True, text=True).stdout
    assert f"vector path {volt.cpu_path()})" in out
    # A fresh interpreter told to take the baseline path takes it.
    forced = subprocess.run(["/usr/bin/python3", "-c", "import volt; print(volt.cpu_path())"], check=True,
                            capture_output=True, text=True, env={**os.environ, "VOLT_CPU": "baseline"})
    assert forced.stdout.strip() == "baseline"


def test_a_mesh_from_python_is_the_clis(tmp_path):
    ball = volt.csg("sphere(radius = 6)", voxel_size=0.5)
    ball.write(tmp_path / "ball.vdb")
    vertices, triangles = ball.write_mesh(tmp_path / "py.ply", adaptivity=0.1)
    run("mesh", tmp_path / "ball.vdb", "-o", tmp_path / "cli.ply", "--adaptivity", "0.1")
    assert (tmp_path / "py.ply").read_bytes() == (tmp_path / "cli.ply").read_bytes()
    assert vertices > 100 and triangles > 2 * vertices - 10
    with pytest.raises(volt.Error, match="a mesh is written as"):
        ball.write_mesh(tmp_path / "ball.stl")
