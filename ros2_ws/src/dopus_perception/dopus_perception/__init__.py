"""DopUS perception: HSV split, the DopUS-Net model family, streaming segmentation, tracking, quality.

Public entry points other tools rely on: :func:`dopus_perception.hsv.split_screen`,
:data:`dopus_perception.models.MODEL_NAMES`, :func:`dopus_perception.models.build_model`,
:class:`dopus_perception.segmenter.Segmenter`. Core modules never import rclpy; nodes live in
``dopus_perception.nodes``.

Importing this package before torch sets ``OMP_WAIT_POLICY=PASSIVE`` (unless already set): torch's
OpenMP threads then sleep instead of spinning between parallel regions. On a 2-core machine shared
with other nodes, spinning threads that lose their core make every layer wait a scheduler slice:
DopUS-Net(4) went from ~27 ms to ~900 ms per frame at 2 threads (docs/perception/README.md).
"""

import os as _os

_os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
