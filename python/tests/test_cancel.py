"""Cancellation and the GIL: a progress callback returning False, a callback's exception,
Ctrl-C (a real SIGINT, and interrupt_main) within about a second, other threads running while
the library works."""
import _thread
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import scribble


def test_progress_reports_and_false_cancels(photo):
    seen = []
    scribble.stipple(photo, points=300, progress=lambda p: seen.append(dict(p)))
    assert seen and all(s["stage"] == "stipple" for s in seen)
    assert seen[-1]["fraction"] == 1.0
    calls = []

    def stop(p):
        calls.append(p)
        return False

    with pytest.raises(scribble.Cancelled):
        scribble.render(photo, points=300, progress=stop)
    assert len(calls) == 1  # the first report stops it


def test_a_callbacks_exception_propagates(photo):
    def fail(p):
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        scribble.tsp(scribble.stipple(photo, points=200), time=5, progress=fail)


@pytest.mark.parametrize("call", ["stipple", "tsp", "render"])
def test_interrupt_main_raises_keyboard_interrupt_quickly(call):
    image = scribble.sample_image()
    pts = scribble.stipple(image, points=3000) if call == "tsp" else None
    work = {
        "stipple": lambda: scribble.stipple(image, points=60000, iterations=100),
        "tsp": lambda: scribble.tsp(pts, time=60, kicks=10**9),
        "render": lambda: scribble.render(image, points=60000, calibrate=4),
    }[call]
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    start = time.monotonic()
    finished = False
    with pytest.raises(KeyboardInterrupt):
        work()
        finished = True
        time.sleep(5)  # wait for the interrupt, which then comes too late to count
    assert not finished and time.monotonic() - start < 5.0


def test_sigint_stops_a_script():
    script = (
        "import scribble, sys\n"
        "img = scribble.sample_image()\n"
        "print('ready', flush=True)\n"
        "scribble.stipple(img, points=60000, iterations=100)\n"
        "print('finished', flush=True)\n"
    )
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.5)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert time.monotonic() - sent < 5.0
    assert "finished" not in out and "KeyboardInterrupt" in err
    assert p.returncode != 0


def test_other_threads_run_while_the_library_works():
    image = scribble.sample_image()
    ticks = 0
    done = threading.Event()

    def count():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = time.monotonic()
    try:
        scribble.stipple(image, points=20000, threads=1)
    finally:
        done.set()
        t.join()
    elapsed = time.monotonic() - start
    # About one tick a millisecond when the GIL is free; a held GIL allows a few per report.
    print(f"{ticks} ticks in {elapsed:.2f} s")
    assert elapsed > 0.3 and ticks > 0.2 * elapsed * 1000
