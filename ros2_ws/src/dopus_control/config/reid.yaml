# Re-identification node (dopus_control.nodes.reid): paper Sec. IV-C.
# Generated from the config dataclasses; every key is a ROS parameter (declare_config).
reid:
  ros__parameters:
    # ReidConfig
    enabled: true  # start re-identification on insufficient quality
    step_deg: 5.0  # out-of-plane step between visited orientations (deg)
    range_deg: 10.0  # largest offset from the start orientation (deg)
    visit_start_orientation: true  # dwell at the start orientation (offset 0) first
    negative_first: true  # visit -step before +step at equal distance
    dwell_s: 2.0  # dwell at each orientation once reached (s)
    block_s: 3.0  # re-identification blocked after a failure (s)
    max_deviation_deg: 20.0  # never command more than this from the original (deg)
    fan_timeout_s: 10.0  # give up a fan motion without a result after this (s)
    max_speed_deg_s: 0.0  # fan motion speed sent with each goal (0 = robot default)
    # ReidNodeConfig
    tick_rate_hz: 20.0  # timer rate driving dwell ends and time-outs
    state_rate_hz: 1.0  # ReidState republished at this rate (and on every change)
    service_timeout_s: 2.0  # wait for a pause/resume response before going on (s)
    act_on_no_mask: false  # treat 'no mask for this frame' as insufficient quality
