"""Command-line mains over the library: `python -m hgrl.cli.<run|train|evaluate|conflicts|bench>`.
Each parses its arguments, turns a user mistake into `error: ...` and exit code 2, and calls
library code; none holds logic of its own."""
