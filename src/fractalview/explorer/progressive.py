"""What to draw each frame so the window stays responsive on a slow GL (no GL here, only decisions).

While the scene keeps changing (flying, dragging a slider) every frame draws one preview of the whole
view at a reduced resolution, chosen from the measured cost per pixel of previews (the app may draw them
at a draft quality) so that it fits the frame budget.
Once the scene has been still for `settle_s`, the full-resolution image is drawn in tiles, as many per
frame as fit the budget (always at least one), centre first; then further passes with sub-pixel jitter
are accumulated for anti-aliasing until `samples` passes are in: converged. On a fast GPU the preview is
full size, a tile is the whole image and several passes fit one frame, so the view converges at once.

A pass after the first draws the tiles of the pass before, whose times it knows: a tile is expected to
cost what it cost then (jitter barely changes a ray's work), and one that took more than a third of the
budget is cut in four. The running estimate alone would not do: it decays over the cheap outer tiles and
then meets the dear centre again, frame after frame over budget (the hybrid close up: 130-230 ms tiles
against a 66 ms budget).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..rendering.lens import sample as lens_sample  # and its lens sequence (depth of field)
from ..rendering.renderer import _jitter as jitter  # the renderer's own sub-pixel sequence: screenshots match renders

MOVING, REFINING, ANTIALIASING, CONVERGED = "moving", "refining", "anti-aliasing", "converged"

Region = tuple[int, int, int, int]  # x, y counted from the top, width, height


@dataclass(frozen=True)
class Job:
    """One draw: `region` of an image of `image` size, pass number `sample` with sub-pixel `jitter`
    and the point of the lens `lens` (lens.sample: the centre unless the camera has an aperture).

    A preview job draws a whole reduced-size image; a tile job draws part of the full-size image and is
    added to the accumulation. `restart` says the accumulation must be cleared before this job."""

    kind: str  # "preview" | "tile"
    image: tuple[int, int]
    region: Region
    sample: int = 0
    jitter: tuple[float, float] = (0.0, 0.0)
    restart: bool = False
    lens: tuple[float, float] = (0.0, 0.0)

    @property
    def pixels(self) -> int:
        return self.region[2] * self.region[3]


@dataclass(frozen=True)
class Status:
    phase: str
    progress: float  # 0..1 within the phase (refining: share of the first pass; anti-aliasing: of all passes)
    sample: int  # passes complete
    samples: int  # passes wanted
    resolution: tuple[int, int]  # size of the image the latest draw belonged to

    def describe(self) -> str:
        if self.phase == REFINING:
            return f"refining {int(self.progress * 100)}%"
        if self.phase == ANTIALIASING:
            return f"anti-aliasing {self.sample + 1}/{self.samples} ({int(self.progress * 100)}%)"
        if self.phase == CONVERGED:
            return f"converged ({self.samples} sample{'s' if self.samples != 1 else ''})"
        return MOVING


class CostModel:
    """Seconds per pixel: `per_pixel`, a running average of what draws took (it sizes previews, which
    cover the whole view), and `high`, a slowly decaying maximum (it sizes tiles: one tile close to
    the surface can cost many times the average). The first draw of a new program pays the shader JIT,
    so the caller can ask for the next measurement to be ignored."""

    def __init__(self, initial: float = 1e-6, weight: float = 0.35, decay: float = 0.9):
        self.per_pixel, self.weight, self.decay = initial, weight, decay
        self.high = initial
        self._measured = False
        self._skip = 0

    def skip_next(self) -> None:
        self._skip = 1

    def seed(self, other: "CostModel") -> None:
        """Start from another model's estimate until this one has measured something."""
        if not self._measured:
            self.per_pixel, self.high = other.per_pixel, other.high

    def record(self, pixels: int, seconds: float) -> None:
        if self._skip:
            self._skip -= 1
            return
        if pixels <= 0 or seconds <= 0.0:
            return
        value = seconds / pixels
        if self._measured:
            self.per_pixel = (1 - self.weight) * self.per_pixel + self.weight * value
            self.high = max(value, self.decay * self.high + (1 - self.decay) * self.per_pixel)
        else:
            self.per_pixel = self.high = value
        self._measured = True

    def seconds(self, pixels: int) -> float:
        return self.per_pixel * pixels


class Scheduler:
    def __init__(self, budget_s: float = 0.05, settle_s: float = 0.12, min_scale: float = 1 / 16,
                 min_tile: int = 16):
        self.budget_s, self.settle_s = budget_s, settle_s
        self.min_scale, self.min_tile = min_scale, min_tile
        self.cost = CostModel()  # full-quality tiles (and screenshots, effect timing)
        self.preview_cost = CostModel()  # previews, which may be drawn at a draft quality
        self.size = (0, 0)
        self.samples = 1
        self.phase = MOVING
        self._last_change = -math.inf
        self._preview_due = True
        self._sample = 0
        self._tiles: list[Region] = []
        self._tiles_total = 0
        self._pass: list[Region] = []  # the tiles of the pass being drawn, in order
        self._took: dict[Region, float] = {}  # seconds each tile of the last passes took
        self._restart_pending = False
        self.resolution = (0, 0)
        self.accumulated = 0  # complete full-resolution passes in the accumulation

    # --- per frame -------------------------------------------------------------------------------

    def begin_frame(self, now: float, size: tuple[int, int], changed: bool, samples: int) -> None:
        """Tell the scheduler what happened since the last frame: `changed` is true when the scene
        (or anything else that alters the picture) differs from what was drawn."""
        samples = max(1, int(samples))
        if changed or size != self.size:
            self.size = size
            self._last_change = now
            self.phase = MOVING
            self._preview_due = True
            self._tiles = []
            self.accumulated = 0
        elif self.phase == MOVING and now - self._last_change >= self.settle_s:
            self._start_pass(0, restart=True)
        elif self.phase == CONVERGED and samples > self.samples:
            self._start_pass(self.samples, restart=False)
        elif self.phase == ANTIALIASING and samples <= self._sample:
            self.phase, self._tiles = CONVERGED, []
        self.samples = samples

    def next_job(self, spent_s: float) -> Job | None:
        """The next draw of this frame, or None when the frame's budget is used or nothing is left.
        `spent_s` is what this frame's draws have taken so far."""
        if self.phase == MOVING:
            if not self._preview_due:
                return None
            self._preview_due = False
            w, h = self.preview_size()
            return Job("preview", (w, h), (0, 0, w, h))
        if self.phase == CONVERGED:
            return None
        if not self._tiles:
            self.accumulated = self._sample + 1
            if self._sample + 1 >= self.samples:
                self.phase = CONVERGED
                return None
            self._start_pass(self._sample + 1, restart=False)
        region = self._tiles[0]
        if spent_s > 0.0 and spent_s + self.expected(region) > self.budget_s:
            return None
        self._tiles.pop(0)
        restart, self._restart_pending = self._restart_pending, False
        return Job("tile", self.size, region, self._sample, jitter(self._sample), restart, lens_sample(self._sample))

    def expected(self, region: Region) -> float:
        """Seconds a tile is expected to take: what it took in the last pass, else the running estimate."""
        took = self._took.get(region)
        return took if took is not None else self.cost.high * region[2] * region[3]

    def finished(self, job: Job, seconds: float) -> None:
        (self.preview_cost if job.kind == "preview" else self.cost).record(job.pixels, seconds)
        if job.kind == "tile":
            self._took[job.region] = seconds
            if seconds > self.budget_s:
                self._cut_rest()
        self.resolution = job.image
        if job.kind == "tile" and job.restart:
            self.accumulated = 0
        if job.kind == "tile" and not self._tiles:
            self.accumulated = self._sample + 1
            if self._sample + 1 >= self.samples:
                self.phase = CONVERGED

    # --- what the panel shows ----------------------------------------------------------------------

    @property
    def status(self) -> Status:
        if self.phase == REFINING:
            progress = 1.0 - len(self._tiles) / max(1, self._tiles_total)
        elif self.phase == ANTIALIASING:
            progress = (self._sample + 1.0 - len(self._tiles) / max(1, self._tiles_total)) / self.samples
        else:
            progress = 1.0 if self.phase == CONVERGED else 0.0
        done = self.samples if self.phase == CONVERGED else self._sample
        return Status(self.phase, progress, done, self.samples, self.resolution)

    @property
    def busy(self) -> bool:
        """True while there is drawing left to do (the main loop should not sleep)."""
        return self.phase != CONVERGED

    # --- planning ------------------------------------------------------------------------------------

    def preview_size(self) -> tuple[int, int]:
        w, h = self.size
        scale = math.sqrt(self.budget_s / max(self.preview_cost.seconds(w * h), 1e-12))
        scale = min(1.0, max(self.min_scale, scale))
        if scale < 1.0:  # steps of 1/32, so the size does not flicker with noise in the timing
            scale = max(self.min_scale, math.floor(scale * 32) / 32)
        return max(1, round(w * scale)), max(1, round(h * scale))

    def tile_side(self) -> int:
        """Side of a square tile that takes at most about a third of the budget, even where the view
        is at its most expensive."""
        w, h = self.size
        pixels = self.budget_s / 3.0 / max(self.cost.high, 1e-12)
        side = int(math.sqrt(pixels)) // 16 * 16
        return max(self.min_tile, min(side, max(w, h)))

    def skip_next(self) -> None:
        """A new program: its first draws pay the shader JIT, whichever kind they are."""
        self.cost.skip_next()
        self.preview_cost.skip_next()

    def _start_pass(self, sample: int, restart: bool) -> None:
        self.cost.seed(self.preview_cost)
        self._sample = sample
        self.phase = REFINING if sample == 0 else ANTIALIASING
        if sample == 0 or not self._pass:
            self._took = {}
            self._pass = plan_tiles(self.size, self.tile_side())
        else:
            self._pass = self._split(self._pass)
        self._tiles = list(self._pass)
        self._tiles_total = len(self._tiles)
        self._restart_pending = self._restart_pending or restart


    def _cut_rest(self) -> None:
        """A tile took more than the budget: the pass's tiles were sized before its pixels' cost was known
        (from the previews', which a draft quality makes cheaper: 20 times for a hybrid with soft shadows
        near its surface), so the ones still to draw are cut to the side the cost just measured asks for."""
        side = self.tile_side()
        if not any(max(w, h) > side for _, _, w, h in self._tiles):
            return
        done = self._tiles_total - len(self._tiles)
        cut = [part for tile in self._tiles for part in _cut(tile, side)]
        left = set(self._tiles)
        drawn = [tile for tile in self._pass if tile not in left]
        self._tiles, self._pass = cut, drawn + cut
        self._tiles_total = done + len(cut)

    def _split(self, tiles: list[Region]) -> list[Region]:
        """The last pass's tiles again, each that took over a third of the budget cut in four (each
        expected to take what the whole took, until it is drawn: a bound, not a guess), centre first."""
        out: list[Region] = []
        for tile in tiles:
            x, y, w, h = tile
            took = self._took.get(tile)
            if took is None or took <= self.budget_s / 3.0 or max(w, h) < 2 * self.min_tile:
                out.append(tile)
                continue
            hw, hh = (w + 1) // 2, (h + 1) // 2
            for part in ((x, y, hw, hh), (x + hw, y, w - hw, hh), (x, y + hh, hw, h - hh), (x + hw, y + hh, w - hw, h - hh)):
                if part[2] > 0 and part[3] > 0:
                    self._took[part] = took  # at most the whole's: the dear part may be all in one
                    out.append(part)
        return _centre_first(self.size, out)


def plan_tiles(size: tuple[int, int], side: int) -> list[Region]:
    """Tiles of at most side x side covering the image, ordered from the centre outwards."""
    w, h = size
    tiles = [(x, y, min(side, w - x), min(side, h - y)) for y in range(0, h, side) for x in range(0, w, side)]
    return _centre_first(size, tiles)


def _cut(tile: Region, side: int) -> list[Region]:
    """A tile as tiles of at most side x side, in its place."""
    x0, y0, w, h = tile
    return [(x, y, min(side, x0 + w - x), min(side, y0 + h - y))
            for y in range(y0, y0 + h, side) for x in range(x0, x0 + w, side)]


def _centre_first(size: tuple[int, int], tiles: list[Region]) -> list[Region]:
    cx, cy = size[0] / 2.0, size[1] / 2.0
    return sorted(tiles, key=lambda t: (t[0] + t[2] / 2.0 - cx) ** 2 + (t[1] + t[3] / 2.0 - cy) ** 2)
