"""The Python module (python/): its results, against the command line's on the same file, its
errors, its cancellation and its memory. Run by CTest (python.pytest) with PYTHONPATH at the
built package and SHARPLINES_CLI at the tool; or by hand:
    PYTHONPATH=build/python SHARPLINES_CLI=build/sharplines /usr/bin/python3 -m pytest tests/python
"""
import json
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import sharplines

CLI = os.environ.get("SHARPLINES_CLI", "sharplines")


def cli(*args):
    return subprocess.run([CLI, *map(str, args)], check=True, capture_output=True, text=True)


@pytest.fixture(scope="module")
def cube():
    return sharplines.generate("cube")


@pytest.fixture(scope="module")
def cube_file(tmp_path_factory):
    d = tmp_path_factory.mktemp("cube")
    cli("generate", "cube", "-o", d / "cube.ply", "--gt", d / "cube_gt.obj")
    return d


def test_cube_has_twelve_curves_on_five_cycles(cube):
    r = sharplines.detect(cube.points)
    assert len(r.lines) == 12
    assert r.report["lines"]["cycles"] == 5
    assert r.report["lines"]["junctions"] == 8
    assert r.report["lines"]["endpoints"] == 0
    assert all(k == "sharp" for k in r.lines.kinds)
    assert [c.shape[1] for c in r.curves] == [3] * 12
    n = len(cube.points)
    assert r.normals.shape == (n, 3) and r.normals.dtype == np.float32
    assert np.allclose(np.linalg.norm(r.normals, axis=1), 1.0, atol=1e-5)
    assert r.cluster.shape == (n,) and r.cluster.min() >= 0
    assert r.cluster.max() + 1 == len(r.cluster_size) and r.cluster_size.sum() == n
    assert not r.border.any() and not r.outlier.any()
    # Six faces: six clusters hold most points, and each has the normal of its face.
    big = np.argsort(r.cluster_size)[-6:]
    assert r.cluster_size[big].sum() > 0.8 * n
    for c in big:
        m = np.abs(r.normals[r.cluster == c]).mean(axis=0)  # unoriented: compared as |n|
        assert m.max() > 0.99
    scores = sharplines.evaluate(r, cube.ground_truth)
    assert scores["f1"] > 0.95
    assert scores["predicted"]["cycles"] == 5
    # The six graphs, as the report counts them; the last one's edges are the lines'.
    assert list(r.stages) == [s["name"] for s in r.report["stages"]]
    for s in r.report["stages"]:
        g = r.stages[s["name"]]
        assert g["positions"].shape == (s["vertices"], 3) and g["edges"].shape == (s["edges"], 2)
        assert g["size"].shape == g["large"].shape == (s["vertices"],)
    last = r.stages["G_smooth"]
    assert len(last["edges"]) == sum(len(c) - (0 if closed else 1) for c, closed in zip(r.lines, r.lines.closed))
    assert np.allclose(np.sort(last["positions"][np.unique(last["edges"])], axis=0), np.sort(r.lines.positions, axis=0))


def test_each_cube_curve_knows_its_two_faces_convex_at_ninety_degrees(cube, tmp_path):
    r = sharplines.detect(cube.points)
    lines = r.lines
    assert lines.faces.shape == (12, 2)
    assert len({tuple(f) for f in lines.faces}) == 12  # each edge its own pair of faces
    assert (lines.faces[:, 0] < lines.faces[:, 1]).all()
    big = set(np.argsort(r.cluster_size)[-6:].tolist())  # the six faces are the six big clusters
    assert set(lines.faces.ravel().tolist()) == big
    assert np.allclose(lines.dihedral, 90.0, atol=3.0)
    assert lines.convexity == ["convex"] * 12
    n = lines.side_normals
    assert n.shape == (len(lines.positions), 6)
    known = np.abs(n[:, :3]).sum(axis=1) > 0
    assert known.sum() > 0.8 * len(n)
    centre = cube.points.mean(axis=0)
    for side in (n[known, :3], n[known, 3:]):  # unit and outward
        assert np.allclose(np.linalg.norm(side, axis=1), 1.0, atol=1e-6)
        assert ((side * (lines.positions[known] - centre)).sum(axis=1) > 0).all()
    entries = r.report["curves"]
    assert [e["convexity"] for e in entries] == lines.convexity
    assert [e["faces"] for e in entries] == lines.faces.tolist()
    for ext in ("ply", "obj"):  # the files keep it
        lines.write(tmp_path / f"l.{ext}")
        back = sharplines.read_lines(tmp_path / f"l.{ext}")
        assert sorted(map(tuple, back.faces.tolist())) == sorted(map(tuple, lines.faces.tolist()))
        assert back.convexity == ["convex"] * 12


def test_a_cloud_too_large_for_the_memory_is_refused_as_the_command_line_refuses_it(cube, monkeypatch):
    monkeypatch.setenv("SHARPLINES_MEM_AVAILABLE", "1000000")  # 1 MB: stands in for MemAvailable
    with pytest.raises(MemoryError) as e:
        sharplines.detect(cube.points, name="cube.ply")
    message = str(e.value)
    assert message.startswith("cube.ply: ") and "force=True" in message and "--force" not in message
    assert len(sharplines.detect(cube.points, force=True).lines) == 12
    monkeypatch.setenv("SHARPLINES_MEM_AVAILABLE", "lots")
    with pytest.raises(ValueError, match="SHARPLINES_MEM_AVAILABLE"):
        sharplines.detect(cube.points)


def test_float32_float64_and_lists_give_the_same_lines(cube):
    a = sharplines.detect(cube.points)
    b = sharplines.detect(cube.points.astype(np.float32).astype(np.float64))
    c = sharplines.detect(cube.points.astype(np.float32))
    assert np.array_equal(b.lines.positions, c.lines.positions)
    assert len(a.lines) == len(c.lines)
    d = sharplines.detect(cube.points[:2000].tolist())
    e = sharplines.detect(cube.points[:2000])
    assert np.array_equal(d.lines.positions, e.lines.positions)


def test_same_lines_as_the_command_line_bit_for_bit(cube_file, tmp_path):
    for ext in ("obj", "ply"):
        cli("detect", cube_file / "cube.ply", "-o", tmp_path / f"cli.{ext}", "--report", tmp_path / "cli.json")
        r = sharplines.detect(sharplines.read_points(cube_file / "cube.ply"))
        r.lines.write(tmp_path / f"py.{ext}")
        assert (tmp_path / f"py.{ext}").read_bytes() == (tmp_path / f"cli.{ext}").read_bytes()
    report = json.loads((tmp_path / "cli.json").read_text())
    for key in ("lines", "measure", "segmentation", "parameters", "stages", "curves"):
        got, want = r.report[key], report[key]
        if key == "stages":
            got = [{k: v for k, v in s.items() if k != "seconds"} for s in got]
            want = [{k: v for k, v in s.items() if k != "seconds"} for s in want]
        assert got == want, key
    # Read back, the CLI's file is what the module holds.
    back = sharplines.read_lines(tmp_path / "cli.ply")
    assert len(back) == len(r.lines)
    assert np.allclose(np.sort(back.positions, axis=0), np.sort(r.lines.positions, axis=0), atol=1e-6)


def test_keywords_are_the_command_line_options(cube_file, tmp_path):
    names = {p["name"]: p for p in sharplines.parameters()}
    assert names["k"]["default"] == 20 and names["dmax"]["default"] == 5 and names["smooth"]["default"] == "snap"
    assert names["noise_threshold"]["key"] == "noise.threshold"
    cli("detect", cube_file / "cube.ply", "-o", tmp_path / "cli.obj", "--dmax", 7, "--alpha", 7.5, "--smooth", "taubin",
        "--no-border", "--report", tmp_path / "cli.json")
    r = sharplines.detect(sharplines.read_points(cube_file / "cube.ply"), dmax=7, alpha=7.5, smooth="taubin",
                          border=False)
    r.lines.write(tmp_path / "py.obj")
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()
    assert r.report["parameters"] == json.loads((tmp_path / "cli.json").read_text())["parameters"]
    assert r.report["parameters"]["noise"]["alpha_auto"] is False  # alpha given: used as is
    # A report fed back (config=) reproduces the run; keywords win over it.
    again = sharplines.detect(sharplines.read_points(cube_file / "cube.ply"), config=tmp_path / "cli.json")
    assert again.report["parameters"] == r.report["parameters"]
    over = sharplines.detect(sharplines.read_points(cube_file / "cube.ply"), config={"prune": {"d_max": 6}}, dmax=8)
    assert over.report["parameters"]["prune"]["d_max"] == 8


def test_bad_input_raises_with_the_command_lines_message(tmp_path, cube):
    with pytest.raises(ValueError, match=r"^points: has 3 usable points; the method needs at least 4$"):
        sharplines.detect(np.zeros((3, 3)))
    # The command line says the same of a file of 3 points.
    f = tmp_path / "three.xyz"
    f.write_text("0 0 0\n1 0 0\n0 1 0\n")
    run = subprocess.run([CLI, "detect", f, "-o", tmp_path / "l.obj"], capture_output=True, text=True)
    assert run.returncode == 2
    assert run.stderr.strip() == f"sharplines: error: {f}: has 3 usable points; the method needs at least 4"
    with pytest.raises(ValueError, match=r"expected an \(N, 3\) array of x, y, z coordinates, got shape \(5, 2\)"):
        sharplines.detect(np.zeros((5, 2)))
    with pytest.raises(ValueError, match=r"got shape \(6,\)"):
        sharplines.detect(np.zeros(6))
    with pytest.raises(ValueError, match="expected an"):
        sharplines.detect("not points")
    p = cube.points.copy()
    p[7, 2] = np.nan
    with pytest.raises(ValueError, match=r"^points: point 7 has a non-finite coordinate"):
        sharplines.detect(p)
    with pytest.raises(ValueError, match=r"^--dmax must be at least 1 \(got 0\)$"):
        sharplines.detect(cube.points, dmax=0)
    run = subprocess.run([CLI, "detect", f, "-o", tmp_path / "l.obj", "--dmax", "0"], capture_output=True, text=True)
    assert run.stderr.strip() == "sharplines: error: --dmax must be at least 1 (got 0)"
    with pytest.raises(TypeError, match="unexpected keyword argument 'd_max'"):
        sharplines.detect(cube.points, d_max=3)
    with pytest.raises(TypeError, match="k must be a whole number"):
        sharplines.detect(cube.points, k=20.5)
    with pytest.raises(TypeError, match="border must be True or False"):
        sharplines.detect(cube.points, border=1)
    with pytest.raises(ValueError, match="--smooth must be none, taubin or snap"):
        sharplines.detect(cube.points, smooth="bilateral")
    with pytest.raises(ValueError, match="nothing.ply"):
        sharplines.read_points(tmp_path / "nothing.ply")
    with pytest.raises(ValueError, match="unknown parameter 'prune.dmax'"):
        sharplines.detect(cube.points, config={"prune": {"dmax": 3}})


def test_progress_hears_the_stages_and_false_cancels(cube):
    seen = []
    r = sharplines.detect(cube.points, progress=lambda stage, done, total: seen.append(stage))  # None: go on
    assert seen[0] == "order" and "step 1" in seen and seen[-1] == "graph"
    assert len(r.lines) == 12
    told = []

    def stop_in_step1(stage, done, total):
        told.append(stage)
        return not (stage == "step 1" and done > 0)

    with pytest.raises(sharplines.Cancelled, match="cancelled during step 1"):
        sharplines.detect(cube.points, progress=stop_in_step1)
    assert told[-1] == "step 1"  # nothing was called after the False

    def fails(stage, done, total):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        sharplines.detect(cube.points, progress=fails)


def test_ctrl_c_stops_the_run_with_keyboard_interrupt(cube):
    # SIGINT arrives while the C++ pipeline runs (sent from the callback at step 1, as a
    # terminal would send it): the run stops at its next look at the signals.
    told = []

    def interrupt(stage, done, total):
        told.append(stage)
        if stage == "step 1" and done > 0 and told.count("step 1") == 2:
            os.kill(os.getpid(), signal.SIGINT)
        return True

    with pytest.raises(KeyboardInterrupt):
        sharplines.detect(cube.points, progress=interrupt)
    assert "graph" not in told
    assert len(sharplines.detect(cube.points[:3000]).lines) > 0  # and the module still works


def test_the_run_lets_other_python_threads_go_on():
    # The interpreter is told not to take the GIL from a thread that holds it (a switch
    # interval of an hour), so this thread can count only while the run has let the GIL go.
    # It counts from the run's first progress call (the run is then inside the C++ pipeline)
    # to its end, giving the GIL back at each count (sleep(0)) for the run's progress relay.
    # Held for the run, the count would be 0: nothing here can run until the run is over.
    points = sharplines.generate("cube", points=20000).points
    counts, started, done = [0], threading.Event(), threading.Event()

    def run():
        sharplines.detect(points, progress=lambda stage, d, t: started.set())
        done.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(3600)
    try:
        t = threading.Thread(target=run)
        t.start()
        started.wait()
        while not done.is_set():
            counts[0] += 1
            time.sleep(0)
        t.join()
    finally:
        sys.setswitchinterval(interval)
    assert counts[0] > 10


def rss_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def test_no_memory_leaks_over_a_hundred_calls():
    shape = sharplines.generate("cube", points=4000)
    for _ in range(10):  # the allocator's and numpy's pools settle first
        sharplines.detect(shape.points)
    before = rss_kib()
    for _ in range(100):
        r = sharplines.detect(shape.points)
        sharplines.evaluate(r, shape.ground_truth)
    grown = rss_kib() - before
    # One call's results are about 4000 x 45 bytes = 180 KiB: a leak of them would be 17 MiB.
    assert grown < 4 * 1024, f"RSS grew by {grown} KiB over 100 calls"


def test_generate_sample_and_evaluate(tmp_path):
    s = sharplines.generate("cylinders", points=8000, noise=0.3, seed=4)
    assert s.points.shape == (8000, 3) and s.normals.shape == (8000, 3) and s.spacing > 0
    assert len(s.ground_truth) > 0 and s.ground_truth.spacing == s.spacing
    perfect = sharplines.evaluate(s.ground_truth, s.ground_truth)
    assert perfect["f1"] == 1.0 and perfect["chamfer"] < 1e-12
    # A cube written as a mesh (OFF) and sampled: 12 sharp creases.
    v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = [t for a, b, c, d in faces for t in ((a, b, c), (a, c, d))]
    off = tmp_path / "cube.off"
    off.write_text("OFF\n8 12 0\n" + "".join(f"{x} {y} {z}\n" for x, y, z in v) +
                   "".join(f"3 {a} {b} {c}\n" for a, b, c in tris))
    m = sharplines.sample(off, points=12000, seed=2)
    assert m.points.shape == (12000, 3)
    assert len(m.ground_truth.of_kind("sharp")) == 12
    assert abs(m.ground_truth.length() - 12.0) < 1e-9
    r = sharplines.detect(m.points)
    assert sharplines.evaluate(r, m.ground_truth, which="sharp")["f1"] > 0.9
    with pytest.raises(ValueError, match="which must be"):
        sharplines.evaluate(r, m.ground_truth, which="round")
    # Scanned from three positions above: the bottom face unseen, its square is border.
    sc = sharplines.scan(off, points=30000, positions=[[3, 0.5, 3], [-1, 3.1, 3], [-1, -2.1, 3]], mixed_pixels=0.01)
    assert len(sc.points) == len(sc.view) == len(sc.mixed) and 0 < sc.mixed.sum() < 0.02 * len(sc.points)
    assert abs(sum(np.linalg.norm(np.diff(c, axis=0), axis=1).sum() for c in sc.ground_truth.of_kind("sharp")) - 8) < 1e-9
    assert abs(sum(np.linalg.norm(np.diff(c, axis=0), axis=1).sum() for c in sc.ground_truth.of_kind("border")) - 4) < 1e-9
    with pytest.raises(ValueError, match="--mixed-pixels must be between 0 and 0.2"):
        sharplines.scan(off, mixed_pixels=0.5)
