"""The stages of `dvc.yaml`: thin command-line wrappers over `hgrl`, one module per stage."""
