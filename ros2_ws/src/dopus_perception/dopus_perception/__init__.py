"""DopUS perception: HSV split, the DopUS-Net model family, streaming segmentation, tracking, quality.

Public entry points other tools rely on: :func:`dopus_perception.hsv.split_screen`,
:data:`dopus_perception.models.MODEL_NAMES`, :func:`dopus_perception.models.build_model`,
:class:`dopus_perception.segmenter.Segmenter`. Core modules never import rclpy; nodes live in
``dopus_perception.nodes``.
"""
