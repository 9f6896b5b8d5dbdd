"""`--workers N` starts its workers on this machine, where they share its GPU (or its software renderer)
and are slower than this process (docs/farm.md): the command says so once, in one line; rendering in
this process or on a cluster at --scheduler says nothing of it."""

from __future__ import annotations

import logging
import subprocess
import sys

import pytest

from conftest import ROOT

distributed = pytest.importorskip("distributed")  # make test installs the [farm] extra: this never skips there
from fractalview.farm.cluster import LOCAL_NOTE  # noqa: E402

SCENE = ROOT / "scenes" / "mandelbulb.toml"


def render(tmp_path, *farm) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "fractalview", "render", str(SCENE), "-o", str(tmp_path / "x.png"),
                           "--size", "32x18", "--overwrite", *farm], capture_output=True, text=True, timeout=300)


def test_local_workers_are_said_once_to_share_this_machine(tmp_path):
    done = render(tmp_path, "--workers", "2")
    assert done.returncode == 0, done.stderr
    assert done.stderr.splitlines() == [LOCAL_NOTE]
    assert "tiles on 2 workers" in done.stdout


def test_in_process_and_a_running_scheduler_say_nothing_of_it(tmp_path):
    here = render(tmp_path)
    assert here.returncode == 0 and here.stderr == "", here.stderr
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None,
                                  silence_logs=logging.CRITICAL) as cluster:
        there = render(tmp_path, "--scheduler", cluster.scheduler_address)
    assert there.returncode == 0, there.stderr
    assert "note" not in there.stderr and "tiles on 1 worker" in there.stdout  # "1 workers" until the plural is mended
