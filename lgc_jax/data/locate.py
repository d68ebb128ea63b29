"""Where the preprocessed npz files are looked for, and loading a split of the registry.

Search order (the first folder holding ``<dataset>/*.npz`` wins):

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

from lgc_jax.data.readers import load_npz
from lgc_jax.data.sequence import DataNotFoundError, Sequence, registry, split_names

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
    """Load the sequences of ``split`` ("train" | "test" | list of names) of ``dataset``."""
    names = split_names(dataset, split)
    root = find_data_dir(data_dir, dataset)
    missing = [n for n in names if not (root / dataset / f"{n}.npz").is_file()]
    if missing:
        raise DataNotFoundError(
            f"{root / dataset}: missing {', '.join(f'{n}.npz' for n in missing)}\n{download_hint(dataset)}"
        )
    return [load_npz(root / dataset / f"{n}.npz", dataset=dataset) for n in names]
