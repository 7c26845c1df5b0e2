"""The replay viewer: the page that `replay GENOME --html FILE` and neatbiped.replay_html() write,
rendered in headless Chromium (Debian `chromium`, installed by `make deps`; these tests skip, saying
so, where it is missing). The page runs its own checks when opened with '#test=T1,T2,...' and
writes them into its #nb-test element, which --dump-dom prints: no console error, one frame per
tick (plus the start), the body drawn at the CSV's positions at three times, in view, the controls
(wheel, drag, scrubber, speed, play/pause, next frame) doing what they say; then a screenshot at
t = 5 s must show the body's colour in the 3D view. NB_VIEWER_STILL=PATH saves that screenshot
(palette PNG) as the README's still: NB_VIEWER_STILL=docs/viewer.png make py-test."""
import csv
import html
import json
import os
import re
import shutil
import struct
import subprocess
import zlib

import numpy as np
import pytest

import neatbiped as nb
from conftest import BUILD, ROOT

CHAMP = "data/champions/v6/female-p50.json"
WINDOW = (1280, 760)
BODY_RGB_RULE = "r >= 90, r - b >= 60, r - g >= 30"   # the page's orange, shaded; not the grey ground


def _chromium():
    exe = os.environ.get("NB_CHROMIUM") or next(
        (p for p in map(shutil.which, ("chromium", "chromium-browser", "google-chrome")) if p), None)
    if not exe:
        pytest.skip("Chromium is not installed (Debian: apt-get install chromium, which `make deps` does): "
                    "the viewer page is not rendered")
    return exe


def _browser_env():
    """The environment without the sanitizer runtime that make py-asan-test preloads into Python (a
    browser started under it does not come up)."""
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    return env


def _run_chromium(tmp_path, url, *args):
    """(stdout, the page's console lines) of one headless Chromium run."""
    exe = _chromium()
    prof = tmp_path / ("profile-%d" % len(list(tmp_path.glob("profile-*"))))
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-extensions",
           "--hide-scrollbars", "--enable-logging=stderr", "--v=0", "--user-data-dir=%s" % prof,
           "--window-size=%d,%d" % WINDOW] + list(args) + [url]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300, env=_browser_env())
    err = p.stderr.decode("utf-8", "replace")
    console = [ln for ln in err.splitlines() if ":CONSOLE" in ln]
    assert p.returncode == 0, "chromium failed (%d):\n%s" % (p.returncode, err[-3000:])
    return p.stdout.decode("utf-8", "replace"), console


def _page_checks(tmp_path, page, fragment):
    out, console = _run_chromium(tmp_path, page.as_uri() + "#" + fragment, "--dump-dom")
    m = re.search(r'<pre id="nb-test"[^>]*>(.*?)</pre>', out, re.S)
    assert m and m.group(1).strip(), "the page wrote no check results (its script did not run):\n" + out[-2000:]
    res = json.loads(html.unescape(m.group(1)))
    assert console == [], "the page wrote to the console:\n" + "\n".join(console)
    assert res["errors"] == [], res["errors"]
    return res


def _read_csv(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def _run_replay(replay_bin, *args):
    p = subprocess.run([replay_bin] + list(args), cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stdout, p.stderr


# ------------------------------------------------------------------ PNG (no imaging library)

def read_png(path):
    """8-bit RGB or RGBA PNG -> (height, width, channels) uint8 array."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % path
    pos, idat, hdr = 8, [], None
    while pos < len(data):
        n, typ = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if typ == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif typ == b"IDAT":
            idat.append(body)
        elif typ == b"IEND":
            break
    w, h, depth, ctype, _, _, interlace = hdr
    assert depth == 8 and ctype in (2, 6) and interlace == 0, "unexpected PNG format %r" % (hdr,)
    bpp = 3 if ctype == 2 else 4
    raw, stride = zlib.decompress(b"".join(idat)), w * bpp
    img = bytearray(h * stride)
    prev = bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)]
        cur = bytearray(line)
        if f == 1:
            for x in range(bpp, stride):
                cur[x] = (cur[x] + cur[x - bpp]) & 255
        elif f == 2:
            cur = bytearray(np.add(np.frombuffer(line, np.uint8), np.frombuffer(bytes(prev), np.uint8)).tobytes())
        elif f == 3:
            for x in range(stride):
                cur[x] = (cur[x] + ((cur[x - bpp] if x >= bpp else 0) + prev[x]) // 2) & 255
        elif f == 4:
            for x in range(stride):
                a, b, c = (cur[x - bpp] if x >= bpp else 0), prev[x], (prev[x - bpp] if x >= bpp else 0)
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                cur[x] = (cur[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        img[y * stride:(y + 1) * stride] = cur
        prev = cur
    return np.frombuffer(bytes(img), np.uint8).reshape(h, w, bpp)


def write_palette_png(path, rgb):
    """rgb (h, w, 3) as an 8-bit palette PNG: the 256 most frequent colours, every other colour
    mapped to its nearest (the page is flat colours and antialiasing: this keeps the still small)."""
    h, w, _ = rgb.shape
    cols, inv, cnt = np.unique(rgb.reshape(-1, 3), axis=0, return_inverse=True, return_counts=True)
    pal = cols[np.argsort(-cnt)[:256]].astype(np.int32)
    near = np.empty(len(cols), np.uint8)
    for s in range(0, len(cols), 4096):
        d = ((cols[s:s + 4096, None, :].astype(np.int32) - pal[None, :, :]) ** 2).sum(2)
        near[s:s + 4096] = d.argmin(1)
    idx = near[inv.reshape(-1)].reshape(h, w)
    raw = b"".join(b"\x00" + idx[y].tobytes() for y in range(h))

    def chunk(t, b):
        return struct.pack(">I", len(b)) + t + b + struct.pack(">I", zlib.crc32(t + b) & 0xffffffff)
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 3, 0, 0, 0)) +
           chunk(b"PLTE", pal.astype(np.uint8).tobytes()) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(png)
    os.replace(tmp, path)


def body_pixels(rgb):
    r, g, b = (rgb[..., k].astype(np.int32) for k in range(3))
    return int(((r >= 90) & (r - b >= 60) & (r - g >= 30)).sum())


# ------------------------------------------------------------------ the page of the replay program

@pytest.fixture(scope="module")
def walk(replay_bin, tmp_path_factory):
    """The replay program's page, CSV and JSON line for the shipped female-p50 walker (15 s)."""
    d = tmp_path_factory.mktemp("viewer")
    page, table = d / "walk.html", d / "walk.csv"
    rc, out, err = _run_replay(replay_bin, CHAMP, "--json", "--csv", str(table), "--html", str(page))
    assert rc == 0, err
    return d, page, _read_csv(table), json.loads(out)


def test_page_is_self_contained(walk):
    d, page, rows, info = walk
    text = page.read_text()
    assert text.startswith("<!DOCTYPE html>") and text.rstrip().endswith("</html>")
    for bad in ("http:", "https:", "src=", "href=", "<link", "@import", "fetch(", "XMLHttpRequest", "import("):
        assert bad not in text, "the page refers to something outside it: %r" % bad
    data = json.loads(re.search(r'<script id="nb-data" type="application/json">(.*?)</script>', text, re.S).group(1))
    assert data["schema"] == "neatbiped-replay-page" and data["version"] == nb.NB_REPLAY_PAGE_VERSION
    (r,) = data["replays"]
    assert r["label"] == CHAMP and r["morph"]["name"] == info["morph"] == "female-p50"
    assert r["result"]["ticks"] == info["ticks"] and r["result"]["termination"] == info["termination"]
    assert abs(r["result"]["distance_m"] - info["distance_m"]) < 1e-4
    assert r["frames"] == len(r["t"]) == len(rows) == info["ticks"] + 1
    assert len(r["pos"]) == 24 * r["frames"] and len(r["quat"]) == 32 * r["frames"]
    assert [round(t, 4) for t in r["t"]] == [round(row["time_s"], 4) for row in rows]
    # a few hundred kB for 15 s
    assert 50e3 < page.stat().st_size < 1e6, page.stat().st_size


def test_page_in_chromium(walk, tmp_path):
    """No console error; frames = ticks + 1; the body drawn at the CSV's positions at three times
    and in view; a screenshot at t = 5 s shows the body's colour where the page says its 3D view is."""
    d, page, rows, info = walk
    picks = [min(rows, key=lambda row: abs(row["time_s"] - t)) for t in (1.0, 5.0, 10.0)]
    res = _page_checks(tmp_path, page, "test=%s&t=5" % ",".join("%.4f" % row["time_s"] for row in picks))
    (p,) = res["panels"]
    assert p["frames"] == p["declared_frames"] == len(rows) == info["ticks"] + 1
    assert p["ticks"] == info["ticks"]
    assert len(p["checks"]) == 3
    segs = nb.SEGMENT_NAMES
    for row, chk in zip(picks, p["checks"]):
        assert abs(chk["frame_t"] - row["time_s"]) < 1e-4, (chk["frame_t"], row["time_s"])
        for k, name in enumerate(segs):
            want = [row[name + "_x"], row[name + "_y"], row[name + "_z"]]
            got = chk["drawn"][k]
            assert max(abs(a - b) for a, b in zip(got, want)) < 2e-4, (row["time_s"], name, got, want)
        assert chk["in_view"], chk["com_screen"]
    assert p["shown_t"] == 5
    ctl = res["controls"]
    assert ctl["speeds"][0] == 0.1 and ctl["speeds"][-1] == 4 and 1 in ctl["speeds"], ctl
    assert all(ctl[k] for k in ("zoom", "orbit", "scrub", "speed", "play", "pause", "next")), ctl
    assert p["body_pixels"] > 1500, p["body_pixels"]

    shot = tmp_path / "shot.png"
    _run_chromium(tmp_path, page.as_uri() + "#t=5", "--screenshot=%s" % shot)
    img = read_png(str(shot))[..., :3]
    assert img.shape[:2] == (WINDOW[1], WINDOW[0]), img.shape
    x, y, w, h = (int(round(v)) for v in p["canvas"])
    view = img[y:y + h, x:x + w]
    n = body_pixels(view)
    assert n > 1500, "the 3D view at t = 5 s shows %d pixels of the body's colour (%s)" % (n, BODY_RGB_RULE)
    assert n < 0.5 * w * h, "the 3D view is mostly body colour: %d of %d pixels" % (n, w * h)
    assert abs(n - p["body_pixels"]) < 0.25 * p["body_pixels"], (n, p["body_pixels"])
    assert len(np.unique(view.reshape(-1, 3), axis=0)) > 50, "the 3D view is flat"
    keep = os.path.join(BUILD, "viewer-test")
    os.makedirs(keep, exist_ok=True)
    shutil.copyfile(str(shot), os.path.join(keep, "viewer-t5.png"))
    still = os.environ.get("NB_VIEWER_STILL")
    if still:
        write_palette_png(os.path.join(ROOT, still) if not os.path.isabs(still) else still, img)


def test_page_in_firefox(walk, tmp_path):
    """Where Firefox is installed (it is not one of make deps' packages): its headless screenshot at
    t = 5 s shows the body in the 3D view (the left part of the page)."""
    exe = next((p for p in map(shutil.which, ("firefox", "firefox-esr")) if p), None)
    if not exe:
        pytest.skip("Firefox is not installed: the page is not tried in it")
    d, page, rows, info = walk
    shot, prof = tmp_path / "ff.png", tmp_path / "ff-profile"
    prof.mkdir()
    p = subprocess.run([exe, "--headless", "--no-remote", "-profile", str(prof), "--window-size=%d,%d" % WINDOW,
                        "--screenshot", str(shot), page.as_uri() + "#t=5"], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=300, env=_browser_env())
    assert p.returncode == 0 and shot.exists(), p.stdout.decode("utf-8", "replace")[-2000:]
    img = read_png(str(shot))[..., :3]
    n = body_pixels(img[:, :int(0.55 * img.shape[1])])
    assert n > 1500, "Firefox shows %d pixels of the body's colour in the 3D view" % n


# ------------------------------------------------------------------ Python

def test_python_page_is_the_programs(walk, tmp_path):
    """neatbiped.replay_html() of a champion file writes the same page, byte for byte, as
    `replay FILE --html` (same label, body, settings, frames)."""
    d, page, rows, info = walk
    out = tmp_path / "py.html"
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        (r,) = nb.replay_html(CHAMP, str(out))
    finally:
        os.chdir(cwd)
    assert r.num_frames == info["ticks"] + 1 and r.result.ticks == info["ticks"]
    assert out.read_bytes() == page.read_bytes()
    assert r.to_html() == page.read_text()


def test_side_by_side_in_chromium(root, tmp_path):
    """One champion on three bodies: three panels on one clock, side by side, each with its own
    frames; a body whose trial ended earlier holds its last frame."""
    out = tmp_path / "three.html"
    bodies = ["female-p5", "female-p50", "male-p95"]
    reps = nb.replay_html(os.path.join(root, CHAMP), str(out), morph=bodies, labels=["p5", "p50", "p95"])
    assert [r.num_frames for r in reps] == [r.result.ticks + 1 for r in reps]
    res = _page_checks(tmp_path, out, "test=2,6,14")
    assert [p["morph"] for p in res["panels"]] == bodies
    assert [p["label"] for p in res["panels"]] == ["p5", "p50", "p95"]
    assert [p["frames"] for p in res["panels"]] == [r.num_frames for r in reps]
    xs = [p["canvas"][0] for p in res["panels"]]
    ys = [p["canvas"][1] for p in res["panels"]]
    assert xs == sorted(xs) and len(set(xs)) == 3 and max(ys) - min(ys) < 1, "not side by side: %r %r" % (xs, ys)
    for p, r in zip(res["panels"], reps):
        for chk in p["checks"]:
            want = min(r.num_frames - 1, int(round(chk["t"] / 0.07)))
            assert abs(chk["frame"] - want) <= 1, (p["morph"], chk["t"], chk["frame"], want)
            assert chk["in_view"], (p["morph"], chk)


def test_replay_object(tmp_path):
    morph = nb.Morphology.from_name("male-p50")
    c = nb.load_champion(os.path.join(ROOT, "data/champions/v6/male-p50.json"))
    cfg = c.trial.copy()
    cfg.duration_s = 1.0
    base = nb.live_objects()
    rep = nb.Replay("by hand", morph, cfg)
    with pytest.raises(nb.StateError, match="no frame"):
        rep.result
    t = nb.Trial(c.genome, morph, cfg)
    rep.record(t)
    with pytest.raises(nb.StateError, match="is not after the last one"):
        rep.record(t)
    while not t.tick():
        rep.record(t)
    rep.record(t)
    assert rep.num_frames == t.result.ticks + 1
    assert rep.result.distance_m == t.result.distance_m
    whole = nb.Replay.run(c.genome, morph, cfg, 0.0, "by hand")
    assert whole.to_html() == rep.to_html()
    other = nb.Trial(c.genome, nb.Morphology.from_name("female-p5"), cfg)
    other.tick()
    with pytest.raises(nb.InvalidArgError, match="not the replay's"):
        rep.record(other)
    with pytest.raises(TypeError, match="item 1 is a str, not a Replay"):
        nb.write_replays_html([rep, "x"], str(tmp_path / "x.html"))
    with pytest.raises(nb.InvalidArgError, match="0 replays"):
        nb.write_replays_html([], str(tmp_path / "x.html"))
    with pytest.raises(nb.StateError, match="has no frames"):
        nb.write_replays_html([rep, nb.Replay("empty", morph)], str(tmp_path / "x.html"))
    assert not (tmp_path / "x.html").exists()
    nb.write_replays_html((rep, whole), str(tmp_path / "two.html"))
    assert nb.replays_to_html([rep, whole]) == (tmp_path / "two.html").read_text()
    del rep, whole, t, other
    assert nb.live_objects() == base


def test_bad_input_writes_nothing(replay_bin, tmp_path):
    """A truncated or corrupt genome file: an error naming it, and no page; an old page stays."""
    text = open(os.path.join(ROOT, CHAMP)).read()
    trunc, bad, page = tmp_path / "trunc.json", tmp_path / "bad.json", tmp_path / "walk.html"
    trunc.write_text(text[:len(text) // 3])
    bad.write_text(text.replace('"weight"', '"wieght"', 1))
    for src in (trunc, bad):
        rc, out, err = _run_replay(replay_bin, str(src), "--html", str(page))
        assert rc == 1 and str(src) in err, err
        assert not page.exists()
        with pytest.raises(nb.NeatBipedError, match=re.escape(str(src))):
            nb.replay_html(str(src), str(page))
        assert not page.exists()
    page.write_text("old page")
    with pytest.raises(nb.ParseError, match="trunc.json: malformed"):
        nb.replay_html([os.path.join(ROOT, CHAMP), str(trunc)], str(page))
    assert page.read_text() == "old page"
    with pytest.raises(nb.IOFailedError, match="no/such/dir"):
        nb.replay_html(os.path.join(ROOT, CHAMP), str(tmp_path / "no/such/dir/w.html"), seconds=1)
    assert sorted(os.listdir(str(tmp_path))) == ["bad.json", "trunc.json", "walk.html"]
    with pytest.raises(nb.InvalidArgError, match="2 genomes and 3 morphologies"):
        nb.replay_html([str(trunc), str(bad)], str(page), morph=["female-p5", "female-p50", "male-p95"])
    with pytest.raises(nb.InvalidArgError, match="seconds"):
        nb.replay_html(os.path.join(ROOT, CHAMP), str(page), seconds=0)


def test_sizes(tmp_path):
    """A few hundred kB to a few MB for 15-60 s (the female-p5 walker keeps going for 60 s)."""
    sizes = {}
    for sec in (15, 60):
        out = tmp_path / ("w%d.html" % sec)
        (r,) = nb.replay_html(os.path.join(ROOT, "data/champions/v6/female-p5.json"), str(out), seconds=sec)
        sizes[sec] = out.stat().st_size
        assert r.result.termination_str == "time" and r.num_frames == r.result.ticks + 1 > sec / 0.07, r.result
    assert 50e3 < sizes[15] < 1e6 and 200e3 < sizes[60] < 4e6, sizes
