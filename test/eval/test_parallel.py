"""Data-set scale scoring (xen_core/eval/parallel.py; the per-clip cache, xen_core/eval/clip_cache.py): serial
vs 2 Ray workers give the same report bit for bit, whatever order the workers finish in; resume scores only the
missing, stale or failed clips; a failed clip does not stop the others; without --workers Ray is never imported.

Tiny generated clips and fake scorers (``harness.make_clips``, ``harness.fake_load``); one local Ray cluster (2 CPUs)
for the module.
"""
from __future__ import annotations

import functools
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

import harness
from harness import LONG, LONG_T, SHORT_T, demo_frames, fake_load, folder_bytes, make_clips, without_timing
from xen_core.errors import XenError
from xen_core.eval.clip_cache import ClipStore, read_clip_csv, write_clip_csv
from xen_core.eval.datasets import load_clips
from xen_core.eval.evaluate import write_report
from xen_core.eval.parallel import OBJECT_STORE_BYTES, score_clips
from xen_core.scores.calibration import Calibration, ExpertCalibration
from xen_core.scores.io import ClipScores

REPO = Path(__file__).resolve().parents[2]
NAMES = ["scene", "interaction", "behavior"]


@pytest.fixture(scope="module")
def ray_cluster():
    """One local Ray cluster for the module (2 CPUs), its logs in a temp dir; the fakes (this module's and the
    harness's) pickled by value."""
    ray = pytest.importorskip("ray", reason="Ray is the optional extra xen[scale] (scripts/setup.sh installs it)")
    import ray.cloudpickle

    for module in (sys.modules[__name__], harness):
        ray.cloudpickle.register_pickle_by_value(module)
    tmp = tempfile.mkdtemp(prefix="xr-")  # short: Ray's socket paths live under it
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, _temp_dir=tmp,
             object_store_memory=OBJECT_STORE_BYTES)
    yield ray
    ray.shutdown()
    shutil.rmtree(tmp, ignore_errors=True)


@pytest.fixture()
def data(tmp_path):
    return load_clips(make_clips(tmp_path / "clips"))


def bits(c: ClipScores) -> dict:
    return {"frames": c.frames.tobytes(), **{k: np.asarray(v, np.float64).tobytes() for k, v in c.columns.items()}}


def report_files(raw, clips, out: Path) -> dict[str, bytes]:
    loaded = fake_load(NAMES)
    cal = Calibration()
    for s in loaded.values():
        cal = cal.merged(s.calibration)
    labels = {c.name: c.labels for c in clips if c.name in raw}
    write_report(out, raw, labels, cal, ["S", "SI", "SIB"], ["all", "immediate"])
    return {p: (out / p).read_bytes() for p in ("report.json", "report.md", "scores.csv")}


def test_clip_csv_round_trip_is_exact(tmp_path):
    rng = np.random.default_rng(0)
    v = rng.normal(size=50) * 10.0 ** rng.integers(-300, 300, 50)
    v[[0, 7]] = np.nan
    v[3] = -0.0
    s = ClipScores(np.arange(50, dtype=np.int64) * 2 + 5, {"ffp": v, "int": rng.random(50) / 3})
    stamp = {"model_rate_hz": 10.0, "checkpoints": {"scene": "ab" * 32}}
    write_clip_csv(tmp_path / "x.csv", "a clip/1", s, stamp)
    name, st, back = read_clip_csv(tmp_path / "x.csv")
    assert name == "a clip/1" and st == stamp and list(back.columns) == ["ffp", "int"]
    assert bits(back) == bits(s)
    store = ClipStore(tmp_path / "clips", stamp)
    store.save("a clip/1", s)
    assert store.path("a clip/1").parent == tmp_path / "clips"  # the name is quoted into one file name
    assert bits(store.load("a clip/1")) == bits(s)
    assert ClipStore(tmp_path / "clips", {**stamp, "model_rate_hz": 20.0}).load("a clip/1") is None  # stale
    store.path("a clip/1").write_text("garbage\n")
    assert store.load("a clip/1") is None


def test_a_clip_file_with_an_old_stamp_is_still_a_hit(tmp_path):
    """A file written before the stamp's model rate was called ``model_rate_hz`` is read under the current key."""
    s = ClipScores(np.array([1, 3], dtype=np.int64), {"ffp": np.array([0.5, -1.25])})
    sums = {"scene": "cd" * 32}
    old = {"rate_hz": 10.0, "checkpoints": sums}
    store = ClipStore(tmp_path, {"model_rate_hz": 10.0, "checkpoints": sums})
    write_clip_csv(store.path("c"), "c", s, old)
    assert '"rate_hz": 10.0' in store.path("c").read_text().splitlines()[0]
    assert read_clip_csv(store.path("c"))[1] == store.stamp
    assert bits(store.load("c")) == bits(s)
    assert ClipStore(tmp_path, {"model_rate_hz": 20.0, "checkpoints": sums}).load("c") is None


def test_two_workers_give_the_serial_report_bit_for_bit(ray_cluster, data, tmp_path):
    serial = score_clips(data, scorers=fake_load(NAMES), progress=False)
    assert list(serial.scores) == [c.name for c in data] and not serial.failed
    store = ClipStore(tmp_path / "par" / "clips", {"t": 1})
    # The long clip c00 goes first but is held until every short clip's file is written: it finishes last.
    wait = [str(store.path(c.name)) for c in data if c.name != LONG]
    par = score_clips(data, factory=functools.partial(fake_load, NAMES, wait_for=wait), workers=2,
                      worker_threads=1, store=store, progress=False)
    assert par.scored[-1] == LONG and par.scored != [c.name for c in data]  # finishing order differed
    assert list(par.scores) == [c.name for c in data]  # returned in clip order all the same
    for k in serial.scores:
        assert bits(par.scores[k]) == bits(serial.scores[k]), k
    a = report_files(serial.scores, data, tmp_path / "serial")
    b = report_files(par.scores, data, tmp_path / "par")
    assert a == b
    assert json.loads(a["report.json"])["methods"]["Xen-SIB"]["n_frames"] == LONG_T + 5 * SHORT_T
    assert par.calibration.to_dict() == serial.calibration.to_dict()


def test_failed_clip_and_resume(ray_cluster, data, tmp_path):
    clip_dir = tmp_path / "clips"
    good = (clip_dir / "c03" / "tracks.csv").read_text()
    (clip_dir / "c03" / "tracks.csv").write_text("frame,track_id\n1,x\n")  # unreadable tracks: c03 fails
    log = tmp_path / "scored.log"
    factory = functools.partial(fake_load, NAMES, log=str(log))
    store = ClipStore(tmp_path / "out" / "clips", {"t": 1})
    for workers in (None, 2):  # the serial path and the workers both carry on past a failed clip
        first = score_clips(data, scorers=None if workers else factory(), factory=factory, workers=workers,
                            store=store, progress=False)
        assert list(first.failed) == ["c03"] and "c03" not in first.scores and len(first.scores) == 5
        assert not store.path("c03").exists()
    # "Killed half way": two files gone, one written with other checkpoints (stale); c03 repaired.
    (clip_dir / "c03" / "tracks.csv").write_text(good)
    store.path("c01").unlink()
    store.path("c05").unlink()
    ClipStore(store.folder, {"t": 0}).save("c04", first.scores["c04"])
    log.write_text("")
    again = score_clips(data, factory=factory, workers=2, store=store, resume=True, progress=False)
    assert sorted(again.scored) == ["c01", "c03", "c04", "c05"] and not again.failed
    assert sorted(again.cached) == ["c00", "c02"]
    assert log.read_text().count("clip") == 4  # the scorers themselves saw only those four clips
    fresh = score_clips(data, scorers=fake_load(NAMES), progress=False)
    assert report_files(again.scores, data, tmp_path / "r1") == report_files(fresh.scores, data, tmp_path / "r2")
    # Nothing missing: a serial resume scores nothing and gives the same scores.
    log.write_text("")
    done = score_clips(data, scorers=factory(), store=store, resume=True, progress=False)
    assert done.scored == [] and log.read_text() == ""
    assert all(bits(done.scores[k]) == bits(fresh.scores[k]) for k in fresh.scores)


def _evaluate(clips_root: Path, out: Path, *extra: str) -> int:
    from xen_core.cli import main

    return main(["evaluate", "--dataset", str(clips_root), "--format", "clips", "--tracks", "given",
                 "--variants", "S,SIB", "-o", str(out), *extra])


def test_evaluate_cli_workers_and_resume_equal_serial(ray_cluster, tmp_path, monkeypatch, capsys):
    from xen_core.experts import offline

    root = make_clips(tmp_path / "clips", n=4)
    monkeypatch.setattr(offline, "load_scorers", fake_load)
    assert _evaluate(root, tmp_path / "serial") == 0
    assert _evaluate(root, tmp_path / "par", "--workers", "2") == 0
    ref = without_timing(tmp_path / "serial" / "report.json")
    assert without_timing(tmp_path / "par" / "report.json") == ref
    assert (tmp_path / "par" / "scores.csv").read_bytes() == (tmp_path / "serial" / "scores.csv").read_bytes()
    # where the time went: Ray's start and stop only with --workers, every phase a duration
    phases = {k: json.loads((tmp_path / k / "report.json").read_text())["timing"]["phases_s"] for k in ("serial", "par")}
    assert phases["serial"]["workers_start"] == 0.0 and phases["par"]["workers_start"] > 0.0
    assert all(v >= 0.0 for ph in phases.values() for v in ph.values()) and phases["par"]["scoring"] > 0.0
    assert sorted(p.name for p in (tmp_path / "par" / "clips").iterdir()) == [f"c{i:02d}.csv" for i in range(4)]
    # the per-clip plots were drawn on the workers, into this run's folder
    assert sorted(p.name for p in (tmp_path / "par" / "plots").iterdir()) == [f"c{i:02d}.png" for i in range(4)]
    (tmp_path / "par" / "clips" / "c02.csv").unlink()
    assert _evaluate(root, tmp_path / "par", "--workers", "2", "--resume") == 0
    rep = json.loads((tmp_path / "par" / "report.json").read_text())
    assert rep["timing"]["clips_scored"] == 1 and rep["timing"]["clips_read_back"] == 3
    assert without_timing(tmp_path / "par" / "report.json") == ref
    assert "3 read back" in capsys.readouterr().out


def test_without_workers_ray_is_not_imported(tmp_path):
    """The real CLI path (scorers patched to the fakes) in a fresh interpreter: no ``ray`` module, ever."""
    root = make_clips(tmp_path / "clips", n=2)
    code = (f"import sys; sys.path.insert(0, {str(Path(harness.__file__).parent)!r}); import harness as t; "
            "from xen_core.experts import offline; offline.load_scorers = t.fake_load; "
            "from xen_ros.cli import main; "
            f"rc = main(['evaluate', '--dataset', {str(root)!r}, '--format', 'clips', '--tracks', 'given', "
            f"'--variants', 'S', '-o', {str(tmp_path / 'out')!r}]); "
            "import xen_core.cli.calibrate, xen_core.eval.parallel; "
            "print('RC', rc, 'RAY', 'ray' in sys.modules)")
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env, cwd=tmp_path)
    assert "RC 0 RAY False" in p.stdout, p.stderr[-2000:]
    assert (tmp_path / "out" / "clips" / "c01.csv").is_file()


def test_workers_without_ray_says_what_to_install(tmp_path):
    root = make_clips(tmp_path / "clips", n=1)
    code = (f"import sys; sys.modules['ray'] = None; sys.path.insert(0, {str(Path(harness.__file__).parent)!r}); "
            "import harness as t; from xen_core.experts import offline; offline.load_scorers = t.fake_load; "
            "from xen_ros.cli import main; "
            f"sys.exit(main(['evaluate', '--dataset', {str(root)!r}, '--format', 'clips', '--tracks', 'given', "
            f"'-o', {str(tmp_path / 'out')!r}, '--workers', '2']))")
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env, cwd=tmp_path)
    assert p.returncode == 2
    assert p.stderr.strip().splitlines()[-1] == ("xen evaluate: error: --workers needs Ray: pip install 'xen[scale]' "
                                                 "(or pip install 'ray==2.61.0')")


def test_calibrate_clips_workers_equal_serial(ray_cluster, tmp_path, monkeypatch, capsys):
    from xen_core.cli import main
    from xen_core.experts import offline

    root = make_clips(tmp_path / "clips", n=3)
    (root / "c01" / "tracks.csv").unlink(missing_ok=True)  # a clip without tracks: scene only, as serially
    monkeypatch.setattr(offline, "load_scorers", fake_load)
    base = ["calibrate", "--clips", str(root), "--no-progress", "--tracks", "given"]
    assert main([*base, "-o", str(tmp_path / "a.json"), "--save-scores", str(tmp_path / "a.csv")]) == 0
    assert main([*base, "-o", str(tmp_path / "b.json"), "--save-scores", str(tmp_path / "b.csv"),
                 "--workers", "2"]) == 0
    assert (tmp_path / "a.json").read_text() == (tmp_path / "b.json").read_text()
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    (root / "c02" / "tracks.csv").write_text("frame,track_id\n1,x\n")
    capsys.readouterr()
    assert main([*base, "-o", str(tmp_path / "c.json"), "--workers", "2"]) == 2
    assert "1 clip(s) failed, not calibrated: c02: " in capsys.readouterr().err
    assert not (tmp_path / "c.json").exists()


def test_worker_pool_map_keeps_order_and_reports_errors(ray_cluster):
    """``WorkerPool.map`` runs on the actors, returns in the items' order, and a failing call is one XenError."""
    from xen_core.eval.parallel import WorkerPool

    with WorkerPool(lambda: fake_load(["interaction"]), 2, threads=1) as pool:
        assert pool.map(_square, list(range(7))) == [i * i for i in range(7)]
        with pytest.raises(XenError, match="1 of 3 worker call"):
            pool.map(_square, [1, "x", 2])
    assert ray_cluster.is_initialized()  # a pool inside a running Ray instance leaves it running


def _square(v):
    return v * v


def test_evaluate_killed_half_way_resumes_to_the_same_report(tmp_path):
    """``xen evaluate --workers 2`` (the shipped checkpoints) stopped by SIGTERM part way, then rerun with
    ``--resume``, scores only the clips without a file and gives the report of one uninterrupted run."""
    pytest.importorskip("ray", reason="Ray is the optional extra xen[scale] (scripts/setup.sh installs it)")
    import signal

    root = make_clips(tmp_path / "clips", n=12)
    env = {k: v for k, v in os.environ.items() if k not in ("_ROS_WHEELS_BOOTSTRAP_COMPLETE", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = str(REPO)
    base = [sys.executable, "-m", "xen_ros.cli", "evaluate", "--dataset", str(root), "--format", "clips",
            "--tracks", "given", "--variants", "S,SIB", "--no-progress"]
    par = tmp_path / "par"
    p = subprocess.Popen([*base, "-o", str(par), "--workers", "2"], env=env, cwd=tmp_path,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    t = time.monotonic()
    while len(list((par / "clips").glob("*.csv"))) < 2:
        assert p.poll() is None, f"evaluate ended before the kill: {p.stderr.read()[-2000:]}"
        assert time.monotonic() - t < 600, "no clip scored in 10 min"
        time.sleep(0.05)
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=120) != 0
    done = sorted(x.name for x in (par / "clips").glob("*.csv"))
    assert 2 <= len(done) < 12 and not list((par / "clips").glob("*.tmp")), done
    r = subprocess.run([*base, "-o", str(par), "--workers", "2", "--resume"], env=env, cwd=tmp_path,
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    timing = json.loads((par / "report.json").read_text())["timing"]
    assert timing["clips_read_back"] == len(done) and timing["clips_scored"] == 12 - len(done)
    # the uninterrupted reference at the workers' thread budget (1 thread each on 2 cores): the same bits
    ref = subprocess.run([*base, "-o", str(tmp_path / "serial"), "--threads", "1"], env=env, cwd=tmp_path,
                         capture_output=True, text=True, timeout=900)
    assert ref.returncode == 0, ref.stderr[-2000:]
    assert without_timing(par / "report.json") == without_timing(tmp_path / "serial" / "report.json")


def dad_cut(shared: Path, root: Path, clips: tuple[str, ...] = ("000478", "000493"), first: int = 71,
            last: int = 100) -> Path:
    """``root/<clip>/``: frames ``first..last`` of DAD clips (links; the crash at frame 90 inside) with their
    labels and without tracks, so that ``--tracks auto`` runs the front-end on them."""
    for name in clips:
        src, d = shared / "dad" / name, root / name
        d.mkdir(parents=True)
        for f in range(first, last + 1):
            (d / f"{f:03d}.jpg").symlink_to(src / f"{f:03d}.jpg")
        rows = [r for r in (src / "labels.csv").read_text().splitlines()[1:] if first <= int(r.split(",")[1]) <= last]
        (d / "labels.csv").write_text("clip,frame,label\n" + "\n".join(rows) + "\n")
    return root


def test_front_end_on_the_workers_loads_the_detector_once_per_actor(ray_cluster, tmp_path):
    """``auto_tracks``: the process that scores a clip makes its missing front-end tracks first, each actor
    loading the detector once for all its clips; the tracks and the scores are the serial path's."""
    from xen_core.eval.datasets import defer_auto_tracks

    root = make_clips(tmp_path / "clips", n=5)
    for i in range(1, 5):  # four clips of road frames without tracks; c00 (the long one) keeps its own
        (root / f"c0{i}" / "tracks.csv").unlink()
        demo_frames(root / f"c0{i}")
    runs, said = {}, []
    for key, workers in (("serial", None), ("par", 2)):
        clips = load_clips(root)
        todo = defer_auto_tracks(clips, tmp_path / key, say=said.append)
        assert todo == {f"c0{i}": 10.0 for i in range(1, 5)}
        runs[key] = score_clips(clips, scorers=None if workers else fake_load(NAMES),
                                factory=functools.partial(fake_load, NAMES), workers=workers, auto_tracks=todo,
                                progress=False)
    assert sum("runs on the worker that scores it" in m for m in said) == 8
    serial, par = runs["serial"], runs["par"]
    assert not serial.failed and not par.failed
    assert folder_bytes(tmp_path / "par") == folder_bytes(tmp_path / "serial")
    assert all(len(b.splitlines()) > 10 for b in folder_bytes(tmp_path / "serial").values())
    assert all(bits(par.scores[k]) == bits(serial.scores[k]) for k in serial.scores)
    assert sorted(serial.tracks_made) == sorted(par.tracks_made) == [f"c0{i}" for i in range(1, 5)]
    assert [c["detector_loaded"] for c in serial.clips.values() if c["tracks_made"]].count(True) == 1
    loads: dict[int, int] = {}
    for name in par.tracks_made:
        c = par.clips[name]
        assert c["pid"] != os.getpid() and c["node"]
        loads[c["pid"]] = loads.get(c["pid"], 0) + c["detector_loaded"]
    assert set(loads.values()) == {1}, loads  # every actor that made tracks loaded the detector once
    # four clips on at most two actors: one of them made the tracks of two or more with its one detector
    assert max(sum(par.clips[n]["pid"] == pid for n in par.tracks_made) for pid in loads) >= 2


@pytest.mark.slow
def test_tracks_auto_on_the_workers_equal_serial(ray_cluster, shared_data, tmp_path, capsys):
    """``--tracks auto --workers 2`` (the shipped detector and checkpoints, real DAD frames): each clip's
    front-end tracks are made by the actor that scores it, and the cached tracks, ``report.json`` and
    ``scores.csv`` are the serial run's byte for byte; ``xen calibrate --clips --workers 2`` likewise."""
    from xen_core.cli import main

    root = dad_cut(shared_data, tmp_path / "clips")
    base = ["evaluate", "--dataset", str(root), "--format", "clips", "--fps", "20", "--tracks", "auto",
            "--variants", "S,SIB", "--no-progress"]
    assert main([*base, "-o", str(tmp_path / "serial"), "--threads", "1"]) == 0
    assert main([*base, "-o", str(tmp_path / "par"), "--workers", "2"]) == 0
    assert "runs on the worker that scores it" in capsys.readouterr().out
    serial_tracks = folder_bytes(tmp_path / "serial" / "tracks")
    assert list(serial_tracks) == ["000478.tracks.csv", "000493.tracks.csv"]
    assert all(len(b.splitlines()) > 10 for b in serial_tracks.values())  # the detector found road users
    assert folder_bytes(tmp_path / "par" / "tracks") == serial_tracks
    assert without_timing(tmp_path / "par" / "report.json") == without_timing(tmp_path / "serial" / "report.json")
    assert (tmp_path / "par" / "scores.csv").read_bytes() == (tmp_path / "serial" / "scores.csv").read_bytes()
    timing = {k: json.loads((tmp_path / k / "report.json").read_text())["timing"] for k in ("serial", "par")}
    assert timing["serial"]["phases_s"]["tracks"] > 0.0 and not any(
        c["tracks_made"] for c in timing["serial"]["clips"].values())
    par = timing["par"]["clips"]
    assert sorted(par) == ["000478", "000493"] and all(c["tracks_made"] and c["tracks_s"] > 0.0 for c in par.values())
    pids = {c["pid"] for c in par.values()}
    assert len(pids) == 2 and os.getpid() not in pids  # one clip per actor, none in this process
    assert all(c["node"] for c in par.values()) and timing["par"]["phases_s"]["tracks"] < 1.0
    # a second run finds the cached tracks: nothing to make
    assert main([*base, "-o", str(tmp_path / "par"), "--workers", "2"]) == 0
    again = json.loads((tmp_path / "par" / "report.json").read_text())["timing"]["clips"]
    assert not any(c["tracks_made"] for c in again.values())
    assert folder_bytes(tmp_path / "par" / "tracks") == serial_tracks

    # 1.5 s clips: too short for the 1 s history of the temporal novelty, which this test is not about
    cal = ["calibrate", "--clips", str(root), "--input-fps", "20", "--no-progress", "--tracks", "auto",
           "--novelty", "none"]
    assert main([*cal, "-o", str(tmp_path / "a.json"), "--threads", "1", "--save-scores", str(tmp_path / "a.csv")]) == 0
    assert main([*cal, "-o", str(tmp_path / "b.json"), "--workers", "2", "--save-scores", str(tmp_path / "b.csv")]) == 0
    assert folder_bytes(tmp_path / "a.tracks") == folder_bytes(tmp_path / "b.tracks") == serial_tracks
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    assert (tmp_path / "a.json").read_text() == (tmp_path / "b.json").read_text()
