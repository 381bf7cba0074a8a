"""Fixtures of the sweep tests: ``procs`` (every process a test starts, killed by id at its end, even on
failure) and ``ray_head`` (a ``ray start --head`` on a loopback port)."""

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
    """A Ray head on this machine's loopback (``ray start --head --block``), 2 CPUs; its address.
    A head that dies at start (Ray 2.61's fixed start-up deadlines, on a starved machine) is started again."""
    ray = Path(sys.executable).with_name("ray")
    # Ray 2.61 authenticates with a token by default and `ray start --head` refuses to make one (a cluster's
    # nodes must share it): make ~/.ray/auth_token if missing, as docs/SWEEPS.md tells a cluster's user to
    subprocess.run([str(ray), "get-auth-token", "--generate"], check=True, capture_output=True, timeout=120)
    for attempt in range(5):
        port = free_port()
        log = tmp_path / f"ray-head-{attempt}.log"
        p = procs.start([str(ray), "start", "--head", f"--port={port}", "--node-ip-address=127.0.0.1",
                         "--num-cpus=2", "--object-store-memory=134217728", "--include-dashboard=false",
                         "--disable-usage-stats", "--block"], stdout=open(log, "w"), stderr=subprocess.STDOUT)
        deadline = time.time() + 600
        while p.poll() is None and "Ray runtime started" not in log.read_text() and time.time() < deadline:
            time.sleep(0.5)
        if p.poll() is None and "Ray runtime started" in log.read_text():
            break
        procs.kill(p)
    else:
        pytest.fail(f"no Ray head came up in 5 tries: {log.read_text()[-2000:]}")
    yield f"127.0.0.1:{port}"
    procs.kill(p)
