"""encode and decode release the GIL: other Python threads run meanwhile, and threads encoding
at once give the bytes one thread gives."""

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import wfc
from meshes import ALL


def python_work_during(call) -> int:
    """Loop iterations the main thread runs while another thread makes the call. With the GIL
    held throughout the call this stays near zero; released, the main thread runs freely."""
    done = threading.Event()
    started = threading.Event()

    def worker():
        started.set()
        call()
        done.set()

    t = threading.Thread(target=worker)
    t.start()
    started.wait()
    time.sleep(0.002)  # let the worker get into the call
    count = 0
    while not done.is_set():
        count += 1
    t.join()
    return count


def test_encode_and_decode_release_the_gil():
    v, f = ALL["torus"](400, 200)  # 160,000 faces: a call of about 0.1-0.3 s
    data = wfc.encode(v, f)
    for call in (lambda: wfc.encode(v, f, level=10), lambda: [wfc.decode(data) for _ in range(3)]):
        start = time.perf_counter()
        iterations = python_work_during(call)
        seconds = time.perf_counter() - start
        # A Python loop runs millions of iterations per second; a held GIL would allow only a
        # few switch intervals' worth (5 ms each) before and after the C++ call.
        assert iterations > 20000, (iterations, seconds)


def test_threads_encode_and_decode_at_once_deterministically():
    meshes = [ALL[name]() for name in sorted(ALL)] * 4
    expected = [wfc.encode(v, f) for v, f in meshes]
    with ThreadPoolExecutor(4) as pool:
        got = list(pool.map(lambda m: wfc.encode(*m), meshes))
        decoded = list(pool.map(wfc.decode, got))
    assert got == expected
    for (v, f), d in zip(meshes, decoded):
        assert d.vertex_count == len(v) and d.face_count == len(f)
