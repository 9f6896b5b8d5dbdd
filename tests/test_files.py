"""write_atomically: never replaces a file it was not told to, whoever else writes, and leaves no temporary."""

from __future__ import annotations

import errno
import os
import stat
import threading

import pytest

from fractalview.formats import files
from fractalview.formats.files import OutputError, write_atomically


def leftovers(folder):
    return sorted(p.name for p in folder.glob(".*.tmp"))


def mode(path):
    return stat.S_IMODE(os.stat(path).st_mode)


@pytest.fixture
def umask():
    """Set the umask for one test; put the old one back after."""
    old = os.umask(0o022)
    yield os.umask
    os.umask(old)


def refuse_hard_links(monkeypatch, err=errno.EPERM):
    """A filesystem without hard links (FAT, some network ones): os.link fails, not with EEXIST."""
    def refuse(src, dst, *args, **kwargs):
        raise OSError(err, os.strerror(err))
    monkeypatch.setattr(os, "link", refuse)


@pytest.fixture
def no_hard_links(monkeypatch):
    refuse_hard_links(monkeypatch)


@pytest.mark.parametrize("links", [True, False], ids=["link", "renameat2"])
def test_concurrent_writers_one_wins(tmp_path, monkeypatch, links):
    if not links:
        refuse_hard_links(monkeypatch, errno.EXDEV)
    for round_ in range(100):
        path = tmp_path / f"out{round_}.png"
        barrier = threading.Barrier(4)
        won, lost = [], []

        def writer(i):
            data = f"writer {i} ".encode() * 20000
            barrier.wait()
            try:
                write_atomically(path, data)
                won.append(data)
            except OutputError as exc:
                assert "already exists" in str(exc)
                lost.append(i)

        threads = [threading.Thread(target=writer, args=(i,)) for i in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert len(won) == 1 and len(lost) == 3, f"round {round_}: {len(won)} writers won"
        assert path.read_bytes() == won[0]
    assert leftovers(tmp_path) == []


def file_appears_while_writing(monkeypatch, path):
    """Another program creates path after the check, while the data is being flushed."""
    real_fsync = os.fsync

    def fsync(fd):
        real_fsync(fd)
        if not os.path.lexists(path):
            path.write_text("theirs")
    monkeypatch.setattr(os, "fsync", fsync)


def test_file_created_meanwhile_is_kept(tmp_path, monkeypatch):
    path = tmp_path / "out.png"
    file_appears_while_writing(monkeypatch, path)
    with pytest.raises(OutputError, match="already exists"):
        write_atomically(path, b"ours")
    assert path.read_text() == "theirs"
    assert leftovers(tmp_path) == []


def test_without_hard_links_renameat2_refuses_too(tmp_path, monkeypatch, no_hard_links):
    path = tmp_path / "out.png"
    assert write_atomically(tmp_path / "new.png", b"data").read_bytes() == b"data"
    file_appears_while_writing(monkeypatch, path)
    with pytest.raises(OutputError, match="already exists"):
        write_atomically(path, b"ours")
    assert path.read_text() == "theirs"
    assert leftovers(tmp_path) == []


def test_neither_hard_links_nor_renameat2_is_one_line(tmp_path, monkeypatch, no_hard_links):
    monkeypatch.setattr(files, "_renameat2", lambda: None)
    path = tmp_path / "out.png"
    with pytest.raises(OutputError) as info:
        write_atomically(path, b"data")
    assert str(info.value).startswith(f"{path}: cannot write") and "\n" not in str(info.value)
    assert not os.path.lexists(path)
    assert leftovers(tmp_path) == []
    write_atomically(path, b"data", overwrite=True)  # replacing was asked for: no need to refuse anything
    assert path.read_bytes() == b"data"


def test_dangling_symlink_counts_as_existing(tmp_path):
    path = tmp_path / "out.png"
    path.symlink_to(tmp_path / "nowhere.png")
    with pytest.raises(OutputError, match="already exists"):
        write_atomically(path, b"data")
    assert path.is_symlink() and os.readlink(path) == str(tmp_path / "nowhere.png")
    assert not (tmp_path / "nowhere.png").exists()
    assert leftovers(tmp_path) == []


def test_dangling_symlink_appearing_meanwhile_is_kept(tmp_path, monkeypatch):
    path = tmp_path / "out.png"
    real_fsync = os.fsync

    def fsync(fd):
        real_fsync(fd)
        path.symlink_to(tmp_path / "nowhere.png")
    monkeypatch.setattr(os, "fsync", fsync)
    with pytest.raises(OutputError, match="already exists"):
        write_atomically(path, b"data")
    assert path.is_symlink() and not (tmp_path / "nowhere.png").exists()


@pytest.mark.parametrize("mask, expected", [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_new_files_follow_the_umask(tmp_path, umask, mask, expected):
    umask(mask)
    assert mode(write_atomically(tmp_path / "out.png", b"data")) == expected


@pytest.mark.parametrize("old", [0o664, 0o600, 0o640])
def test_overwrite_keeps_the_mode(tmp_path, umask, old):
    umask(0o022)
    path = tmp_path / "out.png"
    path.write_bytes(b"old")
    path.chmod(old)
    write_atomically(path, b"new", overwrite=True)
    assert path.read_bytes() == b"new" and mode(path) == old
    assert leftovers(tmp_path) == []


@pytest.mark.parametrize("name", ["a" * 246 + ".png", "é" * 125 + ".png", "画" * 83 + ".png"])
def test_long_names_write(tmp_path, name):
    assert 242 <= len(name.encode()) <= 255
    path = write_atomically(tmp_path / name, b"data")
    assert path.read_bytes() == b"data"
    assert leftovers(tmp_path) == []


def test_no_leftover_after_success_and_refusal(tmp_path):
    path = tmp_path / "out.png"
    write_atomically(path, b"one")
    write_atomically(path, b"two", overwrite=True)
    with pytest.raises(OutputError, match="already exists"):
        write_atomically(path, b"three")
    assert path.read_bytes() == b"two"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.png"]


def test_failed_write_is_one_line_and_leaves_nothing(tmp_path, monkeypatch):
    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    monkeypatch.setattr(os, "fsync", full)
    path = tmp_path / "out.png"
    with pytest.raises(OutputError, match="cannot write: No space left on device") as info:
        write_atomically(path, b"data")
    assert str(info.value).startswith(str(path)) and "\n" not in str(info.value)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("interrupt", [KeyboardInterrupt, SystemExit])
@pytest.mark.parametrize("overwrite", [False, True])
def test_interrupt_mid_write_leaves_nothing(tmp_path, monkeypatch, interrupt, overwrite):
    def interrupted(fd):
        raise interrupt()
    monkeypatch.setattr(os, "fsync", interrupted)
    path = tmp_path / "out.png"
    if overwrite:
        path.write_bytes(b"old")
    with pytest.raises(interrupt):
        write_atomically(path, b"data", overwrite=overwrite)
    assert leftovers(tmp_path) == []
    assert path.read_bytes() == b"old" if overwrite else not os.path.lexists(path)


@pytest.mark.parametrize("call", ["open", "close"])
def test_an_interrupt_raised_as_the_temporary_is_made_leaves_nothing(tmp_path, monkeypatch, call):
    """Python raises a pending Ctrl-C as a call returns: the open that made the temporary (write_atomically,
    temporary_beside), or the close after it (temporary_beside), has done its work when the interrupt comes."""
    real = getattr(os, call)

    def done_then_interrupted(*args, **kwargs):
        result = real(*args, **kwargs)
        if call == "open":
            real_close(result)
        raise KeyboardInterrupt

    real_close = os.close
    monkeypatch.setattr(os, call, done_then_interrupted)
    writers = [lambda path: write_atomically(path, b"data")] if call == "open" else []
    writers.append(lambda path: files.temporary_beside(path).__enter__())
    for write in writers:
        with pytest.raises(KeyboardInterrupt):
            write(tmp_path / "out.png")
        assert list(tmp_path.iterdir()) == []


def test_existing_messages(tmp_path):
    with pytest.raises(OutputError, match="is a folder, not a file name"):
        write_atomically(tmp_path, b"data")
    with pytest.raises(OutputError, match=f"folder {tmp_path / 'missing'} does not exist"):
        write_atomically(tmp_path / "missing" / "out.png", b"data")


def test_bare_name_writes_in_the_current_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write_atomically("out.png", b"data")
    assert (tmp_path / "out.png").read_bytes() == b"data" and leftovers(tmp_path) == []


def test_a_hostile_name_is_refused_or_shown_on_one_line(tmp_path):
    with pytest.raises(OutputError, match="NUL") as nul:
        write_atomically(tmp_path / "a\0b.png", b"x")
    missing = tmp_path / "no\nsuch\x1b[2J" / "out.png"
    with pytest.raises(OutputError, match="does not exist") as escaped:
        write_atomically(missing, b"x")
    for exc in (nul, escaped):
        assert str(exc.value).isprintable(), str(exc.value)


def test_a_killed_writers_temporary_is_removed_by_the_next_write(tmp_path):
    import subprocess
    import sys

    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()  # a pid no process has now (reaped)
    stale = tmp_path / f".out.png.{gone.pid}-0123abcd.tmp"
    alive = tmp_path / f".out.png.{os.getppid()}-0123abcd.tmp"  # a writer still running: kept
    other = tmp_path / ".someone-else.tmp"  # not a name this module makes: kept
    for path in (stale, alive, other):
        path.write_bytes(b"half a render")
    write_atomically(tmp_path / "new.png", b"data")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([alive.name, other.name, "new.png"])


def test_a_write_refused_by_the_file_size_limit_names_the_file(tmp_path, capsys):
    import resource

    from fractalview import cli
    from conftest import ROOT

    out = tmp_path / "out.png"
    soft, hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    resource.setrlimit(resource.RLIMIT_FSIZE, (2048, hard))
    try:
        status = cli.main(["render", str(ROOT / "scenes/menger.toml"), "-o", str(out), "--size", "64x36"])
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, (soft, hard))
    assert status == 2
    assert capsys.readouterr().err.strip() == f"fractalview: error: {out}: cannot write: File too large"
    assert list(tmp_path.iterdir()) == []  # nor its temporary
