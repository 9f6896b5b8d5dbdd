"""`python -m fractalview`: the command line, with a Ctrl-C during its import as quiet as one in main."""

try:
    from .cli import main
except KeyboardInterrupt:
    raise SystemExit(130) from None

raise SystemExit(main())
