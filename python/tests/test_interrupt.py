"""Ctrl-C stops a long call (the loops are cancelled within one piece of work and KeyboardInterrupt is raised, or
what the script's own SIGINT handler raises); progress goes to sys.stderr, silenced by dtes.set_quiet."""
import os
import signal
import sys
import threading
import time

import pytest

import dtes

# 60 survivability Monte Carlo points of 10^6 trials each: about 0.9 s of CPU a point (BENCHMARKS.md), half a minute
# or more on two cores, in chunks the cancel is looked at between.
SLOW_VARY = {"/tether/knots": "1000:60000:60"}
SLOW_SET = {"/survivability/monte_carlo/trials": 1000000}


def _interrupt_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def _slow_sweep(baseline_path):
    m = dtes.Mission.load(baseline_path, set=SLOW_SET)
    return dtes.sweep(m, SLOW_VARY, analyses=["debris", "survivability"])


def test_ctrl_c_stops_a_sweep_within_a_piece_of_work(baseline_path):
    start = time.monotonic()
    timer = _interrupt_after(1.0)
    with pytest.raises(KeyboardInterrupt):
        _slow_sweep(baseline_path)
    elapsed = time.monotonic() - start
    timer.join()
    # The whole sweep takes tens of seconds; interrupted at 1 s it must end within a few points' time.
    assert elapsed < 8, f"the sweep ran on for {elapsed:.1f} s after Ctrl-C"
    # Python's own handler is back: Ctrl-C outside a dtes call raises at once, and the next call runs in full.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)
    m = dtes.Mission.load(baseline_path, set={"/survivability/monte_carlo/trials": 0})
    assert len(dtes.sweep(m, {"/tether/knots": [1000, 2000]}, analyses=["debris", "survivability"])) == 2


def test_the_scripts_own_sigint_handler_decides(baseline_path):
    seen = []

    def handler(signum, frame):
        seen.append(signum)
        raise RuntimeError("the script's handler")

    previous = signal.signal(signal.SIGINT, handler)
    try:
        timer = _interrupt_after(1.0)
        start = time.monotonic()
        with pytest.raises(RuntimeError, match="the script's handler"):
            _slow_sweep(baseline_path)
        timer.join()
        assert time.monotonic() - start < 8
        assert seen == [signal.SIGINT]
    finally:
        signal.signal(signal.SIGINT, previous)


def test_a_short_call_is_untouched_by_the_handler(baseline_path):
    # No Ctrl-C: the result is the whole result, and the interpreter's handler is the one it was.
    m = dtes.Mission.load(baseline_path, set={"/survivability/monte_carlo/trials": 0})
    rows = dtes.sweep(m, {"/tether/knots": [1000, 2000, 3000]}, analyses=["debris", "survivability"])
    assert [r["/tether/knots"] for r in rows] == [1000, 2000, 3000]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


@pytest.fixture
def captured_progress(capsys):
    """What reaches sys.stderr (pytest's capsys replaces it), the batch-log lines every 50 ms (10 s by default)."""
    dtes._dtes._set_progress_log_interval(0.05)
    yield lambda: capsys.readouterr().err
    dtes._dtes._set_progress_log_interval(10.0)
    dtes.set_quiet(False)


def _second_long_sweep(baseline_path):
    m = dtes.Mission.load(baseline_path, set={"/survivability/monte_carlo/trials": 200000})
    return dtes.sweep(m, {"/tether/knots": "1000:15000:8"}, analyses=["debris", "survivability"], threads=1)


def test_progress_goes_to_sys_stderr(baseline_path, captured_progress):
    assert len(_second_long_sweep(baseline_path)) == 8
    lines = captured_progress().splitlines()
    sweep_lines = [l for l in lines if l.startswith("sweep: ")]
    assert sweep_lines, f"no sweep progress on sys.stderr: {lines[:5]}"
    # "sweep: K/8 (P %), ..." with the count rising to the whole
    assert sweep_lines[-1].startswith("sweep: 8/8 (100 %)")


def test_set_quiet_silences_progress(baseline_path, captured_progress):
    assert dtes.set_quiet(True) is False
    assert len(_second_long_sweep(baseline_path)) == 8
    assert captured_progress() == ""
    assert dtes.set_quiet(False) is True
    with pytest.raises(TypeError):
        dtes.set_quiet("yes")
