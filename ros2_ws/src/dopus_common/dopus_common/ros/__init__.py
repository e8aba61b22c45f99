"""rclpy glue shared by every DopUS node: parameters, images, QoS, poses, stamps, drops, diagnostics.

Nodes stay thin by using only these helpers:

- ``declare_config(node, CfgClass) -> CfgClass``: declares one ROS parameter per dataclass field
  (description and validated range from ``dopus_common.config.param``) and returns the validated config.
- ``image_to_array(msg, encodings=("mono8",), shape=None)`` / ``array_to_image(arr, encoding, header)``:
  ``sensor_msgs/Image`` <-> NumPy with encoding, step and size checks (``ImageError`` on mismatch).
- ``DropCounter(node)``: ``drops.drop("kind", "detail")`` logs one clear line and counts; ``drops.counts``.
- ``Diagnostics(node, name, values_fn)``: publishes ``/diagnostics`` at 1 Hz from a callable.
- ``qos`` profiles: ``QOS_FRAMES``, ``QOS_STREAM``, ``QOS_STATE``, ``QOS_EVENTS``, ``QOS_CLOCK``.
- ``pose_to_arrays(pose) -> (position, rotation)``, ``arrays_to_pose(position, rotation) -> Pose``.
- ``stamp_to_sec(stamp)``, ``sec_to_stamp(t)``, ``stamp_key(stamp) -> int`` (nanoseconds, for matching).
- ``run_node(factory, args=None) -> int``: init, spin, clean shutdown on Ctrl-C/SIGTERM, config errors
  reported in one line; use as each node module's ``main``.
- ``executors_for(nodes)`` / ``spin_nodes(nodes)``: each node on the executor it asks for (a class with
  ``SINGLE_THREADED_EXECUTOR = True`` gets a SingleThreadedExecutor of its own), for processes that host
  several nodes.
"""

from __future__ import annotations

import ctypes
import dataclasses
import importlib.util
import sys
import threading
from collections import Counter
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import Pose
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.context import Context
from rclpy.executors import Executor, ExternalShutdownException, MultiThreadedExecutor, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.utilities import get_default_context
from sensor_msgs.msg import Image
from std_msgs.msg import Header

from dopus_common.config import ConfigError, describe, validate
from dopus_common.topics import DIAGNOSTICS
from dopus_common.transforms import matrix_to_quat, quat_to_matrix

T = TypeVar("T")


def _preload_dopus_msgs() -> None:
    """Load dopus_msgs' typesupport libraries so a plain venv python finds them without LD_LIBRARY_PATH.

    The ROS typesupport dispatch dlopens them by bare name; an already-loaded library matches by soname.
    """
    spec = importlib.util.find_spec("dopus_msgs")
    if spec is None or not spec.submodule_search_locations:
        return
    lib_dir = Path(next(iter(spec.submodule_search_locations))).parents[2]
    for lib in sorted(lib_dir.glob("libdopus_msgs__*.so")):
        ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)


_preload_dopus_msgs()

# --- QoS ------------------------------------------------------------------------------------------
QOS_FRAMES = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=2, reliability=ReliabilityPolicy.RELIABLE)
QOS_STREAM = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=5, reliability=ReliabilityPolicy.BEST_EFFORT)
QOS_STATE = QoSProfile(
    history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
QOS_EVENTS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE)
QOS_CLOCK = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.BEST_EFFORT)

# --- parameters -----------------------------------------------------------------------------------
_INT_MAX = 2**62
_FLOAT_MAX = 1e300


def _descriptor(field: dataclasses.Field) -> ParameterDescriptor:
    meta = describe(field)
    text = meta["description"]
    if meta["choices"]:
        text += f" (one of {list(meta['choices'])})"
    desc = ParameterDescriptor(name=field.name, description=text)
    lo, hi = meta["lo"], meta["hi"]
    if lo is None and hi is None:
        return desc
    default = _default(field)
    sample = default[0] if isinstance(default, list) and default else default
    if isinstance(sample, bool):
        return desc
    if isinstance(sample, int):
        desc.integer_range = [IntegerRange(
            from_value=int(lo if lo is not None else -_INT_MAX), to_value=int(hi if hi is not None else _INT_MAX),
            step=0,
        )] if not isinstance(default, list) else []
    elif isinstance(sample, float):
        desc.floating_point_range = [FloatingPointRange(
            from_value=float(lo if lo is not None else -_FLOAT_MAX),
            to_value=float(hi if hi is not None else _FLOAT_MAX), step=0.0,
        )] if not isinstance(default, list) else []
    return desc


def _default(field: dataclasses.Field) -> Any:
    if field.default is not dataclasses.MISSING:
        return field.default
    return field.default_factory()  # type: ignore[misc]


def declare_config(node: Node, cls: type[T], prefix: str = "") -> T:
    """Declare one parameter per field of the dataclass ``cls`` and return the validated config.

    Raises ``ConfigError`` naming the parameter when a value is out of range or of the wrong type.
    """
    values: dict[str, Any] = {}
    for field in dataclasses.fields(cls):
        name = prefix + field.name
        default = _default(field)
        try:
            param = node.declare_parameter(name, default, _descriptor(field))
        except Exception as err:  # rclpy raises several types for a bad override
            raise ConfigError(f"parameter '{name}': {err}") from err
        value = param.value
        values[field.name] = list(value) if isinstance(default, list) else value
    return validate(cls(**values))


# --- images ---------------------------------------------------------------------------------------
ENCODINGS: dict[str, tuple[np.dtype, int]] = {
    "mono8": (np.dtype(np.uint8), 1),
    "bgr8": (np.dtype(np.uint8), 3),
    "rgb8": (np.dtype(np.uint8), 3),
    "mono16": (np.dtype(np.uint16), 1),
    "32FC1": (np.dtype(np.float32), 1),
}


class ImageError(ValueError):
    """A sensor_msgs/Image is malformed or not what the node expects."""


def image_to_array(
    msg: Image, encodings: Iterable[str] = ("mono8",), shape: tuple[int, int] | None = None
) -> np.ndarray:
    """View a ``sensor_msgs/Image`` as an (H, W) or (H, W, C) array after checking it.

    ``shape`` is the expected (height, width); ``encodings`` the accepted encodings.
    """
    allowed = tuple(encodings)
    if msg.encoding not in allowed:
        raise ImageError(f"encoding '{msg.encoding}' not accepted (expected {', '.join(allowed)})")
    dtype, channels = ENCODINGS[msg.encoding]
    if msg.height <= 0 or msg.width <= 0:
        raise ImageError(f"empty image {msg.width}x{msg.height}")
    if shape is not None and (msg.height, msg.width) != tuple(shape):
        raise ImageError(f"size {msg.width}x{msg.height} (w x h), expected {shape[1]}x{shape[0]}")
    row = msg.width * channels * dtype.itemsize
    if msg.step != row:
        raise ImageError(f"step {msg.step} != width*channels*itemsize = {row}")
    if len(msg.data) != msg.step * msg.height:
        raise ImageError(f"data has {len(msg.data)} bytes, expected step*height = {msg.step * msg.height}")
    arr = np.frombuffer(msg.data, dtype=dtype.newbyteorder(">" if msg.is_bigendian else "<"))
    arr = arr.reshape(msg.height, msg.width, channels) if channels > 1 else arr.reshape(msg.height, msg.width)
    return arr


def array_to_image(arr: np.ndarray, encoding: str, header: Header | None = None) -> Image:
    """Build a ``sensor_msgs/Image`` from an array (copied), checking it fits ``encoding``."""
    dtype, channels = ENCODINGS[encoding]
    arr = np.ascontiguousarray(arr, dtype=dtype)
    if (arr.ndim == 2 and channels != 1) or (arr.ndim == 3 and arr.shape[2] != channels) or arr.ndim not in (2, 3):
        raise ImageError(f"array of shape {arr.shape} does not fit encoding {encoding}")
    msg = Image()
    if header is not None:
        msg.header = header
    msg.height, msg.width = int(arr.shape[0]), int(arr.shape[1])
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = msg.width * channels * dtype.itemsize
    msg.data = arr.tobytes()
    return msg


# --- poses and stamps -----------------------------------------------------------------------------
def pose_to_arrays(pose: Pose) -> tuple[np.ndarray, np.ndarray]:
    """(position (3,), rotation (3, 3)) of a ``geometry_msgs/Pose``; raises ValueError on NaN."""
    p = np.array([pose.position.x, pose.position.y, pose.position.z])
    q = np.array([pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w])
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(q))) or np.linalg.norm(q) < 1e-9:
        raise ValueError("pose has a NaN/inf value or a zero quaternion")
    return p, quat_to_matrix(q)


def arrays_to_pose(position: np.ndarray, rotation: np.ndarray) -> Pose:
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = (float(v) for v in position)
    q = matrix_to_quat(rotation)
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = (float(v) for v in q)
    return pose


def stamp_to_sec(stamp: Time) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def sec_to_stamp(t: float) -> Time:
    ns = int(round(t * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def stamp_key(stamp: Time) -> int:
    """Nanoseconds of a stamp, for matching messages that share one."""
    return stamp.sec * 1_000_000_000 + stamp.nanosec


# --- bad input ------------------------------------------------------------------------------------
class DropCounter:
    """Count dropped inputs by kind and log one clear line for each (throttled to 1/s per kind)."""

    def __init__(self, node: Node) -> None:
        self._node = node
        self.counts: Counter[str] = Counter()

    def drop(self, kind: str, detail: str) -> None:
        self.counts[kind] += 1
        self._node.get_logger().warning(
            f"dropped {kind}: {detail} (dropped {self.counts[kind]} so far)",
            throttle_duration_sec=1.0,
        )

    @property
    def total(self) -> int:
        return sum(self.counts.values())


class Diagnostics:
    """Publish ``diagnostic_msgs/DiagnosticArray`` for one node every ``period_s`` from ``values_fn``."""

    def __init__(self, node: Node, name: str, values_fn: Callable[[], dict[str, Any]], period_s: float = 1.0,
                 warn_fn: Callable[[], str] | None = None) -> None:
        self._node = node
        self._name = name
        self._values_fn = values_fn
        self._warn_fn = warn_fn
        self._pub = node.create_publisher(DiagnosticArray, DIAGNOSTICS, QOS_EVENTS)
        self._timer = node.create_timer(period_s, self.publish)

    def publish(self) -> None:
        warning = self._warn_fn() if self._warn_fn else ""
        status = DiagnosticStatus(
            level=DiagnosticStatus.WARN if warning else DiagnosticStatus.OK,
            name=self._name, message=warning or "ok", hardware_id="dopus",
            values=[KeyValue(key=str(k), value=str(v)) for k, v in self._values_fn().items()],
        )
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = self._node.get_clock().now().to_msg()
        self._pub.publish(msg)


# --- running --------------------------------------------------------------------------------------
def log_even_after_shutdown(node: Node, text: str, level: str = "info") -> None:
    """Log through the node while its context lives, else to stderr: after Ctrl-C the context is gone
    and a log line could not reach /rosout (rcl would print an error instead of the line)."""
    if node.context.ok():
        getattr(node.get_logger(), level)(text)
    else:
        print(f"[{node.get_name()}] {text}", file=sys.stderr, flush=True)


def spin_until_shutdown(executor: Executor, context: Context | None = None) -> None:
    """Spin until the context ends: Ctrl-C, SIGTERM, or a node shutting the graph down.

    When the context is shut down from another thread the executor may fail to build its next wait
    set ("context is not valid"): that is the shutdown, not an error; anything else is re-raised."""
    try:
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:
        if (context or get_default_context()).ok():
            raise


def wants_single_thread(node: Node) -> bool:
    """Whether ``node`` runs on a SingleThreadedExecutor of its own (class attribute
    ``SINGLE_THREADED_EXECUTOR = True``): nodes whose callbacks are short and never wait on one another.

    A MultiThreadedExecutor hands every ready callback from its waiting thread to a pool thread; on this
    2-core VM that hand-off costs ~1 ms per message, paid again at every node on the way from a screen to a
    mask (``benchmarks/bench_segmentation.py --graph``, alternating runs: 26.2-29.6 ms screen to mask with
    one MultiThreadedExecutor per process, 24.0-26.9 ms so; docs/perception/README.md).
    """
    return bool(getattr(node, "SINGLE_THREADED_EXECUTOR", False))


def executors_for(nodes: Iterable[Node]) -> list[Executor]:
    """Executors for the nodes of one process, every node added to one of them: a SingleThreadedExecutor per
    node that asks for one (:func:`wants_single_thread`), one MultiThreadedExecutor for all the others —
    like rclcpp's isolated component container, where no node's callbacks wait behind another's."""
    executors: list[Executor] = []
    shared: MultiThreadedExecutor | None = None
    for node in nodes:
        if wants_single_thread(node):
            executor = SingleThreadedExecutor(context=node.context)
            executors.append(executor)
        else:
            if shared is None:
                shared = MultiThreadedExecutor(context=node.context)
                executors.append(shared)
            executor = shared
        executor.add_node(node)
    return executors


def spin_nodes(nodes: list[Node], context: Context | None = None) -> None:
    """Spin ``nodes`` on :func:`executors_for` until the context ends; this thread spins the first executor,
    a thread each the others. A callback that raises in any of them shuts the context down (the whole
    process stops, as with one executor) and is re-raised here. ``context``: default, the nodes' own."""
    if not nodes:
        raise ValueError("spin_nodes needs at least one node")
    context = context if context is not None else nodes[0].context
    executors = executors_for(nodes)
    failures: list[BaseException] = []

    def spin_or_stop(executor: Executor) -> None:
        try:
            spin_until_shutdown(executor, context)
        except BaseException as exc:  # noqa: BLE001 - handed to the main thread
            failures.append(exc)
            context.try_shutdown()

    threads = [threading.Thread(target=spin_or_stop, args=(ex,), name=f"executor-{i}", daemon=True)
               for i, ex in enumerate(executors[1:], start=1)]
    for thread in threads:
        thread.start()
    try:
        spin_until_shutdown(executors[0], context)
    finally:
        context.try_shutdown()
        for thread in threads:
            thread.join(timeout=5.0)
    if failures:
        raise failures[0]


def run_node(factory: Callable[[], Node], args: list[str] | None = None) -> int:
    """Entry point body for a node process.

    Returns the exit code: 0 on Ctrl-C/SIGTERM, 2 on a configuration error, else the node's own
    ``exit_code`` attribute when it ends itself by shutting its context down.
    """
    rclpy.init(args=args)
    node = None
    try:
        node = factory()
        spin_nodes([node])
    except ConfigError as err:
        print(f"[{getattr(factory, '__name__', 'node')}] configuration error: {err}", file=sys.stderr)
        return 2
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return int(getattr(node, "exit_code", 0) or 0)
