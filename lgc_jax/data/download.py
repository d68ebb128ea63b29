"""Fetch the official EuRoC / TUM-VI releases and convert them to ``<dest>/<dataset>/<seq>.npz``.

Two ways in, one conversion:

* :func:`download` fetches the archives (resuming partial files with HTTP Range), verifies what
  can be verified (the announced size, TUM-VI's published md5, the zip CRC of every member read)
  and calls :func:`convert`. Without network it fails at once, saying what to fetch by hand.
* :func:`convert` takes what the user already has: an archive (.zip, a zip of per-sequence zips,
  .tar) or a folder holding ``mav0/`` (or holding such folders / archives), reads only the two
  csv files per sequence, and writes the npz files once every sequence has been read. A ROS bag
  (EuRoC ships one per sequence) is read by :func:`lgc_jax.data.bags.read_sequence`: its IMU topic and
  its ground-truth pose topic.

The URLs below are the ones believed correct when this was written (this project's machines have
no internet, so they are untested here). If a host moves them, download by hand from the pages
named in :data:`PAGES` and use ``--from``.
"""

from __future__ import annotations

import argparse
import hashlib
import http.client
import pathlib
import re
import shutil
import sys
import tarfile
import tempfile
import typing
import urllib.error
import urllib.request
import zipfile
import zlib

from lgc_jax.data import bags
from lgc_jax.data.readers import asl_to_sequence, save_npz, sequence_name
from lgc_jax.data.sequence import DataError, DataNotFoundError, registry

PAGES = {
    # ETH Research Collection record of EuRoC MAV (DOI 10.3929/ethz-b-000690084).
    "euroc": "https://doi.org/10.3929/ethz-b-000690084",
    # TUM vision group's TUM-VI page; the room sequences are the "512_16" euroc-format exports.
    "tumvi": "https://cvg.cit.tum.de/data/datasets/visual-inertial-dataset",
}
# DSpace download links of the record's three archives (bitstream ids as listed on the record).
_ETH = "https://www.research-collection.ethz.ch/bitstreams/{}/download"
EUROC_ARCHIVES = {
    "machine_hall.zip": _ETH.format("7b2419c1-62b5-4714-b7f8-485e5fe3e5fe"),
    "vicon_room1.zip": _ETH.format("02ecda9a-298f-498b-970c-b7c44334d880"),
    "vicon_room2.zip": _ETH.format("ea12bc01-3677-4b4c-853d-87c7870b8c44"),
}
# One tar per room; the server also publishes ``<url>.md5``.
TUMVI_URL = "https://cdn3.vision.in.tum.de/tumvi/exported/euroc/512_16/dataset-{}_512_16.tar"

USER_AGENT = "lgc_jax-download/0.1"
_CHUNK = 1 << 20


class DownloadError(RuntimeError):
    """A download cannot go on; the message says what to do instead."""


class Archive(typing.NamedTuple):
    filename: str
    url: str
    sequences: tuple[str, ...]  # registry names it holds


def _all_names(dataset: str) -> list[str]:
    if dataset not in registry():
        raise ValueError(f"unknown dataset {dataset!r}; registered: {sorted(registry())}")
    return list(registry()[dataset]["samples"])


def archives(dataset: str, sequences=None) -> list[Archive]:
    """The official archives holding ``sequences`` (default: all of the dataset's)."""
    names = _all_names(dataset)
    wanted = list(sequences) if sequences else names
    unknown = [s for s in wanted if s not in names]
    if unknown:
        raise ValueError(f"unknown {dataset} sequence(s) {unknown}; known: {names}")
    if dataset == "tumvi":
        return [Archive(f"dataset-{s}_512_16.tar", TUMVI_URL.format(s), (s,)) for s in wanted]
    prefix = {"machine_hall.zip": "MH_", "vicon_room1.zip": "V1_", "vicon_room2.zip": "V2_"}
    out = []
    for filename, url in EUROC_ARCHIVES.items():
        held = tuple(s for s in wanted if s.startswith(prefix[filename]))
        if held:
            out.append(Archive(filename, url, held))
    return out


def manual_instructions(dataset: str, dest, sequences=None) -> str:
    """What to download by hand, where to put it, and the command that converts it."""
    folder = pathlib.Path(dest) / "downloads" / dataset
    lines = [f"Download by hand (from {PAGES[dataset]}):"]
    lines += [f"  {a.url}\n    -> {folder / a.filename}" for a in archives(dataset, sequences)]
    lines.append(
        f"then convert, without network:\n  python -m experiments.download --dataset {dataset} "
        f"--dest {dest} --from {folder}"
    )
    return "\n".join(lines)


# ------------------------------------------------------------------------------------ network


def _open(url: str, timeout: float, headers=None, method: str = "GET"):
    req = urllib.request.Request(url, headers={"User-Agent": USER_AGENT, **(headers or {})}, method=method)
    return urllib.request.urlopen(req, timeout=timeout)


def check_reachable(url: str, timeout: float) -> None:
    """Raise DownloadError at once (within ``timeout``) when ``url``'s host cannot be reached."""
    try:
        _open(url, timeout, method="HEAD").close()
    except urllib.error.HTTPError as e:
        if e.code in (404, 410):
            raise DownloadError(f"{url}: HTTP {e.code}, the archive has moved") from e
        # Any other answer (405 to HEAD, 403...) means the network works; the GET will tell.
    except (urllib.error.URLError, OSError) as e:
        raise DownloadError(f"cannot reach {url} ({getattr(e, 'reason', e)})") from e


def fetch(url: str, target, timeout: float = 30.0, log=print) -> pathlib.Path:
    """Download ``url`` to ``target``, resuming ``target.part`` with an HTTP Range request.

    The file only gets its final name once its size matches what the server announced.
    """
    target = pathlib.Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    part = target.with_name(target.name + ".part")
    have = part.stat().st_size if part.exists() else 0
    try:
        resp = _open(url, timeout, {"Range": f"bytes={have}-"} if have else None)
    except urllib.error.HTTPError as e:
        if e.code == 416 and have:  # nothing left to send: the partial file is complete
            part.replace(target)
            return target
        raise DownloadError(f"{url}: HTTP {e.code} {e.reason}") from e
    except (urllib.error.URLError, OSError) as e:
        raise DownloadError(f"cannot reach {url} ({getattr(e, 'reason', e)})") from e
    with resp:
        resumed = have > 0 and resp.status == 206
        if resumed:
            m = re.fullmatch(r"bytes (\d+)-\d+/(\d+|\*)", resp.headers.get("Content-Range", ""))
            if m is None or int(m.group(1)) != have:
                raise DownloadError(f"{url}: unexpected Content-Range {resp.headers.get('Content-Range')!r}")
            total = int(m.group(2)) if m.group(2) != "*" else None
        else:  # a fresh start, or a server that ignores Range
            have = 0
            length = resp.headers.get("Content-Length")
            total = int(length) if length is not None else None
        log(f"{url}: {'resuming at ' + str(have) + ' bytes' if resumed else 'downloading'} -> {target}")
        try:
            with open(part, "ab" if resumed else "wb") as f:
                shutil.copyfileobj(resp, f, _CHUNK)
        except (OSError, http.client.HTTPException) as e:  # reset, timeout, short body
            raise DownloadError(f"{url}: interrupted ({e}); run the same command again to resume") from e
    size = part.stat().st_size
    if total is not None and size != total:
        raise DownloadError(f"{url}: got {size} of {total} bytes; run the same command again to resume")
    part.replace(target)
    return target


def _verify_md5(url: str, path: pathlib.Path, timeout: float, log=print) -> None:
    """Compare with the server's ``<url>.md5`` when it has one (TUM-VI publishes them)."""
    try:
        with _open(url + ".md5", timeout) as r:
            expected = r.read().decode("ascii", "replace").split()[0].lower()
    except (urllib.error.URLError, OSError, IndexError):
        log(f"{url}.md5: not available, md5 not checked")
        return
    h = hashlib.md5()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(_CHUNK), b""):
            h.update(block)
    if h.hexdigest() != expected:
        raise DownloadError(f"{path}: md5 {h.hexdigest()} != published {expected}; delete it and run again")


def download(dataset: str, dest, sequences=None, timeout: float = 10.0, force: bool = False, log=print):
    """Fetch, verify, unpack and convert; returns the npz paths written.

    Archives are kept in ``<dest>/downloads/<dataset>/`` (delete them once converted); sequences
    whose npz already exists are skipped unless ``force``.
    """
    dest = pathlib.Path(dest)
    todo = [
        a
        for a in archives(dataset, sequences)
        if force or not all((dest / dataset / f"{s}.npz").is_file() for s in a.sequences)
    ]
    if not todo:
        log(f"{dest / dataset}: all requested sequences already converted (use --force to redo)")
        return []
    try:
        check_reachable(todo[0].url, timeout)
    except DownloadError as e:
        raise DownloadError(f"{e}\n\n{manual_instructions(dataset, dest, sequences)}") from e
    written = []
    for a in todo:
        path = dest / "downloads" / dataset / a.filename
        try:
            if not path.is_file():
                fetch(a.url, path, timeout=max(timeout, 30.0), log=log)
            if dataset == "tumvi":
                _verify_md5(a.url, path, timeout, log)
        except DownloadError as e:
            raise DownloadError(f"{e}\n\n{manual_instructions(dataset, dest, sequences)}") from e
        written += convert(path, dataset, dest, a.sequences, log=log)
    return written


# --------------------------------------------------------------------------------- conversion


class _Found(typing.NamedTuple):
    name: str
    root: pathlib.Path  # folder holding mav0/
    label: str  # where it came from, for error messages; label + "mav0/..." names a file


def _asl_prefixes(names: list[str], dataset: str) -> dict[str, dict[str, str]]:
    """Group archive member names by the prefix before ``mav0/``: {prefix: {rel: member}}."""
    reg = registry()[dataset]
    rels = (reg["imu_csv"], reg["gt_csv"])
    out: dict[str, dict[str, str]] = {}
    for member in names:
        norm = re.sub(r"^(\./)+", "", member.replace("\\", "/"))
        if norm.startswith("__MACOSX/"):
            continue
        for rel in rels:
            if norm == rel or norm.endswith("/" + rel):
                out.setdefault(norm[: len(norm) - len(rel)], {})[rel] = member
    return out


def _copy_members(open_member, members: dict[str, str], label: str, prefix: str, dataset: str, work, name):
    """Write the two csv members of one sequence into ``work/name/``."""
    reg = registry()[dataset]
    for rel in (reg["imu_csv"], reg["gt_csv"]):
        if rel not in members:
            raise DataNotFoundError(f"{label}: no {prefix}{rel} (the ASL layout of {dataset} needs it)")
        out = work / name / rel
        out.parent.mkdir(parents=True, exist_ok=True)
        with open_member(members[rel]) as src, open(out, "wb") as dst:
            shutil.copyfileobj(src, dst, _CHUNK)
    return _Found(name, work / name, f"{label}!{prefix}")


def _wants(name: str, wanted) -> bool:
    return wanted is None or name in wanted


def _from_zip(path: pathlib.Path, label: str, dataset: str, work: pathlib.Path, wanted) -> list[_Found]:
    try:
        with zipfile.ZipFile(path) as z:
            names = [i.filename for i in z.infolist() if not i.is_dir()]
            groups = _asl_prefixes(names, dataset)
            if groups:  # a zip of one (or more) sequence folder(s)
                found = []
                for prefix, members in groups.items():
                    name = sequence_name(prefix.rstrip("/") or path.name, dataset)
                    if _wants(name, wanted):
                        found.append(_copy_members(z.open, members, label, prefix, dataset, work, name))
                return found
            found = []  # else a zip of per-sequence zips (EuRoC's machine_hall.zip, ...)
            for member in names:
                name = sequence_name(member, dataset)
                if not member.lower().endswith(".zip") or not _wants(name, wanted):
                    continue
                inner = work / "_nested" / pathlib.PurePosixPath(member).name
                inner.parent.mkdir(parents=True, exist_ok=True)
                with z.open(member) as src, open(inner, "wb") as dst:
                    shutil.copyfileobj(src, dst, _CHUNK)
                found += _from_zip(inner, f"{label}!{member}", dataset, work, wanted)
                inner.unlink()
            return found
    except (zipfile.BadZipFile, zlib.error) as e:  # CRC mismatch or broken deflate stream
        raise DataError(f"{label}: corrupt or incomplete zip archive ({e})") from e


def _from_tar(path: pathlib.Path, label: str, dataset: str, work: pathlib.Path, wanted) -> list[_Found]:
    try:
        with tarfile.open(path) as tf:
            files = {m.name: m for m in tf.getmembers() if m.isfile()}
            found = []
            for prefix, members in _asl_prefixes(list(files), dataset).items():
                name = sequence_name(prefix.rstrip("/") or path.name, dataset)
                if _wants(name, wanted):
                    opener = lambda m: tf.extractfile(files[m])
                    found.append(_copy_members(opener, members, label, prefix, dataset, work, name))
            return found
    except (tarfile.TarError, EOFError) as e:
        raise DataError(f"{label}: corrupt or incomplete tar archive ({e})") from e


def _is_tar(path: pathlib.Path) -> bool:
    return path.name.endswith((".tar", ".tar.gz", ".tgz"))


def _collect(path: pathlib.Path, dataset: str, work: pathlib.Path, wanted, depth: int = 0) -> list[_Found]:
    """Every ASL sequence in ``path`` (archive, mav0/ folder, or folder of those, 2 levels deep)."""
    if path.is_file():
        if path.name.lower().endswith(".zip"):
            return _from_zip(path, str(path), dataset, work, wanted)
        if _is_tar(path):
            return _from_tar(path, str(path), dataset, work, wanted)
        return []
    root = path.parent if path.name == "mav0" else path
    if (root / "mav0").is_dir():
        name = sequence_name(root.name, dataset)
        return [_Found(name, root, f"{root}/")] if _wants(name, wanted) else []
    if depth >= 2:
        return []
    found = []
    for child in sorted(path.iterdir()):
        if child.is_dir() or child.name.lower().endswith(".zip") or _is_tar(child):
            found += _collect(child, dataset, work, wanted, depth + 1)
    return found


def convert(source, dataset: str, dest, sequences=None, log=print) -> list[pathlib.Path]:
    """Convert the ASL sequences in ``source`` to ``<dest>/<dataset>/<name>.npz``; no network.

    Every sequence is read and checked before the first npz is written, and each npz is written
    atomically, so a bad input leaves nothing half-way.
    """
    source, dest = pathlib.Path(source), pathlib.Path(dest)
    if not source.exists():
        raise DataNotFoundError(f"{source}: no such file or folder")
    if dataset not in registry():
        raise ValueError(f"unknown dataset {dataset!r}; registered: {sorted(registry())}")
    wanted = set(sequences) if sequences else None
    reg = registry()[dataset]
    dest.mkdir(parents=True, exist_ok=True)
    if bags.is_bag(source):
        seqs = [bags.read_sequence(source, dataset, sequence_name(source.name.removesuffix(".bag"), dataset))]
        return _write(seqs, dataset, dest, log)
    with tempfile.TemporaryDirectory(dir=dest, prefix=".convert-") as tmp:  # beside dest: space
        found = _collect(source, dataset, pathlib.Path(tmp), wanted)
        names = [f.name for f in found]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise DataError(f"{source}: sequence(s) {dupes} found more than once")
        missing = sorted(wanted - set(names)) if wanted else []
        if not found or missing:
            what = f"sequence(s) {missing}" if missing else "ASL sequence (mav0/ with imu0 and ground truth)"
            raise DataNotFoundError(f"{source}: no {what} found in it")
        seqs = []
        for f in found:
            labels = (f.label + reg["imu_csv"], f.label + reg["gt_csv"])
            seqs.append(asl_to_sequence(f.root / reg["imu_csv"], f.root / reg["gt_csv"], dataset, f.name, labels))
    return _write(seqs, dataset, dest, log)


def _write(seqs, dataset: str, dest: pathlib.Path, log) -> list[pathlib.Path]:
    written = []
    for seq in seqs:
        out = dest / dataset / f"{seq.name}.npz"
        save_npz(seq, out)
        log(f"{out}: {seq.n} samples, {seq.rate_hz:.2f} Hz, gt valid {seq.gt_valid.mean():.1%}")
        written.append(out)
    return written


def main(argv=None, prog: str = "python -m experiments.download") -> int:
    """The ``python -m experiments.download`` command line (``prog``: its name in the help); exit code 0 ok,
    2 error, as the ``lgc-jax`` commands."""
    p = argparse.ArgumentParser(
        prog=prog,
        description="Download EuRoC / TUM-VI and convert them to <dest>/<dataset>/<sequence>.npz.",
    )
    p.add_argument("--dataset", required=True, choices=sorted(registry()))
    p.add_argument("--dest", default="data", help="data root (default ./data, searched by default)")
    p.add_argument("--from", dest="source", default=None, metavar="PATH",
                   help="convert this archive (.zip, nested .zip, .tar), mav0/ folder or ROS bag; no network")
    p.add_argument("--sequences", nargs="+", default=None, help="only these (default: all)")
    p.add_argument("--timeout", type=float, default=10.0, help="network timeout, s (default 10)")
    p.add_argument("--force", action="store_true", help="re-download and re-convert existing sequences")
    args = p.parse_args(argv)
    try:
        if args.source is not None:
            convert(args.source, args.dataset, args.dest, args.sequences)
        else:
            download(args.dataset, args.dest, args.sequences, args.timeout, args.force)
    except (DownloadError, DataError, DataNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0
