"""GAITFORGE_NUMERICS: the portable mode's kernels are set before numpy and torch load, a mode not in effect is a
one-line error, run.json records the mode and CPU, and a resume under another warns."""

import json
import os
import subprocess
import sys

import pytest

from gaitforge import numerics


def _python(code: str, **env) -> subprocess.CompletedProcess:
    base = {k: v for k, v in os.environ.items() if k not in (*numerics.PORTABLE_ENV, "GAITFORGE_NUMERICS")}
    return subprocess.run([sys.executable, "-c", code], env={**base, **env}, capture_output=True, text=True,
                          timeout=120)


def test_portable_sets_every_kernel_variable_before_numpy_and_torch_load():
    p = _python("import json, os; import gaitforge; gaitforge.numerics.check(); "
                "print(json.dumps([os.environ.get(k) for k in gaitforge.numerics.PORTABLE_ENV])); "
                "print(gaitforge.numerics._late)", GAITFORGE_NUMERICS="portable")
    assert p.returncode == 0, p.stderr
    values, late = p.stdout.splitlines()
    assert json.loads(values) == list(numerics.PORTABLE_ENV.values()) and late == "[]"  # nothing loaded before


def test_native_is_the_default_and_keeps_mkls_strict_thread_split():
    p = _python("import json, os; import gaitforge; print(json.dumps(gaitforge.numerics.describe()))")
    d = json.loads(p.stdout)
    assert d["mode"] == "native" and d["MKL_CBWR"] == "AUTO,STRICT" and d["OPENBLAS_CORETYPE"] == ""
    assert d["cpu"] and d["machine"]


@pytest.mark.parametrize("code, needle", [
    ("import numpy; import gaitforge; gaitforge.numerics.check()", "numpy loaded before gaitforge"),
    ("import gaitforge; gaitforge.numerics.check()", "the environment sets {'MKL_CBWR': 'AUTO'}"),
])
def test_a_portable_mode_not_in_effect_is_refused(code, needle):
    env = {"GAITFORGE_NUMERICS": "portable"} | ({"MKL_CBWR": "AUTO"} if "environment" in needle else {})
    p = _python(code, **env)
    assert p.returncode != 0 and needle in p.stderr, p.stderr


@pytest.mark.parametrize("value, needle", [
    ("fast", "GAITFORGE_NUMERICS='fast': must be one of ['native', 'portable']"),
    ("portable", "GAITFORGE_NUMERICS=portable needs"),
])
def test_the_cli_refuses_a_bad_mode_in_one_line(run_cli, tmp_path, monkeypatch, value, needle):
    monkeypatch.setenv("GAITFORGE_NUMERICS", value)
    monkeypatch.setenv("OPENBLAS_CORETYPE", "SkylakeX")  # portable wants Haswell: not in effect
    p = run_cli("train", "--preset", "tiny", "--out", tmp_path / "r", "--no-progress")
    lines = p.stderr.strip().splitlines()
    assert p.returncode == 2 and len(lines) == 1 and needle in lines[0], p.stderr
    assert not (tmp_path / "r").exists()


def test_resume_warning_names_what_changed():
    now = numerics.describe()
    assert numerics.resume_warning(None) is None  # a run from before the record
    assert numerics.resume_warning(dict(now)) is None
    other_cpu = now | {"cpu": "Some Other CPU"}
    assert "cpu 'Some Other CPU'" in numerics.resume_warning(other_cpu)
    assert numerics.resume_warning(other_cpu | {"mode": "portable"}) is not None  # portable then, native now
    was_portable = now | {"mode": "portable", **numerics.PORTABLE_ENV}
    why = numerics.resume_warning(was_portable)
    assert "mode 'portable'" in why and "will not equal an uninterrupted run" in why


@pytest.mark.slow
def test_a_portable_run_records_its_mode_repeats_and_warns_when_resumed_natively(run_cli, tmp_path, monkeypatch):
    runs = []
    for name in ("a", "b"):
        env = {k: v for k, v in os.environ.items() if k not in numerics.PORTABLE_ENV} | {"GAITFORGE_NUMERICS":
                                                                                          "portable"}
        p = subprocess.run([sys.executable, "-m", "gaitforge.cli", "train", "--preset", "tiny", "--steps", "2000",
                            "--out", str(tmp_path / name), "--no-progress"], env=env, capture_output=True,
                           text=True, timeout=600)
        assert p.returncode == 0, p.stderr
        runs.append(tmp_path / name)
    meta = json.loads((runs[0] / "run.json").read_text())
    assert meta["numerics"]["mode"] == "portable" and meta["numerics"]["MKL_CBWR"] == "COMPATIBLE,STRICT"
    metrics = [[line.rsplit(",", 2)[0] for line in (r / "metrics.csv").read_text().splitlines()] for r in runs]
    assert len(metrics[0]) > 2 and metrics[0] == metrics[1]  # the same, timing columns aside
    monkeypatch.delenv("GAITFORGE_NUMERICS", raising=False)
    p = run_cli("train", "--resume", runs[0], "--steps", "3000", "--no-progress")
    assert p.returncode == 0 and "warning:" in p.stderr and "mode 'portable'" in p.stderr, p.stderr
