"""What the window and the viewer report in a frame, for the panel and the overlays to show beside the
explorer's state: the sizes, what the progressive scheduler is drawing, the frame's times, the effects'
measured costs and anything wrong. A snapshot the app makes each frame; the panel reads, never changes it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .layout import Layout
from .progressive import Status


@dataclass(frozen=True)
class ViewReport:
    window_size: tuple[int, int]
    layout: Layout
    area_size: tuple[int, int]  # the picture's size: what previews, tiles and screenshots follow
    status: Status  # the scheduler's phase, resolution and samples
    busy: bool  # the scheduler has more to draw (refining, or moving)
    budget_s: float  # the fractal's share of the frame, this frame
    frame_ms: float
    render_ms: float
    compilations: int  # programs compiled this session
    costs: Any  # effect_costs.EffectCosts: what each enabled effect costs, once measured
    problems: list[str] = field(default_factory=list)  # the program's compile error and the state's problems
