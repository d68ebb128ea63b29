"""Data pipeline timings: loading all 17 npz sequences (must be under 2 s), parsing an ASL folder,
and the per-epoch training batch (SPEC.md section 4).

    python -m benchmarks.bench_data [--data-dir DIR] [--json out.json]
"""

from __future__ import annotations

import pathlib
import tempfile

import jax

from benchmarks import common
from lgc_jax import data


def main() -> None:
    p = common.parser(__doc__.splitlines()[0])
    p.add_argument("--data-dir", default=None, help="data root (default: lgc_jax.data.find_data_dir)")
    args = common.parse(p)
    root = data.find_data_dir(args.data_dir)
    files = sorted(root.glob("euroc/*.npz")) + sorted(root.glob("tumvi/*.npz"))
    figures = {"npz_files": len(files)}

    figures["load_all_npz_s"] = common.time_call(lambda: [data.load_npz(f) for f in files], args.repeats)["median_s"]

    seq = data.load_npz(root / "euroc" / "MH_01_easy.npz")
    with tempfile.TemporaryDirectory() as tmp:
        data.write_asl(seq, pathlib.Path(tmp), "euroc")
        stats = common.time_call(lambda: data.read_asl(tmp, "euroc"), max(1, args.repeats // 2))
    figures["read_asl_MH_01_easy_s"] = stats["median_s"]
    figures["read_asl_samples_per_s"] = seq.n / stats["median_s"]

    train = data.load_sequences("euroc", "train", root)
    figures["train_source_s"] = common.time_call(lambda: data.train_source(train), args.repeats)["median_s"]
    source = data.train_source(train)
    sample = jax.jit(data.sample_train_batch, static_argnames=("window", "max_offset"))
    augment = jax.jit(data.augment)
    key = jax.random.key(0)
    epoch = lambda: augment(key, sample(source, key).imu)
    figures["epoch_batch_compile_s"] = common.time_compile(epoch)
    figures["epoch_batch_s"] = common.time_call(epoch, args.repeats)["median_s"]
    figures["validation_batch_s"] = common.time_call(lambda: data.validation_batch(train), args.repeats)["median_s"]
    figures["peak_rss_mib"] = common.peak_rss_mib()
    common.report(figures, args.json)


if __name__ == "__main__":
    main()
