"""lgc_jax.data: readers on the real files and on small ASL folders, the registry, data location,
training windows, augmentation and evaluation batches (SPEC.md sections 2 and 4)."""

import time

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from lgc_jax import data
from lgc_jax.data import readers, windows
from lgc_jax.data.sequence import make_sequence

# shared/data/README.md, "Sequences".
README_LENGTHS = {
    "euroc": {
        "MH_01_easy": 36381, "MH_02_easy": 29992, "MH_03_medium": 26302, "MH_04_difficult": 19753,
        "MH_05_difficult": 22212, "V1_01_easy": 28712, "V1_02_medium": 16701, "V1_03_difficult": 20932,
        "V2_01_easy": 22401, "V2_02_medium": 23091, "V2_03_difficult": 22970,
    },
    "tumvi": {"room1": 28116, "room2": 28722, "room3": 28116, "room4": 22204, "room5": 28375, "room6": 26084},
}  # fmt: skip
README_SPLITS = {
    "euroc": (
        ["MH_01_easy", "MH_03_medium", "MH_05_difficult", "V1_02_medium", "V2_01_easy", "V2_03_difficult"],
        ["MH_02_easy", "MH_04_difficult", "V1_01_easy", "V2_02_medium", "V1_03_difficult"],
    ),
    "tumvi": (["room1", "room3", "room5"], ["room2", "room4", "room6"]),
}
# SPEC.md section 2, as published (strings: their digits set the tolerance).
SPEC_MEAN = ["0.01734", "0.02799", "0.07248", "9.2166", "-0.004154", "-3.2857"]
SPEC_STD = ["0.3047", "0.2667", "0.2077", "1.3101", "0.6130", "0.9021"]


def angle(qa, qb):
    """[K] rotation angle (rad) between rows of two [K, 4] wxyz quaternion arrays, sign-blind."""
    ra = Rotation.from_quat(np.asarray(qa, float), scalar_first=True)
    return (ra.inv() * Rotation.from_quat(np.asarray(qb, float), scalar_first=True)).magnitude()


# ------------------------------------------------------------------------------ real files


@pytest.fixture(scope="module")
def real(data_dir):
    """Every real sequence, by name, and the seconds it took to load all of them."""
    start = time.perf_counter()
    seqs = {p.stem: data.load_npz(p) for d in README_LENGTHS for p in sorted((data_dir / d).glob("*.npz"))}
    return seqs, time.perf_counter() - start


def test_all_real_sequences_load(real):
    seqs, seconds = real
    print(f"\nloaded all {len(seqs)} npz sequences in {seconds:.3f} s")
    assert seconds < 2.0
    for dataset, lengths in README_LENGTHS.items():
        for name, n in lengths.items():
            s = seqs[name]
            assert (s.name, s.dataset, s.n) == (name, dataset, n)
            assert s.t.dtype == np.float64 and s.gyro.dtype == s.acc.dtype == s.q_gt_wxyz.dtype == np.float32
            assert s.imu.shape == (n, 6) and s.gt_valid.dtype == bool
            nominal = data.registry()[dataset]["rate_hz"]
            assert s.rate_hz == pytest.approx(nominal, rel=2e-3)
    assert all(seqs[n].gt_valid.all() for n in README_LENGTHS["euroc"])
    assert all(0.8 < seqs[n].gt_valid.mean() < 1.0 for n in README_LENGTHS["tumvi"])  # mocap gaps


def test_registry_matches_readme():
    reg = data.registry()
    for dataset, (train, test) in README_SPLITS.items():
        assert data.split_names(dataset, "train") == train
        assert data.split_names(dataset, "test") == test
        assert reg[dataset]["samples"] == README_LENGTHS[dataset]
    with pytest.raises(ValueError, match="split"):
        data.split_names("euroc", "val")


def test_locate_and_load_splits(data_dir, tmp_path, monkeypatch):
    assert data.find_data_dir(data_dir, "euroc") == data_dir.resolve()
    # The dataset's own folder, as a new user points at it, stands for its parent (relative paths too).
    monkeypatch.chdir(data_dir / "tumvi")
    assert data.find_data_dir("../euroc", "euroc") == data_dir.resolve()
    assert data.find_data_dir("../euroc") == data_dir.resolve()
    with pytest.raises(data.DataNotFoundError, match="no tumvi/"):
        data.find_data_dir("../euroc", "tumvi")  # euroc's folder is no tumvi data
    monkeypatch.setenv("LGC_JAX_DATA", str(data_dir))
    monkeypatch.chdir(tmp_path)  # no ./data here
    assert data.find_data_dir(dataset="tumvi") == data_dir.resolve()
    seqs = data.load_sequences("tumvi", "test")
    assert [s.name for s in seqs] == README_SPLITS["tumvi"][1]
    assert [s.n for s in data.load_sequences("euroc", ["V1_02_medium"])] == [16701]
    with pytest.raises(ValueError, match="no sequence nope; it has MH_01_easy"):
        data.load_sequences("euroc", ["nope"])


def test_locate_error_names_the_download_command(tmp_path, monkeypatch):
    monkeypatch.delenv("LGC_JAX_DATA", raising=False)
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.chdir(tmp_path)
    with pytest.raises(FileNotFoundError) as e:
        data.find_data_dir(dataset="euroc")
    assert isinstance(e.value, data.DataNotFoundError)
    assert "python -m experiments.download --dataset euroc --dest data" in str(e.value)
    with pytest.raises(data.DataNotFoundError, match="explicit folder"):
        data.find_data_dir(tmp_path / "elsewhere", "euroc")
    (tmp_path / "data" / "euroc").mkdir(parents=True)
    (tmp_path / "data" / "euroc" / "x.npz").touch()
    assert data.find_data_dir(dataset="euroc") == (tmp_path / "data").resolve()


def test_npz_roundtrip_is_exact(real, tmp_path):
    s = real[0]["room4"]
    data.save_npz(s, tmp_path / "tumvi" / "room4.npz")
    r = data.load_npz(tmp_path / "tumvi" / "room4.npz")
    assert r.dataset == "tumvi" and r.name == "room4"
    for attr in ("t", "gyro", "acc", "q_gt_wxyz", "p_gt", "v_gt", "gt_valid"):
        np.testing.assert_array_equal(getattr(r, attr), getattr(s, attr))
    assert [p.name for p in (tmp_path / "tumvi").iterdir()] == ["room4.npz"]  # no temporary left


@pytest.mark.parametrize("name", ["MH_04_difficult", "room1"])
def test_asl_roundtrip_of_real_sequence(real, tmp_path, name):
    s = real[0][name]
    data.write_asl(s, tmp_path / name, s.dataset)
    r = data.read_asl(tmp_path / name / "mav0", s.dataset)
    assert r.name == name and r.n == s.n  # the first and last samples have ground truth
    assert np.abs(r.t - s.t).max() < 1e-6
    np.testing.assert_array_equal(r.gyro, s.gyro)
    np.testing.assert_array_equal(r.acc, s.acc)
    # Written ground-truth rows are the valid ones; only there is the value the measured one.
    m = s.gt_valid
    assert angle(r.q_gt_wxyz[m], s.q_gt_wxyz[m]).max() < 1e-6
    np.testing.assert_allclose(r.p_gt[m], (s.p_gt - s.p_gt[0])[m], atol=1e-6)
    assert r.gt_valid[m].all()  # a sample next to a gap may turn valid: a row lies within 10 ms
    if s.dataset == "euroc":
        assert r.gt_valid.all()
        np.testing.assert_allclose(r.v_gt, s.v_gt, atol=1e-6)


# --------------------------------------------------------------------------- small ASL folders

T0_NS = 1_403_636_579_758_555_392  # a EuRoC-like Unix time in ns


def rotation_at(t):
    """A smooth attitude history, rotation vectors [K, 3] -> scipy Rotation."""
    return Rotation.from_rotvec(np.stack([0.3 * np.sin(t), 0.2 * t, 0.1 * np.cos(2 * t)], axis=1))


def write_csv(path, header, ns, values, fmt="%.9g"):
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = [f"{n}," + ",".join(fmt % v for v in row) for n, row in zip(ns.tolist(), values.tolist())]
    path.write_text(",".join(header) + "\n" + "\n".join(rows) + "\n")


def small_asl(root, dataset="euroc", n_imu=400, imu_rate=200.0, gt_rate=100.0, gt_lead_s=0.0, gaps=()):
    """An ASL folder: IMU at imu_rate, ground truth at gt_rate starting gt_lead_s after the IMU
    (and 2.5 ms off its grid), with gt rows removed inside the time intervals ``gaps`` (s)."""
    imu_ns = T0_NS + np.round(np.arange(n_imu) * 1e9 / imu_rate).astype(np.int64)
    rng = np.random.default_rng(0)
    write_csv(root / "mav0/imu0/data.csv", readers.IMU_HEADER, imu_ns, rng.normal(size=(n_imu, 6)))
    span = (imu_ns[-1] - imu_ns[0]) * 1e-9
    tg = np.arange(gt_lead_s + 0.0025, span + 0.02, 1.0 / gt_rate)
    for a, b in gaps:
        tg = tg[(tg < a) | (tg > b)]
    q = rotation_at(tg).as_quat(scalar_first=True)
    q[1::2] *= -1  # the same attitudes with alternating signs: the reader must not care
    p = np.stack([tg, 2 * tg, -tg], 1)  # constant velocity (1, 2, -1) m/s
    cols = [p, q] if dataset == "tumvi" else [p, q, np.tile([1.0, 2.0, -1.0], (len(tg), 1)), np.zeros((len(tg), 6))]
    gt_ns = T0_NS + np.round(tg * 1e9).astype(np.int64)
    write_csv(root / data.registry()[dataset]["gt_csv"], readers.GT_HEADER[dataset], gt_ns, np.concatenate(cols, 1))
    return root


def test_asl_reader_synchronises_and_interpolates(tmp_path):
    root = small_asl(tmp_path / "tumvi_case", "tumvi", gt_lead_s=0.1, gaps=[(1.0, 1.2)])
    s = data.read_asl(root, "tumvi")
    assert s.name == "tumvi_case" and s.dataset == "tumvi"
    t = s.t - T0_NS * 1e-9
    assert t[0] >= 0.1 and s.n < 400  # IMU before the first ground truth dropped
    # Slerp between the 100 Hz samples, checked against scipy's slerp of the same attitudes.
    tg = np.arange(0.1025, 2.02, 0.01)
    tg = tg[(tg < 1.0) | (tg > 1.2)]
    expected = Slerp(tg, rotation_at(tg))(t).as_quat(scalar_first=True)
    assert angle(s.q_gt_wxyz, expected).max() < 1e-6
    assert (np.sum(s.q_gt_wxyz[1:] * s.q_gt_wxyz[:-1], 1) > 0).all()  # sign-continuous
    np.testing.assert_allclose(s.p_gt, np.stack([t - t[0], 2 * (t - t[0]), -(t - t[0])], 1), atol=1e-6)
    np.testing.assert_allclose(s.v_gt, np.tile([1.0, 2.0, -1.0], (s.n, 1)), atol=1e-4)  # finite diff.
    # Invalid exactly where the nearest ground truth is more than 10 ms away.
    nearest = np.abs(t[:, None] - tg[None, :]).min(axis=1)
    np.testing.assert_array_equal(s.gt_valid, nearest <= 0.010 + 1e-9)
    assert (~s.gt_valid).sum() > 30


def test_asl_reader_euroc_velocity_and_spreadsheet_timestamps(tmp_path):
    root = small_asl(tmp_path / "MH_01_easy", "euroc")
    exact = data.read_asl(root, "euroc")
    assert exact.name == "MH_01_easy" and exact.gt_valid.all()
    np.testing.assert_allclose(exact.v_gt, np.tile([1.0, 2.0, -1.0], (exact.n, 1)), atol=1e-6)
    # Re-save the IMU csv as a spreadsheet does: timestamps with 15 significant digits in E
    # notation, a byte-order mark, CRLF line ends.
    imu_csv = root / "mav0/imu0/data.csv"
    lines = imu_csv.read_text().splitlines()
    lines[1:] = [f"{float(ln.split(',', 1)[0]):.14E},{ln.split(',', 1)[1]}" for ln in lines[1:]]
    assert "E+18" in lines[1]
    imu_csv.write_bytes(("\ufeff" + "\r\n".join(lines) + "\r\n").encode("utf-8"))
    resaved = data.read_asl(root, "euroc")
    assert resaved.n == exact.n and np.abs(resaved.t - exact.t).max() < 1e-5  # 10 us left
    np.testing.assert_array_equal(resaved.gyro, exact.gyro)


def _edit(path, line, new=None):
    """Replace (or with new=None delete) 1-based ``line`` of a text file."""
    lines = path.read_text().splitlines()
    if new is None:
        del lines[line - 1]
    else:
        lines[line - 1] = new(lines[line - 1]) if callable(new) else new
    path.write_text("\n".join(lines) + "\n")


def _set_field(col, value):
    return lambda ln: ",".join(value if i == col - 1 else f for i, f in enumerate(ln.split(",")))


IMU = "mav0/imu0/data.csv"
GT = "mav0/state_groundtruth_estimate0/data.csv"
BAD_ASL = {  # case: (file to edit, edit, exception, message pattern)
    "missing imu file": (IMU, lambda p: p.unlink(), data.DataNotFoundError, "imu0/data.csv: no such file"),
    "missing header": (IMU, lambda p: _edit(p, 1), data.DataError, "line 1: missing header"),
    "wrong header": (GT, lambda p: _edit(p, 1, lambda ln: ln.replace("q_RS_x", "qx")), data.DataError,
                     r"line 1, column 6: header 'qx \[\]', expected 'q_RS_x \[\]'"),
    "non-numeric field": (IMU, lambda p: _edit(p, 5, _set_field(3, "abc")), data.DataError,
                          r"imu0/data.csv: line 5, column 3 \(w_RS_S_y\): 'abc'"),
    "nan field": (GT, lambda p: _edit(p, 7, _set_field(2, "nan")), data.DataError,
                  r"data.csv: line 7, column 2 \(p_RS_R_x\): 'nan' is not a finite number"),
    "bad timestamp": (IMU, lambda p: _edit(p, 4, _set_field(1, "12:00")), data.DataError,
                      r"line 4, column 1 \(timestamp\): '12:00'"),
    "missing field": (IMU, lambda p: _edit(p, 9, lambda ln: ln.rsplit(",", 1)[0]), data.DataError,
                      "line 9: 6 fields, the header has 7"),
    "timestamps not increasing": (IMU, lambda p: _edit(p, 10, lambda ln: _edit_ts(ln, -10_000_000)),
                                  data.DataError, "line 10: timestamp .* does not increase"),
    "no overlap": (GT, lambda p: _shift_all(p, 10**12), data.DataError, "do not overlap"),
    "zero-norm quaternion": (GT, lambda p: _edit(p, 6, lambda ln: _zero_q(ln)), data.DataError,
                             r"line 6, columns 5-8 \(q_RS_w..q_RS_z\): zero-norm quaternion"),
}  # fmt: skip


def _edit_ts(ln, delta):
    ts, rest = ln.split(",", 1)
    return f"{int(ts) + delta},{rest}"


def _shift_all(path, delta):
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines[:1] + [_edit_ts(ln, delta) for ln in lines[1:]]) + "\n")


def _zero_q(ln):
    f = ln.split(",")
    return ",".join(f[:4] + ["0"] * 4 + f[8:])


@pytest.mark.parametrize("case", sorted(BAD_ASL))
def test_asl_bad_input(tmp_path, case):
    rel, edit, exc, pattern = BAD_ASL[case]
    root = small_asl(tmp_path / "seq")
    edit(root / rel)
    with pytest.raises(exc, match=pattern) as e:
        data.read_asl(root, "euroc")
    assert str(root / rel) in str(e.value) or case == "no overlap"
    if case == "no overlap":
        assert str(root / IMU) in str(e.value) and str(root / GT) in str(e.value)


def test_asl_bad_rate_and_folder(tmp_path):
    root = small_asl(tmp_path / "slow", imu_rate=100.0, gt_rate=50.0)
    with pytest.raises(data.DataError, match=r"imu0/data.csv: sample rate 100.00 Hz is far from the 200.0 Hz"):
        data.read_asl(root, "euroc")
    assert data.read_asl(small_asl(tmp_path / "tumvi_rate", "tumvi", imu_rate=199.4), "tumvi").n > 0
    with pytest.raises(data.DataNotFoundError, match="nowhere: no such folder"):
        data.read_asl(tmp_path / "nowhere", "euroc")
    with pytest.raises(data.DataNotFoundError, match="no mav0/ folder"):
        data.read_asl(tmp_path, "euroc")


def _npz_arrays(n=50):
    t = 1.5e9 + np.arange(n) * 0.005
    q = np.tile([1.0, 0, 0, 0], (n, 1)).astype(np.float32)
    z = np.zeros((n, 3), np.float32)
    return {"t": t, "gyro": z, "acc": z, "q_gt": q, "p_gt": z, "v_gt": z, "gt_valid": np.ones(n, bool)}


def _with(key, fn):
    def make():
        a = _npz_arrays()
        a[key] = fn(a[key]) if key in a else None
        return {k: v for k, v in a.items() if v is not None}

    return make


BAD_NPZ = {
    "missing key": (_with("v_gt", lambda v: None), r"missing key\(s\) \['v_gt'\]"),
    "wrong shape": (_with("gyro", lambda g: g[:, :2]), r"'gyro' has shape \(50, 2\), expected \(50, 3\)"),
    "nan": (_with("acc", lambda a: np.where(np.arange(50)[:, None] == 7, np.nan, a)), "'acc' is not finite .* 7"),
    "not increasing": (_with("t", lambda t: t[::-1].copy()), "'t' does not increase at sample 1"),
    "zero quaternion": (_with("q_gt", lambda q: np.where(np.arange(50)[:, None] == 3, 0, q)),
                        "'q_gt' at sample 3 has norm 0"),
    "bool mask": (_with("gt_valid", lambda v: v.astype(np.float32)), "'gt_valid' has dtype float32"),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(BAD_NPZ))
def test_npz_bad_input(tmp_path, case):
    make, pattern = BAD_NPZ[case]
    path = tmp_path / f"{case.replace(' ', '_')}.npz"
    np.savez(path, **make())
    with pytest.raises(data.DataError, match=pattern) as e:
        data.load_npz(path)
    assert str(path) in str(e.value)


def test_npz_not_a_file(tmp_path):
    with pytest.raises(data.DataNotFoundError, match="x.npz: no such file"):
        data.load_npz(tmp_path / "x.npz")
    (tmp_path / "junk.npz").write_text("not a zip")
    with pytest.raises(data.DataError, match="junk.npz: not a readable npz"):
        data.load_npz(tmp_path / "junk.npz")


def test_sequence_properties():
    a = _npz_arrays()
    s = make_sequence("x", "custom", "test", **{("q_gt_wxyz" if k == "q_gt" else k): v for k, v in a.items()})
    assert len(s) == s.n == 50 and s.dt_s == pytest.approx(0.005, rel=1e-4) and s.rate_hz == pytest.approx(200, rel=1e-4)
    assert s.imu.shape == (50, 6) and s.imu.dtype == np.float32
    part = s.slice(10, 20)
    assert part.n == 10 and part.t[0] == s.t[10] and part.name == "x"
    with pytest.raises(AttributeError):
        s.name = "y"  # frozen


# -------------------------------------------------------------------------- training inputs


@pytest.fixture(scope="module")
def euroc_train(real):
    return [real[0][n] for n in README_SPLITS["euroc"][0]]


def test_normalisation_matches_published_factors(euroc_train):
    mean, std = data.normalisation(euroc_train)
    assert mean.dtype == std.dtype == np.float64 and mean.shape == std.shape == (6,)
    for got, published in zip(np.concatenate([mean, std]), SPEC_MEAN + SPEC_STD):
        decimals = len(published.split(".")[1])
        half_unit = 0.5 * 10.0**-decimals  # the rounding the publication applied
        print(f"{published:>10} measured {got:.7f} diff {got - float(published):+.2e} (<= {half_unit:.0e})")
        assert abs(got - float(published)) <= half_unit


@pytest.fixture(scope="module")
def train_draw(euroc_train):
    source = data.train_source(euroc_train)
    sample = jax.jit(data.sample_train_batch, static_argnames=("window", "max_offset"))
    keys = jax.random.split(jax.random.key(0), 2)
    return source, keys, [jax.tree.map(np.asarray, sample(source, k)) for k in keys]


def test_train_windows(euroc_train, train_draw):
    source, keys, batches = train_draw
    assert source.imu.shape == (6, 16033, 6) and source.dt.shape == (6, 16032)
    b = batches[0]
    assert b.imu.shape == (6, 16000, 6) and b.dt.shape == (6, 16000)
    assert b.q_gt_wxyz.shape == (6, 16001, 4) and b.valid.shape == (6, 16001)
    assert (b.imu.dtype, b.dt.dtype, b.q_gt_wxyz.dtype, b.valid.dtype) == (
        jnp.float32, jnp.float32, jnp.float32, jnp.bool_
    )
    offsets = [np.asarray(data.train_offsets(k, 6)) for k in keys]
    assert not np.array_equal(*offsets)
    for o_all, batch in zip(offsets, batches):
        for i, (seq, o) in enumerate(zip(euroc_train, o_all)):
            assert 0 <= o < 32
            np.testing.assert_array_equal(batch.imu[i], seq.imu[o : o + 16000])
            np.testing.assert_array_equal(batch.q_gt_wxyz[i], seq.q_gt_wxyz[o : o + 16001])
            np.testing.assert_array_equal(batch.dt[i], np.diff(seq.t[o : o + 16001]).astype(np.float32))
    many = np.asarray(data.train_offsets(jax.random.key(1), 10_000))
    assert many.min() == 0 and many.max() == 31 and np.bincount(many).min() > 200


def test_train_source_rejects_short_sequences(real):
    with pytest.raises(ValueError, match=r"shorter than .* 16033: room1 \(100\)"):
        data.train_source([real[0]["room1"].slice(0, 100)])


def test_augment_statistics():
    imu = jnp.zeros((64, 2000, 6), jnp.float32)
    out = data.augment(jax.random.key(3), imu)
    np.testing.assert_array_equal(out, data.augment(jax.random.key(3), imu))  # pure
    assert not np.array_equal(out, data.augment(jax.random.key(4), imu))
    out = np.asarray(out, np.float64)
    bias = out.mean(axis=1)  # [64, 6]: per-window constant + noise / sqrt(2000)
    noise = out - bias[:, None, :]
    np.testing.assert_allclose(noise.std(axis=(0, 1)), [8e-5] * 3 + [1e-3] * 3, rtol=0.02)
    assert np.abs(bias).max() < 1e-3 + 1e-4 and np.abs(bias).max() > 0.9e-3
    np.testing.assert_allclose(bias.std(), 1e-3 / np.sqrt(3), rtol=0.1)  # uniform on [-b, b]
    assert abs(bias.mean()) < 1e-4


def test_validation_batch_masks_padding(euroc_train):
    b = jax.tree.map(np.asarray, data.validation_batch(euroc_train))  # index on host, not jax
    ranges = data.validation_ranges(euroc_train)
    lengths = [m for _, m in ranges]
    assert all(start == 16032 and m % 32 == 0 for start, m in ranges)
    assert lengths == [((s.n - 16033) // 32) * 32 for s in euroc_train]
    n = max(lengths)
    assert b.imu.shape == (6, n, 6) and b.dt.shape == (6, n) and b.q_gt_wxyz.shape == (6, n + 1, 4)
    for i, (s, m) in enumerate(zip(euroc_train, lengths)):
        assert 16032 + m < s.n  # ground truth exists at the end sample
        np.testing.assert_array_equal(b.imu[i, :m], s.imu[16032 : 16032 + m])
        np.testing.assert_array_equal(b.q_gt_wxyz[i, : m + 1], s.q_gt_wxyz[16032 : 16032 + m + 1])
        assert b.valid[i, : m + 1].all() and not b.valid[i, m + 1 :].any()
        assert (b.dt[i, :m] > 0).all() and (b.dt[i, m:] == 0).all()
        np.testing.assert_array_equal(b.imu[i, m:], np.broadcast_to(s.imu[16032 + m - 1], (n - m, 6)))
    assert min(lengths) < n  # the padding was exercised


def test_test_batch(real):
    s = real[0]["MH_02_easy"]
    b = jax.tree.map(np.asarray, data.test_batch(s))
    assert b.imu.shape == (1, 29984, 6) and b.q_gt_wxyz.shape == (1, 29985, 4)
    np.testing.assert_array_equal(b.valid[0], s.gt_valid[:29985])
    np.testing.assert_allclose(b.dt[0], 0.005, atol=1e-6)
    room = real[0]["room2"]
    assert not np.asarray(data.test_batch(room).valid).all()  # TUM-VI gaps reach the mask


def test_public_api_names():
    for name in ("Sequence", "load_npz", "save_npz", "read_asl", "write_asl", "find_data_dir", "load_sequences",
                 "normalisation", "Batch", "TrainSource", "train_source", "sample_train_batch", "augment",
                 "validation_batch", "test_batch", "DataError", "DataNotFoundError"):  # fmt: skip
        assert hasattr(data, name), name
    assert issubclass(data.DataError, ValueError) and issubclass(data.DataNotFoundError, FileNotFoundError)
    assert windows.test_batch.__test__ is False  # pytest must not collect it where imported
