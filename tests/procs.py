"""Helper processes of the graph tests."""

import signal
import subprocess


def stop_process(proc: subprocess.Popen, timeout: float = 10.0) -> None:
    """SIGINT ``proc`` (how the graph stops its own nodes); kill it if it has not left in time.

    A helper slow to leave DDS is killed rather than failing the test it served.
    """
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=timeout)
