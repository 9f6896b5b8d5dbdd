"""Rendering the view to a file from the panel, as `fractalview render` does from the command line: at a
quality preset (final: adaptive anti-aliasing, cone tracing), as an 8- or 16-bit PNG or an EXR with
passes, with the scene embedded.

It runs that very command in a process of its own, on the scene as shown written to a temporary file:
the window goes on drawing while a final render takes its minutes, and the file is the command line's to
the pixel. The name is new in the screenshots folder (screenshots.free_path), so nothing is overwritten.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from ..model.scene import Scene
from ..model.scene_io import save_scene
from ..processes import stop

FORMATS = {"png": (".png", 8), "png16": (".png", 16), "exr": (".exr", None), "tiff": (".tif", 8)}  # as the panel offers them
_PERCENT = re.compile(rb"(\d{1,3})%\|")  # tqdm's bar, which the command prints on its stderr


@dataclass(frozen=True)
class Order:
    """What to render: the picture's size, a quality preset, a FORMATS key and, for an EXR, its passes."""

    size: tuple[int, int]
    quality: str = "final"  # "": the scene's own quality, as the view draws it (a screenshot's)
    format: str = "png"
    passes: tuple[str, ...] = ()


def command(scene_file: Path, output: Path, order: Order) -> list[str]:
    suffix, bits = FORMATS[order.format]
    args = [sys.executable, "-m", "fractalview", "render", str(scene_file), "-o", str(output),
            "--size", f"{order.size[0]}x{order.size[1]}"] + (["--quality", order.quality] if order.quality else [])
    if bits == 16:
        args += ["--bit-depth", "16"]
    if suffix == ".exr" and order.passes:
        args += ["--passes", ",".join(order.passes)]
    return args


class FileRender:
    """One render under way: started at once, polled each frame, cancelled when the window closes."""

    def __init__(self, scene: Scene, output: Path, order: Order):
        self.output, self.order = Path(output), order
        self.started = time.monotonic()
        self._folder = tempfile.TemporaryDirectory(prefix="fractalview-render-")
        folder = Path(self._folder.name)
        scene_file = save_scene(scene, folder / "scene.toml")
        self._log = open(folder / "render.log", "w+b")
        self.process = subprocess.Popen(command(scene_file, self.output, order), stdout=self._log,
                                        stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, cwd=folder)
        self.result: tuple[bool, str] | None = None  # (written, what to say), once it has ended

    @property
    def seconds(self) -> float:
        return time.monotonic() - self.started

    def progress(self) -> float:
        """The share done, as the command's progress bar last said it."""
        self._log.flush()
        self._log.seek(max(0, os.fstat(self._log.fileno()).st_size - 4096))
        said = _PERCENT.findall(self._log.read())
        return int(said[-1]) / 100.0 if said else 0.0

    def poll(self) -> tuple[bool, str] | None:
        """None while it runs; then (True, "wrote ...") or (False, the command's own one-line error)."""
        if self.result is None and self.process.poll() is not None:
            self._log.seek(0)
            lines = [line.strip() for line in self._log.read().decode(errors="replace").replace("\r", "\n")
                     .splitlines() if line.strip()]
            if self.process.returncode == 0 and self.output.exists():
                self.result = (True, f"rendered {self.output} in {self.seconds:.0f} s")
            else:
                said = lines[-1] if lines else f"exit status {self.process.returncode}"
                self.result = (False, f"render to {self.output.name} failed: {said}")
            self._close()
        return self.result

    def cancel(self) -> None:
        """Stop it. The command writes its file atomically, and the bands a big one kept to resume
        (OUT.parts/) go too: the panel never resumes, it picks a new name each time."""
        stop(self.process)
        shutil.rmtree(self.output.with_name(self.output.name + ".parts"), ignore_errors=True)
        self.result = self.result or (False, f"render to {self.output.name} cancelled")
        self._close()

    def _close(self) -> None:
        if not self._log.closed:
            self._log.close()
            self._folder.cleanup()
