"""ROS bags written with rosbags' own writers from a Sequence: its IMU samples, an unrelated topic and (``pose``)
a Vicon-like pose topic (the bag tests and the dataset-folder tests read them)."""

import numpy as np
from rosbags import rosbag1, rosbag2
from rosbags.typesys import Stores, get_typestore

CHATTER_EVERY = 97  # the unrelated topic: a std_msgs/String every 97 IMU samples, at bag times between them


def _messages(ts, seq, pose: bool):
    """(topic, bag time ns, message) of the IMU samples, the chatter and (``pose``) a TransformStamped each 4th."""
    T = ts.types
    header_fields = T["std_msgs/msg/Header"].__dataclass_fields__
    ns = np.round(seq.t * 1e9).astype(np.int64)

    def header(i, frame):
        stamp = T["builtin_interfaces/msg/Time"](sec=int(ns[i] // 10**9), nanosec=int(ns[i] % 10**9))
        return T["std_msgs/msg/Header"](stamp=stamp, frame_id=frame, **({"seq": i} if "seq" in header_fields else {}))

    vec = lambda a: T["geometry_msgs/msg/Vector3"](x=float(a[0]), y=float(a[1]), z=float(a[2]))
    quat = lambda q: T["geometry_msgs/msg/Quaternion"](w=float(q[0]), x=float(q[1]), y=float(q[2]), z=float(q[3]))
    cov = np.arange(9, dtype=np.float64) * 1e-4
    for i in range(seq.n):
        yield "/imu0", int(ns[i]) + 3000, T["sensor_msgs/msg/Imu"](
            header=header(i, "imu4"), orientation=quat((1, 0, 0, 0)), orientation_covariance=-cov,
            angular_velocity=vec(seq.gyro[i]), angular_velocity_covariance=cov,
            linear_acceleration=vec(seq.acc[i]), linear_acceleration_covariance=2 * cov,
        )  # fmt: skip
        if i % CHATTER_EVERY == 0:
            yield "/chatter", int(ns[i]) + 1000, T["std_msgs/msg/String"](data=f"message {i}")
        if pose and i % 4 == 0:
            transform = T["geometry_msgs/msg/Transform"](translation=vec(seq.p_gt[i]), rotation=quat(seq.q_gt_wxyz[i]))
            yield "/vicon/body", int(ns[i]) + 2000, T["geometry_msgs/msg/TransformStamped"](
                header=header(i, "world"), child_frame_id="body", transform=transform
            )


def write_bag(path, seq, kind: str, imu: bool = True, pose: bool = False):
    """A bag of ``kind`` (ros1, sqlite3, mcap) at ``path`` written with rosbags' own writers."""
    types = {"/imu0": "sensor_msgs/msg/Imu", "/chatter": "std_msgs/msg/String", "/vicon/body": "geometry_msgs/msg/TransformStamped"}
    if kind == "ros1":
        ts, writer, serialize = get_typestore(Stores.ROS1_NOETIC), rosbag1.Writer(path), "serialize_ros1"
    else:
        plugin = rosbag2.StoragePlugin.SQLITE3 if kind == "sqlite3" else rosbag2.StoragePlugin.MCAP
        ts, writer, serialize = get_typestore(Stores.ROS2_HUMBLE), rosbag2.Writer(path, version=8, storage_plugin=plugin), "serialize_cdr"
    with writer:
        wanted = [t for t in types if (t != "/imu0" or imu) and (t != "/vicon/body" or pose)]
        conns = {topic: writer.add_connection(topic, types[topic], typestore=ts) for topic in wanted}
        for topic, t, msg in _messages(ts, seq, pose):
            if topic in conns:
                writer.write(conns[topic], t, bytes(getattr(ts, serialize)(msg, types[topic])))
    return path
