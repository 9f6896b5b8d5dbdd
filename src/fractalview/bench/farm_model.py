"""The farm's scaling model for N machines (bench farm's last section and docs/farm_scaling.png): arithmetic on
the figures bench/farm.py measures here, not a measurement of a real farm.

Each of N machines runs one worker rendering 4K frames one after another; the client receives every frame
and writes it, in order; all frames cross one link into the client. So

    frames per second (N) = min(N / (R + o), 1 / E, link bandwidth / frame bytes)

with R the render, o the farm's cost per frame on a worker, E the client's writing (PNG or H.264). That
min() assumes the client receives a frame while it writes the one before. As farm/stream.py is written it
does not: it asks for a frame's bytes (future.result()) only when it is that frame's turn, in the loop
that then writes it, so the client's time per frame is E + the frame's transfer over the link. Both are
given: the first is the farm's ceiling, the second what the present code would reach."""

from __future__ import annotations

import numpy as np

LINKS = (("1 Gbit/s", 1e9 / 8), ("10 Gbit/s", 10e9 / 8))  # bytes per second: the line rate, no protocol
MODEL_N = (1, 2, 4, 8, 16, 32, 64, 128, 256)


def model(render_s: float, overhead_s: float, client_s: dict[str, float], frame_bytes: int) -> dict:
    """Frames per minute: one worker's rate, each cap, and for each (output, link) case the cap of the
    min() model ("cases") and of the client fetching then writing one frame at a time ("serial"), with
    the table of throughput for each N in MODEL_N."""
    per_worker = 60 / (render_s + overhead_s)
    limits = {f"client {name}": 60 / s for name, s in client_s.items()}
    limits |= {f"link {name}": 60 * rate / frame_bytes for name, rate in LINKS}
    cases, serial, capped_by = {}, {}, {}
    for out, seconds in client_s.items():
        for link, rate in LINKS:
            case = f"{out}, {link}"
            client, wire = limits[f"client {out}"], limits[f"link {link}"]
            cases[case] = min(client, wire)
            capped_by[case] = f"client {out}" if client <= wire else f"link {link}"
            serial[case] = 60 / (seconds + frame_bytes / rate)
    table = [{"n": n, "workers": n * per_worker, **{case: min(n * per_worker, cap) for case, cap in cases.items()}}
             for n in MODEL_N]
    return {"per_worker": per_worker, "limits": limits, "cases": cases, "capped_by": capped_by,
            "serial": serial, "table": table}


def stops_at(cap: float, per_worker: float) -> float:
    """The N at which N workers reach the cap: past it, more machines add nothing."""
    return cap / per_worker


STYLES = {"client PNG": ("tab:orange", ":"), "client H.264": ("tab:red", ":"),
          "link 1 Gbit/s": ("tab:blue", "-."), "link 10 Gbit/s": ("tab:purple", "-.")}


def plot(result: dict, path, title: str) -> None:
    """Frames per minute against N, log-log: the workers' diagonal, each cap as a horizontal line, and the
    min() model's throughput for each output over 10 Gbit/s (thick) and 1 Gbit/s (thin), a dot where
    each stops scaling."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = np.array(MODEL_N, float)
    fig, ax = plt.subplots(figsize=(9, 5.6), dpi=110)
    ax.plot(n, n * result["per_worker"], color="black", lw=1.2, ls="--", label="workers alone: N / (R + o)")
    for name, value in result["limits"].items():
        colour, ls = STYLES[name]
        ax.axhline(value, color=colour, ls=ls, lw=1.2)
        ax.annotate(f"{name}: {value:.0f}/min", (n[-1], value), xytext=(6, 0), textcoords="offset points",
                    color=colour, va="center", fontsize=8, annotation_clip=False)
    dense = np.geomspace(1, n[-1], 400)  # the kink where a cap is met falls between the tabled N
    for case, cap in result["cases"].items():
        colour = STYLES["client PNG" if case.startswith("PNG") else "client H.264"][0]
        wide = "10 Gbit" in case
        ax.plot(dense, np.minimum(dense * result["per_worker"], cap), color=colour, lw=4.0 if wide else 1.8,
                alpha=0.45 if wide else 0.9, label=f"model: {case} (capped by {result['capped_by'][case]})")
    for cap in sorted(set(result["cases"].values())):
        stop = stops_at(cap, result["per_worker"])
        ax.plot([stop], [cap], "o", color="black", ms=4)
        ax.annotate(f"N = {stop:.1f}", (stop, cap), xytext=(4, -12), textcoords="offset points", fontsize=8)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xticks(n, [str(int(v)) for v in n])
    ax.set_xlim(0.85, n[-1] * 1.05)
    ax.set_ylim(result["per_worker"] * 0.7, max(result["limits"].values()) * 1.6)
    ax.set_xlabel("machines N (one worker each)")
    ax.set_ylabel("3840x2160 frames per minute")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def section(result: dict, inputs: list[str], frame_bytes: int, cores: int) -> str:
    """The report's model section; inputs: a bullet each for R, o, E as measured (bench/farm.py writes them)."""
    lines = [
        "## A scaling model for N machines",
        "",
        "Each of N machines runs one worker that renders 3840x2160 frames of this scene one after another; "
        "the client (this machine) receives every frame and writes it (a PNG, or H.264 into a video), in "
        "order; all the frames cross one network link into the client. Then",
        "",
        "    frames per second (N) = min( N / (R + o),  1 / E,  link bandwidth / frame bytes )",
        "",
        "with, measured here at 3840x2160 (in this process, after the clusters were closed):",
        "",
        *inputs,
        f"- the link: a 4K frame is {frame_bytes / 1e6:.1f} MB ({frame_bytes} bytes) at the line rate (no "
        "protocol overhead, which takes a few percent more): "
        + ", ".join(f"{name} {60 * rate / frame_bytes:.0f} frames/min" for name, rate in LINKS) + ".",
        "",
        f"One worker: 60 / (R + o) = **{result['per_worker']:.1f} frames per minute**. The caps, in frames "
        "per minute: " + ", ".join(f"{name} {value:.0f}" for name, value in result["limits"].items()) + ".",
        "",
        "| N | workers alone | " + " | ".join(result["cases"]) + " |",
        "|---:|---:|" + "---:|" * len(result["cases"]),
    ]
    for row in result["table"]:
        cells = [f"**{row[case]:.0f}**" if row[case] < row["workers"] * 0.999 else f"{row[case]:.0f}"
                 for case in result["cases"]]
        lines.append(f"| {row['n']} | {row['workers']:.0f} | " + " | ".join(cells) + " |")
    lines += ["", "Frames per minute; bold where capped (more machines add nothing). Where scaling stops, N = "
              "the cap / one worker's rate:", ""]
    lines += [f"- {case}: at N = {stops_at(cap, result['per_worker']):.1f}, capped by {result['capped_by'][case]} "
              f"at {cap:.0f} frames/min." for case, cap in result["cases"].items()]
    lines += ["", "That is the farm's ceiling, with the client receiving a frame while it writes the one before. "
              "As farm/stream.py is written it does not: it asks for a frame's bytes (future.result(), which "
              "fetches them from the worker) only when it is that frame's turn, in the loop that then writes "
              "it, so the client's time per frame is E + the frame's transfer over the link, and the caps "
              "are lower:", ""]
    lines += [f"- {case}: 60 / (E + frame bytes / link) = {value:.0f} frames/min, reached at N = "
              f"{stops_at(value, result['per_worker']):.1f}." for case, value in result["serial"].items()]
    lines += ["", _verdict(result, cores), "",
              "![frames per minute against N, log-log](farm_scaling.png)", "",
              "The plot: the dashed diagonal is the workers alone, the dotted lines the client's caps (PNG, "
              "H.264), the dash-dotted ones the links'; the solid curves are the min() model's throughput, "
              "thick and pale over 10 Gbit/s, thin over 1 Gbit/s (where the link is not what caps them, the two "
              "coincide), with a dot at the N where each stops scaling."]
    return "\n".join(lines)


def _verdict(result: dict, cores: int) -> str:
    clients = {k: v for k, v in result["limits"].items() if k.startswith("client")}
    links = {k: v for k, v in result["limits"].items() if k.startswith("link")}
    slowest_link, fastest_link = min(links.values()), max(links.values())
    fastest_client = max(clients.values())
    first = "the client" if fastest_client < slowest_link else "the client and the network together"
    text = (f"What stops it: {first}. Writing frames one at a time on this {cores}-core client caps the farm "
            "at " + " and ".join(f"{v:.0f} ({k.split(' ', 1)[1]})" for k, v in clients.items())
            + " frames per minute, which N = "
            + " and ".join(f"{stops_at(v, result['per_worker']):.1f}" for v in clients.values())
            + " machines reach. ")
    if fastest_client < slowest_link:
        text += (f"Even 1 Gbit/s ({slowest_link:.0f} frames/min of raw 4K) carries more than that if the client "
                 "receives while it writes (not yet: see above), so the network becomes the limit only once the client writes faster (PNG encoding spread over a "
                 "bigger client's cores, a faster x264 preset), and ")
    else:
        above = " and ".join(k.split(" ", 1)[1] for k, v in clients.items() if v > slowest_link)
        text += (f"1 Gbit/s ({slowest_link:.0f} frames/min of raw 4K) is below the {above} cap, so there the "
                 "link stops it first, and ")
    text += (f"10 Gbit/s allows {fastest_link:.0f}; past that, frames would have to cross compressed (a worker "
             "sending its PNG's bytes) or be written where they are rendered. A faster render (a GPU per "
             "machine) moves the workers' line up and the caps are reached with fewer machines; it does not "
             "move the caps.")
    return text
