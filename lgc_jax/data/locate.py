"""Where datasets are found, and loading a split of one: a shipped dataset by name (its preprocessed npz files,
looked for as below) or a dataset folder (``lgc_jax.data.folder``) by its path.

Search order for a shipped dataset (the first folder holding ``<dataset>/*.npz`` wins):

1. the explicit folder (a ``--data-dir`` option); when given, nothing else is tried; the dataset's own
   folder (``--data-dir data/euroc``) stands for its parent;
2. ``$LGC_JAX_DATA``;
3. ``./data`` (what ``python -m experiments.download --dest data`` writes);
4. ``~/.cache/lgc_jax/data``;
5. ``../shared/data`` relative to the working directory (this project's shared copy).
"""

from __future__ import annotations

import os
import pathlib
import typing

from lgc_jax.data import folder
from lgc_jax.data import spec as spec_lib
from lgc_jax.data.sequence import DataError, DataNotFoundError, Sequence, registry
from lgc_jax.data.spec import DatasetSpec

ENV_VAR = "LGC_JAX_DATA"


def default_dirs() -> list[pathlib.Path]:
    """The documented default folders, in search order (after the explicit one and $LGC_JAX_DATA)."""
    return [pathlib.Path("data"), pathlib.Path.home() / ".cache" / "lgc_jax" / "data", pathlib.Path("../shared/data")]


def download_hint(dataset: str | None, dest: str = "data") -> str:
    datasets = [dataset] if dataset else sorted(registry())
    cmds = "\n".join(f"  python -m experiments.download --dataset {d} --dest {dest}" for d in datasets)
    return (
        f"Get the data with\n{cmds}\n(add --from PATH to convert archives or mav0/ folders you already "
        f"have), or point ${ENV_VAR} or --data-dir at a folder holding <dataset>/<sequence>.npz."
    )


def _holds(root: pathlib.Path, dataset: str | None) -> bool:
    names = [dataset] if dataset else list(registry())
    return any(any((root / d).glob("*.npz")) for d in names if (root / d).is_dir())


def find_data_dir(explicit=None, dataset: str | None = None) -> pathlib.Path:
    """The data root (holding ``<dataset>/<sequence>.npz``), resolved; see the module docstring."""
    if explicit is not None:
        explicit = pathlib.Path(explicit).expanduser()
        if explicit.name in ([dataset] if dataset else registry()) and any(explicit.glob("*.npz")):
            explicit = explicit.resolve().parent  # the dataset's own folder, as a user points at it
        candidates = [("explicit folder", explicit)]
    else:
        env = os.environ.get(ENV_VAR)
        candidates = ([(f"${ENV_VAR}", pathlib.Path(env))] if env else []) + [
            ("default", d) for d in default_dirs()
        ]
    for _, root in candidates:
        root = root.expanduser()
        if _holds(root, dataset):
            return root.resolve()
    what = f"{dataset}/*.npz" if dataset else "<dataset>/*.npz"
    tried = "\n".join(f"  {root.expanduser()} ({why})" for why, root in candidates)
    raise DataNotFoundError(f"no {what} found; looked in\n{tried}\n{download_hint(dataset)}")


def load_sequences(dataset: str, split, data_dir=None) -> list[Sequence]:
    """The sequences of ``split`` (a role: "train" | "validation" | "test", "all", or a list of names) of a shipped
    dataset (found from ``data_dir``) or of a dataset folder (``data_dir`` unused)."""
    spec, root = resolve(dataset, data_dir)
    names = folder.split_names(spec, split)
    if not is_folder(dataset):
        missing = [n for n in names if not (root / f"{n}.npz").is_file()]
        if missing:
            raise DataNotFoundError(f"{root}: missing {', '.join(f'{n}.npz' for n in missing)}\n{download_hint(dataset)}")
    return folder.read(spec, root, names)


def split_names(dataset: str, split) -> list[str]:
    """The names of ``split`` (see :func:`load_sequences`) of a shipped dataset or a dataset folder."""
    return folder.split_names(spec_of(dataset), split)


def spec_of(dataset: str) -> DatasetSpec:
    """The ``DatasetSpec`` of a shipped dataset's name or of a dataset folder (no data read)."""
    return spec_lib.shipped()[dataset] if not is_folder(dataset) else resolve(dataset)[0]


def is_folder(dataset: str) -> bool:
    """Whether ``dataset`` names a folder (anything but a shipped dataset's name)."""
    return dataset not in spec_lib.shipped()


def resolve(dataset: str, data_dir=None) -> tuple[DatasetSpec, pathlib.Path]:
    """(the spec, the folder its paths are relative to) of a shipped dataset's name (its npz folder found by
    :func:`find_data_dir` from ``data_dir``) or of a dataset folder."""
    if not is_folder(dataset):
        return spec_lib.shipped()[dataset], find_data_dir(data_dir, dataset) / dataset
    root = pathlib.Path(dataset).expanduser()
    if not (root / spec_lib.FILENAME).is_file():
        raise DataNotFoundError(
            f"{dataset}: neither a shipped dataset ({', '.join(spec_lib.shipped())}) nor a folder holding a "
            f"{spec_lib.FILENAME} (see lgc_jax/data/spec.py; lgc_jax/datasets/euroc/{spec_lib.FILENAME} is an example)"
        )
    return spec_lib.load(root), root


# --- check ----------------------------------------------------------------------------------------------------


class Found(typing.NamedTuple):
    """What ``check`` read of one sequence, or the problem that stopped it (``sequence`` None)."""

    name: str
    role: str
    fmt: str
    sequence: Sequence | None
    problem: str | None


def check(dataset: str, data_dir=None) -> tuple[DatasetSpec, pathlib.Path, list[Found]]:
    """Reads every sequence of a dataset, collecting one problem per sequence instead of stopping at the first
    (a wrong ``samples`` count is one); the spec's own errors (ConfigError, DataNotFoundError) still raise."""
    spec, root = resolve(dataset, data_dir)
    found = []
    for name, entry in spec.sequences.items():
        fmt = folder.source_paths(spec, root, name)[0]
        try:
            seq = folder.read_one(spec, root, name)
        except (DataError, DataNotFoundError) as e:
            found.append(Found(name, entry.role, fmt, None, str(e)))
            continue
        problem = None
        if entry.samples and seq.n != entry.samples:
            problem = f"{name}: {seq.n} samples, {spec_lib.FILENAME} expects {entry.samples}"
        found.append(Found(name, entry.role, fmt, seq, problem))
    return spec, root, found


def rate_hz(dataset: str) -> float:
    """The nominal IMU rate of a shipped dataset or a dataset folder."""
    return float(spec_of(dataset).rate_hz)
