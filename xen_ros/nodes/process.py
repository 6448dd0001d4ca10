"""Process supervision of a xen node process: die with the ``xen run`` that started it, spin until a signal.

Every node module's ``main`` arms :func:`die_with_parent` first (before anything heavy) and then runs its node
with :func:`spin_node`, which turns SIGTERM into a clean shutdown and a configuration error into exit status 2
(the launcher never restarts that).
"""
from __future__ import annotations

import ctypes
import os
import signal
import sys
from typing import Callable

import rclpy
import rclpy.executors
from rclpy.node import Node

from xen_core.errors import XenError


def die_with_parent(sig: int = signal.SIGTERM) -> bool:
    """Ask the kernel to send ``sig`` to this process when the ``xen run`` that started it dies.

    ``prctl(PR_SET_PDEATHSIG)`` through ctypes (Linux), only when ``XEN_PARENT_PID`` (set by the launcher)
    names the parent; if the parent is already gone (it died before the call), the signal is sent at once.
    Returns True when the signal is armed.
    """
    want = os.environ.get("XEN_PARENT_PID")
    if not want or not want.isdigit():
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(1, int(sig), 0, 0, 0) != 0:  # PR_SET_PDEATHSIG = 1
            return False
    except (OSError, AttributeError):
        return False
    if os.getppid() != int(want):  # the launcher died before prctl: act as if the signal had come
        os.kill(os.getpid(), sig)
    return True


def spin_node(factory: Callable[[], Node], name: str, args: list[str] | None = None) -> int:
    """``rclpy.init``, build the node, spin until Ctrl-C / SIGTERM, shut down cleanly. Returns an exit status."""
    die_with_parent()  # (again: idempotent) every node of `xen run` dies with it
    rclpy.init(args=args)
    node = None
    try:
        signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
        node = factory()
        rclpy.spin(node)
    except KeyboardInterrupt:
        pass
    except XenError as e:
        print(f"{name}: error: {e}", file=sys.stderr)
        return 2
    except rclpy.executors.ExternalShutdownException:
        pass
    finally:
        if node is not None:
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    return 0
