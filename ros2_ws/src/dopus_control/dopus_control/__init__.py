"""DopUS control: re-identification state machine, robot (PyBullet + Pinocchio) and their nodes."""
