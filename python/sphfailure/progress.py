"""Progress of a LAMMPS run that writes no screen output (``-screen none``),
read from its log file as it grows.

::

    python -m sphfailure.progress --log out/log.lammps [--tend 500e-6] [--every 30] \\
        -- mpirun -np 2 lmp -in in.tensile_rod -log out/log.lammps -screen none

starts the command, follows the log and prints a line every ``--every``
seconds while new thermo rows arrive::

    progress: step 12000, t = 120 us of 500 us (24 %), wall 0:01:23, about 0:04:23 left

and a last line when the command ends; the exit status is the command's.
The end time is ``--tend`` or, without it, the value of the run's ``fix ID
group halt N v_NAME > VALUE`` (the stop condition of every SPH-FAILURE
example, which LAMMPS echoes into the log with its variables substituted).
The simulated time is the thermo column of that halt variable, else
``Time`` (thermo keyword ``time``), ``v_t``, ``v_tnow``, ``v_t_us`` (in
microseconds) or ``f_dtfix``; ``--time-column`` and ``--time-scale`` choose
another.  The time left is extrapolated from the rate of simulated time
since the first thermo row.  An existing log file of that name is removed
before the command starts (LAMMPS would overwrite it), so that an old run's
numbers are not shown.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import time as _time

__all__ = ["ThermoFollower", "format_duration", "format_progress", "run_with_progress",
           "main"]

# thermo column -> factor to the run's time unit
TIME_COLUMNS = (("Time", 1.0), ("v_t", 1.0), ("v_tnow", 1.0), ("v_t_us", 1e-6),
                ("f_dtfix", 1.0))
_HALTED = re.compile(r"^Fix halt condition for fix-id \S+ met on step (\d+) with value (\S+)")
_HALT = re.compile(r"^\s*fix\s+\S+\s+\S+\s+halt\s+\d+\s+v_(\w+)\s+>\s+([-+0-9.eE]+)(\s|$)")


def _number(text):
    try:
        return float(text)
    except ValueError:
        return None


class ThermoFollower:
    """Incremental reader of a LAMMPS log: :meth:`feed` it text as the log
    grows (any chunking, partial lines are kept); it tracks the thermo
    header, the last thermo row (``step``, ``time``) and the end time of a
    ``fix halt`` on a time variable (``tend``)."""

    def __init__(self, time_column=None, time_scale=None, tend=None):
        self.time_column = time_column
        self.time_scale = time_scale
        self.tend = tend
        self._tend_given = tend is not None
        self.halt_var = None
        self.columns = None
        self.step = None
        self.time = None
        self.rows = 0
        self.first = None       # (time) of the first row seen
        self.done = False       # "Total wall time" seen: LAMMPS finished
        self.errors = []
        self._partial = ""

    def feed(self, text):
        """Add text of the log; returns the number of new thermo rows."""
        text = self._partial + text
        lines = text.split("\n")
        self._partial = lines.pop()  # incomplete last line (or "")
        new = 0
        for line in lines:
            new += self._line(line)
        return new

    def _line(self, line):
        words = line.split()
        if not words:
            return 0
        if words[0] == "Step":
            self.columns = words
            return 0
        if line.startswith("Loop time"):
            self.columns = None
            return 0
        if line.startswith("ERROR"):
            self.errors.append(line.strip())
            return 0
        if line.startswith("Total wall time"):
            self.done = True
            return 0
        m = _HALTED.match(line)
        if m:  # LAMMPS prints no thermo row for the step a fix halt stops at
            value = _number(m.group(2))
            self.step = int(m.group(1))
            if self.time_column is None and self.halt_var is not None and value is not None:
                self.time = value
            return 0
        m = _HALT.match(line)
        if m:
            value = _number(m.group(2))
            if value is not None:  # the substituted echo (the first has ${tend})
                self.halt_var = "v_" + m.group(1)
                if not self._tend_given:
                    self.tend = value
            return 0
        if self.columns is None or len(words) != len(self.columns):
            return 0
        values = [_number(w) for w in words]
        if any(v is None for v in values):
            return 0
        row = dict(zip(self.columns, values))
        self.step = int(row["Step"])
        t = self._time_of(row)
        self.time = t
        if self.first is None and t is not None:
            self.first = t
        self.rows += 1
        return 1

    def _time_of(self, row):
        if self.time_column is not None:
            if self.time_column not in row:
                return None
            return row[self.time_column] * (self.time_scale or 1.0)
        if self.halt_var in row:
            return row[self.halt_var]
        for name, scale in TIME_COLUMNS:
            if name in row:
                return row[name] * (self.time_scale or scale)
        return None


def format_duration(seconds):
    """``h:mm:ss``."""
    s = int(round(max(seconds, 0.0)))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


def _format_time(t, tend=None):
    """A simulated time in s, ms, us or ns (by the magnitude of the end time)."""
    ref = abs(tend) if tend else abs(t)
    for scale, name in ((1.0, "s"), (1e-3, "ms"), (1e-6, "us"), (1e-9, "ns")):
        if ref >= scale or name == "ns":
            return f"{t / scale:.4g} {name}"


def format_progress(step, t, tend, wall, t_first=None, wall_first=0.0, final=False):
    """The progress line: step, simulated time (of ``tend``, with the
    fraction), wall time and an estimate of the time left (linear in
    simulated time since ``t_first`` at wall time ``wall_first``; none in
    the ``final`` line, which says "finished")."""
    parts = [f"step {step}"]
    if t is not None:
        if tend:
            frac = min(max(t / tend, 0.0), 1.0)
            parts.append(f"t = {_format_time(t, tend)} of {_format_time(tend, tend)} "
                         f"({100 * frac:.0f} %)")
        else:
            parts.append(f"t = {_format_time(t)}")
    parts.append(f"wall {format_duration(wall)}")
    if final:
        return "progress: " + ", ".join(parts) + " (finished)"
    if t is not None and tend and t_first is not None and t > t_first and wall > wall_first:
        rate = (t - t_first) / (wall - wall_first)
        parts.append(f"about {format_duration(max(tend - t, 0.0) / rate)} left")
    return "progress: " + ", ".join(parts)


def run_with_progress(command, log, every=30.0, tend=None, time_column=None, time_scale=None,
                      stream=None, poll=0.5):
    """Run ``command`` (a list) and print progress from its ``log`` to ``stream``
    (default stdout) every ``every`` seconds; returns the command's exit status."""
    stream = stream or sys.stdout
    log = os.fspath(log)
    if os.path.exists(log):
        os.unlink(log)
    follower = ThermoFollower(time_column, time_scale, tend)
    start = _time.monotonic()
    wall_first = None
    proc = subprocess.Popen(command)
    fh = None
    last_print = start
    printed_rows = 0

    def show(final=False):
        nonlocal printed_rows
        if follower.step is None:
            return
        wall = _time.monotonic() - start
        line = format_progress(follower.step, follower.time, follower.tend, wall,
                               follower.first, wall_first or 0.0, final=final)
        print(line, file=stream, flush=True)
        printed_rows = follower.rows

    try:
        while True:
            rc = proc.poll()
            if fh is None and os.path.exists(log):
                fh = open(log, encoding="utf-8", errors="replace")
            if fh is not None:
                chunk = fh.read()
                if chunk:
                    before = follower.rows
                    follower.feed(chunk)
                    if wall_first is None and follower.first is not None and \
                            follower.rows > before:
                        wall_first = _time.monotonic() - start
            if rc is not None:
                break
            now = _time.monotonic()
            if now - last_print >= every and follower.rows > printed_rows:
                show()
                last_print = now
            _time.sleep(poll)
    except KeyboardInterrupt:
        proc.terminate()
        proc.wait()
        raise
    finally:
        if fh is not None:
            fh.close()
    if follower.rows:
        show(final=True)
    if rc != 0:
        for e in follower.errors[-3:]:
            print(f"progress: {e}", file=stream, flush=True)
        print(f"progress: the command exited with status {rc}", file=stream, flush=True)
    return rc


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="python -m sphfailure.progress",
        description="Run a LAMMPS command and print its progress (step, simulated time, wall "
                    "time, time left) from the thermo output in its log file.")
    ap.add_argument("--log", required=True, help="the log file the command writes (-log)")
    ap.add_argument("--tend", type=float, default=None,
                    help="end time in the run's time unit (default: from its fix halt)")
    ap.add_argument("--every", type=float, default=30.0,
                    help="seconds between progress lines (default 30)")
    ap.add_argument("--time-column", default=None, help="thermo column of the simulated time")
    ap.add_argument("--time-scale", type=float, default=None,
                    help="factor from that column to the run's time unit (e.g. 1e-6 for us)")
    ap.add_argument("command", nargs=argparse.REMAINDER,
                    help="-- followed by the command to run")
    args = ap.parse_args(argv)
    cmd = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not cmd:
        ap.error("no command given (put it after --)")
    return run_with_progress(cmd, args.log, every=args.every, tend=args.tend,
                             time_column=args.time_column, time_scale=args.time_scale)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
