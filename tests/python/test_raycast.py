"""The Python module (python/raycast_module.cpp, docs/python.md), run by ctest as PythonModule.

The array a render returns is compared bit for bit with the PFM `raycast render` writes for
the same scene; errors carry file:line:column; the render lets other Python threads run and
stops at Ctrl-C."""
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import raycast

SOURCE = pathlib.Path(os.environ["RAYCAST_SOURCE_DIR"])
CLI = os.environ["RAYCAST_CLI"]
SCENES = SOURCE / "scenes"


def read_pfm(path):
    """A colour PFM as (height, width, 3) float32, top row first."""
    header, size, scale, rest = pathlib.Path(path).read_bytes().split(b"\n", 3)  # raycast's header: three lines
    width, height = map(int, size.split())
    assert header == b"PF" and float(scale) < 0  # little-endian
    pixels = np.frombuffer(rest, dtype="<f4").reshape(height, width, 3)
    return pixels[::-1]


@pytest.mark.parametrize("scene, spp", [("notes-example.scene", 1), ("gallery.scene", 3), ("caffeine.scene", 2)])
def test_the_array_equals_the_command_lines_pfm_bit_for_bit(tmp_path, scene, spp):
    out = tmp_path / "out.pfm"
    subprocess.run([CLI, "render", str(SCENES / scene), "-o", str(out), "-W", "64", "-H", "48", "-s", str(spp),
                    "--quiet"], check=True)
    image = raycast.render(str(SCENES / scene), width=64, height=48, spp=spp)
    assert image.shape == (48, 64, 3)
    assert image.dtype == np.float32
    assert image.flags["C_CONTIGUOUS"]
    assert np.array_equal(image.view(np.uint32), read_pfm(out).view(np.uint32))
    assert image.max() > 0


def test_the_scenes_own_size_and_linear_values():
    image = raycast.render(str(SCENES / "notes-example.scene"), spp=1)
    assert image.shape[2] == 3 and image.shape[0] > 0
    # Linear values, not sRGB codes: floats, some of them fractional and below 1.
    assert ((image > 0) & (image < 1)).any()


def test_render_text_resolves_files_from_base_dir_and_equals_render():
    text = (SCENES / "caffeine.scene").read_text()
    from_text = raycast.render_text(text, width=40, height=30, base_dir=str(SCENES))
    assert np.array_equal(from_text, raycast.render(str(SCENES / "caffeine.scene"), width=40, height=30))


def test_errors_carry_file_line_and_column():
    with pytest.raises(raycast.Error) as error:
        raycast.render_text("Sphere { Center = 0, 0, 0; Radius = -1; }", name="bad.scene")
    assert str(error.value) == "bad.scene:1:37: error: 'Radius' must be positive, found -1"
    assert issubclass(raycast.Error, RuntimeError)
    with pytest.raises(raycast.Error, match="cannot open scene file"):
        raycast.render(str(SCENES / "no-such.scene"))
    with pytest.raises(raycast.Error, match=r"^/nonexistent/molecule.xyz: error: cannot open molecule file"):
        raycast.render_text('Blob { File = "molecule.xyz"; Threshold = 0.1; }', base_dir="/nonexistent")
    with pytest.raises(raycast.Error, match="width must be between 1 and 1000000, found 0"):
        raycast.render(str(SCENES / "notes-example.scene"), width=0)
    with pytest.raises(raycast.Error, match="threads must be between 0 and 1024, found -1"):
        raycast.render(str(SCENES / "notes-example.scene"), threads=-1)



def test_max_memory_bounds_the_scene_and_the_picture():
    spheres = "".join(f"Sphere {{ Center = {i}, 0, 0; Radius = 0.4; }}\n" for i in range(2000))
    with pytest.raises(raycast.Error, match=r"^s.scene:\d+:1: error: the scene of \d+ objects needs about .* of memory, "
                                            r"more than the 64.0 KiB that --max-memory allows$"):
        raycast.render_text(spheres, name="s.scene", width=8, height=8, max_memory=64 << 10)
    with pytest.raises(raycast.Error, match=r"^error: the scene with a 1000 x 1000 picture as floats needs about "
                                            r"11.4 MiB of memory, more than the 8.0 MiB that --max-memory allows$"):
        raycast.render(str(SCENES / "notes-example.scene"), width=1000, height=1000, max_memory=8 << 20)
    assert raycast.render(str(SCENES / "notes-example.scene"), width=64, height=48, max_memory=8 << 20).shape == (48, 64, 3)


SLOW = ('Image { Width = 1600; Height = 1200; Samples = 16; }\n'
        'Camera { Position = 0, 0, -16; LookAt = 0, 0, 0; FieldOfView = 40; }\n'
        'Light { Position = -10, 15, -20; }\n'
        'Blob { File = "molecules/caffeine.xyz"; Threshold = 0.2; Colour = ByElement; }\n')


def test_other_threads_run_while_it_renders():
    ticks = 0
    stop = threading.Event()

    def count():
        nonlocal ticks
        while not stop.is_set():
            ticks += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    start = time.monotonic()
    raycast.render_text(SLOW, width=320, height=240, spp=4, base_dir=str(SCENES))
    seconds = time.monotonic() - start
    stop.set()
    counter.join()
    # A thread that sleeps 1 ms a tick gets hundreds of ticks a second when the lock is free.
    assert ticks > 50 * seconds, (ticks, seconds)


def test_ctrl_c_stops_the_render_with_keyboard_interrupt():
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        raycast.render_text(SLOW, base_dir=str(SCENES))  # tens of seconds if it ran to its end
    assert time.monotonic() - start < 3
    timer.join()


def test_write_image_writes_what_the_command_line_would(tmp_path):
    image = raycast.render(str(SCENES / "notes-example.scene"), width=32, height=24)
    raycast.write_image(image, str(tmp_path / "a.pfm"))
    assert np.array_equal(read_pfm(tmp_path / "a.pfm"), image)
    raycast.write_image(image, str(tmp_path / "a.png"))
    subprocess.run([CLI, "render", str(SCENES / "notes-example.scene"), "-o", str(tmp_path / "b.png"), "-W", "32",
                    "-H", "24", "--quiet"], check=True)
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()
    with pytest.raises(raycast.Error, match="shape"):
        raycast.write_image(np.zeros((4, 4)), str(tmp_path / "c.png"))


def test_the_turntable_example_writes_its_frames(tmp_path):
    example = SOURCE / "examples" / "python" / "turntable.py"
    subprocess.run([sys.executable, str(example), str(SCENES / "caffeine.scene"), str(tmp_path), "--frames", "3",
                    "--width", "32", "--height", "24"], check=True, env=os.environ)
    frames = sorted(p.name for p in tmp_path.iterdir())
    assert frames == ["frame-000.png", "frame-001.png", "frame-002.png"]
    assert (tmp_path / "frame-000.png").read_bytes() != (tmp_path / "frame-001.png").read_bytes()
