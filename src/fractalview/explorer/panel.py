"""The imgui panel, generated from the catalog's declarations: nothing here names a fractal or an
effect. It reads the explorer's state (state.py) and what the viewer reports this frame
(view_report.py), and returns what the user asked for as intents (intents.py), which reducer.py
applies. Text being typed is an intent too (EditField), so that nothing here changes the state.
"""

from __future__ import annotations

from imgui_bundle import imgui

from ..compose import hybrid_build
from ..library import catalog
from ..library.declarations import Param
from ..model.scene import HYBRID
from ..model.sections import CAMERA, SHADER_SECTIONS, section_params
from . import dock, key_bindings, lens_panel, lights_panel, objects_panel, palette_panel, render_panel, timeline_panel
from . import intents as do
from .camera_controller import FLY, ORBIT
from .scene_browser import SceneBrowser
from .style import DIM, GREEN, RED
from .widgets import Widgets, beside, box_width, button_width, fit_label, track_coloured

SCALES = (1, 2, 3, 4)
OPEN = int(imgui.TreeNodeFlags_.default_open)


class Panel:
    def __init__(self, ctx=None):
        self.widgets = Widgets()
        self.width: float | None = None  # wanted by the splitter (None: the default for the window)
        self.browser = SceneBrowser(ctx)  # the Scenes section and the file dialogs (thumbnails in ctx)
        self._state = lambda path: None  # how a value is marked: timeline.Timeline.state

    @property
    def rects(self) -> dict[str, list[float]]:
        return self.widgets.rects

    def draw(self, state, report) -> list:
        intents: list = []
        self.widgets.rects = {}
        self.browser.thumbnails.new_frame()  # every frame, shown or not: what waits is this frame's to say
        if not state.panel_visible:
            return intents
        dock.place_panel(report.layout.panel)  # docked on the left; the fractal is drawn beside it
        self._state = lambda path: state.timeline.state(state.scene, path)
        expanded, _ = imgui.begin("fractalview", None, dock.PANEL_FLAGS)
        self.widgets.record_window("panel")
        if expanded:
            imgui.push_text_wrap_pos(0.0)  # no text runs past the panel's edge: it wraps
            imgui.push_item_width(-imgui.get_window_width() * 0.38)
            shown = state.shown
            self._status(state, intents)
            self.browser.draw(self, state, intents)
            timeline_panel.draw(self, state, intents)
            if shown.objects:
                objects_panel.draw(self, state, intents)
            else:
                self._fractal(state, intents)
                self._hybrid(state, intents)
            self._effects(state, report, intents)
            if not shown.objects:
                objects_panel.draw(self, state, intents)
            self._camera(state, intents)
            for name in SHADER_SECTIONS:
                if name != "quality":
                    self._section(state, name, intents)
                if name == "lighting":  # the lights besides the sun, right after it
                    lights_panel.draw(self, state, intents)
            self._quality(state, report, intents)
            self._files(state, report, intents)
            if self._header("Keys and mouse", "keys"):
                imgui.text_unformatted(key_bindings.plain_text())  # the table the keys are bound by
            imgui.pop_item_width()
            imgui.pop_text_wrap_pos()
        imgui.end()
        self.width = dock.splitter(report.layout, self.width, self.widgets)
        return intents

    # --- sections --------------------------------------------------------------------------------------

    def _status(self, state, intents) -> None:
        # the phase, the message and any problem are in the status bar (status_bar.py), not here
        if self.widgets.button("Undo", "button.undo", "Ctrl+Z"):
            intents.append(do.Undo())
        beside(button_width("Redo"))
        if self.widgets.button("Redo", "button.redo", "Ctrl+Y or Ctrl+Shift+Z"):
            intents.append(do.Redo())
        beside(button_width("Screenshot"))
        if self.widgets.button("Screenshot", "button.screenshot", "P or F12: the fractal, without the panel"):
            intents.append(do.Screenshot(state.fields.scale))

    def _fractal(self, state, intents) -> None:
        if not self._header("Fractal", "fractal", OPEN):
            return
        fractals = catalog.fractals()
        scene, fields = state.shown, state.fields
        opened = imgui.begin_combo("fractal", scene.fractal)
        self.widgets.record("fractal")
        if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip(fractals[scene.fractal].help)
        if opened:
            picked = self.widgets.catalogue_items(fractals, scene.fractal, record="fractal.")
            if picked is not None:
                intents.append(do.SwitchFractal(picked, fields.keep_camera))
            imgui.end_combo()
        changed, keep = self.widgets.checkbox(
            "keep camera", fields.keep_camera, "fractal.keep_camera",
            "Switching fractal keeps this camera; else it takes the fractal's own view (scenes/NAME.toml)")
        if changed:
            intents.append(do.EditField("keep_camera", keep))
        chained = _chained_keys(scene)  # in a hybrid, the chained orbit's: shown in its section, not here
        self._params(tuple(p for p in fractals[scene.fractal].params if p.key not in chained), scene.params,
                     ("params",), intents)

    def _hybrid(self, state, intents) -> None:
        """A scene with a [hybrid] table: the section's knobs, then each slot's range and, after slot 0
        (whose parameters are the fractal's, above), its formula's parameters. A formula key the
        [hybrid] section declares too (core/hybrid.glsl: iterations, bailout) is the chained orbit's: a
        slot steps its formula once a turn, so the formula's own count and escape radius do nothing
        there and a slot does not show them (three "iterations" sliders were one too many)."""
        shown = state.shown
        hybrid = shown.hybrid
        if not hybrid or HYBRID not in catalog.sections():
            return
        unit = catalog.sections()[HYBRID]
        if not self._header(f"Hybrid: {' + '.join(hybrid_build.structure(shown))}", "hybrid", OPEN):
            return
        if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip(unit.help)
        chained = _chained_keys(shown)
        fractals = catalog.fractals()
        imgui.separator_text("the chained orbit")
        links = hybrid_build.chain(shown)
        given_way = {k: [p.key for p in fractals[formula].params if p.key in chained]
                     for k, (formula, _, _) in enumerate(links) if formula in fractals}
        keys = list(dict.fromkeys(key for slot_keys in given_way.values() for key in slot_keys))
        if keys:  # no slot shows them, the Fractal section (slot 0's) neither
            imgui.text_colored(DIM, f"These take the place of each formula's own {' and '.join(keys)}.")
        self._params(unit.params, hybrid, (HYBRID,), intents)
        for k, (formula, params, slot) in enumerate(links):
            where = f"{HYBRID}.slots[{k}]"
            imgui.separator_text(f"slot {k}: {formula}" + (" (the fractal's parameters)" if k == 0 else ""))
            self._params(hybrid_build.slot_unit().params, slot, (where,), intents)
            declared = fractals.get(formula)
            if k > 0 and declared is not None:
                own = tuple(param for param in declared.params if param.key not in chained)
                self._params(own, params, (f"{where}.params",), intents)

    def _effects(self, state, report, intents) -> None:
        if not self._header("Effects", "effects", OPEN):
            return
        scene, effects, costs = state.shown, catalog.effects(), report.costs
        known = costs.known(scene, report.area_size)  # costs of another scene or view are not this one's
        for name, unit in effects.items():
            on = name in scene.effects
            blockers = [other for other in unit.attrs.get("excludes", "").split(",") if other in scene.effects]
            imgui.begin_disabled(bool(blockers) and not on)
            tip = unit.help + (f"\n(not with {', '.join(blockers)})" if blockers else "")
            changed, value = self.widgets.checkbox(f"{name}##effect.{name}", on, f"effect.{name}", tip)
            imgui.end_disabled()
            if changed:
                intents.append(do.SetEffect(name, value))
            if on:
                if known:
                    imgui.same_line()
                    imgui.text_colored(DIM, costs.shown(name))
                    if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
                        imgui.set_tooltip(costs.detail(name))
                imgui.indent()
                self._params(unit.params, scene.effects[name], ("effects", name), intents)
                imgui.unindent()
        if costs.measuring and not report.busy and not report.problems:
            imgui.text_colored(DIM, "measuring effect costs...")
        elif known and costs.costs_ms:
            imgui.text_colored(DIM, costs.legend())

    def _camera(self, state, intents) -> None:
        if not self._header("Camera and views", "camera"):
            return
        controller, shown = state.controller, state.shown
        if imgui.radio_button("fly", controller.mode == FLY):
            intents.append(do.SetCameraMode(FLY))
        beside(box_width("orbit (O)"))
        if imgui.radio_button("orbit (O)", controller.mode == ORBIT):
            intents.append(do.SetCameraMode(ORBIT))
        changed, speed = imgui.slider_float(fit_label("speed"), controller.speed, 0.001, 1000.0, "%.3g",
                                            int(imgui.SliderFlags_.logarithmic))
        self.widgets.record("camera.speed")
        if changed:
            intents.append(do.SetFlySpeed(speed))
        changed, stop = self.widgets.checkbox("stop at the surface", controller.stop_at_surface,
                                              "camera.stop_at_surface",
                                              "Never pass through the surface (moves are limited by the DE)")
        if changed:
            intents.append(do.StopAtSurface(stop))
        distance = state.camera_distance
        imgui.text_colored(DIM, f"distance to surface {distance:.4g}" if distance == distance else
                           "distance to surface: no reference DE")
        self._params(tuple(p for p in CAMERA.params if p.key not in lens_panel.KEYS), shown.camera, ("camera",),
                     intents)
        lens_panel.draw(self, state, intents)
        imgui.separator_text("Views")
        if self.widgets.button("Reset view (R)", "button.reset_view",
                               "Back to the view of the scene open (after switching fractal: that fractal's own)"):
            intents.append(do.ResetView())
        name = self.widgets.text_field(fit_label("name##bookmark"), state.fields.bookmark_name, "field.bookmark")
        if name != state.fields.bookmark_name:
            intents.append(do.EditField("bookmark_name", name))
        beside(button_width("Save view (B)"))
        if self.widgets.button("Save view (B)", "button.bookmark"):
            intents.append(do.SaveBookmark(name))
        for i, mark in enumerate(state.bookmarks.for_fractal(shown.label)):
            if imgui.button(f"{i + 1}##go{i}"):
                intents.append(do.GoToBookmark(mark))
            imgui.same_line()
            imgui.text(mark.name)
            beside(imgui.calc_text_size("forget").x + 2 * imgui.get_style().frame_padding.x)
            if imgui.small_button(f"forget##forget{i}"):
                intents.append(do.ForgetBookmark(mark))
        if state.bookmarks.problem:
            imgui.text_colored(RED, state.bookmarks.problem)

    def _section(self, state, name: str, intents) -> None:
        unit = catalog.sections()[name]
        if self._header(name.capitalize(), name):
            if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
                imgui.set_tooltip(unit.help)
            self._params(section_params(name), getattr(state.shown, name), (name,), intents)

    def _quality(self, state, report, intents) -> None:
        if not self._header("Quality", "quality"):
            return
        status, (w, h) = report.status, report.area_size
        imgui.text(f"frame {report.frame_ms:.1f} ms (fractal {report.render_ms:.1f} ms, "
                   f"budget {report.budget_s * 1000:.0f} ms)")
        imgui.text(f"drawing {status.resolution[0]}x{status.resolution[1]} of the area's {w}x{h}")
        imgui.text_colored(DIM, f"programs compiled: {report.compilations}")
        changed, budget = imgui.slider_float(fit_label("frame budget ms"), state.tuning.frame_budget_s * 1000.0, 5.0, 500.0,
                                             "%.0f", int(imgui.SliderFlags_.logarithmic))
        self.widgets.record("explorer.budget")
        if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip("Frame time to hold while moving: the preview resolution is chosen so that\n"
                              "the fractal's draws fit what the panel and the window leave of it")
        if changed:
            intents.append(do.SetFrameBudget(budget))
        changed, samples = imgui.slider_int(fit_label("samples when still"), state.tuning.still_samples, 1, 64)
        self.widgets.record("explorer.still_samples")
        if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip("Jittered passes accumulated once the view is still (at least the scene's aa)")
        if changed:
            intents.append(do.SetStillSamples(samples))
        self._params(section_params("quality"), state.shown.quality, ("quality",), intents)

    def _files(self, state, report, intents) -> None:
        if not self._header("Files and screenshots", "files"):
            return
        fields, jobs = state.fields, state.jobs
        open_path, entered = self.widgets.path_field("##open", fields.open_path, "field.open")
        if open_path != fields.open_path:
            intents.append(do.EditField("open_path", open_path))
        beside(button_width("Open"))
        if self.widgets.button("Open", "button.open", "A .toml scene or a fractalview PNG (or drop one on the window)") \
                or entered:
            intents.append(do.Open(open_path))
        save_path = self.widgets.text_field("##save", fields.save_path, "field.save")
        if save_path != fields.save_path:
            intents.append(do.EditField("save_path", save_path))
        beside(button_width("Save scene"))
        if self.widgets.button("Save scene", "button.save", "Ctrl+S"):
            intents.append(do.Save(save_path, fields.overwrite))
        changed, overwrite = imgui.checkbox("replace an existing file", fields.overwrite)
        if changed:
            intents.append(do.EditField("overwrite", overwrite))
        self.browser.dialog_buttons(self, state, intents)
        imgui.separator_text("Screenshot")
        imgui.text("size")
        for scale in SCALES:
            imgui.same_line()
            if imgui.radio_button(f"{scale}x##shot", fields.scale == scale) and scale != fields.scale:
                intents.append(do.EditField("scale", scale))
            self.widgets.record(f"shot.{scale}x")
        w, h = report.area_size
        samples = state.samples
        imgui.text_colored(DIM, f"{w * fields.scale}x{h * fields.scale}, {samples} sample{'s' if samples != 1 else ''}, "
                                f"into {state.settings.screenshots}/")
        if self.widgets.button("Save screenshot (P)", "button.screenshot2"):
            intents.append(do.Screenshot(fields.scale))
        if jobs.screenshot is not None:  # the view's own picture, once it has all its samples
            imgui.progress_bar(report.status.progress, imgui.ImVec2(-1, 0), "screenshot: the view sharpening")
        if jobs.last_screenshot:
            imgui.push_text_wrap_pos(0.0)
            imgui.text_colored(GREEN, f"wrote {jobs.last_screenshot}")
            imgui.pop_text_wrap_pos()
        render_panel.draw(self.widgets, state, (w * fields.scale, h * fields.scale), intents)

    def _header(self, label: str, widget_id: str, flags: int = 0) -> bool:
        is_open = imgui.collapsing_header(f"{label}##{widget_id}", flags)
        self.widgets.record(f"header.{widget_id}")
        arrow = imgui.get_frame_height() + imgui.get_style().frame_padding.x  # the arrow before the label
        if imgui.is_item_hovered() and imgui.calc_text_size(label).x > imgui.get_item_rect_size().x - arrow:
            imgui.set_tooltip(label)  # cut at a narrow panel's edge: said in full
        return is_open

    # --- parameters ------------------------------------------------------------------------------------

    def _params(self, params: tuple[Param, ...], values, where: tuple[str, ...], intents) -> None:
        """Widgets for a unit's parameters, grouped by their declared group; `where` is the table they
        edit: ("params",), ("camera",), a section (("lighting",)) or an effect (("effects", name))."""
        groups: dict[str, list[Param]] = {}
        for param in params:
            groups.setdefault(param.group, []).append(param)
        for group, members in groups.items():
            if group:
                imgui.separator_text(group)
            for param in members:
                if param.type == "palette":  # a gradient has an editor of its own
                    palette_panel.draw(self, param, values, where, intents)
                    continue
                path = ".".join(where + (param.key,))
                with track_coloured(self._state(path)):
                    changed, value = self.widgets.param(param, values[param.key], path)
                if changed:
                    intents.append(do.SetValue(where, param.key, value))


def _chained_keys(scene) -> set[str]:
    """The keys the [hybrid] section declares (core/hybrid.glsl: iterations, bailout), which in a hybrid
    take the place of each formula's own; none for a scene without a [hybrid] table."""
    if not scene.hybrid or HYBRID not in catalog.sections():
        return set()
    return {param.key for param in catalog.sections()[HYBRID].params}
