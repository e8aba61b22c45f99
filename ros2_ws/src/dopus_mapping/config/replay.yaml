# Replay node (dopus_mapping.nodes.replay): publishes a recording once.
# Generated from the config dataclasses; every key is a ROS parameter (declare_config).
replay:
  ros__parameters:
    # ReplayConfig
    path: ""  # MCAP file to replay ('' = nothing)
    rate: 1.0  # speed factor (2 = twice as fast, 0 = as fast as possible)
    topics: ["*"]  # topics to replay ('*' = all)
    clock: false  # publish /clock from the recorded header stamps
    match_timeout_s: 2.0  # wait up to this long for subscribers before publishing (s)
