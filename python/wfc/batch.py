"""Batch compression of whole directories on a Dask cluster (``pip install wfc[batch]``).

    python -m wfc.batch [encode] IN_DIR OUT_DIR [-q BITS] [--level N] [--keep-order] [--lossless]
                        [--grid X,Y,Z,STEP] [--reconstruct M] [cluster options]
    python -m wfc.batch decode IN_DIR OUT_DIR [--format EXT] [cluster options]
    python -m wfc.batch bench IN_DIR [-q BITS] [--level N] [--draco-level N] [--repeat R] [cluster options]

``encode`` compresses every mesh file under IN_DIR (.ply .obj .off .stl, any depth) to
OUT_DIR/<same relative path>.wfc (``bunny.ply`` -> ``bunny.ply.wfc``). ``decode`` turns every
.wfc file under IN_DIR back into a mesh file (``bunny.ply.wfc`` -> ``bunny.ply``; ``--format``
sets the extension), leaving out, as ``wfc decode`` does, an attribute the format cannot hold.
``bench`` runs wfc and DracoPy on the same files (DracoPy at compression level 7 unless
``--draco-level``, its default being 1, and the same quantization bits) and writes sizes and
times.

Cluster: a local one with ``--workers N`` processes of one thread each (default: one per core),
or an existing one with ``--scheduler tcp://HOST:PORT``. The workers of an existing cluster need
the same wfc version as this client (checked at start) and the same view of IN_DIR and OUT_DIR
(the paths are passed as absolute paths), e.g. a shared file system.

Each file is one task; at most ``--in-flight`` tasks (default four per worker thread) are
submitted at a time, so the number of files never becomes the number of futures. Each output
is written atomically (a temporary file beside it, then a rename), and, for ``encode``, is read
back, decoded and compared with the input before the rename. An output already present, not
older than its input and valid (for ``encode``: it decodes to the input; for ``decode``: it
reads back as the decoded mesh) is skipped, so an interrupted run resumes where it stopped. A
file that fails, a worker that dies on it included, is reported as that file's error and the
others go on. (The results of the other tasks a dead worker held are computed again; such a
file may then report "skipped" for the output its first run wrote.) Each file's row is appended to the summary CSV (``--summary``, default
OUT_DIR/summary.csv) as it finishes; after several runs a file's last row is its state. The exit
code is 0 when every file is encoded or skipped, 1 when one failed, 2 for a usage error.
"""

from __future__ import annotations

import argparse
import csv
import glob
import math
import os
import statistics
import sys
import tempfile
import time
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence, Tuple

import numpy as np

import wfc

# Fault injection for the tests: a worker that picks up a file whose relative path contains
# this string exits at once (os._exit), as a crash in native code would end it.
_CRASH_ENV = "WFC_BATCH_TEST_CRASH"

ENCODE_COLUMNS = ["file", "status", "input_bytes", "output_bytes", "vertices", "faces", "bits_per_vertex",
                  "corrections", "seconds", "error"]
DECODE_COLUMNS = ["file", "status", "input_bytes", "output_bytes", "vertices", "faces", "seconds", "error"]
BENCH_COLUMNS = ["file", "status", "vertices", "faces", "input_bytes", "wfc_bytes", "draco_bytes", "size_ratio",
                 "wfc_bits_per_vertex", "draco_bits_per_vertex", "wfc_encode_s", "wfc_decode_s", "draco_encode_s",
                 "draco_decode_s", "draco_same_faces", "error"]


# ---------------------------------------------------------------- tasks (run on the workers)


def _maybe_crash(rel: str) -> None:
    marker = os.environ.get(_CRASH_ENV)
    if marker and marker in rel:
        os._exit(70)


def _error_text(e: BaseException) -> str:
    if isinstance(e, wfc.WfcError):
        return f"{e.name}: {e.message}"
    return f"{type(e).__name__}: {e}"


def _remove_stale_temporaries(out_path: str) -> None:
    # Left by an interrupted run; only this task writes this output.
    for stale in glob.glob(glob.escape(out_path) + ".tmp-*"):
        try:
            os.unlink(stale)
        except OSError:
            pass


def _write_checked(out_path: str, data: bytes, check: Callable[[str], None]) -> None:
    """Write data to a temporary file beside out_path, run check on it, then rename."""
    directory = os.path.dirname(out_path)
    os.makedirs(directory, exist_ok=True)
    _remove_stale_temporaries(out_path)
    fd, temp = tempfile.mkstemp(prefix=os.path.basename(out_path) + ".tmp-", dir=directory)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(temp, 0o666 & ~mask)
        check(temp)
        os.replace(temp, out_path)
    except BaseException:
        try:
            os.unlink(temp)
        except OSError:
            pass
        raise


def _up_to_date(out_path: str, in_path: str) -> bool:
    try:
        return os.stat(out_path).st_mtime >= os.stat(in_path).st_mtime
    except OSError:
        return False


def _verify_options(options: Dict[str, Any]) -> Dict[str, Any]:
    return {k: options[k] for k in ("quantization_bits", "keep_order", "lossless", "grid") if k in options}


def _header_matches(info: wfc.StreamInfo, options: Dict[str, Any]) -> bool:
    lossless = bool(options.get("lossless", False))
    if info.lossless != lossless or info.keep_order != bool(options.get("keep_order", False)):
        return False
    return lossless or info.quantization_bits == options.get("quantization_bits", 14)


def encode_file(in_path: str, out_path: str, rel: str, options: Dict[str, Any]) -> Dict[str, Any]:
    """Compress one mesh file into out_path (the task of ``encode``); returns its summary row."""
    start = time.perf_counter()
    row: Dict[str, Any] = {"file": rel, "status": "failed", "error": ""}
    try:
        row["input_bytes"] = os.path.getsize(in_path)
        _maybe_crash(rel)
        mesh = wfc.load(in_path)
        row["vertices"], row["faces"] = mesh.vertex_count, mesh.face_count
        attributes = wfc._mesh_attributes(mesh)  # what the loader read, with its kinds
        data = None
        if _up_to_date(out_path, in_path):
            try:
                existing = wfc._read_bytes(out_path)
                info = wfc.info(existing)
                if _header_matches(info, options):
                    wfc.verify(mesh.vertices, mesh.faces, wfc.decode(existing), attributes=attributes,
                               **_verify_options(options))
                    data, row["status"] = existing, "skipped"
            except wfc.WfcError:
                data = None  # not valid: encoded again
        if data is None:
            data = wfc.encode(mesh.vertices, mesh.faces, attributes=attributes, **options)

            def check(temp: str) -> None:
                decoded = wfc.decode(wfc._read_bytes(temp))
                wfc.verify(mesh.vertices, mesh.faces, decoded, attributes=attributes, **_verify_options(options))

            _write_checked(out_path, data, check)
            row["status"] = "encoded"
        info = wfc.info(data)
        row["output_bytes"] = len(data)
        row["bits_per_vertex"] = round(info.bits_per_vertex, 4)
        row["corrections"] = info.correction_count
    except Exception as e:
        row["status"], row["error"] = "failed", _error_text(e)
    row["seconds"] = round(time.perf_counter() - start, 6)
    return row


def _same_mesh_file(mesh: wfc.Mesh, path: str, ext: str, dropped: int = 0) -> bool:
    """Does the file read back as the mesh, but for the ``dropped`` attributes its format cannot
    hold?"""
    back = wfc.load(path)
    if ext == "stl":  # no indices: vertex identity and unreferenced vertices are not kept
        return back.face_count == mesh.face_count
    kept = [k for k in mesh.attributes if k in back.attributes]
    return (np.array_equal(back.vertices, mesh.vertices) and np.array_equal(back.faces, mesh.faces)
            and list(back.attributes) == kept and len(kept) == len(mesh.attributes) - dropped
            and all(np.array_equal(back.attributes[k], mesh.attributes[k],
                                   equal_nan=mesh.attributes[k].dtype.kind == "f") for k in kept))


def decode_file(in_path: str, out_path: str, rel: str, options: Dict[str, Any]) -> Dict[str, Any]:
    """Decode one .wfc file into the mesh file out_path (the task of ``decode``)."""
    start = time.perf_counter()
    row: Dict[str, Any] = {"file": rel, "status": "failed", "error": ""}
    try:
        row["input_bytes"] = os.path.getsize(in_path)
        _maybe_crash(rel)
        mesh = wfc.decode(wfc._read_bytes(in_path))
        row["vertices"], row["faces"] = mesh.vertex_count, mesh.face_count
        ext = wfc._extension(out_path)
        # As `wfc decode`: an attribute the format cannot hold is left out.
        data, dropped = wfc._wfc.write_mesh(mesh.vertices, mesh.faces,
                                            wfc._attributes(wfc._mesh_attributes(mesh), mesh.vertex_count), ext, True)
        skipped = False
        if _up_to_date(out_path, in_path):
            try:
                skipped = _same_mesh_file(mesh, out_path, ext, len(dropped))
            except wfc.WfcError:
                skipped = False
        if skipped:
            row["status"] = "skipped"
        else:

            def check(temp: str) -> None:
                # The temporary name has no mesh extension: read it as the target's format.
                os.rename(temp, temp + "." + ext)
                try:
                    if not _same_mesh_file(mesh, temp + "." + ext, ext, len(dropped)):
                        raise wfc.InvalidMesh(f"{out_path}: the written file does not read back as the decoded mesh")
                finally:
                    os.rename(temp + "." + ext, temp)

            _write_checked(out_path, data, check)
            row["status"] = "decoded"
        row["output_bytes"] = os.path.getsize(out_path)
    except Exception as e:
        row["status"], row["error"] = "failed", _error_text(e)
    row["seconds"] = round(time.perf_counter() - start, 6)
    return row


def _median_seconds(fn: Callable[[], Any], repeat: int) -> Tuple[float, Any]:
    times, result = [], None
    for _ in range(max(1, repeat)):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), result


def _face_multiset(vertices: np.ndarray, faces: np.ndarray) -> List[Tuple]:
    # Faces as corner positions, each rotated to start at its smallest corner (winding kept).
    corners = [tuple(map(tuple, vertices[f])) for f in faces]
    out = []
    for c in corners:
        k = c.index(min(c))
        out.append(c[k:] + c[:k])
    return sorted(out)


def bench_file(in_path: str, out_path: str, rel: str, options: Dict[str, Any]) -> Dict[str, Any]:
    """wfc and DracoPy on one file, same quantization (the task of ``bench``)."""
    import DracoPy

    row: Dict[str, Any] = {"file": rel, "status": "failed", "error": ""}
    try:
        row["input_bytes"] = os.path.getsize(in_path)
        mesh = wfc.load(in_path)
        n, m = mesh.vertex_count, mesh.face_count
        row["vertices"], row["faces"] = n, m
        q, level, repeat = options["quantization_bits"], options["level"], options["repeat"]
        enc_s, data = _median_seconds(lambda: wfc.encode(mesh.vertices, mesh.faces, quantization_bits=q, level=level),
                                      repeat)
        dec_s, decoded = _median_seconds(lambda: wfc.decode(data), repeat)
        wfc.verify(mesh.vertices, mesh.faces, decoded, quantization_bits=q)  # exact before it counts
        denc_s, ddata = _median_seconds(
            lambda: DracoPy.encode(mesh.vertices, mesh.faces, quantization_bits=q,
                                   compression_level=options["draco_level"]), repeat)
        ddec_s, dmesh = _median_seconds(lambda: DracoPy.decode(ddata), repeat)
        dfaces = np.asarray(dmesh.faces).reshape(-1, 3)
        row.update(
            wfc_bytes=len(data), draco_bytes=len(ddata), size_ratio=round(len(data) / len(ddata), 4),
            wfc_bits_per_vertex=round(8 * len(data) / n, 3) if n else 0,
            draco_bits_per_vertex=round(8 * len(ddata) / n, 3) if n else 0,
            wfc_encode_s=round(enc_s, 6), wfc_decode_s=round(dec_s, 6), draco_encode_s=round(denc_s, 6),
            draco_decode_s=round(ddec_s, 6),
            # Draco may drop degenerate or duplicate faces and reorder: compare counts only.
            draco_same_faces=int(len(dfaces) == m), status="ok")
    except Exception as e:
        row["status"], row["error"] = "failed", _error_text(e)
    return row


def worker_versions() -> Tuple[str, str]:
    """What a worker runs: the wfc package version and the path it was imported from."""
    return wfc.__version__, os.path.dirname(wfc.__file__)


# ---------------------------------------------------------------- files


def _walk(in_dir: str, extensions: Sequence[str], exclude: Optional[str]) -> Iterator[str]:
    """Relative paths of the files under in_dir with one of these extensions, in sorted order,
    one directory at a time (a million files are never listed at once)."""
    exclude_real = os.path.realpath(exclude) if exclude else None
    for root, dirs, files in os.walk(in_dir):
        dirs[:] = sorted(d for d in dirs if os.path.realpath(os.path.join(root, d)) != exclude_real)
        for name in sorted(files):
            if wfc._extension(name) in extensions and ".tmp-" not in name:
                yield os.path.relpath(os.path.join(root, name), in_dir)


def _decoded_name(rel: str, fmt: Optional[str]) -> str:
    base = rel[:-4] if rel.lower().endswith(".wfc") else rel
    stem, ext = os.path.splitext(base)
    if fmt:
        return stem + "." + fmt if ext.lower().lstrip(".") in wfc.MESH_FORMATS else base + "." + fmt
    return base if ext.lower().lstrip(".") in wfc.MESH_FORMATS else base + ".ply"


# ---------------------------------------------------------------- the run (client side)


class _Progress:
    def __init__(self, total: int, quiet: bool) -> None:
        self.total, self.quiet = total, quiet
        self.done = self.failed = self.skipped = 0
        self.start = self.last = time.perf_counter()
        self.tty = sys.stderr.isatty()

    def update(self, row: Dict[str, Any], final: bool = False) -> None:
        self.done += 1
        self.failed += row["status"] == "failed"
        self.skipped += row["status"] == "skipped"
        if row["status"] == "failed" and not self.quiet:
            self._clear()
            print(f"wfc.batch: {row['file']}: {row['error']}", file=sys.stderr)
        now = time.perf_counter()
        if not self.quiet and (now - self.last >= (0.5 if self.tty else 5.0) or self.done == self.total):
            self.last = now
            self.show(now)

    def _clear(self) -> None:
        if self.tty:
            print("\r\033[K", end="", file=sys.stderr)

    def show(self, now: float) -> None:
        elapsed = now - self.start
        rate = self.done / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else math.inf
        text = (f"wfc.batch: {self.done}/{self.total} files ({self.failed} failed, {self.skipped} skipped), "
                f"{rate:.1f} files/s, elapsed {elapsed:.0f} s" + (f", ETA {eta:.0f} s" if self.done < self.total else ""))
        if self.tty:
            print("\r\033[K" + text, end="" if self.done < self.total else "\n", file=sys.stderr, flush=True)
        else:
            print(text, file=sys.stderr, flush=True)


def _connect(args: argparse.Namespace):
    import dask
    from distributed import Client, LocalCluster

    # One task per worker thread at a time, so that a worker that dies was running exactly the
    # task that killed it; such a task is retried once (a transient death) and then reported.
    dask.config.set({"distributed.scheduler.worker-saturation": 1.0,
                     "distributed.scheduler.allowed-failures": args.retries})
    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        import logging

        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=args.threads_per_worker, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
    versions = client.run(worker_versions)
    bad = {addr: v for addr, v in versions.items() if v[0] != wfc.__version__}
    if bad:
        client.close()
        raise SystemExit(f"wfc.batch: workers run another wfc version than this client ({wfc.__version__}): {bad}")
    return client, cluster


def run(task: Callable[..., Dict[str, Any]], jobs: Iterator[Tuple[str, str, str]], total: int,
        options: Dict[str, Any], columns: List[str], summary_path: str, args: argparse.Namespace) -> int:
    """Submit one task per job with at most args.in_flight in flight; append each row to the
    summary CSV as it arrives. Returns the number of failed files."""
    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    connect_start = time.perf_counter()
    client, cluster = _connect(args)
    connect_seconds = time.perf_counter() - connect_start
    try:
        threads = sum(client.nthreads().values()) or 1
        in_flight = args.in_flight or 4 * threads
        progress = _Progress(total, args.quiet)
        if not args.quiet:
            where = args.scheduler or f"a local cluster of {args.workers} workers"
            print(f"wfc.batch: {total} files on {where} ({threads} threads), {in_flight} tasks in flight",
                  file=sys.stderr)
        os.makedirs(os.path.dirname(os.path.abspath(summary_path)), exist_ok=True)
        new_file = not os.path.exists(summary_path) or os.path.getsize(summary_path) == 0
        with open(summary_path, "a", newline="") as out:
            writer = csv.DictWriter(out, fieldnames=columns, extrasaction="ignore")
            if new_file:
                writer.writeheader()
                out.flush()
            pending: Dict[Any, str] = {}
            ready = as_completed()
            jobs = iter(jobs)

            def submit_next() -> None:
                job = next(jobs, None)
                if job is not None:
                    future = client.submit(task, *job, options, pure=False, key=f"wfc-{job[2]}-{time.time_ns()}")
                    pending[future] = job[2]
                    ready.add(future)

            for _ in range(in_flight):
                submit_next()
            failed = 0
            for future in ready:
                rel = pending.pop(future)
                try:
                    row = future.result()
                except KilledWorker as e:
                    row = {"file": rel, "status": "failed",
                           "error": f"worker_died: a worker died while processing this file ({type(e).__name__})"}
                except Exception as e:
                    row = {"file": rel, "status": "failed", "error": _error_text(e)}
                future.release()
                failed += row["status"] == "failed"
                writer.writerow(row)
                out.flush()
                progress.update(row)
                submit_next()
        if not args.quiet:
            print(f"wfc.batch: {total} files in {time.perf_counter() - progress.start:.2f} s after the cluster "
                  f"started in {connect_seconds:.1f} s, {failed} failed; summary: {summary_path}", file=sys.stderr)
        return failed
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _count(it: Iterator[Any]) -> int:
    return sum(1 for _ in it)


def _parse_grid(text: str) -> Tuple[float, float, float, float]:
    parts = text.split(",")
    if len(parts) != 4:
        raise argparse.ArgumentTypeError("--grid takes X,Y,Z,STEP")
    return tuple(float(p) for p in parts)  # type: ignore[return-value]


def _parser(command: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=f"python -m wfc.batch {command}",
                                description=__doc__.split("\n\n")[0] if __doc__ else None)
    p.add_argument("in_dir", metavar="IN_DIR")
    if command != "bench":
        p.add_argument("out_dir", metavar="OUT_DIR")
    if command in ("encode", "bench"):
        p.add_argument("-q", "--quantization-bits", type=int, default=14, metavar="BITS",
                       help="position quantization, 1..30 (default 14)")
        p.add_argument("--level", type=int, default=7, help="compression effort 0..10 (default 7)")
    if command == "encode":
        p.add_argument("--keep-order", action="store_true", help="keep vertex order, face order and first corners")
        p.add_argument("--lossless", action="store_true", help="keep float32 positions bit for bit")
        p.add_argument("--grid", type=_parse_grid, metavar="X,Y,Z,STEP", help="quantize on this grid")
        p.add_argument("--reconstruct", choices=["propagate", "paper"], default="propagate")
    if command == "decode":
        p.add_argument("--format", choices=list(wfc.MESH_FORMATS),
                       help="output format (default: the name's own extension, else ply)")
    if command == "bench":
        p.add_argument("--draco-level", type=int, default=7, help="DracoPy compression level (default 7)")
        p.add_argument("--repeat", type=int, default=3, help="timed repetitions per codec and file (median)")
        p.add_argument("--csv", help="per-file results (default: bench.csv in the current directory)")
    p.add_argument("--summary", help="summary CSV (default OUT_DIR/summary.csv)" if command != "bench"
                   else argparse.SUPPRESS)
    p.add_argument("--workers", type=int, default=1 if command == "bench" else (os.cpu_count() or 1),
                   help="local cluster: worker processes (default: %(default)s)")
    p.add_argument("--threads-per-worker", type=int, default=1)
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="use this existing Dask cluster")
    p.add_argument("--in-flight", type=int, default=0, help="tasks submitted at a time (default: 4 per thread)")
    p.add_argument("--retries", type=int, default=1,
                   help="times a file whose worker died is tried again before it is reported (default 1)")
    p.add_argument("--quiet", action="store_true", help="no progress")
    return p


def _bench_report(csv_path: str) -> str:
    with open(csv_path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    if not rows:
        return "no file benchmarked"
    big = [r for r in rows if int(r["faces"]) >= 1000]

    def geomean(xs: List[float]) -> float:
        return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else float("nan")

    faces = sum(int(r["faces"]) for r in rows)

    def rate(key: str) -> float:
        seconds = sum(float(r[key]) for r in rows)
        return faces / seconds / 1e6 if seconds > 0 else float("nan")

    lines = [
        f"{len(rows)} files, {faces} faces; size wfc / Draco: geometric mean {geomean([float(r['size_ratio']) for r in rows]):.3f}"
        f" (files with >= 1000 faces: {geomean([float(r['size_ratio']) for r in big]):.3f} over {len(big)}),"
        f" total {sum(int(r['wfc_bytes']) for r in rows)} vs {sum(int(r['draco_bytes']) for r in rows)} bytes",
        f"million faces/s: wfc encode {rate('wfc_encode_s'):.2f}, decode {rate('wfc_decode_s'):.2f};"
        f" Draco encode {rate('draco_encode_s'):.2f}, decode {rate('draco_decode_s'):.2f}",
        f"Draco kept the face count of {sum(int(r['draco_same_faces']) for r in rows)} of {len(rows)} files",
    ]
    return "\n".join(lines)


def main(argv: Optional[Sequence[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    # Under `python -m` this file is __main__: submit the functions of the imported module
    # wfc.batch, which the workers import by name, rather than copies pickled by value.
    from wfc import batch as tasks
    command = argv.pop(0) if argv and argv[0] in ("encode", "decode", "bench") else "encode"
    args = _parser(command).parse_args(argv)
    in_dir = os.path.abspath(args.in_dir)
    if not os.path.isdir(in_dir):
        print(f"wfc.batch: error: {args.in_dir} is not a directory", file=sys.stderr)
        return 2
    out_dir = os.path.abspath(args.out_dir) if command != "bench" else None

    if command == "encode":
        options: Dict[str, Any] = {"quantization_bits": args.quantization_bits, "level": args.level,
                                   "keep_order": args.keep_order, "lossless": args.lossless,
                                   "reconstruction": args.reconstruct}
        if args.grid is not None:
            options["grid"] = args.grid
        extensions, task, columns = wfc.MESH_FORMATS, tasks.encode_file, ENCODE_COLUMNS

        def out_of(rel: str) -> str:
            return os.path.join(out_dir, rel + ".wfc")
    elif command == "decode":
        options, extensions, task, columns = {}, ("wfc",), tasks.decode_file, DECODE_COLUMNS

        def out_of(rel: str) -> str:
            return os.path.join(out_dir, _decoded_name(rel, args.format))
    else:
        try:
            import DracoPy  # noqa: F401
        except ImportError:
            print("wfc.batch: error: bench needs DracoPy (pip install wfc[bench])", file=sys.stderr)
            return 2
        options = {"quantization_bits": args.quantization_bits, "level": args.level,
                   "draco_level": args.draco_level, "repeat": args.repeat}
        extensions, task, columns = wfc.MESH_FORMATS, tasks.bench_file, BENCH_COLUMNS

        def out_of(rel: str) -> str:
            return ""

    summary = args.summary or (os.path.join(out_dir, "summary.csv") if out_dir else None)
    if command == "bench":
        summary = args.csv or "bench.csv"
        if os.path.exists(summary):
            os.unlink(summary)  # a benchmark is one run, not resumed
    total = _count(_walk(in_dir, extensions, out_dir))
    jobs = ((os.path.join(in_dir, rel), out_of(rel), rel) for rel in _walk(in_dir, extensions, out_dir))
    failed = run(task, jobs, total, options, columns, summary, args)
    if command == "bench":
        print(_bench_report(summary))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
