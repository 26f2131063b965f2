"""A hostile sender on localhost during a grasp over UDP (protocol v2, docs/protocol.md).

The attacker does not hold the key. From its own ports it sends, to the emulated hand's
control and camera ports and to the controller's own sockets: a replayed genuine Hello
(one made with the key, as if captured), forged and version-1 commands, commands and
frame requests authenticated with the long-term key instead of the session's, and
oversized and overlapping camera chunks. The grasp must complete; under a 10,000-datagram
flood it completes, or stops with the link as its reason and the hand safe. In every case
the attacker gets no byte back, and the controller's resident memory stays under a bound.

The attacker cannot spoof the emulator's address (no raw sockets here): the controller's
sockets are connected, so the kernel drops its datagrams there. The emulator's side is the
one that must filter, pin and stay silent; the client's own reassembly limits are tested
with an attacker holding the session key in C++ (CameraLink.*, WireFuzz.*).
"""

import hashlib
import os
import random
import socket
import struct
import threading
import time

from test_driver import Emulator, finish, read_jsonl, start_controller

#: The controller's peak resident memory (VmHWM) must stay below this. Measured: 63-64 MB
#: for a whole grasp, attacked or flooded alike (the camera buffers are fixed at start).
RSS_BOUND_MB = 200


def mac(key, data):
    return hashlib.blake2b(data, digest_size=16, key=key).digest()


def header(typ, seq, version=2):
    return struct.pack("<HBBIq", 0x4756, version, typ, seq, time.monotonic_ns())


def read_key(path):
    with open(path) as f:
        return bytes.fromhex(f.read().strip())


def controller_ports(pid):
    """The UDP ports of a process's sockets (from /proc: fd -> socket inode -> /proc/net/udp)."""
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            link = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if link.startswith("socket:["):
            inodes.add(link[8:-1])
    ports = []
    with open("/proc/net/udp") as f:
        next(f)
        for line in f:
            parts = line.split()
            if parts[9] in inodes:
                ports.append(int(parts[1].split(":")[1], 16))
    return ports


def vm_kb(pid, field):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


class Attacker:
    """Sockets on their own ports; records every byte that ever comes back to them."""

    def __init__(self, key, control_port, rng_seed):
        self.key = key
        self.control = control_port
        self.camera = control_port + 1
        self.rng = random.Random(rng_seed)
        self.socks = [socket.socket(socket.AF_INET, socket.SOCK_DGRAM) for _ in range(4)]
        for s in self.socks:
            s.bind(("127.0.0.1", 0))
        self.sent = 0
        self.hello = None

    def send(self, data, port):
        s = self.rng.choice(self.socks)
        try:
            s.sendto(data, ("127.0.0.1", port))
            self.sent += 1
        except OSError:
            pass

    def capture_a_hello(self):
        """A genuine Hello of an earlier controller (authentic under the long-term key),
        as an eavesdropper would have captured it: that controller's socket sent it and was
        answered. The attacker replays it from then on."""
        body = header(5, 0) + os.urandom(16) + bytes(16)
        self.hello = body + mac(self.key, body)
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as earlier:
            earlier.settimeout(5)
            earlier.sendto(self.hello, ("127.0.0.1", self.control))
            ack = earlier.recv(128)
        assert len(ack) == 64 and ack[3] == 6 and ack[16:32] == self.hello[16:32]

    def captured_hello(self):
        return self.hello

    def volley(self, targets):
        """One of each kind of hostile datagram."""
        k, r = self.key, self.rng
        cmd_body = header(2, r.randrange(1 << 32)) + bytes([3, 0, 0, 0]) + struct.pack("<I", 1) + bytes(8 * 17)
        self.send(self.captured_hello(), self.control)
        self.send(cmd_body + os.urandom(16), self.control)                    # forged MAC
        self.send(cmd_body + mac(k, cmd_body), self.control)                  # long-term key, not the session's
        v1 = bytearray(164)
        v1[0:4] = bytes([0x56, 0x47, 1, 2])
        self.send(bytes(v1), self.control)                                    # protocol version 1
        req = header(3, r.randrange(1, 1 << 32)) + struct.pack("<II", r.randrange(1, 1 << 32), 0)
        self.send(req + mac(k, req), self.camera)                             # frame request, long-term key
        self.send(req + os.urandom(16), self.camera)
        self.send(self.captured_hello(), self.camera)
        # Camera chunks: a 65535 x 65535 frame (4 GiB), and overlapping offsets.
        for w, h, off, n in ((65535, 65535, 0, 8192), (640, 480, 100, 8192), (640, 480, 8191, 4000)):
            ch = header(4, r.randrange(1 << 32)) + struct.pack("<IIHHHHIIq", r.randrange(1, 100), 1, w, h, 0,
                                                               (w * h + 8191) // 8192 & 0xFFFF, off, n, 0)
            ch += os.urandom(n)
            for port in targets:
                self.send(ch + mac(k, ch), port)

    def flood(self, n, targets):
        for i in range(n):
            port = targets[i % len(targets)]
            self.send(os.urandom(self.rng.randrange(1, 300)), port)

    def received_nothing(self):
        for s in self.socks:
            s.settimeout(0.3)
            try:
                data = s.recv(65536)
            except (TimeoutError, BlockingIOError):
                continue
            except ConnectionRefusedError:
                continue
            raise AssertionError(f"the attacker got {len(data)} bytes back")
        return True

    def close(self):
        for s in self.socks:
            s.close()


def run_attacked_grasp(tmp_path, flood):
    emu = Emulator(tmp_path, "--max-catchup", "300")
    try:
        key = read_key(emu.key)
        attacker = Attacker(key, emu.port, 11 if flood else 7)
        attacker.capture_a_hello()
        proc, log = start_controller(tmp_path, emu.url, link_timeout_ms=300, degraded_window_ms=1000)
        stop = threading.Event()
        peak_kb = [0]

        def attack():
            # Wait until the controller runs (its handshake done, both its sockets open),
            # then attack the emulator's ports and the controller's own until the grasp ends.
            targets = [emu.port, emu.port + 1]
            t0 = time.monotonic()
            while not stop.is_set() and time.monotonic() - t0 < 30:
                if any(e["event"] == "phase_begin" for e in read_jsonl(log)):
                    break
                time.sleep(0.02)
            if proc.poll() is None:
                targets += [p for p in controller_ports(proc.pid) if p not in targets]
            flooded = False
            while not stop.is_set():
                attacker.volley(targets)
                if flood and not flooded:
                    attacker.flood(10_000, targets)
                    flooded = True
                hwm = vm_kb(proc.pid, "VmHWM")
                if hwm:
                    peak_kb[0] = max(peak_kb[0], hwm)
                time.sleep(0.005)

        t = threading.Thread(target=attack, daemon=True)
        t.start()
        try:
            code, r, err = finish(proc, timeout=180)
        finally:
            stop.set()
            t.join(timeout=10)
        assert attacker.received_nothing()
        attacker.close()
        emu.stop()
        return code, r, err, emu, attacker, peak_kb[0], log
    finally:
        emu.stop()


def emulator_stats(emu):
    stats = emu.events("stats")
    assert stats, "the emulator wrote no stats"
    return stats[-1]


def test_replayed_and_forged_datagrams_from_other_ports_change_nothing(tmp_path):
    code, r, err, emu, attacker, peak_kb, log = run_attacked_grasp(tmp_path, flood=False)
    assert code == 0, (r["outcome"], r.get("reason"), err)
    assert r["outcome"] == "success"
    assert r["execution"]["grasped"] and r["execution"]["manipulated"]
    st = emulator_stats(emu)
    assert attacker.sent > 200
    assert st["sessions"] == 1 and st["controller_changes"] == 0   # the pin never moved
    assert st["hellos_answered"] == 2                              # the earlier controller's, and ours
    assert st["hellos_ignored"] > 10                                # the replays
    assert st["foreign"] > 10                                       # forged and wrongly keyed commands
    assert st["commands"]["bad_version"] > 10
    assert st["frame_requests_ignored"] > 10
    assert st["object_z_mm"] > 20.0                                 # the object really went up
    assert 0 < peak_kb < RSS_BOUND_MB * 1024, peak_kb
    print(f"controller VmHWM {peak_kb / 1024:.0f} MB; attacker sent {attacker.sent} datagrams, got none back")


def test_a_ten_thousand_datagram_flood_completes_or_stops_on_the_link_safely(tmp_path):
    code, r, err, emu, attacker, peak_kb, log = run_attacked_grasp(tmp_path, flood=True)
    assert attacker.sent > 10_000
    if code != 0:
        assert code == 5, (r["outcome"], r.get("reason"), err)
        assert r["stop"] in ("link timeout", "degraded link"), r["stop"]
        events = read_jsonl(log)
        assert [e for e in events if e["event"] == "safe_state"]
        modes = emu.events("mode")
        assert modes and modes[-1]["to"] in ("hold", "open")
    else:
        assert r["outcome"] == "success"
    st = emulator_stats(emu)
    assert st["sessions"] == 1 and st["controller_changes"] == 0
    assert 0 < peak_kb < RSS_BOUND_MB * 1024, peak_kb
    print(f"flood: exit {code}; controller VmHWM {peak_kb / 1024:.0f} MB; attacker sent {attacker.sent}, got none back")
