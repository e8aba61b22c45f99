"""A process that hosts the nodes of one launcher group: ``python -m dopus_common.container GROUP.json``.

The file is written by :class:`dopus_common.launch.ProcessLauncher`: ``use_sim_time`` and the group's node
specs. The nodes run as in ``./dopus launch --single-process`` (each on the executor it asks for); the ROS
domain comes from ``ROS_DOMAIN_ID``. Exits 0 when the graph is shut down (Ctrl-C, SIGTERM, a node ending
it), non-zero when a node fails.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from dopus_common.launch import NodeSpec, run_single_process


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m dopus_common.container GROUP.json", file=sys.stderr)
        return 2
    doc = json.loads(Path(argv[0]).read_text())
    specs = [NodeSpec.from_dict(d) for d in doc["nodes"]]
    return run_single_process(specs, bool(doc["use_sim_time"]), domain_id=None)


if __name__ == "__main__":
    sys.exit(main())
