#!/usr/bin/env python3
"""Real-time loop benchmark: the 1 kHz loop of vgrasp-controller against vgrasp-hand-emulator,
beside a bare clock_nanosleep(TIMER_ABSTIME) loop measured in the same run.

    python3 bench/bench_rt.py [--seconds 60] [--rounds 1] [--conditions idle-fifo,loaded-other]
                              [--hogs N] [--controller PATH] [--emulator PATH] [--json OUT]

Four conditions: the machine idle or the other core(s) loaded (one busy-loop Python process
per core but one, --hogs), each with SCHED_FIFO (priority 80, mlockall) and without it
(SCHED_OTHER, --no-fifo). Per condition and round:
  1. start the hogs (loaded conditions) and the emulator (`--port 0`, its default scene);
  2. bare   `vgrasp-controller --bare-loop S`: clock_nanosleep(TIMER_ABSTIME) every 1 ms,
            nothing else, the machine's own wake-up latency;
  3. loop   `vgrasp-controller --driver udp://127.0.0.1:P --idle S`: the real-time loop
            holding the hand over UDP (read the state, the watchdogs, clamps, the command);
  4. plain  the same loop with `--bench-without-safety-layer`: no command limiter, no
            plausibility monitors, no overrun budget (the loop as it was before them);
  5. stop the emulator (SIGTERM; its stats are kept) and the hogs.
The two segments run back to back, not at once (they would compete for the two cores), with
the emulator running during both so the bare loop sees the same background. They run
sequentially rather than in interleaved pieces because each binary reports percentiles, not
samples, and percentiles of pieces cannot be merged exactly; --rounds R repeats the pair,
alternating the order (bare first in odd rounds, loop first in even ones) so a drift of the
host's stall rate does not always favour the same side.

Figures (microseconds), from the controller's own timing (the same CycleTiming code for both):
  jitter   |actual period - nominal period| of each cycle: p50, p99, p99.9, worst
  late     wake-up latency after the absolute deadline: p50, p99, p99.9, worst
  misses   deadlines slept through (a wake-up >= one period late skips them, both loops);
           miss%o: per 1000 deadlines (cycles + misses), stall%o: stalls per 1000 cycles
  stalls   cycles woken more than 2 ms late (the controller's "own stall" threshold)
  cycles   cycles run (the loop's include its start-up and the 100 ms safe linger)
Then loop - bare for each figure: what the loop adds to the bare wake-up latency, the figure
that matters on a virtual machine whose processors the host takes away (docs/driver.md).
And the cycle's compute time, wake-up to send (the steady clock read at wake-up and just
before the send: receive, rules, monitors, limiter, command), p50 and p99, with the safety
layer (loop) and without it (plain), and the difference: what the safety layer costs.
The watchdogs that a host stall would trip are relaxed for the benchmark (a temporary
config: link_timeout_ms 5000, degraded_min_share 0, vision_timeout_ms 600000, and the
overrun budget of --tolerate-host-stalls); a controller
exit other than 0 still ends the benchmark. Figures are printed, never asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import secrets
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from machine import cpu_name  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONDITIONS = ("idle-fifo", "idle-other", "loaded-fifo", "loaded-other")
PERCENTILES = ("p50", "p99", "p999", "worst")
RT_PRIORITY = 80            # what --bare-loop uses; the config below asks the loop for the same
STALL_THRESHOLD_MS = 2.0    # --bare-loop's stall threshold; the same for the loop
LINK_TIMEOUT_MS = 5000.0    # host stalls last tens (sometimes hundreds) of ms here
HOG_SETTLE_S = 1.0          # let the hogs reach the cores before measuring
EMULATOR_START_S = 20.0     # the listening line must come within this


class BenchError(Exception):
    """A failure that ends the benchmark with a one-line message."""


def find_binary(name: str, given: str | None) -> str:
    """`given` if set; else the repository's usual build folders, its venv, then PATH."""
    if given:
        path = given if os.sep in given else (shutil.which(given) or given)
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            raise BenchError(f"{name}: '{given}' is not an executable file")
        return os.path.abspath(path)
    candidates = [os.path.join(ROOT, "build", d, name) for d in ("lead", "cpp", "")]
    candidates.append(os.path.join(ROOT, ".venv", "bin", name))
    for c in candidates:
        if os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    found = shutil.which(name)
    if found:
        return found
    raise BenchError(f"{name} not found in {', '.join(os.path.dirname(c) for c in candidates)} or PATH; "
                     f"build it (cmake -S . -B build/cpp -G Ninja && ninja -C build/cpp {name}) or pass its path")


def describe_binary(path: str) -> str:
    built = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(os.path.getmtime(path)))
    return f"{path} (built {built})"


def git_source() -> str:
    try:
        head = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--", "cpp"], capture_output=True,
                               text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "commit unknown"
    return f"commit {head or 'unknown'}" + (" + uncommitted cpp/ changes" if dirty else "")



def load_average() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def last_json_line(text: str) -> dict | None:
    for line in reversed(text.splitlines()):
        line = line.strip()
        if line.startswith("{"):
            try:
                return json.loads(line)
            except json.JSONDecodeError:
                return None
    return None


def tail(text: str, n: int = 5) -> list[str]:
    return [s for s in text.strip().splitlines() if s.strip()][-n:]


def stop_process(p: subprocess.Popen | None, grace_s: float = 5.0) -> int | None:
    """SIGTERM, then SIGKILL after grace_s; the exit code (None if it was never started)."""
    if p is None:
        return None
    if p.poll() is None:
        try:
            p.terminate()
            p.wait(timeout=grace_s)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()
        except ProcessLookupError:
            pass
    return p.returncode


class Hogs:
    """Busy-loop processes at ordinary priority, not pinned: the scheduler spreads them."""

    def __init__(self, n: int):
        self.n, self.procs = n, []

    def __enter__(self):
        try:
            for _ in range(self.n):
                self.procs.append(subprocess.Popen([sys.executable, "-c", "while True: pass"],
                                                   stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                                   stderr=subprocess.DEVNULL))
            if self.n:
                time.sleep(HOG_SETTLE_S)
                dead = [p.pid for p in self.procs if p.poll() is not None]
                if dead:
                    raise BenchError(f"CPU hog process(es) {dead} exited at once")
        except BaseException:
            self.__exit__(None, None, None)  # __exit__ is not called when __enter__ raises
            raise
        return self

    def __exit__(self, *exc):
        for p in self.procs:
            if p.poll() is None:
                p.kill()
        for p in self.procs:
            p.wait()
        self.procs = []
        return False


class Emulator:
    """vgrasp-hand-emulator on a free loopback port; stdout and stderr go to files."""

    def __init__(self, path: str, workdir: str, tag: str):
        self.path, self.proc = path, None
        self.out_path = os.path.join(workdir, f"emulator-{tag}.out")
        self.err_path = os.path.join(workdir, f"emulator-{tag}.err")
        self.listening, self.stats, self.exit_code = None, None, None

    def _read(self, path: str) -> str:
        try:
            with open(path, encoding="utf-8", errors="replace") as f:
                return f.read()
        except OSError:
            return ""

    def __enter__(self):
        with open(self.out_path, "w") as out, open(self.err_path, "w") as err:
            self.proc = subprocess.Popen([self.path, "--port", "0", "--key", key_path(os.path.dirname(self.out_path))],
                                         stdin=subprocess.DEVNULL, stdout=out, stderr=err)
        try:
            return self._wait_listening()
        except BaseException:
            self.__exit__(None, None, None)  # __exit__ is not called when __enter__ raises
            raise

    def _wait_listening(self):
        t_end = time.monotonic() + EMULATOR_START_S
        while time.monotonic() < t_end:
            first = self._read(self.out_path).split("\n", 1)
            if len(first) == 2:  # a whole first line
                try:
                    self.listening = json.loads(first[0])
                except json.JSONDecodeError as e:
                    raise BenchError(f"vgrasp-hand-emulator printed '{first[0][:80]}', not its listening line") from e
                if self.listening.get("event") != "listening" or "control_port" not in self.listening:
                    raise BenchError(f"vgrasp-hand-emulator printed '{first[0][:80]}', not its listening line")
                return self
            if self.proc.poll() is not None:
                why = (tail(self._read(self.err_path), 1) or ["no message"])[0]
                raise BenchError(f"vgrasp-hand-emulator exited with code {self.proc.returncode} at start: {why}")
            time.sleep(0.05)
        raise BenchError(f"vgrasp-hand-emulator printed no listening line within {EMULATOR_START_S:.0f} s")

    def check_alive(self) -> None:
        if self.proc.poll() is not None:
            why = (tail(self._read(self.err_path), 1) or ["no message"])[0]
            raise BenchError(f"vgrasp-hand-emulator died (exit code {self.proc.returncode}): {why}")

    @property
    def port(self) -> int:
        return int(self.listening["control_port"])

    def __exit__(self, *exc):
        self.exit_code = stop_process(self.proc)
        lines = self._read(self.out_path).splitlines()
        for line in lines[1:]:
            try:
                d = json.loads(line)
            except json.JSONDecodeError:
                continue
            if d.get("event") == "stats":
                self.stats = d
        return False


def run_json(cmd: list[str], what: str, seconds: float) -> tuple[dict, int, str]:
    """Runs a controller command; its JSON line, exit code and standard error."""
    timeout = seconds * 3 + 60
    try:
        r = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired as e:
        raise BenchError(f"{what}: no result within {timeout:.0f} s (killed): {' '.join(cmd)}") from e
    except OSError as e:
        raise BenchError(f"{what}: cannot run {cmd[0]}: {e}") from e
    d = last_json_line(r.stdout)
    if d is None:
        why = (tail(r.stderr, 1) or ["no message"])[0]
        raise BenchError(f"{what}: exit code {r.returncode} and no JSON result: {why}")
    return d, r.returncode, r.stderr


def figures(d: dict) -> dict:
    """The timing figures of a --bare-loop (top level) or --idle (under "timing") result."""
    t = d.get("timing", d)
    out = {k: int(t[k]) for k in ("cycles", "deadline_misses", "stalls")}
    for kind in ("jitter", "late"):
        for p in PERCENTILES:
            v = t[f"{kind}_{p}_us"]
            out[f"{kind}_{p}_us"] = None if v is None else float(v)
    for p in ("p50", "p99"):
        v = t.get(f"compute_{p}_us")
        out[f"compute_{p}_us"] = None if v is None else float(v)
    rt = d.get("realtime", d)
    out["sched_fifo"] = bool(rt.get("sched_fifo", False))
    out["mlockall"] = bool(rt.get("mlockall", False))
    return out


def key_path(workdir: str) -> str:
    """The link's shared key (docs/protocol.md), made once per run: 64 hex digits, mode 0600."""
    path = os.path.join(workdir, "bench_rt.key")
    if not os.path.exists(path):
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(fd, "w") as f:
            f.write(secrets.token_hex(32) + "\n")
    return path


def write_config(workdir: str) -> str:
    path = os.path.join(workdir, "bench_rt.toml")
    with open(path, "w", encoding="utf-8") as f:
        f.write("# bench/bench_rt.py: the watchdogs a host stall trips, relaxed; the rest as the defaults\n"
                "[driver]\n"
                f"link_timeout_ms = {LINK_TIMEOUT_MS}\n"
                "degraded_min_share = 0.0\n"
                "vision_timeout_ms = 600000.0\n"
                f"stall_threshold_ms = {STALL_THRESHOLD_MS}\n"
                "overrun_max_stall_ms = 1000.0\n"
                "overrun_max_late = 63\n"
                "overrun_window_ms = 1000.0\n"
                "max_state_age_ms = 5000.0\n"
                f"rt_priority = {RT_PRIORITY}\n"
                f"key_file = \"{key_path(workdir)}\"\n")
    return path


def run_condition(cond: str, rnd: int, args, ctrl: str, emu_path: str, config: str, workdir: str,
                  records: list[dict]) -> None:
    """Appends the condition's record to `records` at once (a failure leaves it there, complete = false)."""
    loaded, fifo = cond.startswith("loaded"), cond.endswith("fifo")
    bare_first = rnd % 2 == 1
    rec = {"condition": cond, "round": rnd, "complete": False, "loaded": loaded, "fifo_requested": fifo,
           "hogs": args.hogs if loaded else 0, "order": "bare, loop" if bare_first else "loop, bare",
           "load_average_before": load_average()}
    records.append(rec)
    no_fifo = [] if fifo else ["--no-fifo"]
    tag = f"{cond}-{rnd}"
    with Hogs(rec["hogs"]), Emulator(emu_path, workdir, tag) as emu:
        rec["emulator_port"] = emu.port
        bare_cmd = [ctrl, "--bare-loop", f"{args.seconds:g}"] + no_fifo
        loop_cmd = [ctrl, "--config", config, "--driver", f"udp://127.0.0.1:{emu.port}", "--idle",
                    f"{args.seconds:g}", "--link-timeout-ms", f"{LINK_TIMEOUT_MS:g}"] + no_fifo
        plain_cmd = loop_cmd + ["--bench-without-safety-layer"]
        for what in (("bare", "loop", "plain") if bare_first else ("plain", "loop", "bare")):
            emu.check_alive()
            cmd = {"bare": bare_cmd, "loop": loop_cmd, "plain": plain_cmd}[what]
            seg = f"{cond} round {rnd}, {what}"
            print(f"  {seg}: {args.seconds:g} s ...", file=sys.stderr, flush=True)
            d, rc, err = run_json(cmd, seg, args.seconds)
            rec[what] = {"command": cmd, "exit_code": rc, "result": d, "stderr_tail": tail(err)}
            if rc != 0:
                why = d.get("outcome", "") + (f": {d['reason']}" if d.get("reason") else "")
                raise BenchError(f"{seg}: vgrasp-controller exited with code {rc} "
                                 f"({why or (tail(err, 1) or ['no message'])[0]})")
            rec[what]["figures"] = figures(d)
        emu.check_alive()
    rec["emulator_exit_code"], rec["emulator_stats"] = emu.exit_code, emu.stats
    rec["load_average_after"] = load_average()
    rec["complete"] = True


# ---- printing

def us(x) -> str:
    if x is None:
        return "-"
    return f"{x:.1f}" if abs(x) < 1000 else f"{x:.0f}"


def label(rec: dict, rounds: int) -> str:
    name = ("loaded " if rec["loaded"] else "idle ") + ("FIFO" if rec["fifo_requested"] else "OTHER")
    return name + (f" #{rec['round']}" if rounds > 1 else "")


def policy(f: dict, requested: bool) -> str:
    if f["sched_fifo"]:
        return "FIFO" + ("" if f["mlockall"] else "-nolock")
    return "OTHER!" if requested else "OTHER"


def per_mille(n: int, deadlines: int) -> float:
    return 1000.0 * n / deadlines if deadlines else float("nan")


def miss_per_mille(f: dict) -> float:
    """Deadlines missed per 1000 deadlines: each cycle met one, each miss skipped one."""
    return per_mille(f["deadline_misses"], f["cycles"] + f["deadline_misses"])


HEAD_FIG = "".join(f"{h:>9s}" for h in ("p50", "p99", "p99.9", "worst"))


def print_table(records: list[dict], rounds: int) -> None:
    print(f"{'':16s} {'':4s} {'policy':7s}|{'period jitter (us)':^36s}|{'wake-up latency (us)':^36s}|")
    print(f"{'condition':16s} {'what':4s} {'':7s}|{HEAD_FIG}|{HEAD_FIG}|"
          f"{'misses':>8s} {'miss%o':>6s} {'stalls':>7s} {'cycles':>7s}")
    for rec in records:
        for what in ("bare", "loop"):
            f = rec[what]["figures"]
            row = f"{label(rec, rounds) if what == 'bare' else '':16s} {what:4s} {policy(f, rec['fifo_requested']):7s}|"
            row += "".join(f"{us(f[f'jitter_{p}_us']):>9s}" for p in PERCENTILES) + "|"
            row += "".join(f"{us(f[f'late_{p}_us']):>9s}" for p in PERCENTILES) + "|"
            row += (f"{f['deadline_misses']:>8d} {miss_per_mille(f):>6.2f} "
                    f"{f['stalls']:>7d} {f['cycles']:>7d}")
            print(row)


def deltas(rec: dict) -> dict:
    b, lp = rec["bare"]["figures"], rec["loop"]["figures"]
    out = {}
    for kind in ("jitter", "late"):
        for p in PERCENTILES:
            k = f"{kind}_{p}_us"
            out[k] = None if b[k] is None or lp[k] is None else lp[k] - b[k]
    out["miss_per_mille"] = miss_per_mille(lp) - miss_per_mille(b)
    out["stall_per_mille"] = per_mille(lp["stalls"], lp["cycles"]) - per_mille(b["stalls"], b["cycles"])
    return out


def signed(x) -> str:
    if x is None:
        return "-"
    return f"{x:+.1f}" if abs(x) < 1000 else f"{x:+.0f}"


def print_deltas(records: list[dict], rounds: int) -> dict:
    """Loop minus bare per record, and (several rounds) the median over the rounds per condition."""
    print(f"{'':16s}|{'period jitter, loop - bare (us)':^36s}|{'wake-up latency, loop - bare (us)':^36s}|")
    print(f"{'condition':16s}|{HEAD_FIG}|{HEAD_FIG}|{'miss%o':>8s} {'stall%o':>8s}")

    def row(name: str, d: dict) -> None:
        line = f"{name:16s}|" + "".join(f"{signed(d[f'jitter_{p}_us']):>9s}" for p in PERCENTILES) + "|"
        line += "".join(f"{signed(d[f'late_{p}_us']):>9s}" for p in PERCENTILES) + "|"
        line += f"{d['miss_per_mille']:>+8.2f} {d['stall_per_mille']:>+8.2f}"
        print(line)

    medians = {}
    for rec in records:
        rec["loop_minus_bare"] = deltas(rec)
        row(label(rec, rounds), rec["loop_minus_bare"])
    if rounds > 1:
        for cond in dict.fromkeys(r["condition"] for r in records):
            ds = [r["loop_minus_bare"] for r in records if r["condition"] == cond]
            med = {}
            for k in ds[0]:
                vals = [d[k] for d in ds if d[k] is not None]
                med[k] = statistics.median(vals) if vals else None
            medians[cond] = med
            name = [label(r, 1) for r in records if r["condition"] == cond][0]
            row(f"{name} med", med)
    return medians


def print_emulator(records: list[dict], rounds: int) -> None:
    for rec in records:
        s = rec.get("emulator_stats") or {}
        if not s:
            print(f"  {label(rec, rounds):16s} no stats (exit code {rec.get('emulator_exit_code')})")
            continue
        share = s.get("late_share")
        print(f"  {label(rec, rounds):16s} steps {s.get('steps', '-')}, late {s.get('late_steps', '-')}"
              f" ({'-' if share is None else f'{100 * share:.1f} %'}), skipped {s.get('skipped_steps', '-')}, "
              f"worst wake-up {s.get('worst_wake_late_ms', '-')} ms, watchdog holds {s.get('watchdog_holds', '-')}")


def print_compute(records: list[dict], rounds: int) -> None:
    print(f"{'condition':<16} {'with p50':>9} {'p99':>7} {'without p50':>12} {'p99':>7} {'added p50':>10} {'p99':>7}")
    for r in records:
        w, wo = r["loop"]["figures"], r["plain"]["figures"]
        if w.get("compute_p50_us") is None or wo.get("compute_p50_us") is None:
            continue
        add50 = w["compute_p50_us"] - wo["compute_p50_us"]
        add99 = w["compute_p99_us"] - wo["compute_p99_us"]
        print(f"{label(r, rounds):<16} {us(w['compute_p50_us']):>9} {us(w['compute_p99_us']):>7} "
              f"{us(wo['compute_p50_us']):>12} {us(wo['compute_p99_us']):>7} {signed(add50):>10} {signed(add99):>7}")


def write_json(path: str, data: dict) -> None:
    tmp = path + ".part"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1, allow_nan=False, default=str)
        f.write("\n")
    os.replace(tmp, path)


def clean_nan(x):
    """NaN (a per-mille of zero cycles) as null, so the JSON stays strict."""
    if isinstance(x, float) and x != x:
        return None
    if isinstance(x, dict):
        return {k: clean_nan(v) for k, v in x.items()}
    if isinstance(x, list):
        return [clean_nan(v) for v in x]
    return x


def on_sigterm(signum, frame):
    # unwinds through the context managers (hogs and emulator stopped), then reported like any failure
    raise BenchError(f"stopped by {signal.Signals(signum).name}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=60.0,
                    help="length of each bare and each loop segment (default 60)")
    ap.add_argument("--rounds", type=int, default=1,
                    help="bare/loop pairs per condition, the order alternating (default 1)")
    ap.add_argument("--conditions", default=",".join(CONDITIONS),
                    help=f"comma-separated subset of {', '.join(CONDITIONS)} (default all, in that order)")
    ap.add_argument("--hogs", type=int, default=max(1, (os.cpu_count() or 2) - 1),
                    help="busy-loop processes in the loaded conditions (default: one per core but one)")
    ap.add_argument("--controller", default=None, help="vgrasp-controller (default: build/lead, build/cpp, "
                    "build, .venv/bin of the repository, then PATH)")
    ap.add_argument("--emulator", default=None, help="vgrasp-hand-emulator (default: searched like --controller)")
    ap.add_argument("--json", default=None, help="write every figure, command and result here")
    args = ap.parse_args(argv)
    if not (0 < args.seconds <= 3600):
        ap.error(f"--seconds: expected 0 < S <= 3600 (the controller's --bare-loop limit), got {args.seconds:g}")
    if args.rounds < 1:
        ap.error(f"--rounds: expected at least 1, got {args.rounds}")
    if args.hogs < 1:
        ap.error(f"--hogs: expected at least 1, got {args.hogs}")
    conds = [c.strip() for c in args.conditions.split(",") if c.strip()]
    unknown = [c for c in conds if c not in CONDITIONS]
    if unknown or not conds:
        ap.error(f"--conditions: unknown condition(s) {', '.join(unknown) or '(none given)'}; "
                 f"expected some of {', '.join(CONDITIONS)}")
    if args.json:
        d = os.path.dirname(os.path.abspath(args.json))
        if not os.path.isdir(d):
            ap.error(f"--json: the folder '{d}' does not exist")

    signal.signal(signal.SIGTERM, on_sigterm)
    records, header, error = [], {}, None
    t0 = time.monotonic()
    try:
        ctrl = find_binary("vgrasp-controller", args.controller)
        emu = find_binary("vgrasp-hand-emulator", args.emulator)
        header = {"source": git_source(), "controller": describe_binary(ctrl), "emulator": describe_binary(emu),
                  "cpu": cpu_name(), "cpus": os.cpu_count(), "kernel": platform.release(),
                  "euid": os.geteuid(), "load_average_start": load_average(), "seconds": args.seconds,
                  "rounds": args.rounds, "hogs": args.hogs, "conditions": conds,
                  "link_timeout_ms": LINK_TIMEOUT_MS, "rt_priority": RT_PRIORITY,
                  "stall_threshold_ms": STALL_THRESHOLD_MS}
        print(f"{header['cpu']} | {header['cpus']} CPUs | Linux {header['kernel']} | euid {header['euid']} | "
              f"load average {header['load_average_start']}")
        print(f"source: {header['source']}")
        print(f"controller: {header['controller']}")
        print(f"emulator:   {header['emulator']}")
        n_seg = 3 * len(conds) * args.rounds
        print(f"{args.seconds:g} s per segment, {len(conds)} condition(s) x {args.rounds} round(s) "
              "x (bare, loop, plain): "
              f"{n_seg * args.seconds:g} s of measurement; loaded = {args.hogs} busy-loop process(es); "
              f"1 ms period, FIFO priority {RT_PRIORITY}")
        with tempfile.TemporaryDirectory(prefix="vgrasp-bench-rt-") as workdir:
            config = write_config(workdir)
            for rnd in range(1, args.rounds + 1):
                for cond in conds:
                    run_condition(cond, rnd, args, ctrl, emu, config, workdir, records)
    except BenchError as e:
        error = str(e)
    except KeyboardInterrupt:
        error = "interrupted"

    wall = time.monotonic() - t0
    done = [r for r in records if r["complete"]]
    if done:
        print("\nbare = clock_nanosleep(TIMER_ABSTIME) loop; loop = the controller's real-time loop holding the "
              "emulated hand over UDP;\npolicy as granted (OTHER! = SCHED_FIFO asked for and refused); "
              "miss%o = deadlines missed per 1000 (cycles + misses)\n")
        print_table(done, args.rounds)
        print("\nWhat the loop adds (loop - bare; p99.9 and worst are dominated by host stalls here: read p50, p99):")
        medians = print_deltas(done, args.rounds)
        print("\nCompute time of a cycle, wake-up to send (us), with the safety layer (limiter, monitors) "
              "and without it:")
        print_compute(done, args.rounds)
        print("\nEmulator (its own 1 kHz stepping, SCHED_OTHER):")
        print_emulator(done, args.rounds)
        refused = [label(r, args.rounds) for r in done for w in ("bare", "loop")
                   if r["fifo_requested"] and not r[w]["figures"]["sched_fifo"]]
        if refused:
            print(f"\nwarning: SCHED_FIFO was refused in: {', '.join(dict.fromkeys(refused))}")
        print(f"\n{wall:.0f} s wall; load average now {load_average()}")
    else:
        medians = {}
    if args.json and (records or header):
        data = {"header": header, "wall_s": round(wall, 2), "error": error, "records": records,
                "loop_minus_bare_median": medians}
        write_json(args.json, clean_nan(data))
        print(f"wrote {args.json}" + (" (partial)" if error else ""))
    if error:
        print(f"bench_rt: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
