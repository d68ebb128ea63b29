"""Train LGC-Net on EuRoC: `python -m experiments.train_euroc [--data-dir D] [--out RUN] [--devices N] [--resume]`."""

import sys

from lgc_jax import runtime
from lgc_jax.cli import train_main

if __name__ == "__main__":
    runtime.use_transparent_hugepages()  # 20 % faster steps: see lgc_jax/runtime.py
    sys.exit(train_main("euroc"))
