"""python -m wfc.batch on a local Dask cluster of two workers over generated meshes: a broken
file, a worker that dies on a file, a resumed run, decode and bench."""

import csv
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("distributed")

import wfc  # noqa: E402
from wfc import batch  # noqa: E402
from meshes import ALL, assert_same_mesh, attributed_ply  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def last_rows(path):
    return {r["file"]: r for r in rows(path)}  # a file's last row is its state


def run_batch(*args, crash=None):
    env = dict(os.environ)
    env.pop(batch._CRASH_ENV, None)
    if crash:
        env[batch._CRASH_ENV] = crash
    return subprocess.run([sys.executable, "-m", "wfc.batch", *map(str, args)], env=env, capture_output=True,
                          text=True, timeout=300)


@pytest.fixture
def dataset(tmp_path):
    """Meshes in nested directories and all four formats, one broken file, one that kills its
    worker."""
    src = tmp_path / "in"
    files = {}
    for k, (name, make) in enumerate(sorted(ALL.items())):
        v, f = make()
        ext = ["ply", "obj", "off", "stl"][k % 4]
        if ext == "stl":
            v, f = ALL["icosphere"](2)  # STL welds equal corners: a mesh without repeated positions
        rel = Path("sub" if k % 2 else "", f"{name}.{ext}")
        (src / rel).parent.mkdir(parents=True, exist_ok=True)
        wfc.save(src / rel, wfc.Mesh(v, f))
        files[str(rel)] = wfc.load(src / rel)
    (src / "broken.ply").write_bytes(b"ply\nformat ascii 1.0\nelement vertex 9\nend_header\n")
    v, f = ALL["torus"]()
    wfc.save(src / "sub" / "crash_me.obj", wfc.Mesh(v, f))
    (src / "notes.txt").write_text("not a mesh")
    return src, files


def check_outputs(out, files):
    for rel, mesh in files.items():
        data = (out / (rel + ".wfc")).read_bytes()
        assert_same_mesh(mesh.vertices, mesh.faces, wfc.decode(data), wfc.info(data), keep_order=False)


def test_batch_encodes_reports_failures_and_resumes(dataset, tmp_path):
    src, files = dataset
    out = tmp_path / "out"
    r = run_batch(src, out, "--workers", 2, crash="crash_me")
    assert r.returncode == 1, r.stderr
    summary = out / "summary.csv"
    state = last_rows(summary)
    assert set(state) == set(files) | {"broken.ply", os.path.join("sub", "crash_me.obj")}
    for rel in files:
        row = state[rel]
        # "skipped" too: a result held by the worker that died is computed again, and then
        # finds the output that its first run wrote.
        assert row["status"] in ("encoded", "skipped"), row
        assert int(row["output_bytes"]) == (out / (rel + ".wfc")).stat().st_size
        assert int(row["input_bytes"]) == (src / rel).stat().st_size
        assert float(row["bits_per_vertex"]) > 0 and float(row["seconds"]) > 0 and row["error"] == ""
        assert int(row["corrections"]) == wfc.info(out / (rel + ".wfc")).correction_count
    assert state["broken.ply"]["status"] == "failed" and state["broken.ply"]["error"].startswith("malformed_file")
    crashed = state[os.path.join("sub", "crash_me.obj")]
    assert crashed["status"] == "failed" and crashed["error"].startswith("worker_died"), crashed
    assert not (out / "broken.ply.wfc").exists() and not (out / "sub" / "crash_me.obj.wfc").exists()
    check_outputs(out, files)

    # Resume after an interruption: one output lost, one cut short, a temporary file left behind.
    lost, cut = sorted(files)[0], sorted(files)[1]
    (out / (lost + ".wfc")).unlink()
    data = (out / (cut + ".wfc")).read_bytes()
    (out / (cut + ".wfc")).write_bytes(data[: len(data) // 2])
    stale = out / (cut + ".wfc.tmp-abc123")
    stale.write_bytes(b"partial")
    before = len(rows(summary))
    r = run_batch(src, out, "--workers", 2)  # the crash is gone: that file now encodes
    assert r.returncode == 1, r.stderr  # broken.ply still fails
    new = rows(summary)[before:]
    assert len(new) == len(files) + 2
    status = {row["file"]: row["status"] for row in new}
    assert status[lost] == "encoded" and status[cut] == "encoded"
    assert status[os.path.join("sub", "crash_me.obj")] == "encoded"
    assert all(status[rel] == "skipped" for rel in files if rel not in (lost, cut))
    assert not stale.exists()
    check_outputs(out, files)

    # decode: every .wfc back to a mesh file equal to the input (STL: the same faces).
    dec = tmp_path / "dec"
    r = run_batch("decode", out, dec, "--workers", 2)
    assert r.returncode == 0, r.stderr
    for rel, mesh in files.items():
        back = wfc.load(dec / rel)
        if rel.endswith(".stl"):
            assert back.face_count == mesh.face_count
        else:
            assert_same_mesh(mesh.vertices, mesh.faces, back, wfc.info(out / (rel + ".wfc")), keep_order=False)
    assert {r["status"] for r in rows(dec / "summary.csv")} == {"decoded"}
    r = run_batch("decode", out, dec, "--workers", 2, "--format", "obj")
    assert r.returncode == 0, r.stderr
    assert (dec / "sub" / "crash_me.obj").exists() and (dec / "broken.obj").exists() is False


def test_batch_keeps_a_bounded_number_of_tasks_in_flight(tmp_path):
    src, out = tmp_path / "in", tmp_path / "out"
    src.mkdir()
    v, f = ALL["grid_with_hole"]()
    n = 24
    for i in range(n):
        wfc.save(src / f"m{i:02}.ply", wfc.Mesh(v + i, f))
    summary = out / "summary.csv"
    in_flight = 3
    ahead = []

    def jobs():
        for i in range(n):
            written = max(0, len(rows(summary))) if summary.exists() else 0
            ahead.append(i - written)
            rel = f"m{i:02}.ply"
            yield str(src / rel), str(out / (rel + ".wfc")), rel

    args = batch._parser("encode").parse_args([str(src), str(out), "--workers", "2", "--in-flight", str(in_flight),
                                               "--quiet"])
    failed = batch.run(batch.encode_file, jobs(), n, {"quantization_bits": 14}, batch.ENCODE_COLUMNS, str(summary),
                       args)
    assert failed == 0 and len(rows(summary)) == n
    assert max(ahead) <= in_flight  # never more than in_flight submitted and not yet finished


def test_bench_compares_with_dracopy(tmp_path):
    pytest.importorskip("DracoPy")
    src = tmp_path / "in"
    src.mkdir()
    for name in ("torus", "icosphere", "grid_with_hole"):
        v, f = ALL[name]()
        wfc.save(src / f"{name}.ply", wfc.Mesh(v, f))
    r = run_batch("bench", src, "--csv", tmp_path / "bench.csv", "--repeat", 1, "-q", 11)
    assert r.returncode == 0, r.stderr
    table = rows(tmp_path / "bench.csv")
    assert len(table) == 3 and all(row["status"] == "ok" for row in table)
    for row in table:
        assert int(row["wfc_bytes"]) > 0 and int(row["draco_bytes"]) > 0
        assert float(row["size_ratio"]) == pytest.approx(int(row["wfc_bytes"]) / int(row["draco_bytes"]), rel=1e-3)
    assert "size wfc / Draco" in r.stdout


def test_encode_task_carries_and_verifies_the_attributes_the_loader_reads(tmp_path):
    v, f = ALL["icosphere"](2)
    attributed_ply(tmp_path / "m.ply", v, f)
    mesh = wfc.load(tmp_path / "m.ply")
    if not mesh.attributes:
        pytest.skip("the mesh-file library (wfc::io) reads no vertex attributes yet")
    out = tmp_path / "out" / "m.ply.wfc"
    options = {"quantization_bits": 14, "level": 7, "keep_order": False, "lossless": True}
    row = batch.encode_file(str(tmp_path / "m.ply"), str(out), "m.ply", options)
    assert row["status"] == "encoded", row
    decoded = wfc.load(out)
    assert list(decoded.attributes) == list(mesh.attributes) and decoded.attribute_kinds == mesh.attribute_kinds
    wfc.verify(mesh.vertices, mesh.faces, decoded, attributes=wfc._mesh_attributes(mesh), lossless=True)
    # An output without the attributes is not up to date: encoded again, not skipped.
    wfc.save(out, wfc.Mesh(mesh.vertices, mesh.faces), lossless=True)
    os.utime(out, (os.stat(tmp_path / "m.ply").st_mtime + 10,) * 2)
    assert batch.encode_file(str(tmp_path / "m.ply"), str(out), "m.ply", options)["status"] == "encoded"
    assert batch.encode_file(str(tmp_path / "m.ply"), str(out), "m.ply", options)["status"] == "skipped"


def test_decode_task_leaves_out_what_the_format_cannot_hold_and_resumes(tmp_path):
    v, f = ALL["icosphere"](2)
    attributes = {"normal": v / np.linalg.norm(v, axis=1, keepdims=True), "quality": np.arange(len(v), dtype=np.uint16)}
    wfc.save(tmp_path / "m.wfc", wfc.Mesh(v, f), attributes=attributes, lossless=True, keep_order=True)
    for ext, kept in (("obj", ["normal"]), ("ply", ["normal", "quality"])):
        out = tmp_path / "out" / f"m.{ext}"
        row = batch.decode_file(str(tmp_path / "m.wfc"), str(out), "m.wfc", {})
        assert row["status"] == "decoded", row
        assert list(wfc.load(out).attributes) == kept
        assert batch.decode_file(str(tmp_path / "m.wfc"), str(out), "m.wfc", {})["status"] == "skipped"
