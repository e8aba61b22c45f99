"""The screening graph: which nodes `./dopus screen` starts and with which parameters."""

from __future__ import annotations

import json
import random
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from dopus_common.launch import LaunchError, NodeSpec, ProcessLauncher, node_spec, run_single_process


@dataclass
class ScreenOptions:
    volunteer: int = 0
    reid: bool = True
    out: Path = Path("out/screen")
    realtime: bool = False
    single_process: bool = False
    checkpoint: str = ""
    backend: str = "auto"
    branch: str = "radial"
    start_along_mm: float = 350.0
    length_mm: float = 100.0
    sync_perception_s: float = 0.2
    domain_id: int | None = None


def screening_nodes(opt: ScreenOptions) -> list[NodeSpec]:
    """Every node of one closed-loop screening, simulator to recorder."""
    out = Path(opt.out).resolve()
    sync = 0.0 if opt.realtime else opt.sync_perception_s
    return [
        node_spec("dopus_control.nodes.robot", volunteer=opt.volunteer, use_sim_time=False, realtime=opt.realtime,
              sync_perception_s=sync),
        node_spec("dopus_sim.nodes.frame_grabber", volunteer=opt.volunteer, source="robot", publish_clock=False),
        node_spec("dopus_perception.nodes.hsv_split"),
        node_spec("dopus_perception.nodes.segmentation", checkpoint=opt.checkpoint, backend=opt.backend),
        node_spec("dopus_perception.nodes.tracker"),
        node_spec("dopus_control.nodes.reid", enabled=opt.reid),
        node_spec("dopus_mapping.nodes.compounding", output_dir=str(out), pose_source="duplex"),
        node_spec("dopus_mapping.nodes.recorder", path=str(out / "sweep.mcap"), topics=["dopus"]),
        node_spec("dopus_control.nodes.screening", volunteer=opt.volunteer, branch=opt.branch,
              start_along_mm=opt.start_along_mm, length_mm=opt.length_mm),
    ]


def run_graph(opt: ScreenOptions, specs: list[NodeSpec]) -> int:
    """Run the graph until the screening node ends it; returns the launcher's exit code."""
    domain = opt.domain_id if opt.domain_id is not None else random.randint(100, 230)
    if opt.single_process:
        return run_single_process(specs, use_sim_time=True, domain_id=domain)
    return ProcessLauncher(specs, use_sim_time=True, domain_id=domain, shutdown_timeout_s=20.0).run()


def screen(opt: ScreenOptions, extra_nodes: list[NodeSpec] | None = None) -> tuple[int, dict[str, Any] | None]:
    """One screening: the graph (plus ``extra_nodes``, e.g. a test's fault injector), then the report
    from its recording. Returns (exit code, report)."""
    from dopus_control.screening.html import write_report_html
    from dopus_control.screening.report import build_report, write_report_json

    out = Path(opt.out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()
    try:
        code = run_graph(opt, screening_nodes(opt) + list(extra_nodes or []))
    except LaunchError as err:
        print(f"[screen] error: {err}")
        return 2, None
    wall = time.monotonic() - started
    recording = out / "sweep.mcap"
    if not recording.exists():
        print(f"[screen] error: no recording was written ({recording}); see the node output above")
        return code or 1, None
    summary_path = out / "compounding.json"
    compounding = json.loads(summary_path.read_text()) if summary_path.exists() else None
    report, rec = build_report(recording, opt.volunteer, opt.reid, wall, compounding)
    write_report_json(report, out)
    write_report_html(report, rec, recording, out)
    return code, report
