"""Writing files without losing anything: never replace silently, write to a temporary name, then publish.

Every output (renders, screenshots, saved scenes, bookmarks) goes through write_atomically (a video, which its
encoder writes by name, through temporary_beside and publish, the same steps). The data goes to
a temporary file beside the output and is flushed to disk before it takes the output's name, so a crash or an
interrupt leaves either the whole file or nothing. Without overwrite, the step that gives the name is itself
the check: a hard link, or renameat2 with RENAME_NOREPLACE, fails if anything is there. Checking first and
renaming after would let a second writer, or a file made by another program in between, be replaced.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import os
import re
import stat
from pathlib import Path
from typing import Iterator

from ..messages import shown_source

TMP_STEM = 40  # characters of the output's name kept in the temporary one, so any valid name stays writable
NO_HARD_LINKS = {errno.EPERM, errno.EOPNOTSUPP, errno.ENOTSUP, errno.EMLINK, errno.EXDEV, errno.ENOSYS}
AT_FDCWD = -100
RENAME_NOREPLACE = 1


class OutputError(Exception):
    """An output path that cannot be written, in one line."""


def write_atomically(path: str | os.PathLike, data: bytes, overwrite: bool = False) -> Path:
    path = Path(path)
    folder = _checked_folder(path, overwrite)
    fd, tmp = _create_temporary(path, folder)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())  # else a crash can leave the new name on an empty file
        if overwrite:
            _keep_mode(path, tmp)
            os.replace(tmp, path)
        else:
            _publish_new(tmp, path)
    except BaseException as exc:  # KeyboardInterrupt and SystemExit too: never leave a temporary behind
        tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise OutputError(f"{shown_source(path)}: cannot write: {exc.strerror}") from None
        raise
    return path


@contextlib.contextmanager
def temporary_beside(path: str | os.PathLike, overwrite: bool = False) -> Iterator[Path]:
    """For a writer that needs a file name of its own (a video encoder): yields the name of a new, empty
    temporary file beside path. When the block ends normally the file is published as path (publish);
    when anything escapes it (an error, KeyboardInterrupt, SystemExit) the temporary is deleted."""
    path = Path(path)
    folder = _checked_folder(path, overwrite)
    fd, tmp = _create_temporary(path, folder)
    try:
        os.close(fd)  # in here: a signal is raised on the return of a call, this one's too
        yield tmp
        publish(tmp, path, overwrite)
    except BaseException as exc:
        tmp.unlink(missing_ok=True)
        if _is_write_error(exc, tmp):  # the disk, a quota or RLIMIT_FSIZE refused the data: name the output
            raise OutputError(f"{shown_source(path)}: cannot write: {exc.strerror}") from None
        raise


def _is_write_error(exc: BaseException, tmp: Path) -> bool:
    """An error of writing into tmp: a write() carries no file name, an open() of tmp carries tmp's."""
    return (isinstance(exc, OSError) and exc.strerror is not None
            and exc.filename in (None, str(tmp), tmp))


def publish(tmp: str | os.PathLike, path: str | os.PathLike, overwrite: bool = False) -> Path:
    """Give a finished temporary file the name path, as write_atomically does: flushed to disk first, then
    renamed over path (overwrite, keeping its mode) or linked to a name nothing holds. On failure tmp is
    left where it is (the caller's to delete) and OutputError says why in one line."""
    tmp, path = Path(tmp), Path(path)
    try:
        fd = os.open(tmp, os.O_RDONLY | os.O_CLOEXEC)
        try:
            os.fsync(fd)  # else a crash can leave the new name on an empty file
        finally:
            os.close(fd)
        if overwrite:
            _keep_mode(path, tmp)
            os.replace(tmp, path)
        else:
            _publish_new(tmp, path)
    except OSError as exc:
        raise OutputError(f"{shown_source(path)}: cannot write: {exc.strerror}") from None
    return path


def check_output(path: str | os.PathLike, overwrite: bool = False) -> Path:
    """What write_atomically would refuse about path before writing, said before a long render: its
    folder (which it returns)."""
    return _checked_folder(Path(path), overwrite)


def _checked_folder(path: Path, overwrite: bool) -> Path:
    """Fail early with a clear message; the publishing step checks for an existing file again, for real."""
    if "\0" in str(path):  # the system calls would raise ValueError: no file can have such a name
        raise OutputError(f"{shown_source(path)}: a file name cannot hold a NUL character")
    if path.is_dir():
        raise OutputError(f"{shown_source(path)}: is a folder, not a file name")
    if not overwrite and os.path.lexists(path):  # a dangling symlink counts: writing would go where it points
        raise _exists(path)
    if not path.parent.is_dir():
        raise OutputError(f"{shown_source(path)}: folder {shown_source(path.parent)} does not exist")
    return path.parent


def _create_temporary(path: Path, folder: Path) -> tuple[int, Path]:
    """A new file .NAME.PID-TOKEN.tmp in folder, NAME cut short so the temporary name is never too long.

    Mode 0o666 lets the umask decide, as for any new file; the name matches .*.tmp, how leftovers are found,
    and carries the writer's pid, so that what a killed writer left is removed by the next one here."""
    remove_leftovers(folder)
    for _ in range(100):
        tmp = folder / f".{path.name[:TMP_STEM]}.{os.getpid()}-{os.urandom(4).hex()}.tmp"
        try:
            return os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o666), tmp
        except FileExistsError:
            continue  # another writer drew the same token: draw again
        except OSError as exc:
            raise OutputError(f"{shown_source(path)}: cannot write in {shown_source(folder)}: {exc.strerror}") from None
        except BaseException:  # a Ctrl-C raised as the open returned: the file is made, and ours (our pid)
            tmp.unlink(missing_ok=True)
            raise
    raise OutputError(f"{shown_source(path)}: cannot write in {shown_source(folder)}: no free temporary name")


@functools.cache
def remove_leftovers(folder: Path) -> None:
    """Delete the temporary files in folder of writers that are gone (SIGKILL, a power cut leaves them;
    anything else deletes its own), once a process a folder. Only names this module makes are touched."""
    try:
        entries = [entry.name for entry in os.scandir(folder) if entry.name.startswith(".")]
    except OSError:
        return
    for name in entries:
        match = _TEMPORARY.fullmatch(name)
        if match and not _alive(int(match["pid"])):
            with contextlib.suppress(OSError):
                os.unlink(folder / name)


_TEMPORARY = re.compile(r"\..+\.(?P<pid>[0-9]{1,10})-[0-9a-f]{8}\.tmp", re.DOTALL)


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True  # another user's process, or no pid at all: not ours to judge
    return True


def _keep_mode(path: Path, tmp: Path) -> None:
    """Replacing a file keeps its permissions rather than those of a new file."""
    try:
        mode = stat.S_IMODE(os.stat(path).st_mode)
    except FileNotFoundError:
        return
    os.chmod(tmp, mode)


def _publish_new(tmp: Path, path: Path) -> None:
    """Give tmp the name path, failing if anything is there: a hard link, else renameat2 RENAME_NOREPLACE."""
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise _exists(path) from None
    except OSError as exc:
        if exc.errno not in NO_HARD_LINKS:
            raise
        _rename_noreplace(tmp, path)
    else:
        os.unlink(tmp)


def _rename_noreplace(tmp: Path, path: Path) -> None:
    renameat2 = _renameat2()
    if renameat2 is None:
        raise _cannot_refuse(path)
    if renameat2(AT_FDCWD, os.fsencode(tmp), AT_FDCWD, os.fsencode(path), RENAME_NOREPLACE) == 0:
        return
    import ctypes

    err = ctypes.get_errno()
    if err == errno.EEXIST:
        raise _exists(path)
    if err in (errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP):  # the filesystem or kernel lacks the flag
        raise _cannot_refuse(path)
    raise OSError(err, os.strerror(err), str(path))


@functools.cache
def _renameat2():
    """libc's renameat2 (Linux, glibc 2.28 or later), or None. ctypes is imported here, on the rare
    filesystem without hard links, not by every command's start."""
    import ctypes

    try:
        func = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError, TypeError):
        return None
    func.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    func.restype = ctypes.c_int
    return func


def _exists(path: Path) -> OutputError:
    return OutputError(f"{shown_source(path)}: already exists (pass --overwrite to replace it)")


def _cannot_refuse(path: Path) -> OutputError:
    return OutputError(f"{shown_source(path)}: cannot write: this filesystem can neither hard-link nor rename without "
                       "replacing, so a file appearing there meanwhile could be lost (pass --overwrite)")
