"""``gaitforge report`` on a real tiny run: every picture real, bodies distinct, video right, page loads in Chromium."""

import json
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import imageio.v2 as iio2
import imageio.v3 as iio
import numpy as np
import pytest

from gaitforge.body.genome import Genome

#: the tests read the session's report of the tiny run (``report``), on one worker (the group)
pytestmark = pytest.mark.xdist_group("report")

SCREENSHOT_COPY = "/tmp/gaitforge_report_screenshot.png"  # a known place to look at it
CHROMIUM = shutil.which("chromium") or ("/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None)


class _Refs(HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs: list[tuple[str, str, str]] = []  # (tag, attribute, value)

    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if k in ("src", "poster", "href") and v and not v.startswith(("#", "http", "data:")):
                self.refs.append((tag, k, v))


def _refs(index: Path):
    p = _Refs()
    p.feed(index.read_text())
    return p.refs


def _assert_real_picture(img: np.ndarray, what: str):
    assert img.ndim == 3 and img.shape[2] in (3, 4), what
    assert img.shape[0] >= 100 and img.shape[1] >= 100, f"{what}: {img.shape}"
    rgb = img[..., :3].reshape(-1, 3).astype(float)
    assert (rgb.std(axis=0) > 8).all(), f"{what} is nearly one colour: std {rgb.std(axis=0)}"
    assert len(np.unique(rgb[::97], axis=0)) > 50, f"{what} has too few colours"


def test_report_cli_says_where_it_wrote(report):
    out, p = report
    assert f"wrote {out / 'index.html'}" in p.stdout
    assert p.stderr.strip() == "" or "Traceback" not in p.stderr


def test_every_referenced_file_exists_and_every_image_is_a_real_picture(report):
    out, _ = report
    refs = _refs(out / "index.html")
    files = {v for _, _, v in refs}
    pngs = sorted(f for f in files if f.endswith(".png"))
    assert len(pngs) >= 12  # curves, genome chart, poster, strip, default, 4 mutations, milestones, final
    for f in files:
        assert (out / f).is_file(), f"index.html refers to a missing {f}"
        assert (out / f).stat().st_size > 1000, f
    for f in pngs:
        _assert_real_picture(iio.imread(out / f), f)
    assert any(t == "video" and k == "poster" for t, k, _ in refs)
    assert any(t == "source" and v.endswith(".mp4") for t, _, v in refs)


def test_page_has_the_sections_and_numbers(report, tiny_run):
    out, _ = report
    html = (out / "index.html").read_text()
    facts = json.loads((out / "report.json").read_text())
    s = facts["runs"][0]["summary"]
    assert s["preset"] == "tiny" and s["steps"] == 2000 and s["generations"] == 5 and s["final_lesson"] == 0
    for text in ("Summary", "Learning curves", "Steps spent in each lesson", "The best body walking to a goal",
                 "sample mutations", "the best body at milestones", "the best body at the end",
                 "Genome over generations", "2,000 of 2,000", "steps/s", "not reached"):
        assert text in html, text
    # Every genome caption is an 8 x 3 table.
    assert html.count('<table class="genome">') == 1 + 4 + 4 + 1
    # Lesson 0 was never passed in 2,000 steps; the rest were never reached.
    cells = [x["cell"] for x in facts["runs"][0]["lessons"]]
    assert cells == ["≥ 2,000 (not passed)"] + ["not reached"] * 4


def test_images_of_different_bodies_differ(report, tiny_run):
    out, _ = report
    facts = json.loads((out / "report.json").read_text())["runs"][0]
    stills = facts["stills"]
    first = stills["sample mutations: generation 0's bodies"]
    assert len(first) == 4
    pop = [json.loads(x) for x in (tiny_run / "population.jsonl").read_text().splitlines() if x.strip()]
    genomes = [Genome.from_dict(r["genome"]) for r in pop if r["generation"] == 0]
    assert len(set(genomes)) == 4 and Genome.default() not in genomes
    imgs = {f: iio.imread(out / f)[..., :3].astype(float) for f in ["body_default.png"] + first}
    names = list(imgs)
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            d = np.abs(imgs[names[i]] - imgs[names[j]]).mean()
            assert d > 1.0, f"{names[i]} and {names[j]} look the same (mean abs diff {d:.2f})"


def test_video_has_one_frame_per_step_and_moves(report):
    out, _ = report
    v = json.loads((out / "report.json").read_text())["runs"][0]["video"]
    assert v["format"] == "mp4" and v["outcome"] in ("reached goal", "fell", "time out", "unstable simulation")
    assert 1 <= v["steps"] <= 100 and v["frames"] == v["steps"] + 1  # tiny: 100-step episodes
    reader = iio2.get_reader(out / v["file"])
    fps = reader.get_meta_data()["fps"]
    frames = [f for f in reader]
    reader.close()
    assert len(frames) == v["frames"]
    assert frames[0].shape == (480, 640, 3)
    assert fps == pytest.approx(25.0)
    # Below the caption: the scene itself changes over the episode.
    # (A 2,000-step walking policy mostly stands, its servos holding the pose, so the change is small.)
    a, b = frames[0][120:].astype(float), frames[-1][120:].astype(float)
    assert np.abs(a - b).mean() > 0.2
    steps = [np.abs(frames[k][120:].astype(float) - frames[k + 1][120:].astype(float)).mean()
             for k in range(len(frames) - 1)]
    assert sum(s > 0.005 for s in steps) >= len(steps) // 2, "most frames are repeats"
    _assert_real_picture(frames[len(frames) // 2], "middle video frame")


_CHECK_JS = """<script>
function gfReport(){const out={imgs:[],videos:[]};
for(const i of document.images){out.imgs.push([i.getAttribute('src'),i.complete,i.naturalWidth,i.naturalHeight]);}
for(const v of document.querySelectorAll('video')){out.videos.push([v.currentSrc,v.readyState,v.videoWidth,
 v.videoHeight,v.duration,v.error?v.error.code:null]);}
let p=document.getElementById('gfcheck');if(!p){p=document.createElement('pre');p.id='gfcheck';
document.body.appendChild(p);}p.textContent=JSON.stringify(out);}
window.addEventListener('load',()=>{gfReport();for(const v of document.querySelectorAll('video')){
v.preload='auto';v.addEventListener('loadeddata',gfReport);v.addEventListener('error',gfReport,true);v.load();}});
</script>"""


def _chromium(tmp_path, *args, timeout=90):
    profile = tmp_path / "chromium-profile"
    profile.mkdir(exist_ok=True)
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           f"--user-data-dir={profile}", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


@pytest.mark.skipif(CHROMIUM is None, reason="needs chromium")
def test_page_loads_in_headless_chromium_with_no_broken_image(report, tmp_path):
    out, _ = report
    check = out / "_gfcheck.html"  # beside index.html so relative paths resolve alike
    check.write_text((out / "index.html").read_text().replace("</body>", _CHECK_JS + "</body>"))
    try:
        p = _chromium(tmp_path, "--virtual-time-budget=8000", "--dump-dom", check.as_uri())
    finally:
        check.unlink()
    m = re.search(r'<pre id="gfcheck">(.*?)</pre>', p.stdout, re.S)
    assert m, f"no check output from chromium (rc {p.returncode}): {p.stderr[-2000:]}"
    got = json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    srcs = [x[0] for x in got["imgs"]]
    assert len(srcs) >= 12
    broken = [x for x in got["imgs"] if not (x[1] and x[2] > 0 and x[3] > 0)]
    assert not broken, f"broken images: {broken}"
    assert len(got["videos"]) == 1
    src, ready, w, h, dur, err = got["videos"][0]
    assert err is None and ready >= 2 and (w, h) == (640, 480) and dur > 0, got["videos"]

    shot = tmp_path / "report_screenshot.png"
    p = _chromium(tmp_path, f"--screenshot={shot}", "--window-size=1280,2000", "--hide-scrollbars",
                  (out / "index.html").as_uri())
    assert shot.is_file(), p.stderr[-2000:]
    img = iio.imread(shot)
    assert img.shape[:2] == (2000, 1280)
    _assert_real_picture(img, "screenshot")
    shutil.copy(shot, SCREENSHOT_COPY)
