"""The robot description: KUKA LBR iiwa 14 R820 with a probe holder and a linear probe.

``robot_description.py`` (one level up) holds the numbers and writes ``iiwa14_probe.urdf`` in this
folder; PyBullet and Pinocchio both load that one file.
"""
