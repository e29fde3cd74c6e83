"""An operator at the robot for the interactive hardware tools' tests: runs a command in a
pseudo-terminal (so the tool sees a terminal, as it insists) and answers each prompt it prints
with what the first matching rule returns, reading the board emulator's --truth file where a
measurement is asked for (the protractor and the reference gauge)."""
import csv
import os
import pty
import re
import select
import signal
import time


def truth(path):
    """The emulator's newest true joint angles [deg] and line pressures [psi gauge] by name."""
    for _ in range(100):
        try:
            with open(path) as f:
                rows = list(csv.reader(f))
            if len(rows) == 2:
                return {k: float(v) for k, v in zip(rows[0], rows[1])}
        except (OSError, ValueError):
            pass
        time.sleep(0.02)
    raise RuntimeError("no truth file at " + path)


def drive(argv, rules, timeout=180):
    """Runs argv in a pty; rules: [(regex, function(match) -> answer line)]. Returns (exit code,
    everything the command printed). A prompt no rule matches is left unanswered until timeout."""
    pid, fd = pty.fork()
    if pid == 0:
        os.execvp(argv[0], argv)
    out, seen = "", 0
    deadline = time.time() + timeout
    try:
        while True:
            if time.time() > deadline:
                os.kill(pid, signal.SIGTERM)
                raise RuntimeError("timed out; the command printed:\n" + out)
            ready, _, _ = select.select([fd], [], [], 0.2)
            if not ready:
                continue
            try:
                data = os.read(fd, 65536)
            except OSError:
                break  # the command closed its terminal: it ended
            if not data:
                break
            out += data.decode(errors="replace").replace("\r\n", "\n")  # a terminal ends its lines with CR LF
            while True:
                best = None
                for pattern, answer in rules:
                    m = re.compile(pattern).search(out, seen)
                    if m and (best is None or m.start() < best[0].start()):
                        best = (m, answer)
                if best is None:
                    break
                m, answer = best
                seen = m.end()
                os.write(fd, (answer(m) + "\n").encode())
    finally:
        _, status = os.waitpid(pid, 0)
        os.close(fd)
    return os.waitstatus_to_exitcode(status), out
