"""The experiments of `make paper` (scripts/paper.py), one module per section of docs/results.md."""
