"""ROS bags in and out, with the ``rosbags`` package (the optional ``ros`` extra: ``pip install 'lgc_jax[ros]'``).

* ROS 1: a ``.bag`` file. ROS 2: the bag's folder (``metadata.yaml`` beside a ``.db3`` or ``.mcap``).
* ``read_imu``: the ``sensor_msgs/Imu`` messages of one topic as an ``ImuLog``, time from ``header.stamp``.
* ``write_corrected``: a copy of the bag, in the same format, in which every other topic and message is the
  same bytes and the IMU messages carry the corrected ``angular_velocity`` (or, with ``as_topic``, a new
  topic beside the unchanged one), same header stamps and bag times.
* ``read_poses``: a pose topic (TransformStamped, PoseStamped, Odometry...) as times, positions, quaternions,
  for the dataset converter.

Every failure is a ``DataError`` whose message names the bag and the topic.
"""

from __future__ import annotations

import contextlib
import dataclasses
import pathlib
import shutil

import numpy as np
import yaml

from lgc_jax.data.imu_log import ImuLog
from lgc_jax.data.sequence import DataError

IMU_TYPE = "sensor_msgs/msg/Imu"
TIME_HEADER = "header.stamp [ns]"
_EXTRA = "pip install 'lgc_jax[ros]'"


def is_bag(path) -> bool:
    """A ROS 1 ``.bag`` file, or a folder holding a ROS 2 bag's ``metadata.yaml``."""
    path = pathlib.Path(path)
    return path.suffix == ".bag" or (path.is_dir() and (path / "metadata.yaml").is_file())


def _rosbags(path):
    """The rosbags modules; a DataError naming the extra when the package is missing."""
    try:
        from rosbags import highlevel, rosbag1, rosbag2, serde
    except ImportError:
        raise DataError(f"{path}: reading ROS bags needs the rosbags package: {_EXTRA}") from None
    return highlevel, rosbag1, rosbag2, serde


@contextlib.contextmanager
def _reader(path):
    """An open ``AnyReader``; whatever rosbags raises while it is read (a truncated bag, a bad message) comes
    out as a DataError naming the bag."""
    highlevel, rosbag1, rosbag2, serde = _rosbags(path)
    errors = (highlevel.AnyReaderError, rosbag1.ReaderError, rosbag2.ReaderError, serde.SerdeError, EOFError)
    try:
        with highlevel.AnyReader([pathlib.Path(path)]) as reader:
            yield reader
    except errors as e:
        raise DataError(f"{path}: not a readable ROS bag ({e or type(e).__name__})") from None


def _imu_connections(reader, path, topic: str | None):
    """The connections of the IMU topic: ``topic``, or the bag's only ``sensor_msgs/Imu`` topic."""
    imus = sorted({c.topic for c in reader.connections if c.msgtype == IMU_TYPE})
    if topic is None:
        if len(imus) != 1:
            found = f"{len(imus)} sensor_msgs/Imu topics, {', '.join(imus)}; name one with --topic" if imus else (
                f"no sensor_msgs/Imu topic (topics: {', '.join(sorted({c.topic for c in reader.connections})) or 'none'})"
            )  # fmt: skip
            raise DataError(f"{path}: {found}")
        topic = imus[0]
    elif topic not in imus:
        raise DataError(f"{path}: no sensor_msgs/Imu topic {topic!r}; its IMU topics: {', '.join(imus) or 'none'}")
    return topic, [c for c in reader.connections if c.topic == topic]


def _ns(stamp) -> int:
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def _xyz(v) -> tuple[float, float, float]:
    return v.x, v.y, v.z


def _increasing(ns_N: np.ndarray, label: str, what: str) -> None:
    steps = np.diff(ns_N)
    if len(ns_N) < 2:
        raise DataError(f"{label}: {len(ns_N)} message(s); a log needs at least 2")
    if (steps <= 0).any():
        i = int(np.argmax(steps <= 0)) + 1
        raise DataError(f"{label}: message {i}: {what} {ns_N[i]} ns does not increase (previous {ns_N[i - 1]})")


def read_imu(path, topic: str | None = None) -> tuple[ImuLog, str]:
    """(the log, its topic) of the IMU topic ``topic`` (default: the bag's only one); ``header.stamp`` must
    increase from message to message."""
    with _reader(path) as reader:
        topic, connections = _imu_connections(reader, path, topic)
        rows = []
        for conn, _, raw in reader.messages(connections=connections):
            msg = reader.deserialize(raw, conn.msgtype)
            rows.append((_ns(msg.header.stamp), *_xyz(msg.angular_velocity), *_xyz(msg.linear_acceleration)))
    label = f"{path} topic {topic}"
    ns = np.array([r[0] for r in rows], np.int64)
    _increasing(ns, label, "header.stamp")
    imu = np.array([r[1:] for r in rows], np.float64).reshape(-1, 6)
    how = f"ROS bag topic {topic} (sensor_msgs/Imu): time from header.stamp in ns"
    return ImuLog(label, ns / 1e9, imu.astype(np.float32), ns.astype(str), TIME_HEADER, how), topic


def _storage(path: pathlib.Path) -> str:
    """'sqlite3' or 'mcap', from a ROS 2 bag's metadata.yaml."""
    meta = yaml.safe_load((path / "metadata.yaml").read_text())
    return meta["rosbag2_bagfile_information"]["storage_identifier"]


def _writer(src: pathlib.Path, dst: pathlib.Path, is2: bool):
    _, rosbag1, rosbag2, _ = _rosbags(src)
    if not is2:
        return rosbag1.Writer(dst)
    plugin = {"sqlite3": rosbag2.StoragePlugin.SQLITE3, "mcap": rosbag2.StoragePlugin.MCAP}[_storage(src)]
    return rosbag2.Writer(dst, version=8, storage_plugin=plugin)  # 8: the oldest rosbags writes, read by Humble on


def _add_connection(writer, conn, topic: str, is2: bool):
    """The connection ``conn`` of the source bag, as ``topic`` in the output: same type, definition, hash and
    ROS 1 caller id / ROS 2 QoS, so players and subscribers see what they saw."""
    msgdef = conn.msgdef.data if conn.msgdef else None
    if is2:
        return writer.add_connection(
            topic, conn.msgtype, msgdef=msgdef, rihs01=conn.digest or None,
            serialization_format=conn.ext.serialization_format, offered_qos_profiles=conn.ext.offered_qos_profiles,
        )  # fmt: skip
    return writer.add_connection(
        topic, conn.msgtype, msgdef=msgdef, md5sum=conn.digest, callerid=conn.ext.callerid, latching=conn.ext.latching
    )


def _remove(path: pathlib.Path) -> None:
    if path.is_dir():
        shutil.rmtree(path)
    elif path.exists():
        path.unlink()


def check_output(src, dst) -> None:
    """Refuses an output that exists (a bag, a folder in ROS 2, is not overwritten), and a ROS 1 output not
    named ``.bag`` (ROS 1 tools, rosbags included, tell the format by that suffix)."""
    if pathlib.Path(dst).exists():
        raise FileExistsError(f"{dst}: exists; remove it or choose another --out (a bag is not overwritten)")
    if pathlib.Path(src).suffix == ".bag" and pathlib.Path(dst).suffix != ".bag":
        raise DataError(f"{dst}: the copy of a ROS 1 bag must end in .bag")


def write_corrected(src, dst, topic: str, log: ImuLog, rates_Nx3, as_topic: str | None = None) -> None:
    """Writes ``dst``: ``src`` with ``topic``'s angular_velocity replaced by ``rates_Nx3`` (the rows of ``log``,
    from ``read_imu``, matched by header stamp), or with those messages added as ``as_topic``. Written in a
    hidden folder beside ``dst`` and moved at the end, so a failure leaves nothing."""
    src, dst = pathlib.Path(src), pathlib.Path(dst)
    check_output(src, dst)
    rates_Nx3 = np.asarray(rates_Nx3, np.float64)
    row_of = {int(ns): r for r, ns in enumerate(log.time_text.astype(np.int64))}
    part = dst.parent / f".{dst.name}.partial"
    _remove(part)  # left by a killed run
    try:
        with _reader(src) as reader:
            _, connections = _imu_connections(reader, src, topic)
            imu_ids = {c.id for c in connections}
            vector3 = reader.typestore.types["geometry_msgs/msg/Vector3"]
            serialize = reader.typestore.serialize_cdr if reader.is2 else reader.typestore.serialize_ros1

            def corrected(raw, msgtype: str) -> bytes:
                msg = reader.deserialize(raw, msgtype)
                x, y, z = rates_Nx3[row_of[_ns(msg.header.stamp)]]
                msg = dataclasses.replace(msg, angular_velocity=vector3(x=float(x), y=float(y), z=float(z)))
                return bytes(serialize(msg, msgtype))

            part.mkdir(parents=True)
            with _writer(src, part / dst.name, reader.is2) as writer:
                out = {c.id: _add_connection(writer, c, c.topic, reader.is2) for c in reader.connections}
                beside = {c.id: _add_connection(writer, c, as_topic, reader.is2) for c in connections} if as_topic else {}
                for conn, timestamp, raw in reader.messages():
                    if conn.id not in imu_ids:
                        writer.write(out[conn.id], timestamp, raw)
                    elif as_topic:
                        writer.write(out[conn.id], timestamp, raw)
                        writer.write(beside[conn.id], timestamp, corrected(raw, conn.msgtype))
                    else:
                        writer.write(out[conn.id], timestamp, corrected(raw, conn.msgtype))
        (part / dst.name).rename(dst)
    finally:
        _remove(part)


# Ground-truth message types -> (position, orientation) of a message. geometry_msgs/PointStamped (EuRoC's
# /leica/position in the Machine Hall bags) has no attitude, so it cannot give the npz's q_gt.
POSE_TYPES = {
    "geometry_msgs/msg/TransformStamped": lambda m: (m.transform.translation, m.transform.rotation),
    "geometry_msgs/msg/PoseStamped": lambda m: (m.pose.position, m.pose.orientation),
    "geometry_msgs/msg/PoseWithCovarianceStamped": lambda m: (m.pose.pose.position, m.pose.pose.orientation),
    "nav_msgs/msg/Odometry": lambda m: (m.pose.pose.position, m.pose.pose.orientation),
}


def read_sequence(path, dataset: str, name: str, imu_topic: str | None = None, pose_topic: str | None = None, **sync):
    """The :class:`~lgc_jax.data.Sequence` of a bag: its IMU topic, and as ground truth the pose topic
    ``pose_topic`` or its only one (``POSE_TYPES``; e.g. EuRoC's Vicon ``/vicon/firefly_sbx/firefly_sbx``)
    interpolated at the IMU stamps as the ASL reader does (``sync``: its ``rate``, ``max_gap_ns``), velocity from
    the positions. The pose is taken as the IMU's: no extrinsic is applied."""
    from lgc_jax.data.readers import synchronised, unit_quaternions

    log, imu_topic = read_imu(path, imu_topic)
    with _reader(path) as reader:
        poses = sorted({c.topic for c in reader.connections if c.msgtype in POSE_TYPES})
        if pose_topic is not None and pose_topic not in poses:
            raise DataError(f"{path}: no pose topic {pose_topic!r} (one of {', '.join(POSE_TYPES)}); its pose topics: {', '.join(poses) or 'none'}")
        if pose_topic is None and len(poses) != 1:
            found = ", ".join(f"{c.topic} ({c.msgtype})" for c in reader.connections if c.topic != imu_topic)
            raise DataError(
                f"{path}: {len(poses)} ground-truth pose topics (one of {', '.join(POSE_TYPES)}) where one is "
                f"needed; its other topics: {found or 'none'}. EuRoC's Machine Hall bags hold only the Leica "
                "position (no attitude): convert their ASL zip instead"
            )
        pose_topic = pose_topic or poses[0]
        rows = []
        for conn, _, raw in reader.messages(connections=[c for c in reader.connections if c.topic == pose_topic]):
            msg = reader.deserialize(raw, conn.msgtype)
            p, q = POSE_TYPES[conn.msgtype](msg)
            rows.append((_ns(msg.header.stamp), p.x, p.y, p.z, q.w, q.x, q.y, q.z))
    label = f"{path} topic {pose_topic}"
    gt_ns = np.array([r[0] for r in rows], np.int64)
    _increasing(gt_ns, label, "header.stamp")
    gt = np.array([r[1:] for r in rows], np.float64).reshape(-1, 7)
    q = unit_quaternions(gt[:, 3:], lambda r: f"{label}: message {r}")
    imu_ns = log.time_text.astype(np.int64)
    return synchronised(name, dataset, (log.source, label), imu_ns, log.imu_Nx6, gt_ns, gt[:, :3], q, **sync)
