# SPDX-License-Identifier: MIT
# Ctrl-C during a long call without the GIL raises KeyboardInterrupt, and Python's own handler is back afterwards.
# Each case runs in a child Python so that the signal reaches only it. The signal comes from a Python thread that
# needs the GIL while the call runs: that it arrives at all shows the call released the GIL.
import os
import subprocess
import sys
import textwrap

import pytest

PRELUDE = """
import os, signal, sys, threading, time
import numpy as np
import lumigraph

def interrupt_soon(seconds):
    # Once the call is under way (before it, SIGINT would still be Python's), and `seconds` into it.
    def send():
        while lumigraph._calls_under_way() == 0:
            time.sleep(0.01)
        time.sleep(seconds)
        os.kill(os.getpid(), signal.SIGINT)
    threading.Thread(target=send, daemon=True).start()
"""

EPILOGUE = """
# The call is over: Ctrl-C is Python's again.
assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
try:
    os.kill(os.getpid(), signal.SIGINT)
    time.sleep(5)
    print("no KeyboardInterrupt after the call")
except KeyboardInterrupt:
    print("python handler back")
"""

CASES = {
    # 67 million rays on one thread (tens of seconds) if nothing stopped it; 256 MiB of samples to allocate.
    "synth": ("", "lumigraph.synth('fruit', st=(32, 32), uv=(256, 256), threads=1)"),
    # Seconds of frames on one thread.
    "render_many": (
        "nodes = np.random.default_rng(1).integers(0, 256, (16, 16, 256, 256, 4), dtype=np.uint8)\n"
        "lf = lumigraph.LightField.from_arrays(nodes, lumigraph.SlabGeometry())\n"
        "cameras = lumigraph.camera_path('orbit', frames=300, width=256, height=256)\n",
        "lf.render_many(cameras, basis='cubic', threads=1)"),
}


def test_ctrl_c_during_a_call_on_another_thread_reaches_the_main_thread():
    # The worker's call stops with KeyboardInterrupt; the main thread, waiting in join(), gets its own afterwards,
    # as it would have had no call been running.
    script = PRELUDE + textwrap.dedent("""
        def work():
            try:
                lumigraph.synth('fruit', st=(32, 32), uv=(256, 256), threads=1)
                print("worker finished without interruption")
            except KeyboardInterrupt as e:
                print("worker KeyboardInterrupt:", e)
        t = threading.Thread(target=work)
        try:
            t.start()
            interrupt_soon(0.3)
            t.join()
            time.sleep(5)
            print("main: no KeyboardInterrupt")
        except KeyboardInterrupt:
            t.join()
            print("main KeyboardInterrupt")
        """)
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines() == [p.stdout.splitlines()[0], "main KeyboardInterrupt"], p.stdout
    assert p.stdout.startswith("worker KeyboardInterrupt: interrupted: "), p.stdout


@pytest.mark.parametrize("case", sorted(CASES))
def test_ctrl_c_raises_keyboard_interrupt(case):
    setup, call = CASES[case]
    script = PRELUDE + setup + textwrap.dedent(f"""
        try:
            interrupt_soon(0.3)
            {call}
            print("finished without interruption")
        except KeyboardInterrupt as e:
            print("KeyboardInterrupt:", e)
        """) + EPILOGUE
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0].startswith("KeyboardInterrupt: interrupted: "), p.stdout
    assert lines[1] == "python handler back", p.stdout
