"""The subcommands of the command line, one module each with run(argv) -> exit status: render.py,
animate.py, listing.py (list), bench.py and explore.py (no subcommand: the window); new and check are
formulas/'s. arguments.py holds what several share. cli.py dispatches to them and turns what they raise
into one line and an exit status; they may import anything below them.
"""
