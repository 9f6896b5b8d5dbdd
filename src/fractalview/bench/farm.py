"""`fractalview bench farm`: what the render farm (farm/, Dask distributed) gives and costs here, and how far
it would scale on N machines. Writes docs/farm.md, docs/farm.csv and docs/farm_scaling.png.

Measured here, on local clusters (farm.cluster.client(workers=N)):
  - frames per minute of `animate` into a PNG folder in-process (no farm: the baseline), on 1 worker and
    on 2, rounds alternating after a warm-up round of each (the warm-up compiles the program in each
    worker), perf_counter around animate.run; the clusters' start-up apart;
  - the farm's overheads: a no-op task's round trip, and its cost with many in flight (the latency a
    window of tasks hides, and what it does not); a frame's bytes from a worker to the client at three
    sizes (the local transport's MB/s); the 1-worker farm's time per frame less the in-process one;
  - in this process alone, at 3840x2160: the render, the PNG writing and the H.264 encoding of a frame,
    the figures farm_model.py builds the scaling model from."""

from __future__ import annotations

import contextlib
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from ..library.paths import scenes_dir
from ..model.scene_io import load_scene
from ..outputs import animate
from . import farm_model
from .csv_table import write_csv
from .timing import machine_description

SCENE = "anim_menger_orbit"
FRAMES = 24
ROUNDS = 9
WORKERS = (1, 2)
NOOP_CALLS = 200
TRANSFER_SIZES = ((320, 180, 50), (1920, 1080, 30), (3840, 2160, 20))  # width, height, calls
FOUR_K = (3840, 2160)
FRAMES_4K = 8  # consecutive frames: R is their median render, and H.264 encodes them
PNG_4K = 3
H264_RUNS = 3  # encodes of the 4K frames: x264 spreads over the cores, so a busy moment shows


# --- the tasks the overhead measurements submit (module-level: a worker imports them by name) ---------

def noop(i: int) -> bytes:
    return b"ok"


def zeros(width: int, height: int, i: int) -> np.ndarray:
    """A frame's worth of 8-bit RGB, the shape render_pixels returns. Dask here is configured without
    compression, so zeros move as many bytes as a picture."""
    return np.zeros((height, width, 3), np.uint8)


# --- frames per minute -----------------------------------------------------------------------------

def _load() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())  # /proc/loadavg's 1, 5 and 15 minutes


def _scene():
    path = scenes_dir() / f"{SCENE}.toml"
    return load_scene(path), path


def count_renders() -> int:
    """Run in a worker (client.run): the renders its farm tasks have made, counted from the first call."""
    from ..farm import tasks

    if not hasattr(tasks, "bench_renders"):
        render = tasks._render

        def counted(*args):
            tasks.bench_renders += 1
            return render(*args)
        tasks.bench_renders = 0
        tasks._render = counted
    return tasks.bench_renders


def _settled(client) -> int:
    """The workers' renders so far, once the client holds no future of an earlier run. A task's key is
    its frame number and id() of a list (farm/stream.py), an id a later run can get again: submitted
    while the earlier run's future of that key is still held, a frame comes back as that future's
    result, not rendered (in a quick test, 8 of 60 back-to-back runs). Waiting for the client to let
    go of them rules that out; the count shows it."""
    deadline = time.monotonic() + 10
    while client.futures:
        if time.monotonic() > deadline:
            raise RuntimeError(f"the client still holds {len(client.futures)} futures of an earlier run")
        time.sleep(0.002)
    return sum(client.run(count_renders).values())


def _one_round(folder: Path, width: int, height: int, frames: int, client) -> float:
    """Seconds for animate.run of the first `frames` frames into a new folder (a folder holding the
    frames already would keep them, not render them); on a farm, every frame rendered by a worker."""
    scene, path = _scene()
    job = animate.plan(scene, f"{folder}/", (width, height), frames=(0, frames), source=str(path))
    before = _settled(client) if client is not None else 0
    start = time.perf_counter()
    result = animate.run(job, client=client)
    seconds = time.perf_counter() - start
    if result.rendered != frames or result.failed:
        raise RuntimeError(f"{folder}: {result.rendered} of {frames} frames rendered, failed: {result.failed}")
    if client is not None and (done := _settled(client) - before) != frames:
        raise RuntimeError(f"{folder}: the workers rendered {done} of the {frames} frames written")
    return seconds


def _frames(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.glob("frame_*.png"))}


def measure_rounds(width: int, height: int, frames: int, rounds: int, work: Path, clients: dict) -> dict:
    """{label: {"warmup": s, "rounds": [s, ...]}} for in-process ("0", client None) and each cluster,
    alternating round after round so a busy moment of the machine falls on all of them. The warm-up
    rounds' frames must be byte for byte the in-process ones, else the timings compare different work."""
    runs = {label: {"warmup": 0.0, "rounds": []} for label in clients}
    for round_ in range(rounds + 1):  # round 0 is the warm-up
        for label, client in clients.items():
            folder = work / f"round{round_}-{label}"
            seconds = _one_round(folder, width, height, frames, client)
            if round_ == 0:
                runs[label]["warmup"] = seconds
                if _frames(folder) != _frames(work / "round0-0"):
                    raise RuntimeError(f"{folder}: the farm's frames differ from the in-process ones")
            else:
                runs[label]["rounds"].append(seconds)
            print(f"  {'warm-up' if round_ == 0 else f'round {round_}/{rounds}':<11} {name(label):<12} "
                  f"{seconds:6.2f} s  {60 * frames / seconds:6.0f} frames/min")
    return runs


def name(label: str) -> str:
    return "in-process" if label == "0" else f"{label} worker" + ("s" if label != "1" else "")


# --- the farm's overheads --------------------------------------------------------------------------

def _round_trip(client, function, *args) -> float:
    start = time.perf_counter()
    future = client.submit(function, *args, pure=False)
    future.result()
    seconds = time.perf_counter() - start
    del future  # released: the worker drops the result before the next call
    return seconds


def measure_overheads(client) -> dict:
    """On a 1-worker cluster: a no-op's round trip, one call at a time (median of NOOP_CALLS after 20
    unmeasured, with its quartiles); the same no-ops all submitted at once, the seconds per task (what a
    window of tasks in flight costs per frame: the scheduler's, the worker's and the client's work,
    the latency hidden); and for each frame size the round trip of a task returning that frame, less
    the no-op's: the transfer."""
    for i in range(20):
        _round_trip(client, noop, i)
    trips = [_round_trip(client, noop, i) for i in range(NOOP_CALLS)]
    quartiles = statistics.quantiles(trips, n=4)
    start = time.perf_counter()
    futures = [client.submit(noop, NOOP_CALLS + i, pure=False) for i in range(NOOP_CALLS)]
    client.gather(futures)
    pipelined = (time.perf_counter() - start) / NOOP_CALLS
    del futures
    noop_s = statistics.median(trips)
    print(f"  no-op: {noop_s * 1000:.2f} ms round trip (median of {NOOP_CALLS}), {pipelined * 1000:.2f} ms a "
          f"task with {NOOP_CALLS} in flight")
    transfers = []
    for width, height, calls in TRANSFER_SIZES:
        _round_trip(client, zeros, width, height, -1)
        total = statistics.median(_round_trip(client, zeros, width, height, i) for i in range(calls))
        megabytes = width * height * 3 / 1e6
        transfer = max(total - noop_s, 1e-6)
        transfers.append({"width": width, "height": height, "calls": calls, "megabytes": megabytes,
                          "round_trip_s": total, "transfer_s": transfer, "mb_per_s": megabytes / transfer})
        print(f"  transfer {width}x{height} ({megabytes:.2f} MB): {total * 1000:.1f} ms round trip, "
              f"{transfer * 1000:.1f} ms over the no-op's, {megabytes / transfer:.0f} MB/s")
    return {"noop_s": noop_s, "noop_quartiles_s": (quartiles[0], quartiles[2]), "pipelined_s": pipelined,
            "transfers": transfers}


# --- the 4K figures the model is built from ----------------------------------------------------------

def measure_4k(work: Path) -> dict:
    """In this process, at 3840x2160: the render of frames 0 to FRAMES_4K - 1 to 8-bit pixels, the colour
    alone (what a farm task does per frame), frame 0's PNG as animate writes it (encoded with the scene embedded, then the
    atomic write), and those frames' H.264 encoding as animate._write_video does it."""
    from .. import render
    from ..outputs.image_io import png_bytes, save_png, to_8bit

    scene, path = _scene()
    job = animate.plan(scene, f"{work / 'four-k'}/", FOUR_K, frames=(0, FRAMES_4K), source=str(path))
    renders, pixels = [], []
    for index in job.indices:
        start = time.perf_counter()
        pixels.append(to_8bit(render(job.frame_scene(index), *FOUR_K, aovs=False).color))
        renders.append(time.perf_counter() - start)
    print(f"  4K render: {', '.join(f'{s:.2f}' for s in renders)} s")
    encodes, writes = [], []
    frame0 = job.frame_scene(0)
    for i in range(PNG_4K):
        start = time.perf_counter()
        png_bytes(pixels[0], frame0)
        encodes.append(time.perf_counter() - start)
        start = time.perf_counter()
        save_png(job.frame_path(i), pixels[0], frame0)
        writes.append(time.perf_counter() - start)  # encoding and writing, as animate does it
    print(f"  4K PNG: encode {statistics.median(encodes):.2f} s, encode and write {statistics.median(writes):.2f} s")
    h264_runs = [_h264_seconds(pixels, work / f"four-k-{i}.mp4") for i in range(H264_RUNS)]
    h264 = statistics.median(h264_runs)
    print(f"  4K H.264: {', '.join(f'{s:.2f}' for s in h264_runs)} s a frame over {len(pixels)} frames")
    return {"render_s": statistics.median(renders), "renders": renders, "png_encode_s": statistics.median(encodes),
            "png_s": statistics.median(writes), "png_bytes": job.frame_path(0).stat().st_size, "h264_s": h264,
            "h264_runs": h264_runs}


def _h264_seconds(frames: list[np.ndarray], output: Path) -> float:
    """Seconds a frame to encode the frames as animate does (open, convert to yuv420p, encode, flush,
    close): x264 looks ahead, so the total over all of them, flush included, divided by their count."""
    import av

    scene, path = _scene()
    job = animate.plan(scene, output, FOUR_K, frames=(0, len(frames)), source=str(path))
    start = time.perf_counter()
    with contextlib.closing(av.open(str(job.output), "w", format="mp4")) as container:
        stream = animate._video_stream(container, job)
        interpolation = animate._accurate(av)
        for pts, pixels in enumerate(frames):
            frame = av.VideoFrame.from_ndarray(pixels, format="rgb24")
            frame = frame.reformat(format="yuv420p", dst_colorspace="ITU709", dst_color_range="MPEG",
                                   interpolation=interpolation)
            frame.pts = pts
            container.mux(stream.encode(frame))
        container.mux(stream.encode(None))
    return (time.perf_counter() - start) / len(frames)


# --- the run -----------------------------------------------------------------------------------------

def run(folder: Path, width: int = 320, height: int = 180, frames: int = FRAMES, rounds: int = ROUNDS) -> int:
    from .. import default_renderer
    from ..farm import cluster

    folder.mkdir(parents=True, exist_ok=True)
    began = time.perf_counter()
    loads = [_load()]
    print(f"farm benchmark: {SCENE}, {frames} frames at {width}x{height} into PNG folders, in-process and on "
          f"{' and '.join(map(str, WORKERS))} local workers, {rounds} rounds after a warm-up")
    startup: dict[str, float] = {}
    with tempfile.TemporaryDirectory(prefix="fractalview-bench-farm-") as work_dir:
        work = Path(work_dir)
        with contextlib.ExitStack() as stack:
            clients = {"0": None}
            for n in WORKERS:
                start = time.perf_counter()
                client = stack.enter_context(cluster.client(workers=n))
                client.wait_for_workers(n, timeout=120)
                startup[str(n)] = time.perf_counter() - start
                clients[str(n)] = client
                print(f"  a local cluster of {n}: up in {startup[str(n)]:.2f} s")
            runs = measure_rounds(width, height, frames, rounds, work, clients)
            loads.append(_load())
            overheads = measure_overheads(clients["1"])
        four_k = measure_4k(work)  # the workers gone: this process has the machine to itself
    loads.append(_load())
    machine = machine_description(default_renderer())
    figures = _figures(width, height, frames, runs, overheads, four_k)
    write_csv(_csv_rows(figures, runs, startup, overheads, four_k), folder / "farm.csv")
    farm_model.plot(figures["model"], folder / "farm_scaling.png",
                    f"Farm scaling model at 3840x2160, {SCENE}: R = {four_k['render_s']:.2f} s, "
                    f"o = {figures['o'] * 1000:.0f} ms a frame;\nthe client writes a PNG in "
                    f"{four_k['png_s']:.2f} s, H.264 in {four_k['h264_s']:.2f} s a frame ({os.cpu_count()} cores)")
    elapsed = time.perf_counter() - began
    (folder / "farm.md").write_text(_report(width, height, frames, rounds, machine, loads, elapsed, runs, startup,
                                            overheads, four_k, figures))
    fpm = figures["fpm"]
    print(f"  frames/min: in-process {fpm['0']:.0f}, 1 worker {fpm['1']:.0f}, 2 workers {fpm['2']:.0f}; "
          f"the farm's overhead {figures['farm_overhead'] * 1000:+.1f} ms a frame")
    result = figures["model"]
    for case, cap in result["cases"].items():
        print(f"  model, {case}: stops at N = {farm_model.stops_at(cap, result['per_worker']):.1f} "
              f"({result['capped_by'][case]}, {cap:.0f} frames/min)")
    print(f"wrote {folder / 'farm.md'}, {folder / 'farm.csv'} and {folder / 'farm_scaling.png'} ({elapsed:.0f} s)")
    return 0


def _figures(width, height, frames, runs, overheads, four_k) -> dict:
    """What the report derives from the measurements: medians, per-frame figures, o and the model."""
    median = {label: statistics.median(r["rounds"]) for label, r in runs.items()}
    per_frame = {label: s / frames for label, s in median.items()}
    transfer_4k = next(t for t in overheads["transfers"] if (t["width"], t["height"]) == FOUR_K)
    # o: a task's cost with a window in flight (the latency is hidden, the work is not) and moving a 4K
    # frame off the worker (the local transfer, serialising and sending: paid whatever the wire, whose
    # own limit is the link's, shared by all the workers)
    o = overheads["pipelined_s"] + transfer_4k["transfer_s"]
    frame_bytes = FOUR_K[0] * FOUR_K[1] * 3
    client_s = {"PNG": four_k["png_s"], "H.264": four_k["h264_s"]}
    return {"median": median, "per_frame": per_frame, "fpm": {k: 60 * frames / s for k, s in median.items()},
            "farm_overhead": per_frame["1"] - per_frame["0"], "o": o, "transfer_4k": transfer_4k,
            "frame_bytes": frame_bytes, "model_r": four_k["render_s"],
            "scaled_r": per_frame["0"] * FOUR_K[0] * FOUR_K[1] / (width * height),
            "model": farm_model.model(four_k["render_s"], o, client_s, frame_bytes)}


def _csv_rows(figures, runs, startup, overheads, four_k) -> list[dict]:
    """One long table of (section, name, workers, value, unit), for plots and for comparing runs."""
    rows = []

    def add(section, name_, workers, value, unit):
        rows.append({"section": section, "name": name_, "workers": workers, "value": round(value, 4), "unit": unit})
    for label, r in runs.items():
        add("measured", "frames_per_minute", label, figures["fpm"][label], "frames/min")
        add("measured", "round_median", label, figures["median"][label], "s")
        add("measured", "round_min", label, min(r["rounds"]), "s")
        add("measured", "round_max", label, max(r["rounds"]), "s")
        add("measured", "warmup_round", label, r["warmup"], "s")
    for label, seconds in startup.items():
        add("measured", "cluster_startup", label, seconds, "s")
    add("overhead", "noop_round_trip", 1, overheads["noop_s"] * 1000, "ms")
    add("overhead", "noop_in_flight", 1, overheads["pipelined_s"] * 1000, "ms")
    for t in overheads["transfers"]:
        add("overhead", f"transfer_{t['width']}x{t['height']}", 1, t["transfer_s"] * 1000, "ms")
        add("overhead", f"transfer_{t['width']}x{t['height']}_rate", 1, t["mb_per_s"], "MB/s")
    add("overhead", "farm_per_frame", 1, figures["farm_overhead"] * 1000, "ms")
    add("model", "render_4k", "", four_k["render_s"], "s")
    add("model", "overhead_4k", "", figures["o"] * 1000, "ms")
    add("model", "png_encode_write_4k", "", four_k["png_s"], "s")
    add("model", "h264_encode_4k", "", four_k["h264_s"], "s")
    result = figures["model"]
    for limit, value in result["limits"].items():
        add("model", f"cap {limit}", "", value, "frames/min")
    for case, value in result["serial"].items():
        add("model", f"cap {case}, fetch then write", "", value, "frames/min")
    for row in result["table"]:
        add("model", "workers alone", row["n"], row["workers"], "frames/min")
        for case in result["cases"]:
            add("model", case, row["n"], row[case], "frames/min")
    return rows


# --- the report --------------------------------------------------------------------------------------

def _report(width, height, frames, rounds, machine, loads, elapsed, runs, startup, overheads, four_k,
            figures) -> str:
    median, per_frame, fpm = figures["median"], figures["per_frame"], figures["fpm"]
    cores = os.cpu_count()
    lines = [
        "# What the render farm gives and costs",
        "",
        f"`fractalview animate scenes/{SCENE}.toml -o FRAMES/ --size {width}x{height} --frames 0:{frames}` "
        f"(PNG frames, the scene's own quality) in this process, and with the frames rendered by a local Dask "
        f"cluster of 1 and of 2 worker processes on this same machine (`--workers N`: "
        f"farm.cluster.client(workers=N), one thread a worker). A round is perf_counter around animate.run "
        f"into a new folder; the three alternate, round after round, after a warm-up round of each (which "
        f"compiles the program in this process and in each worker); the table gives the median of {rounds} "
        f"rounds, with the lowest and highest. The warm-up rounds' frames were checked to be byte for byte "
        f"the same on all three, and on the farm every round's frames to have been rendered by the workers "
        f"(a count in each; a round starts once the client holds no task of the one before, as a task's key "
        f"can repeat from one run to the next: see bench/farm.py, _settled).",
        "",
        f"Machine: {machine}. Load average (/proc/loadavg: 1, 5, 15 min) {loads[0]} at the start, {loads[1]} "
        f"after the rounds, {loads[2]} at the end; the whole benchmark took {elapsed:.0f} s.",
        "",
        "Rerun: `fractalview bench farm` (`--size WxH`, `--runs N` rounds).",
        "",
        "## Frames per minute here",
        "",
        "| renders on | frames per minute | median s a round (lowest - highest) | ms a frame | warm-up round s | "
        "cluster start-up s |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for label, r in runs.items():
        up = f"{startup[label]:.2f}" if label in startup else "-"
        lines.append(f"| {name(label)} | **{fpm[label]:.0f}** | {median[label]:.3f} ({min(r['rounds']):.3f} - "
                     f"{max(r['rounds']):.3f}) | {per_frame[label] * 1000:.1f} | {r['warmup']:.2f} | {up} |")
    lines += [
        "",
        "Start-up: entering farm.cluster.client(workers=N) until the N workers have joined (the scheduler, "
        "the worker processes, their imports), paid once per `animate --workers N`; a worker's first render "
        "(its EGL context, the program's compile, llvmpipe's JIT) falls in the warm-up round.",
        "",
        _workers_note(fpm, cores),
        "",
        "## Overhead per frame",
        "",
        "On the 1-worker cluster:",
        "",
        f"- (a) a no-op task returning a few bytes, submit then result, one at a time: **"
        f"{overheads['noop_s'] * 1000:.2f} ms** round trip (median of {NOOP_CALLS} after 20 unmeasured; "
        f"quartiles {overheads['noop_quartiles_s'][0] * 1000:.2f} - {overheads['noop_quartiles_s'][1] * 1000:.2f} "
        f"ms). That is latency: {NOOP_CALLS} no-ops submitted at once take **"
        f"{overheads['pipelined_s'] * 1000:.2f} ms** a task, the scheduler's, the worker's and the client's "
        f"work per task without the waits. animate keeps 2 N + 2 frames in flight, so a frame pays the "
        f"second figure, not the first.",
        "- (b) a task returning a frame of 8-bit RGB zeros (the shape render_pixels returns; Dask here has "
        "no compression, so zeros move every byte), one at a time: the round trip less the no-op's is the "
        "transfer from the worker process to the client over the local TCP transport:",
        "",
        "| frame | MB | calls | round trip ms (median) | transfer ms | MB/s |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    lines += [f"| {t['width']}x{t['height']} | {t['megabytes']:.2f} | {t['calls']} | {t['round_trip_s'] * 1000:.1f} | "
              f"{t['transfer_s'] * 1000:.1f} | **{t['mb_per_s']:.0f}** |" for t in overheads["transfers"]]
    small = overheads["transfers"][0]
    spread = overheads["noop_quartiles_s"][1] - overheads["noop_quartiles_s"][0]
    if small["transfer_s"] < spread:
        lines += ["", f"The {small['width']}x{small['height']} frame's transfer ({small['transfer_s'] * 1000:.1f} "
                  f"ms) is below the no-op's own spread ({spread * 1000:.1f} ms between quartiles): its MB/s is "
                  "noise; the larger frames give the transport's rate."]
    predicted = overheads["pipelined_s"] + small["transfer_s"]
    lines += [
        "",
        f"- (c) on the real job, the 1-worker farm's time per frame less the in-process one: "
        f"{per_frame['1'] * 1000:.1f} - {per_frame['0'] * 1000:.1f} = **{figures['farm_overhead'] * 1000:+.1f} "
        f"ms** a frame, against {predicted * 1000:.1f} ms that (a) in flight and (b) predict at "
        f"{width}x{height}. " + _overhead_note(figures["farm_overhead"], per_frame["0"], figures),
        "",
        farm_model.section(figures["model"], _model_inputs(width, height, overheads, four_k, figures),
                           figures["frame_bytes"], cores),
    ]
    return "\n".join(lines) + "\n"


def _workers_note(fpm: dict, cores: int) -> str:
    one, two, pair = fpm["1"] / fpm["0"], fpm["2"] / fpm["0"], fpm["2"] / fpm["1"]
    text = (f"Against in-process: 1 worker {one:.2f}x, 2 workers {two:.2f}x; 2 workers against 1: {pair:.2f}x. "
            f"On this machine llvmpipe already spreads one draw over the {cores} cores, so a second worker has "
            f"no idle core to draw on: the workers' draws, the client's PNG writing and the scheduler share the "
            f"same {cores} cores. ")
    if pair > 1.1:
        text += ("What a second worker seems to buy (not measured apart) is overlap: while one draws, the other's serial parts (the "
                 "scene at its time, the read-back, the conversion to 8 bits, handing the result over) and "
                 "the client's writing fill gaps a single draw leaves. ")
    elif pair < 0.9:
        text += "A second worker is slower here: two GL contexts contend for the same cores and caches. "
    else:
        text += "So a second worker adds little or nothing, within the rounds' spread. "
    if max(one, two) < 1:
        text += ("And the farm is slower than rendering in-process: the same cores do the same draws plus each "
                 "task's cost (c, below). On one machine whose draw fills it, the farm buys nothing; it pays "
                 "when it adds devices: more machines, or a GPU per worker.")
    else:
        text += ("The farm is not slower than in-process here: the client writes a frame while a worker draws "
                 "the next, where in-process they take turns. It is still not a second device's worth; that "
                 "takes more machines, or a GPU per worker.")
    return text


def _overhead_note(measured: float, home_frame: float, figures: dict) -> str:
    share_4k = 100 * figures["o"] / figures["model_r"]
    if measured < 0:
        return ("The farm is faster than in-process even on one worker: the worker renders the next frame "
                "while the client writes this one's PNG, where in-process the two take turns, and that "
                "overlap more than pays the tasks' cost; the overhead is there, hidden behind the render.")
    return (f"Of the order of the tasks' own cost (the rest is the rounds' noise and two processes sharing "
            f"the cores): {100 * measured / home_frame:.0f}% of an in-process frame at this size. The share "
            f"shrinks as frames grow, the render growing with the pixels and a task's scheduling not: at "
            f"3840x2160, o below is {share_4k:.0f}% of R.")


def _model_inputs(width, height, overheads, four_k, figures) -> list[str]:
    """The model section's bullets for R, o and E, as measured."""
    t = figures["transfer_4k"]
    return [
        f"- R = **{four_k['render_s']:.2f} s**: the render to 8-bit pixels, what a worker does per frame, the "
        f"median of frames 0 to {len(four_k['renders']) - 1} ({', '.join(f'{s:.2f}' for s in four_k['renders'])} "
        f"s). Scaling the {width}x{height} in-process time per frame by the pixel count would have "
        f"estimated {figures['scaled_r']:.2f} s; a small frame's time is partly per-frame costs, a large "
        f"one's the draw and the read-back, so the measured figure is the one used. A GPU per machine "
        f"renders far faster, which moves the workers' line up, not the caps.",
        f"- o = **{figures['o'] * 1000:.0f} ms**: a task in flight ({overheads['pipelined_s'] * 1000:.2f} ms, "
        f"(a)) plus moving a 4K frame off the worker ({t['transfer_s'] * 1000:.0f} ms at the local "
        f"{t['mb_per_s']:.0f} MB/s, (b): serialising and sending, paid whatever the wire). Counted against "
        f"the worker although Dask sends from its own thread while the next frame renders: a pessimistic o.",
        f"- E, the client's work per frame: a PNG (image_io.png_bytes with the scene embedded, then the "
        f"atomic write, as animate writes a frame) **{four_k['png_s']:.2f} s**, of which the encoding "
        f"{four_k['png_encode_s']:.2f} s ({four_k['png_bytes'] / 1e6:.1f} MB a file, median of {PNG_4K}, "
        f"written under /tmp); H.264 (to yuv420p, libx264 crf {animate.X264_OPTIONS['crf']} preset "
        f"{animate.X264_OPTIONS['preset']}, as animate._write_video does) **{four_k['h264_s']:.2f} s** a "
        f"frame (the {len(four_k['renders'])} frames above into a video, the total with the flush divided by "
        f"their count; median of {H264_RUNS} encodes: {', '.join(f'{s:.2f}' for s in four_k['h264_runs'])} s). "
        f"Both on this client's {os.cpu_count()} cores: x264 uses them all, the PNG encoder one. E leaves "
        f"out receiving the frame: the min() model takes it to overlap the writing of the frame before.",
    ]
