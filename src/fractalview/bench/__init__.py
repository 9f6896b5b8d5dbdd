"""Benchmarks: what each knob and effect costs in time, written as tables into docs/."""
