"""Data: the Sequence type, readers, datasets (shipped by name, or a folder with a dataset.yaml), training windows.

    seqs = load_sequences("euroc", "train")            # from find_data_dir()
    seqs = load_sequences("path/to/my_dataset", "train")  # its dataset.yaml (lgc_jax/data/spec.py)
    mean, std = normalisation(seqs)                     # SPEC.md section 2
    source = train_source(seqs)                         # once
    batch = sample_train_batch(source, key)             # every epoch (jit-able)
    imu = augment(key2, batch.imu)                      # SPEC.md section 4
"""

# Not the function download(): it would shadow the submodule lgc_jax.data.download.
from lgc_jax.data.download import DownloadError, convert
from lgc_jax.data.locate import check, find_data_dir, is_folder, load_sequences, rate_hz, resolve, spec_of, split_names
from lgc_jax.data.readers import asl_to_sequence, load_npz, read_asl, save_npz, write_asl
from lgc_jax.data.sequence import DataError, DataNotFoundError, Sequence, make_sequence, registry
from lgc_jax.data.spec import DatasetSpec
from lgc_jax.data.windows import (
    Batch,
    TrainSource,
    augment,
    normalisation,
    padded_batch,
    sample_train_batch,
    test_batch,
    train_offsets,
    train_source,
    validation_batch,
    validation_ranges,
)

__all__ = [
    "Batch",
    "DataError",
    "DatasetSpec",
    "DataNotFoundError",
    "DownloadError",
    "Sequence",
    "TrainSource",
    "asl_to_sequence",
    "augment",
    "check",
    "convert",
    "find_data_dir",
    "is_folder",
    "load_npz",
    "load_sequences",
    "make_sequence",
    "normalisation",
    "padded_batch",
    "rate_hz",
    "read_asl",
    "registry",
    "resolve",
    "sample_train_batch",
    "save_npz",
    "spec_of",
    "split_names",
    "test_batch",
    "train_offsets",
    "train_source",
    "validation_batch",
    "validation_ranges",
    "write_asl",
]
