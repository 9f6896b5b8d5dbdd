"""The command line: `fractalview [SCENE]`, `fractalview render`, `animate`, `list`, `bench`, `new`, `check`.

Every failure the user can cause (a bad scene, an unwritable output, a shader that does not compile)
ends with one line on stderr and exit status 2, never a traceback. So do the ways a user stops it:
Ctrl-C (130), SIGTERM and SIGHUP (128 + the signal, after the same clean-up as Ctrl-C) and a reader
that closes the pipe (141, quietly, as `yes | head -1`). This module imports only sys at the top and
is small, so that the console script reaches main's handlers within a moment of its start (this file
compiled: about 1 ms); each subcommand is a module of commands/ (formulas/ for new and check), imported
inside them, so that a Ctrl-C during the imports is quiet too.
"""

import sys  # and nothing else here, not even `from __future__` (an import of its own): see main

# each subcommand's module, whose run(argv) gives the exit status; "" (no subcommand): the explorer
COMMANDS = {"render": "commands.render", "animate": "commands.animate", "list": "commands.listing",
            "bench": "commands.bench", "new": "formulas.new", "check": "formulas.check", "": "commands.explore"}
SUBCOMMANDS = tuple(name for name in COMMANDS if name)
STOP_SIGNALS = ("SIGTERM", "SIGHUP")
SIGPIPE_STATUS = 128 + 13


class Stopped(SystemExit):
    """SIGTERM or SIGHUP, raised wherever the program is so that it unwinds as Ctrl-C does (the
    temporary file of a write is deleted, the progress bar closed). A SystemExit, so that no
    `except Exception` on the way stops it."""


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    try:
        with _StopSignals():
            return _run(argv)
    except KeyboardInterrupt:
        return 130
    except Stopped as exc:
        return exc.code
    except BrokenPipeError:
        return _after_closed_pipe()
    except RuntimeError as exc:  # Python 3.11 wraps what a signal raises in a class's __set_name__
        if isinstance(exc.__cause__, KeyboardInterrupt):
            return 130
        if isinstance(exc.__cause__, Stopped):
            return exc.__cause__.code
        raise


def _run(argv: list[str]) -> int:
    user_errors = _user_errors()
    try:
        if argv and argv[0] in SUBCOMMANDS:
            status = _command(argv[0]).run(argv[1:])
        elif argv and (nearest := _mistyped_subcommand(argv[0])):
            print(f"fractalview: error: {argv[0]!r} is no subcommand and no file: did you mean {nearest}? "
                  f"(subcommands: {', '.join(SUBCOMMANDS)})", file=sys.stderr)
            status = 2
        else:
            status = _command("").run(argv)
        sys.stdout.flush()  # a closed pipe shows up here, inside main, not in the interpreter's exit
        return status
    except user_errors as exc:
        print(f"fractalview: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        raise
    except OSError as exc:  # e.g. a benchmark's --out folder that cannot be written
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"fractalview: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2


def _command(name: str):
    import importlib

    return importlib.import_module(f"{__package__}.{COMMANDS[name]}")


def _mistyped_subcommand(word: str) -> str | None:
    """The subcommand `word` is a slip of, where no file of that name exists (the explorer opens files)."""
    import difflib
    import os

    if word.startswith("-") or any(c in word for c in "./\\") or os.path.lexists(word):
        return None  # a path: the explorer's own "no such file" names it
    # 0.75: one letter dropped, doubled or swapped in a subcommand, but not "menger" for render (0.67)
    nearest = difflib.get_close_matches(word.lower(), SUBCOMMANDS, n=1, cutoff=0.75)
    return nearest[0] if nearest else None


def _user_errors() -> tuple[type[Exception], ...]:
    from .compose.shader_build import ShaderError
    from .formats.files import OutputError
    from .library.declarations import DeclarationError
    from .library.preprocessor import PreprocessError
    from .model.tables import SceneError  # not model.scene, which imports numpy: `list` needs none
    from .rendering.context import ContextError

    return SceneError, OutputError, ShaderError, ContextError, PreprocessError, DeclarationError


class _StopSignals:
    """While main runs, SIGTERM and SIGHUP raise Stopped(128 + signum) instead of killing the process on
    the spot, which left a render's temporary file behind. A signal that was ignored when we started
    (nohup) stays ignored; other handlers (the explorer's, while its window is open) take over and give
    this one back as usual."""

    def __enter__(self) -> "_StopSignals":
        import signal

        self.previous = {}
        for name in STOP_SIGNALS:
            signum = getattr(signal, name, None)  # Windows has no SIGHUP
            if signum is None or signal.getsignal(signum) != signal.SIG_DFL:
                continue
            try:
                self.previous[signum] = signal.signal(signum, self._stop)
            except ValueError:  # main() called off the main thread: signals are not ours to set
                break
        return self

    def __exit__(self, *exc) -> None:
        import signal

        for signum, handler in self.previous.items():
            signal.signal(signum, handler)

    def _stop(self, signum: int, frame) -> None:
        import signal

        for other in self.previous:  # the clean-up is under way: a second signal must not cut it short
            signal.signal(other, signal.SIG_IGN)
        raise Stopped(128 + signum)


def _after_closed_pipe() -> int:
    """stdout's reader went away (`fractalview list | head -1`). Unix tools die of SIGPIPE there,
    silently, and the shell reports 128 + 13; Python ignores SIGPIPE, so say the same by hand (a
    pipeline under `set -o pipefail` then sees what it would from `yes`). stdout is pointed at devnull
    so that the interpreter's last flush does not fail again, loudly."""
    import os

    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (AttributeError, OSError, ValueError):  # no real stdout (main called in-process)
        pass
    return SIGPIPE_STATUS














































