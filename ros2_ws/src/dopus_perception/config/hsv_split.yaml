# hsv_split node (dopus_perception.nodes.hsv_split): every key is a ROS parameter declared from the config dataclass(es)
# (dopus_common.ros.declare_config); ranges and descriptions live there.
hsv_split:
  ros__parameters:
    # HsvSplitConfig
    screen_width: 1600  # expected screen width (px)
    screen_height: 900  # expected screen height (px)
    bmode_x: 482  # B-mode pane left edge on the screen (px)
    bmode_y: 120  # B-mode pane top edge on the screen (px)
    bmode_width: 497  # B-mode pane width (px)
    bmode_height: 733  # B-mode pane height (px)
    doppler_x: 1014  # Doppler pane left edge on the screen (px)
    doppler_y: 120  # Doppler pane top edge on the screen (px)
    doppler_width: 497  # Doppler pane width (px)
    doppler_height: 733  # Doppler pane height (px)
    saturation_min: 100  # HSV saturation a Doppler pixel needs (OpenCV 0..255)
    value_min: 20  # HSV value a Doppler pixel needs (OpenCV 0..255)
    border_margin: 0  # Doppler pixels this close to the pane edge are zeroed (pane px)
    output_width: 320  # network input width (px, multiple of 16)
    output_height: 320  # network input height (px, multiple of 16)
