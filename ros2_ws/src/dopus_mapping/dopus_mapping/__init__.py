"""DopUS mapping: 3D compounding of vessel masks (volume, mesh, point cloud, scores) and MCAP record/replay.

Core modules (no rclpy): ``compounding`` (voxel volume, slice insertion, hole filling), ``mesh``
(surface mesh, binary STL), ``nrrd`` (NRRD reader/writer), ``surface_distance`` (volume Dice, surface
distances, heat map), ``recording`` (MCAP sink, message definitions), ``replay`` (reading and timing).
Nodes: ``nodes.compounding``, ``nodes.recorder``, ``nodes.replay``; CLI: ``cli`` (``./dopus replay``).
"""
