"""`./dopus launch`: processes that talk, clean Ctrl-C, a dead node named, single-process mode, bad files."""

from __future__ import annotations

import os
import queue
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from dopus_common.launch import LaunchError, load_launch_file
from tests.conftest import next_domain_id

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "launch" / "demo.yaml"


class Launcher:
    """The launcher in a child process, its output lines collected in a queue."""

    def __init__(self, *extra: str, launch_file: Path = DEMO) -> None:
        cmd = [sys.executable, "-m", "dopus_common.cli", "launch", str(launch_file), "--ros-domain-id",
               str(next_domain_id()), *extra]
        self.proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     env=dict(os.environ, PYTHONUNBUFFERED="1"))
        self.lines: queue.Queue[str] = queue.Queue()
        self.seen: list[str] = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in iter(self.proc.stdout.readline, ""):
            self.lines.put(line)

    def wait_for(self, pattern: str, timeout_s: float = 30.0) -> re.Match:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            try:
                line = self.lines.get(timeout=0.1)
            except queue.Empty:
                continue
            self.seen.append(line)
            match = re.search(pattern, line)
            if match:
                return match
        raise AssertionError(f"no line matching {pattern!r}; output:\n{''.join(self.seen)}")

    def finish(self, timeout_s: float = 30.0) -> int:
        rc = self.proc.wait(timeout=timeout_s)
        while not self.lines.empty():
            self.seen.append(self.lines.get())
        return rc


def test_two_processes_talk_and_ctrl_c_ends_both_cleanly():
    launcher = Launcher()
    pids = [int(launcher.wait_for(r"started demo_\w+ \(pid (\d+)\)").group(1)) for _ in range(2)]
    launcher.wait_for(r"\[demo_listener\].*heard 'hello \d+'")
    launcher.proc.send_signal(signal.SIGINT)
    assert launcher.finish() == 0, "".join(launcher.seen)
    for pid in pids:
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)


def test_a_killed_node_makes_the_launcher_fail_naming_it():
    launcher = Launcher()
    talker = int(launcher.wait_for(r"started demo_talker \(pid (\d+)\)").group(1))
    launcher.wait_for(r"heard 'hello \d+'")
    os.kill(talker, signal.SIGKILL)
    rc = launcher.finish()
    assert rc != 0
    assert any("node 'demo_talker' died" in line for line in launcher.seen), "".join(launcher.seen)


def test_single_process_mode_talks_and_stops():
    launcher = Launcher("--single-process")
    launcher.wait_for(r"started demo_listener in-process")
    launcher.wait_for(r"heard 'hello \d+'")
    launcher.proc.send_signal(signal.SIGINT)
    assert launcher.finish() == 0, "".join(launcher.seen)


def test_a_group_shares_one_process_and_stops_cleanly(tmp_path):
    grouped = tmp_path / "grouped.yaml"
    grouped.write_text(DEMO.read_text().replace("  - module: dopus_common.nodes.demo_listener",
                                                "  - module: dopus_common.nodes.demo_listener\n    group: pair")
                       .replace("    parameters: {rate_hz: 2.0}", "    parameters: {rate_hz: 2.0}\n    group: pair"))
    specs, _ = load_launch_file(grouped)
    assert {s.group for s in specs} == {"pair"}
    launcher = Launcher(launch_file=grouped)
    launcher.wait_for(r"started pair \(demo_talker, demo_listener\) \(pid \d+\)")
    launcher.wait_for(r"\[pair\].*heard 'hello \d+'")
    launcher.proc.send_signal(signal.SIGINT)
    assert launcher.finish() == 0, "".join(launcher.seen)
    assert not any("started demo_talker (pid" in line for line in launcher.seen)


def test_sigterm_is_forwarded():
    launcher = Launcher()
    launcher.wait_for(r"heard 'hello \d+'")
    launcher.proc.send_signal(signal.SIGTERM)
    assert launcher.finish() == 0, "".join(launcher.seen)


def test_launch_file_errors_are_clear(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("nodes: []\n")
    with pytest.raises(LaunchError, match="non-empty list"):
        load_launch_file(bad)
    bad.write_text("nodes:\n  - module: no_such_package.node\n")
    with pytest.raises(LaunchError, match="not found"):
        load_launch_file(bad)


def test_default_params_file_is_found():
    specs, sim_time = load_launch_file(DEMO)
    assert not sim_time
    talker = next(s for s in specs if s.name == "demo_talker")
    assert talker.param_files[0].name == "demo_talker.yaml"
    assert talker.parameters == {"rate_hz": 2.0}
