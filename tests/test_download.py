"""lgc_jax.data.download: no-network failure, resumable fetch (against a local HTTP server), and
the unpack-and-convert path on small archives built here from slices of the real sequences."""

import hashlib
import http.server
import re
import tarfile
import threading
import time
import zipfile

import numpy as np
import pytest

import lgc_jax.data.download as dl
from lgc_jax import data

# ------------------------------------------------------------------------------ network


class _Server(http.server.ThreadingHTTPServer):
    """Serves ``files`` {path: bytes} with Range support; ``short`` paths send only 2/3 of the
    announced body (a dropped connection); ``ranges`` records the Range headers received."""

    def __init__(self):
        super().__init__(("127.0.0.1", 0), _Handler)
        self.files, self.short, self.ranges = {}, set(), []

    @property
    def url(self):
        return f"http://127.0.0.1:{self.server_address[1]}"


class _Handler(http.server.BaseHTTPRequestHandler):
    def log_message(self, *args):  # keep the test output clean
        pass

    def do_HEAD(self):
        self._reply(head=True)

    def do_GET(self):
        self._reply(head=False)

    def _reply(self, head):
        body = self.server.files.get(self.path)
        if body is None:
            self.send_error(404)
            return
        rng = self.headers.get("Range")
        self.server.ranges.append(rng)
        start = int(re.fullmatch(r"bytes=(\d+)-", rng).group(1)) if rng else 0
        if start >= len(body) > 0:
            self.send_error(416)
            return
        self.send_response(206 if rng else 200)
        if rng:
            self.send_header("Content-Range", f"bytes {start}-{len(body) - 1}/{len(body)}")
        self.send_header("Content-Length", str(len(body) - start))
        self.end_headers()
        if not head:
            part = body[start:]
            self.wfile.write(part[: 2 * len(part) // 3] if self.path in self.server.short else part)


@pytest.fixture
def server():
    s = _Server()
    thread = threading.Thread(target=s.serve_forever, args=(0.05,), daemon=True)
    thread.start()
    yield s
    s.shutdown()
    s.server_close()


def test_no_network_fails_at_once_with_instructions(tmp_path, monkeypatch, capsys):
    # Port 9 (discard) on localhost: refused at once, like a machine without network.
    monkeypatch.setattr(dl, "EUROC_ARCHIVES", {k: f"http://127.0.0.1:9/{k}" for k in dl.EUROC_ARCHIVES})
    start = time.perf_counter()
    rc = dl.main(["--dataset", "euroc", "--dest", str(tmp_path), "--timeout", "2"])
    assert rc == 2 and time.perf_counter() - start < 5
    err = capsys.readouterr().err
    assert "cannot reach http://127.0.0.1:9/machine_hall.zip" in err
    for name in ("machine_hall.zip", "vicon_room1.zip", "vicon_room2.zip"):
        assert str(tmp_path / "downloads" / "euroc" / name) in err
    assert f"--from {tmp_path / 'downloads' / 'euroc'}" in err
    assert not any(tmp_path.iterdir())  # nothing written


def test_manual_instructions_name_the_official_archives(tmp_path):
    text = dl.manual_instructions("tumvi", tmp_path, ["room2"])
    assert "dataset-room2_512_16.tar" in text and dl.PAGES["tumvi"] in text
    assert [a.filename for a in dl.archives("euroc", ["V2_02_medium", "MH_04_difficult"])] == [
        "machine_hall.zip",
        "vicon_room2.zip",
    ]
    with pytest.raises(ValueError, match="unknown euroc sequence"):
        dl.archives("euroc", ["MH_06"])


def test_fetch_resumes_and_reports_short_downloads(server, tmp_path):
    body = np.random.default_rng(0).bytes(300_000)
    server.files["/a.bin"] = body
    target = tmp_path / "a.bin"
    (tmp_path / "a.bin.part").write_bytes(body[:100_000])  # an earlier, interrupted run
    dl.fetch(server.url + "/a.bin", target, timeout=5, log=lambda m: None)
    assert target.read_bytes() == body and server.ranges == ["bytes=100000-"]
    assert not (tmp_path / "a.bin.part").exists()

    server.short.add("/a.bin")
    with pytest.raises(dl.DownloadError, match="run the same command again to resume"):
        dl.fetch(server.url + "/a.bin", tmp_path / "b.bin", timeout=5, log=lambda m: None)
    assert not (tmp_path / "b.bin").exists() and (tmp_path / "b.bin.part").stat().st_size == 200_000
    server.short.clear()
    dl.fetch(server.url + "/a.bin", tmp_path / "b.bin", timeout=5, log=lambda m: None)
    assert (tmp_path / "b.bin").read_bytes() == body and server.ranges[-1] == "bytes=200000-"


# --------------------------------------------------------------------------- conversion


@pytest.fixture(scope="module")
def slices(data_dir):
    """Short slices (3 s) of real sequences, as the reference for converted files."""
    out = {}
    for dataset, name, start in [("euroc", "MH_01_easy", 1000), ("euroc", "MH_03_medium", 0), ("tumvi", "room1", 0)]:
        out[name] = data.load_npz(data_dir / dataset / f"{name}.npz").slice(start, start + 600)
    return out


def assert_same(converted_path, ref):
    r = data.load_npz(converted_path)
    assert r.name == ref.name and r.n == ref.n
    assert np.abs(r.t - ref.t).max() < 1e-6
    np.testing.assert_array_equal(r.gyro, ref.gyro)
    m = ref.gt_valid
    q = np.sum(r.q_gt_wxyz[m].astype(float) * ref.q_gt_wxyz[m], axis=1)
    assert np.abs(np.abs(q) - 1).max() < 1e-6
    np.testing.assert_allclose(r.p_gt[m], (ref.p_gt - ref.p_gt[0])[m], atol=1e-6)


def _zip_folder(zip_path, folder, arc_prefix=""):
    with zipfile.ZipFile(zip_path, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(folder.rglob("*")):
            if f.is_file():
                z.write(f, arc_prefix + f.relative_to(folder).as_posix())


def _euroc_nested_zip(tmp_path, slices):
    """machine_hall.zip as ETH ships it: machine_hall/<seq>/<seq>.zip, each unpacking to mav0/."""
    outer = tmp_path / "archives" / "machine_hall.zip"
    outer.parent.mkdir()
    with zipfile.ZipFile(outer, "w", zipfile.ZIP_STORED) as z:
        for name in ("MH_01_easy", "MH_03_medium"):
            data.write_asl(slices[name], tmp_path / "asl" / name, "euroc")
            inner = tmp_path / f"{name}.zip"
            _zip_folder(inner, tmp_path / "asl" / name)
            z.write(inner, f"machine_hall/{name}/{name}.zip")
    return outer


def test_convert_nested_euroc_zip(tmp_path, slices):
    outer = _euroc_nested_zip(tmp_path, slices)
    dest = tmp_path / "out"
    assert data.convert(outer, "euroc", dest, ["MH_03_medium"], log=print) == [dest / "euroc/MH_03_medium.npz"]
    assert_same(dest / "euroc/MH_03_medium.npz", slices["MH_03_medium"])
    assert dl.main(["--dataset", "euroc", "--dest", str(dest), "--from", str(outer.parent)]) == 0  # folder of zips
    assert sorted(p.name for p in (dest / "euroc").iterdir()) == ["MH_01_easy.npz", "MH_03_medium.npz"]
    assert_same(dest / "euroc/MH_01_easy.npz", slices["MH_01_easy"])
    assert [p.name for p in dest.iterdir()] == ["euroc"]  # the scratch folder is gone


def test_convert_tumvi_tar_and_folder(tmp_path, slices):
    ref = slices["room1"]
    folder = tmp_path / "dataset-room1_512_16"
    data.write_asl(ref, folder, "tumvi")
    tar = tmp_path / "dataset-room1_512_16.tar"
    with tarfile.open(tar, "w") as tf:
        tf.add(folder, arcname=folder.name)
    assert data.convert(tar, "tumvi", tmp_path / "a") == [tmp_path / "a/tumvi/room1.npz"]
    assert_same(tmp_path / "a/tumvi/room1.npz", ref)
    assert dl.main(["--dataset", "tumvi", "--dest", str(tmp_path / "b"), "--from", str(folder / "mav0")]) == 0
    assert_same(tmp_path / "b/tumvi/room1.npz", ref)


def test_convert_bad_inputs_write_nothing(tmp_path, slices, capsys):
    outer = _euroc_nested_zip(tmp_path, slices)
    # A corrupted byte inside a stored member: the zip CRC check must catch it.
    raw = bytearray(outer.read_bytes())
    with zipfile.ZipFile(outer) as z:
        info = z.getinfo("machine_hall/MH_03_medium/MH_03_medium.zip")
    raw[info.header_offset + 200] ^= 0xFF
    bad = tmp_path / "bad" / "machine_hall.zip"
    bad.parent.mkdir()
    bad.write_bytes(bytes(raw))
    with pytest.raises(data.DataError, match="corrupt or incomplete zip"):
        data.convert(bad, "euroc", tmp_path / "out")
    # A bad csv in the second sequence: the first one is not written either.
    imu = tmp_path / "asl" / "MH_03_medium" / "mav0/imu0/data.csv"
    lines = imu.read_text().splitlines()
    lines[3] = lines[3].replace(",", ",x", 1)
    imu.write_text("\n".join(lines) + "\n")
    with pytest.raises(data.DataError, match=r"MH_03_medium/mav0/imu0/data.csv: line 4, column 2"):
        data.convert(tmp_path / "asl", "euroc", tmp_path / "out")
    assert dl.main(["--dataset", "euroc", "--dest", str(tmp_path / "out"), "--from", str(tmp_path / "asl")]) == 2
    assert "line 4, column 2" in capsys.readouterr().err
    with pytest.raises(data.DataNotFoundError, match=r"no sequence\(s\) \['V1_01_easy'\]"):
        data.convert(outer, "euroc", tmp_path / "out", ["V1_01_easy"])
    with pytest.raises(data.DataNotFoundError, match="no such file or folder"):
        data.convert(tmp_path / "missing.zip", "euroc", tmp_path / "out")
    assert not any((tmp_path / "out").rglob("*.npz"))


def test_download_end_to_end_from_local_server(server, tmp_path, slices, monkeypatch):
    folder = tmp_path / "dataset-room1_512_16"
    data.write_asl(slices["room1"], folder, "tumvi")
    tar = tmp_path / "room1.tar"
    with tarfile.open(tar, "w") as tf:
        tf.add(folder, arcname=folder.name)
    body = tar.read_bytes()
    server.files["/dataset-room1_512_16.tar"] = body
    server.files["/dataset-room1_512_16.tar.md5"] = f"{hashlib.md5(body).hexdigest()}  x.tar\n".encode()
    monkeypatch.setattr(dl, "TUMVI_URL", server.url + "/dataset-{}_512_16.tar")
    dest = tmp_path / "data"
    assert dl.download("tumvi", dest, ["room1"], timeout=5, log=lambda m: None) == [dest / "tumvi/room1.npz"]
    assert_same(dest / "tumvi/room1.npz", slices["room1"])
    assert (dest / "downloads/tumvi/dataset-room1_512_16.tar").read_bytes() == body
    assert dl.download("tumvi", dest, ["room1"], timeout=5, log=lambda m: None) == []  # cached
    server.files["/dataset-room1_512_16.tar.md5"] = b"0" * 32 + b"  x.tar\n"
    with pytest.raises(dl.DownloadError, match="md5 .* != published"):
        dl.download("tumvi", dest, ["room1"], timeout=5, force=True, log=lambda m: None)
