"""Shared helpers of the DopUS graph: config schema, ROS glue, topics, launcher and CLI."""
