"""swingplate.LocalServer: starting a server from a process that already uses
gRPC, and not leaving servers behind when that process dies."""
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import swingplate
from conftest import PAPER, start_server


def test_start_does_not_fork_with_handlers(tmp_path):
    # A real fork() (which a Popen preexec_fn forces) runs gRPC's fork
    # handlers in this process, and with gRPC threads busy those abort it
    # (seen in client.jobs under load). Python's own fork hooks run exactly
    # when such a fork happens, so they tell whether start() does one.
    forks = []
    os.register_at_fork(before=lambda: forks.append(1))
    server = start_server(tmp_path)
    try:
        server.kill()
        server.start()
        assert forks == []
    finally:
        server.close()


def test_restarts_while_a_stream_runs_in_another_thread(tmp_path):
    # The situation that aborted client.jobs: gRPC threads active in this
    # process while LocalServer starts a new server process.
    busy = start_server(tmp_path, "busy")
    restarted = start_server(tmp_path, "restarted")
    stop = threading.Event()
    streamed = []

    def stream_until_stopped():
        with swingplate.Client(busy.target) as client:
            while not stop.is_set():
                streamed.append(client.simulate(PAPER).summary.tau_last_step_s)

    thread = threading.Thread(target=stream_until_stopped)
    thread.start()
    try:
        for _ in range(20):
            with swingplate.Client(restarted.target) as client:
                client.info()
            restarted.kill()
            restarted.start()
    finally:
        stop.set()
        thread.join(60)
        busy.close()
        restarted.close()
    assert streamed and all(abs(t - 1.016) <= 1e-3 + 1e-12 for t in streamed)


def gone(pid):
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] == "Z"  # a zombie nobody reaped yet
    except FileNotFoundError:
        return True


def test_the_server_goes_when_the_process_that_started_it_is_killed(tmp_path):
    starter = subprocess.Popen([sys.executable, "-c", textwrap.dedent(f"""
        import os, signal, swingplate
        server = swingplate.LocalServer(os.environ.get("SWINGPLATE_SERVER"), db={str(tmp_path / "orphan.db")!r}).start()
        print(server.process.pid, flush=True)
        os.kill(os.getpid(), signal.SIGKILL)
        """)], stdout=subprocess.PIPE, text=True)
    pid = int(starter.stdout.readline())
    assert starter.wait(30) == -signal.SIGKILL
    deadline = time.monotonic() + 20  # SIGTERM: the server drains, then exits
    while not gone(pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    if not gone(pid):
        os.kill(pid, signal.SIGKILL)
        raise AssertionError(f"server {pid} outlived the process that started it")
