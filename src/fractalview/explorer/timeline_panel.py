"""The "Timeline" section, for a scene with an [animation] table: play/pause, loop, a time slider to
scrub, the time and duration, the previous and next key, and set / delete the key at the current time.
What the user asks for goes back as intents ("timeline", VERB, ...) with VERB one of play (on), seek
(seconds), loop (on), set_key, delete_key, previous_key, next_key (actions.py applies them)."""

from __future__ import annotations

from imgui_bundle import imgui

DIM = imgui.ImVec4(0.7, 0.7, 0.7, 1.0)


def draw(panel, app, intents: list[tuple]) -> None:
    animation = app.scene.animation
    if animation is None:
        return
    if not panel._header("Timeline", "timeline", int(imgui.TreeNodeFlags_.default_open)):
        return
    timeline, scene, widgets = app.timeline, app.scene, panel.widgets
    if widgets.button("Pause##timeline" if timeline.playing else "Play##timeline", "timeline.play",
                      "Play the scene in real time (previews drop quality, never time)"):
        intents.append(("timeline", "play", not timeline.playing))
    imgui.same_line()
    changed, loop = widgets.checkbox("loop##timeline", timeline.loop, "timeline.loop",
                                     "At the end, start again (else stop there)")
    if changed:
        intents.append(("timeline", "loop", loop))
    imgui.same_line()
    imgui.text(f"{timeline.time:6.2f} / {animation.duration:g} s")
    widgets.record("timeline.time")
    frame = imgui.calc_item_width()
    changed, t = imgui.slider_float("time##timeline", timeline.time, 0.0, animation.duration, "%.2f s",
                                    int(imgui.SliderFlags_.always_clamp))
    widgets.record("timeline.scrub", frame)
    if changed:
        intents.append(("timeline", "seek", t))
    for label, verb, enabled, tip in (
            ("<##timeline.previous", "previous_key", timeline.previous_key(scene) is not None, "The previous key"),
            (">##timeline.next", "next_key", timeline.next_key(scene) is not None, "The next key"),
            ("set key", "set_key", True, "A key here of every value the tracks key, as shown now"),
            ("delete key", "delete_key", timeline.key_here(scene), "The key at this time")):
        if verb != "previous_key":
            imgui.same_line()
        imgui.begin_disabled(not enabled)
        if widgets.button(label, f"timeline.{verb}", tip):
            intents.append(("timeline", verb))
        imgui.end_disabled()
    times = timeline.key_times(scene)
    imgui.text_colored(DIM, f"keys at {', '.join(f'{k:g}' for k in times)} s" if times else "no keys")
