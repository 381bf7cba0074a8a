"""The tests' ``gaitforge`` processes: ``run_gaitforge``, and the fork server that makes most of them.

A fresh ``python -m gaitforge.cli`` spends about 3 s of CPU importing torch, Stable-Baselines3, MuJoCo and
gymnasium before the command starts, and the suite makes hundreds of calls.  This server, one per pytest
worker, imports them once and forks a child per call: the child is a process of its own (its own pid, process
group, working directory, environment, stdout and stderr files, exit status) that runs ``gaitforge.cli.main``
from a state no command has touched, as a new interpreter would after its imports.  The server starts no
Python thread (only the BLAS libraries' own pools, which re-form after a fork), so the fork is safe.

What a fork cannot give, the client asks a real interpreter for: another environment than the server's (the
numerics mode and GL backend are read at import), a display, or a fresh hash seed (``fresh=True``).

Protocol: one JSON line per connection, ``{"argv", "env", "cwd", "stdout", "stderr", "timeout"}`` (two file
paths for the child's output); the server answers ``{"pid": the child's}`` once it has forked (its process group:
``start_gaitforge`` kills it there), then ``{"rc": exit code}`` (negative: killed by that signal) or
``{"timeout": true}`` after the child's process group was killed.  It serves one call at a time.
"""

from __future__ import annotations

import atexit
import json
import os
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

#: what the commands import; a module missing here only costs its import in each child
PRELOAD = ("gaitforge.cli", "gaitforge.commands", "numpy", "torch", "torch._dynamo", "stable_baselines3",
           "gymnasium", "mujoco", "mujoco.batch", "numba", "yaml", "matplotlib", "matplotlib.pyplot", "tqdm", "cma",
           "ribs", "imageio", "PIL.Image", "gaitforge.run.trainer", "gaitforge.sim.vec_env",
           "gaitforge.analysis.evaluate", "gaitforge.analysis.gait", "gaitforge.report.map", "gaitforge.media.video")


def _warm() -> None:
    """What nearly every command does before its own work, done once in the server for all its forks: the parser
    imports the commands' modules, and a step of one default body loads numba's cached kernels (about 1 s of CPU a
    child otherwise).  It starts no thread (one physics thread: the caller's), and a child's results are a fresh
    interpreter's (``tests/test_cli_process.py``)."""
    import numpy as np

    from gaitforge.body.genome import Genome
    from gaitforge.cli import build_parser
    from gaitforge.sim.batch import GoalReachBatch

    build_parser()
    batch = GoalReachBatch([Genome.default()], nthread=0, seed=0, textures=False)
    try:
        batch.reset_env(0)
        batch.step(np.zeros((1, batch.nu)))
    finally:
        batch.close()


def _cli_env(display: bool = False, env_extra=None) -> dict:
    env = {"GAITFORGE_THREADS": "1", **os.environ, "PYTHONUNBUFFERED": "1"}  # one thread a training: conftest.py
    if not display:
        env.pop("DISPLAY", None)
    env.update(env_extra or {})
    return env


_BASE_ENV = _cli_env()  #: the environment of this worker's start, before any test changed it
_SERVER: dict = {}  #: this worker's fork server (this module's ``serve``): its process and socket, once started
_MAY_DIFFER = {"PYTEST_CURRENT_TEST"}  #: what a call's environment may have that the server's has not
#: what the imports the server has done set in a worker that does them in-process too (torch._dynamo: the inductor's
#: cache; sklearn, through ribs: the OpenMP runtime's); the server's own values stand.  Else one in-process command
#: of a test makes every later call of its worker spawn
_SET_BY_IMPORTS = {"TORCHINDUCTOR_CACHE_DIR", "KMP_DUPLICATE_LIB_OK", "KMP_INIT_AT_FORK"}


def _comparable(env: dict) -> dict:
    return {k: v for k, v in env.items() if k not in _MAY_DIFFER | _SET_BY_IMPORTS}


def _server():
    """This worker's fork server, started on first use in the environment this worker began with; None where it
    cannot start (calls then spawn)."""
    if "proc" not in _SERVER:
        sock = os.path.join(tempfile.mkdtemp(prefix="gaitforge-cli-"), "s")
        proc = subprocess.Popen([sys.executable, str(Path(__file__)), sock],
                                stdout=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True, env=_BASE_ENV)
        ok = (proc.stdout.readline() or "").startswith("ready")
        _SERVER.update(proc=proc if ok else None, sock=sock, env=_comparable(_BASE_ENV))
        atexit.register(proc.kill)
    return _SERVER if _SERVER["proc"] is not None and _SERVER["proc"].poll() is None else None


def _fork_server(env: dict, spawn: bool) -> dict | None:
    """This worker's fork server for a call in environment ``env``; None where the call gets a new interpreter:
    asked for (``spawn``, or ``GAITFORGE_TEST_SPAWN``), no server, or an environment the server did not start in."""
    if spawn or os.environ.get("GAITFORGE_TEST_SPAWN"):
        return None
    server = _server()
    if server is not None and _comparable(env) != server["env"]:
        return None  # a test changed the environment (monkeypatch.setenv): the server's imports read the old one
    return server


def _call(server: dict, argv: list[str], env: dict, timeout: float, cwd: str, tmp: str) -> socket.socket:
    """Send the fork server one call, its output into files in folder ``tmp``; the connection its replies come on."""
    req = {"argv": argv, "env": env, "cwd": cwd, "stdout": os.path.join(tmp, "out"),
           "stderr": os.path.join(tmp, "err"), "timeout": timeout}
    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    conn.connect(server["sock"])
    conn.sendall((json.dumps(req) + "\n").encode())
    return conn


def _forked(server: dict, argv: list[str], env: dict, timeout: float, cwd: str) -> subprocess.CompletedProcess:
    """``gaitforge argv`` in a child of the fork server, as ``subprocess.run(..., capture_output=True, text=True)``
    would give it."""
    with tempfile.TemporaryDirectory(prefix="gaitforge-call-") as d:
        reply = Started(conn=_call(server, argv, env, timeout, cwd, d)).wait()
        text = [Path(d, f).read_text() if Path(d, f).exists() else "" for f in ("out", "err")]
    cmd = [sys.executable, "-m", "gaitforge.cli", *argv]
    if reply.get("timeout"):
        raise subprocess.TimeoutExpired(cmd, timeout, output=text[0], stderr=text[1])
    return subprocess.CompletedProcess(cmd, reply["rc"], text[0], text[1])


def run_gaitforge(*args, timeout=300, check=False, display=False, env_extra=None, fresh=False, cwd=None):
    """The real CLI in a process of its own (no DISPLAY unless asked), in ``cwd`` (default: this one); returns
    CompletedProcess (text).

    The process is forked from this worker's fork server (this module's ``serve``), which has the imports done, when
    its environment is the server's; a display, other environment variables or ``fresh=True`` (a new
    interpreter: its own hash seed) get ``python -m gaitforge.cli``."""
    argv = list(map(str, args))
    env = _cli_env(display, env_extra)
    server = _fork_server(env, spawn=bool(display or env_extra or fresh))
    if server is not None:
        p = _forked(server, argv, env, timeout, os.path.abspath(cwd or os.getcwd()))
    else:
        p = subprocess.run([sys.executable, "-m", "gaitforge.cli", *argv], capture_output=True, text=True,
                           timeout=timeout, env=env, cwd=cwd)
    if check and p.returncode != 0:
        raise AssertionError(f"gaitforge {' '.join(argv)} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    return p


class Started:
    """A ``gaitforge`` command running in a process group of its own (``start_gaitforge``), to be waited for or
    killed: ``pid``, ``poll()`` (None while it runs, else its exit status), ``wait()`` (the fork server's last reply),
    ``kill()`` (SIGKILL, then its exit status)."""

    def __init__(self, conn: socket.socket | None = None, popen: subprocess.Popen | None = None,
                 tmp: str | None = None):
        self._conn, self._popen, self._tmp, self._buf, self.reply = conn, popen, tmp, b"", None
        self.pid = popen.pid if popen is not None else self._next(block=True)["pid"]

    def _next(self, block: bool) -> dict | None:
        """The server's next JSON line; None if none has come yet and not ``block``."""
        while b"\n" not in self._buf:
            if not block and not select.select([self._conn], [], [], 0)[0]:
                return None
            chunk = self._conn.recv(4096)
            if not chunk:
                return {"rc": -signal.SIGKILL}  # the server went away
            self._buf += chunk
        line, self._buf = self._buf.split(b"\n", 1)
        return json.loads(line)

    def _end(self, reply: dict) -> dict:
        self.reply = reply
        self._conn.close()
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
        return reply

    def wait(self) -> dict:
        """The fork server's last reply: ``{"rc": status}`` or ``{"timeout": true}`` (not for a spawned command)."""
        return self.reply if self.reply is not None else self._end(self._next(block=True))

    def poll(self) -> int | None:
        if self._popen is not None:
            return self._popen.poll()
        if self.reply is None:
            reply = self._next(block=False)
            if reply is not None:
                self._end(reply)
        return None if self.reply is None else self.reply.get("rc", -signal.SIGKILL)

    def kill(self) -> int:
        try:
            os.killpg(self.pid, signal.SIGKILL)
        except ProcessLookupError:  # it has ended (and been reaped) already
            pass
        if self._popen is not None:
            return self._popen.wait()
        return self.wait().get("rc", -signal.SIGKILL)


def start_gaitforge(*args, timeout=600) -> Started:
    """``gaitforge ARGS`` started in a process group of its own, output discarded, as ``run_gaitforge`` would run it
    (forked from this worker's fork server, which serves nothing else until it ends); returns at once."""
    argv, env = list(map(str, args)), _cli_env()
    server = _fork_server(env, spawn=False)
    if server is None:
        return Started(popen=subprocess.Popen([sys.executable, "-m", "gaitforge.cli", *argv], env=env,
                                              start_new_session=True, stdout=subprocess.DEVNULL,
                                              stderr=subprocess.DEVNULL))
    tmp = tempfile.mkdtemp(prefix="gaitforge-call-")
    return Started(conn=_call(server, argv, env, timeout, os.getcwd(), tmp), tmp=tmp)


def kill_at_rows(started: Started, metrics: Path, rows: int, timeout: float = 600) -> None:
    """SIGKILL ``started`` once ``metrics`` (a run's metrics.csv) holds ``rows`` rows below its header (not at a
    fixed time: a fast machine writes them all in seconds), or once it has ended."""
    deadline = time.time() + timeout
    while time.time() < deadline and started.poll() is None and not (
            metrics.exists() and len(metrics.read_text().splitlines()) >= 1 + rows):
        time.sleep(0.01)
    started.kill()


def _child(req: dict, listener: socket.socket, conn: socket.socket) -> None:
    """Run one command in this forked process and exit with its status; never returns."""
    rc = 1
    try:
        listener.close()
        conn.close()
        os.setpgid(0, 0)  # the server kills the whole group on a timeout (a command's own subprocesses too)
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGCHLD, signal.SIGPIPE):
            signal.signal(sig, signal.SIG_DFL if sig != signal.SIGINT else signal.default_int_handler)
        os.chdir(req["cwd"])
        sys.path[0] = os.getcwd()  # as ``python -m`` puts it, in place of this script's folder
        # The client sends only calls whose environment is the server's but for _MAY_DIFFER; the server's is also
        # what its ``import gaitforge`` set (numerics.apply), as a new interpreter's would be.
        for key in _MAY_DIFFER:
            if key in req["env"]:
                os.environ[key] = req["env"][key]
            else:
                os.environ.pop(key, None)
        null = os.open(os.devnull, os.O_RDONLY)
        os.dup2(null, 0)
        for fd, path in ((1, req["stdout"]), (2, req["stderr"])):
            f = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
            os.dup2(f, fd)
            os.close(f)
        import gaitforge.cli as cli
        sys.argv = [cli.__file__, *req["argv"]]
        try:
            rc = cli.main(req["argv"])
            rc = 0 if rc is None else rc
        except SystemExit as e:
            rc = e.code
            if rc is None:
                rc = 0
            elif not isinstance(rc, int):
                print(rc, file=sys.stderr)
                rc = 1
        except BaseException:
            traceback.print_exc()
            rc = 1
        atexit._run_exitfuncs()
    except BaseException:
        traceback.print_exc()
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(rc & 0xFF if isinstance(rc, int) else 1)


def _wait(pid: int, timeout: float) -> dict:
    deadline = time.monotonic() + timeout
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            return {"rc": os.waitstatus_to_exitcode(status)}
        if time.monotonic() > deadline:
            try:
                os.killpg(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            os.waitpid(pid, 0)
            return {"timeout": True}
        time.sleep(0.002)


def serve(path: str) -> None:
    import importlib

    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except Exception:  # noqa: BLE001 - an optional dependency: the child imports it (or fails) itself
            pass
    try:
        _warm()
    except Exception:  # noqa: BLE001 - what failed here, each child does (and reports) itself
        pass
    try:  # the server dies with its pytest worker
        import ctypes
        ctypes.CDLL(None).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except Exception:  # noqa: BLE001
        pass
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(path)
    listener.listen(8)
    print("ready", os.getpid(), flush=True)
    while True:
        conn, _ = listener.accept()
        with conn:
            req = json.loads(conn.makefile("r").readline())
            sys.stdout.flush()
            sys.stderr.flush()
            pid = os.fork()
            if pid == 0:
                _child(req, listener, conn)
            try:
                conn.sendall((json.dumps({"pid": pid}) + "\n").encode())
            except OSError:  # the client is gone: the child runs on, and is waited for
                pass
            try:
                conn.sendall((json.dumps(_wait(pid, float(req["timeout"]))) + "\n").encode())
            except OSError:
                pass


if __name__ == "__main__":
    serve(sys.argv[1])
