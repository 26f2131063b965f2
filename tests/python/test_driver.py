"""The driver end to end, on loopback: vgrasp-controller and vgrasp-hand-emulator as
separate processes over UDP, with the emulator's faults, its death, and signals.

Wall-clock timing on these machines is not real-time (the host stalls processes for tens
of milliseconds), so these runs use a longer link timeout than the default 20 ms; the
default's timing is proven on the injected clock (ctest RtLoop.*). What is asserted here
is the logic that wall time cannot disturb: which rule stopped the hand, how much
on-time silence it counted, how many cycles after a signal the safe command went out,
and that the hand (the emulator) received it.
"""

import copy
import json
import os
import pickle
import signal
import subprocess
import time
from pathlib import Path

import pytest
import vgrasp

CONTROLLER = vgrasp.executable("vgrasp-controller")
EMULATOR = vgrasp.executable("vgrasp-hand-emulator")


def read_jsonl(path):
    if not os.path.exists(path):
        return []
    out = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                out.append(json.loads(line))
    return out


def make_key(tmp_path):
    """A fresh shared key (mode 0600) made by the emulator's --keygen, as a user would."""
    path = tmp_path / "link.key"
    if not path.exists():
        p = subprocess.run([EMULATOR, "--keygen", str(path)], capture_output=True, text=True, timeout=30)
        assert p.returncode == 0, p.stderr
    assert (os.stat(path).st_mode & 0o077) == 0
    return str(path)


class Emulator:
    """vgrasp-hand-emulator on a free port (with the test's key), killed at the end of the test."""

    def __init__(self, tmp_path, *flags):
        self.log = str(tmp_path / "emulator.jsonl")
        self.key = make_key(tmp_path)
        self.proc = subprocess.Popen([EMULATOR, "--port", "0", "--log", self.log, "--key", self.key, *flags],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        assert line, f"the emulator did not start: {self.proc.stderr.read()}"
        info = json.loads(line)
        self.port = info["control_port"]
        assert info["camera_port"] == self.port + 1
        self.url = f"udp://127.0.0.1:{self.port}"

    def events(self, name=None):
        ev = read_jsonl(self.log)
        return [e for e in ev if name is None or e["event"] == name]

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        for pipe in (self.proc.stdout, self.proc.stderr):
            if pipe is not None and not pipe.closed:
                pipe.close()


@pytest.fixture
def emulator_factory(tmp_path):
    started = []

    def make(*flags):
        e = Emulator(tmp_path, *flags)
        started.append(e)
        return e

    yield make
    for e in started:
        e.stop()


# The wall-clock runs here tolerate this machine's host stalls (tens of milliseconds,
# several times a minute): the overrun budget of `vgrasp-controller --tolerate-host-stalls`
# (docs/driver.md). The defaults, for a real-time machine, are proven on an injected clock.
WALL_CLOCK_BUDGET = {"overrun_max_stall_ms": 1000, "overrun_max_late": 63, "overrun_window_ms": 1000}


def config_file(tmp_path, **driver):
    driver = {**WALL_CLOCK_BUDGET, **driver}
    if str(driver.get("driver", "")).startswith("udp://") and "insecure" not in driver:
        driver.setdefault("key_file", make_key(tmp_path))
    lines = ["[driver]"]
    for k, v in driver.items():
        lines.append(f"{k} = {json.dumps(v)}" if not isinstance(v, bool) else f"{k} = {'true' if v else 'false'}")
    p = tmp_path / "controller.toml"
    p.write_text("\n".join(lines) + "\n")
    return str(p)


def start_controller(tmp_path, url, **driver):
    log = str(tmp_path / "controller.jsonl")
    cfg = config_file(tmp_path, driver=url, log=log, **driver)
    proc = subprocess.Popen([CONTROLLER, "--config", cfg], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return proc, log


def finish(proc, timeout=120):
    out, err = proc.communicate(timeout=timeout)
    lines = [x for x in out.splitlines() if x.strip()]
    assert lines, f"no result printed; stderr: {err}"
    return proc.returncode, json.loads(lines[-1]), err


def wait_for_phase(log, phase, timeout=60):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if any(e["event"] == "phase_begin" and e["phase"] == phase for e in read_jsonl(log)):
            return
        time.sleep(0.01)
    raise AssertionError(f"phase {phase} did not begin within {timeout} s")


PHASES = ["calibrate", "plan", "preshape", "approach", "force", "lift", "manipulate"]


@pytest.mark.slow
def test_grasp_over_udp_with_five_percent_loss_succeeds(emulator_factory, tmp_path):
    emu = emulator_factory("--loss", "0.05", "--fault-seed", "3", "--max-catchup", "300")
    # A window of a second: a host stall of the emulator's of 100 ms then costs the share
    # a tenth, not a third (the 5 % loss keeps it near 0.95 against the 0.8 minimum).
    proc, log = start_controller(tmp_path, emu.url, link_timeout_ms=300, degraded_window_ms=1000)
    code, r, err = finish(proc)
    assert code == 0, (r["outcome"], r["reason"], err)
    assert r["outcome"] == "success"
    ex = r["execution"]
    assert [p["name"] for p in ex["phases"]] == PHASES
    assert all(p["ok"] for p in ex["phases"])
    assert ex["grasped"] and ex["manipulated"]
    # The loss was real, both ways: about 5 % of the states never came.
    link = r["link"]
    emu.stop()
    stats = emu.events("stats")
    assert stats, "the emulator wrote no stats"
    sent = stats[-1]["state_faults"]["offered"]
    dropped = stats[-1]["state_faults"]["dropped"]
    assert 0.03 < dropped / sent < 0.07
    assert 0.03 < stats[-1]["command_faults"]["dropped"] / stats[-1]["command_faults"]["offered"] < 0.07
    assert link["accepted"] <= sent - dropped
    # The object was really up at the end (the emulator's truth).
    assert stats[-1]["object_z_mm"] > 20.0


@pytest.mark.slow
def test_fifty_percent_loss_stops_safely_through_the_degraded_link_rule(emulator_factory, tmp_path):
    emu = emulator_factory("--loss", "0.5", "--fault-seed", "5", "--max-catchup", "300")
    proc, log = start_controller(tmp_path, emu.url, link_timeout_ms=300, degraded_window_ms=1000)
    code, r, err = finish(proc)
    assert code == 5, (r["outcome"], r["reason"], err)
    assert r["stop"] == "degraded link"
    assert r["share_at_stop"] < 0.8
    assert "safety stop: degraded link" in err
    events = read_jsonl(log)
    safe = [e for e in events if e["event"] == "safe_state"]
    assert len(safe) == 1 and safe[0]["reason"] == "degraded link"
    assert events[-1]["event"] == "end" and events[-1]["exit_code"] == 5
    # The hand got the safe command despite the loss (it is repeated while the loop lingers).
    time.sleep(0.2)
    modes = emu.events("mode")
    assert modes and modes[-1]["to"] == "hold"


@pytest.mark.slow
def test_emulator_killed_mid_grasp_the_hand_is_safe_after_the_link_timeout(emulator_factory, tmp_path):
    emu = emulator_factory()
    timeout_ms = 100
    # The degraded-link rule would see a dead link first (50 silent cycles take the
    # window's share under 0.8); relaxed here so the link timeout is what is measured.
    proc, log = start_controller(tmp_path, emu.url, link_timeout_ms=timeout_ms, degraded_min_share=0.3)
    wait_for_phase(log, "preshape")
    emu.proc.kill()  # SIGKILL: the hand controller dies without a word
    emu.proc.wait()
    code, r, err = finish(proc)
    assert code == 5, (r["outcome"], r["reason"], err)
    assert r["stop"] == "link timeout"
    # Silence counted to the timeout, and the safe command in that same cycle: within the
    # timeout plus one cycle of the last valid state (a cycle late by less than the stall
    # threshold counts its whole time, up to 2 ms more).
    assert timeout_ms <= r["silence_at_stop_ms"] <= timeout_ms + 1.0 + 2.0
    assert r["execution"]["failed_phase"] in ("preshape", "approach")
    assert "safety stop (link timeout)" in r["execution"]["failure"]
    # In wall time the stop never came early (host stalls can only make it later, and are
    # logged as stalls when they are).
    # (The timeout counts from when the last valid state was taken: its arrival less its
    # estimated age. since_last_valid_ms counts from its arrival, so it may fall short of
    # the timeout by that age: tens of microseconds on a loaded loopback, never a cycle.)
    age_ms = r["silence_at_stop_ms"] - r["since_last_valid_ms"]
    assert 0.0 <= age_ms < 1.0, age_ms
    assert r["since_last_valid_ms"] >= timeout_ms - age_ms - 1e-6


@pytest.mark.slow
def test_sigterm_mid_grasp_is_safe_within_one_cycle(emulator_factory, tmp_path):
    emu = emulator_factory()
    proc, log = start_controller(tmp_path, emu.url, link_timeout_ms=300, safe_state="open")
    wait_for_phase(log, "preshape")
    proc.send_signal(signal.SIGTERM)
    code, r, err = finish(proc)
    assert code == 5, (r["outcome"], r["reason"], err)
    assert r["stop"] == "signal"
    assert r["signal_cycle"] > 0
    assert r["stop_cycle"] - r["signal_cycle"] <= 1
    assert r["execution"]["failed_phase"] == "preshape"
    time.sleep(0.2)
    modes = emu.events("mode")
    assert modes and modes[-1]["to"] == "open"


def test_sim_driver_grasp_through_the_real_time_loop(tmp_path):
    log = str(tmp_path / "sim.jsonl")
    p = subprocess.run([CONTROLLER, "--driver", "sim", "--log", log], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout.strip().splitlines()[-1])
    assert r["outcome"] == "success"
    assert [x["name"] for x in r["execution"]["phases"]] == PHASES
    # lockstep: simulated time, no wall-clock misses
    assert r["timing"]["deadline_misses"] == 0
    names = [e["event"] for e in read_jsonl(log)]
    assert names[0] == "start" and names[-1] == "end"
    assert names.count("phase_begin") == 7 and names.count("phase_end") == 7


def test_python_run_sim_matches_the_binary():
    r = vgrasp.run(driver="sim")
    assert r["exit_code"] == 0 and r["outcome"] == "success"
    assert r["execution"]["grasped"] and r["execution"]["manipulated"]
    # The same result typed: attributes of the C++ ControllerResult, and the dict is its JSON line.
    assert isinstance(r, dict) and isinstance(r, vgrasp.RunResult)
    assert r.exit_code == 0 and r.outcome == "success" and r.stop == r["stop"]
    assert r.link.accepted == r["link"]["accepted"] and r.timing.cycles == r["timing"]["cycles"] > 0
    assert r.realtime.priority == r["realtime"]["priority"]
    assert r.report.grasped and r.report.manipulated and len(r.report.phases) == len(r["execution"]["phases"])
    assert json.loads(r.to_json()) == r.to_dict() == dict(r)
    assert json.loads(json.dumps(r)) == dict(r)  # still a plain JSON-able mapping
    assert pickle.loads(pickle.dumps(r)) == dict(r) and copy.deepcopy(r) == dict(r)
    with pytest.raises(AttributeError):
        _ = r.no_such_field


@pytest.mark.slow
def test_vgrasp_run_cli_over_udp(emulator_factory, tmp_path):
    emu = emulator_factory()
    out = tmp_path / "result.json"
    cfg = config_file(tmp_path, link_timeout_ms=300, degraded_window_ms=1000, key_file=emu.key)
    p = subprocess.run([vgrasp.executable("vgrasp"), "run", "--driver", emu.url, "--config", cfg, "--json", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "success (exit 0)" in p.stdout
    r = json.loads(out.read_text())
    assert r["link"]["accepted"] > 5000


def test_refuses_without_required_realtime(tmp_path):
    cfg = config_file(tmp_path, driver="udp://127.0.0.1:9", sched_fifo=False, require_realtime=True)
    p = subprocess.run([CONTROLLER, "--config", cfg], capture_output=True, text=True, timeout=30)
    assert p.returncode == 6, p.stderr
    r = json.loads(p.stdout.strip().splitlines()[-1])
    assert r["outcome"] == "refused"
    assert "SCHED_FIFO" in r["reason"] and "mlockall" in r["reason"]


def test_no_hand_at_the_address_is_a_link_timeout(tmp_path):
    # Nobody listens on the port: the handshake gets no answer (logged), and no state ever
    # comes (the start-up allowance is 2 s).
    log = str(tmp_path / "nohand.jsonl")
    cfg = config_file(tmp_path, driver="udp://127.0.0.1:9", link_timeout_ms=50, handshake_timeout_ms=200, log=log)
    p = subprocess.run([CONTROLLER, "--config", cfg], capture_output=True, text=True, timeout=30)
    assert p.returncode == 5, p.stderr
    r = json.loads(p.stdout.strip().splitlines()[-1])
    assert r["stop"] == "link timeout"
    assert "execution" not in r
    failed = [e for e in read_jsonl(log) if e["event"] == "handshake_failed"]
    assert failed and "no answer to the session handshake" in failed[0]["message"]


def test_udp_without_a_key_or_with_an_open_key_file_is_refused(tmp_path):
    p = subprocess.run([CONTROLLER, "--driver", "udp://127.0.0.1:9"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2, p.stderr
    assert "needs a shared key" in p.stderr and "--keygen" in p.stderr
    key = make_key(tmp_path)
    os.chmod(key, 0o644)
    for cmd in ([CONTROLLER, "--driver", "udp://127.0.0.1:9", "--key", key],
                [EMULATOR, "--port", "0", "--key", key, "--duration", "0.1"]):
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
        assert p.returncode == 2, p.stderr
        assert "chmod 600" in p.stderr and len(p.stderr.strip().splitlines()) == 1
    p = subprocess.run([EMULATOR, "--port", "0", "--duration", "0.1"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and "needs a shared key" in p.stderr
    # --keygen never overwrites.
    p = subprocess.run([EMULATOR, "--keygen", key], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and "cannot create" in p.stderr


def test_insecure_mode_works_and_is_loud(tmp_path):
    log = str(tmp_path / "emu.jsonl")
    emu = subprocess.Popen([EMULATOR, "--port", "0", "--insecure", "--log", log], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True)
    try:
        port = json.loads(emu.stdout.readline())["control_port"]
        clog = str(tmp_path / "ctl.jsonl")
        # insecure=False in the file (so no key file is added); --insecure on the command line.
        cfg = config_file(tmp_path, driver=f"udp://127.0.0.1:{port}", link_timeout_ms=300, degraded_min_share=0.3,
                          log=clog, insecure=False)
        p = subprocess.run([CONTROLLER, "--config", cfg, "--insecure", "--idle", "0.3"], capture_output=True,
                           text=True, timeout=60)
        assert p.returncode == 0, p.stderr
        assert "WARNING: --insecure" in p.stderr
        assert any(e["event"] == "warning" and "INSECURE" in e["message"] for e in read_jsonl(clog))
        assert json.loads(p.stdout.strip().splitlines()[-1])["link"]["accepted"] > 100
    finally:
        emu.terminate()
        _, err = emu.communicate(timeout=10)
    assert "WARNING: --insecure" in err
    assert any(e["event"] == "warning" and "INSECURE" in e["message"] for e in read_jsonl(log))


@pytest.mark.parametrize("args,needle", [
    (["--driver", "udp://nohost"], "driver.driver"),
    (["--driver", "tcp://127.0.0.1:5"], "driver.driver"),
    (["--log", "/nonexistent/dir/log.jsonl"], "cannot write"),
    (["--frobnicate"], "unknown argument"),
    (["--config", "/nonexistent.toml"], "nonexistent.toml"),
])
def test_controller_bad_input_exit_2(args, needle):
    p = subprocess.run([CONTROLLER, *args], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2, p.stderr
    assert needle in p.stderr
    assert "Traceback" not in p.stderr


def test_controller_bad_config_value_exit_2(tmp_path):
    cfg = config_file(tmp_path, force_clamp_n=20.0, force_limit_n=10.0)
    p = subprocess.run([CONTROLLER, "--config", cfg], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2
    assert "driver.force_clamp_n" in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1


def idle_run(tmp_path, url, seconds, **driver):
    cfg = config_file(tmp_path, driver=url, log=str(tmp_path / "idle.jsonl"), **driver)
    p = subprocess.run([CONTROLLER, "--config", cfg, "--idle", str(seconds)], capture_output=True, text=True,
                       timeout=60)
    return p.returncode, json.loads(p.stdout.strip().splitlines()[-1]), p.stderr


@pytest.mark.slow
def test_every_protocol_fault_is_counted_and_not_acted_upon(emulator_factory, tmp_path):
    # Duplicates, reordering, corruption and 30 ms delays (beyond the 10 ms age limit) on
    # the states; the loop holds the hand for 2 s and counts each kind.
    emu = emulator_factory("--duplicate", "0.05", "--reorder", "0.05", "--corrupt", "0.05",
                           "--delay", "0.05", "--delay-ms", "30", "--faults-one-way", "--fault-seed", "7")
    code, r, err = idle_run(tmp_path, emu.url, 2, link_timeout_ms=300, degraded_min_share=0.5)
    assert code == 0, (r["outcome"], r["reason"], err)
    link = r["link"]
    for kind in ("duplicate", "reordered", "unauthenticated", "late"):  # a flipped bit fails the MAC
        assert link[kind] > 10, (kind, link)
    assert link["received"] == (link["accepted"] + link["corrupt"] + link["bad_version"] + link["wrong_type"]
                                + link["duplicate"] + link["reordered"] + link["late"] + link["unauthenticated"]
                                + link["seq_jump"] + link["off_clock"])


@pytest.mark.slow
def test_a_stalled_hand_is_a_silent_link(emulator_factory, tmp_path):
    # The emulator stops for a second: the controller woke on time and nothing came.
    emu = emulator_factory("--stall-at", "0.5", "--stall-ms", "1000")
    code, r, err = idle_run(tmp_path, emu.url, 3, link_timeout_ms=60, degraded_min_share=0.5)
    assert code == 5, (r["outcome"], r["reason"], err)
    assert r["stop"] == "link timeout"
    assert 60.0 <= r["silence_at_stop_ms"] <= 61.0 + 2.0  # a late (unstalled) cycle counts its whole time


def test_python_run_rejects_a_bad_driver():
    with pytest.raises(vgrasp.ConfigError, match="driver.driver"):
        vgrasp.run(driver="serial:///dev/ttyS0")


def test_bare_sleep_loop_counts_its_cycles():
    r = vgrasp.bare_sleep_loop(period_ms=1.0, seconds=0.05)
    assert r["event"] == "bare_loop"
    assert r["cycles"] == 50
    assert r["late_p50_us"] >= 0 and r["late_worst_us"] >= r["late_p50_us"]
    assert sum(n for _, n in r["jitter_histogram_us"]) == 50
    with pytest.raises(vgrasp.InputError, match="period"):
        vgrasp.bare_sleep_loop(period_ms=0.01, seconds=0.05)


def test_bare_sleep_loop_result_is_typed():
    r = vgrasp.bare_sleep_loop(period_ms=1.0, seconds=0.02)
    # A dict of the --bare-loop line, the typed C++ BareLoopResult behind it as attributes.
    assert isinstance(r, dict) and isinstance(r, vgrasp.BareRunResult)
    assert isinstance(r._result, vgrasp.BareLoopResult)
    assert r.sched_fifo is r["sched_fifo"] is False and r.mlockall is r["mlockall"]
    assert r.timing.cycles == r["cycles"] == 20
    assert r.timing.jitter_histogram == [n for _, n in r["jitter_histogram_us"]]
    assert json.loads(r.to_json()) == r._result.to_dict() == r.to_dict() == dict(r)
    assert pickle.loads(pickle.dumps(r)) == dict(r)
    with pytest.raises(AttributeError):
        r._result.sched_fifo = True  # read-only
    # The same line as vgrasp-controller --bare-loop prints: the golden's keys, in order.
    golden = (Path(__file__).parents[1] / "data" / "bare_loop_result.json").read_text()
    assert list(json.loads(golden)) == list(json.loads(r.to_json()))
