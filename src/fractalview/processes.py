"""Ending a child process politely: SIGTERM, so that it cleans up as Ctrl-C would (the command line
removes its temporary files), then SIGKILL if it has not gone within `grace` seconds."""

from __future__ import annotations

import subprocess


def stop(process: subprocess.Popen, grace: float = 10.0) -> None:
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(grace)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
