"""What the view shows just after a small camera move (issue 26): converged, one orbit step of ORBIT_PX
(the bench's orbit phase, one frame of it), then frames in real time with no further change; the picture
the view presents at AT seconds after the step, against the converged picture of the new view, by FLIP
(bench/perceptual.py). Today the move discards the accumulation and the view starts again from a
preview; this is the baseline for keeping or reprojecting the accumulation, rerun on new code with
`fractalview bench explorer --only flip` (or `measure`).

Both pictures are read from the bench's offscreen screen after view.present, i.e. what the window would
show in the fractal area; the reference is the same Viewer converged on the new view (every pass, the
fade-in done). The read-backs are kept out of the time after the step.
"""

from __future__ import annotations

import math
import time

import numpy as np

from ..explorer.camera_controller import CameraController
from ..explorer.progressive import CONVERGED
from ..explorer.viewer import Viewer
from ..model.scene_io import load_scene
from ..rendering.renderer import Renderer
from .explorer import ORBIT_PX, SETTLING, Session, _camera, _follow
from .perceptual import flip_map

AT = (0.25, 0.5, 1.0)  # seconds after the step
CONVERGE_S = 60.0


def _picture(session) -> np.ndarray:
    w, h = session.size
    raw = session.screen.read(viewport=(0, 0, w, h), components=3)
    return np.frombuffer(raw, np.uint8).reshape(h, w, 3)[::-1].astype(np.float32) / 255.0


def _converge(session, scene) -> bool:
    deadline = time.perf_counter() + CONVERGE_S
    while (session.viewer.scheduler.phase != CONVERGED or session.viewer.view.fading) and \
            time.perf_counter() < deadline:
        session.frame(lambda dt: scene, SETTLING)
    return session.viewer.scheduler.phase == CONVERGED


def after_orbit_step(ctx, path, size: tuple[int, int], at=AT) -> dict:
    """{"scene", "flip": {seconds: mean FLIP}, "state": {seconds: (phase, passes)}, "converged_s"}."""
    session = Session(ctx, size, silhouettes=False)
    try:
        session._phase(path.stem, "open", "converge the scene's view, the orbit target picked")
        session.renderer = Renderer(ctx)
        session.viewer = Viewer(ctx, session.renderer, session.budget_s, screen=session.screen)
        home = load_scene(path)
        controller = CameraController(lambda p: math.nan)
        _follow(controller, home)
        start = _camera(home, controller.pick_target(home.camera))
        if not _converge(session, start):
            raise RuntimeError(f"{path.stem}: did not converge in {CONVERGE_S:g} s")
        stepped = _camera(start, controller.orbit(start.camera, ORBIT_PX, 0.0, size[1]))
        session._phase(path.stem, "step", f"one orbit step of {ORBIT_PX:g} px")
        pictures, state = {}, {}
        began = session.last = time.perf_counter()
        for mark in sorted(at):
            while time.perf_counter() - began < mark:
                session.frame(lambda dt: stepped, SETTLING)
            read = time.perf_counter()
            pictures[mark] = _picture(session)
            state[mark] = (session.viewer.scheduler.phase, session.viewer.scheduler.accumulated)
            began += time.perf_counter() - read  # the read-back is no time of the view's
            session.last = time.perf_counter()
        if not _converge(session, stepped):
            raise RuntimeError(f"{path.stem}: the stepped view did not converge in {CONVERGE_S:g} s")
        converged_s = time.perf_counter() - began
        reference = _picture(session)
        return {"scene": path.stem, "flip": {m: float(flip_map(p, reference).mean()) for m, p in pictures.items()},
                "state": state, "converged_s": converged_s, "pictures": pictures, "reference": reference}
    finally:
        session.close()


def measure(ctx, paths, size: tuple[int, int]) -> list[dict]:
    results = []
    for path in paths:
        got = after_orbit_step(ctx, path, size)
        print(f"  orbit step {got['scene']:<28} FLIP " + "  ".join(f"{m:g} s {v:.4f}" for m, v in got["flip"].items())
              + f"  (converged {got['converged_s']:.1f} s after)", flush=True)
        results.append(got)
    return results


def report(results: list[dict], size, commit: str, machine: str) -> str:
    marks = sorted({m for r in results for m in r["flip"]})
    lines = [
        f"## After a small orbit step: FLIP against the converged new view (commit {commit})",
        "",
        f"Headless at {size[0]}x{size[1]}, the explorer's defaults (Viewer, its budget and samples): the scene's "
        f"view converged (the orbit target picked first), one orbit step of the bench's orbit ({ORBIT_PX:g} px), "
        "then frames in real time with nothing changing; the picture the view presents at each time against "
        "the same Viewer converged on the new view: mean LDR-FLIP (0: the same picture). Beside it the "
        "scheduler's phase and the full passes accumulated at that moment. "
        f"Machine: {machine}. Rerun on new code: `fractalview bench explorer --only flip` "
        "(src/fractalview/bench/explorer_orbit_flip.py).",
        "",
        "| scene | " + " | ".join(f"FLIP at {m:g} s (phase, passes)" for m in marks) + " | converged after, s |",
        "|---|" + "---:|" * len(marks) + "---:|",
    ]
    for r in results:
        lines.append(f"| {r['scene']} | " + " | ".join(
            f"{r['flip'][m]:.4f} ({r['state'][m][0]}, {r['state'][m][1]})" for m in marks)
            + f" | {r['converged_s']:.2f} |")
    return "\n".join(lines + [""])

