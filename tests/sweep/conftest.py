"""Fixtures of the sweep tests: ``procs`` (every process a test starts, killed by id at its end, even on
failure) and ``ray_head`` (a ``ray start --head`` on a loopback port)."""

import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sweep_helpers import Procs, free_port


@pytest.fixture
def procs():
    ps = Procs()
    try:
        yield ps
    finally:
        ps.kill_all()


@pytest.fixture
def ray_head(procs, tmp_path):
    """A Ray head on this machine's loopback (``ray start --head --block``), 2 CPUs; its address."""
    port = free_port()
    ray = Path(sys.executable).with_name("ray")
    p = procs.start([str(ray), "start", "--head", f"--port={port}", "--node-ip-address=127.0.0.1",
                     "--num-cpus=2", "--object-store-memory=134217728", "--include-dashboard=false",
                     "--disable-usage-stats", "--block"],
                    stdout=open(tmp_path / "ray-head.log", "w"), stderr=subprocess.STDOUT)
    deadline = time.time() + 180
    while time.time() < deadline:
        assert p.poll() is None, (tmp_path / "ray-head.log").read_text()[-2000:]
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1).close()
            break
        except OSError:
            time.sleep(0.5)
    else:
        pytest.fail("the Ray head did not come up in 180 s")
    time.sleep(2.0)  # the GCS answers before the head's raylet has registered
    yield f"127.0.0.1:{port}"
    procs.kill(p)
